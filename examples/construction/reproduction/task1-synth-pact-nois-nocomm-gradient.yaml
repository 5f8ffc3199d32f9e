# Synthesized by `mrsc synth task1-world.yaml --method pact-nois-nocomm --optimizer gradient` (docs/synthesis.md), 8 robots, evaluator: exact chain with exact gradients.
# 887 evaluations. Decisions:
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
#  [population] Maximise log P(success) over the 10 baseline Act rule probabilities in [0.0001, 1] with NLopt L-BFGS on the exact gradient (one forward and one adjoint solve per evaluation), from 5 starts: the baseline (all 1) and random points; at most 500 evaluations each.
#  [start] Best over the starts: fitness 0.0133819.
#      * start 1 (baseline): 217 evaluations, ftol reached, best at (1, 1, 0.0386157, 0.0379559, 0.00503184, 0.00303587, 0.00109828, 0.000420642, 0.000257855, 0.0001)  0.0133819
#        start 2 (random): 167 evaluations, xtol reached, best at (1, 1, 0.0386157, 0.0379559, 0.00503184, 0.00303587, 0.00109828, 0.000420642, 0.000257855, 0.0001)  0.0133819
#        start 3 (random): 166 evaluations, ftol reached, best at (1, 1, 0.0386157, 0.0379559, 0.00503184, 0.00303587, 0.00109828, 0.000420642, 0.000257855, 0.0001)  0.0133819
#        start 4 (random): 156 evaluations, xtol reached, best at (1, 1, 0.0386157, 0.0379559, 0.00503184, 0.00303587, 0.00109828, 0.000420642, 0.000257855, 0.0001)  0.0133819
#        start 5 (random): 180 evaluations, xtol reached, best at (1, 1, 0.0386157, 0.0379559, 0.00503184, 0.00303587, 0.00109828, 0.000420642, 0.000257855, 0.0001)  0.0133819
#  [rounding] Rounded to the nearest to 4 decimals (a positive probability stays at least 10^-4): fitness 0.0133819 before, 0.0132766 after.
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
  class: PAct-NoIS-NoComm
  initial: m0
  act:
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<CORNER G B>, *, {}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, *, {}, <R LEFT FLUSH B R>) = 0.0386"
    - "Act(<CORNER B R>, *, {}, <G CORNER B R>) = 0.038"
    - "Act(<FLUSH R G>, *, {}, <C LEFT FLUSH R G>) = 0.005"
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 0.003"
    - "Act(<CORNER R C>, *, {}, <G CORNER R C>) = 0.0011"
    - "Act(<FLUSH Y B>, *, {}, <B LEFT FLUSH Y B>) = 0.0004"
    - "Act(<CORNER R G>, *, {}, <Bl CORNER R G>) = 0.0003"
    - "Act(<CORNER Y B>, *, {}, <C CORNER Y B>) = 0.0001"
