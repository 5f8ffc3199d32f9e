# The multi-foraging task of the dissertation's Section 5.2 (Fig. 5.10): the world and the task, no
# controller. Every choice the text leaves open is marked CHOICE (docs/foraging.md explains each).
format: mrsc/1
name: "Multi-foraging task allocation (Section 5.2, Fig. 5.10)"
# CHOICE: N = 10 robots, so that every share of the task is whole robots (the text has 40; the
# exact chain at N = 10 is small, Monte Carlo runs N = 40: mrsc curves --robots 40).
robots: 10
world:
  kind: population
  roles: [Red, Green, Blue, Cyan, Yellow, Purple]     # the puck types (Section 5.2.1)
  # CHOICE: a robot sees 3 of the other 9 robots, drawn uniformly (a half-disc of 12 m covers
  # about 31% of the 729 m2 arena, Section 5.2.1.1), and not itself; it knows its own role.
  view: {others: 3, self: false}
  # CHOICE: observations are the shares seen, discretised by these predicates, tried in order; a
  # robot observes the first that holds (Eq. 5.2 gives the shares; the text gives no symbols).
  observations:
    "<Red: only red>":           {self: Red, Red: "= 100%"}
    "<Red: yellow, no blue>":    {self: Red, Yellow: "> 0%", Blue: "= 0%"}
    "<Red: blue, no yellow>":    {self: Red, Blue: "> 0%", Yellow: "= 0%"}
    "<Red: other>":              {self: Red}
    "<Yellow: no blue>":         {self: Yellow, Blue: "= 0%", Cyan: "= 0%", Purple: "= 0%"}
    "<Yellow: other>":           {self: Yellow}
    "<Blue: no yellow>":         {self: Blue, Yellow: "= 0%"}
    "<Blue: other>":             {self: Blue}
    "<Cyan: no green>":          {self: Cyan, Green: "= 0%"}
    "<Cyan: other>":             {self: Cyan}
    "<Green>":                   {self: Green}
    "<Purple>":                  {self: Purple}
  # CHOICE: a switch takes effect with probability 1/4 when it is applied (a robot first delivers
  # the puck it carries); Eq. 5.3's action <R_Red> is "switch to Red".
  actions:
    "<R_Red>":    {switch: Red, p: 1/4}
    "<R_Green>":  {switch: Green, p: 1/4}
    "<R_Blue>":   {switch: Blue, p: 1/4}
    "<R_Cyan>":   {switch: Cyan, p: 1/4}
    "<R_Yellow>": {switch: Yellow, p: 1/4}
    "<R_Purple>": {switch: Purple, p: 1/4}
task:
  # Fig. 5.10 as far as the text states it: R100, R70 Y30, R70 B30, R70 Y30 again (the 2nd and 4th
  # states, Section 5.2.3.1), C20 Y40 P40 (the 5th). CHOICE: the terminal 6th state, which the
  # text does not name, uses Green, the one type not yet used: the Cyan robots move to Green.
  states:
    S1: {Red: 100%}
    S2: {Red: 70%, Yellow: 30%}
    S3: {Red: 70%, Blue: 30%}
    S4: {Red: 70%, Yellow: 30%}
    S5: {Cyan: 20%, Yellow: 40%, Purple: 40%}
    S6: {Green: 20%, Yellow: 40%, Purple: 40%}
  # CHOICE: targets are met exactly (tolerance 0); reaching another state's allocation out of order
  # is a failure; no corridors.
  start: S1
  terminal: [S6]
  edges: [[S1, S2], [S2, S3], [S3, S4], [S4, S5], [S5, S6]]
  horizon: 400        # CHOICE: "done within K rounds" and the curves' length
