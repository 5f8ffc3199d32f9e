# An internal-state controller with 8 values on an 8-stage task (bench/bench_chain.cpp, docs/performance.md).
# Stage S_k shows a landmark <L_k> seen nowhere else and a shared <work>; a robot that sees <L_k> sets
# its internal state to m_k (from any value) and does stage k's action only on <work> while in m_k.
# Robots can lag behind the task, so without lumping the count vectors spread over all 8 values
# (nearly C(N + k, k) in stage k); robots remembering an older landmark act alike from then on, and lumped
# there are at most N + 1 per stage (docs/exact-analysis.md, "Lumping internal states").
# Each stage is decided by the first robot to apply its action, so P(success) = 0.9^8 for every N.
format: mrsc/1
name: "8-stage tracker, 8 internal state values"
robots: 32
world:
  unlisted: stay
  states:
    S0:
      observe: {"<L0>": 0.3, "<work>": 0.2}
      act: {"<a0>": {S1: 0.9, fail: 0.1}}
    S1:
      observe: {"<L1>": 0.3, "<work>": 0.2}
      act: {"<a1>": {S2: 0.9, fail: 0.1}}
    S2:
      observe: {"<L2>": 0.3, "<work>": 0.2}
      act: {"<a2>": {S3: 0.9, fail: 0.1}}
    S3:
      observe: {"<L3>": 0.3, "<work>": 0.2}
      act: {"<a3>": {S4: 0.9, fail: 0.1}}
    S4:
      observe: {"<L4>": 0.3, "<work>": 0.2}
      act: {"<a4>": {S5: 0.9, fail: 0.1}}
    S5:
      observe: {"<L5>": 0.3, "<work>": 0.2}
      act: {"<a5>": {S6: 0.9, fail: 0.1}}
    S6:
      observe: {"<L6>": 0.3, "<work>": 0.2}
      act: {"<a6>": {S7: 0.9, fail: 0.1}}
    S7:
      observe: {"<L7>": 0.3, "<work>": 0.2}
      act: {"<a7>": {T: 0.9, fail: 0.1}}
task:
  start: S0
  terminal: [T]
  edges: [[S0, S1], [S1, S2], [S2, S3], [S3, S4], [S4, S5], [S5, S6], [S6, S7], [S7, T]]
controller:
  istate:
    - "IState(*, <L1>, m1)"
    - "IState(*, <L2>, m2)"
    - "IState(*, <L3>, m3)"
    - "IState(*, <L4>, m4)"
    - "IState(*, <L5>, m5)"
    - "IState(*, <L6>, m6)"
    - "IState(*, <L7>, m7)"
  act:
    - "Act(<work>, m0, {}, <a0>)"
    - "Act(<work>, m1, {}, <a1>)"
    - "Act(<work>, m2, {}, <a2>)"
    - "Act(<work>, m3, {}, <a3>)"
    - "Act(<work>, m4, {}, <a4>)"
    - "Act(<work>, m5, {}, <a5>)"
    - "Act(<work>, m6, {}, <a6>)"
    - "Act(<work>, m7, {}, <a7>)"
