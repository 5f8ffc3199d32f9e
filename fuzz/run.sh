#!/bin/sh
# Runs every fuzz target of BUILD (make fuzz, make test): fuzz/run.sh BUILD SECONDS [JOBS], JOBS targets
# at a time, each for SECONDS (-max_total_time) on BUILD/fuzz-corpus/<target> (kept between runs, writable)
# and the seeds fuzz/make-seeds.sh writes from the repository. A crash is saved under
# BUILD/fuzz-artifacts/<target>/ and fails the run; copy it to tests/fuzz-regressions/<target>/.
# fuzz/run.sh --available CXX: succeeds when CXX can link a libFuzzer program (the fuzz build can be made).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")

if [ "${1:-}" = "--available" ]; then
  cxx=${2:-clang++-14}
  command -v "$cxx" >/dev/null 2>&1 || exit 1
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' > "$tmp/t.cpp"
  "$cxx" -fsanitize=fuzzer,address,undefined "$tmp/t.cpp" -o "$tmp/t" >/dev/null 2>&1 || exit 1
  exit 0
fi

build=$(cd "$1" && pwd)
seconds=$2
jobs=${3:-2}
targets="model_reader rule_text layout_reader property_parser"

rm -rf "$build/fuzz-seeds"
"$here/make-seeds.sh" "$src" "$build/fuzz-seeds"
mkdir -p "$build/fuzz-logs"

run_one() {
  t=$1
  mkdir -p "$build/fuzz-corpus/$t" "$build/fuzz-artifacts/$t"
  log="$build/fuzz-logs/$t.log"
  # -timeout: an input that takes more than 25 s is a finding too; leaks are reported (detect_leaks).
  if ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$src/tests/lsan-suppressions.txt" UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
     "$build/bin/fuzz_$t" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/fuzz-artifacts/$t/" "$build/fuzz-corpus/$t" "$build/fuzz-seeds/$t" >"$log" 2>&1; then
    echo "mrsc: fuzz $t: no finding in ${seconds}s ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs, corpus $(ls "$build/fuzz-corpus/$t" | wc -l) files)"
  else
    echo "mrsc: fuzz $t: FINDING (log $log, input under $build/fuzz-artifacts/$t/):"
    grep -E 'ERROR|SUMMARY|terminate|what\(\)|Test unit written' "$log" | head -8
    return 1
  fi
}

status=0
# JOBS targets at a time.
set -- $targets
while [ $# -gt 0 ]; do
  pids=""
  i=0
  while [ $# -gt 0 ] && [ $i -lt "$jobs" ]; do
    run_one "$1" &
    pids="$pids $!"
    shift
    i=$((i + 1))
  done
  for p in $pids; do
    wait "$p" || status=1
  done
done
exit $status
