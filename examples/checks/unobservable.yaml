# A task state whose observation set is a subset of another's (Section 4.2.4.2): S0 can give <p> or
# <q>, S1 can give those and <r>. S0 is fundamentally unobservable; the distance between them is 1/2.
format: mrsc/1
name: "Unobservable state"
robots: 2
world:
  states:
    S0:
      observe: {"<p>": 1/2, "<q>": 1/2}
      act: {"<a>": {S1: 1}}
    S1:
      observe: {"<p>": 1/4, "<q>": 1/4, "<r>": 1/2}
      act: {"<b>": {S2: 1}}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
