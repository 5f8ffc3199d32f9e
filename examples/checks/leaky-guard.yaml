# An internal-state guard that does not separate the aliased states: <y> (only in S0) moves a robot to
# m1, and <b> on <x> needs m1, but <a> leaves the task in S0 half the time, so a robot can be in m1
# while the task is still in S0. `mrsc check` warns, naming m1 and S0 (decided on the exact chain).
format: mrsc/1
name: "Leaky internal-state guard"
robots: 1
world:
  unlisted: fail
  states:
    S0:
      observe: {"<y>": 0.5, "<x>": 0.5}
      act:
        "<a>": {S1: 0.5, stay: 0.5}
    S1:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act:
        "<b>": {S2: 1}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
controller:
  class: DAct-IS-NoComm
  istate:
    - "IState(m0, <y>, m1) = 1"
  act:
    - "Act(<y>, *, {}, <a>) = 1"
    - "Act(<x>, m1, {}, <b>) = 1"
