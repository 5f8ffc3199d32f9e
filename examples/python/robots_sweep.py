#!/usr/bin/env python3
# Construction Task 1: P(success) of the four controllers for N = 1..16 robots, exact where the chain
# solves in seconds and by Monte Carlo (with 95% intervals) where it does not.
"""Robots sweep of Construction Task 1 (examples/construction/task1-*.yaml).

    PYTHONPATH=build/python python3 examples/python/robots_sweep.py [--out robots_sweep.png] [--quick]

The exact analysis (`mrsc.analyze`) of the internal-state controller grows with N (about 43 000 chain
states at 12 robots, 169 000 at 16, over a minute): past --exact-up-to (12) it is estimated with
`mrsc.simulate` instead, with its interval. MRSC_EXAMPLE_QUICK=1 or --quick: N = 1..3 (the smoke test).
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import mrsc  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CONSTRUCTION = os.path.join(HERE, "..", "construction")
CONTROLLERS = ["dact-nois-nocomm", "pact-nois-nocomm", "dact-nois-comm", "dact-is-nocomm"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="robots_sweep.png")
    ap.add_argument("--quick", action="store_true", default=os.environ.get("MRSC_EXAMPLE_QUICK") == "1")
    ap.add_argument("--exact-up-to", type=int, default=12, help="the internal-state controller: exact for N up to this")
    args = ap.parse_args()
    robots = range(1, 4) if args.quick else range(1, 17)
    trials = 500 if args.quick else 20000

    fig, ax = plt.subplots(figsize=(8, 5))
    for i, controller in enumerate(CONTROLLERS):
        model = mrsc.load(os.path.join(CONSTRUCTION, f"task1-{controller}.yaml"))
        exact_n, exact_p, mc_n, mc_p, mc_err = [], [], [], [], [[], []]
        for n in robots:
            if controller.startswith("dact-is") and n > args.exact_up_to:
                s = mrsc.simulate(model.with_robots(n), trials=trials, seed=1).p_success
                mc_n.append(n)
                mc_p.append(s["estimate"])
                mc_err[0].append(s["estimate"] - s["low"])
                mc_err[1].append(s["high"] - s["estimate"])
                print(f"{controller:18s} N={n:2d}  MC {s['estimate']:.6g} [{s['low']:.6g}, {s['high']:.6g}]")
            else:
                p = mrsc.analyze(model.with_robots(n)).p_success
                exact_n.append(n)
                exact_p.append(p)
                print(f"{controller:18s} N={n:2d}  exact {p:.6g}")
        # A log scale cannot show 0 (the communicating controller needs two robots): named in the legend.
        zero = [n for n, p in zip(exact_n, exact_p) if p == 0]
        label = f"{controller} (exact)" + (f", 0 at N = {', '.join(map(str, zero))}" if zero else "")
        shown = [(n, p) for n, p in zip(exact_n, exact_p) if p > 0]
        ax.plot([n for n, _ in shown], [p for _, p in shown], "o-", color=f"C{i}", ms=3, label=label)
        if mc_n:
            ax.errorbar(mc_n, mc_p, yerr=mc_err, fmt="s", color=f"C{i}", capsize=3, ms=3, label=f"{controller} (Monte Carlo)")
    ax.set_yscale("log")
    ax.set_xlabel("robots N")
    ax.set_ylabel("P(success)")
    ax.set_xticks(list(robots))
    ax.set_title("Construction Task 1: P(success) against the number of robots")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
