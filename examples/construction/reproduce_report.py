# The report of reproduce.sh (docs/reproduction.md quotes its output): Section 5.1.3 of the dissertation
# (Table 5.5, Fig. 5.8, the claims of Section 5.1.3.1, Tables 5.1-5.9) against mrsc's exact and Monte Carlo runs.
#
# Usage: python3 reproduce_report.py RUNS_DIR CONSTRUCTION_DIR   (RUNS_DIR as reproduce.sh fills it)
# Standard library only. Reads JSON written by mrsc and the rule strings of the controller files; prints text.
import json
import math
import os
import re
import sys

RUNS, HERE = sys.argv[1], sys.argv[2]
ROBOTS = 8
CLASSES = ["dact-nois-nocomm", "dact-is-nocomm", "dact-nois-comm", "pact-nois-nocomm"]
CLASS_NAME = {"dact-nois-nocomm": "DAct-NoIS-NoComm", "dact-is-nocomm": "DAct-IS-NoComm",
              "dact-nois-comm": "DAct-NoIS-Comm", "pact-nois-nocomm": "PAct-NoIS-NoComm"}
TABLE = {"task1": {"dact-nois-nocomm": "5.1", "dact-is-nocomm": "5.2", "dact-nois-comm": "5.3",
                   "pact-nois-nocomm": "5.4"},
         "task2": {"dact-nois-nocomm": "5.6", "dact-is-nocomm": "5.7", "dact-nois-comm": "5.8",
                   "pact-nois-nocomm": "5.9"}}
# Table 5.5 (Construction Task 2): the dissertation's predicted and simulated P(success).
TABLE_5_5 = {"dact-nois-nocomm": (0.000, 0.000), "dact-is-nocomm": (0.413, 0.351),
             "dact-nois-comm": (0.140, 0.090), "pact-nois-nocomm": (0.045, 0.051)}
SYNTH = [("dact-nois-nocomm", "dact-nois-nocomm", "--method dact-nois-nocomm"),
         ("dact-is-nocomm", "dact-is-nocomm", "--method dact-is-nocomm --noise-floor 0.06"),
         ("dact-nois-comm", "dact-nois-comm", "--method dact-nois-comm --noise-floor 0.06"),
         ("pact-nois-nocomm-ga", "pact-nois-nocomm", "--method pact-nois-nocomm --optimizer ga"),
         ("pact-nois-nocomm-gradient", "pact-nois-nocomm", "--method pact-nois-nocomm --optimizer gradient")]
VARIANTS = [("p1-fail", "perceive 1,    misread fail (default)"), ("p1-stay", "perceive 1,    misread stay"),
            ("p0.5-fail", "perceive 0.5,  misread fail"), ("p0.5-stay", "perceive 0.5,  misread stay"),
            ("p0.25-fail", "perceive 0.25, misread fail"), ("p0.25-stay", "perceive 0.25, misread stay"),
            ("off", "noise off (no misreading, sure placements)")]


def load(name):
    with open(os.path.join(RUNS, name)) as f:
        return json.load(f)


def num(x):
    """Probabilities: 4 decimals from 0.001 up, else 3 significant digits (the baseline is ~1e-7)."""
    if x is None:
        return "inf"
    if x == 0:
        return "0"
    if abs(x) >= 0.001:
        return "%.4f" % x
    return "%.2e" % x


def rounds(x):
    return "inf" if x is None else "%.1f" % x


def title(text, ch="="):
    print()
    print(text)
    print(ch * len(text))


def states_of(task):
    """Task states in layout order (the sites listing keeps it)."""
    return list(load(task + ".sites.json")["states"].keys())


def layout_edges(task):
    """(from, to, action) of the layout, read from its `edges:` lines."""
    with open(os.path.join(HERE, task + ".yaml")) as f:
        return re.findall(r'^\s*- \[(\S+), (\S+), "([^"]+)"\]', f.read(), re.M)


