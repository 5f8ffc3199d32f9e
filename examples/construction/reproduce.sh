#!/bin/sh
# Regenerates every number of docs/reproduction.md: Section 5.1.3 of the dissertation (Tables 5.1-5.9,
# Table 5.5, Fig. 5.8) with the transcribed and the synthesized controllers, exact and by Monte Carlo.
#
# Usage: examples/construction/reproduce.sh [path/to/mrsc]   (default: build/bin/mrsc of the checkout)
#
# Writes into examples/construction/reproduction/: the synthesized models (task*-synth-*.yaml), the noise
# variants of the two layouts (layouts/), output.txt (the report) and task1-reach.svg; then refreshes the
# quoted blocks of docs/reproduction.md from output.txt (quote_output.py).
# The raw JSON of every run goes to a temporary folder (kept when REPRO_RUNS=DIR names one), since it
# holds timings. Progress and timings go to stderr; stdout is the report and nothing else, and it is the
# same on every run (fixed seeds; Monte Carlo gives the same result for a seed on any number of threads).
# Needs python3 (the report and the plot); the commands themselves need only mrsc.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mrsc=${1:-$root/build/bin/mrsc}
case $mrsc in /*) ;; *) mrsc=$(pwd)/$mrsc ;; esac
[ -x "$mrsc" ] || { echo "reproduce.sh: no mrsc binary at $mrsc (run make build, or pass its path)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "reproduce.sh: python3 is needed for the report" >&2; exit 2; }

out=$here/reproduction
mkdir -p "$out/layouts"
if [ -n "${REPRO_RUNS:-}" ]; then
  runs=$REPRO_RUNS; mkdir -p "$runs"
else
  runs=$(mktemp -d); trap 'rm -rf "$runs"' EXIT INT TERM
fi
mkdir -p "$runs/models"

start=$(date +%s)
log() { echo "[$(( $(date +%s) - start )) s] $*" >&2; }
# Every mrsc call goes through run: the command is logged (paths relative to this folder).
run() { log "mrsc $(echo "$*" | sed "s#$here/##g; s#$runs/#RUNS/#g")"; "$mrsc" "$@"; }

cd "$here"
classes="dact-nois-nocomm dact-is-nocomm dact-nois-comm pact-nois-nocomm"

# 1. Synthesis (docs/synthesis.md): methods 2 and 3 with the noise floor that separates the true sites
#    from the misreadings; method 4 with both optimizers. The exact commands are also in the report.
for t in task1 task2; do
  for m in dact-nois-nocomm "dact-is-nocomm --noise-floor 0.06" "dact-nois-comm --noise-floor 0.06" \
           "pact-nois-nocomm --optimizer ga" "pact-nois-nocomm --optimizer gradient"; do
    # shellcheck disable=SC2086  # the method and its options, split into words on purpose
    set -- $m
    key=$1; [ "$1" = pact-nois-nocomm ] && key=$1-$3
    # shellcheck disable=SC2086
    run synth "$t-world.yaml" --method $m -o "reproduction/$t-synth-$key.yaml" --json \
      > "$runs/$t-synth-$key.synth.json" || [ $? -eq 1 ]   # exit 1 = an error-level finding, reported
  done
done

# 2. The models to analyse: the transcribed tables (this folder, from regenerate.sh) and the synthesized ones.
models=""
for t in task1 task2; do
  for c in $classes; do models="$models $t:diss-$c:$t-$c.yaml"; done
  for k in dact-nois-nocomm dact-is-nocomm dact-nois-comm pact-nois-nocomm-ga pact-nois-nocomm-gradient; do
    models="$models $t:synth-$k:reproduction/$t-synth-$k.yaml"
  done
done

# 3. Exact analysis (with --explain) and Monte Carlo: 300 trials (the dissertation's count) and the
#    Hoeffding count for +-0.01 at 95% (18445 trials); simulate gives the reach, crosscheck the verdict.
for entry in $models; do
  t=${entry%%:*}; rest=${entry#*:}; key=${rest%%:*}; file=${rest#*:}
  base=$runs/$t-$key
  run analyze "$file" --explain --json > "$base.analyze.json"
  run simulate "$file" --trials 300 --seed 1 --json --quiet > "$base.mc300.json"
  run simulate "$file" --precision 0.01 --seed 1 --json --quiet > "$base.mc01.json"
  run crosscheck "$file" --trials 300 --seed 1 --json --quiet > "$base.cc300.json" || [ $? -eq 1 ]
  run crosscheck "$file" --precision 0.01 --seed 1 --json --quiet > "$base.cc01.json" || [ $? -eq 1 ]
  # A 95% interval misses 1 time in 20: a disagreement is run again, with 10^6 trials and another seed.
  if grep -q '"agree": false' "$base.cc300.json" "$base.cc01.json"; then
    run crosscheck "$file" --trials 1000000 --seed 2 --json --quiet > "$base.ccbig.json" || [ $? -eq 1 ]
  fi
done

# 4. Sites of every state (the noise-free structure), for the report's rule comparison.
for t in task1 task2; do
  run construction --show --json "$t.yaml" > "$runs/$t.sites.json"
done

# 5. The sweep over the two unstated parameters: perceive in {1, 0.5, 0.25} x misread in {fail, stay},
#    and the noise switched off as a reference. Each variant is the layout with its noise line replaced.
variants="p1-fail p1-stay p0.5-fail p0.5-stay p0.25-fail p0.25-stay off"
for t in task1 task2; do
  for v in $variants; do
    layout=reproduction/layouts/$t-$v.yaml
    case $v in
      off) noise="noise: off" ;;
      *) p=${v%-*}; p=${p#p}; mr=${v#*-}
         noise="noise: {perceive: $p, flush_as_corner: 0.115, corner_as_flush: 0.01, flush_success: 0.985, corner_success: 0.78, misread: $mr}" ;;
    esac
    # The layout's noise mapping spans two lines ("noise: {..." to the closing brace).
    awk -v noise="$noise" -v v="$v" '
      NR == 1 { print "# Generated by reproduce.sh: " FILENAME " with the noise of sweep variant " v "." }
      /^noise:/ { print noise; skip = 1 }
      skip { if ($0 ~ /}/) skip = 0; next }
      { print }' "$t.yaml" > "$layout"
    for c in $classes; do
      model=$runs/models/$t-$v-$c.yaml
      run construction "$layout" --controller "controllers/$t-$c.yaml" -o "$model" -q
      explain=""; [ "$v" = off ] && explain=--explain   # where the noise-free failures come from
      run analyze "$model" $explain --json > "$runs/sweep-$t-$v-$c.analyze.json"
    done
  done
done

# 6. One robot: perceive must not change P(success) at all (a robot that perceives nothing does nothing).
#    Exact fractions with the rational solver; the communicating controller is stuck with one robot.
for v in p1-fail p0.5-fail p0.25-fail; do
  for c in dact-nois-nocomm dact-is-nocomm pact-nois-nocomm; do
    run analyze "$runs/models/task1-$v-$c.yaml" --robots 1 --solver rational --json > "$runs/n1-$v-$c.analyze.json"
  done
done

# 7. Robots acting in the same round: 1, 2 and 8 robots under misread fail and stay (Task 1, perceive 1).
for v in p1-fail p1-stay; do
  for c in $classes; do
    for n in 1 2; do
      run analyze "$runs/models/task1-$v-$c.yaml" --robots $n --json > "$runs/robots-$v-$c-$n.analyze.json"
    done
  done
done

# 8. The report and the plot.
log "python3 reproduce_report.py; python3 plot_reach.py; python3 quote_output.py"
python3 "$here/reproduce_report.py" "$runs" "$here" > "$out/output.txt"
python3 "$here/plot_reach.py" "$runs" "$out/task1-reach.svg"
# The doc quotes the report verbatim: refresh its marked blocks.
python3 "$here/quote_output.py" "$out/output.txt" "$root/docs/reproduction.md"
log "done: reproduction/output.txt, reproduction/task1-reach.svg, the quotes of docs/reproduction.md"
cat "$out/output.txt"
