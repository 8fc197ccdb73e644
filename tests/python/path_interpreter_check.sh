#!/usr/bin/env bash
# The issue's own check, with whatever `python3` is first on PATH (pyenv's, a virtualenv's, or
# Debian's): `import etalon` from PYTHONPATH=build/python, a 1000-run campaign, its summary equal
# to `etalon montecarlo ... --runs 1000 --json` but the timing, and its runs equal to the CSV.
# Exit 77 (skipped) when that python3 is of another minor version than the build's (the extension
# cannot load there).
#   path_interpreter_check.sh ETALON BUILD_PYTHON_DIR SOURCE WORK BUILD_PYTHON_VERSION
set -euo pipefail
etalon=$1 pythonpath=$2 source=$3 work=$4 version=$5
python=$(command -v python3) || { echo "no python3 on PATH"; exit 77; }
have=$("$python" -c 'import sys; print("%d.%d" % sys.version_info[:2])')
if [ "$have" != "$version" ]; then
  echo "skipped: $python is Python $have, the module is built for $version"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
cd "$source"
"$etalon" montecarlo examples/montecarlo-regular.json --runs 1000 --json "$work/cli.json" --csv "$work/cli.csv" >/dev/null
PYTHONPATH=$pythonpath "$python" - "$work/cli.json" "$work/cli.csv" <<'PY'
import csv, json, math, sys
import etalon
r = etalon.montecarlo('examples/montecarlo-regular.json', runs=1000)
cli = json.load(open(sys.argv[1]))
a, b = dict(r["summary"]), dict(cli)
a.pop("timing"); b.pop("timing")
assert a == b, "the summaries differ"
rows = list(csv.DictReader(open(sys.argv[2], newline="")))
runs = r["runs"]
assert len(rows) == len(runs["run"])
for i, row in enumerate(rows):
    for k, text in row.items():
        v = runs[k][i]
        if k in ("law", "outcome", "message"):
            assert str(v) == text, (i, k)
        elif text == "":
            assert math.isnan(v), (i, k)
        else:
            assert float(v) == float(text), (i, k, v, text)
print(f"{sys.executable} (Python {sys.version.split()[0]}): etalon.montecarlo equals etalon montecarlo "
      f"--runs 1000: {len(rows)} rows, {len(a['laws'])} laws")
PY
