#!/bin/bash
# A scenario path and output paths with a byte that is not UTF-8 and a newline: the run writes its
# outputs (the JSON with U+FFFD in place of the byte, no nlohmann type_error after the CSV), the
# terminal gets the path escaped; an empty output path is refused before the run (exit 2).
#   cli_non_utf8_path.sh ETALON EXAMPLES_DIR OUTDIR
set -uo pipefail
etalon=$1 examples=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
scenario=$out/$'slew\xff\n.json' csv=$out/$'out\xff.csv' json=$out/$'out\xff.json'
cp "$examples/slew_170.json" "$scenario"
fail() { echo "FAIL: $*"; exit 1; }
stdout=$("$etalon" simulate "$scenario" --csv "$csv" --json "$json" 2>&1); rc=$?
echo "$stdout"
[ $rc -eq 0 ] || fail "exit status $rc, expected 0"
[ -s "$csv" ] || fail "no CSV"
[ -s "$json" ] || fail "no JSON"
grep -q $'"scenario": ".*slew\xef\xbf\xbd\\\\n.json"' "$json" || fail "the JSON does not carry the path with U+FFFD"
grep -qF 'slew\xFF\n.json' <<<"$stdout" || fail "the terminal did not get the path escaped"
[ "$(grep -c $'\xff' <<<"$stdout")" -eq 0 ] || fail "a raw 0xFF byte reached the terminal"
stdout=$("$etalon" simulate "$scenario" --csv "" 2>&1); rc=$?
echo "$stdout"
[ $rc -eq 2 ] || fail "--csv '': exit status $rc, expected 2"
grep -qF "an empty path" <<<"$stdout" || fail "--csv '': not refused as an empty path"
echo "non-UTF-8 path: PASS"
