#!/usr/bin/env bash
# The held-interval torque (OnboardController::update with program_mid, "controller.torque":
# "mid_interval") makes the sampled loop's offset on a moving program second order: the coning case
# of examples/coning-sampled.json (100 Hz) and tests/scenarios/coning-sampled-{50,25}hz.json, final
# attitude error to the program after 100 s (simulate's final_error_deg), must drop >= 3x per
# halving of dt (25 -> 50 and 50 -> 100 Hz). The same three files with "torque": "sample" (the
# default, the torque formed at the sample and held) are first order: their ratios must be below 3,
# so the check would fail on the default form.
#   coning_order_check.sh ETALON SOURCE_ROOT WORK_DIR
set -euo pipefail
etalon=$1 src=$2 work=$3
mkdir -p "$work"
files=("$src/tests/scenarios/coning-sampled-25hz.json" "$src/tests/scenarios/coning-sampled-50hz.json"
       "$src/examples/coning-sampled.json")
run() {  # run SCENARIO NAME: simulate it, JSON in $work/NAME.json
  "$etalon" simulate "$1" --json "$work/$2.json" >"$work/$2.log" 2>&1 ||
    { cat "$work/$2.log"; echo "FAIL: etalon simulate $1 exited non-zero" >&2; exit 1; }
}
for i in 0 1 2; do
  f=${files[$i]}
  grep -q '"torque": "mid_interval"' "$f" || { echo "FAIL: $f does not ask for \"torque\": \"mid_interval\"" >&2; exit 1; }
  run "$f" "mid$i"
  # The same case with the torque formed at the sample.
  sed 's/"torque": "mid_interval"/"torque": "sample"/' "$f" >"$work/sample$i.scenario.json"
  run "$work/sample$i.scenario.json" "sample$i"
done
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
hz = (25, 50, 100)
def errors(form):
    return [json.load(open(f"{w}/{form}{i}.json"))["final_error_deg"] for i in range(3)]
mid, sample = errors("mid"), errors("sample")
for name, e in (("mid_interval", mid), ("sample", sample)):
    print(f"{name}: final_error_deg " + ", ".join(f"{x:.4e} at {h} Hz" for x, h in zip(e, hz)) +
          f"; ratios 25/50 {e[0] / e[1]:.3f}, 50/100 {e[1] / e[2]:.3f}")
checks = {
    "mid_interval ratio 25/50 Hz >= 3": mid[0] / mid[1] >= 3,
    "mid_interval ratio 50/100 Hz >= 3": mid[1] / mid[2] >= 3,
    "sample ratio 25/50 Hz < 3 (first order)": sample[0] / sample[1] < 3,
    "sample ratio 50/100 Hz < 3 (first order)": sample[1] / sample[2] < 3,
    "mid_interval below sample at 100 Hz": mid[2] < sample[2],
}
for name, passed in checks.items():
    if not passed:
        print(f"FAIL: {name}", file=sys.stderr)
sys.exit(0 if all(checks.values()) else 1)
PY
