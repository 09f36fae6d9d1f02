#!/usr/bin/python3
"""Checks issue 7's item-5 conditions on a reproduce output, from its CSVs.

For every DA-TEST and DV-TEST-1 row of every data set: does `action-tuned`
(preset best) beat ridge, knn and global-mdn on mean RMS; on `paper`, is its
mean RMS at or below the paper's and its mean E_SEL at most 2 points above.
RMS and E_SEL are recomputed from the predictions CSV of each run (not read
from results.json). Prints one line per row and exits 1 if any condition fails.

usage: /usr/bin/python3 scripts/item5_conditions.py OUT
"""
import csv
import json
import os
import statistics
import sys

import numpy as np


def row_metrics(path):
    """(class, view) -> (rms, esel or None) of one predictions CSV."""
    groups = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            groups.setdefault((r["class"], float(r["view"])), []).append(r)
    out = {}
    for key, rows in groups.items():
        true_cols = [c for c in rows[0] if c.startswith("true_")]
        t = np.array([[float(r[c]) for c in true_cols] for r in rows])
        e = np.array([[float(r["est_" + c[5:]]) for c in true_cols] for r in rows])
        rms = ((t - e) ** 2).sum() / ((t - t.mean(axis=0)) ** 2).sum()
        sel = [r for r in rows if r["selected_class"] != ""]
        esel = None
        if sel:
            wrong = sum(1 for r in sel if r["selected_class"] != r["class"] or float(r["selected_view"]) != float(r["view"]))
            esel = 100.0 * wrong / len(sel)
        out[key] = (rms, esel)
    return out


def main(out):
    res = json.load(open(os.path.join(out, "results.json")))
    table = {}  # (dataset, experiment, method, preset) -> {(class, view): ([rms], [esel])}
    paper = {}
    for e in res["experiments"]:
        if e["name"] not in ("DA-TEST", "DV-TEST-1"):
            continue
        key = (e["dataset"], e["name"], e["method"], e["preset"])
        acc = table.setdefault(key, {})
        for run in e["runs"]:
            for k, (rms, esel) in row_metrics(os.path.join(out, run["predictions"])).items():
                a = acc.setdefault(k, ([], []))
                a[0].append(rms)
                if esel is not None:
                    a[1].append(esel)
        for s in e["summary"]:
            if s["paper"]:
                paper[(e["name"], s["class"], float(s["view"]))] = s["paper"]
    failed = 0
    for (ds, exp, method, preset), rows in sorted(table.items()):
        if method != "action-tuned" or preset != "best":
            continue
        for (cls, view), (rms, esel) in sorted(rows.items()):
            ours = statistics.mean(rms)
            notes, ok = [], True
            for rival in ("ridge", "knn", "global-mdn"):
                r = table.get((ds, exp, rival, "best"), {}).get((cls, view))
                if r is None:
                    continue
                theirs = statistics.mean(r[0])
                good = ours < theirs
                ok &= good
                notes.append(f"{rival} {theirs:.3f}{'' if good else ' (lost)'}")
            p = paper.get((exp, cls, view))
            if ds == "paper" and p:
                good = ours <= p["rms"]
                ok &= good
                notes.append(f"paper RMS {p['rms']}{'' if good else ' (above)'}")
                if esel and p.get("esel_pct") is not None:
                    m = statistics.mean(esel)
                    good = m <= p["esel_pct"] + 2
                    ok &= good
                    notes.append(f"E_SEL {m:.1f}% vs paper {p['esel_pct']}%{'' if good else ' (above)'}")
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {ds:7s} {exp:9s} {cls}@{view:g}: action-tuned RMS {ours:.3f}; " + "; ".join(notes))
    print(f"{failed} row(s) fail the item-5 conditions")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "out"))
