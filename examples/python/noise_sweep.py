#!/usr/bin/env python3
# Construction Task 1: P(success) of the four controllers against the probability that a FLUSH site is
# misread as its CORNER twin, by the exact analysis, with Monte Carlo points and their 95% intervals.
"""Noise sweep of Construction Task 1 (docs/reproduction.md, examples/construction/).

    PYTHONPATH=build/python python3 examples/python/noise_sweep.py [--out noise_sweep.png] [--quick]

Each point builds the model from the layout task1.yaml with `flush_as_corner` set (as `mrsc construction
task1.yaml --controller ...` would from a layout with that noise), then runs `mrsc.analyze` (the exact
chain, 8 robots). A few values also get `mrsc.simulate` estimates with their intervals, which must cover
the exact curve. MRSC_EXAMPLE_QUICK=1 or --quick: a tiny grid (the smoke test).
"""

import argparse
import os
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import mrsc  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CONSTRUCTION = os.path.join(HERE, "..", "construction")
CONTROLLERS = ["dact-nois-nocomm", "pact-nois-nocomm", "dact-nois-comm", "dact-is-nocomm"]


def model(controller, q):
    return mrsc.load_construction(os.path.join(CONSTRUCTION, "task1.yaml"),
                                  controller=os.path.join(CONSTRUCTION, "controllers", f"task1-{controller}.yaml"),
                                  noise={"flush_as_corner": q})


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="noise_sweep.png")
    ap.add_argument("--quick", action="store_true", default=os.environ.get("MRSC_EXAMPLE_QUICK") == "1")
    args = ap.parse_args()

    grid = [Fraction(k, 40) for k in range(0, 13)]           # 0 .. 0.3, the layout's is 0.115
    mc_points = [Fraction(1, 20), Fraction(23, 200), Fraction(1, 4)]
    trials = 20000
    if args.quick:
        grid, mc_points, trials = [Fraction(0), Fraction(23, 200)], [Fraction(23, 200)], 500

    fig, ax = plt.subplots(figsize=(8, 5))
    for i, controller in enumerate(CONTROLLERS):
        colour = f"C{i}"
        exact = [mrsc.analyze(model(controller, q)).p_success for q in grid]
        exact_at = dict(zip(grid, exact))
        ax.plot([float(q) for q in grid], exact, "-", color=colour, label=f"{controller} (exact)")
        for q in mc_points:
            s = mrsc.simulate(model(controller, q), trials=trials, seed=1).p_success
            if s["estimate"] > 0:
                ax.errorbar([float(q)], [s["estimate"]], yerr=[[s["estimate"] - s["low"]], [s["high"] - s["estimate"]]],
                            fmt="o", color=colour, capsize=3)
            else:  # no success in the trials: only the interval's upper end says something
                ax.plot([float(q)], [s["high"]], "v", color=colour)
            print(f"{controller:18s} q={float(q):.3f}  exact {exact_at.get(q, mrsc.analyze(model(controller, q)).p_success):.6g}  "
                  f"MC {s['estimate']:.6g} [{s['low']:.6g}, {s['high']:.6g}]")
    ax.axvline(0.115, color="grey", lw=0.8, ls=":")
    ax.text(0.117, 0.5, "layout's 0.115", rotation=90, transform=ax.get_xaxis_transform(), color="grey", fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel("P(a FLUSH site is read as its CORNER twin)")
    ax.set_ylabel("P(success), 8 robots")
    ax.set_title("Construction Task 1: P(success) against misreading\n"
                 "lines: exact; points: Monte Carlo, 95% intervals (▼: upper end, no success seen)", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
