# Table 5.8 of the dissertation (Section 5.1.3.2): the DAct-NoIS-Comm controller of Construction Task 2.
# Act rules: observation = the action's trigger; messages and rule order as printed.
# The first Comm rule lost its observation in extraction ("Comm(, c0)"); <CORNER G B> is a
# reconstruction: c0 is needed with <FLUSH G R> and c2 in S5 (-> S6b) and with <FLUSH B G> (S3A), and
# <CORNER G B> shows in S3A, S4A, S5 (and S6a, S6b), the observation the text names for marking branch A.
# As printed, rules 3, 4 and 11 are shadowed by rules 2, 5 and 8 (same observation and action,
# no message needed, probability 1). Judgement calls: docs/construction.md.
controller:
  class: DAct-NoIS-Comm
  comm:
    - "Comm(<CORNER G B>, c0) = 1"   # NOT PUBLISHED: the observation was lost (see above)
    - "Comm(<CORNER R B>, c1) = 1"
    - "Comm(<FLUSH B R>, c2) = 1"
    - "Comm(<FLUSH C R>, c0) = 1"
    - "Comm(<FLUSH G Y>, c1) = 1"
  act:
    - "Act(<CORNER R G>, *, {}, <B CORNER R G>) = 1"
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH R B>, *, {c2}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH B G>, *, {c0}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER B Y>, *, {}, <R CORNER B Y>) = 1"
    - "Act(<FLUSH R Y>, *, {}, <B LEFT FLUSH R Y>) = 1"
    - "Act(<FLUSH B R>, *, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH G Y>, *, {}, <R RIGHT FLUSH G Y>) = 1"
    - "Act(<FLUSH G R>, *, {c0, c2}, <C LEFT FLUSH G R>) = 1"
    - "Act(<FLUSH B R>, *, {c0}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<CORNER G C>, *, {c1}, <Bl CORNER G C>) = 1"
