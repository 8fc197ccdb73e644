#!/usr/bin/env bash
# `etalon design --controller-for-mu-error TOL --scenario FILE` against `etalon simulate`: at the
# rate it finds the case's own simulate run is within TOL, one hertz below it is not (the
# `cli_design_controller_rate` test). A rate range that cannot meet TOL exits 4.
#   controller_rate_check.sh ETALON SCENARIO WORK_DIR
set -euo pipefail
etalon=$1 scenario=$2 work=$3 tol=2e-3
rm -rf "$work" && mkdir -p "$work"
"$etalon" design --controller-for-mu-error $tol --scenario "$scenario" --json "$work/rate.json" >"$work/design.log" ||
  { cat "$work/design.log"; echo "FAIL: design --controller-for-mu-error" >&2; exit 1; }
python3 - "$scenario" "$work" "$tol" <<'PY'
import json, sys
scenario, work, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
rate = json.load(open(f"{work}/rate.json"))["rate_hz"]
j = json.load(open(scenario))
for name, hz in (("at", rate), ("below", rate - 1)):
    j["controller"] = {"rate_hz": hz}
    j["output_interval"] = 1
    json.dump(j, open(f"{work}/{name}.json", "w"))
print(rate)
PY
for name in at below; do
  "$etalon" simulate "$work/$name.json" --json "$work/$name.out.json" >"$work/$name.log" || true
done
python3 - "$work" "$tol" <<'PY'
import json, sys
work, tol = sys.argv[1], float(sys.argv[2])
at, below = (json.load(open(f"{work}/{n}.out.json"))["max_mu_error"] for n in ("at", "below"))
rate = json.load(open(f"{work}/rate.json"))["rate_hz"]
assert at <= tol < below, (rate, at, below)
print(f"controller rate {rate} Hz: simulate gives {at:.4e} <= {tol} there, {below:.4e} at {rate - 1} Hz")
PY
status=0
"$etalon" design --controller-for-mu-error 1e-9 --rate-range 1,50 --scenario "$scenario" >"$work/none.log" 2>&1 || status=$?
[ "$status" -eq 4 ] && grep -q "no controller rate up to 50 Hz" "$work/none.log" || { cat "$work/none.log"; echo "FAIL: an unattainable rate must exit 4 (got $status)" >&2; exit 1; }
echo "controller rate: ok"
