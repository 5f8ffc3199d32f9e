#!/bin/bash
# bench/cpu_pair.sh: how close two Monte Carlo threads come to what the machine's two CPUs can give.
# A one-thread benchmark alone on each CPU, two one-thread processes side by side (one per CPU: the
# machine's own limit, no sharing in mrsc), then one process on two threads (docs/performance.md).
# Usage: bench/cpu_pair.sh [BENCH_BINARY] [BENCHMARK] [CPU_A] [CPU_B]   (needs taskset, python3)
set -eu
B=${1:-./build/bin/mrsc-bench-mc}
NAME=${2:-BM_ChainScaling/64}
A=${3:-0}
C=${4:-1}
[ -x "$B" ] || { echo "cpu_pair.sh: $B is not built (cmake --build build --target mrsc-bench-mc)" >&2; exit 2; }
rate() {  # robot-rounds per second of one benchmark run's JSON on stdin
  python3 -c 'import json,sys; print(json.load(sys.stdin)["benchmarks"][0]["robot_rounds_per_s"])'
}
run() {  # run CPUS THREADS
  taskset -c "$1" "$B" --benchmark_filter="^$NAME/$2/" --benchmark_format=json --benchmark_min_time=2 2>/dev/null
}
alone_a=$(run "$A" 1 | rate)
alone_c=$(run "$C" 1 | rate)
run "$A" 1 > /tmp/cpu_pair.$$.a &
run "$C" 1 > /tmp/cpu_pair.$$.c
wait
side_a=$(rate < /tmp/cpu_pair.$$.a)
side_c=$(rate < /tmp/cpu_pair.$$.c)
rm -f /tmp/cpu_pair.$$.a /tmp/cpu_pair.$$.c
two=$(run "$A,$C" 0 | rate)
python3 - "$alone_a" "$alone_c" "$side_a" "$side_c" "$two" "$NAME" "$A" "$C" <<'EOF'
import sys
aa, ac, sa, sc, two = map(float, sys.argv[1:6]); name, a, c = sys.argv[6:9]
best = max(aa, ac)
print(f"{name}: alone on CPU {a} {aa/1e6:.0f} M/s, on CPU {c} {ac/1e6:.0f} M/s")
print(f"  two processes side by side {sa/1e6:.0f} + {sc/1e6:.0f} = {(sa+sc)/1e6:.0f} M/s ({(sa+sc)/best:.2f}x the faster CPU alone)")
print(f"  one process, two threads   {two/1e6:.0f} M/s ({two/best:.2f}x; {two/(sa+sc):.0%} of the two processes)")
EOF
