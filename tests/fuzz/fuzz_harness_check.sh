#!/usr/bin/env bash
# run_fuzz.sh can fail: with fake_etalon.sh breaking each clause of the contract it must exit 1 and
# count every kind of failure; with a fake that refuses every file properly it must exit 0.
#   fuzz_harness_check.sh MUTATOR CHECKER WORK SOURCE...
set -u
here=$(cd "$(dirname "$0")" && pwd)
mutator=$1 checker=$2 work=$3
shift 3
fail=0
rm -rf "$work"
mkdir -p "$work"
FAKE_ETALON=bad ETALON_FUZZ_TIMEOUT=1 ETALON_FUZZ_COUNT=24 \
  bash "$here/run_fuzz.sh" "$here/fake_etalon.sh" "$mutator" "$checker" "$work/bad" 24 "$@" >"$work/bad.log" 2>&1
rc=$?
cat "$work/bad.log"
[ "$rc" -eq 1 ] || { echo "fuzz_harness_check: FAIL: run_fuzz exited $rc on the breaking fake, expected 1"; fail=1; }
for kind in crash hang exit70 bad_status nonfinite nonfinite_stdout output_after_refusal missing_output \
            refusal_unnamed raw_control injected; do
  grep -qE "failures:.* $kind=[1-9]" "$work/bad.log" ||
    { echo "fuzz_harness_check: FAIL: no $kind counted on the breaking fake"; fail=1; }
done
FAKE_ETALON=good ETALON_FUZZ_COUNT=24 \
  bash "$here/run_fuzz.sh" "$here/fake_etalon.sh" "$mutator" "$checker" "$work/good" 24 "$@" >"$work/good.log" 2>&1
rc=$?
cat "$work/good.log"
[ "$rc" -eq 0 ] || { echo "fuzz_harness_check: FAIL: run_fuzz exited $rc on the fake that refuses properly, expected 0"; fail=1; }
[ "$fail" -eq 0 ] && echo "fuzz_harness_check: every kind of breach detected; a proper run passes"
exit $fail
