#!/usr/bin/env bash
# `etalon montecarlo` in shards (the `cli_shards` test):
#  - shards flown one by one (--shard I/N) and merged (--merge) give the single-process summary,
#    timing aside, and the same per-run CSV and HDF5 tables;
#  - the HDF5 tables read back in Python (Debian's python3-h5py) equal the CSV row for row, and
#    their draws equal the dry run's;
#  - a campaign killed with SIGKILL part-way, a shard half-written, resumed with --resume: the
#    same summary and rows as an uninterrupted run, no run lost or counted twice;
#  - shards missing, of another campaign or of another version are refused naming the shard, as
#    are malformed --shard values and a shard already there under --out;
#  - over MPI ranks: the shards shared by `mpirun -np 2`, and the blocks streamed to rank 0.
#   shard_check.sh ETALON SOURCE_ROOT WORK_DIR [mpi|no-mpi]
set -euo pipefail
etalon=$1 src=$2 work=$3 mpi=${4:-mpi}
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
small=$src/tests/campaigns/small.json
py=/usr/bin/python3   # Debian's, with python3-h5py (scripts/install-deps)
"$py" -c "import h5py" 2>/dev/null || fail "$py cannot import h5py (scripts/install-deps installs python3-h5py)"

same_summary() {  # same_summary A.json B.json WHAT
  "$py" - "$1" "$2" "$3" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
a.pop("timing"); b.pop("timing")
if a != b:
    diff = [k for k in set(a) | set(b) if a.get(k) != b.get(k)]
    sys.exit(f"{sys.argv[3]}: the summaries differ in {diff}")
PY
}

# One process, and five shards flown one by one (in reverse order), merged.
"$etalon" montecarlo "$small" --runs 120 --threads 2 --json "$work/one.json" --csv "$work/one.csv" --h5 "$work/one.h5" \
  >"$work/one.log" || fail "one process: $(cat "$work/one.log")"
for i in 4 3 2 1 0; do
  "$etalon" montecarlo "$small" --runs 120 --threads 1 --shard "$i/5" --out "$work/shards" >"$work/shard$i.log" ||
    fail "--shard $i/5: $(cat "$work/shard$i.log")"
  grep -q "^shard $i/5: runs .* written to" "$work/shard$i.log" || fail "--shard $i/5 did not say what it wrote"
done
"$etalon" montecarlo --merge "$work/shards" --json "$work/merged.json" --csv "$work/merged.csv" --h5 "$work/merged.h5" \
  >"$work/merge.log" || fail "--merge: $(cat "$work/merge.log")"
grep -q "merged from 5 shards" "$work/merge.log" || fail "--merge does not say how many shards it merged"
same_summary "$work/one.json" "$work/merged.json" "5 shards merged"
cmp -s "$work/one.csv" "$work/merged.csv" || fail "5 shards merged: the per-run CSV differs from one process's"
# The summary's table as printed is the same too (the lines after "law ...").
diff <(sed -n '/^law /,/^  converged/p' "$work/one.log") <(sed -n '/^law /,/^  converged/p' "$work/merge.log") >/dev/null ||
  fail "the merged summary prints differently"

# HDF5: the tables equal each other and the CSV; the draws equal the dry run's.
"$etalon" montecarlo "$small" --runs 120 --dry-run --csv "$work/dry.csv" >/dev/null || fail "dry run"
"$py" - "$work" <<'PY'
import csv, math, sys
import h5py, numpy as np
w = sys.argv[1]
one, merged = h5py.File(f"{w}/one.h5", "r"), h5py.File(f"{w}/merged.h5", "r")
laws = one.attrs["laws"].split("\n")
assert laws == merged.attrs["laws"].split("\n"), "the two files list different laws"
for law in laws:
    for name, d in one[law].items():
        m = merged[law][name]
        if d.dtype.kind == "O":
            assert list(d.asstr()[:]) == list(m.asstr()[:]), (law, name)
        else:
            assert np.array_equal(d[:], m[:], equal_nan=True), (law, name)
        assert "units" in d.attrs, f"{law}/{name} has no units"
