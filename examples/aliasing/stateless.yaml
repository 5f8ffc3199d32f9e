# The aliasing example of docs/semantics.md with a stateless controller (DAct-NoIS-NoComm).
# <x> is correct in S1 but also occurs in S0: P(success) = 1/2 with one robot, 1/4 with two.
format: mrsc/1
name: "Aliasing example, stateless"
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
  class: DAct-NoIS-NoComm
  act:
    - "Act(<y>, *, {}, <a>) = 1"
    - "Act(<x>, *, {}, <b>) = 1"
