#!/usr/bin/env bash
# The documents that list the classical baselines by hand name every one the registry has
# (`etalon baselines`, runtime/flight/baselines/), and no other "baseline:<id>" is refused by the
# command unless it is the former baseline:mrp_pd:
#   baselines_docs_check.sh ETALON SOURCE_ROOT WORK_DIR
set -euo pipefail
etalon=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$etalon" baselines --json "$work/baselines.json" >"$work/baselines.txt" || fail "etalon baselines"
cat "$work/baselines.txt"
python3 - "$work/baselines.json" "$work/baselines.txt" "$src" <<'PY'
import json, re, sys
listed = json.load(open(sys.argv[1]))["baselines"]
text = open(sys.argv[2]).read().splitlines()
src = sys.argv[3]
ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
check(len(listed) >= 4 and len(text) == len(listed), f"{len(listed)} baselines, one line each")
for b, line in zip(listed, text):
    check(line.startswith(b["name"] + " ") and b["description"] in line and b["citation"] in line,
          f"{b['name']}: its line names it, its description and citation")
    check(b["name"] == "baseline:" + b["id"] and b["description"] and b["citation"], f"{b['name']}: JSON fields")
# The documents with a list of the baselines: every registered one, and none that is not.
names = {b["name"] for b in listed}
for doc in ("docs/baselines.md", "docs/scenario.md", "docs/campaign.md"):
    body = open(f"{src}/{doc}").read()
    for n in sorted(names):
        check(f"`{n}`" in body or f'"{n}"' in body, f"{doc} names {n}")
    mentioned = set(re.findall(r"baseline:[a-z_0-9]+", body)) - {"baseline:mrp_pd"}
    check(mentioned <= names, f"{doc} names no other baseline ({sorted(mentioned - names)})")
sys.exit(0 if ok else 1)
PY