def label(task, key):
    if key.startswith("diss-"):
        c = key[5:]
        return "Table %s %s" % (TABLE[task][c], CLASS_NAME[c])
    k = key[6:]
    for sk, c, _ in SYNTH:
        if sk == k:
            extra = {"pact-nois-nocomm-ga": " (GA)", "pact-nois-nocomm-gradient": " (gradient)"}.get(k, "")
            return "synth %s%s" % (CLASS_NAME[c], extra)
    return key


def keys():
    return ["diss-" + c for c in CLASSES] + ["synth-" + k for k, _, _ in SYNTH]


# ---------------------------------------------------------------- exact and Monte Carlo tables


def exact_table(task):
    print("  %-34s %12s %10s %10s %11s %9s" % ("controller", "P(success)", "P(stuck)", "E[rounds]",
                                              "E[T|succ]", "chain"))
    for key in keys():
        a = load("%s-%s.analyze.json" % (task, key))
        print("  %-34s %12s %10s %10s %11s %9d" % (label(task, key), num(a["p_success"]), num(a["p_stuck"]),
                                                 rounds(a["expected_rounds"]),
                                                 rounds(a["expected_rounds_success"]), a["states"]))


def mc_table(task):
    print("  %-34s %-38s %-34s %s" % ("controller", "300 trials, seed 1: succ  est  95% CI",
                                       "18445 trials (+-0.01): est  95% CI", "max|reach-exact|"))
    verdicts = []
    for key in keys():
        a = load("%s-%s.analyze.json" % (task, key))
        cells = []
        for run in ("300", "01"):
            m = load("%s-%s.mc%s.json" % (task, key, run))
            cc = load("%s-%s.cc%s.json" % (task, key, run))
            ps = m["p_success"]
            # simulate and crosscheck ran the same trials (same seed): the estimates must be identical.
            assert abs(cc["comparisons"][0]["estimate"] - ps["estimate"]) < 1e-15, (task, key, run)
            agree = cc["agree"]
            verdicts.append(agree)
            ci = "[%s, %s]" % (num(ps["low"]), num(ps["high"]))
            if run == "300":
                cells.append("%3d  %-6s %-18s %s" % (m["successes"], num(ps["estimate"]), ci,
                                                     "agree" if agree else "DISAGREE"))
            else:
                dev = max(abs(m["reach"][s] - a["reach"][s]) for s in a["reach"])
                cells.append("%-6s %-18s %-8s %.4f" % (num(ps["estimate"]), ci,
                                                       "agree" if agree else "DISAGREE", dev))
        print("  %-34s %-38s %s" % (label(task, key), cells[0], cells[1]))
    n_bad = verdicts.count(False)
    print("  (agree: the exact P(success) lies in the 95%% Wilson interval, `mrsc crosscheck`; %d of %d"
          " comparisons disagree;\n   at 95%% about %.1f are expected to by chance)"
          % (n_bad, len(verdicts), 0.05 * len(verdicts)))
    for key in keys():
        name = os.path.join(RUNS, "%s-%s.ccbig.json" % (task, key))
        if os.path.exists(name):
            cc = load(os.path.basename(name))["comparisons"][0]
            print("  rerun of %s with 10^6 trials, seed 2: exact %s, estimate %s [%s, %s], z = %.2f: %s"
                  % (label(task, key), num(cc["exact"]), num(cc["estimate"]), num(cc["low"]), num(cc["high"]),
                     cc["z"], "agree" if cc["agree"] else "DISAGREE"))


