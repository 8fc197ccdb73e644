#!/usr/bin/env bash
# The classical baselines through the command line, against what is known of them independently:
#  - chattering (Mayhew, Sanfelice, Teel 2011): examples/baselines-chatter-179.5.json over its first
#    second switches the memoryless quaternion PD's sign more than once, the hysteretic one's at most
#    once; with the attitude sensor removed (gyro noise only) the memoryless law does not switch;
#  - unwinding: from nu0 = -0.05 at rest the memoryless law ends on nu* = -1 (the short way), the
#    hysteretic one on nu* = +1 (the long way, its band keeps h = +1), read from simulate's CSV;
#  - crosscheck: each baseline on Simbody and on MuJoCo agrees with the runtime loop, and the engines
#    with each other (exit 0, "baseline": true, within 2e-7 deg);
#  - a campaign of the paper's law and the four baselines marks every baseline in its JSON and CSV,
#    gives the same summary on 1 and 2 threads, and leaves max_mu_error empty for the baselines.
#   baselines_check.sh ETALON SOURCE_ROOT WORK_DIR
set -euo pipefail
etalon=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
chatter=$src/examples/baselines-chatter-179.5.json
"$etalon" simulate "$chatter" --duration 1 --json "$work/pd.json" >"$work/pd.log" || fail "simulate $chatter"
sed 's/"baseline:quaternion_pd"/"baseline:hysteretic_quaternion_pd"/' "$chatter" >"$work/hysteretic.scenario.json"
"$etalon" simulate "$work/hysteretic.scenario.json" --duration 1 --json "$work/hy.json" >"$work/hy.log" || fail "simulate hysteretic"
python3 - "$chatter" "$work/gyro_only.scenario.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d.pop("attitude_sensor")
json.dump(d, open(sys.argv[2], "w"))
PY
"$etalon" simulate "$work/gyro_only.scenario.json" --duration 1 --json "$work/gyro.json" >"$work/gyro.log" || fail "simulate gyro only"
# Unwinding: the 170 deg slew's axis with nu0 = -0.05.
python3 - "$src/examples/slew_170.json" "$work" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1]))
a = [1, 2, -1]; n = math.sqrt(6); s = math.sqrt(1 - 0.05 ** 2)
d["initial"] = {"attitude": [-0.05] + [s * x / n for x in a], "rate": [0, 0, 0]}
d["gains"] = {"zeta": 1, "omega_n": 0.5}; d["duration"] = 80; d.pop("mu_tolerance")
for kind in ("quaternion_pd", "hysteretic_quaternion_pd", "mrp_pd_j_scaled", "basilisk_mrp_pd"):
    d["law"] = "baseline:" + kind
    json.dump(d, open(f"{sys.argv[2]}/unwind_{kind}.scenario.json", "w"))
PY
for kind in quaternion_pd hysteretic_quaternion_pd mrp_pd_j_scaled basilisk_mrp_pd; do
  "$etalon" simulate "$work/unwind_$kind.scenario.json" --csv "$work/unwind_$kind.csv" >"$work/unwind_$kind.log" ||
    fail "simulate unwind $kind"
  "$etalon" crosscheck "$work/unwind_$kind.scenario.json" --engine all --json "$work/cc_$kind.json" >"$work/cc_$kind.log" ||
    { cat "$work/cc_$kind.log"; fail "crosscheck $kind"; }
done
campaign=$src/tests/campaigns/baselines_small.json
"$etalon" montecarlo "$campaign" --threads 1 --json "$work/mc1.json" --csv "$work/mc1.csv" >"$work/mc1.log" || fail "montecarlo --threads 1"
"$etalon" montecarlo "$campaign" --threads 2 --json "$work/mc2.json" >"$work/mc2.log" || fail "montecarlo --threads 2"
python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
pd, hy, gyro = (json.load(open(f"{w}/{n}.json")) for n in ("pd", "hy", "gyro"))
print(f"sign switches in the first second: memoryless {pd['sign_switches']}, hysteretic {hy['sign_switches']}, "
      f"memoryless with gyro noise only {gyro['sign_switches']}")
checks = {
    "memoryless switches more than once": pd["sign_switches"] > 1,
    "hysteretic switches at most once": hy["sign_switches"] <= 1,
    "gyro noise alone switches nothing": gyro["sign_switches"] == 0,
    "simulate marks the baseline": pd["baseline"] is True and pd["law"] == "baseline:quaternion_pd"
                                   and "linearization" in pd["prediction"],
}
for kind, way in (("quaternion_pd", -1), ("hysteretic_quaternion_pd", 1), ("mrp_pd_j_scaled", -1), ("basilisk_mrp_pd", -1)):
    rows = list(csv.DictReader(open(f"{w}/unwind_{kind}.csv")))
    nu0 = float(rows[-1]["nu0"])
    print(f"unwinding from nu0 = -0.05: {kind} ends on nu0 = {nu0:.6f}")
    checks[f"{kind} ends on nu0 = {way}"] = abs(nu0 - way) < 1e-3
    cc = json.load(open(f"{w}/cc_{kind}.json"))["cases"][0]
    checks[f"crosscheck {kind} marks the baseline and passes"] = cc["baseline"] is True and cc["status"] == "ok"
    for engine in ("simbody", "mujoco"):
        e = cc[engine]
        print(f"crosscheck {kind} on {engine}: max |phi_engine - phi_runtime| {e['max_runtime_deviation_deg']:.3e} deg "
              f"at {e['rows_compared']} rows")
        checks[f"crosscheck {kind} on {engine} passes"] = e["status"] == "ok" and e["rows_compared"] >= 2
        # The command's baseline_crosscheck_tolerance_deg (2e-7 deg), under 10x the measured 1.8e-8 ...
        # 2.4e-8 deg of the four kinds on Simbody.
        checks[f"crosscheck {kind} on {engine} within 2e-7 deg"] = e["max_runtime_deviation_deg"] <= 2e-7
    print(f"crosscheck {kind}: max |phi_simbody - phi_mujoco| {cc['simbody_vs_mujoco']['max_phi_difference_deg']:.3e} deg")
    checks[f"crosscheck {kind}: the engines agree within 2e-7 deg"] = \
        cc["simbody_vs_mujoco"]["max_phi_difference_deg"] <= 2e-7
one, two = (json.load(open(f"{w}/mc{k}.json")) for k in (1, 2))
one.pop("timing"); two.pop("timing")
checks["the campaign is the same on 1 and 2 threads"] = one == two
for law in one["laws"]:
    b = law["law"].startswith("baseline:")
    checks[f"{law['law']}: baseline flag"] = law["baseline"] is b
    checks[f"{law['law']}: max_mu_error only for the paper's laws"] = (law["max_mu_error"] is None) == b
rows = list(csv.DictReader(open(f"{w}/mc1.csv")))
checks["CSV marks each baseline run"] = all((r["baseline"] == "1") == r["law"].startswith("baseline:") for r in rows) \
    and any(r["baseline"] == "1" for r in rows)
bad = [name for name, ok in checks.items() if not ok]
for name in bad:
    print(f"FAIL: {name}", file=sys.stderr)
sys.exit(1 if bad else 0)
PY
