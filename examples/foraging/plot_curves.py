# The pictures of docs/foraging.md (Figs. 5.12-5.14 as exact curves): per controller, the share of
# each role over time (exact mean at N = 10 with a band of one standard deviation, Monte Carlo at
# N = 40 dashed, the mean-field limit dotted) and P(task state reached by round t).
# Usage: python3 plot_curves.py RUNS_DIR OUT_DIR   (RUNS_DIR as reproduce.sh fills it; standard library only)
import json
import os
import sys

RUNS, OUT = sys.argv[1], sys.argv[2]
CONTROLLERS = [("dact-nois-nocomm", "DAct-NoIS-NoComm (Fig. 5.12)"), ("dact-is-nocomm", "DAct-IS-NoComm (Fig. 5.13)"),
               ("dact-nois-comm", "DAct-NoIS-Comm (Fig. 5.14)")]
COLOURS = {"Red": "#d62728", "Green": "#2ca02c", "Blue": "#1f77b4", "Cyan": "#17becf", "Yellow": "#d4a800", "Purple": "#9467bd"}
STATE_COLOURS = ["#444444", "#d4a800", "#1f77b4", "#ff7f0e", "#9467bd", "#2ca02c"]
W, H = 1060, 440
PW, PH, TOP, LEFT, GAP = 420, 300, 70, 60, 110


def load(name):
    with open(os.path.join(RUNS, name)) as f:
        return json.load(f)


def polyline(points, colour, width=1.6, dash=None, opacity=1.0):
    d = " ".join("%.1f,%.1f" % p for p in points)
    extra = ' stroke-dasharray="%s"' % dash if dash else ""
    return '<polyline fill="none" stroke="%s" stroke-width="%.1f" stroke-opacity="%.2f"%s points="%s"/>' % (colour, width, opacity, extra, d)


def panel(x0, title, T, ylabel):
    s = ['<rect x="%d" y="%d" width="%d" height="%d" fill="white" stroke="#999"/>' % (x0, TOP, PW, PH),
         '<text x="%d" y="%d" font-size="13" font-weight="bold">%s</text>' % (x0, TOP - 12, title)]
    for k in range(0, 11, 2):
        y = TOP + PH - PH * k / 10
        s.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#eee"/>' % (x0, y, x0 + PW, y))
        s.append('<text x="%d" y="%.1f" font-size="10" text-anchor="end">%.1f</text>' % (x0 - 4, y + 3, k / 10))
    for k in range(0, 5):
        x = x0 + PW * k / 4
        s.append('<text x="%.1f" y="%d" font-size="10" text-anchor="middle">%d</text>' % (x, TOP + PH + 14, round(T * k / 4)))
    s.append('<text x="%d" y="%d" font-size="11" text-anchor="middle">round</text>' % (x0 + PW / 2, TOP + PH + 30))
    s.append('<text x="%d" y="%d" font-size="11" transform="rotate(-90 %d %d)" text-anchor="middle">%s</text>' % (
        x0 - 38, TOP + PH / 2, x0 - 38, TOP + PH / 2, ylabel))
    return s


def xy(x0, t, v, T):
    return (x0 + PW * t / T, TOP + PH - PH * max(0.0, min(1.0, v)))


for key, title in CONTROLLERS:
    c = load(key + ".curves.json")
    n40 = load(key + ".n40.json")["monte_carlo"]
    ex, mf = c["exact"], c["mean_field"]
    T = c["rounds"]
    step = max(1, T // 200)  # at most ~200 points per line keeps the files small
    ts = list(range(0, T + 1, step))
    if ts[-1] != T:
        ts.append(T)
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif">' % (W, H),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="22" font-size="15" font-weight="bold">%s: multi-foraging task of Fig. 5.10</text>' % (LEFT, title)]
    x0 = LEFT
    svg.append('<text x="%d" y="38" font-size="11">solid: exact, N = 10 (band: one standard deviation); dashed: Monte Carlo, N = 40 '
               '(%d trials); dotted: mean field, N to infinity</text>' % (LEFT, n40["trials"]))
    svg += panel(x0, "share of each role", T, "share")
    for role in c["roles"]:
        col = COLOURS.get(role, "#000")
        mean, sd = ex["share_mean"][role], ex["share_sd"][role]
        upper = [xy(x0, t, mean[t] + sd[t], T) for t in ts]
        lower = [xy(x0, t, mean[t] - sd[t], T) for t in reversed(ts)]
        svg.append('<polygon fill="%s" fill-opacity="0.12" stroke="none" points="%s"/>' % (col, " ".join("%.1f,%.1f" % p for p in upper + lower)))
        svg.append(polyline([xy(x0, t, mean[t], T) for t in ts], col, 2.0))
        svg.append(polyline([xy(x0, t, n40["share_mean"][role][t], T) for t in ts], col, 1.3, "6,3"))
        svg.append(polyline([xy(x0, t, mf["share"][role][t], T) for t in ts], col, 1.3, "1,3"))
    x1 = LEFT + PW + GAP
    svg += panel(x1, "P(task state reached by round t)", T, "probability")
    for i, (state, values) in enumerate(ex["reached"].items()):
        col = STATE_COLOURS[i % len(STATE_COLOURS)]
        svg.append(polyline([xy(x1, t, values[t], T) for t in ts], col, 2.0))
        trials = n40["trials"]
        svg.append(polyline([xy(x1, t, n40["reached_trials"][state][t] / trials, T) for t in ts], col, 1.3, "6,3"))
        svg.append('<text x="%d" y="%d" font-size="11" fill="%s">%s</text>' % (x1 + PW + 8, TOP + 14 + 15 * i, col, state))
    for i, role in enumerate(c["roles"]):
        svg.append('<text x="%d" y="%d" font-size="11" fill="%s">%s</text>' % (LEFT + 70 * i, H - 12, COLOURS.get(role, "#000"), role))
    svg.append("</svg>")
    with open(os.path.join(OUT, key + ".svg"), "w") as f:
        f.write("\n".join(svg) + "\n")
