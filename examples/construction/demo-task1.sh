#!/bin/sh
# `make demo-construction`: the Task 1 comparison of docs/reproduction.md (dissertation Section 5.1.3.1,
# Fig. 5.8) for the four transcribed controllers: exact P(success), reach per task state, a Monte Carlo check.
#
# Usage: examples/construction/demo-task1.sh [path/to/mrsc]   (default: build/bin/mrsc of the checkout)
# POSIX sh and awk only (nothing beyond what `make build` installs); reproduce.sh is the full report.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
mrsc=${1:-$here/../../build/bin/mrsc}
case $mrsc in /*) ;; *) mrsc=$(pwd)/$mrsc ;; esac   # the script runs in its own folder
[ -x "$mrsc" ] || { echo "demo-task1.sh: no mrsc binary at $mrsc" >&2; exit 2; }
cd "$here"
classes="dact-nois-nocomm dact-is-nocomm dact-nois-comm pact-nois-nocomm"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

echo "Construction Task 1, 8 robots: the dissertation's controllers (Tables 5.1-5.4) in mrsc"
echo "  exact:  mrsc analyze task1-CLASS.yaml"
echo "  check:  mrsc crosscheck task1-CLASS.yaml --trials 300 --seed 1   (the dissertation's 300 trials)"
echo "          mrsc crosscheck task1-CLASS.yaml --precision 0.01 --seed 1   (18445 trials, +-0.01 at 95%)"
echo
for c in $classes; do
  "$mrsc" analyze "task1-$c.yaml" > "$tmp/$c.exact"
  # crosscheck exits 1 when the exact value is outside the interval: that is a finding, shown, not an error.
  "$mrsc" crosscheck "task1-$c.yaml" --trials 300 --seed 1 --quiet > "$tmp/$c.mc300" || [ $? -eq 1 ]
  "$mrsc" crosscheck "task1-$c.yaml" --precision 0.01 --seed 1 --quiet > "$tmp/$c.mc01" || [ $? -eq 1 ]
done

# One awk program reads every file: name.kind tells it which class and which run a line belongs to.
set --
for c in $classes; do set -- "$@" "$tmp/$c.exact" "$tmp/$c.mc300" "$tmp/$c.mc01"; done
awk -v classes="$classes" '
  function fmt(x) { if (x == 0) return "0"; if (x >= 0.001 || x <= -0.001) return sprintf("%.4f", x); return sprintf("%.2e", x) }
  function base(f) { sub(/.*\//, "", f); return f }
  FNR == 1 { f = base(FILENAME); cls = f; sub(/\.[^.]*$/, "", cls); kind = f; sub(/.*\./, "", kind); inreach = 0 }
  kind == "exact" && $1 == "P(success)" { p[cls] = $2 }
  kind == "exact" && $1 == "E[rounds]" { er[cls] = $2 }
  kind == "exact" && $1 == "task" && $2 == "state" { inreach = 1; next }
  kind == "exact" && inreach && NF == 2 { reach[cls, $1] = $2; if (cls == "dact-nois-nocomm") st[++ns] = $1; next }
  kind == "exact" && inreach && NF != 2 { inreach = 0 }
  (kind == "mc300" || kind == "mc01") && $1 == "P(success" {
    # P(success within K rounds)  exact  estimate  [low, high]  z  verdict
    est[cls, kind] = $6; lo = $7; hi = $8; gsub(/[\[,]/, "", lo); gsub(/\]/, "", hi)
    ci[cls, kind] = "[" fmt(lo + 0) ", " fmt(hi + 0) "]"; verdict[cls, kind] = $NF
  }
  END {
    n = split(classes, cl, " ")
    name["dact-nois-nocomm"] = "DAct-NoIS-NoComm (5.1)"; name["dact-is-nocomm"] = "DAct-IS-NoComm (5.2)"
    name["dact-nois-comm"] = "DAct-NoIS-Comm (5.3)";     name["pact-nois-nocomm"] = "PAct-NoIS-NoComm (5.4)"
    printf "%-24s %11s %9s   %-32s %-32s\n", "controller", "P(success)", "E[rounds]", "300 trials: estimate [95% CI]", "18445 trials: estimate [95% CI]"
    for (i = 1; i <= n; i++) {
      c = cl[i]
      printf "%-24s %11s %9.1f   %-6s %-18s %-7s %-6s %-18s %s\n", name[c], fmt(p[c] + 0), er[c] + 0,
        fmt(est[c, "mc300"] + 0), ci[c, "mc300"], verdict[c, "mc300"], fmt(est[c, "mc01"] + 0), ci[c, "mc01"], verdict[c, "mc01"]
    }
    print "(agree: the exact value lies in the interval; at 95% one check in twenty misses by chance)"
    print ""
    print "P(reached) per task state, exact (the curves of Fig. 5.8; plot: reproduction/task1-reach.svg)"
    printf "%-6s", "state"; for (i = 1; i <= n; i++) printf " %17s", substr(name[cl[i]], 1, index(name[cl[i]], " ") - 1); print ""
    for (k = 1; k <= ns; k++) {
      printf "%-6s", st[k]; for (i = 1; i <= n; i++) printf " %17s", fmt(reach[cl[i], st[k]] + 0); print ""
    }
    b = p["dact-nois-nocomm"] + 0; s = p["dact-is-nocomm"] + 0; m = p["dact-nois-comm"] + 0; a = p["pact-nois-nocomm"] + 0
    half = reach["dact-nois-nocomm", "S6"] + 0
    print ""
    print "The claims of Section 5.1.3.1 (criteria as in docs/reproduction.md):"
    printf "  %-5s NoIS-NoComm rarely performs even half the task: P(reach S6) = %s < 0.05\n", (half < 0.05 ? "holds" : "FAILS"), fmt(half)
    printf "  %-5s NoIS-NoComm never completes it: P(success) = %s < 1/300\n", (b < 1 / 300 ? "holds" : "FAILS"), fmt(b)
    # An improvement: at least 10 times the baseline (PAct: higher) and P(reached) above it in every later state.
    up["dact-is-nocomm"] = up["dact-nois-comm"] = up["pact-nois-nocomm"] = 1
    for (k = 2; k <= ns; k++) for (i = 2; i <= n; i++) if (reach[cl[i], st[k]] + 0 <= reach["dact-nois-nocomm", st[k]] + 0) up[cl[i]] = 0
    printf "  %-5s IS substantially improves on it (>= 10x, curve above): %s\n", (s >= 10 * b && up["dact-is-nocomm"] ? "holds" : "FAILS"), fmt(s)
    printf "  %-5s Comm greatly improves on it (>= 10x, curve above): %s\n", (m >= 10 * b && up["dact-nois-comm"] ? "holds" : "FAILS"), fmt(m)
    printf "  %-5s Comm similar to IS (ratio in [2/3, 3/2]): ratio %.2f\n", (m / s >= 2 / 3 && m / s <= 1.5 ? "holds" : "FAILS"), m / s
    printf "  %-5s PAct improves on NoIS-NoComm (higher, curve above): %s > %s\n", (a > b && up["pact-nois-nocomm"] ? "holds" : "FAILS"), fmt(a), fmt(b)
    printf "  %-5s PAct below IS and Comm: %s\n", (a < s && a < m ? "holds" : "FAILS"), fmt(a)
    print "(default noise: perceive 1, misread fail; with misread stay every claim holds: docs/reproduction.md)"
  }' "$@"