def reach_table(task, which, with_mc):
    ss = states_of(task)
    cols = []
    for key in which:
        a = load("%s-%s.analyze.json" % (task, key))
        cols.append(("exact", key, a["reach"]))
        if with_mc:
            cols.append(("mc300", key, load("%s-%s.mc300.json" % (task, key))["reach"]))
    head = "  %-6s" % "state"
    for kind, key, _ in cols:
        name = (key[5:] if key.startswith("diss-") else key[6:])
        short = {"dact-nois-nocomm": "NoIS-NoComm", "dact-is-nocomm": "IS-NoComm", "dact-nois-comm": "NoIS-Comm",
                 "pact-nois-nocomm": "PAct", "pact-nois-nocomm-ga": "PAct GA",
                 "pact-nois-nocomm-gradient": "PAct grad"}[name]
        head += " %11s" % (short if kind == "exact" else "(300 MC)")
    print(head)
    for s in ss:
        row = "  %-6s" % s
        for kind, _, r in cols:
            row += " %11s" % num(r[s])
        print(row)


# ---------------------------------------------------------------- the claims of Section 5.1.3.1


def claims(p, reach):
    """p, reach: per class. Returns [(claim, holds, evidence)] with the criteria written out. An improvement
    ("substantially", "greatly", "improves") is read as: P(success) at least 10 times the baseline's (for
    PAct: higher) and P(reached) above the baseline's in every state after the start (the whole Fig. 5.8
    curve is higher); "similar" as a ratio within [2/3, 3/2]."""
    b, i, c, a = (p[k] for k in CLASSES)
    half = reach["dact-nois-nocomm"]["S6"]
    later = [s for s in reach["dact-nois-nocomm"] if s != "S1"]

    def above(k):
        return all(reach[k][s] > reach["dact-nois-nocomm"][s] for s in later)
    out = []
    out.append(("NoIS-NoComm rarely performs even half the task (P(reach S6) < 0.05)", half < 0.05,
                "P(reach S6) = %s" % num(half)))
    out.append(("NoIS-NoComm never completes the task (P(success) < 1/300)", b < 1 / 300,
                "P(success) = %s" % num(b)))
    out.append(("IS substantially improves on NoIS-NoComm (>= 10x, curve above)", i >= 10 * b and above(CLASSES[1]),
                "%s vs %s" % (num(i), num(b))))
    out.append(("Comm greatly improves on NoIS-NoComm (>= 10x, curve above)", c >= 10 * b and above(CLASSES[2]),
                "%s vs %s" % (num(c), num(b))))
    ratio = c / i if i > 0 else float("inf")
    out.append(("Comm performs similarly to IS (ratio in [2/3, 3/2])", 2 / 3 <= ratio <= 1.5,
                "%s vs %s, ratio %.2f" % (num(c), num(i), ratio)))
    out.append(("PAct improves on NoIS-NoComm (higher, curve above)", a > b and above(CLASSES[3]),
                "%s vs %s" % (num(a), num(b))))
    out.append(("PAct stays below both IS and Comm", a < min(i, c),
                "%s vs %s, %s" % (num(a), num(i), num(c))))
    return out


def task1_claims():
    p = {c: load("task1-diss-%s.analyze.json" % c)["p_success"] for c in CLASSES}
    reach = {c: load("task1-diss-%s.analyze.json" % c)["reach"] for c in CLASSES}
    for text, holds, ev in claims(p, reach):
        print("  %-6s %-72s %s" % ("holds" if holds else "FAILS", text, ev))
    print("  The same claims for the synthesized controllers (holds/FAILS in the order above):")
    for pact in ("pact-nois-nocomm-ga", "pact-nois-nocomm-gradient"):
        ks = dict(zip(CLASSES, CLASSES[:3] + [pact]))
        p = {c: load("task1-synth-%s.analyze.json" % ks[c])["p_success"] for c in CLASSES}
        reach = {c: load("task1-synth-%s.analyze.json" % ks[c])["reach"] for c in CLASSES}
        print("    methods 1-3 and method 4 %-10s %s" % ("(" + pact.split("-")[-1] + ")",
                                                    " ".join("holds" if h else "FAILS" for _, h, _ in claims(p, reach))))


# ---------------------------------------------------------------- Task 2: Table 5.5 and failure sources


