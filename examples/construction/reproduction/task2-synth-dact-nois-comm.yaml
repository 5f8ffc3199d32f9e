# Synthesized by `mrsc synth task2-world.yaml --method dact-nois-comm --noise-floor 0.06` (docs/synthesis.md), 8 robots, evaluator: exact chain.
# 19 evaluations. Decisions:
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
#  [no-message] No message needed in S1, S3A, S3B, S4A: their pairs fire in no state where they are wrong (X_m = {}).
#  [no-message] S2 needs a message (Fig. 4.6, line 12): its pairs <FLUSH R B> -> <G RIGHT FLUSH R B>, <FLUSH B G> -> <Y LEFT FLUSH B G> can also fire in S3B, where they are not correct. X_m = {<FLUSH B G>} (observations of the state that occur in none of those). The evaluator scores the state better without a message (--always-resolve forces one): none is used.
#        <FLUSH B G>  4.23195e-05
#      * no message  4.4782e-05
#  [message] S4B needs a message (Fig. 4.6, line 12): its pairs <FLUSH R B> -> <G RIGHT FLUSH R B> can also fire in S3B, where they are not correct. X_m = {<FLUSH R Y>, <FLUSH B R>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <FLUSH B R>  4.4782e-05
#        <FLUSH R Y>  4.4782e-05
#        no message  4.4782e-05
#  [message] S6a needs a message (Fig. 4.6, line 12): its pairs <CORNER G B> -> <Y CORNER G B>, <FLUSH B R> -> <Y RIGHT FLUSH B R> can also fire in S3A, S4A, S4B, S5, where they are not correct. X_m = {<CORNER R B>, <FLUSH B Y>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <CORNER R B>  4.4782e-05
#        <FLUSH B Y>  4.43732e-05
#        no message  4.17508e-05
#  [message] S7a needs a message (Fig. 4.6, line 12): its pairs <FLUSH G Y> -> <R RIGHT FLUSH G Y> can also fire in S7b, where they are not correct. X_m = {<FLUSH G R>, <CORNER R B>, <FLUSH B Y>} (observations of the state that occur in none of those). Chosen by the evaluator among 3 candidates and no message.
#      * <CORNER R B>  4.4782e-05
#        <FLUSH B Y>  4.44396e-05
#        <FLUSH G R>  4.35197e-05
#        no message  3.4005e-05
#  [message] S6b needs a message (Fig. 4.6, line 12): its pairs <CORNER G B> -> <Y CORNER G B>, <FLUSH B R> -> <Y RIGHT FLUSH B R> can also fire in S3A, S4A, S4B, S5, where they are not correct. X_m = {<CORNER G C>, <FLUSH C R>} (observations of the state that occur in none of those). Chosen by the evaluator among 2 candidates and no message.
#      * <CORNER G C>  4.4782e-05
#        <FLUSH C R>  4.28901e-05
#        no message  4.17508e-05
#  [no-message] S7b needs a message (Fig. 4.6, line 12): its pairs <CORNER G C> -> <Bl CORNER G C> can also fire in S6b, where they are not correct. X_m = {<FLUSH G Y>, <CORNER Y R>} (observations of the state that occur in none of those). The evaluator scores the state better without a message (--always-resolve forces one): none is used.
#        <CORNER Y R>  4.4782e-05
#        <FLUSH G Y>  4.25819e-05
#      * no message  0.00010147
#  [unobservable] S5 needs a message but X_m(S5) is empty: every observation it gives also occurs in one of S1, S2, S3A, S3B, S4A, S4B, S6a, S7a, S6b, S7b, where its actions are wrong. A DAct-NoIS-Comm controller cannot guard its actions (Section 4.2.4.2); they stay unconditioned.
#  [coloring] Eq. 4.1 interference graph over the 3 chosen observations: 3 edges; greedy smallest-last colouring with 3 messages (clique lower bound 3, optimal).
#      Comm(<FLUSH B R>, c0) = 1
#      Comm(<CORNER R B>, c1) = 1
#      Comm(<CORNER G C>, c2) = 1
#  [act-rewrite] Fig. 4.6, lines 25-28: each state's Act rules need the message of its chosen observation; a pair that is also correct in a state without a message stays unconditioned.
#      Act(<CORNER G B>, *, {c1}, <Y CORNER G B>) = 1
#      Act(<CORNER G B>, *, {c2}, <Y CORNER G B>) = 1
#      Act(<FLUSH B R>, *, {c1}, <Y RIGHT FLUSH B R>) = 1
#      Act(<FLUSH B R>, *, {c2}, <Y RIGHT FLUSH B R>) = 1
#      Act(<FLUSH G Y>, *, {c1}, <R RIGHT FLUSH G Y>) = 1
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
  class: DAct-NoIS-Comm
  initial: m0
  comm:
    - "Comm(<FLUSH B R>, c0) = 1"
    - "Comm(<CORNER R B>, c1) = 1"
    - "Comm(<CORNER G C>, c2) = 1"
  act:
    - "Act(<CORNER R G>, *, {}, <B CORNER R G>) = 1"
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1"
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 1"
    - "Act(<CORNER B Y>, *, {}, <R CORNER B Y>) = 1"
    - "Act(<FLUSH R Y>, *, {}, <B LEFT FLUSH R Y>) = 1"
    - "Act(<FLUSH G R>, *, {}, <C LEFT FLUSH G R>) = 1"
    - "Act(<CORNER G B>, *, {c1}, <Y CORNER G B>) = 1"
    - "Act(<CORNER G B>, *, {c2}, <Y CORNER G B>) = 1"
    - "Act(<FLUSH B R>, *, {c1}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH B R>, *, {c2}, <Y RIGHT FLUSH B R>) = 1"
    - "Act(<FLUSH G Y>, *, {c1}, <R RIGHT FLUSH G Y>) = 1"
    - "Act(<CORNER G C>, *, {}, <Bl CORNER G C>) = 1"
