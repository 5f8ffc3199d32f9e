# A world whose interference graph (Eq. 4.1) is a known 6-vertex graph with chromatic number 3 on
# which the greedy smallest-last colouring uses 4 messages: `mrsc color` reports greedy 4, exact 3.
# State Sk has a unique observation <uk> (X_c) and an action observation <ak> that also occurs in
# its neighbours in the graph, so <uk> guards <ak> and two neighbours' <u> must get different messages.
format: mrsc/1
name: "Known interference graph"
robots: 2
world:
  states:
    S0:
      observe: {"<u0>": 1/2, "<a0>": 1/4, "<a2>": 1/12, "<a3>": 1/12, "<a4>": 1/12}
      act: {"<do0>": {S1: 1}}
    S1:
      observe: {"<u1>": 1/2, "<a1>": 1/4, "<a3>": 1/12, "<a4>": 1/12, "<a5>": 1/12}
      act: {"<do1>": {S2: 1}}
    S2:
      observe: {"<u2>": 1/2, "<a2>": 1/4, "<a0>": 1/16, "<a3>": 1/16, "<a4>": 1/16, "<a5>": 1/16}
      act: {"<do2>": {S3: 1}}
    S3:
      observe: {"<u3>": 1/2, "<a3>": 1/4, "<a0>": 1/16, "<a1>": 1/16, "<a2>": 1/16, "<a5>": 1/16}
      act: {"<do3>": {S4: 1}}
    S4:
      observe: {"<u4>": 1/2, "<a4>": 1/4, "<a0>": 1/12, "<a1>": 1/12, "<a2>": 1/12}
      act: {"<do4>": {S5: 1}}
    S5:
      observe: {"<u5>": 1/2, "<a5>": 1/4, "<a1>": 1/12, "<a2>": 1/12, "<a3>": 1/12}
      act: {"<do5>": {T: 1}}
  actions:
    "<do0>": {trigger: "<a0>"}
    "<do1>": {trigger: "<a1>"}
    "<do2>": {trigger: "<a2>"}
    "<do3>": {trigger: "<a3>"}
    "<do4>": {trigger: "<a4>"}
    "<do5>": {trigger: "<a5>"}
task:
  start: S0
  terminal: [T]
  edges: [[S0, S1], [S1, S2], [S2, S3], [S3, S4], [S4, S5], [S5, T]]