rows = list(csv.DictReader(open(f"{w}/one.csv")))
checked = 0
for law in laws:
    g = one[law]
    mine = [r for r in rows if r["law"] == law]
    assert len(mine) == len(g["run"]), (law, len(mine), len(g["run"]))
    for i, r in enumerate(mine):
        for col, value in r.items():
            if col in ("law", "baseline"):
                continue
            h = g[col][i]
            if col in ("outcome", "message"):
                assert g[col].asstr()[i] == value, (law, i, col)
            elif value == "":  # a baseline's max_mu_error: no exact transient
                assert col == "max_mu_error" and r["baseline"] == "1", (law, i, col)
            elif col in ("run", "samples", "sign_switches"):
                assert int(value) == int(h), (law, i, col, value, h)
            else:
                assert float(value) == float(h) or (math.isnan(float(value)) and math.isnan(h)), (law, i, col, value, h)
            checked += 1
    dry = [r for r in csv.DictReader(open(f"{w}/dry.csv")) if r["law"] == law]
    for col in g.attrs["draw_columns"].split("\n"):
        base, _, k = col.partition(".")
        for i, r in enumerate(dry):
            cell = r[base].strip('"').split()
            x = float(cell[int(k)] if k else cell[0])
            assert x == g["draw." + col][i], (law, col, i, x, g["draw." + col][i])
            checked += 1
print(f"HDF5: {len(laws)} tables, {checked} cells equal to the CSV and the dry run's draws; one process's and the merge's tables equal")
PY

# Refusals, each exit 2 naming what is wrong, nothing written.
refused() {  # refused TEXT ARGS...
  local text=$1 status=0; shift
  "$etalon" montecarlo "$@" >"$work/bad.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "montecarlo $*: exit $status, expected 2: $(cat "$work/bad.log")"
  grep -qF -- "$text" "$work/bad.log" || fail "montecarlo $*: the refusal does not name '$text': $(cat "$work/bad.log")"
}
mkdir -p "$work/partial"
cp "$work/shards/shard-0-of-5.h5" "$work/shards/shard-2-of-5.h5" "$work/partial/"
refused "3 of 5 shards missing: shard-1-of-5.h5, shard-3-of-5.h5, shard-4-of-5.h5" --merge "$work/partial" --json "$work/bad.json"
[ ! -e "$work/bad.json" ] || fail "a refused merge wrote its --json"
"$etalon" montecarlo "$small" --runs 120 --seed 6 --threads 1 --shard 1/5 --out "$work/other" >/dev/null
cp "$work/other/shard-1-of-5.h5" "$work/partial/"
refused "$work/partial/shard-1-of-5.h5" --merge "$work/partial"
cp "$work/shards/shard-3-of-5.h5" "$work/version.h5"
"$py" - "$work/version.h5" <<'PY'
import json, sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    s = json.loads(f.attrs["etalon_shard"])
    s["identity"]["version"] = "0.0.0+elsewhere"
    f.attrs["etalon_shard"] = json.dumps(s)
PY
refused "$work/version.h5" --merge "$work/shards/shard-0-of-5.h5" "$work/version.h5"
refused "0.0.0+elsewhere" --merge "$work/shards/shard-0-of-5.h5" "$work/version.h5"
refused "shard 2 is given twice" --merge "$work/shards" "$work/shards/shard-2-of-5.h5"
refused "shard-2-of-5.h5' exists already" "$small" --runs 120 --shard 2/5 --out "$work/shards"
refused "is of another campaign or version" "$small" --runs 121 --shard 2/5 --resume "$work/shards"
for bad in 5/5 a/b -1/4 1/0 3 "1/2/3"; do refused "option --shard '$bad'" "$small" --runs 120 --shard "$bad" --out "$work/x"; done
refused "exceeds the runs" "$small" --runs 3 --shards 4 --out "$work/x"
refused "--json belongs to the merge" "$small" --runs 120 --shard 0/5 --out "$work/x" --json "$work/bad.json"
refused "option --shard needs --out DIR or --resume DIR" "$small" --shard 0/5
refused "small.json' is no HDF5 file" --merge "$work/shards" "$small"   # --merge takes every value after it
refused "holds no shard file" --merge "$work/partial/../other/.."

