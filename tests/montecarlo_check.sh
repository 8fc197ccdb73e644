#!/usr/bin/env bash
# `etalon montecarlo` end to end (the `cli_montecarlo` test):
#  - the same --json summary, timing aside, for --threads 1, --threads 2, --lanes 1 and
#    `mpirun -np 2`, and the same per-run --csv rows (in run order) for one process, two ranks and
#    each run flown alone;
#  - each malformed campaign of tests/campaigns/bad_*.json exits 2 naming its key, writes nothing;
#  - --plan, --dry-run (every draw reached its run, one CSV row per run and law), --replay K (the
#    run's figures are the campaign's record of run K, its CSV has the scenario columns);
#  - a run that throws is counted with its index and message, and the campaign goes on (exit 1).
#   montecarlo_check.sh ETALON SOURCE_ROOT WORK_DIR [mpi|no-mpi]
# no-mpi (the sanitized suite) leaves out the mpirun run, saying so.
set -euo pipefail
etalon=$1 src=$2 work=$3 mpi=${4:-mpi}
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
small=$src/tests/campaigns/small.json

# Reproducibility: threads and ranks.
"$etalon" montecarlo "$small" --threads 1 --json "$work/t1.json" --csv "$work/t1.csv" >"$work/t1.log" || fail "threads 1: $(cat "$work/t1.log")"
"$etalon" montecarlo "$small" --threads 2 --json "$work/t2.json" >"$work/t2.log" || fail "threads 2"
if [ "$mpi" = mpi ]; then
  command -v mpirun >/dev/null || fail "mpirun is missing (scripts/install-deps installs openmpi-bin)"
  if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
  mpirun -np 2 --oversubscribe "$etalon" montecarlo "$small" --threads 1 --json "$work/m2.json" --csv "$work/m2.csv" \
    >"$work/m2.log" 2>&1 || fail "mpirun -np 2: $(cat "$work/m2.log")"
  grep -q "x 2 ranks" "$work/m2.log" || fail "the MPI run did not report 2 ranks"
  # Rank 0 gathers every rank's runs into run order: the per-run rows are one process's, byte for byte.
  cmp -s "$work/t1.csv" "$work/m2.csv" || fail "mpirun -np 2: the per-run CSV differs from one process's (rows out of run order)"
else
  echo "MPI ranks: not run here (no-mpi: the sanitized suite; the Release suite runs them)"
fi
# Lockstep lanes: each run alone (--lanes 1, its own stepper) gives the per-run rows of the lanes,
# byte for byte, and the same summary.
"$etalon" montecarlo "$small" --threads 1 --lanes 1 --json "$work/l1.json" --csv "$work/l1.csv" >"$work/l1.log" || fail "lanes 1"
grep -q "1 lockstep lane$" "$work/l1.log" || fail "--lanes 1 does not report one lane: $(grep '^runs:' "$work/l1.log")"
grep -q "[0-9] lockstep lanes$" "$work/t1.log" || fail "the default does not fly lanes: $(grep '^runs:' "$work/t1.log")"
cmp -s "$work/t1.csv" "$work/l1.csv" || fail "--lanes 1: the per-run CSV differs from the lanes'"
python3 - "$work" "$mpi" <<'PY'
import json, sys
w, mpi = sys.argv[1], sys.argv[2] == "mpi"
runs = {n: json.load(open(f"{w}/{n}.json")) for n in ("t1", "t2", "l1") + (("m2",) if mpi else ())}
timing = {n: j.pop("timing") for n, j in runs.items()}
assert timing["t1"]["threads"] == 1 and timing["t2"]["threads"] == 2, timing
assert timing["l1"]["lanes"] == 1 and timing["t1"]["lanes"] > 1, timing
assert runs["t1"] == runs["t2"], "--threads 1 and --threads 2 differ"
assert runs["t1"] == runs["l1"], "--lanes 1 and the lanes differ"
if mpi:
    assert timing["m2"]["ranks"] == 2, timing["m2"]
    assert runs["t1"] == runs["m2"], "mpirun -np 2 differs from one process"
laws = runs["t1"]["laws"]
assert len(laws) == 2 and all(l["runs"] == 60 for l in laws), [l["runs"] for l in laws]
print("threads 1, threads 2, lanes 1" + (", 2 MPI ranks" if mpi else "") + ": the same summary;", ", ".join(f'{l["law"]} {l["converged"]}/{l["flown"]}' for l in laws))
PY
[ "$(wc -l <"$work/t1.csv")" -eq 121 ] || fail "--csv: expected 1 + 60 x 2 rows"

