#!/usr/bin/python3
"""Checks a `grasptune reproduce` output folder against its results.json:
the schema (issue 7), one entry per (experiment, data set, method, preset)
with every method, and for every run of every entry the rows recomputed from
its predictions CSV; the summaries recomputed from the runs; that test frames
come only from the run's test actions and that every method of a repeat
predicts the same frames, each once.

Usage: /usr/bin/python3 tests/experiments/check_results.py OUT_DIR [--allow-subset]
  --allow-subset  do not require every method (a run with --methods)
"""
import csv
import json
import math
import os
import sys

METHODS = ["action-tuned", "soft", "sequence", "fallback", "blend", "peak", "oracle", "global-mdn", "ridge", "knn",
           "mean-pose"]
SELECTING = {"action-tuned", "soft", "sequence", "fallback", "blend", "peak", "oracle"}
ANGLES = 16
TOL = 1e-4


class Checker:
    def __init__(self):
        self.bad = 0

    def fail(self, msg):
        print("check_results:", msg)
        self.bad += 1

    def close(self, where, key, want, got):
        if want is None or got is None:
            if want is not None or got is not None:
                self.fail(f"{where}: {key} json {want} recomputed {got}")
            return
        if not math.isfinite(got) or abs(got - want) > TOL * max(1.0, abs(want)):
            self.fail(f"{where}: {key} json {want} recomputed {got}")


def read_csv(path, ck, where):
    frames = []
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        want = ["action", "frame", "class", "view", "selected_class", "selected_view"]
        if header[:6] != want or len(header) != 6 + 2 * ANGLES:
            ck.fail(f"{where}: bad CSV header {header[:8]}...")
            return frames
        if not all(h.startswith("true_") for h in header[6:6 + ANGLES]) or not all(
                h.startswith("est_") for h in header[6 + ANGLES:]):
            ck.fail(f"{where}: bad angle columns")
        for r in reader:
            if not r:
                continue
            if len(r) != len(header):
                ck.fail(f"{where}: a line with {len(r)} fields")
                continue
            frames.append({
                "action": int(r[0]), "frame": int(r[1]), "class": r[2], "view": float(r[3]),
                "selected_class": r[4], "selected_view": None if r[5] == "" else float(r[5]),
                "true": [float(v) for v in r[6:6 + ANGLES]],
                "est": [float(v) for v in r[6 + ANGLES:]],
            })
    return frames


def metrics(frames, esel):
    n = len(frames)
    mean = [sum(f["true"][j] for f in frames) / n for j in range(ANGLES)]
    err = [math.sqrt(sum((a - b) ** 2 for a, b in zip(f["true"], f["est"]))) for f in frames]
    spread = sum(sum((f["true"][j] - mean[j]) ** 2 for j in range(ANGLES)) for f in frames)
    m = sum(err) / n
    wrong = sum(1 for f in frames
                if f["selected_class"] != f["class"] or f["selected_view"] is None
                or abs(f["selected_view"] - f["view"]) > 1e-6)
    action_class = None
    if all(f["selected_class"] != "" for f in frames):
        votes = {}
        for f in frames:
            v = votes.setdefault(f["action"], {})
            v[f["selected_class"]] = v.get(f["selected_class"], 0) + 1
        truth = frames[0]["class"]
        right = 0
        for v in votes.values():
            own = v.get(truth, 0)
            right += own > 0 and all(c == truth or k < own for c, k in v.items())
        action_class = 100.0 * right / len(votes)
    return {
        "frames": n,
        "action_class_pct": action_class,
        "rms": sum(e * e for e in err) / spread if spread > 0 else None,
        "enorm_mean": m,
        "enorm_std": math.sqrt(max(0.0, sum(e * e for e in err) / n - m * m)),
        "mae_deg": sum(abs(a - b) for f in frames for a, b in zip(f["true"], f["est"])) / (n * ANGLES),
        "esel_pct": 100.0 * wrong / n if esel else None,
    }


