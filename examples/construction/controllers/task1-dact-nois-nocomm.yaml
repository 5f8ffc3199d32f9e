# Table 5.1 of the dissertation (Section 5.1.3.1): the DAct-NoIS-NoComm controller of Construction Task 1.
# Transcribed from the extracted text; each rule's observation is its action's trigger (the pair the
# placement is relative to), which fixes the letter order the extraction lost, and the action is the
# edge's action of task1.yaml. Judgement calls: docs/construction.md, "Transcribed controllers".
controller:
  class: DAct-NoIS-NoComm
  act:
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1"   # S1 -> S2
    - "Act(<CORNER G B>, *, {}, <Y CORNER G B>) = 1"       # S2 -> S3
    - "Act(<FLUSH B R>, *, {}, <R LEFT FLUSH B R>) = 1"    # S3 -> S4 (<FLUSH B R> also shows in S1, S2)
    - "Act(<CORNER B R>, *, {}, <G CORNER B R>) = 1"       # S4 -> S5
    - "Act(<FLUSH R G>, *, {}, <C LEFT FLUSH R G>) = 1"    # S5 -> S6 (<FLUSH R G> also in S2-S4)
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 1"    # S6 -> S7 (<FLUSH B G> also in S5)
    - "Act(<CORNER R C>, *, {}, <G CORNER R C>) = 1"       # S7 -> S8 (<CORNER R C> also in S6)
    - "Act(<FLUSH Y B>, *, {}, <B LEFT FLUSH Y B>) = 1"    # S8 -> S9 (<FLUSH Y B> also in S3-S7)
    - "Act(<CORNER R G>, *, {}, <Bl CORNER R G>) = 1"      # S9 -> S10 (<CORNER R G> also in S8)
    - "Act(<CORNER Y B>, *, {}, <C CORNER Y B>) = 1"       # S10 -> S11 (<CORNER Y B> also in S9)
