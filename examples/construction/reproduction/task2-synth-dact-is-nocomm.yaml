# Synthesized by `mrsc synth task2-world.yaml --method dact-is-nocomm --noise-floor 0.06` (docs/synthesis.md), 8 robots, evaluator: exact chain.
# 40 evaluations. Decisions:
#  [baseline] Fig. 4.4 pairs <CORNER R G> with <B CORNER R G> for task edge (S1, S2): O = 0.33, P = 0.78; probability of being correct 0.577007
#  [baseline] Fig. 4.4 pairs <FLUSH R B> with <G RIGHT FLUSH R B> for task edge (S2, S3A): O = 0.22125, P = 0.985; (S4B, S5): O = 0.1475, P = 0.985; probability of being correct 0.662506
#  [baseline] Fig. 4.4 pairs <FLUSH B G> with <Y LEFT FLUSH B G> for task edge (S2, S3B): O = 0.22125, P = 0.985; (S3A, S4A): O = 0.177, P = 0.985; probability of being correct 0.985
#  [baseline] Fig. 4.4 pairs <CORNER B Y> with <R CORNER B Y> for task edge (S3B, S4B): O = 0.198, P = 0.78; (S4A, S5): O = 0.165, P = 0.78; probability of being correct 0.722757
#  [baseline] Fig. 4.4 pairs <FLUSH R Y> with <B LEFT FLUSH R Y> for task edge (S5, S6a): O = 0.126429, P = 0.985; probability of being correct 0.251489
#  [baseline] Fig. 4.4 pairs <FLUSH G R> with <C LEFT FLUSH G R> for task edge (S5, S6b): O = 0.126429, P = 0.985; probability of being correct 0.082312
#  [baseline] Fig. 4.4 pairs <CORNER G B> with <Y CORNER G B> for task edge (S6a, S7a): O = 0.12375, P = 0.78; (S6b, S7b): O = 0.12375, P = 0.78; probability of being correct 0.25674
#  [baseline] Fig. 4.4 pairs <FLUSH B R> with <Y RIGHT FLUSH B R> for task edge (S6a, S7a): O = 0.110625, P = 0.985; (S6b, S7b): O = 0.110625, P = 0.985; probability of being correct 0.440106
#  [baseline] Fig. 4.4 pairs <FLUSH G Y> with <R RIGHT FLUSH G Y> for task edge (S7a, Ta): O = 0.110625, P = 0.985; probability of being correct 0.4925
#  [baseline] Fig. 4.4 pairs <CORNER G C> with <Bl CORNER G C> for task edge (S7b, Tb): O = 0.12375, P = 0.78; probability of being correct 0.39
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH G R> -> <C LEFT FLUSH G R> is correct in S5, but <FLUSH G R> also occurs earlier on the path in S4A, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH R Y>, which first occurs in S5 and never at or before S4A on this path; in the final controller:
#        <FLUSH B R> (first in S5)  0
#      * <FLUSH R Y> (first in S5)  0.229108
#      IState(m1, <FLUSH R Y>, m2) = 1
#      IState(m6, <FLUSH R Y>, m7) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER G B> -> <Y CORNER G B> is correct in S6a, but <CORNER G B> also occurs earlier on the path in S5, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <CORNER R B>, which first occurs in S6a and never at or before S5 on this path; in the final controller:
#      * <CORNER R B> (first in S6a)  0.0957632
#        <FLUSH B Y> (first in S6a)  0.0954647
#      IState(m2, <CORNER R B>, m3) = 1
#      IState(m8, <CORNER R B>, m9) = 1
#  [branch] Task branch at S2 (Fig. 4.5, line 10): a transition right after it, in S3A, records which branch was taken. Resolved with a transition on <CORNER G B>, which first occurs in S3A and never at or before S2 on this path; in the final controller:
#      * <CORNER G B> (first in S3A)  0.367814
#        <FLUSH R G> (first in S3A)  0.367141
#      IState(m0, <CORNER G B>, m1) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER G B> -> <Y CORNER G B> is correct in S6b, but <CORNER G B> also occurs earlier on the path in S5, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <CORNER G C>, which first occurs in S6b and never at or before S5 on this path; in the final controller:
#      * <CORNER G C> (first in S6b)  0
#        <FLUSH C R> (first in S6b)  0
#      IState(m2, <CORNER G C>, m4) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER G C> -> <Bl CORNER G C> is correct in S7b, but <CORNER G C> also occurs earlier on the path in S6b, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <CORNER Y R>, which first occurs in S7b and never at or before S6b on this path; in the final controller:
#      * <CORNER Y R> (first in S7b)  0
#        <FLUSH G Y> (first in S7b)  0
#      IState(m4, <CORNER Y R>, m5) = 1
#  [kept] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH R Y> -> <B LEFT FLUSH R Y> is correct in S5, but <FLUSH R Y> also occurs earlier on the path in S4B, where it is not, and robots would hold the same internal state value in both. Left as it is: without a new transition P(reach S6a) = 0.240893, better than with any candidate (--always-resolve adds the best one anyway).
#        <CORNER G B> (first in S5)  0.160519
#        <FLUSH R G> (first in S5)  0.195967
#  [kept] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH G R> -> <C LEFT FLUSH G R> is correct in S5, but <FLUSH G R> also occurs earlier on the path in S4B, where it is not, and robots would hold the same internal state value in both. Left as it is: without a new transition P(reach S6a) = 0.240893, better than with any candidate (--always-resolve adds the best one anyway).
#        <CORNER G B> (first in S5)  0.160519
#        <FLUSH R G> (first in S5)  0.195967
#  [branch] Task branch at S2 (Fig. 4.5, line 10): a transition right after it, in S3B, records which branch was taken. Resolved with a transition on <CORNER B Y>, which first occurs in S3B and never at or before S2 on this path; in the final controller:
#      * <CORNER B Y> (first in S3B)  0.0402227
#        <FLUSH Y G> (first in S3B)  0.00441427
#      IState(m0, <CORNER B Y>, m6) = 1
#  [aliasing] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH R Y> -> <B LEFT FLUSH R Y> is correct in S5, but <FLUSH R Y> also occurs earlier on the path in S4B, where it is not, and robots would hold the same internal state value in both. Resolved with a transition on <FLUSH R G>, which first occurs in S5 and never at or before S4B on this path; in the final controller:
#        <CORNER G B> (first in S5)  0
#      * <FLUSH R G> (first in S5)  0.00351196
#      IState(m7, <FLUSH R G>, m8) = 1
#  [kept] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER G B> -> <Y CORNER G B> is correct in S6b, but <CORNER G B> also occurs earlier on the path in S5, where it is not, and robots would hold the same internal state value in both. Left as it is: without a new transition P(reach S7b) = 0.000822249, better than with any candidate (--always-resolve adds the best one anyway).
#        <CORNER G C> (first in S6b)  0
#        <FLUSH C R> (first in S6b)  0.000198934
#  [kept] Troublesome perceptual aliasing (Fig. 4.5, line 5): <FLUSH B R> -> <Y RIGHT FLUSH B R> is correct in S6b, but <FLUSH B R> also occurs earlier on the path in S5, where it is not, and robots would hold the same internal state value in both. Left as it is: without a new transition P(reach S7b) = 0.000822249, better than with any candidate (--always-resolve adds the best one anyway).
#        <CORNER G C> (first in S6b)  0
#        <FLUSH C R> (first in S6b)  0.000198934
#  [kept] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER G C> -> <Bl CORNER G C> is correct in S7b, but <CORNER G C> also occurs earlier on the path in S6b, where it is not, and robots would hold the same internal state value in both. Left as it is: without a new transition P(reach Tb) = 0.000141297, better than with any candidate (--always-resolve adds the best one anyway).
#        <CORNER Y R> (first in S7b)  3.6149e-05
#        <FLUSH G Y> (first in S7b)  3.29673e-05
#  [branch] Task branch at S5 (Fig. 4.5, line 10): a transition right after it, in S6b, records which branch was taken. Resolved with a transition on <FLUSH C R>, which first occurs in S6b and never at or before S5 on this path; in the final controller:
#        <CORNER G C> (first in S6b)  0
#      * <FLUSH C R> (first in S6b)  0.000198934
#      IState(m8, <FLUSH C R>, m10) = 1
#  [kept] Troublesome perceptual aliasing (Fig. 4.5, line 5): <CORNER G C> -> <Bl CORNER G C> is correct in S7b, but <CORNER G C> also occurs earlier on the path in S6b, where it is not, and robots would hold the same internal state value in both. Left as it is: without a new transition P(reach Tb) = 3.37425e-05, better than with any candidate (--always-resolve adds the best one anyway).
#        <CORNER Y R> (first in S7b)  8.88792e-06
#        <FLUSH G Y> (first in S7b)  8.20648e-06
format: mrsc/1
name: "Construction Task 2"
robots: 8
world:
  unlisted: stay
  states:
    S1:
      observe:
        "<CORNER G R>": 23/600
        "<CORNER R G>": 0.33
        "<CORNER R R>": 23/600
        "<FLUSH G R>": 0.295
        "<FLUSH R G>": 1/300
        "<FLUSH R R>": 0.295
      act:
        "<B CORNER R G>": {S2: 0.78, fail: 0.22}
        "<C LEFT FLUSH G R>": {fail: 1}
    S2:
      observe:
        "<CORNER B G>": 0.02875
        "<CORNER G R>": 0.02875
        "<CORNER R B>": 0.02875
        "<CORNER R R>": 0.02875
        "<FLUSH B G>": 0.22125
        "<FLUSH G R>": 0.22125
        "<FLUSH R B>": 0.22125
        "<FLUSH R R>": 0.22125
      act:
        "<G RIGHT FLUSH R B>": {S3A: 0.985, fail: 0.015}
        "<Y LEFT FLUSH B G>": {S3B: 0.985, fail: 0.015}
        "<C LEFT FLUSH G R>": {fail: 1}
    S3A:
      observe:
        "<CORNER B G>": 0.023
        "<CORNER G B>": 0.198
        "<CORNER G R>": 0.023
        "<CORNER R G>": 0.023
        "<CORNER R R>": 0.023
        "<FLUSH B G>": 0.177
        "<FLUSH G B>": 0.002
        "<FLUSH G R>": 0.177
        "<FLUSH R G>": 0.177
        "<FLUSH R R>": 0.177
      act:
        "<B CORNER R G>": {fail: 1}
        "<Y LEFT FLUSH B G>": {S4A: 0.985, fail: 0.015}
        "<C LEFT FLUSH G R>": {fail: 1}
        "<Y CORNER G B>": {fail: 1}
    S3B:
      observe:
        "<CORNER B Y>": 0.198
        "<CORNER G R>": 0.023
        "<CORNER R B>": 0.023
        "<CORNER R R>": 0.023
        "<CORNER Y G>": 0.023
        "<FLUSH B Y>": 0.002
        "<FLUSH G R>": 0.177
        "<FLUSH R B>": 0.177
        "<FLUSH R R>": 0.177
        "<FLUSH Y G>": 0.177
      act:
        "<G RIGHT FLUSH R B>": {S4A: 0.985, fail: 0.015}
        "<R CORNER B Y>": {S4B: 0.78, fail: 0.22}
        "<C LEFT FLUSH G R>": {fail: 1}
    S4A:
      observe:
        "<CORNER B Y>": 0.165
        "<CORNER G B>": 0.165
        "<CORNER G R>": 23/1200
        "<CORNER R G>": 23/1200
        "<CORNER R R>": 23/1200
        "<CORNER Y G>": 23/1200
        "<FLUSH B Y>": 1/600
        "<FLUSH G B>": 1/600
        "<FLUSH G R>": 0.1475
        "<FLUSH R G>": 0.1475
        "<FLUSH R R>": 0.1475
        "<FLUSH Y G>": 0.1475
      act:
        "<B CORNER R G>": {fail: 1}
        "<R CORNER B Y>": {S5: 0.78, fail: 0.22}
        "<C LEFT FLUSH G R>": {fail: 1}
        "<Y CORNER G B>": {fail: 1}
    S4B:
      observe:
        "<CORNER B R>": 23/1200
        "<CORNER G R>": 23/1200
        "<CORNER R B>": 23/1200
        "<CORNER R R>": 23/1200
        "<CORNER R Y>": 23/1200
        "<CORNER Y G>": 23/1200
        "<FLUSH B R>": 0.1475
        "<FLUSH G R>": 0.1475
        "<FLUSH R B>": 0.1475
        "<FLUSH R R>": 0.1475
        "<FLUSH R Y>": 0.1475
        "<FLUSH Y G>": 0.1475
      act:
        "<G RIGHT FLUSH R B>": {S5: 0.985, fail: 0.015}
        "<B LEFT FLUSH R Y>": {fail: 1}
        "<C LEFT FLUSH G R>": {fail: 1}
        "<Y RIGHT FLUSH B R>": {fail: 1}
    S5:
      observe:
        "<CORNER B R>": 23/1400
        "<CORNER G B>": 99/700
        "<CORNER G R>": 23/1400
        "<CORNER R G>": 23/1400
        "<CORNER R R>": 23/1400
        "<CORNER R Y>": 23/1400
        "<CORNER Y G>": 23/1400
        "<FLUSH B R>": 177/1400
        "<FLUSH G B>": 1/700
        "<FLUSH G R>": 177/1400
        "<FLUSH R G>": 177/1400
        "<FLUSH R R>": 177/1400
        "<FLUSH R Y>": 177/1400
        "<FLUSH Y G>": 177/1400
      act:
        "<B CORNER R G>": {fail: 1}
        "<B LEFT FLUSH R Y>": {S6a: 0.985, fail: 0.015}
        "<C LEFT FLUSH G R>": {S6b: 0.985, fail: 0.015}
        "<Y RIGHT FLUSH B R>": {fail: 1}
        "<Y CORNER G B>": {fail: 1}
    S6a:
      observe:
        "<CORNER B R>": 0.014375
        "<CORNER B Y>": 0.014375
        "<CORNER G B>": 0.12375
        "<CORNER G R>": 0.014375
        "<CORNER R B>": 0.12375
        "<CORNER R G>": 0.014375
        "<CORNER R R>": 0.014375
        "<CORNER Y G>": 0.014375
        "<FLUSH B R>": 0.110625
        "<FLUSH B Y>": 0.110625
        "<FLUSH G B>": 0.00125
        "<FLUSH G R>": 0.110625
        "<FLUSH R B>": 0.00125
        "<FLUSH R G>": 0.110625
        "<FLUSH R R>": 0.110625
        "<FLUSH Y G>": 0.110625
      act:
        "<B CORNER R G>": {fail: 1}
        "<G RIGHT FLUSH R B>": {fail: 1}
        "<R CORNER B Y>": {fail: 1}
        "<C LEFT FLUSH G R>": {fail: 1}
        "<Y RIGHT FLUSH B R>": {S7a: 0.985, fail: 0.015}
        "<Y CORNER G B>": {S7a: 0.78, fail: 0.22}
    S7a:
      observe:
        "<CORNER B Y>": 0.014375
        "<CORNER G R>": 0.014375
        "<CORNER G Y>": 0.014375
        "<CORNER R B>": 0.12375
        "<CORNER R G>": 0.014375
        "<CORNER R R>": 0.014375
        "<CORNER Y G>": 0.014375
        "<CORNER Y R>": 0.12375
        "<FLUSH B Y>": 0.110625
        "<FLUSH G R>": 0.110625
        "<FLUSH G Y>": 0.110625
        "<FLUSH R B>": 0.00125
        "<FLUSH R G>": 0.110625
        "<FLUSH R R>": 0.110625
        "<FLUSH Y G>": 0.110625
        "<FLUSH Y R>": 0.00125
      act:
        "<B CORNER R G>": {fail: 1}
        "<G RIGHT FLUSH R B>": {fail: 1}
        "<R CORNER B Y>": {fail: 1}
        "<C LEFT FLUSH G R>": {fail: 1}
        "<R RIGHT FLUSH G Y>": {Ta: 0.985, fail: 0.015}
    S6b:
      observe:
        "<CORNER B R>": 0.014375
        "<CORNER C R>": 0.014375
        "<CORNER G B>": 0.12375
        "<CORNER G C>": 0.12375
        "<CORNER R G>": 0.014375
        "<CORNER R R>": 0.014375
        "<CORNER R Y>": 0.014375
        "<CORNER Y G>": 0.014375
        "<FLUSH B R>": 0.110625
        "<FLUSH C R>": 0.110625
        "<FLUSH G B>": 0.00125
        "<FLUSH G C>": 0.00125
        "<FLUSH R G>": 0.110625
        "<FLUSH R R>": 0.110625
        "<FLUSH R Y>": 0.110625
        "<FLUSH Y G>": 0.110625
      act:
        "<B CORNER R G>": {fail: 1}
        "<B LEFT FLUSH R Y>": {fail: 1}
        "<Y RIGHT FLUSH B R>": {S7b: 0.985, fail: 0.015}
        "<Y CORNER G B>": {S7b: 0.78, fail: 0.22}
        "<Bl CORNER G C>": {fail: 1}
    S7b:
      observe:
        "<CORNER C R>": 0.014375
        "<CORNER G C>": 0.12375
        "<CORNER G Y>": 0.014375
        "<CORNER R G>": 0.014375
        "<CORNER R R>": 0.014375
        "<CORNER R Y>": 0.014375
        "<CORNER Y G>": 0.014375
        "<CORNER Y R>": 0.12375
        "<FLUSH C R>": 0.110625
        "<FLUSH G C>": 0.00125
        "<FLUSH G Y>": 0.110625
        "<FLUSH R G>": 0.110625
        "<FLUSH R R>": 0.110625
        "<FLUSH R Y>": 0.110625
        "<FLUSH Y G>": 0.110625
        "<FLUSH Y R>": 0.00125
      act:
        "<B CORNER R G>": {fail: 1}
        "<B LEFT FLUSH R Y>": {fail: 1}
        "<R RIGHT FLUSH G Y>": {fail: 1}
        "<Bl CORNER G C>": {Tb: 0.78, fail: 0.22}
  actions:
    "<B CORNER R G>": {trigger: "<CORNER R G>"}
    "<G RIGHT FLUSH R B>": {trigger: "<FLUSH R B>"}
    "<Y LEFT FLUSH B G>": {trigger: "<FLUSH B G>"}
    "<R CORNER B Y>": {trigger: "<CORNER B Y>"}
    "<B LEFT FLUSH R Y>": {trigger: "<FLUSH R Y>"}
    "<C LEFT FLUSH G R>": {trigger: "<FLUSH G R>"}
    "<Y RIGHT FLUSH B R>": {trigger: "<FLUSH B R>"}
    "<Y CORNER G B>": {trigger: "<CORNER G B>"}
    "<R RIGHT FLUSH G Y>": {trigger: "<FLUSH G Y>"}
    "<Bl CORNER G C>": {trigger: "<CORNER G C>"}