# SIGKILL part-way, then --resume: the uninterrupted run's summary and rows.
runs=6000
"$etalon" montecarlo "$small" --runs $runs --threads 2 --json "$work/whole.json" --csv "$work/whole.csv" >/dev/null ||
  fail "the uninterrupted run"
"$etalon" montecarlo "$small" --runs $runs --threads 1 --out "$work/killed" --shards 6 >"$work/killed.log" 2>&1 &
pid=$!
half=""
for _ in $(seq 1 600); do   # until two shards are whole and a third is being written (at most 60 s)
  whole=$( (find "$work/killed" -name 'shard-*-of-6.h5' 2>/dev/null || true) | wc -l)
  if [ "$whole" -ge 2 ] && [ -n "$(find "$work/killed" -name '.shard-*.partial-*' 2>/dev/null || true)" ]; then
    kill -KILL $pid; half=yes; break
  fi
  sleep 0.1
done
wait $pid 2>/dev/null && fail "the campaign ended before it could be killed"
[ -n "$half" ] || fail "no shard was being written when the campaign was to be killed"
whole=$(find "$work/killed" -name 'shard-*-of-6.h5' | wc -l)
[ "$whole" -lt 6 ] || fail "every shard was written before the kill"
[ -n "$(find "$work/killed" -name '.shard-*.partial-*')" ] || fail "no half-written shard was left by the kill"
"$etalon" montecarlo --merge "$work/killed" >"$work/bad.log" 2>&1 && fail "an incomplete set of shards merged"
grep -q "shards missing" "$work/bad.log" || fail "the incomplete merge does not say shards are missing"
"$etalon" montecarlo "$small" --runs $runs --threads 2 --resume "$work/killed" --json "$work/resumed.json" --csv "$work/resumed.csv" \
  >"$work/resumed.log" || fail "--resume: $(cat "$work/resumed.log")"
grep -q "^shards: $((6 - whole)) of 6 to fly into .* ($whole complete)" "$work/resumed.log" ||
  fail "--resume did not fly only the missing shards: $(grep '^shards:' "$work/resumed.log")"
[ -z "$(find "$work/killed" -name '.shard-*.partial-*')" ] || fail "--resume left the killed shard's temporary"
same_summary "$work/whole.json" "$work/resumed.json" "killed and resumed"
cmp -s "$work/whole.csv" "$work/resumed.csv" || fail "killed and resumed: the per-run rows differ (a run lost or counted twice)"
echo "SIGKILL with $whole of 6 shards whole and one half-written; --resume flew $((6 - whole)): the uninterrupted summary and rows"

if [ "$mpi" = mpi ]; then
  command -v mpirun >/dev/null || fail "mpirun is missing (scripts/install-deps installs openmpi-bin)"
  if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
  mpirun -np 2 --oversubscribe "$etalon" montecarlo "$small" --runs 120 --threads 1 --out "$work/mpi" --shards 4 \
    --json "$work/mpi.json" --csv "$work/mpi.csv" >"$work/mpi.log" 2>&1 || fail "mpirun --out: $(cat "$work/mpi.log")"
  same_summary "$work/one.json" "$work/mpi.json" "2 ranks sharing 4 shards"
  cmp -s "$work/one.csv" "$work/mpi.csv" || fail "2 ranks sharing 4 shards: the per-run CSV differs"
  mpirun -np 2 --oversubscribe "$etalon" montecarlo "$small" --runs 120 --threads 1 --json "$work/stream.json" \
    --csv "$work/stream.csv" >"$work/stream.log" 2>&1 || fail "mpirun: $(cat "$work/stream.log")"
  same_summary "$work/one.json" "$work/stream.json" "2 ranks streaming blocks to rank 0"
  cmp -s "$work/one.csv" "$work/stream.csv" || fail "2 ranks streaming blocks: the per-run CSV differs"
  echo "MPI: 2 ranks sharing shards, and 2 ranks streaming blocks to rank 0: the one-process summary and rows"
else
  echo "MPI ranks: not run here (no-mpi: the sanitized suite; the Release suite runs them)"
fi
echo "shards: one process = 5 shards merged = killed and resumed, to the bit"
