#!/bin/bash
# Submits a Monte Carlo campaign as a SLURM job array (montecarlo-array.sbatch, one shard per
# task) and the merge job after it (montecarlo-merge.sbatch, --dependency=afterok:<array>),
# then prints the two job ids:
#   array_job=<id>
#   merge_job=<id>
#
# usage: submit.sh [CAMPAIGN [RUNS [OUT_DIR]]] [-- SBATCH_OPTION...]
# Each argument, where absent or empty, comes from the environment, else from its default:
#   CAMPAIGN  $ETALON_CAMPAIGN, else campaign.json   the campaign file (docs/campaign.md)
#   RUNS      $ETALON_RUNS, else the campaign's own  runs per law
#   OUT_DIR   $ETALON_OUT, else shards               the shards' directory
#   $ETALON_SHARDS  the number of shards = array tasks, else 8
#   $ETALON_SUMMARY the merged summary JSON, else OUT_DIR/summary.json
#   $ETALON         the etalon command the jobs run, else `etalon` on their PATH
# The options after -- go to both sbatch calls (e.g. --partition=batch --account=me
# --cpus-per-task=8; the array's threads are its --cpus-per-task). Paths are made absolute
# here, so the jobs find them wherever they start. Nothing given here is evaluated.
set -euo pipefail

die() {
  echo "submit.sh: $*" >&2
  exit 2
}

here=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)
positional=()
while [ $# -gt 0 ]; do
  if [ "$1" = -- ]; then
    shift
    break
  fi
  positional+=("$1")
  shift
done
sbatch_options=("$@")
[ ${#positional[@]} -le 3 ] || die "at most CAMPAIGN RUNS OUT_DIR before --, got: ${positional[*]}"

campaign=${positional[0]:-${ETALON_CAMPAIGN:-campaign.json}}
runs=${positional[1]:-${ETALON_RUNS:-}}
out_dir=${positional[2]:-${ETALON_OUT:-shards}}
shards=${ETALON_SHARDS:-8}

[[ $shards =~ ^[1-9][0-9]{0,5}$ ]] || die "ETALON_SHARDS '$shards' is no count of shards (1, 2, ...)"
[ -z "$runs" ] || [[ $runs =~ ^[1-9][0-9]{0,12}$ ]] || die "RUNS '$runs' is no count of runs (1, 2, ... up to 1e12)"
[[ -f $campaign && -r $campaign ]] || die "campaign file '$campaign' is not a readable file"
command -v sbatch >/dev/null 2>&1 || die "sbatch is not found"

campaign=$(realpath -- "$campaign")
out_dir=$(realpath -m -- "$out_dir")
summary=${ETALON_SUMMARY:-$out_dir/summary.json}
summary=$(realpath -m -- "$summary")
if [ -n "${ETALON:-}" ] && [[ $ETALON == */* ]]; then
  ETALON=$(realpath -- "$ETALON")
  export ETALON
fi

# sbatch --parsable prints "<id>" or "<id>;<cluster>".
array_out=$(sbatch --parsable --array="0-$((shards - 1))" "${sbatch_options[@]}" \
  -- "$here/montecarlo-array.sbatch" "$campaign" "$runs" "$out_dir" "$shards") \
  || die "sbatch of the array failed: $array_out"
array_job=${array_out%%;*}
[[ $array_job =~ ^[0-9]+$ ]] || die "sbatch of the array printed no job id: $array_out"

merge_out=$(sbatch --parsable --dependency="afterok:$array_job" "${sbatch_options[@]}" \
  -- "$here/montecarlo-merge.sbatch" "$out_dir" "$summary") \
  || die "sbatch of the merge failed: $merge_out (the array, job $array_job, runs all the same;" \
         "merge it later: sbatch --dependency=afterok:$array_job $here/montecarlo-merge.sbatch)"
merge_job=${merge_out%%;*}
[[ $merge_job =~ ^[0-9]+$ ]] || die "sbatch of the merge printed no job id: $merge_out"

echo "submit.sh: $shards shards of $campaign into $out_dir (array job $array_job)," \
     "merged into $summary by job $merge_job" >&2
echo "array_job=$array_job"
echo "merge_job=$merge_job"