task:
  start: S1
  terminal: [Ta, Tb]
  edges:
    - [S1, S2]
    - [S2, S3A]
    - [S2, S3B]
    - [S3A, S4A]
    - [S3B, S4B]
    - [S4A, S5]
    - [S4B, S5]
    - [S5, S6a]
    - [S5, S6b]
    - [S6a, S7a]
    - [S6b, S7b]
    - [S7a, Ta]
    - [S7b, Tb]
controller:
  class: DAct-IS-NoComm
  initial: m0
  istate:
    - "IState(m0, <CORNER G B>, m1) = 1"
    - "IState(m1, <FLUSH R Y>, m2) = 1"
    - "IState(m2, <CORNER R B>, m3) = 1"
    - "IState(m2, <CORNER G C>, m4) = 1"
    - "IState(m4, <CORNER Y R>, m5) = 1"
    - "IState(m0, <CORNER B Y>, m6) = 1"
    - "IState(m6, <FLUSH R Y>, m7) = 1"
    - "IState(m7, <FLUSH R G>, m8) = 1"
    - "IState(m8, <CORNER R B>, m9) = 1"
    - "IState(m8, <FLUSH C R>, m10) = 1"
  act:
    - "Act(<CORNER R G>, m0, {}, <B CORNER R G>) = 1"
    - "Act(<FLUSH R B>, m0, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH B G>, m0, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<FLUSH B G>, m1, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER B Y>, m1, {}, <R CORNER B Y>) = 1"
    - "Act(<FLUSH R Y>, m2, {}, <B LEFT FLUSH R Y>) = 1"
    - "Act(<FLUSH G R>, m2, {}, <C LEFT FLUSH G R>) = 1"
    - "Act(<CORNER G B>, m3, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, m3, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH G Y>, m3, {}, <R RIGHT FLUSH G Y>) = 1"
    - "Act(<CORNER G B>, m4, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, m4, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<CORNER G C>, m5, {}, <Bl CORNER G C>) = 1"
    - "Act(<CORNER B Y>, m6, {}, <R CORNER B Y>) = 1"
    - "Act(<FLUSH R B>, m7, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH R Y>, m8, {}, <B LEFT FLUSH R Y>) = 1"
    - "Act(<FLUSH G R>, m8, {}, <C LEFT FLUSH G R>) = 1"
    - "Act(<CORNER G B>, m9, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, m9, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH G Y>, m9, {}, <R RIGHT FLUSH G Y>) = 1"
    - "Act(<CORNER G B>, m10, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, m10, {}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<CORNER G C>, m10, {}, <Bl CORNER G C>) = 1"