def task2_table55():
    print("  %-18s %10s %10s   %12s %12s %12s" % ("class", "5.5 pred.", "5.5 sim.", "exact", "MC 18445",
                                                 "synthesized"))
    for c in CLASSES:
        a = load("task2-diss-%s.analyze.json" % c)
        m = load("task2-diss-%s.mc01.json" % c)
        sk = "pact-nois-nocomm-gradient" if c == "pact-nois-nocomm" else c
        s = load("task2-synth-%s.analyze.json" % sk)
        pred, sim = TABLE_5_5[c]
        print("  %-18s %10.3f %10.3f   %12s %12s %12s" % (CLASS_NAME[c], pred, sim, num(a["p_success"]),
                                                          num(m["p_success"]["estimate"]), num(s["p_success"])))
    print("  (synthesized: methods 1-3 and method 4 with the gradient optimizer; all on our reconstructed layout)")


def failure_sources(task, key, top=4):
    e = load("%s-%s.analyze.json" % (task, key))["explain"]
    print("  %s: P(failure) %s, by the state where the failing action was applied:" %
          (label(task, key), num(load("%s-%s.analyze.json" % (task, key))["p_failure"])))
    by = sorted(e["failure_by_state"].items(), key=lambda kv: -kv[1])
    print("    " + ", ".join("%s %s" % (s, num(v)) for s, v in by[:6]))
    for f in e["failures"][:top]:
        print("    %-6s %s  %s" % (f["state"], num(f["p"]), f["rule_text"]))


def s3b_detail():
    """Why the published Task 2 controllers fail in S3B: <FLUSH R B> still shows there and
    <G RIGHT FLUSH R B> then builds S4A, a task state that is no child of S3B."""
    print("  In S3B (S2 + Y) the wall R-B is still exposed: <FLUSH R B> is a site of S3B, and")
    print("  <G RIGHT FLUSH R B> there builds S2 + Y + G = S4A, which is a task state but not a child of S3B:")
    print("  the engine ends the trial (docs/semantics.md, step 5).")
    for c in CLASSES:
        e = load("task2-diss-%s.analyze.json" % c)["explain"]
        p = sum(f["p"] for f in e["failures"] if f["state"] == "S3B" and f["action"] == "<G RIGHT FLUSH R B>")
        r = load("task2-diss-%s.analyze.json" % c)["reach"]
        print("    %-18s P(fail in S3B by <G RIGHT FLUSH R B>) %-8s  P(reach S3B) %-8s P(reach S4B) %s"
              % (CLASS_NAME[c], num(p), num(r["S3B"]), num(r["S4B"])))


# ---------------------------------------------------------------- sweep


