#!/usr/bin/env bash
# The README's claim "adding a law is one new file in symbolic/laws/", checked the way a new
# contributor would make it true (the `one_file_law` test). On a scratch copy of the repository,
# law (7.1)-(7.6) is added as a copy of symbolic/laws/law_5_7_5_12.cpp with only its equation
# numbers changed, and nothing else is edited. Then: configure, build `etalon`, `etalon generate`,
# build everything, and require that the new law gets its header, is proved by `etalon verify`
# (alone, and among all laws in numeric equation order), is cross-checked on Simbody by
# `etalon crosscheck`, and that the copy's catalogue-wide tests (every test whose assertions range
# over the catalogue, listed at catalogue_tests below) pass with it.
#
#   one_file_law.sh SRC_ROOT WORK_DIR [JOBS]
#
# SRC_ROOT: the top of a git work tree; its tracked and untracked-but-not-ignored files are copied
# (so no build/ directory). WORK_DIR/src (and its build/, WORK_DIR/src/build) is removed at the start (refused
# unless the marker WORK_DIR/.one_file_law says an earlier run made them) and left at the end.
# The generator is CMake's default, or $CMAKE_GENERATOR (the CTest registration passes the parent's).
set -euo pipefail

die() { echo "one_file_law: FAIL: $*" >&2; exit 1; }
phase_name='' phase_start=$SECONDS
phase() {  # phase NAME: ends the current phase (printing its seconds), starts NAME ('' = none)
  [[ -z $phase_name ]] || echo "== $phase_name: $((SECONDS - phase_start)) s"
  phase_name=$1 phase_start=$SECONDS
  [[ -z $phase_name ]] || echo "== $phase_name"
}
trap 'phase ""' EXIT
# json_check FILE PYTHON_CONDITION MESSAGE: the condition on the parsed JSON `j` must hold.
json_check() {
  python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); sys.exit(0 if eval(sys.argv[2]) else 1)' \
    "$1" "$2" || die "$3 (see $1)"
}

[[ $# -eq 2 || $# -eq 3 ]] || { echo "usage: one_file_law.sh SRC_ROOT WORK_DIR [JOBS]" >&2; exit 2; }
jobs=${3:-$(nproc)}
[[ -d $1 ]] || die "SRC_ROOT '$1' is not a directory"
src_root=$(cd "$1" && pwd -P)
top=$(git -C "$src_root" rev-parse --show-toplevel 2>/dev/null) ||
  die "SRC_ROOT '$1' is not a git work tree"
[[ $(cd "$top" && pwd -P) == "$src_root" ]] || die "SRC_ROOT '$1' is not the top of its git work tree ($top)"
mkdir -p "$2"
work=$(cd "$2" && pwd -P)
case "$src_root/" in "$work/src/"* | "$work/build/"*)
  die "SRC_ROOT '$1' lies in WORK_DIR/src or WORK_DIR/build, which this script removes" ;;
esac
case "$work/" in "$src_root/"*)  # else the copy would copy itself
  git -C "$src_root" check-ignore -q "$work" || die "WORK_DIR '$2' lies in SRC_ROOT and is not git-ignored" ;;
esac
# The build inside the copy, at the same place relative to its sources as the parent's build/:
# with CCACHE_BASEDIR above both (scripts/quickstart), every file the new law does not change is
# the parent build's object from ccache, not a second compilation.
src=$work/src build=$work/src/build new_law=symbolic/laws/law_7_1_7_6.cpp
for d in "$src" "$build"; do  # remove only what an earlier run made
  [[ ! -e $d || -e $work/.one_file_law ]] || die "$d exists but was not made by this script; remove it yourself"
done
touch "$work/.one_file_law"

phase "copy the files git knows from $src_root to $src"
rm -rf "$src" "$build"
mkdir -p "$src"
# Files deleted in the work tree but still in the index are skipped.
git -C "$src_root" ls-files -z --cached --others --exclude-standard |
  (cd "$src_root" && while IFS= read -r -d '' f; do
     if [[ -e $f || -L $f ]]; then printf '%s\0' "$f"; fi
   done) |
  tar -C "$src_root" --null --no-recursion -T - -cf - | tar -C "$src" -xf - || die "copying failed"
[[ -f $src/CMakeLists.txt && -f $src/symbolic/laws/law_5_7_5_12.cpp ]] ||
  die "the copy lacks CMakeLists.txt or symbolic/laws/law_5_7_5_12.cpp"
[[ ! -e $src/build ]] || die "the copy holds a build/ directory"
[[ ! -e $src/$new_law ]] || die "$new_law already exists in SRC_ROOT: nothing to demonstrate"
echo "copied $(find "$src" -type f | wc -l) files"

