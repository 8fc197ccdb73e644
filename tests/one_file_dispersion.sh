#!/usr/bin/env bash
# "A campaign's dispersion is one new file in runtime/campaign/dispersions/", checked the way a
# contributor would make it true (the `one_file_dispersion` test). On a scratch copy of the
# repository, runtime/campaign/dispersions/mu_tolerance.cpp is added (the run's exactness tolerance
# times a factor drawn from its own stream) and nothing else is edited. Then: configure, build
# `etalon`, and require that
#  - a campaign file with "dispersions": {..., "mu_tolerance": {"scale": [2, 3]}} is read (its
#    envelope refused naming "dispersions.mu_tolerance.scale", an unknown key refused naming it among
#    the known ones), described ("mu_tolerance x2-3");
#  - `etalon montecarlo --dry-run` gives it its column, last before "refusal", checks that each draw
#    reached the built run, and leaves every other column of every row as without it;
#  - `etalon montecarlo` flies the campaign with it, each run's figures those of the campaign without.
#
#   one_file_dispersion.sh SRC_ROOT WORK_DIR [JOBS]
#
# SRC_ROOT: the top of a git work tree; its tracked and untracked-but-not-ignored files are copied.
# WORK_DIR/src (with its build/) is removed at the start (refused unless the marker
# WORK_DIR/.one_file_dispersion says an earlier run made it) and left at the end. With CCACHE_BASEDIR
# above SRC_ROOT and WORK_DIR, every file but the new one and the anchor list comes from ccache.
set -euo pipefail

die() { echo "one_file_dispersion: FAIL: $*" >&2; exit 1; }
[[ $# -eq 2 || $# -eq 3 ]] || { echo "usage: one_file_dispersion.sh SRC_ROOT WORK_DIR [JOBS]" >&2; exit 2; }
jobs=${3:-$(nproc)}
new_file=runtime/campaign/dispersions/mu_tolerance.cpp
source "$(dirname "${BASH_SOURCE[0]}")/scratch_tree.sh"
scratch_tree one_file_dispersion "$1" "$2"
[[ -d $src/runtime/campaign/dispersions ]] || die "the copy lacks runtime/campaign/dispersions/"
[[ ! -e $src/$new_file ]] || die "$new_file already exists in SRC_ROOT: nothing to demonstrate"

echo "== add $new_file"
cp "$src_root/tests/dispersion_fixture/mu_tolerance.cpp" "$src/$new_file" || die "copying the dispersion failed"

echo "== configure $build (Release) and build etalon"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DETALON_BENCH=OFF -DETALON_WERROR="${ETALON_WERROR:-OFF}" \
  >"$work/configure.log" || { cat "$work/configure.log"; die "configure failed"; }
grep -q 'dispersion_anchor::mu_tolerance()' "$build/runtime/dispersion_anchors.cpp" ||
  die "the anchor list does not reference the new file"
cmake --build "$build" --target etalon -j "$jobs" || die "building etalon failed"
etalon=$build/app/etalon
[[ -x $etalon ]] || die "no $etalon after building the etalon target"

echo "== campaign files: tests/campaigns/coning_sampled.json without and with mu_tolerance"
python3 - "$src/tests/campaigns/coning_sampled.json" "$work" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["runs"] = 6
json.dump(c, open(sys.argv[2] + "/without.json", "w"))
c["dispersions"]["mu_tolerance"] = {"scale": [2, 3]}
json.dump(c, open(sys.argv[2] + "/with.json", "w"))
c["dispersions"]["mu_tolerance"] = {"scale": [2, 9]}
json.dump(c, open(sys.argv[2] + "/bad.json", "w"))
c["dispersions"]["mu_tolerance"] = {"scale": [2, 3]}
c["dispersions"]["mu_tolerancee"] = 1
json.dump(c, open(sys.argv[2] + "/unknown.json", "w"))
PY
set +e
"$etalon" montecarlo "$work/bad.json" --dry-run >"$work/bad.log" 2>&1; rc=$?
set -e
[[ $rc -eq 2 ]] && grep -qF '"dispersions.mu_tolerance.scale" must be an interval [lo, hi] within [0.5, 4]' "$work/bad.log" ||
  { cat "$work/bad.log"; die "its envelope is not checked (exit $rc)"; }
set +e
"$etalon" montecarlo "$work/unknown.json" --dry-run >"$work/unknown.log" 2>&1; rc=$?
set -e
[[ $rc -eq 2 ]] && grep -qF '"dispersions.mu_tolerancee" (known: attitude, rate, inertia, gains, program, gyro_bias, mu_tolerance)' "$work/unknown.log" ||
  { cat "$work/unknown.log"; die "an unknown key is not refused naming it among the known ones (exit $rc)"; }

echo "== etalon montecarlo --dry-run, without and with"
for k in without with; do
  "$etalon" montecarlo "$work/$k.json" --dry-run --csv "$work/$k.dry.csv" --json "$work/$k.dry.json" >"$work/$k.dry.log" ||
    { cat "$work/$k.dry.log"; die "dry run of $k.json failed"; }
done
cat "$work/with.dry.log"
grep -qF 'mu_tolerance x2-3' "$work/with.dry.log" || die "the description does not name it"
python3 - "$work" <<'PY' || die "the dry run does not carry it, or changed another column"
import csv, json, sys
w = sys.argv[1]
a = list(csv.reader(open(w + "/without.dry.csv")))
b = list(csv.reader(open(w + "/with.dry.csv")))
assert b[0][-2:] == ["mu_tolerance_scale", "refusal"], b[0][-3:]
assert len(a) == len(b) == 7, (len(a), len(b))
for ra, rb in zip(a, b):
    assert rb[:-2] + rb[-1:] == ra, "a column other than its own changed"
for r in b[1:]:
    assert 2 <= float(r[-2]) <= 3, r[-2]
reached = json.load(open(w + "/with.dry.json"))["dispersions_reached"]
assert reached["mu_tolerance"] == {"checked": 6, "mismatched": 0}, reached
print("dry run: its column last, every draw in [2, 3] reached the run, every other column unchanged")
PY

echo "== etalon montecarlo, without and with"
for k in without with; do
  set +e
  "$etalon" montecarlo "$work/$k.json" --threads 2 --csv "$work/$k.csv" >"$work/$k.log"; rc=$?
  set -e
  [[ $rc -le 1 ]] || { cat "$work/$k.log"; die "montecarlo $k.json failed (exit $rc)"; }
done
cmp "$work/without.csv" "$work/with.csv" || die "the runs' figures differ with it (it changes only the tolerance)"

echo "one_file_dispersion: PASS: one new file in runtime/campaign/dispersions/ made \"mu_tolerance\" parsed," \
     "drawn, applied, described and checked by the dry run; trees left in $work"
