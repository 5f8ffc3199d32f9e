# The aliasing example of docs/semantics.md (stateless controller) with two named parameters: how
# often S0 shows <x> (alias) and how often the move along S1 -> S2 works (place). analyze
# --parametric alias place gives P(success) as a rational function of both (docs/exact-analysis.md).
format: mrsc/1
name: "Aliasing example, noisy, parametric"
robots: 2
parameters:
  alias: {value: 0.5, range: [0.1, 0.9]}
  place: {value: 0.9, range: [0.5, 0.99]}
world:
  unlisted: fail
  states:
    S0:
      observe: {"<y>": "1 - alias", "<x>": "alias"}
      act:
        "<a>": {S1: 1}
    S1:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act:
        "<b>": {S2: "place", fail: "1 - place"}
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
