# The aliasing example resolved with internal state (DAct-IS-NoComm): <z> occurs only in S1, so a
# robot that has seen it knows S0 is done. P(success) = 1, 2/3, 3/7 for 1, 2, 3 robots.
format: mrsc/1
name: "Aliasing example, internal state"
robots: 2
world:
  unlisted: fail
  states:
    S0:
      observe: {"<y>": 0.5, "<x>": 0.5}
      act:
        "<a>": {S1: 1}
    S1:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act:
        "<b>": {S2: 1}
  actions:                 # each action is done on the observation it is relative to
    "<a>": {trigger: "<y>"}
    "<b>": {trigger: "<x>"}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
controller:
  class: DAct-IS-NoComm
  initial: m0
  istate:
    - "IState(m0, <z>, m1) = 1"
  act:
    - "Act(<y>, m0, {}, <a>) = 1"
    - "Act(<x>, m1, {}, <b>) = 1"