# Malformed campaigns: exit 2 naming the key, before any run, no output.
check_bad() {  # check_bad FILE KEY
  local status=0
  "$etalon" montecarlo "$src/tests/campaigns/$1" --json "$work/bad.json" --csv "$work/bad.csv" >"$work/bad.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "$1: exit $status, expected 2"
  grep -qF "\"$2\"" "$work/bad.log" || fail "$1: the refusal does not name key \"$2\": $(cat "$work/bad.log")"
  grep -q "^runs:" "$work/bad.log" && fail "$1: runs were flown"
  [ ! -e "$work/bad.json" ] && [ ! -e "$work/bad.csv" ] || fail "$1: an output was written"
}
check_bad bad_unknown_dispersion.json dispersions.attitud
check_bad bad_reversed_bounds.json dispersions.rate.magnitude
check_bad bad_negative_runs.json runs
check_bad bad_unstable_gains.json gains
check_bad bad_gyro_continuous.json gyro
check_bad bad_program_parameter.json dispersions.program.eccentricity
check_bad bad_inertia_relative.json dispersions.inertia.relative
check_bad bad_no_laws.json laws
check_bad bad_duplicate_law.json "laws[2]"
check_bad bad_duplicate_key.json "laws[1].gains.p0"
check_bad bad_baseline_gain_dispersion.json dispersions
for args in "--runs -3" "--runs 0" "--runs 1000000000001" "--threads 0" "--seed -1" "--replay 60" "--lanes 0" "--lanes 65"; do
  status=0
  # shellcheck disable=SC2086
  "$etalon" montecarlo "$small" $args >"$work/bad.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "montecarlo $args: exit $status, expected 2"
done
"$etalon" montecarlo "$small" --lanes 65 >"$work/bad.log" 2>&1 || true
grep -q -- "--lanes" "$work/bad.log" || fail "--lanes 65: the refusal does not name --lanes: $(cat "$work/bad.log")"
echo "malformed campaigns and options: exit 2 naming the key, nothing written"

# --plan: the fewest runs, and a statement that never claims more than they give (never 100 % for
# p < 1: 0.999999999999 needs 2302636031263 runs, ln 0.1 / ln p rounded up in exact arithmetic).
"$etalon" montecarlo --plan 0.99865 0.9 | grep -qF 'plan: 1705 runs without a failure state "converged in >= 99.865 % of cases at confidence 90 %"' ||
  fail "--plan 0.99865 0.9 is not 1705 runs stating 99.865 %: $("$etalon" montecarlo --plan 0.99865 0.9)"
"$etalon" montecarlo --plan 0.999999999999 0.9 |
  grep -qF 'plan: 2302636031263 runs without a failure state "converged in >= 99.9999999999 % of cases at confidence 90 %"' ||
  fail "--plan 0.999999999999 0.9: $("$etalon" montecarlo --plan 0.999999999999 0.9)"
"$etalon" montecarlo --plan 0.9999999999999999 0.9 | grep -qF '"converged in >= 99.999999999999988 % of cases' ||
  fail "--plan 0.9999999999999999 0.9: $("$etalon" montecarlo --plan 0.9999999999999999 0.9)"
# The statement: 60 runs without failure give 0.1^(1/60) = 0.96235062…, printed rounded down
# (96.235, where %.6g gave 96.2351), on the terminal and in the JSON.
grep -qF "converged in >= 96.235 % of cases at confidence 90 % (60 flown runs, 0 not converged)" "$work/t1.log" ||
  fail "the statement of 60 runs is not rounded down to 96.235 %: $(grep 'converged in' "$work/t1.log")"
python3 - "$work/t1.json" <<'PY'
import json, sys
for l in json.load(open(sys.argv[1]))["laws"]:
    assert l["statement"] == "converged in >= 96.235 % of cases at confidence 90 % (60 flown runs, 0 not converged)", l["statement"]
    assert abs(l["converged_lower_bound"] - 0.1 ** (1 / 60)) < 1e-15, l["converged_lower_bound"]
PY

# --dry-run: the draws reach the built runs (body, start, gains, program parameters).
for c in small coning_sampled; do
  "$etalon" montecarlo "$src/tests/campaigns/$c.json" --dry-run --csv "$work/dry_$c.csv" --json "$work/dry_$c.json" >"$work/dry_$c.log" ||
    fail "--dry-run $c: $(cat "$work/dry_$c.log")"
  grep -q "NOT reach" "$work/dry_$c.log" && fail "--dry-run $c: a draw did not reach its run"
done
# With "model" the drawn body is the plant's and the law keeps its own tensor: both checked.
"$etalon" montecarlo "$src/examples/montecarlo-model-error.json" --runs 20 --dry-run --json "$work/dry_model.json" >"$work/dry_model.log" ||
  fail "--dry-run model error: $(cat "$work/dry_model.log")"
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
model = json.load(open(f"{w}/dry_model.json"))["dispersions_reached"]
for name in ("inertia", "model.inertia"):
    assert model[name]["checked"] == 80 and model[name]["mismatched"] == 0, (name, model.get(name))
small = json.load(open(f"{w}/dry_small.json"))["dispersions_reached"]
coning = json.load(open(f"{w}/dry_coning_sampled.json"))["dispersions_reached"]
for name in ("attitude", "rate", "inertia", "gains", "gains.p0", "gains.q0"):
    assert small[name]["checked"] > 0 and small[name]["mismatched"] == 0, (name, small.get(name))
