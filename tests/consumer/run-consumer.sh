#!/bin/sh
# run-consumer.sh BUILD_DIR MRSC MODEL [PYTHON]: installs BUILD_DIR into a temporary prefix, builds
# tests/consumer against it with find_package(mrsc), and checks that its P(success) of MODEL equals
# `MRSC analyze --json`; with PYTHON, also that the installed Python module mrsc gives the same.
set -eu
build=$1; mrsc=$2; model=$3; python=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
# The package must be self-contained: the consumer sees only the prefix, not the source or build tree.
if grep -rq -- "$build" "$tmp/prefix/lib/cmake/mrsc"; then
  echo "run-consumer: the installed package refers to the build tree $build" >&2; exit 1
fi
cmake -S "$here" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log"
cmake --build "$tmp/build" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; exit 1; }
got=$("$tmp/build/p_success" "$model")
want=$("$mrsc" analyze "$model" --json | python3 -c 'import json,sys; print("%.17g" % json.load(sys.stdin)["p_success"])')
echo "consumer: $got, mrsc analyze: $want"
[ "$got" = "$want" ] || { echo "run-consumer: P(success) differs" >&2; exit 1; }
if [ -n "$python" ]; then
  site=$(ls -d "$tmp"/prefix/lib/python*/site-packages)
  py=$(cd "$tmp" && PYTHONPATH="$site" "$python" -c 'import sys, mrsc; assert mrsc.__file__.startswith(sys.argv[2]), mrsc.__file__; print("%.17g" % mrsc.analyze(mrsc.load(sys.argv[1])).p_success)' "$model" "$site")
  echo "installed Python module: $py"
  [ "$py" = "$want" ] || { echo "run-consumer: the installed Python module's P(success) differs" >&2; exit 1; }
fi
