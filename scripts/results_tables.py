#!/usr/bin/python3
"""The results tables of README.md and docs/results-<data set>.md, from the
results.json that `grasptune reproduce --out OUT` wrote.

  scripts/results_tables.py OUT            print both blocks
  scripts/results_tables.py OUT --update   rewrite them in README.md and docs/results-<data set>.md
  scripts/results_tables.py OUT --update --root DIR   ... in DIR/README.md and DIR/docs/

A block sits between the lines `<!-- results_tables: NAME -->` and
`<!-- results_tables: end -->`; --update replaces what is between them and
leaves the rest of each file alone. NAME is `headline` (README.md: one row
per data set and experiment, means over its test sets) or `tables-<data
set>` (docs/results-<data set>.md: every method per test set, RMS, E_SEL,
the mean absolute error in degrees, the per-action class accuracy where
an experiment has several classes, and E_NORM).
"""
import json
import pathlib
import statistics
import sys

BASELINES = ["global-mdn", "ridge", "knn", "mean-pose"]
PAPER_TABLES = {"DA-TEST": "Table 3", "DV-TEST-1": "Table 5", "DV-TEST-2": "Table 6"}


def label(entry):
    return entry["method"] if entry["preset"] == "best" else f"{entry['method']} ({entry['preset']})"


def row_label(summary, row):
    if row["view"] is None:  # every view of its class (ANY-VIEW)
        return f"{row['class']} any view"
    many_classes = len({r["class"] for r in summary}) > 1
    return f"{row['class']} {row['view']:g}" if many_classes else f"{row['view']:g}"


def groups(results):
    """(data set, experiment) in the order results.json lists them, with their entries."""
    out = {}
    for e in results["experiments"]:
        out.setdefault((e["dataset"], e["name"]), []).append(e)
    return out


def find(entries, method, preset="best"):
    for e in entries:
        if e["method"] == method and e["preset"] == preset and e["summary"]:
            return e
    return None


def mean_of(entry, key):
    values = [r[key] for r in entry["summary"] if r.get(key) is not None]
    return statistics.fmean(values) if values else None


def paper_mean(entry, key):
    values = [r["paper"][key] for r in entry["summary"] if r.get("paper") and r["paper"].get(key) is not None]
    return statistics.fmean(values) if len(values) == len(entry["summary"]) else None


def fmt(value, pattern, missing="-"):
    return missing if value is None else pattern.format(value)