def mean_sd(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return m, sd


def check_schema(results, ck):
    for key in ("version", "seed", "seconds", "repeats", "datasets", "experiments"):
        if key not in results:
            ck.fail(f"results.json lacks '{key}'")
    names = set()
    for d in results.get("datasets", []):
        for key in ("name", "file", "options"):
            if key not in d:
                ck.fail(f"data set entry lacks '{key}'")
        names.add(d.get("name"))
    for e in results.get("experiments", []):
        for key in ("name", "dataset", "method", "preset", "runs", "summary"):
            if key not in e:
                ck.fail(f"experiment entry lacks '{key}'")
        if e.get("dataset") not in names:
            ck.fail(f"{e.get('name')}: data set '{e.get('dataset')}' not listed in 'datasets'")
        if e.get("method") not in METHODS:
            ck.fail(f"{e.get('name')}: unknown method '{e.get('method')}'")
    return names


PERTURBATIONS = ["shift-x-3", "shift-x-6", "shift-y-3", "shift-y-6", "scale-0.9", "scale-0.95", "scale-1.1",
                 "gain-0.8", "gain-1.2", "gamma-0.7", "gamma-1.5", "background-30", "noise-8", "blur-3x3"]
ROBUST_SETS = {("DA-TEST", "paper"), ("DV-TEST-1", "paper")}


def rj_repeats(entry):
    return sorted(entry.get("repeats", []))


def check_robust(results, entries, ck):
    """ROBUST (issue 28): where a run has perturbed rows, repeat 0 (and only
    repeat 0) of every entry of DA-TEST and DV-TEST-1 on `paper` has them, for
    every perturbation, on the run's own test sets; results.json's "robust"
    section is recomputed from them (means over those runs, ratio and change
    to the same runs' unperturbed means)."""
    robust = {(r["experiment"], r["dataset"], r["method"], r["preset"]): r for r in results.get("robust", [])}
    with_perturbed = [k for k, e in entries.items() if any("perturbed" in r for r in e["runs"])]
    if not with_perturbed:
        if robust:
            ck.fail("a 'robust' section but no run has perturbed rows")
        return
    for key, e in sorted(entries.items()):
        where0 = "ROBUST " + " ".join(key)
        applies = (key[0], key[1]) in ROBUST_SETS
        if not applies:
            if any("perturbed" in r for r in e["runs"]) or key in robust:
                ck.fail(f"{where0}: perturbed rows outside DA-TEST and DV-TEST-1 of paper")
            continue
        if key not in robust:
            ck.fail(f"{where0}: no 'robust' entry")
            continue
        per = {}  # (perturbation, class, view) -> rows over runs
        perturbed_runs = [r for r in e["runs"] if "perturbed" in r]
        if sorted(r["repeat"] for r in perturbed_runs) != [0] or rj_repeats(robust[key]) != [0]:
            ck.fail(f"{where0}: perturbed repeats {[r['repeat'] for r in perturbed_runs]}, expected [0]")
        for run in perturbed_runs:
            got = [p.get("perturbation") for p in run.get("perturbed", [])]
            if got != PERTURBATIONS:
                ck.fail(f"{where0} repeat {run['repeat']}: perturbations {got}")
                continue
            base = {(r["class"], float(r["view"])): r for r in run["rows"]}
            for p in run["perturbed"]:
                if {(r["class"], float(r["view"])) for r in p["rows"]} != set(base):
                    ck.fail(f"{where0} repeat {run['repeat']} {p['perturbation']}: other test sets than the run's")
                for r in p["rows"]:
                    g = (r["class"], float(r["view"]))
                    if g in base and r["frames"] != base[g]["frames"]:
                        ck.fail(f"{where0} {p['perturbation']} {g}: {r['frames']} frames, unperturbed {base[g]['frames']}")
                    if (r["esel_pct"] is None) != (base.get(g, {}).get("esel_pct") is None):
                        ck.fail(f"{where0} {p['perturbation']} {g}: E_SEL present in one of perturbed and unperturbed")
                    per.setdefault((p["perturbation"], g), []).append(r)
        unperturbed = {}
        for r in perturbed_runs:
            for row in r["rows"]:
                unperturbed.setdefault((row["class"], float(row["view"])), []).append(row)
        rj = robust[key]
        if [p["perturbation"] for p in rj["perturbations"]] != PERTURBATIONS:
            ck.fail(f"{where0}: robust section perturbations {[p['perturbation'] for p in rj['perturbations']]}")
            continue
        for p in rj["perturbations"]:
            for row in p["rows"]:
                g = (row["class"], float(row["view"]))
                rows, base = per.get((p["perturbation"], g), []), unperturbed.get(g, [])
                if len(rows) != len(perturbed_runs) or len(base) != len(perturbed_runs):
                    ck.fail(f"{where0} {p['perturbation']} {g}: mean over {len(rows)} of {len(perturbed_runs)} runs")
                    continue
                m = mean_sd([r["rms"] for r in rows])[0]
                b = mean_sd([r["rms"] for r in base])[0]
                where = f"{where0} {p['perturbation']} {g}"
                ck.close(where, "rms_mean", row["rms_mean"], m)
                ck.close(where, "rms_ratio", row["rms_ratio"], m / b if b > 0 else None)
                if rows[0]["esel_pct"] is None:
                    if row["esel_pct_mean"] is not None:
                        ck.fail(f"{where}: E_SEL where the runs have none")
                else:
                    em = mean_sd([r["esel_pct"] for r in rows])[0]
                    eb = mean_sd([r["esel_pct"] for r in base])[0]
                    ck.close(where, "esel_pct_mean", row["esel_pct_mean"], em)
                    ck.close(where, "esel_pct_change", row["esel_pct_change"], em - eb)


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    allow_subset = "--allow-subset" in argv
    out = args[0] if args else "out"
    ck = Checker()
    results = json.load(open(os.path.join(out, "results.json")))
    datasets = check_schema(results, ck)
    if ck.bad:
        print(f"check_results: {ck.bad} problems")
        return 1
    repeats = results["repeats"]

    # One entry per (experiment, data set, method, preset), and every method there.
    entries = {}
    for e in results["experiments"]:
        key = (e["name"], e["dataset"], e["method"], e["preset"])
        if key in entries:
            ck.fail(f"two entries for {key}")
        entries[key] = e
    pairs = sorted({(k[0], k[1]) for k in entries})
    if not allow_subset:
        for name, ds in pairs:
            for m in METHODS:
                if (name, ds, m, "best") not in entries:
                    ck.fail(f"{name} on {ds}: no entry for {m} (best)")
            if (name, ds, "action-tuned", "paper") not in entries:
                ck.fail(f"{name} on {ds}: no entry for action-tuned (paper)")
        for ds in datasets:
            if not any(p[1] == ds for p in pairs):
                ck.fail(f"data set {ds} has no experiment")

    frames_of = {}  # (experiment, data set, repeat) -> frame keys of the first method
    for key, e in sorted(entries.items()):
        where0 = " ".join(key)
        if len(e["runs"]) != repeats:
            ck.fail(f"{where0}: {len(e['runs'])} runs, expected {repeats}")
        if sorted(r["repeat"] for r in e["runs"]) != list(range(len(e["runs"]))):
            ck.fail(f"{where0}: repeats are not 0..{len(e['runs']) - 1}")
        module_views = e.get("module_views", [])
        per_row = {}
        for run in e["runs"]:
            where = f"{where0} repeat {run['repeat']}"
            for part in ("train", "validation", "test"):
                if part not in run["split"]:
                    ck.fail(f"{where}: split lacks '{part}'")
            frames = read_csv(os.path.join(out, run["predictions"]), ck, where)
            if not frames:
                ck.fail(f"{where}: no predictions")
                continue
            keys = [(f["class"], f["view"], f["action"], f["frame"]) for f in frames]
            if len(set(keys)) != len(keys):
                ck.fail(f"{where}: a test frame predicted more than once")
            for f in frames:
                test = run["split"]["test"].get(f["class"], [])
                if f["action"] not in test:
                    ck.fail(f"{where}: frame of action {f['class']} {f['action']} is not a test action")
                    break
                if (f["selected_class"] == "") != (e["method"] not in SELECTING):
                    ck.fail(f"{where}: selected_class empty where the method selects, or the reverse")
                    break
            fk = (key[0], key[1], run["repeat"])
            if fk not in frames_of:
                frames_of[fk] = (where0, sorted(keys))
            elif frames_of[fk][1] != sorted(keys):
                ck.fail(f"{where}: test frames differ from those of {frames_of[fk][0]}")
            # A row with view null holds every view of its class (ANY-VIEW:
            # each test action seen from its own random azimuth).
            pooled = any(row["view"] is None for row in run["rows"])
            if pooled and e.get("test_views"):
                ck.fail(f"{where}: rows over all views, yet test views {e.get('test_views')}")
            groups = {}
            for f in frames:
                groups.setdefault((f["class"], None if pooled else f["view"]), []).append(f)
            if len(groups) != len(run["rows"]):
                ck.fail(f"{where}: {len(groups)} groups in CSV, {len(run['rows'])} rows in JSON")
            for row in run["rows"]:
                g = (row["class"], None if row["view"] is None else float(row["view"]))
                if g not in groups:
                    ck.fail(f"{where}: row {g} has no frames in the CSV")
                    continue
                own = g[1] is not None and any(abs(v - g[1]) < 1e-6 for v in module_views)
                if pooled and any(abs(f["view"] - v) < 1e-6 for f in groups[g] for v in module_views):
                    ck.fail(f"{where} {g}: a frame at a module's view in a test of views no module has")
                esel = e["method"] in SELECTING and own
                if (row["esel_pct"] is None) == esel:
                    ck.fail(f"{where} {g}: esel_pct {row['esel_pct']} where E_SEL "
                            f"{'applies' if esel else 'does not apply'}")
                if e["method"] == "oracle" and row["esel_pct"] not in (None, 0, 0.0):
                    ck.fail(f"{where} {g}: oracle E_SEL {row['esel_pct']}")
                got = metrics(groups[g], esel)
                for k in ("frames", "rms", "enorm_mean", "enorm_std", "mae_deg", "esel_pct", "action_class_pct"):
                    ck.close(f"{where} {g[0]} {'any' if g[1] is None else f'{g[1]:g}'}", k, row[k], got[k])
                per_row.setdefault(g, []).append(row)
        # The summary: mean and sample sd over the runs.
        if len(e["summary"]) != len(per_row):
            ck.fail(f"{where0}: {len(e['summary'])} summary rows, {len(per_row)} rows in the runs")
        for s in e["summary"]:
            g = (s["class"], None if s["view"] is None else float(s["view"]))
            rows = per_row.get(g, [])
            if len(rows) != len(e["runs"]):
                ck.fail(f"{where0} {g}: summary over {len(rows)} runs")
                continue
            for k, src in (("rms", "rms"), ("enorm", "enorm_mean"), ("mae_deg", "mae_deg")):
                m, sd = mean_sd([r[src] for r in rows])
                ck.close(f"{where0} summary {g}", k + "_mean", s[k + "_mean"], m)
                ck.close(f"{where0} summary {g}", k + "_sd", s[k + "_sd"], sd)
            ac = [r["action_class_pct"] for r in rows]
            if any(v is None for v in ac):
                if s["action_class_pct_mean"] is not None:
                    ck.fail(f"{where0} summary {g}: per-action class accuracy where a run has none")
            else:
                m, sd = mean_sd(ac)
                ck.close(f"{where0} summary {g}", "action_class_pct_mean", s["action_class_pct_mean"], m)
                ck.close(f"{where0} summary {g}", "action_class_pct_sd", s["action_class_pct_sd"], sd)
            es = [r["esel_pct"] for r in rows]
            if any(v is None for v in es):
                if s["esel_pct_mean"] is not None or s["esel_pct_sd"] is not None:
                    ck.fail(f"{where0} summary {g}: E_SEL given where a run has none")
            else:
                m, sd = mean_sd(es)
                ck.close(f"{where0} summary {g}", "esel_pct_mean", s["esel_pct_mean"], m)
                ck.close(f"{where0} summary {g}", "esel_pct_sd", s["esel_pct_sd"], sd)
            if "paper" not in s:
                ck.fail(f"{where0} summary {g}: no 'paper' key")
    check_robust(results, entries, ck)
    print(f"check_results: {len(entries)} entries, {sum(len(e['runs']) for e in entries.values())} runs:",
          "OK" if ck.bad == 0 else f"{ck.bad} problems")
    return 1 if ck.bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
