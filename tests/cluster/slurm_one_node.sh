#!/usr/bin/env bash
# A one-node SLURM cluster on localhost, started here and always stopped (trap), that flies
# tests/campaigns/small.json through the examples in examples/slurm/:
#   - the single-process summary (`etalon montecarlo CAMPAIGN --runs N --json`);
#   - submit.sh: the job array (one shard per array task) and the merge job after it
#     (--dependency=afterok), whose merged summary must equal the single-process one;
#   - montecarlo-mpi.sbatch: `srun --mpi=pmix etalon montecarlo ... --shards K` over two tasks,
#     whose summary must equal it too.
# The summaries are compared with their "timing" objects left out.
# Before the etalon jobs, trivial jobs check the cluster itself (sbatch --wrap, srun, an array,
# a dependent job), so that a broken cluster is told apart from a broken etalon.
#
# usage: slurm_one_node.sh ETALON SOURCE_ROOT WORK_DIR
#
# Exit 77 (skipped, CTest's SKIP_RETURN_CODE) only where the packages are absent (slurm-wlm,
# munge: scripts/install-deps installs them); any other trouble is a failure, with the daemons'
# logs. The daemons run as the calling user (root in CI) on their own ports (16817, 16818, else
# the next free pair), with their own munged socket, key and configuration under WORK_DIR, so a
# system SLURM or munged on the same machine, or a second run of this test, is left alone.
# Time: about 15 s (the node idle in 1-2 s, the scheduler's passes 1 s apart).
# SLURM_ONE_NODE_CLUSTER_ONLY=1 stops after the trivial jobs (the cluster alone, no etalon).
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: $0 ETALON SOURCE_ROOT WORK_DIR" >&2
  exit 2
fi
etalon=$(realpath -- "$1")
src=$(realpath -- "$2")
work_arg=$3

PATH="$PATH:/usr/sbin:/sbin"
missing=()
for tool in munged munge unmunge slurmctld slurmd sbatch srun sinfo squeue scontrol scancel python3; do
  command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "SKIPPED: no one-node SLURM cluster here: ${missing[*]} not found" \
       "(Debian packages slurm-wlm, munge; scripts/install-deps installs them)"
  exit 77
fi

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

[ -x "$etalon" ] || fail "$etalon is not an executable"

# A clean work directory each time: no job state, spool or shards of an earlier run.
case $(realpath -m -- "$work_arg") in
  / | "$HOME" | "$src") fail "WORK_DIR '$work_arg' would remove $(realpath -m -- "$work_arg")" ;;
