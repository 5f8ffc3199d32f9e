# Synthesized by `mrsc synth task1-world.yaml --method dact-nois-comm --noise-floor 0.06` (docs/synthesis.md), 8 robots, evaluator: exact chain.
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
#  [no-message] No message needed in S1, S2, S4: their pairs fire in no state where they are wrong (X_m = {}).
#  [message] S3 needs a message (Fig. 4.6, line 12): its pairs <FLUSH B R> -> <R LEFT FLUSH B R> can also fire in S1, S2, where they are not correct. X_m = {<FLUSH Y B>, <FLUSH G Y>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <FLUSH G Y>  0.0125233
#        <FLUSH Y B>  0.0124034
#        no message  6.39258e-05
#  [message] S5 needs a message (Fig. 4.6, line 12): its pairs <FLUSH R G> -> <C LEFT FLUSH R G> can also fire in S2, S3, S4, where they are not correct. X_m = {<FLUSH B G>, <FLUSH G R>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <FLUSH B G>  0.0125233
#        <FLUSH G R>  0.0122161
#        no message  8.78122e-05
#  [message] S6 needs a message (Fig. 4.6, line 12): its pairs <FLUSH B G> -> <Y LEFT FLUSH B G> can also fire in S5, where they are not correct. X_m = {<CORNER R C>, <FLUSH C G>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <CORNER R C>  0.0125233
#        <FLUSH C G>  0.0125233
#        no message  0.00468156
#  [message] S7 needs a message (Fig. 4.6, line 12): its pairs <CORNER R C> -> <G CORNER R C> can also fire in S6, where they are not correct. X_m = {<CORNER B Y>, <FLUSH Y G>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <CORNER B Y>  0.0125233
#        <FLUSH Y G>  0.0125233
#        no message  0.00391525
#  [message] S8 needs a message (Fig. 4.6, line 12): its pairs <FLUSH Y B> -> <B LEFT FLUSH Y B> can also fire in S3, S4, S5, S6, S7, where they are not correct. X_m = {<CORNER R G>, <FLUSH G C>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#        <CORNER R G>  0.0125233
#      * <FLUSH G C>  0.0198588
#        no message  1.44336e-05
#  [message] S9 needs a message (Fig. 4.6, line 12): its pairs <CORNER R G> -> <Bl CORNER R G> can also fire in S8, where they are not correct. X_m = {<CORNER Y B>, <FLUSH B Y>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#        <CORNER Y B>  0.0198588
#      * <FLUSH B Y>  0.0256801
#        no message  0.00275326
#  [message] S10 needs a message (Fig. 4.6, line 12): its pairs <CORNER Y B> -> <C CORNER Y B> can also fire in S9, where they are not correct. X_m = {<FLUSH Bl G>, <FLUSH R Bl>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <FLUSH Bl G>  0.0256801
#        <FLUSH R Bl>  0.0256801
#        no message  0.00177713
#  [coloring] Eq. 4.1 interference graph over the 7 chosen observations: 16 edges; greedy smallest-last colouring with 5 messages (clique lower bound 5, optimal).
#      Comm(<FLUSH G Y>, c0) = 1
#      Comm(<FLUSH B G>, c1) = 1
#      Comm(<FLUSH B Y>, c1) = 1
#      Comm(<CORNER R C>, c2) = 1
#      Comm(<FLUSH Bl G>, c2) = 1
#      Comm(<CORNER B Y>, c3) = 1
#      Comm(<FLUSH G C>, c4) = 1
#  [act-rewrite] Fig. 4.6, lines 25-28: each state's Act rules need the message of its chosen observation; a pair that is also correct in a state without a message stays unconditioned.
#      Act(<FLUSH B R>, *, {c0}, <R LEFT FLUSH B R>) = 1
#      Act(<FLUSH R G>, *, {c1}, <C LEFT FLUSH R G>) = 1
#      Act(<FLUSH B G>, *, {c2}, <Y LEFT FLUSH B G>) = 1
#      Act(<CORNER R C>, *, {c3}, <G CORNER R C>) = 1
#      Act(<FLUSH Y B>, *, {c4}, <B LEFT FLUSH Y B>) = 1
#      Act(<CORNER R G>, *, {c1}, <Bl CORNER R G>) = 1
#      Act(<CORNER Y B>, *, {c2}, <C CORNER Y B>) = 1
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
  class: DAct-NoIS-Comm
  initial: m0
  comm:
    - "Comm(<FLUSH G Y>, c0) = 1"
    - "Comm(<FLUSH B G>, c1) = 1"
    - "Comm(<FLUSH B Y>, c1) = 1"
    - "Comm(<CORNER R C>, c2) = 1"
    - "Comm(<FLUSH Bl G>, c2) = 1"
    - "Comm(<CORNER B Y>, c3) = 1"
    - "Comm(<FLUSH G C>, c4) = 1"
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
    - "Act(<CORNER Y B>, *, {c2}, <C CORNER Y B>) = 1"
