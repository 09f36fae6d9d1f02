#!/usr/bin/env bash
# The command-line quick start of README.md, as written there (the first
# code block after "## Quick start: command line"), with build/grasptune
# standing for the CLI under test, run in an empty folder; then checks what
# it wrote. Usage: readme_quick_start.sh README.md GRASPTUNE WORK_DIR
set -euo pipefail
readme=$1 cli=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
/usr/bin/python3 - "$readme" > "$work/quick_start.sh" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
section = text.split("## Quick start: command line", 1)[1]
print(re.search(r"```\n(.*?)```", section, re.S).group(1))
PY
grep -q 'build/grasptune' "$work/quick_start.sh" || { echo "README.md: no quick start with build/grasptune"; exit 1; }
mkdir -p "$work/build"
ln -s "$cli" "$work/build/grasptune"
cd "$work"
bash -euo pipefail quick_start.sh > quick_start.log 2>&1 || { cat quick_start.log; exit 1; }
for f in demo/grasps.h5 demo/sheet.png demo/model.gtm demo/eval.json demo/new.h5 demo/estimate.png demo/estimate.json; do
  [ -s "$f" ] || { echo "the quick start did not write $f"; cat quick_start.log; exit 1; }
done
/usr/bin/python3 - <<'PY'
import json
ev = json.load(open("demo/eval.json"))
assert len(ev["rows"]) == 6 and all(0 < r["rms"] < 2 for r in ev["rows"]), ev["rows"]
est = json.load(open("demo/estimate.json"))["estimates"]
assert len(est) == 8 and all(len(e["angles"]) == 16 for e in est)
print("readme_quick_start: eval rows", [round(r["rms"], 3) for r in ev["rows"]])
PY
