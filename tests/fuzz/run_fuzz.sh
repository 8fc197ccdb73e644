#!/usr/bin/env bash
# The fuzz test: a corpus mutated from the examples and tests/scenarios by scenario_mutator.cpp
# (seeded), each file through `etalon simulate`, `etalon crosscheck SCENARIO` and
# `etalon design --scenario`, each under a timeout, against the contract:
#   - the exit status is documented for the command: simulate and crosscheck 0, 1 or 2; design
#     0, 2, 3 or 4 (app/verbs/design_command.hpp) — never a signal (crash), 70 (internal error) or a
#     timeout (hang);
#   - no null or non-finite number in any output file (output_check.cpp), and a run that exits 0
#     writes the outputs it was asked for;
#   - a refusal (exit 2) leaves no output file and names the scenario file on stderr;
#   - no raw control character on stdout or stderr, no nan or inf printed by a run that ends with an
#     outcome (any documented status but 2);
#   - no command run from the file's content or name (no INJECTED file appears).
# Prints the counts (files, classes, exit statuses per command, failures per kind) and each
# failing class with an example file; exit 1 if any run breaks the contract.
#
#   run_fuzz.sh ETALON MUTATOR CHECKER WORK COUNT SOURCE...   (SOURCE: the mutator's arguments,
#   e.g. --primary examples/*.json --secondary tests/scenarios/*.json)
# Environment: ETALON_FUZZ_SEED (default 16), ETALON_FUZZ_COUNT (overrides COUNT),
# ETALON_FUZZ_FULL=1 (the whole corpus, 3000 files), ETALON_FUZZ_JOBS (default: the CPUs),
# ETALON_FUZZ_CORPUS=DIR (replay DIR's *.json instead of mutating, e.g. saved failing files; the
# class is "replay"), ETALON_FUZZ_TIMEOUT (seconds per command, default 20),
# ETALON_FUZZ_MEMORY_KB (per command, default 3000000: an allocation beyond it fails as bad_alloc,
# exit 70).
set -u
etalon=$1 mutator=$2 checker=$3 work=$4 count=$5
shift 5
seed=${ETALON_FUZZ_SEED:-16}
count=${ETALON_FUZZ_COUNT:-$count}
[ "${ETALON_FUZZ_FULL:-0}" = 1 ] && count=3000
jobs=${ETALON_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}
limit=${ETALON_FUZZ_TIMEOUT:-20}
memory=${ETALON_FUZZ_MEMORY_KB:-3000000}
command -v timeout >/dev/null || { echo "run_fuzz: timeout (coreutils) is required"; exit 1; }

start=$(date +%s)
rm -rf "$work"
mkdir -p "$work/results" "$work/out" || exit 1
corpus=$work/corpus
if [ -n "${ETALON_FUZZ_CORPUS:-}" ]; then
  corpus=$ETALON_FUZZ_CORPUS
  count=$(find "$corpus" -maxdepth 1 -name '*.json' | wc -l)
else
  "$mutator" --seed "$seed" --count "$count" --out "$corpus" "$@" || { echo "run_fuzz: the mutator failed"; exit 1; }
fi

