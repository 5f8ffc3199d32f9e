# Layout of Construction Task 1 for `mrsc construction` (format: docs/construction.md).
# Copied from ../shared/construction/task1.yaml (the reconstruction, see its README) with the noise written out.
# Construction Task 1 of the dissertation (Fig. 5.2, Tables 5.1-5.4), reconstructed from its tables and text.
# The figure itself is lost; this sequence satisfies every table entry and every visibility claim of Section 5.1.3.1.
# Grid: every state is drawn in the same frame (north up); '.' is an empty cell; colours R G B Y C Bl.
# Each edge names the one action that makes it (Table 5.1).
format: mrsc-construction/1
name: "Construction Task 1"
robots: 8
states:
  S1: |
    .  .  .  .
    .  R  B  .
    .  .  .  .
  S2: |
    .  G  .  .
    .  R  B  .
    .  .  .  .
  S3: |
    .  G  Y  .
    .  R  B  .
    .  .  .  .
  S4: |
    .  G  Y  .
    .  R  B  .
    .  R  .  .
  S5: |
    .  G  Y  .
    .  R  B  .
    .  R  G  .
  S6: |
    C  G  Y  .
    .  R  B  .
    .  R  G  .
  S7: |
    C  G  Y  .
    .  R  B  .
    .  R  G  Y
  S8: |
    C  G  Y  .
    G  R  B  .
    .  R  G  Y
  S9: |
    C  G  Y  .
    G  R  B  B
    .  R  G  Y
  S10: |
    C  G  Y  .
    G  R  B  B
    Bl R  G  Y
  S11: |
    C  G  Y  C
    G  R  B  B
    Bl R  G  Y
# Noise of Sections 5.1.2.3-5.1.2.4. These values are the defaults (docs/construction.md); perceive (how often
# a robot sees the structure in a round) and misread (what a placement on a misread site does) are not in the
# dissertation. `noise: off` switches misreading and failed placements off.
noise: {perceive: 1, flush_as_corner: 0.115, corner_as_flush: 0.01, flush_success: 0.985, corner_success: 0.78,
        misread: fail}
start: S1
terminal: [S11]
edges:
  - [S1, S2, "<G RIGHT FLUSH R B>"]
  - [S2, S3, "<Y CORNER G B>"]
  - [S3, S4, "<R LEFT FLUSH B R>"]
  - [S4, S5, "<G CORNER B R>"]
  - [S5, S6, "<C LEFT FLUSH R G>"]
  - [S6, S7, "<Y LEFT FLUSH B G>"]
  - [S7, S8, "<G CORNER R C>"]
  - [S8, S9, "<B LEFT FLUSH Y B>"]
  - [S9, S10, "<Bl CORNER R G>"]
  - [S10, S11, "<C CORNER Y B>"]
