# Layout of Construction Task 2 for `mrsc construction` (format: docs/construction.md).
# Copied from ../shared/construction/task2.yaml (the reconstruction, see its README) with the noise written out.
# Construction Task 2 of the dissertation (Fig. 5.3, Tables 5.5-5.9), reconstructed from its tables and text.
# Less certain than Task 1: the smallest seed and DAG consistent with Tables 5.6-5.9; a few published table entries are
# garbled or inconsistent (see README.md). Two terminal states; the branches after the second state re-join at S5.
# S6b -> S7b can be made by two actions (Table 5.6 and 5.7 use different ones), so it is listed twice.
format: mrsc-construction/1
name: "Construction Task 2"
robots: 8
states:
  S1: |
    .  .  .  .
    .  .  .  .
    R  .  .  .
    R  G  .  .
    .  .  .  .
  S2: |
    .  .  .  .
    .  .  .  .
    R  B  .  .
    R  G  .  .
    .  .  .  .
  S3A: |
    .  .  .  .
    G  .  .  .
    R  B  .  .
    R  G  .  .
    .  .  .  .
  S3B: |
    .  .  .  .
    .  .  .  .
    R  B  .  .
    R  G  Y  .
    .  .  .  .
  S4A: |
    .  .  .  .
    G  .  .  .
    R  B  .  .
    R  G  Y  .
    .  .  .  .
  S4B: |
    .  .  .  .
    .  .  .  .
    R  B  R  .
    R  G  Y  .
    .  .  .  .
  S5: |
    .  .  .  .
    G  .  .  .
    R  B  R  .
    R  G  Y  .
    .  .  .  .
  S6a: |
    .  .  .  .
    G  .  .  .
    R  B  R  .
    R  G  Y  B
    .  .  .  .
  S7a: |
    .  .  .  .
    G  Y  .  .
    R  B  R  .
    R  G  Y  B
    .  .  .  .
  Ta: |
    R  .  .  .
    G  Y  .  .
    R  B  R  .
    R  G  Y  B
    .  .  .  .
  S6b: |
    .  .  .  .
    G  .  .  .
    R  B  R  .
    R  G  Y  .
    C  .  .  .
  S7b: |
    .  .  .  .
    G  Y  .  .
    R  B  R  .
    R  G  Y  .
    C  .  .  .
  Tb: |
    .  .  .  .
    G  Y  .  .
    R  B  R  .
    R  G  Y  .
    C  Bl .  .
# Noise of Sections 5.1.2.3-5.1.2.4. These values are the defaults (docs/construction.md); perceive (how often
# a robot sees the structure in a round) and misread (what a placement on a misread site does) are not in the
# dissertation. `noise: off` switches misreading and failed placements off.
noise: {perceive: 1, flush_as_corner: 0.115, corner_as_flush: 0.01, flush_success: 0.985, corner_success: 0.78,
        misread: fail}
start: S1
terminal: [Ta, Tb]
edges:
  - [S1, S2, "<B CORNER R G>"]
  - [S2, S3A, "<G RIGHT FLUSH R B>"]
  - [S2, S3B, "<Y LEFT FLUSH B G>"]
  - [S3A, S4A, "<Y LEFT FLUSH B G>"]
  - [S3B, S4B, "<R CORNER B Y>"]
  - [S4A, S5, "<R CORNER B Y>"]
  - [S4B, S5, "<G RIGHT FLUSH R B>"]
  - [S5, S6a, "<B LEFT FLUSH R Y>"]
  - [S5, S6b, "<C LEFT FLUSH G R>"]
  - [S6a, S7a, "<Y RIGHT FLUSH B R>"]
  - [S6b, S7b, "<Y RIGHT FLUSH B R>"]
  - [S6b, S7b, "<Y CORNER G B>"]
  - [S7a, Ta, "<R RIGHT FLUSH G Y>"]
  - [S7b, Tb, "<Bl CORNER G C>"]