def sweep():
    for task in ("task1", "task2"):
        print()
        print("  %s: P(success) (E[rounds]) of the dissertation's controllers" % ("Task 1" if task == "task1"
                                                                             else "Task 2"))
        print("  %-44s" % "variant" + "".join(" %21s" % CLASS_NAME[c] for c in CLASSES))
        for v, text in VARIANTS:
            row = "  %-44s" % text
            for c in CLASSES:
                a = load("sweep-%s-%s-%s.analyze.json" % (task, v, c))
                row += " %21s" % ("%s (%s)" % (num(a["p_success"]), rounds(a["expected_rounds"])))
            print(row)
        # The default variant is the main analysis again: the regenerated models must give the same numbers.
        for c in CLASSES:
            x = load("sweep-%s-p1-fail-%s.analyze.json" % (task, c))["p_success"]
            y = load("%s-diss-%s.analyze.json" % (task, c))["p_success"]
            assert abs(x - y) <= 1e-12 * max(1, y), (task, c, x, y)
    print()
    print("  Task 1 claims under each variant (holds/FAILS in the order of the claims above)")
    for v, text in VARIANTS:
        p = {c: load("sweep-task1-%s-%s.analyze.json" % (v, c))["p_success"] for c in CLASSES}
        reach = {c: load("sweep-task1-%s-%s.analyze.json" % (v, c))["reach"] for c in CLASSES}
        res = claims(p, reach)
        print("  %-44s %s" % (text, " ".join("holds" if h else "FAILS" for _, h, _ in res)))
    print()
    print("  Task 1, perceive 1: P(success) with 1, 2 and 8 robots (the communicating controller needs two)")
    print("  %-22s" % "controller" + "".join(" %14s" % h for h in ("fail N=1", "fail N=2", "fail N=8",
                                                                 "stay N=1", "stay N=2", "stay N=8")))
    for c in CLASSES:
        row = "  %-22s" % CLASS_NAME[c]
        for v in ("p1-fail", "p1-stay"):
            for n in (1, 2, 8):
                a = load("robots-%s-%s-%d.analyze.json" % (v, c, n)) if n < 8 else \
                    load("sweep-task1-%s-%s.analyze.json" % (v, c))
                row += " %14s" % num(a["p_success"])
        print(row)
    print()
    print("  One robot, exact fractions (rational solver): perceive changes the rounds, never P(success)")
    for c in ("dact-nois-nocomm", "dact-is-nocomm", "pact-nois-nocomm"):
        vals = [load("n1-%s-%s.analyze.json" % (v, c)) for v in ("p1-fail", "p0.5-fail", "p0.25-fail")]
        same = len({x["p_success_exact"] for x in vals}) == 1
        print("    %-18s P(success) %s for perceive 1, 0.5, 0.25 (%s); E[rounds] %s" %
              (CLASS_NAME[c], num(vals[0]["p_success"]), "identical fractions" if same else "DIFFERENT",
               ", ".join(rounds(x["expected_rounds"]) for x in vals)))


# ---------------------------------------------------------------- rules: synthesized vs published

ACT = re.compile(r"Act\((<[^>]*>), ([^,]+), \{([^}]*)\}, (<[^>]*>)\) = (\S+)")
IST = re.compile(r"IState\(([^,]+), (<[^>]*>), ([^)]+)\) = (\S+)")
COM = re.compile(r"Comm\((<[^>]*>), ([^)]+)\) = (\S+)")


def table_rules(task, c):
    with open(os.path.join(HERE, "controllers", "%s-%s.yaml" % (task, c))) as f:
        text = f.read()
    rules = re.findall(r'"((?:Act|IState|Comm)\(.*?\) = [^"]+)"', text)
    init = re.search(r"^\s*initial:\s*(\S+)", text, re.M)
    return rules, init.group(1) if init else "m0"


def synth_rules(task, key):
    s = load("%s-synth-%s.synth.json" % (task, key))
    ctl = s["controller"]
    return ctl["act"] + ctl["istate"] + ctl["comm"], ctl.get("initial") or "m0"


def parse(rules):
    act = [ACT.fullmatch(r).groups() for r in rules if r.startswith("Act")]
    ist = [IST.fullmatch(r).groups() for r in rules if r.startswith("IState")]
    com = [COM.fullmatch(r).groups() for r in rules if r.startswith("Comm")]
    return act, ist, com


def compare_stateless(task, c, keys_):
    """NoIS-NoComm and PAct: rules keyed by (observation, action), probabilities side by side."""
    tab = {(o, a): float(p) for o, _, _, a, p in parse(table_rules(task, c)[0])[0]}
    syn = [{(o, a): float(p) for o, _, _, a, p in parse(synth_rules(task, k)[0])[0]} for k in keys_]
    order = list(tab) + [k for s in syn for k in s if k not in tab]
    seen = []
    for k in order:
        if k not in seen:
            seen.append(k)
    names = ["Table " + TABLE[task][c]] + [("synth " + k.split("-")[-1]) if k.startswith("pact") else "synth"
                                           for k in keys_]
    print("    %-46s" % "rule (observation -> action)" + "".join(" %10s" % n for n in names))
    for k in seen:
        vals = [tab.get(k)] + [s.get(k) for s in syn]
        print("    %-46s" % ("%s -> %s" % k) + "".join(" %10s" % ("-" if v is None else ("%g" % v)) for v in vals))
    same = all(set(s) == set(tab) for s in syn)
    if c == "dact-nois-nocomm":
        same_p = same and all(s == tab for s in syn)
        print("    => %s" % ("the same rules" if same_p else "rules differ (- = no such rule)"))
    else:
        print("    => %s" % ("the same (observation, action) pairs; probabilities differ" if same
                              else "different pairs (- = no such rule); probabilities differ"))


