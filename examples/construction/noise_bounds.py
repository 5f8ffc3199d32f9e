#!/usr/bin/env python3
"""Guaranteed P(success) of the four Task 1 controllers when the sensing and placement noise ranges over
a +-20% band around the dissertation's values (docs/reproduction.md, "Correctness bounds under noise").

Runs `mrsc analyze MODEL --param NAME=LOW:HIGH --json` (sound bounds: interval chain, IMC relaxation,
branch and bound; docs/exact-analysis.md) for each noise parameter alone and for all four together.
The band is on the noise itself: misread_flush and misread_corner (the misreading probabilities) move
by +-20% of their value; for place_flush and place_corner the noise is the failure probability
1 - p, which moves by +-20% (0.985 -> [0.982, 0.988]; +-20% of 0.985 itself would pass 1).

usage: noise_bounds.py [MRSC] [--robots N] [--gap G] [--time-limit S]
A run stopped by the time limit before its first bounds is shown as "time limit".
"""
import json
import os
import subprocess
import sys
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
args = sys.argv[1:]
MRSC = args.pop(0) if args and not args[0].startswith("--") else os.path.join(ROOT, "build", "bin", "mrsc")
GAP = "1e-3"
LIMIT = "120"
ROBOTS = None
while args:
    flag = args.pop(0)
    if flag == "--gap":
        GAP = args.pop(0)
    elif flag == "--time-limit":
        LIMIT = args.pop(0)
    elif flag == "--robots":
        ROBOTS = args.pop(0)
    else:
        sys.exit("usage: noise_bounds.py [MRSC] [--robots N] [--gap G] [--time-limit S]")

CONTROLLERS = [
    ("Table 5.1 DAct-NoIS-NoComm", "task1-dact-nois-nocomm.yaml"),
    ("Table 5.2 DAct-IS-NoComm", "task1-dact-is-nocomm.yaml"),
    ("Table 5.3 DAct-NoIS-Comm", "task1-dact-nois-comm.yaml"),
    ("Table 5.4 PAct-NoIS-NoComm", "task1-pact-nois-nocomm.yaml"),
]
NOMINAL = {"misread_flush": Fraction("0.115"), "misread_corner": Fraction("0.01"), "place_flush": Fraction("0.985"),
           "place_corner": Fraction("0.78")}


def band(name):
    v = NOMINAL[name]
    if name.startswith("place_"):  # the noise is the failure probability 1 - p
        f = 1 - v
        return 1 - f * Fraction(6, 5), 1 - f * Fraction(4, 5)
    return v * Fraction(4, 5), v * Fraction(6, 5)


def text(q):
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def analyze(model, names):
    cmd = [MRSC, "analyze", model, "--json", "--bound-gap", GAP, "--time-limit", LIMIT] + (["--robots", ROBOTS] if ROBOTS else [])
    for n in names:
        lo, hi = band(n)
        cmd += ["--param", f"{n}={text(lo)}:{text(hi)}"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode == 3 and "time limit" in out.stderr:
        return None
    if out.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {out.returncode}\n{out.stderr}")
    return json.loads(out.stdout)


def interval(b):
    if b is None:
        return "time limit"
    s = f"[{b['low']:.4g}, {b['high']:.4g}]"
    return s if b["gap_reached"] else s + "*"


rows = []
for label, file in CONTROLLERS:
    model = os.path.join(HERE, file)
    cells, widths = [], {}
    nominal = None
    for n in NOMINAL:
        j = analyze(model, [n])
        b = j["p_success_bounds"] if j else None
        nominal = j["p_success"] if j else nominal
        cells.append(interval(b))
        if b:
            widths[n] = b["high"] - b["low"]
    j = analyze(model, list(NOMINAL))
    rows.append((label, nominal, cells, interval(j["p_success_bounds"] if j else None), max(widths, key=widths.get) if widths else "-"))

robots = ROBOTS or json.loads(subprocess.run([MRSC, "analyze", os.path.join(HERE, CONTROLLERS[0][1]), "--json"], capture_output=True, text=True).stdout)["robots"]
print(f"Task 1, {robots} robots: "
      f"guaranteed P(success) with the noise in a +-20% band (gap {GAP}; * = gap not reached in {LIMIT} s, still sound)")
print("  bands: " + ", ".join(f"{n} [{float(band(n)[0]):.4g}, {float(band(n)[1]):.4g}]" for n in NOMINAL))
print(f"  {'controller':<28} {'nominal':>9}  " + "  ".join(f"{n:<20}" for n in NOMINAL) + f"  {'all four':<20}  most sensitive to")
for label, nominal, cells, together, worst in rows:
    print(f"  {label:<28} {nominal if nominal is not None else float('nan'):>9.4g}  " + "  ".join(f"{c:<20}" for c in cells) + f"  {together:<20}  {worst}")
