# Table 5.2 of the dissertation (Section 5.1.3.1): the DAct-IS-NoComm controller of Construction Task 1.
# Act rules: observation = the action's trigger, as in Table 5.1. IState rules: of the two letter orders
# the one chosen is the observation that first shows in the state where the next internal state's
# action is due (the other order either never occurs or occurs too early and would skip an action).
# The caption says m0..m6, but the rules use m7 too. Judgement calls: docs/construction.md.
controller:
  class: DAct-IS-NoComm
  initial: m0
  istate:
    - "IState(m0, <FLUSH G Y>, m1) = 1"    # order kept by the text; first shows in S3
    - "IState(m1, <FLUSH G R>, m2) = 1"    # first in S5; <FLUSH R G> shows from S2 on
    - "IState(m2, <CORNER R C>, m3) = 1"   # first in S6; <CORNER C R> never occurs
    - "IState(m3, <CORNER B Y>, m4) = 1"   # first in S7; <CORNER Y B> only from S9 on
    - "IState(m4, <FLUSH G C>, m5) = 1"    # first in S8; <FLUSH C G> shows from S6 on
    - "IState(m5, <CORNER Y B>, m6) = 1"   # first in S9; <CORNER B Y> shows in S7, S8
    - "IState(m6, <FLUSH Bl G>, m7) = 1"   # order kept by the text; first in S10
  act:
    - "Act(<FLUSH R B>, m0, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<CORNER G B>, m0, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, m1, {}, <R LEFT FLUSH B R>) = 1"
    - "Act(<CORNER B R>, m1, {}, <G CORNER B R>) = 1"
    - "Act(<FLUSH R G>, m2, {}, <C LEFT FLUSH R G>) = 1"
    - "Act(<FLUSH B G>, m3, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER R C>, m4, {}, <G CORNER R C>) = 1"
    - "Act(<FLUSH Y B>, m5, {}, <B LEFT FLUSH Y B>) = 1"
    - "Act(<CORNER R G>, m6, {}, <Bl CORNER R G>) = 1"
    - "Act(<CORNER Y B>, m7, {}, <C CORNER Y B>) = 1"
