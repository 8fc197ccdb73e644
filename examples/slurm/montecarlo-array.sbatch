#!/bin/bash
# One shard of a Monte Carlo campaign per array task:
#   etalon montecarlo CAMPAIGN [--runs RUNS] --shard I/SHARDS --out OUT_DIR --threads T
# writes OUT_DIR/shard-I-of-SHARDS.h5 whole or not at all. A task that failed is simply
# submitted again: sbatch --array=3,5 montecarlo-array.sbatch ... with SHARDS (ETALON_SHARDS)
# given, since such an array is no longer 0-(N-1). A task whose shard file is there already (a
# requeued task, an array submitted again) flies nothing and succeeds (etalon's --resume: a shard
# file is only ever there complete); should it be of another campaign, the task exits 2 naming it.
# Merge the shards with montecarlo-merge.sbatch, submitted with --dependency=afterok:<this job>;
# submit.sh does both.
#
# usage: sbatch [--array=0-7] montecarlo-array.sbatch [CAMPAIGN [RUNS [OUT_DIR [SHARDS]]]]
# Each argument, where absent or empty, is taken from the environment, else from its default:
#   CAMPAIGN  $ETALON_CAMPAIGN, else campaign.json   the campaign file (docs/campaign.md)
#   RUNS      $ETALON_RUNS, else the campaign's own  runs per law (--runs)
#   OUT_DIR   $ETALON_OUT, else shards               where the shard files go (made if absent)
#   SHARDS    $ETALON_SHARDS, else SLURM_ARRAY_TASK_COUNT (the array must then be 0-(N-1))
#   $ETALON   the etalon command, else `etalon` on PATH
# The shard is SLURM_ARRAY_TASK_ID (0-based, below SHARDS); its threads are the task's CPUs
# (--cpus-per-task, 1 where unset). Relative paths are taken from the submission directory
# (the job's working directory). sbatch passes the submitting shell's environment by default
# (--export=ALL); where a site sets SBATCH_EXPORT=NONE, give the arguments instead.
# Nothing given here is evaluated: each value reaches etalon as one argument.
#
#SBATCH --job-name=etalon-mc
#SBATCH --array=0-7
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=etalon-mc-%A_%a.out
set -euo pipefail

die() {
  echo "montecarlo-array: $*" >&2
  exit 2
}
# A path that begins with '-' would be read as an option.
as_path() {
  case $1 in
    -*) printf './%s' "$1" ;;
    *) printf '%s' "$1" ;;
  esac
}
is_count() {
  [[ $1 =~ ^[1-9][0-9]{0,8}$ ]]
}

campaign=${1:-${ETALON_CAMPAIGN:-campaign.json}}
runs=${2:-${ETALON_RUNS:-}}
out_dir=${3:-${ETALON_OUT:-shards}}
shards=${4:-${ETALON_SHARDS:-}}
etalon=${ETALON:-etalon}

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "not an array task (SLURM_ARRAY_TASK_ID unset): submit with sbatch --array=0-N"
[[ $SLURM_ARRAY_TASK_ID =~ ^[0-9]{1,9}$ ]] || die "SLURM_ARRAY_TASK_ID '$SLURM_ARRAY_TASK_ID' is no index"
shard=$((10#$SLURM_ARRAY_TASK_ID))

if [ -z "$shards" ]; then
  count=${SLURM_ARRAY_TASK_COUNT:-}
  is_count "$count" || die "SLURM_ARRAY_TASK_COUNT '${count}' is no count: give SHARDS (ETALON_SHARDS)"
  if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != "$((count - 1))" ]; then
    die "the array is ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $count tasks, not 0-$((count - 1)):" \
        "give SHARDS (ETALON_SHARDS) to say how many shards the campaign has"
  fi
  shards=$count
fi
is_count "$shards" || die "SHARDS '$shards' is no count (1, 2, ...)"
[ "$shard" -lt "$shards" ] || die "array task $shard is no shard of $shards (0-$((shards - 1)))"

threads=${SLURM_CPUS_PER_TASK:-1}
is_count "$threads" || threads=1

[[ -f $campaign && -r $campaign ]] || die "campaign file '$campaign' is not a readable file"
command -v -- "$etalon" >/dev/null 2>&1 || die "the etalon command '$etalon' is not found (set ETALON)"

args=(montecarlo "$(as_path "$campaign")")
if [ -n "$runs" ]; then
  [[ $runs =~ ^[1-9][0-9]{0,12}$ ]] || die "RUNS '$runs' is no count of runs (1, 2, ... up to 1e12)"
  args+=(--runs "$runs")
fi
# --resume: a complete shard of this campaign already there (a requeued task, an array submitted
# again) is kept and nothing flies; a shard of another campaign there is refused (exit 2).
args+=(--shard "$shard/$shards" --resume "$(as_path "$out_dir")" --threads "$threads")
shard_file="$out_dir/shard-$shard-of-$shards.h5"

mkdir -p -- "$(as_path "$out_dir")"
echo "montecarlo-array: job ${SLURM_ARRAY_JOB_ID:-?} task $shard: shard $shard of $shards, $threads thread(s) on $(hostname)"
rc=0
"$etalon" "${args[@]}" || rc=$?
if [ "$rc" -ne 0 ]; then
  echo "montecarlo-array: etalon exited $rc for shard $shard/$shards" >&2
  exit "$rc"
fi
[ -f "$shard_file" ] || { echo "montecarlo-array: etalon exited 0 but wrote no $shard_file" >&2; exit 1; }
echo "montecarlo-array: wrote $shard_file"
