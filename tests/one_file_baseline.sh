#!/usr/bin/env bash
# "A classical baseline is one new file in runtime/flight/baselines/", checked the way a contributor
# would make it true (the `one_file_baseline` test). On a scratch copy of the repository,
# basilisk_mrp_pd.cpp is copied to basilisk_mrp_pd_twin.cpp with only its id changed (sed), and
# nothing else is edited. Then: configure, build `etalon`, and require that
#  - `etalon baselines` lists baseline:basilisk_mrp_pd_twin after the four of the registry;
#  - `etalon simulate` flies a scenario file with "law": "baseline:basilisk_mrp_pd_twin" (sampled,
#    so the sign switches and the linearization on J's principal axes are exercised), names it in
#    its JSON, and gives the original's JSON and CSV figure for figure;
#  - `etalon montecarlo` flies a small campaign with both in "laws", names the twin in its summary
#    and per-run CSV, and gives it the original's figures, run by run.
#
#   one_file_baseline.sh SRC_ROOT WORK_DIR [JOBS]
#
# SRC_ROOT: the top of a git work tree; its tracked and untracked-but-not-ignored files are copied.
# WORK_DIR/src (with its build/) is removed at the start (refused unless the marker
# WORK_DIR/.one_file_baseline says an earlier run made it) and left at the end. The generator is
# CMake's default, or $CMAKE_GENERATOR. With CCACHE_BASEDIR above SRC_ROOT and WORK_DIR, every file
# but the new one and the anchor list is the parent build's object from ccache.
set -euo pipefail

die() { echo "one_file_baseline: FAIL: $*" >&2; exit 1; }
[[ $# -eq 2 || $# -eq 3 ]] || { echo "usage: one_file_baseline.sh SRC_ROOT WORK_DIR [JOBS]" >&2; exit 2; }
jobs=${3:-$(nproc)}
original=basilisk_mrp_pd twin=basilisk_mrp_pd_twin
new_file=runtime/flight/baselines/$twin.cpp
source "$(dirname "${BASH_SOURCE[0]}")/scratch_tree.sh"
scratch_tree one_file_baseline "$1" "$2"
[[ -f $src/runtime/flight/baselines/$original.cpp ]] || die "the copy lacks runtime/flight/baselines/$original.cpp"
[[ ! -e $src/$new_file ]] || die "$new_file already exists in SRC_ROOT: nothing to demonstrate"

echo "== add $new_file: a copy of $original.cpp under the id $twin"
cd "$src"
sed "s/\\b$original\\b/$twin/g" "runtime/flight/baselines/$original.cpp" >"$new_file"
grep -q "ETALON_REGISTER_BASELINE(.*, $twin, " "$new_file" ||
  die "$new_file does not register $twin: $original.cpp no longer ends with ETALON_REGISTER_BASELINE(..., $original, ...)"
diff "runtime/flight/baselines/$original.cpp" "$new_file" || true

echo "== configure $build (Release) and build etalon"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DETALON_BENCH=OFF -DETALON_WERROR="${ETALON_WERROR:-OFF}" \
  >"$work/configure.log" || { cat "$work/configure.log"; die "configure failed"; }
cmake --build "$build" --target etalon -j "$jobs" || die "building etalon failed"
etalon=$build/app/etalon
[[ -x $etalon ]] || die "no $etalon after building the etalon target"

echo "== etalon baselines"
"$etalon" baselines --json "$work/baselines.json" | tee "$work/baselines.txt" || die "etalon baselines failed"
python3 - "$work/baselines.json" "$twin" <<'PY' || die "etalon baselines does not list the twin after the four"
import json, sys
names = [b["name"] for b in json.load(open(sys.argv[1]))["baselines"]]
expected = ["baseline:" + k for k in ("quaternion_pd", "hysteretic_quaternion_pd", "mrp_pd_j_scaled",
                                      "basilisk_mrp_pd", sys.argv[2])]
print("listed:", ", ".join(names))
sys.exit(0 if names == expected else 1)
PY

echo "== etalon simulate: baseline:$original and baseline:$twin"
# The chattering example: sampled at 100 Hz with attitude noise from 179.5 deg, on J's principal axes.
for id in $original $twin; do
  sed "s/\"baseline:quaternion_pd\"/\"baseline:$id\"/" "$src/examples/baselines-chatter-179.5.json" >"$work/$id.scenario.json"
  grep -q "\"baseline:$id\"" "$work/$id.scenario.json" || die "examples/baselines-chatter-179.5.json no longer flies baseline:quaternion_pd"
  "$etalon" simulate "$work/$id.scenario.json" --duration 20 --json "$work/$id.json" --csv "$work/$id.csv" \
    >"$work/$id.simulate.log" || { cat "$work/$id.simulate.log"; die "simulate baseline:$id failed"; }
  grep -qF "baseline:$id" "$work/$id.simulate.log" || die "simulate's summary does not name baseline:$id"
done
cmp "$work/$original.csv" "$work/$twin.csv" || die "the twin's CSV differs from the original's"
python3 - "$work/$original.json" "$work/$twin.json" "$original" "$twin" <<'PY' || die "the twin's simulate JSON differs from the original's"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b["law"] == "baseline:" + sys.argv[4] and a["law"] == "baseline:" + sys.argv[3], (a["law"], b["law"])
assert b["baseline"] is True
for j in (a, b):
    j.pop("law"); j.pop("scenario")  # the scenario file's path differs
diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
print("simulate: the twin's JSON equals the original's but for its name" if not diff else f"differs: {diff}")
sys.exit(1 if diff else 0)
PY

echo "== etalon montecarlo: both in \"laws\""
python3 - "$src/tests/campaigns/baselines_small.json" "$work/campaign.json" "$original" "$twin" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["laws"] = ["baseline:" + sys.argv[3], "baseline:" + sys.argv[4]]
c["runs"] = 8
json.dump(c, open(sys.argv[2], "w"))
PY
"$etalon" montecarlo "$work/campaign.json" --threads 2 --json "$work/mc.json" --csv "$work/mc.csv" >"$work/mc.log" ||
  { cat "$work/mc.log"; die "montecarlo failed"; }
grep -qF "baseline:$twin" "$work/mc.log" || die "montecarlo's summary does not name baseline:$twin"
python3 - "$work/mc.json" "$work/mc.csv" "$original" "$twin" <<'PY' || die "the twin's campaign figures differ from the original's"
import csv, json, sys
j = json.load(open(sys.argv[1]))
a, b = ("baseline:" + k for k in sys.argv[3:5])
laws = {l["law"]: l for l in j["laws"]}
assert list(laws) == [a, b], list(laws)
la, lb = dict(laws[a]), dict(laws[b])
la.pop("law"); lb.pop("law")
diff = sorted(k for k in set(la) | set(lb) if la.get(k) != lb.get(k))
assert not diff, f"summaries differ in {diff}"
rows = list(csv.DictReader(open(sys.argv[2])))
ra = [{k: v for k, v in r.items() if k != "law"} for r in rows if r["law"] == a]
rb = [{k: v for k, v in r.items() if k != "law"} for r in rows if r["law"] == b]
assert ra and ra == rb, f"per-run rows differ ({len(ra)} and {len(rb)} rows)"
print(f"montecarlo: {len(rb)} runs of {b}, figure for figure those of {a}")
PY

echo "one_file_baseline: PASS: one new file in runtime/flight/baselines/ made baseline:$twin listed, simulated" \
     "and flown in a campaign with the original's figures; trees left in $work"
