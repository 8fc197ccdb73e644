#!/usr/bin/env bash
# The live progress line on a terminal: `script` (util-linux) gives etalon a pseudo-terminal.
# With it: "verify [i/n] <law>" redrawn in place (\r, ESC[K); with --quiet: none; the results on
# stdout are the same either way.
set -u
etalon=$1
if ! command -v script >/dev/null; then
  echo "progress_terminal: SKIPPED: no 'script' (bsdutils) to make a pseudo-terminal"
  exit 77   # CTest's SKIP_RETURN_CODE: shown as skipped, never as a pass
fi
args="verify --law '(5.7)-(5.12)' --witness-points 2"
on_tty=$(script -qec "'$etalon' $args" /dev/null) || { echo "etalon failed on a terminal"; exit 1; }
quiet=$(script -qec "'$etalon' --quiet $args" /dev/null) || { echo "etalon --quiet failed"; exit 1; }
fail=0
if ! grep -q $'verify \\[1/2\\] law_5_7_5_12 (5.7)-(5.12)  [0-9.]* s\e\\[K' <<<"$on_tty"; then
  echo "no live progress line on a terminal:"; printf '%q\n' "$on_tty"; fail=1
fi
if grep -q 'verify \[' <<<"$quiet" || grep -q $'\e\\[K' <<<"$quiet"; then
  echo "progress shown under --quiet:"; printf '%q\n' "$quiet"; fail=1
fi
# Without the progress line (everything up to each ESC[K), the terminal run shows the quiet run's results.
strip() { sed -e $'s/\r[^\r]*\e\\[K//g' -e $'s/\r//g' <<<"$1" | grep -v 'verify: every law proved'; }
if [ "$(strip "$on_tty" | sed 's/[0-9.]* s)$//; s/ [0-9.]*$//')" != "$(strip "$quiet" | sed 's/[0-9.]* s)$//; s/ [0-9.]*$//')" ]; then
  echo "results differ with and without progress"; fail=1
fi
[ $fail -eq 0 ] && echo "progress_terminal: live line on a terminal, none under --quiet"
exit $fail
