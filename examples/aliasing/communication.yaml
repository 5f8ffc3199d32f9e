# The aliasing example resolved with communication (DAct-NoIS-Comm): a robot that sees <z> (only in
# S1) broadcasts c0, and <b> needs c0. One robot is stuck; 2/3 and 3/7 for 2 and 3 robots.
format: mrsc/1
name: "Aliasing example, communication"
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
  class: DAct-NoIS-Comm
  comm:
    - "Comm(<z>, c0) = 1"
  act:
    - "Act(<y>, *, {}, <a>) = 1"
    - "Act(<x>, *, {c0}, <b>) = 1"
