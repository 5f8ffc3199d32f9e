# A controller missing the rule for one task edge: nothing does <b> in S1, so the task is stuck there.
# A second <a> in S1 does nothing (unlisted: stay). `mrsc check` reports a dead end and a stuck class
# (errors, exit 1) with the witness (S0, m0:2) -> (S1, m0:2).
format: mrsc/1
name: "Missing rule"
robots: 2
world:
  unlisted: stay
  states:
    S0:
      observe: {"<y>": 1}
      act:
        "<a>": {S1: 1}
    S1:
      observe: {"<z>": 1}
      act:
        "<b>": {S2: 1}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
controller:
  act:
    - "Act(<y>, *, {}, <a>) = 1"
