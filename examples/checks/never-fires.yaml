# Rules that can never fire, one per reason: p = 0, shadowed by an earlier rule with p = 1, an internal
# state that is never reached, a message never sent where the observation occurs, too few robots.
format: mrsc/1
name: "Rules that never fire"
robots: 2
world:
  unlisted: stay
  states:
    S0:
      observe: {"<y>": 0.5, "<x>": 0.5}
      act:
        "<a>": {S1: 1}
    S1:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act:
        "<b>": {S2: 1}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
controller:
  istate:
    - "IState(m5, <z>, m6) = 1"        # m5 is never reached: this rule never fires
  comm:
    - "Comm(<y>, c0) = 1"              # c0 only in S0
    - "Comm(<z>, c1) = 1"
    - "Comm(<z>, c2) = 1"              # shadowed by the rule above
  act:
    - "Act(<y>, *, {}, <a>) = 1"
    - "Act(<y>, *, {}, <b>) = 1"       # shadowed by the rule above
    - "Act(<x>, *, {}, <a>) = 0"       # p = 0
    - "Act(<x>, m6, {}, <b>) = 1"      # m6 is never reached
    - "Act(<z>, *, {c0}, <b>) = 1"     # c0 is never sent where <z> occurs (S1)
    - "Act(<x>, *, {c1, c0}, <b>) = 1" # c0 and c1 never in one state
    - "Act(<x>, *, {c1}, <b>) = 1"
