# Table 5.3 of the dissertation (Section 5.1.3.1): the DAct-NoIS-Comm controller of Construction Task 1.
# Act rules: observation = the action's trigger, as in Table 5.1; messages as printed. The Comm rules
# kept their letter order in the extraction. c1 is sent on two observations (<FLUSH B G>, S5-S6, and
# <FLUSH B Y>, S9 on) and needed by two rules (S5 and S9), as printed. Judgement calls: docs/construction.md.
controller:
  class: DAct-NoIS-Comm
  comm:
    - "Comm(<FLUSH Y B>, c0) = 1"
    - "Comm(<FLUSH B G>, c1) = 1"
    - "Comm(<FLUSH B Y>, c1) = 1"
    - "Comm(<FLUSH C G>, c2) = 1"
    - "Comm(<FLUSH Y G>, c3) = 1"
    - "Comm(<FLUSH G C>, c4) = 1"
    - "Comm(<FLUSH Bl G>, c5) = 1"
  act:
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<CORNER G B>, *, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, *, {c0}, <R LEFT FLUSH B R>) = 1"
    - "Act(<CORNER B R>, *, {}, <G CORNER B R>) = 1"
    - "Act(<FLUSH R G>, *, {c1}, <C LEFT FLUSH R G>) = 1"
    - "Act(<FLUSH B G>, *, {c2}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER R C>, *, {c3}, <G CORNER R C>) = 1"
    - "Act(<FLUSH Y B>, *, {c4}, <B LEFT FLUSH Y B>) = 1"
    - "Act(<CORNER R G>, *, {c1}, <Bl CORNER R G>) = 1"
    - "Act(<CORNER Y B>, *, {c5}, <C CORNER Y B>) = 1"
