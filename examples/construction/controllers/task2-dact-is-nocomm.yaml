# Table 5.7 of the dissertation (Section 5.1.3.2): the DAct-IS-NoComm controller of Construction Task 2.
# Act rules: observation = the action's trigger. IState rules: the letter order under which the
# observation first shows in the state the transition is meant to mark (docs/construction.md).
# Published flaws, kept or repaired as marked below (see ../../../docs/construction.md):
#  - IState(m1, <FLUSH R Y>, m3) shadows Act(<FLUSH R Y>, m1, ...): a robot in m1 that sees <FLUSH R Y>
#    moves to m3 first, so <B LEFT FLUSH R Y> at m1 never fires. Kept as published.
#  - the m4 rule prints a FLUSH observation with a CORNER action; read as <CORNER G B> -> <Y CORNER G B>
#    (the S6b -> S7b edge; the reader requires an action's observation to be its trigger).
#  - no rule leads into m11; IState(m10, <FLUSH G Y>, m11) is added (as m4 -> m5 for the same state S7b),
#    without which the S5 -> S6b -> S7b branch taken from m8 could never finish.
#  - the extraction repeats IState(m8, <CORNER R B>, m9); it is listed once.
controller:
  class: DAct-IS-NoComm
  initial: m0
  istate:
    - "IState(m0, <CORNER G B>, m1) = 1"   # branch A: first in S3A (named in the text)
    - "IState(m1, <CORNER R B>, m2) = 1"   # S6a; <CORNER B R> never occurs
    - "IState(m1, <FLUSH R Y>, m3) = 1"    # S5; <FLUSH Y R> never occurs (published flaw, see above)
    - "IState(m3, <FLUSH C R>, m4) = 1"    # S6b; <FLUSH R C> never occurs
    - "IState(m4, <FLUSH G Y>, m5) = 1"    # S7b; <FLUSH Y G> shows from S3B/S4A on
    - "IState(m0, <FLUSH Y G>, m6) = 1"    # branch B: first in S3B (named in the text)
    - "IState(m6, <FLUSH B R>, m7) = 1"    # S4B; <FLUSH R B> shows in S2 and S3B already
    - "IState(m7, <CORNER G B>, m8) = 1"   # S5 (branch B); <CORNER B G> never occurs
    - "IState(m8, <CORNER R B>, m9) = 1"   # S6a
    - "IState(m8, <FLUSH C R>, m10) = 1"   # S6b
    - "IState(m10, <FLUSH G Y>, m11) = 1"  # NOT PUBLISHED: the missing transition into m11 (S7b)
  act:
    - "Act(<CORNER R G>, m0, {}, <B CORNER R G>) = 1"
    - "Act(<FLUSH R B>, m0, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH B G>, m1, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER B Y>, m1, {}, <R CORNER B Y>) = 1"
    - "Act(<FLUSH R Y>, m1, {}, <B LEFT FLUSH R Y>) = 1"
    - "Act(<FLUSH B R>, m2, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH G Y>, m2, {}, <R RIGHT FLUSH G Y>) = 1"
    - "Act(<FLUSH G R>, m3, {}, <C LEFT FLUSH G R>) = 1"
    - "Act(<CORNER G B>, m4, {}, <Y CORNER G B>) = 1"   # printed with a FLUSH observation (see above)
    - "Act(<CORNER G C>, m5, {}, <Bl CORNER G C>) = 1"
    - "Act(<FLUSH B G>, m0, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER B Y>, m6, {}, <R CORNER B Y>) = 1"
    - "Act(<FLUSH R B>, m7, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH R Y>, m8, {}, <B LEFT FLUSH R Y>) = 1"
    - "Act(<FLUSH B R>, m9, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH G Y>, m9, {}, <R RIGHT FLUSH G Y>) = 1"
    - "Act(<FLUSH G R>, m8, {}, <C LEFT FLUSH G R>) = 1"
    - "Act(<FLUSH B R>, m10, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<CORNER G C>, m11, {}, <Bl CORNER G C>) = 1"
