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


def without_timings(path):
    j = json.load(open(path))
    j.pop("seconds", None)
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
compared = [f for f in files_under(a) if f.endswith((".h5", ".csv", ".png"))]
_, mismatch, errors = filecmp.cmpfiles(a, b, compared, shallow=False)
if mismatch or errors or len(compared) < 10:
    failures.append(f"files that differ: {mismatch + errors} (of {len(compared)})")
if without_timings(os.path.join(a, "out/results.json")) != without_timings(os.path.join(b, "out/results.json")):
    failures.append("results.json differs (timings aside)")
print(f"compare_builds: {len(compared)} data set, CSV and picture files and results.json compared")
if failures:
    sys.exit("compare_builds: the builds disagree: " + "; ".join(failures))
print("compare_builds: same bytes")
shutil.rmtree(WORK, ignore_errors=True)
