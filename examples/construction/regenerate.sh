#!/bin/sh
# Regenerates this folder's model files from the layouts and the transcribed controller sections.
# Usage: examples/construction/regenerate.sh [path/to/mrsc]   (default: build/bin/mrsc of the checkout)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
mrsc=${1:-$here/../../build/bin/mrsc}
cd "$here"
for task in task1 task2; do
  "$mrsc" construction "$task.yaml" -o "$task-world.yaml"
  for c in dact-nois-nocomm dact-is-nocomm dact-nois-comm pact-nois-nocomm; do
    "$mrsc" construction "$task.yaml" --controller "controllers/$task-$c.yaml" -o "$task-$c.yaml"
  done
done
