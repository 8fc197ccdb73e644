#!/bin/bash
# Merges the shards that montecarlo-array.sbatch wrote into the campaign's summary, the one a
# single process gives:
#   etalon montecarlo --merge OUT_DIR --json SUMMARY
# Submit it after the array, so that it starts only when every shard was written:
#   sbatch --dependency=afterok:<array job id> montecarlo-merge.sbatch [OUT_DIR [SUMMARY]]
# (submit.sh does that). Each argument, where absent or empty, comes from the environment,
# else from its default:
#   OUT_DIR   $ETALON_OUT, else shards                 the shards' directory
#   SUMMARY   $ETALON_SUMMARY, else OUT_DIR/summary.json  the summary JSON written
#   $ETALON   the etalon command, else `etalon` on PATH
# The job's exit code is etalon's: 0 every run converged, 1 some did not (the summary is written
# all the same), 2 bad input (a shard missing, shards of different campaigns: nothing written).
# The summary is also printed to the job's output. Nothing given here is evaluated.
#
#SBATCH --job-name=etalon-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:15:00
#SBATCH --output=etalon-merge-%j.out
set -euo pipefail

die() {
  echo "montecarlo-merge: $*" >&2
  exit 2
}
as_path() {
  case $1 in
    -*) printf './%s' "$1" ;;
    *) printf '%s' "$1" ;;
  esac
}

out_dir=${1:-${ETALON_OUT:-shards}}
summary=${2:-${ETALON_SUMMARY:-$out_dir/summary.json}}
etalon=${ETALON:-etalon}

[ -d "$out_dir" ] || die "no shard directory '$out_dir'"
command -v -- "$etalon" >/dev/null 2>&1 || die "the etalon command '$etalon' is not found (set ETALON)"

echo "montecarlo-merge: job ${SLURM_JOB_ID:-?}: merging the shards in $out_dir into $summary"
rc=0
"$etalon" montecarlo --merge "$(as_path "$out_dir")" --json "$(as_path "$summary")" || rc=$?
case $rc in
  0) echo "montecarlo-merge: wrote $summary (every run converged)" ;;
  1) echo "montecarlo-merge: wrote $summary (some runs did not converge)" ;;
  *) echo "montecarlo-merge: etalon exited $rc: no summary" >&2 ;;
esac
exit "$rc"