def headline(results):
    head = ["data set", "experiment", "RMS action-tuned", *(f"RMS {b}" for b in BASELINES), "RMS paper",
            "MAE action-tuned (deg)", "MAE ridge (deg)", "E_SEL action-tuned", "E_SEL sequence", "E_SEL paper"]
    lines = ["| " + " | ".join(head) + " |", "|---|---|" + "---:|" * (len(head) - 2)]
    for (dataset, name), entries in groups(results).items():
        ours = find(entries, "action-tuned")
        if ours is None:
            continue
        cells = [f"`{dataset}`", f"{name} ({PAPER_TABLES[name]})" if name in PAPER_TABLES else name,
                 f"{mean_of(ours, 'rms_mean'):.3f}"]
        for b in BASELINES:
            e = find(entries, b)
            cells.append(fmt(e and mean_of(e, "rms_mean"), "{:.3f}"))
        cells.append(fmt(paper_mean(ours, "rms"), "{:.2f}"))
        cells.append(fmt(mean_of(ours, "mae_deg_mean"), "{:.2f}"))
        ridge = find(entries, "ridge")
        cells.append(fmt(ridge and mean_of(ridge, "mae_deg_mean"), "{:.2f}"))
        cells.append(fmt(mean_of(ours, "esel_pct_mean"), "{:.1f}%"))
        seq = find(entries, "sequence")
        cells.append(fmt(seq and mean_of(seq, "esel_pct_mean"), "{:.1f}%"))
        cells.append(fmt(paper_mean(ours, "esel_pct"), "{:.1f}%"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def table(entries, metric):
    first = entries[0]["summary"]
    head = ["method"] + [row_label(first, r) for r in first]
    lines = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    for e in entries:
        s = e["summary"]
        if len(s) != len(first):
            continue
        if metric == "rms":
            cells = [f"{r['rms_mean']:.3f} ± {r['rms_sd']:.3f}" for r in s]
        elif metric == "esel":
            if all(r.get("esel_pct_mean") is None for r in s):
                continue
            cells = ["-" if r.get("esel_pct_mean") is None else f"{r['esel_pct_mean']:.1f}% ± {r['esel_pct_sd']:.1f}"
                     for r in s]
        elif metric == "action":
            if all(r.get("action_class_pct_mean") is None for r in s):
                continue
            cells = ["-" if r.get("action_class_pct_mean") is None
                     else f"{r['action_class_pct_mean']:.1f}% ± {r['action_class_pct_sd']:.1f}" for r in s]
        elif metric == "mae":
            cells = [f"{r['mae_deg_mean']:.2f} ± {r['mae_deg_sd']:.2f}" for r in s]
        else:
            cells = [f"{r['enorm_mean']:.1f} ± {r['enorm_sd']:.1f}" for r in s]
        lines.append("| " + " | ".join([label(e)] + cells) + " |")
    paper = []
    for r in first:
        p = r.get("paper")
        if not p:
            paper.append("-")
        elif metric == "rms":
            paper.append(f"{p['rms']:g}")
        elif metric == "esel":
            paper.append("-" if p.get("esel_pct") is None else f"{p['esel_pct']:g}%")
        elif metric in ("action", "mae"):
            paper.append("-")
        else:
            paper.append(f"{p['enorm_mean']:g} (no unit)")
    if any(c != "-" for c in paper):
        lines.append("| " + " | ".join(["paper"] + paper) + " |")
    return "\n".join(lines) + "\n"


def tables(results, only):
    out = []
    n = results["repeats"]
    for (dataset, name), entries in groups(results).items():
        if dataset != only:
            continue
        entries = [e for e in entries if e["summary"]]
        if not entries:
            continue
        paper = f" (paper {PAPER_TABLES[name]})" if name in PAPER_TABLES else ""
        out.append(f"### {name} on `{dataset}`{paper}\n")
        out.append(f"RMS, mean ± sd over {n} repeats:\n\n" + table(entries, "rms"))
        esel = table(entries, "esel")
        if esel.count("\n") > 2:
            out.append(f"E_SEL, mean ± sd over {n} repeats:\n\n" + esel)
        out.append(f"Mean absolute angle error in degrees, mean ± sd over {n} repeats:\n\n" + table(entries, "mae"))
        action = table(entries, "action")
        if action.count("\n") > 2 and len({r["class"] for r in entries[0]["summary"]}) > 1:
            out.append(f"Per-action class accuracy, mean ± sd over {n} repeats:\n\n" + action)
        out.append(f"E_NORM in degrees, mean ± sd over {n} repeats:\n\n" + table(entries, "enorm"))
    return "\n".join(out)


def replace_block(text, name, body, path):
    begin, end = f"<!-- results_tables: {name} -->", "<!-- results_tables: end -->"
    start = text.find(begin)
    stop = text.find(end, start + 1)
    if start < 0 or stop < 0:
        raise SystemExit(f"results_tables: {path} has no block '{begin}' ... '{end}'")
    return text[: start + len(begin)] + "\n" + body + text[stop:]


def main():
    args = sys.argv[1:]
    root = pathlib.Path(__file__).resolve().parent.parent
    if "--root" in args:
        at = args.index("--root")
        if at + 1 >= len(args):
            raise SystemExit("results_tables: --root needs a folder")
        root = pathlib.Path(args[at + 1])
        del args[at:at + 2]
    update = "--update" in args
    args = [a for a in args if a != "--update"]
    if len(args) != 1:
        raise SystemExit(__doc__)
    path = pathlib.Path(args[0]) / "results.json"
    try:
        results = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise SystemExit(f"results_tables: cannot read {path}: {e}")
    blocks = {"headline": headline(results)}
    files = {"headline": "README.md"}
    for d in results["datasets"]:
        blocks[f"tables-{d['name']}"] = tables(results, d["name"])
        files[f"tables-{d['name']}"] = f"docs/results-{d['name']}.md"
    if not update:
        for name, body in blocks.items():
            print(f"<!-- results_tables: {name} -->\n{body}<!-- results_tables: end -->\n")
        return
    # Both files checked before either is written.
    new = {}
    for name, file in files.items():
        target = root / file
        try:
            new[target] = (name, replace_block(target.read_text(encoding="utf-8"), name, blocks[name], target))
        except OSError as e:
            raise SystemExit(f"results_tables: cannot read {target}: {e}")
    for target, (name, text) in new.items():
        tmp = target.with_name(target.name + ".tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(target)
        print(f"results_tables: updated the {name} block of {target}")


if __name__ == "__main__":
    main()