def compare_comm(task):
    def normal(rules):
        act, _, com = parse(rules)
        senders = {}
        for o, m, _ in com:
            senders.setdefault(m, []).append(o)
        out = {}
        for o, _, msgs, a, p in act:
            guard = [m.strip() for m in msgs.split(",") if m.strip()]
            g = " & ".join("msg on " + "|".join(senders.get(m, ["(never sent)"])) for m in guard) or "(none)"
            out.setdefault((o, a), []).append(g)
        return out, len(senders)
    tab, nt = normal(table_rules(task, "dact-nois-comm")[0])
    syn, ns = normal(synth_rules(task, "dact-nois-comm")[0])
    print("    Act rules with each message replaced by the observations that send it")
    print("    (Table %s: %d messages; synthesized: %d)" % (TABLE[task]["dact-nois-comm"], nt, ns))
    keys_ = list(tab) + [k for k in syn if k not in tab]
    n_same = 0
    for k in keys_:
        t = tab.get(k, ["-"])
        s = syn.get(k, ["-"])
        same = sorted(t) == sorted(s)
        n_same += same
        print("    %s %s -> %s" % ("=" if same else "*", k[0], k[1]))
        print("        Table: %s" % "; ".join(t))
        if not same:
            print("        synth: %s" % "; ".join(s))
    print("    => %d of %d (observation, action) pairs have the same guard (= same, * differs)" % (n_same, len(keys_)))


def paths(task):
    edges = layout_edges(task)
    ss = states_of(task)
    children = {}
    for u, v, _ in edges:
        if v not in children.setdefault(u, []):
            children[u].append(v)
    out = []

    def walk(p):
        kids = children.get(p[-1], [])
        if not kids:
            out.append(p)
        for k in kids:
            walk(p + [k])
    walk([ss[0]])
    return out


def world_acts(task):
    """P(s, a, .) of the model, {state: {action: {target: p}}}, read from the `act:` lines of the world file
    (each `"<action>": {target: p, ...}` on one line, under its state's `    S:` line)."""
    acts, state = {}, None
    with open(os.path.join(HERE, task + "-world.yaml")) as f:
        for line in f:
            m = re.match(r"^    (\S+):$", line)
            if m:
                state = m.group(1)
                continue
            m = re.match(r'^\s+"(<[^>]+>)": \{(.*)\}$', line)
            if m and state and "trigger" not in line:
                acts.setdefault(state, {})[m.group(1)] = {
                    k.strip(): v.strip() for k, v in (kv.split(":") for kv in m.group(2).split(","))}
    return acts


def nominal(task, rules, init):
    """Fig. 4.5's nominal internal-state values along every path of the noise-free structure: in each state
    take the transitions out of the current value whose observation is a site there, until none applies.
    Then mark each position: 'x' if no Act rule at that value that fires on a site there can take the
    path's next edge, '!' if one of them makes a placement that leads to no child of the state (by the
    model's P, so an action the layout does not name for an edge still counts when it builds the child)."""
    sites = {s: set(v["sites"]) for s, v in load(task + ".sites.json")["states"].items()}
    edges = layout_edges(task)
    acts = world_acts(task)
    act, ist, _ = parse(rules)
    table = []
    for p in paths(task):
        v = init
        row = []
        held = []   # the values nominal earlier on the path: a robot that has not seen a transition holds one
        for i, s in enumerate(p[:-1]):
            held.append(v)
            for _ in range(64):
                nxt = [t for m, o, t, _ in ist if (m == v or m == "*") and o in sites[s]]
                if not nxt:
                    break
                v = nxt[0]
            kids = {w for u, w, _ in edges if u == s}
            firing = [a for o, m, _, a, _ in act if (m == v or m == "*") and o in sites[s]]
            good = [a for a in firing if p[i + 1] in acts.get(s, {}).get(a, {})]
            wrong = [a for a in firing if not kids & set(acts.get(s, {}).get(a, {}))]
            lagging = [a for o, m, _, a, _ in act if m in held[:-1] and m != v and o in sites[s]
                       and not kids & set(acts.get(s, {}).get(a, {}))]
            mark = ("" if good else "x") + ("!" if wrong else "") + ("~" if lagging else "")
            row.append((s, v, mark))
        table.append((p, row))
    return table


