#!/usr/bin/env bash
# Outputs on every exit path (app/cli/output_files.hpp, app/verbs/report_publish.hpp):
#   1. a verb stopped by SIGTERM or SIGINT mid-run (`montecarlo` with --json and --csv, `report`
#      building its folder) ends with the signal's status (143, 130), leaves no output and no
#      temporary, and an earlier output (a file, a report folder) stays byte for byte;
#   2. stale temporaries of killed runs (FILE.partial, FILE.partial.1 ... FILE.partial.120, and
#      DIR/.FILE.partial-XXXXXX) never block the output;
#   3. `trace --json` / `--markdown` onto a file trace scans (directly, through a symbolic link, a
#      path with `..`, a hard link) is refused, exit 2 naming the path, the file unchanged.
#   output_safety.sh ETALON WORK_DIR CAMPAIGN SCENARIO ERRATA_JSON
set -u
etalon=$1 work=$2 campaign=$3 scenario=$4 errata=$5
fail=0
no() { echo "output_safety: FAIL: $*"; fail=1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
temporaries() { find "$work" -name '.*.partial-*' | head -3; }
set -m   # background jobs keep SIGINT (a non-interactive shell would start them ignoring it)

# stopped SIGNAL SECONDS LOG ARGS...: etalon ARGS in the background, SIGNAL after SECONDS; its status.
stopped() {
  local sig=$1 after=$2 log=$3
  shift 3
  "$etalon" "$@" >"$log" 2>&1 &
  local pid=$!
  sleep "$after"
  kill -s "$sig" "$pid" 2>/dev/null || no "etalon $1 ended before the signal: $(tail -3 "$log")"
  wait "$pid"
}

# 1. Signals: a long campaign (a million runs) stopped after about a second.
long=(montecarlo "$campaign" --runs 1000000 --threads 2)
stopped TERM 1 "$work/term.log" "${long[@]}" --json "$work/new.json" --csv "$work/new.csv"
rc=$?
[ "$rc" -eq 143 ] || no "SIGTERM: exit $rc, expected 143 (128 + 15): $(tail -3 "$work/term.log")"
[ ! -e "$work/new.json" ] && [ ! -e "$work/new.csv" ] || no "SIGTERM: an output was written"
[ -z "$(temporaries)" ] || no "SIGTERM left $(temporaries)"
echo old json >"$work/old.json" && echo old csv >"$work/old.csv"
stopped INT 1 "$work/int.log" "${long[@]}" --json "$work/old.json" --csv "$work/old.csv"
rc=$?
[ "$rc" -eq 130 ] || no "SIGINT: exit $rc, expected 130 (128 + 2): $(tail -3 "$work/int.log")"
[ "$(cat "$work/old.json")" = "old json" ] && [ "$(cat "$work/old.csv")" = "old csv" ] ||
  no "SIGINT: the earlier outputs were changed"
[ -z "$(temporaries)" ] || no "SIGINT left $(temporaries)"

# The report's folder being built: an earlier report stays as it was, no .rep.partial-* beside it.
if command -v gnuplot >/dev/null; then
  fast=(--law "(5.7)-(5.12)" --duration 5 --witness-points 2 --errata-json "$errata")
  "$etalon" report "$work/rep" "${fast[@]}" --scenario "$scenario" >"$work/rep.log" 2>&1 ||
    no "the first report failed: $(tail -3 "$work/rep.log")"
  cp -a "$work/rep" "$work/rep.copy"
  stopped TERM 2 "$work/rep_term.log" report "$work/rep" "${fast[@]}" --campaign "$campaign" --campaign-runs 1000000
  rc=$?
  [ "$rc" -eq 143 ] || no "report, SIGTERM: exit $rc, expected 143: $(tail -3 "$work/rep_term.log")"
  diff -r "$work/rep" "$work/rep.copy" >/dev/null || no "report, SIGTERM: the earlier report was changed"
  [ -z "$(temporaries)" ] || no "report, SIGTERM left $(temporaries)"
  stopped TERM 2 "$work/rep_new.log" report "$work/rep_new" "${fast[@]}" --campaign "$campaign" --campaign-runs 1000000
  rc=$?
  [ "$rc" -eq 143 ] && [ ! -e "$work/rep_new" ] || no "report into a new folder, SIGTERM: exit $rc, folder $(ls -d "$work/rep_new" 2>&1)"
  [ -z "$(temporaries)" ] || no "report into a new folder, SIGTERM left $(temporaries)"
else
  echo "output_safety: report under a signal not run (no gnuplot on PATH)"
fi

# 2. Stale temporaries of earlier, killed runs do not block the output.
touch "$work/roots.json.partial" "$work/.roots.json.partial-AAAAAA"
for n in $(seq 1 120); do touch "$work/roots.json.partial.$n"; done
"$etalon" roots --p 1,0,0,0 --q 0.25,0,0,0 --json "$work/roots.json" >"$work/roots.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] && [ -s "$work/roots.json" ] || no "stale temporaries blocked --json: exit $rc, $(cat "$work/roots.log")"
[ "$(find "$work" -name '.roots.json.partial-*' | wc -l)" -eq 1 ] || no "the run left a temporary of its own"
rm -f "$work"/roots.json.partial* "$work/.roots.json.partial-AAAAAA"

# 3. trace never writes over a file it scans.
root=$work/root
mkdir -p "$root/symbolic" "$root/tests" "$root/runtime/flight" || exit 1
printf '// a header trace scans\n' >"$root/runtime/flight/law.hpp"
printf '# a build file trace scans\n' >"$root/tests/CMakeLists.txt"
cp -a "$root" "$work/root.copy"
ln -s "$root/runtime/flight/law.hpp" "$work/link.json"
ln "$root/tests/CMakeLists.txt" "$work/hard.md"
refused() {  # refused OPTION PATH: trace OPTION PATH exits 2 naming PATH as a scanned source
  "$etalon" trace --root "$root" "$1" "$2" >"$work/trace.log" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] && grep -qF -- "$1 '$2': is also the run's scanned source" "$work/trace.log" ||
    no "trace $1 $2: exit $rc, $(cat "$work/trace.log")"
}
refused --json "$root/runtime/flight/law.hpp"
refused --json "$work/link.json"
refused --json "$root/runtime/../runtime/flight/law.hpp"
refused --markdown "$work/hard.md"
(cd "$root/runtime/flight" && "$etalon" trace --root ../.. --markdown law.hpp) >"$work/trace.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -qF "is also the run's scanned source" "$work/trace.log" || no "trace --markdown law.hpp (relative): exit $rc"
diff -r "$root" "$work/root.copy" >/dev/null || no "trace changed a scanned file"
[ -z "$(temporaries)" ] || no "trace left $(temporaries)"

[ "$fail" -eq 0 ] && echo "output_safety: signals (SIGTERM 143, SIGINT 130, nothing left, earlier outputs kept), stale temporaries, trace over its inputs refused: ok"
exit $fail
