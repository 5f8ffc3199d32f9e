# Synthesized by `mrsc synth task2-world.yaml --method pact-nois-nocomm --optimizer ga` (docs/synthesis.md), 8 robots, evaluator: exact chain.
# 302 evaluations. Decisions:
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
#  [population] Fig. 4.7, step 2: 20 chromosomes of 10 probabilities each (one per baseline Act rule, on a grid of 0.0001), the first the deterministic baseline (all 1, fitness 5.5241e-05), the others uniform on (0, 1]. Fitness: P(success). Each generation keeps 4 elite, adds 8 one-gene mutants and 8 one-point crossovers of elites.
#  [optimum] Best chromosome (0.3226, 0.9723, 0.4387, 0.7029, 0.9702, 0.0722, 0.0142, 0.3823, 0.8976, 0.9005): P(success) = 0.0602154, E[rounds] = 3.53316 (baseline fitness 5.5241e-05). The final population's best five:
#      * (0.3226, 0.9723, 0.4387, 0.7029, 0.9702, 0.0722, 0.0142, 0.3823, 0.8976, 0.9005)  0.0602154
#        (0.3226, 0.9723, 0.4387, 0.7029, 0.9702, 0.0722, 0.0142, 0.3823, 0.8976, 0.7488)  0.0601518
#        (0.3226, 0.9723, 0.4387, 0.7029, 0.9132, 0.0722, 0.0142, 0.3823, 0.8976, 0.7488)  0.0589686
#        (0.3226, 0.9723, 0.4387, 0.7029, 0.9702, 0.0722, 0.0142, 0.3168, 0.8976, 0.7488)  0.0586716
#        (0.3226, 0.9723, 0.4387, 0.7029, 0.8987, 0.0722, 0.0142, 0.3823, 0.8976, 0.7488)  0.0586531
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
  class: PAct-NoIS-NoComm
  initial: m0
  act:
    - "Act(<CORNER R G>, *, {}, <B CORNER R G>) = 0.3226"
    - "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 0.9723"
    - "Act(<FLUSH B G>, *, {}, <Y LEFT FLUSH B G>) = 0.4387"
    - "Act(<CORNER B Y>, *, {}, <R CORNER B Y>) = 0.7029"
    - "Act(<FLUSH R Y>, *, {}, <B LEFT FLUSH R Y>) = 0.9702"
    - "Act(<FLUSH G R>, *, {}, <C LEFT FLUSH G R>) = 0.0722"
    - "Act(<CORNER G B>, *, {}, <Y CORNER G B>) = 0.0142"
    - "Act(<FLUSH B R>, *, {}, <Y RIGHT FLUSH B R>) = 0.3823"
    - "Act(<FLUSH G Y>, *, {}, <R RIGHT FLUSH G Y>) = 0.8976"
    - "Act(<CORNER G C>, *, {}, <Bl CORNER G C>) = 0.9005"