def compare_is(task):
    trules, tinit = table_rules(task, "dact-is-nocomm")
    srules, sinit = synth_rules(task, "dact-is-nocomm")
    tn, sn = nominal(task, trules, tinit), nominal(task, srules, sinit)
    print("    Nominal internal-state value in each state of each path (Fig. 4.5's reading, true sites only):")
    print("    x: no rule at that value takes the path's next edge; !: a rule at that value makes a placement")
    print("    that leads to no child of the state; ~: so does a rule at a value held earlier on the path (a")
    print("    robot that has not yet seen the transition's observation)")
    for (p, trow), (_, srow) in zip(tn, sn):
        print("      path " + " ".join(p))
        print("        %-8s" % "state" + "".join(" %-7s" % s for s, _, _ in trow))
        print("        %-8s" % ("T" + TABLE[task]["dact-is-nocomm"]) + "".join(" %-7s" % (v + m) for _, v, m in trow))
        print("        %-8s" % "synth" + "".join(" %-7s" % (v + m) for _, v, m in srow))
    # Align the synthesized values with the table's by the positions where they are nominal.
    def positions(tab):
        pos = {}
        for pi, (_, row) in enumerate(tab):
            for i, (_, v, _) in enumerate(row):
                pos.setdefault(v, set()).add((pi, i))
        return pos
    tp, sp = positions(tn), positions(sn)
    mapping = {}
    for v, ps in sp.items():
        match = [t for t, q in tp.items() if q == ps]
        mapping[v] = match[0] if match else v + "'"
    # One pass over every value name (m0, m1, ...): a value no path holds nominally gets a prime too.
    rename = lambda m: mapping.get(m.group(0), m.group(0) + "'")
    renamed = [re.sub(r"\bm\d+\b", rename, r) for r in srules]
    print("    synthesized values renamed to the table's value nominal at the same positions"
          " (' = no such value in the table): " +
          ", ".join("%s=%s" % (v, mapping[v]) for v in sorted(mapping, key=lambda x: int(re.sub(r"\D", "", x) or 0))))
    ts, ss = set(trules), set(renamed)
    only_t = [r for r in trules if r not in ss]
    only_s = [r for r in renamed if r not in ts]
    print("    rules in both: %d; only in Table %s: %d; only synthesized: %d" %
          (len(ts & ss), TABLE[task]["dact-is-nocomm"], len(only_t), len(only_s)))
    for r in only_t:
        print("      Table only  " + r)
    for r in only_s:
        print("      synth only  " + r)


def rules_section():
    for task in ("task1", "task2"):
        print()
        print("  %s" % ("Task 1" if task == "task1" else "Task 2"))
        print("  DAct-NoIS-NoComm (method 1) vs Table %s" % TABLE[task]["dact-nois-nocomm"])
        compare_stateless(task, "dact-nois-nocomm", ["dact-nois-nocomm"])
        print("  DAct-IS-NoComm (method 2, --noise-floor 0.06) vs Table %s" % TABLE[task]["dact-is-nocomm"])
        compare_is(task)
        print("  DAct-NoIS-Comm (method 3, --noise-floor 0.06) vs Table %s" % TABLE[task]["dact-nois-comm"])
        compare_comm(task)
        print("  PAct-NoIS-NoComm (method 4, GA and gradient) vs Table %s" % TABLE[task]["pact-nois-nocomm"])
        compare_stateless(task, "pact-nois-nocomm", ["pact-nois-nocomm-ga", "pact-nois-nocomm-gradient"])


