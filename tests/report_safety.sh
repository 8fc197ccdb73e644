#!/usr/bin/env bash
# `etalon report` against hostile input and failures (report/report_directory.hpp, report/gnuplot.hpp):
#   1. a scenario whose file name holds a newline, gnuplot's `system "..."`, quotes, $(...),
#      backquotes and a backslash: exit 0, no command run (no MARKER file anywhere), the name on the
#      page escaped, nothing of it in the gnuplot script but its [A-Za-z0-9_-] bytes;
#   2. two files slew.json in two folders: two figures, two rows, every id on the page distinct,
#      each figure and data file under its own id and otherwise the same bytes, every img src
#      percent-encoded and naming a file that exists;
#   3. DIR an input, or holding one, or a directory that is not a report: exit 2, nothing touched;
#   4. a re-run that fails after the work (a gnuplot that fails, first on PATH) and a re-run refused
#      (a malformed scenario): the old DIR byte for byte, no temporary left beside it;
#   5. a re-run that succeeds replaces DIR whole (the old run's extra figure gone);
#   6. Monte Carlo campaigns (--campaign, 50 runs): a plain one and one whose file name is as hostile
#      as the scenario's: each its section, its summary table and its four figures (files that
#      exist, named on the page), the hostile name escaped on the page only, nothing run; DIR
#      holding a campaign: exit 2; a malformed campaign: exit 2 naming the file and the key, nothing
#      written (no new DIR, an old one byte for byte);
#   7. an earlier report holding a file of the user's (DIR/data/notes.txt, a folder in plots/) or a
#      file of the report's changed since (its manifest, .etalon-manifest): exit 2 naming it, the
#      directory untouched.
#   report_safety.sh ETALON WORK_DIR ERRATA_JSON SCENARIO BAD_SCENARIO CAMPAIGN BAD_CAMPAIGN
set -u
etalon=$1 work=$2 errata=$3 scenario=$4 bad=$5 campaign=$6 bad_campaign=$7
fail=0
no() { echo "report_safety: FAIL: $*"; fail=1; }
rm -rf "$work"
mkdir -p "$work/in/a" "$work/in/b" "$work/in/c" "$work/in/h" "$work/cwd" "$work/fakebin" || exit 1
cp "$scenario" "$work/in/a/slew.json" && cp "$scenario" "$work/in/b/slew.json" || exit 1
evil=$'evil\nsystem "touch MARKER"\n'"'\$(touch MARKER2)\`touch MARKER3\`\\\\\".json"
cp "$scenario" "$work/in/h/$evil" || exit 1
evil_campaign=$'camp\nsystem "touch MARKER"\n'"'\$(touch MARKER2)\`touch MARKER3\`\\\\\".json"
cp "$campaign" "$work/in/c/regular.json" && cp "$campaign" "$work/in/h/$evil_campaign" || exit 1
campaigns=(--campaign "$work/in/c/regular.json" --campaign "$work/in/h/$evil_campaign" --campaign-runs 50)
fast=(--law "(5.7)-(5.12)" --duration 5 --witness-points 2 --errata-json "$errata")
report() { (cd "$work/cwd" && "$etalon" report "$@") >"$work/last.log" 2>&1; }
markers() { find "$work" -name 'MARKER*' | head -3; }
temporaries() { find "$work" -maxdepth 1 -name '.rep.*' | head -3; }

# 1, 2 and 6: hostile names, two same-stem files, two campaigns.
report "$work/rep" "${fast[@]}" --scenario "$work/in/a/slew.json" --scenario "$work/in/b" --scenario "$work/in/h/$evil" \
  "${campaigns[@]}"
