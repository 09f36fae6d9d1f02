#!/usr/bin/python3
"""Recomputes every row of a `grasptune reproduce` results.json from the
predictions.csv files it names, and fails if any figure disagrees.

Usage: /usr/bin/python3 tests/experiments/check_results.py OUT_DIR
"""
import csv
import json
import math
import os
import sys


def rows_from_csv(path):
    groups = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["class"], float(r["view"]))
            true = [float(v) for k, v in r.items() if k.startswith("true_")]
            est = [float(v) for k, v in r.items() if k.startswith("est_")]
            wrong = r["selected_class"] != r["class"] or abs(float(r["selected_view"]) - float(r["view"])) > 1e-6
            groups.setdefault(key, []).append((true, est, wrong))
    return groups


def metrics(frames):
    n = len(frames)
    dims = len(frames[0][0])
    mean = [sum(t[j] for t, _, _ in frames) / n for j in range(dims)]
    err = [math.sqrt(sum((a - b) ** 2 for a, b in zip(t, e))) for t, e, _ in frames]
    spread = sum(sum((t[j] - mean[j]) ** 2 for j in range(dims)) for t, _, _ in frames)
    m = sum(err) / n
    return {
        "frames": n,
        "rms": sum(e * e for e in err) / spread,
        "enorm_mean": m,
        "enorm_std": math.sqrt(max(0.0, sum(e * e for e in err) / n - m * m)),
        "esel_pct": 100.0 * sum(w for _, _, w in frames) / n,
    }


def main(out):
    results = json.load(open(os.path.join(out, "results.json")))
    bad = 0
    for exp in results["experiments"]:
        groups = rows_from_csv(os.path.join(out, exp["predictions"]))
        if len(groups) != len(exp["rows"]):
            print(f"{exp['name']}: {len(groups)} groups in CSV, {len(exp['rows'])} rows in JSON")
            bad += 1
        for row in exp["rows"]:
            got = metrics(groups[(row["class"], float(row["view"]))])
            for key in ("frames", "rms", "enorm_mean", "enorm_std", "esel_pct"):
                want = row[key]
                if want is None:  # E_SEL does not apply to this row
                    continue
                if abs(got[key] - want) > 1e-4 * max(1.0, abs(want)):
                    print(f"{exp['name']} {row['class']} {row['view']}: {key} json {want} csv {got[key]}")
                    bad += 1
    print("check_results:", "OK" if bad == 0 else f"{bad} mismatches")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "out"))