# ---------------------------------------------------------------- main


def main():
    print("mrsc reproduction of Section 5.1.3 of the dissertation: the construction tasks, %d robots" % ROBOTS)
    print("(examples/construction/reproduce.sh; layouts task1.yaml, task2.yaml with their default noise:")
    print(" perceive 1, misread fail, FLUSH->CORNER misread 0.115, CORNER->FLUSH 0.01, placements 0.985 / 0.78)")

    title("1. Synthesis (in examples/construction)")
    for task in ("task1", "task2"):
        for key, _, opts in SYNTH:
            s = load("%s-synth-%s.synth.json" % (task, key))
            print("  mrsc synth %s-world.yaml %s -o reproduction/%s-synth-%s.yaml" % (task, opts, task, key))
            print("      -> %d evaluations, P(success) %s, findings %s" %
                  (s["evaluations"], num(s["analysis"]["p_success"]),
                   ", ".join("%d %s" % (v, k) for k, v in sorted(s["finding_counts"].items()))))

    ceiling1 = 0.985 ** 6 * 0.78 ** 4
    title("2. Construction Task 1: exact analysis")
    exact_table("task1")
    print("  (a controller that never makes a wrong placement still loses every failed placement: P(success)")
    print("   <= 0.985^6 * 0.78^4 = %.4f for Task 1's six FLUSH and four CORNER placements)" % ceiling1)
    title("3. Construction Task 1: Monte Carlo cross-check")
    mc_table("task1")
    title("4. Construction Task 1: P(reached) per task state (the Fig. 5.8 curves; plot: task1-reach.svg)")
    print("  Dissertation's controllers, exact and 300 Monte Carlo trials (seed 1)")
    reach_table("task1", ["diss-" + c for c in CLASSES], True)
    print("  Synthesized controllers, exact")
    reach_table("task1", ["synth-" + k for k, _, _ in SYNTH], False)
    title("5. Construction Task 1: the claims of Section 5.1.3.1 (default noise)")
    task1_claims()
    title("6. Construction Task 1: where the dissertation's controllers fail (mrsc analyze --explain)")
    for c in CLASSES:
        failure_sources("task1", "diss-" + c)

    title("7. Construction Task 2: exact analysis")
    exact_table("task2")
    print("  (the same ceiling: 0.78^2 * 0.985^5 = %.4f on the paths to Ta, 0.78^3 * 0.985^4 = %.4f to Tb)"
          % (0.78 ** 2 * 0.985 ** 5, 0.78 ** 3 * 0.985 ** 4))
    title("8. Construction Task 2: Monte Carlo cross-check")
    mc_table("task2")
    title("9. Construction Task 2 against Table 5.5")
    task2_table55()
    print("  P(reached), exact, dissertation's controllers")
    reach_table("task2", ["diss-" + c for c in CLASSES], False)
    title("10. Construction Task 2: where the dissertation's controllers fail (mrsc analyze --explain)")
    for c in CLASSES:
        failure_sources("task2", "diss-" + c)
    s3b_detail()
    print("  With the noise off (no misreading, sure placements) the published controllers still fail:")
    for c in CLASSES[1:]:
        a = load("sweep-task2-off-%s.analyze.json" % c)
        e = a["explain"]
        print("    %-18s P(success) %s; failures: %s" % (CLASS_NAME[c], num(a["p_success"]), ", ".join(
            "%s %s %s" % (f["state"], num(f["p"]), f["rule_text"]) for f in e["failures"][:2])))

    title("11. The unstated parameters: perceive and misread (exact, dissertation's controllers)")
    sweep()

    title("12. Synthesized rules against the dissertation's tables")
    rules_section()


main()
