#!/bin/bash
# Inputs of the hostile-input CLI tests that are not committed (tests/CMakeLists.txt, "Hostile
# inputs"): nesting 100 000 deep, a 100 kB description with control characters, nested unknown
# keys with control characters or of 1 MB, and copies of examples that a test may try to overwrite.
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
# Nested unknown keys (docs/scenario.md): one with an escape sequence and a bidi override, one of
# 1 MB, each in "model" of a scenario and in "criteria" of a campaign.
body=$(sed '$d' "$examples/slew_170.json")   # without its closing brace
printf '%s,\n  "model": {"evil\\u001b[31m\\u202eyek": 1}\n}\n' "$body" > "$out/nested_key_controls.json"
key=$(head -c 1000000 /dev/zero | tr '\0' 'k')
printf '%s,\n  "model": {"%s": 1}\n}\n' "$body" "$key" > "$out/nested_key_1mb.json"
campaign=$(cat "$examples/montecarlo-regular.json")
printf '%s\n' "${campaign/'"criteria": {'/'"criteria": {"'$key'": 1, '}" > "$out/campaign_key_1mb.json"
printf '%s\n' "${campaign/'"criteria": {'/'"criteria": {"evil\u001b[31m\u202eyek": 1, '}" > "$out/campaign_key_controls.json"
cp "$examples/slew_170.json" "$out/slew.json"
cp "$examples/docking_tumbling_target.json" "$examples/tumbling_target.csv" "$out/"
echo "hostile inputs in $out"
