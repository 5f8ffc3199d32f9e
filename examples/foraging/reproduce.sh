#!/bin/sh
# Regenerates every number and picture of docs/foraging.md: the three controllers of Section 5.2.3 on
# the Fig. 5.10 task, exact at N = 10 (chains), Monte Carlo at N = 10 and N = 40, and the mean field.
#
# Usage: examples/foraging/reproduce.sh [path/to/mrsc]   (default: build/bin/mrsc of the checkout)
#
# Writes into examples/foraging/reproduction/: output.txt (the report; the same on every run: fixed
# seeds, and Monte Carlo gives the same numbers for a seed on any number of threads) and the SVG
# pictures (plot_curves.py, standard library only). Progress on stderr.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mrsc=${1:-$root/build/bin/mrsc}
case $mrsc in /*) ;; *) mrsc=$(pwd)/$mrsc ;; esac
[ -x "$mrsc" ] || { echo "reproduce.sh: no mrsc binary at $mrsc (run make build, or pass its path)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "reproduce.sh: python3 is needed for the report and the pictures" >&2; exit 2; }

out=$here/reproduction
mkdir -p "$out"
# The raw JSON and the CSVs of every run go to a temporary folder (kept when REPRO_RUNS=DIR names one).
if [ -n "${REPRO_RUNS:-}" ]; then
  runs=$REPRO_RUNS; mkdir -p "$runs"
else
  runs=$(mktemp -d); trap 'rm -rf "$runs"' EXIT INT TERM
fi
start=$(date +%s)
log() { echo "[$(( $(date +%s) - start )) s] $*" >&2; }
run() { log "mrsc $(echo "$*" | sed "s#$here/##g; s#$runs/#RUNS/#g; s#$out/#reproduction/#g")"; "$mrsc" "$@"; }

cd "$here"
controllers="dact-nois-nocomm dact-is-nocomm dact-nois-comm"
run check task.yaml --json > "$runs/task.check.json" || true
for c in $controllers; do
  run check "$c.yaml" --json > "$runs/$c.check.json" || true   # exit 1: a controller that can never succeed
  run analyze "$c.yaml" --json > "$runs/$c.analyze.json"
  # Exact (N = 10), Monte Carlo (N = 10) and the mean field over 200 rounds, into one CSV.
  run curves "$c.yaml" --rounds 200 --method exact --method mc --method meanfield --trials 2000 --seed 1 --json --csv "$runs/$c.curves.csv" > "$runs/$c.curves.json"
  # The dissertation's size: Monte Carlo at N = 40 (the same world; the view is 9 of 39 there).
  run curves "$c.yaml" --rounds 200 --robots 40 --method mc --trials 2000 --seed 1 --json --csv "$runs/$c.n40.csv" > "$runs/$c.n40.json"
  run crosscheck "$c.yaml" --trials 20000 --max-rounds 400 --seed 1 --quiet --json > "$runs/$c.crosscheck.json" || true
done
python3 "$here/report.py" "$runs" > "$out/output.txt"
python3 "$here/plot_curves.py" "$runs" "$out"
log "wrote $out/output.txt and the pictures"
