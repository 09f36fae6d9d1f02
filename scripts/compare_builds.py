#!/usr/bin/python3
"""Two builds of grasptune give the same bytes: a small `generate` (both data
sets) and a quick `reproduce` (every method) run with each executable, the
data set files, the predictions CSVs, the pictures and results.json (timings
aside) compared byte for byte. .ci/run compares the default build (unity
batches, precompiled headers, the glue code at -O1) with one built without
unity batches or precompiled headers and every file at -O2.

usage: compare_builds.py GRASPTUNE_A GRASPTUNE_B HAND.glb WORK_DIR
"""
import filecmp
import json
import os
import re
import shutil
import subprocess
import sys

A, B, HAND, WORK = (os.path.abspath(p) for p in sys.argv[1:5])
shutil.rmtree(WORK, ignore_errors=True)
failures = []


def run(exe, args, cwd):
    os.makedirs(cwd, exist_ok=True)
    done = subprocess.run([exe] + args, cwd=cwd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{exe} {' '.join(args)} failed:\n{done.stderr}")


def files_under(d):
    out = []
    for root, _, names in os.walk(d):
        out += [os.path.relpath(os.path.join(root, n), d) for n in names]
    return sorted(out)


# Cached data sets are named <name>-<hash>.h5, the hash covering the code
# that made them (so each build names its own): compared by <name>.
CACHED = re.compile(r"^(cache/[a-z-]+)-[0-9a-f]{16}\.h5$")


def key(path):
    m = CACHED.match(path)
    return m.group(1) + ".h5" if m else path


def without_timings(path):
    j = json.load(open(path))
    j.pop("seconds", None)
    for d in j["datasets"]:  # the cached files' names (their hashes cover the code)
        for k in ("file", "jittered_file", "any_view_file"):
            d.pop(k, None)
    for e in j["experiments"]:
        for r in e["runs"]:
            r.pop("seconds", None)
    return j


for name, exe in (("a", A), ("b", B)):
    base = os.path.join(WORK, name)
    for dataset in ("paper", "varied"):
        run(exe, ["generate", "--dataset", dataset, "--hand", HAND, "--views=-40:40:40", "--actions", "3",
                  "--frames", "10", "--seed", "7", "-q", "-o", f"{dataset}.h5"], base)
    run(exe, ["reproduce", "--hand", HAND, "--actions", "6", "--frames", "8", "--views", "0,20", "--split",
              "2/1/3", "--components", "8", "--quick", "--repeats", "1", "--quiet", "--out", "out", "--cache",
              "cache"], base)

a, b = os.path.join(WORK, "a"), os.path.join(WORK, "b")
in_a = {key(f): f for f in files_under(a) if f.endswith((".h5", ".csv", ".png"))}
in_b = {key(f): f for f in files_under(b) if f.endswith((".h5", ".csv", ".png"))}
if sorted(in_a) != sorted(in_b):
    failures.append(f"the builds wrote other files: {sorted(set(in_a) ^ set(in_b))}")
mismatch = [k for k in sorted(set(in_a) & set(in_b))
            if not filecmp.cmp(os.path.join(a, in_a[k]), os.path.join(b, in_b[k]), shallow=False)]
compared = list(in_a)
if mismatch or len(compared) < 10:
    failures.append(f"files that differ: {mismatch} (of {len(compared)})")
if without_timings(os.path.join(a, "out/results.json")) != without_timings(os.path.join(b, "out/results.json")):
    failures.append("results.json differs (timings aside)")
print(f"compare_builds: {len(compared)} data set, CSV and picture files and results.json compared")
if failures:
    sys.exit("compare_builds: the builds disagree: " + "; ".join(failures))
print("compare_builds: same bytes")
shutil.rmtree(WORK, ignore_errors=True)