rc=$?
[ "$rc" -eq 0 ] || no "the report exited $rc, expected 0: $(tail -3 "$work/last.log")"
[ -z "$(markers)" ] || no "gnuplot ran an injected command: $(markers)"
page=$work/rep/index.html
[ -f "$page" ] || { no "no page $page"; exit 1; }
# The name, escaped: \n for the newline, &quot; &#39; for the quotes.
grep -qF 'evil\nsystem &quot;touch MARKER&quot;\n&#39;$(touch MARKER2)`touch MARKER3`\\&quot;.json' "$page" ||
  no "the page does not show the hostile file name escaped"
script=$work/rep/plots.gp
grep -q '"' "$script" && no "the gnuplot script holds a double quote"
grep -q '`' "$script" && no "the gnuplot script holds a backquote"
grep -qF '$(' "$script" && no "the gnuplot script holds \$("
grep -qE '^[[:space:]]*(system|!|shell|load|call)' "$script" && no "the gnuplot script runs a command"
# Every quoted literal is generated text (report/gnuplot.hpp's alphabet).
if grep -o "'[^']*'" "$script" | LC_ALL=C grep -vqP "^'([A-Za-z0-9 _.,:+()/|*=^{}%\\[\\]-]|[\\x80-\\xff])*'\$"; then
  no "a literal of the gnuplot script is not generated text"
fi
grep -qF 'camp\nsystem &quot;touch MARKER&quot;\n&#39;$(touch MARKER2)`touch MARKER3`\\&quot;.json' "$page" ||
  no "the page does not show the hostile campaign file name escaped"
# 6: each campaign its section, its table (one row per law, each with its statement) and four figures.
[ "$(grep -c '<table id="campaign_[12]_[A-Za-z0-9_-]*_laws">' "$page")" -eq 2 ] || no "not 2 campaign tables on the page"
[ "$(grep -c '<td>converged in &gt;= ' "$page")" -eq 8 ] || no "not 8 campaign rows with a statement (4 laws x 2)"
[ "$(ls "$work/rep/plots" | grep -c '^campaign_')" -eq 10 ] || no "not 10 campaign figures (5 per campaign): $(ls "$work/rep/plots")"
for q in settling torque mu_error phi0; do
  for id in campaign_1_regular "$(ls "$work/rep/plots" | sed -n "s/^\(campaign_2_[A-Za-z0-9_-]*\)_$q\.svg\$/\1/p")"; do
    [ -s "$work/rep/plots/${id}_$q.svg" ] || no "no campaign figure plots/${id}_$q.svg"
    [ -s "$work/rep/data/${id}_$q.dat" ] || no "no campaign data data/${id}_$q.dat"
    grep -qF "<img src=\"plots/${id}_$q.svg\"" "$page" || no "the page does not show plots/${id}_$q.svg"
  done
done
grep -q 'Never settled, not plotted: law_' "$page" || no "no caption counts the runs that never settled"
rows=$(grep -c '<tr><td><a href="#scenario_' "$page")
[ "$rows" -eq 3 ] || no "$rows scenario rows, expected 3"
for id in scenario_1_slew scenario_2_slew; do
  [ -s "$work/rep/plots/$id.svg" ] || no "no figure plots/$id.svg"
done
[ "$(ls "$work/rep/plots" | grep -c '^scenario_')" -eq 3 ] || no "not 3 scenario figures: $(ls "$work/rep/plots")"
# Same data, own files: the two copies of slew.json give figures and data files that name their
# own id and are otherwise byte for byte the same.
same_but_id() {  # same_but_id FILE_1 FILE_2: equal once scenario_1_slew and scenario_2_slew read ID
  grep -qF "scenario_1_slew" "$1" && grep -qF "scenario_2_slew" "$2" &&
    ! grep -qF "scenario_2_slew" "$1" && ! grep -qF "scenario_1_slew" "$2" &&
    cmp -s <(sed 's/scenario_1_slew/ID/g' "$1") <(sed 's/scenario_2_slew/ID/g' "$2")
}
for f in plots/scenario_%_slew.svg data/scenario_%_slew_runtime.dat data/scenario_%_slew_simbody.dat; do
  same_but_id "$work/rep/${f/\%/1}" "$work/rep/${f/\%/2}" ||
    no "${f/\%/1} and ${f/\%/2} are not the same data each under its own id"