esac
rm -rf -- "$work_arg"
mkdir -p -- "$work_arg"
work=$(realpath -- "$work_arg")
chmod 755 "$work"
mkdir -m 755 "$work/munge" "$work/state" "$work/log" "$work/run" "$work/jobs"
# Unix socket paths have at most 107 bytes: munged's socket, slurmd's step sockets (its spool)
# and PMIx's (TmpFS) go under WORK_DIR where it is short, else under a short directory of their
# own in /tmp, removed at the end.
if [ ${#work} -le 48 ]; then
  sockets=$work
else
  sockets=$(mktemp -d /tmp/etalon-slurm.XXXXXX)
  chmod 755 "$sockets"
  echo "slurm_one_node: WORK_DIR is long: the sockets' directories in $sockets"
fi
mkdir -p "$sockets/munge-socket" "$sockets/spool" "$sockets/tmp"
chmod 755 "$sockets/munge-socket" "$sockets/spool" "$sockets/tmp"

# No variable of an enclosing SLURM job or MPI launch (or of the caller's habits) may steer this
# cluster's clients or etalon's MPI detection: only SLURM_CONF below. Open MPI's settings
# (OMPI_MCA_*, OMPI_ALLOW_RUN_AS_ROOT*) stay.
while IFS= read -r name; do
  unset "$name"
done < <(compgen -e | grep -E '^(SLURM_|SBATCH_|SRUN_|SALLOC_|SQUEUE_|SINFO_|SCONTROL_|PMIX_|PMI_|OMPI_COMM_WORLD_|OMPI_UNIVERSE_SIZE)' || true)

conf="$work/slurm.conf"
export SLURM_CONF="$conf"
sock="$sockets/munge-socket/munge.socket"
user=$(id -un)
cpus=$(nproc)
# RealMemory in MB, a little under the machine's so that slurmd's own count is never below it.
mem_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
[ "$mem_mb" -gt 0 ] || mem_mb=1000

started=$(date +%s)
munged_pid="" slurmctld_pid="" slurmd_pid=""

show_logs() {
  local f
  for f in "$work"/log/*.log; do
    [ -f "$f" ] || continue
    echo "---- $f (last 40 lines)" >&2
    tail -n 40 -- "$f" >&2
  done
}

# Stops a daemon by its pid: SIGTERM, a bounded wait, then SIGKILL.
stop_pid() {
  local pid=$1 i
  [ -n "$pid" ] || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for i in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}

# The processes of this cluster's jobs outlive slurmd where scancel did not end them: the jobs'
# own, whose environment has this test's marker ETALON_SLURM_ONE_NODE=WORK_DIR (exported before
# the first sbatch; sbatch passes the submitter's environment), and the slurmstepd, which hold
# this slurmd's log file open. No other process is touched.
marker="ETALON_SLURM_ONE_NODE=$work"
kill_job_processes() {
  local f log_glob pids=()
  unset ETALON_SLURM_ONE_NODE
  log_glob=$work/log/slurmd.log
  log_glob=${log_glob//[/\\[}
  log_glob=${log_glob//\*/\\*}
  log_glob=${log_glob//\?/\\?}
  while IFS= read -r f; do
    f=${f#/proc/}
    f=${f%%/*}
    [ "$f" = "$$" ] || pids+=("$f")
  done < <(grep -lzxF -- "$marker" /proc/[0-9]*/environ 2>/dev/null || true
           find /proc/[0-9]*/fd -lname "$log_glob" 2>/dev/null || true)
  [ ${#pids[@]} -gt 0 ] || return 0
  kill -KILL "${pids[@]}" 2>/dev/null || true
}

cleanup() {
  local rc=$? i
  trap - EXIT INT TERM
  if [ -n "$slurmctld_pid" ] && kill -0 "$slurmctld_pid" 2>/dev/null; then
    scancel --quiet --full --user="$user" 2>/dev/null || true
    for i in $(seq 30); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  stop_pid "$slurmd_pid"
  stop_pid "$slurmctld_pid"
  kill_job_processes
  stop_pid "$munged_pid"
  [ "$sockets" = "$work" ] || rm -rf -- "$sockets"
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    show_logs
  fi
  echo "slurm_one_node: daemons stopped, $(( $(date +%s) - started )) s in all"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# ---- munge: its own key, socket, pid, seed and log under WORK_DIR.
key="$work/munge/munge.key"
if command -v mungekey >/dev/null 2>&1; then
  mungekey --create --keyfile="$key" --bits=1024 >/dev/null
else
  dd if=/dev/urandom of="$key" bs=128 count=1 status=none
fi
chmod 600 "$key"
# --force: munged refuses a key or socket whose parent directories are writable by others
# (a CI checkout may be anywhere); this directory is the test's own.
munged --foreground --force --socket="$sock" --key-file="$key" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" --log-file="$work/log/munged.log" --num-threads=2 \
  >>"$work/log/munged.log" 2>&1 &
munged_pid=$!
for i in $(seq 50); do
  [ -S "$sock" ] && break
  kill -0 "$munged_pid" 2>/dev/null || fail "munged exited at start"
  sleep 0.1
done
[ -S "$sock" ] || fail "munged made no socket $sock in 5 s"
munge -n -S "$sock" | unmunge -S "$sock" >/dev/null || fail "munge/unmunge through $sock do not agree"

# ---- Ports: 16817 (slurmctld) and 16818 (slurmd), not SLURM's 6817/6818; where taken (a second
# run of this test, from another build tree), the next free pair below 16917.
ports=$(python3 - <<'PY'
import socket

def free(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        s.bind(("", port))
        return True
    except OSError:
        return False
    finally:
        s.close()

for port in range(16817, 16917, 2):
    if free(port) and free(port + 1):
        print(port, port + 1)
        break
PY
)
read -r ctld_port slurmd_port <<<"$ports" || true
[ -n "${slurmd_port:-}" ] || fail "no free pair of ports in 16817-16918"

# ---- slurm.conf: one node (localhost), one partition, no accounting, no cgroups.
cat >"$conf" <<EOF
ClusterName=etalon-ci
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$sockets/spool
TmpFS=$sockets/tmp
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_interval=5
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
MinJobAge=600
DependencyParameters=kill_invalid_depend
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=localhost CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -c -f "$conf" >>"$work/log/slurmctld.out" 2>&1 &
slurmctld_pid=$!
slurmd -D -c -N localhost -f "$conf" >>"$work/log/slurmd.out" 2>&1 &
slurmd_pid=$!
export ETALON_SLURM_ONE_NODE="$work"

# The node idle within 60 s.
state=""
for i in $(seq 300); do
  kill -0 "$slurmctld_pid" 2>/dev/null || fail "slurmctld exited at start: $(cat "$work/log/slurmctld.out")"
  kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd exited at start: $(cat "$work/log/slurmd.out")"
  state=$(sinfo -h -N -n localhost -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "node localhost not idle in 60 s (state '${state}'): $(scontrol show node localhost 2>&1)"
echo "slurm_one_node: node localhost idle ($cpus CPUs, ${mem_mb} MB, ports $ctld_port $slurmd_port) after $(( $(date +%s) - started )) s"

# ---- Jobs: their final states, waited for with a bound.
terminal='^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)$'
# The states of a job's records (an array job has one per task), one a line.
job_states() {
  scontrol show job -o "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2
}
# wait_jobs SECONDS JOBID...: until every record of every job is in a terminal state.
wait_jobs() {
  local limit=$1 deadline id s done_all
  shift
  deadline=$(( $(date +%s) + limit ))
  while :; do
    done_all=1
    for id in "$@"; do
      s=$(job_states "$id")
      if [ -z "$s" ] || grep -qvE "$terminal" <<<"$s"; then
        done_all=0
        break
      fi
    done
    [ "$done_all" -eq 1 ] && return 0
    if [ "$(date +%s)" -ge "$deadline" ]; then
      echo "jobs not finished in $limit s:" >&2
      for id in "$@"; do scontrol show job "$id" >&2 || true; done
      return 1
    fi
    sleep 0.3
  done
}
# expect_completed NAME JOBID: every record of the job COMPLETED, else its records and output.
expect_completed() {
  local name=$1 id=$2 s
  s=$(job_states "$id")
  if [ -z "$s" ] || grep -qvx COMPLETED <<<"$s"; then
    echo "---- job $id ($name):" >&2
    scontrol show job "$id" >&2 || true
    local f
    for f in "$work"/jobs/*"$id"*; do
      [ -f "$f" ] && { echo "---- $f" >&2; cat -- "$f" >&2; }
    done
    fail "$name (job $id) did not complete: $(tr '\n' ' ' <<<"$s")"
  fi
}
submit() {
  local out
  out=$(sbatch --parsable --chdir="$work/jobs" "$@") || fail "sbatch $*: $out"
  echo "${out%%;*}"
}

# ---- The cluster itself: a batch job, an srun step, an array of 4, a dependent job.
cd "$work/jobs"
t0=$(date +%s)
j_wrap=$(submit --job-name=hello --output=hello-%j.out --wrap 'hostname; srun --ntasks=1 hostname')
# shellcheck disable=SC2016 # expanded by the job, not here
j_array=$(submit --job-name=array4 --array=0-3 --output=array4-%A_%a.out \
  --wrap 'echo "task ${SLURM_ARRAY_TASK_ID} of ${SLURM_ARRAY_TASK_COUNT}"')
j_dep=$(submit --job-name=after --dependency="afterok:$j_array" --output=after-%j.out \
  --wrap 'cat array4-*.out | sort')
wait_jobs 60 "$j_wrap" "$j_array" "$j_dep" || fail "the trivial jobs did not finish"
expect_completed "sbatch --wrap hostname + srun hostname" "$j_wrap"
expect_completed "array of 4" "$j_array"
expect_completed "job after the array" "$j_dep"
[ "$(grep -c . "hello-$j_wrap.out")" -eq 2 ] || fail "hello job: $(cat "hello-$j_wrap.out")"
expected=$(printf 'task %d of 4\n' 0 1 2 3)
[ "$(cat "after-$j_dep.out")" = "$expected" ] || fail "the dependent job saw: $(cat "after-$j_dep.out")"
echo "slurm_one_node: cluster checked (batch job, srun step, array of 4, dependent job) in $(( $(date +%s) - t0 )) s"

if [ "${SLURM_ONE_NODE_CLUSTER_ONLY:-0}" = 1 ]; then
  echo "slurm_one_node: SLURM_ONE_NODE_CLUSTER_ONLY=1: the etalon jobs left out"
  exit 0
fi

# ---- The campaign: one process, the array and its merge (submit.sh), the MPI job.
help=$("$etalon" montecarlo --help 2>&1) || true
grep -q -e --shard <<<"$help" \
  || fail "$etalon montecarlo has no --shard: this etalon cannot fly a campaign in shards"
campaign=$(realpath -- "$src/tests/campaigns/small.json")
runs=40
shards=4
slurm_dir="$src/examples/slurm"

t0=$(date +%s)
rc_single=0
"$etalon" montecarlo "$campaign" --runs "$runs" --json "$work/single.json" >"$work/single.log" 2>&1 || rc_single=$?
case $rc_single in
  0 | 1) ;;
  *) fail "the single-process run exited $rc_single: $(cat "$work/single.log")" ;;
esac

submitted=$(ETALON="$etalon" ETALON_SHARDS="$shards" ETALON_SUMMARY="$work/array-summary.json" \
  bash "$slurm_dir/submit.sh" "$campaign" "$runs" "$work/shards-array" \
  -- --chdir="$work/jobs" --cpus-per-task=1 --time=5) || fail "submit.sh failed: $submitted"
array_job=$(sed -n 's/^array_job=\([0-9][0-9]*\)$/\1/p' <<<"$submitted")
merge_job=$(sed -n 's/^merge_job=\([0-9][0-9]*\)$/\1/p' <<<"$submitted")
[[ -n $array_job && -n $merge_job ]] || fail "submit.sh printed no job ids: $submitted"

mpi_job=$(ETALON="$etalon" ETALON_SHARDS="$shards" \
  submit --ntasks=2 --cpus-per-task=1 --time=5 "$slurm_dir/montecarlo-mpi.sbatch" \
  "$campaign" "$runs" "$work/shards-mpi" "$work/mpi-summary.json")
echo "slurm_one_node: submitted array job $array_job ($shards tasks), merge job $merge_job, MPI job $mpi_job (2 tasks)"

wait_jobs 120 "$array_job" "$merge_job" "$mpi_job" || fail "the campaign's jobs did not finish in 120 s"

# expect_exit NAME JOBID RC: every record of the job ended with exit code RC (COMPLETED for 0).
expect_exit() {
  local name=$1 id=$2 want=$3 codes
  if [ "$want" -eq 0 ]; then
    expect_completed "$name" "$id"
    return 0
  fi
  codes=$(scontrol show job -o "$id" 2>/dev/null | grep -o 'ExitCode=[0-9:]*' | cut -d= -f2 | sort -u)
  if [ "$codes" != "$want:0" ]; then
    scontrol show job "$id" >&2 || true
    cat -- "$work"/jobs/*"$id"* >&2 2>/dev/null || true
    fail "$name (job $id) ended with exit code(s) $(tr '\n' ' ' <<<"$codes"), not $want like the single process"
  fi
}
expect_completed "the array (one shard a task)" "$array_job"
expect_exit "the merge job" "$merge_job" "$rc_single"
expect_exit "the MPI job" "$mpi_job" "$rc_single"
for dir in shards-array shards-mpi; do
  for ((i = 0; i < shards; i++)); do
    [ -f "$work/$dir/shard-$i-of-$shards.h5" ] || fail "no $dir/shard-$i-of-$shards.h5: $(ls -- "$work/$dir" 2>&1)"
  done
done
echo "slurm_one_node: the campaign's jobs done in $(( $(date +%s) - t0 )) s"

python3 - "$work/single.json" "$work/array-summary.json" "$work/mpi-summary.json" <<'PY'
import json
import sys

def load(path):
    with open(path) as f:
        summary = json.load(f)
    timing = summary.pop("timing")
    return summary, timing

single, single_timing = load(sys.argv[1])
laws = ", ".join(law.get("law", law.get("id", "?")) if isinstance(law, dict) else str(law)
                 for law in single.get("laws", []))
print(f"slurm_one_node: single process: {sys.argv[1]}: runs {single.get('runs')} per law, "
      f"seed {single.get('seed')}, laws {laws}; timing {single_timing}")
failed = False
for name, path in (("array + merge", sys.argv[2]), ("srun MPI", sys.argv[3])):
    summary, timing = load(path)
    if summary == single:
        print(f"slurm_one_node: {name}: {path} equals the single-process summary "
              f"(every key but \"timing\"; its timing {timing})")
        continue
    failed = True
    for key in sorted(set(single) | set(summary)):
        if single.get(key) != summary.get(key):
            print(f"FAIL: {name}: {path}: key {key!r} differs:\n  single: {json.dumps(single.get(key))[:800]}"
                  f"\n  {name}: {json.dumps(summary.get(key))[:800]}", file=sys.stderr)
if failed:
    sys.exit(1)
PY
echo "slurm_one_node: passed: the job array + merge and the srun MPI job give the single-process summary"
