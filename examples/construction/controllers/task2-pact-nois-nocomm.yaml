# Table 5.9 of the dissertation (Section 5.1.3.2): the PAct-NoIS-NoComm controller of Construction Task 2.
# Observation = the action's trigger; probabilities as in the table. The text says <Y LEFT FLUSH B G>
# and <G RIGHT FLUSH R B> have 87.2% and 3.5%; the table gives 0.9221 and 0.119 (published
# inconsistency; the table is used). Judgement calls: docs/construction.md.
controller:
  class: PAct-NoIS-NoComm
  act:
    - "Act(<CORNER R G>, *, {}, <B CORNER R G>) = 0.893"
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 0.119"
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 0.9221"
    - "Act(<CORNER B Y>, *, {}, <R CORNER B Y>) = 0.780"
    - "Act(<FLUSH R Y>, *, {}, <B LEFT FLUSH R Y>) = 0.033"
    - "Act(<FLUSH G Y>, *, {}, <R RIGHT FLUSH G Y>) = 0.889"
    - "Act(<FLUSH G R>, *, {}, <C LEFT FLUSH G R>) = 0.002"
    - "Act(<FLUSH B R>, *, {}, <Y RIGHT FLUSH B R>) = 0.003"
    - "Act(<CORNER G C>, *, {}, <Bl CORNER G C>) = 0.917"