done
dups=$(grep -o ' id="[^"]*"' "$page" | sort | uniq -d)
[ -z "$dups" ] || no "duplicate ids on the page: $dups"
srcs=$(grep -o ' \(src\|href\)="[^"]*"' "$page" | sed 's/^ [a-z]*="\(.*\)"$/\1/')
[ -n "$srcs" ] || no "no src or href on the page"
while IFS= read -r s; do
  [[ $s =~ ^#?[A-Za-z0-9._~/%-]+$ ]] || no "src/href not percent-encoded: $s"
  if [[ $s != \#* ]]; then
    f=$(printf '%b' "${s//%/\\x}")
    [ -f "$work/rep/$f" ] || no "src $s names no file"
  else
    grep -qF " id=\"${s#\#}\"" "$page" || no "href $s names no id"
  fi
done <<<"$srcs"

# 3: DIR must not be an input, hold one, or be another directory.
cp -a "$work/in" "$work/in.copy"
report "$work/in/a" "${fast[@]}" --scenario "$work/in/a"
rc=$?
[ "$rc" -eq 2 ] && grep -q "is or contains the input" "$work/last.log" || no "DIR = a scenario directory: exit $rc, $(cat "$work/last.log")"
report "$work/in" "${fast[@]}" --scenario "$work/in/a/slew.json"
rc=$?
[ "$rc" -eq 2 ] && grep -q "is or contains the input" "$work/last.log" || no "DIR holding a scenario: exit $rc, $(cat "$work/last.log")"
report "$work/in/a/slew.json" "${fast[@]}" --scenario "$work/in/a/slew.json"
rc=$?
[ "$rc" -eq 2 ] || no "DIR = the scenario file: exit $rc"
mkdir -p "$work/other" && echo keep >"$work/other/notes.txt"
report "$work/other" "${fast[@]}"
rc=$?
[ "$rc" -eq 2 ] && grep -q "holds 'notes.txt'" "$work/last.log" || no "DIR another directory: exit $rc, $(cat "$work/last.log")"
[ "$(cat "$work/other/notes.txt")" = keep ] || no "the other directory was touched"
report "$work/in/c" "${fast[@]}" --campaign "$work/in/c/regular.json" --campaign-runs 2
rc=$?
[ "$rc" -eq 2 ] && grep -q "is or contains the input" "$work/last.log" || no "DIR holding a campaign: exit $rc, $(cat "$work/last.log")"
diff -r "$work/in" "$work/in.copy" >/dev/null || no "an input was changed"

# 4: failed re-runs leave the old report as it was.
cp -a "$work/rep" "$work/rep.copy"
printf '#!/bin/sh\necho "fake gnuplot fails" >&2\nexit 3\n' >"$work/fakebin/gnuplot" && chmod +x "$work/fakebin/gnuplot"
(cd "$work/cwd" && PATH="$work/fakebin:$PATH" "$etalon" report "$work/rep" "${fast[@]}" --scenario "$work/in/a/slew.json") \
  >"$work/last.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] && grep -q "gnuplot .* failed (exit status 3" "$work/last.log" || no "a failing gnuplot: exit $rc, $(cat "$work/last.log")"
diff -r "$work/rep" "$work/rep.copy" >/dev/null || no "the failed run changed the old report"
[ -z "$(temporaries)" ] || no "the failed run left $(temporaries)"
report "$work/rep" "${fast[@]}" --scenario "$bad"
rc=$?
[ "$rc" -eq 2 ] || no "a malformed scenario: exit $rc, expected 2"
diff -r "$work/rep" "$work/rep.copy" >/dev/null || no "the refused run changed the old report"
[ -z "$(temporaries)" ] || no "the refused run left $(temporaries)"
report "$work/rep" "${fast[@]}" --campaign "$work/in/c/regular.json" --campaign "$bad_campaign" --campaign-runs 2
rc=$?
[ "$rc" -eq 2 ] && grep -qF "$(basename "$bad_campaign")': key \"runs\"" "$work/last.log" ||
  no "a malformed campaign: exit $rc, expected 2 naming the file and the key: $(cat "$work/last.log")"
diff -r "$work/rep" "$work/rep.copy" >/dev/null || no "the malformed campaign changed the old report"
report "$work/fresh" "${fast[@]}" --campaign "$bad_campaign"
rc=$?
[ "$rc" -eq 2 ] && [ ! -e "$work/fresh" ] || no "a malformed campaign into a new DIR: exit $rc, $work/fresh written"
[ -z "$(temporaries)" ] || no "the malformed campaign left $(temporaries)"

# 5: a successful re-run replaces DIR whole.
report "$work/rep" "${fast[@]}" --scenario "$work/in/b/slew.json"
rc=$?
[ "$rc" -eq 0 ] || no "the re-run exited $rc: $(tail -3 "$work/last.log")"
[ "$(ls "$work/rep/plots" | grep -c '^scenario_')" -eq 1 ] || no "the re-run kept old figures: $(ls "$work/rep/plots")"
[ "$(ls "$work/rep/plots" | grep -c '^campaign_')" -eq 0 ] || no "the re-run kept old campaign figures: $(ls "$work/rep/plots")"
[ "$(grep -c '<tr><td><a href="#scenario_' "$work/rep/index.html")" -eq 1 ] || no "the re-run's page has not 1 scenario row"
[ -z "$(temporaries)" ] || no "the re-run left $(temporaries)"
[ -z "$(markers)" ] || no "a command was run: $(markers)"
# 7. Nothing but the earlier report's own files is ever replaced.
cp -a "$work/rep" "$work/rep.clean"
foreign() {  # foreign WHAT NAMED: a re-run over $work/rep exits 2 naming NAMED, the directory as it was
  cp -a "$work/rep" "$work/rep.before"
  report "$work/rep" "${fast[@]}" --scenario "$work/in/a/slew.json"
  local rc=$?
  [ "$rc" -eq 2 ] && grep -qF "holds '$2', which $3" "$work/last.log" || no "$1: exit $rc, $(cat "$work/last.log")"
  diff -r "$work/rep" "$work/rep.before" >/dev/null || no "$1: the refused run changed the directory"
  [ -z "$(temporaries)" ] || no "$1: the refused run left $(temporaries)"
  rm -rf "$work/rep.before"
}
echo mine >"$work/rep/data/notes.txt"
foreign "a user's file in data/" data/notes.txt "the earlier report did not write"
[ "$(cat "$work/rep/data/notes.txt" 2>/dev/null)" = mine ] || no "the user's data/notes.txt was not kept"
rm "$work/rep/data/notes.txt" && mkdir "$work/rep/plots/mine"
foreign "a user's folder in plots/" plots/mine "the earlier report did not write"
rmdir "$work/rep/plots/mine" && echo '<!-- a note of mine -->' >>"$work/rep/index.html"
foreign "a changed index.html" index.html "was changed since the earlier report wrote it"
rm -rf "$work/rep" && cp -a "$work/rep.clean" "$work/rep"
report "$work/rep" "${fast[@]}" --scenario "$work/in/a/slew.json"
rc=$?
[ "$rc" -eq 0 ] && [ -f "$work/rep/.etalon-manifest" ] || no "the report over its own earlier report: exit $rc, $(tail -3 "$work/last.log")"

[ "$fail" -eq 0 ] && echo "report_safety: hostile names, same stems, campaigns, DIR checks, failed and refused re-runs, replacement, foreign files kept: ok"
exit $fail
