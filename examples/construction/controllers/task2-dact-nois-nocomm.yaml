# Table 5.6 of the dissertation (Section 5.1.3.2): the DAct-NoIS-NoComm controller of Construction Task 2.
# Each rule's observation is its action's trigger; the actions are the edges' actions of task2.yaml.
# Judgement calls: docs/construction.md, "Transcribed controllers".
controller:
  class: DAct-NoIS-NoComm
  act:
    - "Act(<CORNER R G>, *, {}, <B CORNER R G>) = 1"         # S1 -> S2
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1"     # S2 -> S3A, S4B -> S5
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 1"      # S2 -> S3B, S3A -> S4A
    - "Act(<CORNER B Y>, *, {}, <R CORNER B Y>) = 1"         # S3B -> S4B, S4A -> S5
    - "Act(<FLUSH R Y>, *, {}, <B LEFT FLUSH R Y>) = 1"      # S5 -> S6a
    - "Act(<FLUSH B R>, *, {}, <Y RIGHT FLUSH B R>) = 1"     # S6a -> S7a, S6b -> S7b
    - "Act(<FLUSH G Y>, *, {}, <R RIGHT FLUSH G Y>) = 1"     # S7a -> Ta
    - "Act(<FLUSH G R>, *, {}, <C LEFT FLUSH G R>) = 1"      # S5 -> S6b
    - "Act(<CORNER G C>, *, {}, <Bl CORNER G C>) = 1"        # S7b -> Tb
