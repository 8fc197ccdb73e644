#!/usr/bin/env bash
# The onboard controller's two examples through `etalon simulate --json` (issue-independent
# acceptance figures, docs/flying.md "The onboard controller"), each at about 2.4x of the figure measured
# and cited there: the 179.99° tumble at 100 Hz ends within 3e-4° of the program (measured
# 1.257e-4°) with status ok, at 50 Hz within 1.2e-3° (5.033e-4°), and the ratio of the two is the
# second order's 4 (measured 4.004, asked in [3.8, 4.2]); the antipodal start at rest (λ = −λ°)
# ends within 1e-12° (measured 1.3e-14°) with status ok.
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
print(f"tumble 179.99 deg: final_error_deg {t100['final_error_deg']:.4e} at 100 Hz, "
      f"{t50['final_error_deg']:.4e} at 50 Hz (ratio {ratio:.4f}), max_torque {t100['max_torque']:.4g}, "
      f"status {t100['status']}")
print(f"antipodal at rest: final_error_deg {anti['final_error_deg']:.3e}, status {anti['status']}")
checks = {
    "100 Hz status ok": t100["status"] == "ok",
    "100 Hz final_error_deg <= 3e-4": t100["final_error_deg"] <= 3e-4,
    "50 Hz final_error_deg <= 1.2e-3": t50["final_error_deg"] <= 1.2e-3,
    "ratio 50/100 Hz in [3.8, 4.2]": 3.8 <= ratio <= 4.2,
    "antipodal status ok": anti["status"] == "ok",
    "antipodal final_error_deg <= 1e-12": anti["final_error_deg"] <= 1e-12,
}
for name, passed in checks.items():
    if not passed:
        print(f"FAIL: {name}", file=sys.stderr)
ok = all(checks.values())
sys.exit(0 if ok else 1)
PY
