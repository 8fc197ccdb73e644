#!/bin/bash
# Inputs of the hostile-input CLI tests that are not committed (tests/CMakeLists.txt, "Hostile
# inputs"): nesting 100 000 deep, a 100 kB description with control characters, and copies of
# examples that a test may try to overwrite.
#   hostile_inputs.sh OUTDIR EXAMPLES_DIR
set -euo pipefail
out=$1 examples=$2
mkdir -p "$out"
open=$(head -c 100000 /dev/zero | tr '\0' '[')
close=$(head -c 100000 /dev/zero | tr '\0' ']')
printf '{"duration": %s%s}\n' "$open" "$close" > "$out/deep_duration.json"
printf '%s%s\n' "$open" "$close" > "$out/deep_top.json"
long=$(head -c 100000 /dev/zero | tr '\0' 'x')
sed "s/\"description\": \"[^\"]*\"/\"description\": \"evil\\\\u001b[31mred\\\\u0007\\\\nnext line $long\"/" \
  "$examples/slew_170.json" > "$out/long_description.json"
cp "$examples/slew_170.json" "$out/slew.json"
cp "$examples/docking_tumbling_target.json" "$examples/tumbling_target.csv" "$out/"
echo "hostile inputs in $out"
