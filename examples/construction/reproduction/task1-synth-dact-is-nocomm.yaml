# Synthesized by `mrsc synth task1-world.yaml --method dact-is-nocomm --noise-floor 0.06` (docs/synthesis.md), 8 robots, evaluator: exact chain.
# 22 evaluations. Decisions:
#  [baseline] Fig. 4.4 pairs <FLUSH R B> with <G RIGHT FLUSH R B> for task edge (S1, S2): O = 0.4425, P = 0.985; probability of being correct 0.985
#  [baseline] Fig. 4.4 pairs <CORNER G B> with <Y CORNER G B> for task edge (S2, S3): O = 0.33, P = 0.78; probability of being correct 0.78
#  [baseline] Fig. 4.4 pairs <FLUSH B R> with <R LEFT FLUSH B R> for task edge (S3, S4): O = 0.22125, P = 0.985; probability of being correct 0.226835
#  [baseline] Fig. 4.4 pairs <CORNER B R> with <G CORNER B R> for task edge (S4, S5): O = 0.198, P = 0.78; probability of being correct 0.47876
#  [baseline] Fig. 4.4 pairs <FLUSH R G> with <C LEFT FLUSH R G> for task edge (S5, S6): O = 0.1475, P = 0.985; probability of being correct 0.172295
#  [baseline] Fig. 4.4 pairs <FLUSH B G> with <Y LEFT FLUSH B G> for task edge (S6, S7): O = 0.126429, P = 0.985; probability of being correct 0.454615
#  [baseline] Fig. 4.4 pairs <CORNER R C> with <G CORNER R C> for task edge (S7, S8): O = 0.12375, P = 0.78; probability of being correct 0.364
#  [baseline] Fig. 4.4 pairs <FLUSH Y B> with <B LEFT FLUSH Y B> for task edge (S8, S9): O = 0.110625, P = 0.985; probability of being correct 0.121642
#  [baseline] Fig. 4.4 pairs <CORNER R G> with <Bl CORNER R G> for task edge (S9, S10): O = 0.12375, P = 0.78; probability of being correct 0.270568
#  [baseline] Fig. 4.4 pairs <CORNER Y B> with <C CORNER Y B> for task edge (S10, S11): O = 0.11, P = 0.78; probability of being correct 0.245251
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH B R> -> <R LEFT FLUSH B R> is correct in S3, but <FLUSH B R> also occurs earlier on the path in S2, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH G Y>, which first occurs in S3 and never at or before S2 on this path; in the final controller:
#      * <FLUSH G Y> (first in S3)  0.223249
#        <FLUSH Y B> (first in S3)  0
#      IState(m0, <FLUSH G Y>, m1) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH R G> -> <C LEFT FLUSH R G> is correct in S5, but <FLUSH R G> also occurs earlier on the path in S4, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH G R>, which first occurs in S5 and never at or before S4 on this path; in the final controller:
#        <FLUSH B G> (first in S5)  0
#      * <FLUSH G R> (first in S5)  0.116951
#      IState(m1, <FLUSH G R>, m2) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH B G> -> <Y LEFT FLUSH B G> is correct in S6, but <FLUSH B G> also occurs earlier on the path in S5, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH C G>, which first occurs in S6 and never at or before S5 on this path; in the final controller:
#        <CORNER R C> (first in S6)  0
#      * <FLUSH C G> (first in S6)  0.115597
#      IState(m2, <FLUSH C G>, m3) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER R C> -> <G CORNER R C> is correct in S7, but <CORNER R C> also occurs earlier on the path in S6, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <CORNER B Y>, which first occurs in S7 and never at or before S6 on this path; in the final controller:
#      * <CORNER B Y> (first in S7)  0.14572
#        <FLUSH Y G> (first in S7)  0.14572
#      IState(m3, <CORNER B Y>, m4) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH Y B> -> <B LEFT FLUSH Y B> is correct in S8, but <FLUSH Y B> also occurs earlier on the path in S7, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH G C>, which first occurs in S8 and never at or before S7 on this path; in the final controller:
#        <CORNER R G> (first in S8)  0
#      * <FLUSH G C> (first in S8)  0.126744
#      IState(m4, <FLUSH G C>, m5) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER R G> -> <Bl CORNER R G> is correct in S9, but <CORNER R G> also occurs earlier on the path in S8, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH B Y>, which first occurs in S9 and never at or before S8 on this path; in the final controller:
#        <CORNER Y B> (first in S9)  0
#      * <FLUSH B Y> (first in S9)  0.0993185
#      IState(m5, <FLUSH B Y>, m6) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER Y B> -> <C CORNER Y B> is correct in S10, but <CORNER Y B> also occurs earlier on the path in S9, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH Bl G>, which first occurs in S10 and never at or before S9 on this path; in the final controller:
#      * <FLUSH Bl G> (first in S10)  0.151376
#        <FLUSH R Bl> (first in S10)  0.151376
#      IState(m6, <FLUSH Bl G>, m7) = 1
format: mrsc/1
name: "Construction Task 1"
robots: 8
world:
  unlisted: stay
  states:
    S1:
      observe:
        "<CORNER B R>": 0.0575
        "<CORNER R B>": 0.0575
        "<FLUSH B R>": 0.4425
        "<FLUSH R B>": 0.4425
      act:
        "<G RIGHT FLUSH R B>": {S2: 0.985, fail: 0.015}
        "<R LEFT FLUSH B R>": {fail: 1}
        "<G CORNER B R>": {fail: 1}
    S2:
      observe:
        "<CORNER B R>": 23/600
        "<CORNER G B>": 0.33
        "<CORNER R G>": 23/600
        "<FLUSH B R>": 0.295
        "<FLUSH G B>": 1/300
        "<FLUSH R G>": 0.295
      act:
        "<Y CORNER G B>": {S3: 0.78, fail: 0.22}
        "<R LEFT FLUSH B R>": {fail: 1}
        "<G CORNER B R>": {fail: 1}
        "<C LEFT FLUSH R G>": {fail: 1}
        "<Bl CORNER R G>": {fail: 1}
    S3:
      observe:
        "<CORNER B R>": 0.02875
        "<CORNER G Y>": 0.02875
        "<CORNER R G>": 0.02875
        "<CORNER Y B>": 0.02875
        "<FLUSH B R>": 0.22125
        "<FLUSH G Y>": 0.22125
        "<FLUSH R G>": 0.22125
        "<FLUSH Y B>": 0.22125
      act:
        "<R LEFT FLUSH B R>": {S4: 0.985, fail: 0.015}
        "<G CORNER B R>": {fail: 1}
        "<C LEFT FLUSH R G>": {fail: 1}
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<Bl CORNER R G>": {fail: 1}
        "<C CORNER Y B>": {fail: 1}
    S4:
      observe:
        "<CORNER B R>": 0.198
        "<CORNER G Y>": 0.023
        "<CORNER R G>": 0.023
        "<CORNER R R>": 0.023
        "<CORNER Y B>": 0.023
        "<FLUSH B R>": 0.002
        "<FLUSH G Y>": 0.177
        "<FLUSH R G>": 0.177
        "<FLUSH R R>": 0.177
        "<FLUSH Y B>": 0.177
      act:
        "<R LEFT FLUSH B R>": {fail: 1}
        "<G CORNER B R>": {S5: 0.78, fail: 0.22}
        "<C LEFT FLUSH R G>": {fail: 1}
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<Bl CORNER R G>": {fail: 1}
        "<C CORNER Y B>": {fail: 1}
    S5:
      observe:
        "<CORNER B G>": 23/1200
        "<CORNER G R>": 23/1200
        "<CORNER G Y>": 23/1200
        "<CORNER R G>": 23/1200
        "<CORNER R R>": 23/1200
        "<CORNER Y B>": 23/1200
        "<FLUSH B G>": 0.1475
        "<FLUSH G R>": 0.1475
        "<FLUSH G Y>": 0.1475
        "<FLUSH R G>": 0.1475
        "<FLUSH R R>": 0.1475
        "<FLUSH Y B>": 0.1475
      act:
        "<C LEFT FLUSH R G>": {S6: 0.985, fail: 0.015}
        "<Y LEFT FLUSH B G>": {fail: 1}
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<Bl CORNER R G>": {fail: 1}
        "<C CORNER Y B>": {fail: 1}
    S6:
      observe:
        "<CORNER B G>": 23/1400
        "<CORNER C G>": 23/1400
        "<CORNER G R>": 23/1400
        "<CORNER G Y>": 23/1400
        "<CORNER R C>": 99/700
        "<CORNER R R>": 23/1400
        "<CORNER Y B>": 23/1400
        "<FLUSH B G>": 177/1400
        "<FLUSH C G>": 177/1400
        "<FLUSH G R>": 177/1400
        "<FLUSH G Y>": 177/1400
        "<FLUSH R C>": 1/700
        "<FLUSH R R>": 177/1400
        "<FLUSH Y B>": 177/1400
      act:
        "<Y LEFT FLUSH B G>": {S7: 0.985, fail: 0.015}
        "<G CORNER R C>": {fail: 1}
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<C CORNER Y B>": {fail: 1}
    S7:
      observe:
        "<CORNER B Y>": 0.12375
        "<CORNER C G>": 0.014375
        "<CORNER G R>": 0.014375
        "<CORNER G Y>": 0.014375
        "<CORNER R C>": 0.12375
        "<CORNER R R>": 0.014375
        "<CORNER Y B>": 0.014375
        "<CORNER Y G>": 0.014375
        "<FLUSH B Y>": 0.00125
        "<FLUSH C G>": 0.110625
        "<FLUSH G R>": 0.110625
        "<FLUSH G Y>": 0.110625
        "<FLUSH R C>": 0.00125
        "<FLUSH R R>": 0.110625
        "<FLUSH Y B>": 0.110625
        "<FLUSH Y G>": 0.110625
      act:
        "<G CORNER R C>": {S8: 0.78, fail: 0.22}
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<C CORNER Y B>": {fail: 1}
    S8:
      observe:
        "<CORNER B Y>": 0.12375
        "<CORNER C G>": 0.014375
        "<CORNER G C>": 0.014375
        "<CORNER G R>": 0.014375
        "<CORNER G Y>": 0.014375
        "<CORNER R G>": 0.12375
        "<CORNER Y B>": 0.014375
        "<CORNER Y G>": 0.014375
        "<FLUSH B Y>": 0.00125
        "<FLUSH C G>": 0.110625
        "<FLUSH G C>": 0.110625
        "<FLUSH G R>": 0.110625
        "<FLUSH G Y>": 0.110625
        "<FLUSH R G>": 0.00125
        "<FLUSH Y B>": 0.110625
        "<FLUSH Y G>": 0.110625
      act:
        "<C LEFT FLUSH R G>": {fail: 1}
        "<B LEFT FLUSH Y B>": {S9: 0.985, fail: 0.015}
        "<Bl CORNER R G>": {fail: 1}
        "<C CORNER Y B>": {fail: 1}
    S9:
      observe:
        "<CORNER B Y>": 0.014375
        "<CORNER C G>": 0.014375
        "<CORNER G C>": 0.014375
        "<CORNER G R>": 0.014375
        "<CORNER G Y>": 0.014375
        "<CORNER R G>": 0.12375
        "<CORNER Y B>": 0.12375
        "<CORNER Y G>": 0.014375
        "<FLUSH B Y>": 0.110625
        "<FLUSH C G>": 0.110625
        "<FLUSH G C>": 0.110625
        "<FLUSH G R>": 0.110625
        "<FLUSH G Y>": 0.110625
        "<FLUSH R G>": 0.00125
        "<FLUSH Y B>": 0.00125
        "<FLUSH Y G>": 0.110625
      act:
        "<C LEFT FLUSH R G>": {fail: 1}
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<Bl CORNER R G>": {S10: 0.78, fail: 0.22}
        "<C CORNER Y B>": {fail: 1}
    S10:
      observe:
        "<CORNER B Y>": 23/1800
        "<CORNER Bl G>": 23/1800
        "<CORNER C G>": 23/1800
        "<CORNER G C>": 23/1800
        "<CORNER G R>": 23/1800
        "<CORNER G Y>": 23/1800
        "<CORNER R Bl>": 23/1800
        "<CORNER Y B>": 0.11
        "<CORNER Y G>": 23/1800
        "<FLUSH B Y>": 59/600
        "<FLUSH Bl G>": 59/600
        "<FLUSH C G>": 59/600
        "<FLUSH G C>": 59/600
        "<FLUSH G R>": 59/600
        "<FLUSH G Y>": 59/600
        "<FLUSH R Bl>": 59/600
        "<FLUSH Y B>": 1/900
        "<FLUSH Y G>": 59/600
      act:
        "<B LEFT FLUSH Y B>": {fail: 1}
        "<C CORNER Y B>": {S11: 0.78, fail: 0.22}
  actions:
    "<G RIGHT FLUSH R B>": {trigger: "<FLUSH R B>"}
    "<Y CORNER G B>": {trigger: "<CORNER G B>"}
    "<R LEFT FLUSH B R>": {trigger: "<FLUSH B R>"}
    "<G CORNER B R>": {trigger: "<CORNER B R>"}
    "<C LEFT FLUSH R G>": {trigger: "<FLUSH R G>"}
    "<Y LEFT FLUSH B G>": {trigger: "<FLUSH B G>"}
    "<G CORNER R C>": {trigger: "<CORNER R C>"}
    "<B LEFT FLUSH Y B>": {trigger: "<FLUSH Y B>"}
    "<Bl CORNER R G>": {trigger: "<CORNER R G>"}
    "<C CORNER Y B>": {trigger: "<CORNER Y B>"}
task:
  start: S1
  terminal: [S11]
  edges:
    - [S1, S2]
    - [S2, S3]
    - [S3, S4]
    - [S4, S5]
    - [S5, S6]
    - [S6, S7]
    - [S7, S8]
    - [S8, S9]
    - [S9, S10]
    - [S10, S11]
controller:
  class: DAct-IS-NoComm
  initial: m0
  istate:
    - "IState(m0, <FLUSH G Y>, m1) = 1"
    - "IState(m1, <FLUSH G R>, m2) = 1"
    - "IState(m2, <FLUSH C G>, m3) = 1"
    - "IState(m3, <CORNER B Y>, m4) = 1"
    - "IState(m4, <FLUSH G C>, m5) = 1"
    - "IState(m5, <FLUSH B Y>, m6) = 1"
    - "IState(m6, <FLUSH Bl G>, m7) = 1"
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
