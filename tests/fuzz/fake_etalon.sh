#!/usr/bin/env bash
# A stand-in for etalon that breaks the fuzz contract on purpose (fuzz_harness_check.sh): with
# FAKE_ETALON=good it refuses every file properly (exit 2, the file named, no output); with
# FAKE_ETALON=bad the scenario file's index (NNNNN-...) mod 12 picks one breach of run_fuzz.sh's
# contract per file.
set -u
file="" csv="" json=""
while [ $# -gt 0 ]; do
  case $1 in
    simulate|crosscheck|design) ;;
    --scenario) file=$2; shift ;;
    --csv) csv=$2; shift ;;
    --json) json=$2; shift ;;
    --zeta|--wn|--max-rate|--max-accel|--max-torque) shift ;;
    *) file=$1 ;;
  esac
  shift
done
if [ "${FAKE_ETALON:-good}" = good ]; then
  echo "etalon: scenario file '$file': refused" >&2
  exit 2
fi
idx=$(basename -- "$file")
idx=$((10#${idx%%-*}))
outputs() {   # finite outputs: a CSV file or a directory of one, and a JSON file
  if [ -n "$csv" ]; then
    case $csv in *.csv) printf 't,x\n0,1\n' >"$csv" ;; *) mkdir -p "$csv" && printf 't,x\n0,1\n' >"$csv/a.csv" ;; esac
  fi
  [ -z "$json" ] || echo '{"status": "ok", "x": 1.5}' >"$json"
}
case $((idx % 12)) in
  0) echo "etalon: internal error: fake" >&2; exit 70 ;;
  1) kill -SEGV $$ ;;
  2) sleep 60 ;;
  3) outputs; echo "etalon: scenario file '$file': refused" >&2; exit 2 ;;
  4) echo "etalon: something is wrong" >&2; exit 2 ;;
  5) outputs; [ -z "$json" ] || echo '{"status": "ok", "x": null}' >"$json"; exit 0 ;;
  6) outputs; [ -z "$csv" ] || { [[ $csv == *.csv ]] && printf 't,x\n0,nan\n' >"$csv"; }; exit 0 ;;
  7) exit 0 ;;
  8) outputs; printf 'final error \033[31m1 deg\n'; exit 0 ;;
  9) exit 5 ;;
  10) outputs; echo "final error nan deg"; exit 0 ;;
  11) outputs; (cd "$(dirname -- "$json")" && touch INJECTED); exit 0 ;;
esac
