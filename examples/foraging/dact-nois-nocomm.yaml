# DAct-NoIS-NoComm for the multi-foraging task (Section 5.2.3.1): the internal-state controller's
# rules with the internal state removed (docs/foraging.md).
# The world and the task are those of task.yaml (every CHOICE explained in docs/foraging.md).
format: mrsc/1
name: "Multi-foraging task allocation, DAct-NoIS-NoComm"
# CHOICE: N = 10 robots, so that every share of the task is whole robots (the text has 40; the
# exact chain at N = 10 is small, Monte Carlo runs N = 40: mrsc curves --robots 40).
robots: 10
world:
  kind: population
  roles: [Red, Green, Blue, Cyan, Yellow, Purple]     # the puck types (Section 5.2.1)
  # CHOICE: a robot sees 9 of the other robots per round, drawn uniformly, and not itself (it knows
  # its own role): at N = 40, about a quarter of them, as a 12 m half-disc in a 729 m2 arena suggests
  # (Section 5.2.1.1); at N = 10, all of them.
  view: {others: 9, self: false}
  # CHOICE: observations discretise the shares seen (Eq. 5.2) into these predicates, tried in order;
  # a robot observes the first that holds. The text gives no symbols. Shares are of the 9 robots
  # seen, so "6/9" of the others with Red is 7 Red robots of 10 for a Red robot itself.
  observations:
    "<Red: R70 Y30>":        {self: Red, Red: "= 6/9", Yellow: "= 3/9"}
    "<Red: R70 B30>":        {self: Red, Red: "= 6/9", Blue: "= 3/9"}
    "<Red: over 70% red>":   {self: Red, Red: "> 6/9"}
    "<Red: purple short>":   {self: Red, Purple: "< 4/9"}
    "<Red: cyan short>":     {self: Red, Cyan: "< 2/9"}
    "<Red: other>":          {self: Red}
    "<Yellow: R70 Y30>":     {self: Yellow, Red: "= 7/9", Yellow: "= 2/9"}
    "<Yellow: C20 Y40 P40>": {self: Yellow, Cyan: "= 2/9", Yellow: "= 3/9", Purple: "= 4/9"}
    "<Yellow: over 30% yellow>": {self: Yellow, Yellow: ">= 3/9", Red: "> 0%"}
    "<Yellow: over 40%, purple short>": {self: Yellow, Yellow: ">= 4/9", Purple: "< 4/9"}
    "<Yellow: over 40%>":    {self: Yellow, Yellow: ">= 4/9"}
    "<Yellow: other>":       {self: Yellow}
    "<Blue: R70 B30>":       {self: Blue, Red: "= 7/9", Blue: "= 2/9"}
    "<Blue: under 70% red>": {self: Blue, Red: "< 7/9"}
    "<Blue: other>":         {self: Blue}
    "<Purple: C20 Y40 P40>": {self: Purple, Cyan: "= 2/9", Yellow: "= 4/9", Purple: "= 3/9"}
    "<Purple: over 40%, cyan short>": {self: Purple, Purple: ">= 4/9", Cyan: "< 2/9"}
    "<Purple: over 40%>":    {self: Purple, Purple: ">= 4/9"}
    "<Purple: other>":       {self: Purple}
    "<Cyan: C20 Y40 P40>":   {self: Cyan, Cyan: "= 1/9", Yellow: "= 4/9", Purple: "= 4/9"}
    "<Cyan: over 20%, purple short>": {self: Cyan, Cyan: ">= 2/9", Purple: "< 4/9"}
    "<Cyan: over 20%>":      {self: Cyan, Cyan: ">= 2/9"}
    "<Cyan: other>":         {self: Cyan}
    "<Green>":               {self: Green}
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
controller:
  class: DAct-NoIS-NoComm
  act:
    # The DAct-IS-NoComm rules with the internal state removed, in stage order: a robot does what the
    # earliest stage would do on what it sees (the first matching rule fires).
    - "Act(<Red: over 70% red>, *, {}, <R_Yellow>)"
    - "Act(<Yellow: over 30% yellow>, *, {}, <R_Red>)"
    - "Act(<Yellow: R70 Y30>, *, {}, <R_Blue>)"
    - "Act(<Yellow: over 30% yellow>, *, {}, <R_Blue>)"
    - "Act(<Yellow: other>, *, {}, <R_Blue>)"
    - "Act(<Red: over 70% red>, *, {}, <R_Blue>)"
    - "Act(<Blue: under 70% red>, *, {}, <R_Red>)"
    - "Act(<Blue: R70 B30>, *, {}, <R_Yellow>)"
    - "Act(<Blue: under 70% red>, *, {}, <R_Yellow>)"
    - "Act(<Blue: other>, *, {}, <R_Yellow>)"
    - "Act(<Red: over 70% red>, *, {}, <R_Yellow>)"
    - "Act(<Red: R70 Y30>, *, {}, <R_Purple>)"
    - "Act(<Red: purple short>, *, {}, <R_Purple>)"
    - "Act(<Red: cyan short>, *, {}, <R_Cyan>)"
    - "Act(<Red: other>, *, {}, <R_Yellow>)"
    - "Act(<Purple: over 40%, cyan short>, *, {}, <R_Cyan>)"
    - "Act(<Purple: over 40%>, *, {}, <R_Yellow>)"
    - "Act(<Cyan: over 20%, purple short>, *, {}, <R_Purple>)"
    - "Act(<Cyan: over 20%>, *, {}, <R_Yellow>)"
    - "Act(<Yellow: over 40%, purple short>, *, {}, <R_Purple>)"
    - "Act(<Yellow: over 40%>, *, {}, <R_Cyan>)"
    - "Act(<Cyan: C20 Y40 P40>, *, {}, <R_Green>)"
    - "Act(<Cyan: other>, *, {}, <R_Green>)"
    - "Act(<Cyan: over 20%>, *, {}, <R_Green>)"
    - "Act(<Cyan: over 20%, purple short>, *, {}, <R_Green>)"