# One corpus file through the three commands; one result line per command:
#   index, class, command, exit status, verdicts (ok, or space-separated failure kinds), ms, the
#   first line of stderr.
one() {
  local LC_ALL=C file=$1 base idx class
  shopt -s nullglob dotglob
  base=$(basename -- "$file")
  local named   # what a refusal must quote of the file's name
  if [[ $base =~ ^[0-9]{5}- ]]; then   # NNNNN-<class>-<source>.json (the mutator's)
    idx=${base%%-*}
    class=${base#*-}
    class=${class%%-*}
    named="$idx-"
  else                                 # a replayed file: its name, up to a byte a message may escape
    idx=${base%.json}
    class=replay
    [[ $base =~ ^[A-Za-z0-9_.+-]+ ]] && named=${BASH_REMATCH[0]} || named=$base
  fi
  local cmd
  for cmd in simulate crosscheck design; do
    local dir="$work/out/$idx/$cmd" o
    o="$dir/o"
    mkdir -p "$o"
    local -a args allowed required
    case $cmd in
      simulate) args=(simulate "$file" --csv "$o/sim.csv" --json "$o/sim.json"); allowed=(0 1 2)
                required=("$o/sim.csv" "$o/sim.json") ;;
      crosscheck) args=(crosscheck "$file" --json "$o/cc.json" --csv "$o/cc_csv"); allowed=(0 1 2)
                  required=("$o/cc.json") ;;
      design) # even files a (ζ, ωn) design with its predicted peaks, odd files the limit search
              if [[ $idx =~ ^[0-9]+$ ]] && (( 10#$idx % 2 == 0 )) || [[ $class == replay ]]; then
                args=(design --scenario "$file" --zeta 0.9 --wn 0.5 --json "$o/design.json")
              else
                args=(design --scenario "$file" --max-rate 0.3 --max-accel 0.05 --max-torque 0.5 --json "$o/design.json")
              fi
              allowed=(0 2 3 4); required=("$o/design.json") ;;
    esac
    local t0=${EPOCHREALTIME/./}
    (cd "$dir" && ulimit -v "$memory" && exec timeout -k 2 "$limit" "$etalon" "${args[@]}") \
      </dev/null >"$dir/stdout" 2>"$dir/stderr"
    local rc=$? v="" ms=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))
    if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
      v+=" hang"
    elif [ "$rc" -gt 128 ]; then
      v+=" crash"
    elif [ "$rc" -eq 70 ]; then
      v+=" exit70"
    elif [[ " ${allowed[*]} " != *" $rc "* ]]; then
      v+=" bad_status"
    fi
    local -a written=("$o"/*)
    if [ "$rc" -eq 2 ]; then
      [ "${#written[@]}" -eq 0 ] || v+=" output_after_refusal"
      grep -qaF -- "$named" "$dir/stderr" || v+=" refusal_unnamed"
    elif [ "${#written[@]}" -gt 0 ]; then
      "$checker" "$o" >"$dir/check" 2>&1 || v+=" nonfinite"
    fi
    if [ "$rc" -eq 0 ]; then
      local r
      for r in "${required[@]}"; do [ -e "$r" ] || { v+=" missing_output"; break; }; done
    fi
    if grep -qaP '[\x00-\x08\x0b-\x1f\x7f]' "$dir/stdout" "$dir/stderr"; then v+=" raw_control"; fi
    # An outcome (not a refusal, which may quote the file's "nan") prints no non-finite figure.
    if [ "$rc" -ne 2 ] && [[ " ${allowed[*]} " == *" $rc "* ]] && grep -qaiwE 'nan|inf|infinity' "$dir/stdout" "$dir/stderr"; then
      v+=" nonfinite_stdout"
    fi
    local said=""
    IFS= read -r -n 4000 said <"$dir/stderr"
    said=${said//[^[:print:]]/?}
    said=${said:0:160}
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$idx" "$class" "$cmd" "$rc" "${v:- ok}" "$ms" "$said" \
      >>"$work/results/$idx.tsv"
  done
}
export -f one
export work etalon checker limit memory

find "$corpus" -maxdepth 1 -name '*.json' -print0 | sort -z |
  xargs -0 -P "$jobs" -n 1 bash -c 'one "$1"' one
# The hostile names hold `touch INJECTED`: a shell that ran one would have made it in its directory.
injected=0
[ -z "$(find "$work" -name INJECTED 2>/dev/null)" ] && [ ! -e INJECTED ] || injected=1
cat "$work"/results/*.tsv | sort >"$work/results.tsv"
elapsed=$(( $(date +%s) - start ))

awk -F'\t' -v files="$count" -v injected="$injected" -v elapsed="$elapsed" -v seed="$seed" -v corpus="$corpus" '
  { classes[$2] = 1; status[$3 " " $4]++; runs++
    if ($6 > slowest) { slowest = $6; slowest_run = $1 " " $3 }
    n = split(substr($5, 2), kinds, " ")
    for (k = 1; k <= n; k++) if (kinds[k] != "ok") {
      fail[kinds[k]]++; failing++
      key = kinds[k] " " $3 " " $2
      if (!(key in example)) { example[key] = $1; said[key] = $4 ": " $7; order[++keys] = key }
      count_of[key]++
    } }
  END {
    nc = 0; for (c in classes) nc++
    printf "run_fuzz: %d files (seed %d), %d classes, %d runs, %d s\n", files, seed, nc, runs, elapsed
    split("simulate crosscheck design", commands, " ")
    for (c = 1; c <= 3; c++) {
      printf "run_fuzz: %s exit statuses:", commands[c]
      for (r = 0; r < 256; r++) if ((commands[c] " " r) in status) printf " %d: %d", r, status[commands[c] " " r]
      printf "\n"
    }
    split("crash hang exit70 bad_status nonfinite nonfinite_stdout output_after_refusal missing_output refusal_unnamed raw_control", all, " ")
    printf "run_fuzz: failures:"
    for (k = 1; k in all; k++) printf " %s=%d", all[k], fail[all[k]] + 0
    printf " injected=%d\n", injected
    printf "run_fuzz: slowest run %d ms (%s)\n", slowest, slowest_run
    for (k = 1; k <= keys; k++)
      printf "run_fuzz: FAIL %s (%d), e.g. %s/%s%s (exit %s)\n", order[k], count_of[order[k]], corpus,
             example[order[k]], example[order[k]] ~ /^[0-9]+$/ ? "-*" : ".json", said[order[k]]
    exit (failing > 0 || injected > 0 || runs != 3 * files) ? 1 : 0
  }' "$work/results.tsv"
