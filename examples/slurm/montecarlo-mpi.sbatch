#!/bin/bash
# A Monte Carlo campaign over the MPI ranks of one allocation: srun starts one etalon per task,
#   srun --mpi=pmix etalon montecarlo CAMPAIGN [--runs RUNS] --out OUT_DIR --shards SHARDS --json SUMMARY
# the ranks share the SHARDS shards (written to OUT_DIR whole or not at all), then rank 0 merges
# them into SUMMARY, the summary that one process gives. Where OUT_DIR holds shard files already
# (the same job submitted again after a time limit or a node failure), --resume OUT_DIR instead
# of --out: the complete shards are kept and only the missing ones flown (shards of another
# campaign or shard count there are refused, exit 2).
#
# usage: sbatch [--ntasks=N] [--cpus-per-task=T] montecarlo-mpi.sbatch [CAMPAIGN [RUNS [OUT_DIR [SUMMARY]]]]
# Each argument, where absent or empty, comes from the environment, else from its default:
#   CAMPAIGN  $ETALON_CAMPAIGN, else campaign.json      the campaign file (docs/campaign.md)
#   RUNS      $ETALON_RUNS, else the campaign's own     runs per law
#   OUT_DIR   $ETALON_OUT, else shards                  the shards' directory (on a file system
#                                                       every node sees)
#   SUMMARY   $ETALON_SUMMARY, else OUT_DIR/summary.json
#   $ETALON_SHARDS    the number of shards, else 8 (more shards than ranks: finer pieces)
#   $ETALON_SRUN_MPI  srun's --mpi plug-in, else pmix
#   $ETALON           the etalon command, else `etalon` on PATH
# Each rank flies its runs on its task's CPUs (--cpus-per-task, 1 where unset) as threads.
#
# The MPI plug-in: etalon is built against Open MPI, which srun starts directly only through
# PMIx (`srun --mpi=list` names the plug-ins; Debian's Open MPI 4.1 has no PMI-2 client, so
# --mpi=pmi2 aborts in MPI_Init, and --mpi=none starts the tasks as unrelated single processes,
# each flying every shard). Where the site's srun has no pmix, run `mpirun etalon montecarlo ...`
# inside the allocation instead of srun.
# The job's exit code is etalon's: 0 every run converged, 1 some did not (the summary is written
# all the same), 2 bad input. Nothing given here is evaluated.
#
#SBATCH --job-name=etalon-mc-mpi
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=etalon-mc-mpi-%j.out
set -euo pipefail

die() {
  echo "montecarlo-mpi: $*" >&2
  exit 2
}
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
summary=${4:-${ETALON_SUMMARY:-$out_dir/summary.json}}
shards=${ETALON_SHARDS:-8}
mpi=${ETALON_SRUN_MPI:-pmix}
etalon=${ETALON:-etalon}

is_count "$shards" || die "ETALON_SHARDS '$shards' is no count of shards (1, 2, ...)"
[[ $mpi =~ ^[a-z0-9_]+$ ]] || die "ETALON_SRUN_MPI '$mpi' is no MPI plug-in name"
threads=${SLURM_CPUS_PER_TASK:-1}
is_count "$threads" || threads=1
[[ -f $campaign && -r $campaign ]] || die "campaign file '$campaign' is not a readable file"
command -v -- "$etalon" >/dev/null 2>&1 || die "the etalon command '$etalon' is not found (set ETALON)"

args=(montecarlo "$(as_path "$campaign")")
if [ -n "$runs" ]; then
  [[ $runs =~ ^[1-9][0-9]{0,12}$ ]] || die "RUNS '$runs' is no count of runs (1, 2, ... up to 1e12)"
  args+=(--runs "$runs")
fi
into=--out
for f in "$out_dir"/shard-*-of-*.h5; do
  [ -e "$f" ] && into=--resume
  break
done
args+=("$into" "$(as_path "$out_dir")" --shards "$shards" --json "$(as_path "$summary")" --threads "$threads")

mkdir -p -- "$(as_path "$out_dir")"
echo "montecarlo-mpi: job ${SLURM_JOB_ID:-?}: ${SLURM_NTASKS:-1} rank(s) x $threads thread(s), $shards shards into $out_dir, summary $summary"
# --cpus-per-task given to srun again: since SLURM 22.05 a step no longer inherits the batch
# job's. --kill-on-bad-exit: a rank that fails ends the others rather than leaving them waiting.
rc=0
srun --mpi="$mpi" --kill-on-bad-exit=1 --ntasks="${SLURM_NTASKS:-1}" --cpus-per-task="$threads" \
  "$etalon" "${args[@]}" || rc=$?
case $rc in
  0) echo "montecarlo-mpi: wrote $summary (every run converged)" ;;
  1) echo "montecarlo-mpi: wrote $summary (some runs did not converge)" ;;
  *) echo "montecarlo-mpi: srun/etalon exited $rc" >&2 ;;
esac
exit "$rc"
