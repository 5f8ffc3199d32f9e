# DAct-NoIS-Comm for the multi-foraging task (Section 5.2.3.3): stateless, with messages that
# tell the robots of one round which stage the allocation is in (docs/foraging.md).
# The world and the task are those of task.yaml (every CHOICE explained in docs/foraging.md).
format: mrsc/1
name: "Multi-foraging task allocation, DAct-NoIS-Comm"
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
  class: DAct-NoIS-Comm
  comm:
    # A Blue robot announces that there is Blue: the round's robots then know the task has left
    # R70 Y30 for R70 B30 (no robot remembers it from one round to the next).
    - "Comm(<Blue: R70 B30>, c_blue)"
    - "Comm(<Blue: under 70% red>, c_blue)"
    - "Comm(<Blue: other>, c_blue)"
    # A Purple robot announces Purple: only then do Red robots leave for C20 Y40 P40.
    - "Comm(<Purple: C20 Y40 P40>, c_purple)"
    - "Comm(<Purple: over 40%, cyan short>, c_purple)"
    - "Comm(<Purple: over 40%>, c_purple)"
    - "Comm(<Purple: other>, c_purple)"
  act:
    # Towards R70 Y30: Red robots join Yellow while more than 70% forage Red; too many Yellow go
    # back, unless there is Blue, when every Yellow robot moves to Blue (towards R70 B30).
    - "Act(<Red: over 70% red>, *, {}, <R_Yellow>)"
    - "Act(<Yellow: R70 Y30>, *, {}, <R_Blue>)"
    - "Act(<Yellow: over 30% yellow>, *, {c_blue}, <R_Blue>)"
    - "Act(<Yellow: other>, *, {c_blue}, <R_Blue>)"
    - "Act(<Yellow: over 30% yellow>, *, {}, <R_Red>)"
    - "Act(<Blue: under 70% red>, *, {}, <R_Red>)"
    # Towards R70 Y30 again: the Blue robots move to Yellow.
    - "Act(<Blue: R70 B30>, *, {}, <R_Yellow>)"
    # Towards C20 Y40 P40 and G20 Y40 P40: as the internal-state controller's last two stages.
    - "Act(<Red: purple short>, *, {c_purple}, <R_Purple>)"
    - "Act(<Red: cyan short>, *, {c_purple}, <R_Cyan>)"
    - "Act(<Red: other>, *, {c_purple}, <R_Yellow>)"
    - "Act(<Purple: over 40%, cyan short>, *, {}, <R_Cyan>)"
    - "Act(<Purple: over 40%>, *, {}, <R_Yellow>)"
    - "Act(<Cyan: over 20%, purple short>, *, {}, <R_Purple>)"
    - "Act(<Cyan: over 20%>, *, {}, <R_Yellow>)"
    - "Act(<Yellow: over 40%, purple short>, *, {}, <R_Purple>)"
    - "Act(<Yellow: over 40%>, *, {}, <R_Cyan>)"
    - "Act(<Cyan: C20 Y40 P40>, *, {}, <R_Green>)"
