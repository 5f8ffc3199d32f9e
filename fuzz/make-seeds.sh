#!/bin/sh
# Writes the seed corpus of each fuzz target from the repository (never checked in): make-seeds.sh SRC OUT
# makes OUT/<target>/ with model files, layouts, rule texts and properties found under SRC.
set -eu
src=$1
out=$2
mkdir -p "$out/model_reader" "$out/layout_reader" "$out/rule_text" "$out/property_parser"

# Models (format: mrsc/1) and layouts (format: mrsc-construction/1) under examples/, by their format line.
for f in $(find "$src/examples" -name '*.yaml' | sort); do
  name=$(echo "${f#"$src"/examples/}" | tr '/' '_')
  if grep -q '^format: mrsc/1' "$f"; then
    cp "$f" "$out/model_reader/$name"
  elif grep -q '^format: mrsc-construction/1' "$f"; then
    cp "$f" "$out/layout_reader/$name"
  fi
done

# One file per distinct line: $1 = directory, $2 = prefix; lines on standard input.
split_lines() {
  n=0
  sort -u | while IFS= read -r line; do
    n=$((n + 1))
    printf '%s' "$line" > "$1/$2-$n"
  done
}

# Rule texts as written in the examples' controllers, plus a few hand-written edge cases.
grep -rhoE "(IState|Comm|Act)\([^\"']*" "$src/examples" --include='*.yaml' | sed 's/[[:space:]]*$//' | split_lines "$out/rule_text" rule
printf '%s\n' 'IState(m0, <z>, m1) = 1' 'Comm(<z>, c0)' 'Act(<x>, *, {c0, c2}, <b>) = 0.5' \
  'IState(*, <a  b>, m2) = 1/3' 'Act(<x>, m1, {}, <y>) = 1e-3' | split_lines "$out/rule_text" hand

# Properties: those quoted in docs/exact-analysis.md and passed to parse_property in the tests.
{
  grep -ohE "[PR](\{\"[^\"]*\"\})?(=\?|[<>]=?[0-9./eE+-]+) \[[^]]*\]" "$src/docs/exact-analysis.md" || true
  grep -rhoE 'parse_property\("[^"\\]*"' "$src/tests" | sed 's/^parse_property("//; s/"$//' || true
} | split_lines "$out/property_parser" prop

for t in model_reader layout_reader rule_text property_parser; do
  echo "mrsc: $t: $(ls "$out/$t" | wc -l) seeds" >&2
done
