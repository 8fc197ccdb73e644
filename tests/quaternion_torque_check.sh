#!/usr/bin/env bash
# `etalon design --z1 --z2 --max-torque U --scenario FILE` (quaternion gains slowed to a torque
# limit) against `etalon simulate`: the case flown with the designed gains peaks at U (the limit
# binds: within 1e-10 relative, measured 2.0e-11), and the roots as given exceed it (the `cli_design_quaternion_torque` test).
#   quaternion_torque_check.sh ETALON SCENARIO WORK_DIR
set -euo pipefail
etalon=$1 scenario=$2 work=$3 limit=1
rm -rf "$work" && mkdir -p "$work"
"$etalon" design --z1=-0.5,0.1,0,0 --z2=-0.6,0,0.2,0 --max-torque $limit --scenario "$scenario" --json "$work/design.json" \
  >"$work/design.log" || { cat "$work/design.log"; echo "FAIL: design" >&2; exit 1; }
"$etalon" design --z1=-0.5,0.1,0,0 --z2=-0.6,0,0.2,0 --json "$work/roots.json" >"$work/roots.log"
python3 - "$scenario" "$work" <<'PY'
import json, sys
scenario, work = sys.argv[1], sys.argv[2]
d, r = (json.load(open(f"{work}/{n}.json")) for n in ("design", "roots"))
j = json.load(open(scenario))
for name, g in (("designed", d), ("roots", r)):
    j["gains"] = {"p": g["p"], "q": g["q"]}
    json.dump(j, open(f"{work}/{name}.json", "w"))
PY
for name in designed roots; do "$etalon" simulate "$work/$name.json" --json "$work/$name.out.json" >"$work/$name.log"; done
python3 - "$work" "$limit" <<'PY'
import json, sys
work, limit = sys.argv[1], float(sys.argv[2])
d, r = (json.load(open(f"{work}/{n}.out.json"))["max_torque"] for n in ("designed", "roots"))
scale = json.load(open(f"{work}/design.json"))["scale"]
assert abs(d - limit) <= 1e-10 * limit, (d, limit)
assert r > limit, r
assert 0 < scale < 1, scale
print(f"quaternion roots slowed by c = {scale:.6f}: simulate peaks at {d:.9f} N m (limit {limit}); the roots as given: {r:.4f} N m")
PY
