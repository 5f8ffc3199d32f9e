# Table 5.4 of the dissertation (Section 5.1.3.1): the PAct-NoIS-NoComm controller of Construction Task 1.
# The rules of Table 5.1 with the published probabilities (observation = the action's trigger).
# Judgement calls: docs/construction.md, "Transcribed controllers".
controller:
  class: PAct-NoIS-NoComm
  act:
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 0.8529"
    - "Act(<CORNER G B>, *, {}, <Y CORNER G B>) = 0.8161"
    - "Act(<FLUSH B R>, *, {}, <R LEFT FLUSH B R>) = 0.4937"
    - "Act(<CORNER B R>, *, {}, <G CORNER B R>) = 0.9802"
    - "Act(<FLUSH R G>, *, {}, <C LEFT FLUSH R G>) = 0.1882"
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 0.3733"
    - "Act(<CORNER R C>, *, {}, <G CORNER R C>) = 0.1076"
    - "Act(<FLUSH Y B>, *, {}, <B LEFT FLUSH Y B>) = 0.1152"
    - "Act(<CORNER R G>, *, {}, <Bl CORNER R G>) = 0.1312"
    - "Act(<CORNER Y B>, *, {}, <C CORNER Y B>) = 0.1075"
