# The report of examples/foraging/reproduce.sh: each claim of Section 5.2.3 beside mrsc's numbers.
# Usage: python3 report.py RUNS_DIR   (standard library only; prints to stdout)
import json
import os
import sys

RUNS = sys.argv[1]
CONTROLLERS = [("dact-nois-nocomm", "DAct-NoIS-NoComm", "5.2.3.1", "carries out the first portion of the task, up to R70 Y30, then fails"),
               ("dact-is-nocomm", "DAct-IS-NoComm", "5.2.3.2", "correctly executes the whole task"),
               ("dact-nois-comm", "DAct-NoIS-Comm", "5.2.3.3", "progresses through the first third of the task, not the remainder")]
STATES = ["S1", "S2", "S3", "S4", "S5", "S6"]


def load(name):
    with open(os.path.join(RUNS, name)) as f:
        return json.load(f)


def g(x):
    return "%.4g" % x


print("Multi-foraging task allocation (dissertation Section 5.2), examples/foraging")
print("N = 10 exact (chains) and Monte Carlo; N = 40 Monte Carlo; seeds fixed (reproduce.sh)")
check = load("task.check.json")
print()
print("Design checks on the task (mrsc check task.yaml):")
for f in check["findings"]:
    if f["code"] in ("aliased-targets", "identical-observations"):
        print("  %s [%s] %s" % (f["severity"], f["code"], f["message"]))
for key, name, section, claim in CONTROLLERS:
    a = load(key + ".analyze.json")
    c = load(key + ".curves.json")
    n40 = load(key + ".n40.json")
    x = load(key + ".crosscheck.json")
    T = c["rounds"]
    mc = c["monte_carlo"]
    m40 = n40["monte_carlo"]
    print()
    print("%s (Section %s): the text says it %s." % (name, section, claim))
    print("  exact, N = 10: P(success) %s, P(failure) %s, P(stuck) %s; chain %d states" % (g(a["p_success"]), g(a["p_failure"]), g(a["p_stuck"]), a["states"]))
    print("  %-8s %14s %14s %14s" % ("state", "exact N=10", "MC N=10", "MC N=40"))
    for s in STATES:
        print("  %-8s %14s %14s %14s" % (s, g(c["exact"]["reached"][s][T]), g(mc["reached_trials"][s][T] / mc["trials"]),
                                         g(m40["reached_trials"][s][T] / m40["trials"])))
    print("  (P(reached by round %d); Monte Carlo over %d trials each)" % (T, mc["trials"]))
    print("  crosscheck exact vs Monte Carlo, N = 10, %d trials: %s" % (x["trials"],
                                                                       "agree" if x.get("agree") else "DISAGREE"))
    ks = load(key + ".check.json")
    codes = sorted(set(f["code"] for f in ks["findings"] if f["severity"] in ("error", "warning")))
    print("  mrsc check findings (errors and warnings): %s" % (", ".join(codes) if codes else "none"))