for name in ("attitude", "program.theta1.rate", "program.theta2.amplitude"):
    assert coning[name]["checked"] == 8 and coning[name]["mismatched"] == 0, (name, coning.get(name))
rows = open(f"{w}/dry_small.csv").read().splitlines()
assert len(rows) == 1 + 60 * 2, len(rows)
print("dry run: every dispersed value reached its run (", ", ".join(sorted(small) + sorted(coning)), ")")
PY

# --replay K: its figures are the campaign's record of run K; its CSV the scenario columns.
"$etalon" montecarlo "$small" --replay 17 --law "(2.22)+(2.23)" --json "$work/replay.json" --csv "$work/replay.csv" >"$work/replay.log" ||
  fail "--replay 17: $(cat "$work/replay.log")"
head -1 "$work/replay.csv" | grep -q "^t,q0,q1,q2,q3,w1,w2,w3,s,om0,mu0,mu1,mu2,mu3,ref0,ref1,ref2,ref3,u1,u2,u3$" || fail "--replay CSV columns"
[ "$(wc -l <"$work/replay.csv")" -eq 62 ] || fail "--replay CSV: expected 61 samples every 1 s over 60 s"
python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
r = json.load(open(f"{w}/replay.json"))
row = next(x for x in csv.DictReader(open(f"{w}/t1.csv")) if x["law"] == "law_2_22_2_23" and x["run"] == "17")
for k, c in (("phi0_deg", "phi0_deg"), ("peak_torque_n_m", "peak_torque"), ("max_mu_error", "max_mu_error"), ("settling_time_s", "settling_time")):
    assert float(row[c]) == r[k], (k, row[c], r[k])
print(f"replay 17: the campaign's figures (phi0 {r['phi0_deg']:.3f} deg, settling {r['settling_time_s']:.3f} s)")
PY
status=0
"$etalon" montecarlo "$small" --replay 3 >"$work/bad.log" 2>&1 || status=$?
[ "$status" -eq 2 ] && grep -q -- "--law" "$work/bad.log" || fail "--replay without --law on two laws must exit 2 naming --law"

# A run that throws: counted with its index and message; the campaign goes on.
status=0
"$etalon" montecarlo "$src/examples/montecarlo-singular.json" --runs 300 --json "$work/singular.json" >"$work/singular.log" || status=$?
[ "$status" -eq 1 ] || fail "singular campaign: exit $status, expected 1 (some runs did not converge)"
python3 - "$work" <<'PY'
import json, sys
j = json.load(open(f"{sys.argv[1]}/singular.json"))
theta = [l for l in j["laws"] if l["law"] in ("law_2_13", "law_2_14")]
for l in theta:
    assert l["runs"] == 300 and l["failed"] >= 1, (l["law"], l["failed"])
    bad = l["not_converged_runs"][0]
    assert "singular" in bad["message"] and isinstance(bad["run"], int), bad
    assert sum(b["runs"] for b in l["phi0_bins"]) == 300
print("singular campaign: failed runs counted with index and message,", ", ".join(f'{l["law"]}: run {l["not_converged_runs"][0]["run"]}' for l in theta))
PY
# The plant as flight has it: attitude fixes with the gyro-bias estimate make every dispersed bias
# converge (none does without them); a 10 % inertia model error still converges, off its reference form.
"$etalon" montecarlo "$src/tests/campaigns/fixes_sampled.json" --json "$work/fixes.json" >"$work/fixes.log" ||
  fail "fixes campaign: $(cat "$work/fixes.log")"
python3 - "$src/tests/campaigns/fixes_sampled.json" "$work/nofixes.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); del j["attitude_sensor"]; json.dump(j, open(sys.argv[2], "w"))
PY
status=0
"$etalon" montecarlo "$work/nofixes.json" --json "$work/nofixes_out.json" >"$work/nofixes.log" || status=$?
[ "$status" -eq 1 ] || fail "the same campaign without attitude fixes: exit $status, expected 1 (the bias walks it off)"
"$etalon" montecarlo "$src/examples/montecarlo-model-error.json" --runs 50 --json "$work/model.json" >"$work/model.log" ||
  fail "model-error campaign: $(cat "$work/model.log")"
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
fixes, nofixes, model = (json.load(open(f"{w}/{n}.json")) for n in ("fixes", "nofixes_out", "model"))
assert fixes["laws"][0]["converged"] == 6 and nofixes["laws"][0]["converged"] == 0
for l in model["laws"]:
    assert l["converged"] == 50, l["law"]
    assert l["max_mu_error"]["values"][4] > 1e-4, (l["law"], "a model error must show as a deviation")
print("fixes: 6/6 converged (0/6 without);", "model error 10 %: 50/50 per law, deviation up to",
      max(l["max_mu_error"]["values"][4] for l in model["laws"]))
PY
echo "montecarlo: all checks passed"
