#!/usr/bin/env bash
# The onboard controller's two examples through `etalon simulate --json` (issue-independent
# acceptance figures, README "The onboard controller"): the 179.99° tumble at 100 Hz ends within
# 0.01° of the program with status ok, and at 50 Hz its offset is at least 3× larger (second order:
# about 4×); the antipodal start at rest (λ = −λ°) ends within 0.01° with status ok.
#   onboard_examples_check.sh ETALON SOURCE_ROOT WORK_DIR
set -euo pipefail
etalon=$1 src=$2 work=$3
mkdir -p "$work"
run() {  # run SCENARIO NAME: simulate it, JSON in $work/NAME.json
  "$etalon" simulate "$1" --csv "$work/$2.csv" --json "$work/$2.json" >"$work/$2.log" 2>&1 ||
    { cat "$work/$2.log"; echo "FAIL: etalon simulate $1 exited non-zero" >&2; exit 1; }
}
run "$src/examples/tumble-179.99deg-100hz.json" tumble100
run "$src/tests/scenarios/tumble-179.99deg-50hz.json" tumble50
run "$src/examples/antipodal-at-rest-100hz.json" antipodal
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
t100, t50, anti = (json.load(open(f"{w}/{n}.json")) for n in ("tumble100", "tumble50", "antipodal"))
ratio = t50["final_error_deg"] / t100["final_error_deg"]
print(f"tumble 179.99 deg: final_error_deg {t100['final_error_deg']:.3e} at 100 Hz, "
      f"{t50['final_error_deg']:.3e} at 50 Hz (ratio {ratio:.2f}), max_torque {t100['max_torque']:.4g}, "
      f"status {t100['status']}")
print(f"antipodal at rest: final_error_deg {anti['final_error_deg']:.3e}, status {anti['status']}")
ok = (t100["status"] == "ok" and t100["final_error_deg"] <= 0.01 and ratio >= 3.0 and
      anti["status"] == "ok" and anti["final_error_deg"] <= 0.01)
sys.exit(0 if ok else 1)
PY
