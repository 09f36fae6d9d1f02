#!/usr/bin/env python3
"""The ablation table of issue 7 from a reproduce folder (make ablation):
action-tuned per preset (best, paper, best with one departure switched off),
on data set `paper`: DA-TEST RMS and E_SEL per class, DV-TEST-1 RMS and
E_SEL as the mean over its views; mean +- sd over repeats. Markdown on stdout.

Usage: /usr/bin/python3 scripts/ablation_table.py OUT [DATASET]
"""
import json
import os
import statistics
import sys


def mean_sd(values):
    if not values:
        return None
    m = statistics.mean(values)
    s = statistics.stdev(values) if len(values) > 1 else 0.0
    return m, s


def fmt(ms, pct=False):
    if ms is None:
        return "n/a"
    return f"{ms[0]:.1f}% ± {ms[1]:.1f}" if pct else f"{ms[0]:.3f} ± {ms[1]:.3f}"


def per_repeat(entry, cls=None):
    """One value per repeat: the row's RMS and E_SEL, or their mean over views."""
    rms, esel = [], []
    for run in entry["runs"]:
        rows = [r for r in run["rows"] if cls is None or r["class"] == cls]
        if not rows:
            continue
        rms.append(statistics.mean(r["rms"] for r in rows))
        e = [r["esel_pct"] for r in rows if r["esel_pct"] is not None]
        if e:
            esel.append(statistics.mean(e))
    return mean_sd(rms), mean_sd(esel)


def main(out, dataset="paper"):
    path = os.path.join(out, "results.json")
    try:
        with open(path) as f:
            res = json.load(f)
    except (OSError, ValueError) as e:
        print(f"ablation_table: cannot read {path}: {e}", file=sys.stderr)
        return 1
    departures = {d["name"]: d for d in res.get("paper_departures", [])}
    entries = [e for e in res["experiments"] if e["dataset"] == dataset and e["method"] == "action-tuned"]
    if not entries:
        print(f"ablation_table: no action-tuned runs on data set '{dataset}' in {path}", file=sys.stderr)
        return 1
    presets = []
    for e in entries:
        if e["preset"] not in presets:
            presets.append(e["preset"])
    print(f"Ablation on `{dataset}`, {res['repeats']} repeats (mean ± sd), features {res['features']} "
          f"D = {res['components'] or 'each preset’s (50; 30 in paper and no-features-50)'}:\n")
    print("| preset | what changes | DA PG RMS | DA WH RMS | DA PG E_SEL | DA WH E_SEL | DV-TEST-1 RMS (mean of views) | DV-TEST-1 E_SEL |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for p in presets:
        by = {e["name"]: e for e in entries if e["preset"] == p}
        if p == "best":
            what = "grasptune's defaults"
        elif p == "paper":
            kept = [n for n, d in departures.items() if d.get("in_paper")]
            what = "every departure off but " + ", ".join(kept) if kept else "every departure off"
            what += " (the paper's configuration)"
        elif p == "paper-strict":
            what = "every departure off (the MDN alone)"
        elif p.startswith("paper+") and p[6:] in departures:
            what = "the paper's configuration with " + departures[p[6:]]["best"]
        elif p.startswith("no-") and p[3:] in departures:
            what = "as the paper: " + departures[p[3:]]["paper"]
        else:
            what = ""
        cells = []
        da = by.get("DA-TEST")
        for cls in ("PG", "WH"):
            cells.append(fmt(per_repeat(da, cls)[0]) if da else "n/a")
        for cls in ("PG", "WH"):
            cells.append(fmt(per_repeat(da, cls)[1], pct=True) if da else "n/a")
        dv = by.get("DV-TEST-1")
        rms, esel = per_repeat(dv) if dv else (None, None)
        cells += [fmt(rms), fmt(esel, pct=True)]
        print(f"| `{p}` | {what} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:3]))