phase "add $new_law: a copy of law_5_7_5_12.cpp with equations (7.1)-(7.6)"
cd "$src"
cp symbolic/laws/law_5_7_5_12.cpp "$new_law"
sed -i 's/(5\.7)-(5\.12)/(7.1)-(7.6)/' "$new_law"
grep -qF '"(7.1)-(7.6)"' "$new_law" ||
  die "$new_law has no \"(7.1)-(7.6)\": law_5_7_5_12.cpp no longer says \"(5.7)-(5.12)\"; update this script"
diff symbolic/laws/law_5_7_5_12.cpp "$new_law" || true

phase "configure $build (Release) and build etalon"
# Without the benchmarks: they would add GiNaC's unsimplified kernels to the copy's etalon.
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DETALON_BENCH=OFF -DETALON_WERROR="${ETALON_WERROR:-OFF}" ||
  die "configure failed"
cmake --build "$build" --target etalon -j "$jobs" || die "building etalon failed"
etalon=$build/app/etalon
[[ -x $etalon ]] || die "no $etalon after building the etalon target"

phase "etalon generate --root $src"
"$etalon" generate --root "$src" || die "etalon generate failed"
[[ -f $src/generated/law_7_1_7_6.hpp ]] || die "etalon generate wrote no generated/law_7_1_7_6.hpp"
"$etalon" generate --check --root "$src" || die "generated/ is stale right after etalon generate"

# The tests whose assertions range over the whole catalogue and must meet a new law without an
# edit: the catalogue's rules and order (with the probe law last), every law proved and derived
# (prover), its special case (2.10) and errata rows (quaternion-gain laws), its shape and generated
# file (vector laws, codegen), every generated kernel against its derivation, the runtime front end,
# the transient peaks and the Simbody hemisphere check on every law. (The rest of the copy's suite
# tests fixed laws or is this repository's suite, which CI runs anyway; the Simbody cross-check of
# the new law is `etalon crosscheck` below.)
catalogue_tests=(test_symbolic_catalogue test_symbolic_prover test_symbolic_quaternion_gain_laws
                 test_symbolic_vector_laws test_symbolic_codegen test_probe_law_symbolic
                 test_generated_kernels test_runtime_law_kernel test_runtime_transient_peaks
                 test_verify_simbody_hemisphere)
# etalon again too: its runtime catalogue (crosscheck) is the generated one, now with the new law.
phase "build etalon ${catalogue_tests[*]}"
cmake --build "$build" -j "$jobs" --target etalon "${catalogue_tests[@]}" ||
  die "building etalon and the catalogue tests failed"

phase "etalon verify --law (7.1)-(7.6)"
"$etalon" verify --law "(7.1)-(7.6)" --witness-points 4 --json "$work/verify_7_1_7_6.json" ||
  die "etalon verify --law (7.1)-(7.6) failed"
json_check "$work/verify_7_1_7_6.json" \
  '[l["id"] for l in j["laws"]] == ["law_7_1_7_6"] and j["laws"][0]["proved"] is True' \
  "verify --law (7.1)-(7.6) did not report law_7_1_7_6 proved"

phase "etalon verify (every law)"
"$etalon" verify --json "$work/verify_all.json" || die "etalon verify (every law) failed"
json_check "$work/verify_all.json" '"law_7_1_7_6" in [l["id"] for l in j["laws"]]' \
  "verify (every law) does not list law_7_1_7_6"
order='["law_5_1_5_6", "law_5_7_5_12", "law_7_1_7_6"]'
json_check "$work/verify_all.json" "[l['id'] for l in j['laws'] if l['id'] in $order] == $order" \
  "verify (every law) does not list $order in this order"

phase "etalon crosscheck --duration 20"
"$etalon" crosscheck --duration 20 --json "$work/crosscheck.json" || die "etalon crosscheck failed"
json_check "$work/crosscheck.json" 'any(c["law"] == "law_7_1_7_6" for c in j["cases"])' \
  "crosscheck has no case for law law_7_1_7_6"

phase "ctest in $build: ${catalogue_tests[*]}"
pattern="^($(IFS='|'; echo "${catalogue_tests[*]}"))\$"
n=$(ctest --test-dir "$build" -N -R "$pattern" | sed -n 's/^Total Tests: *//p')
[[ ${n:-0} -eq ${#catalogue_tests[@]} ]] || die "the copy's build has $n of the ${#catalogue_tests[@]} catalogue tests"
ctest --test-dir "$build" -j "$jobs" -R "$pattern" --output-on-failure ||
  die "the copy's catalogue tests failed"

phase ''
echo "one_file_law: PASS: one new file in symbolic/laws/ made law_7_1_7_6 generated, proved," \
     "cross-checked and tested ($n catalogue tests); $SECONDS s in all; trees left in $work"
