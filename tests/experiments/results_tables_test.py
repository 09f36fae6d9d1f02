#!/usr/bin/python3
"""scripts/results_tables.py on a reproduce output: the headline has one row
per (data set, experiment) with action-tuned, its cells are the means of
results.json's summaries, the full tables hold every method's cells as
results.json has them, and --update replaces only the marked blocks.
Usage: results_tables_test.py SCRIPT OUT"""
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile

script, out = sys.argv[1], pathlib.Path(sys.argv[2])
results = json.loads((out / "results.json").read_text())


def run(*args):
    done = subprocess.run([sys.executable, script, str(out), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


printed = run()
headline = printed.split("<!-- results_tables: headline -->\n", 1)[1].split("<!-- results_tables: end -->", 1)[0]
tables = ""
for d in results["datasets"]:
    begin = f"<!-- results_tables: tables-{d['name']} -->\n"
    tables += printed.split(begin, 1)[1].split("<!-- results_tables: end -->", 1)[0]

pairs = []
for e in results["experiments"]:
    if e["method"] == "action-tuned" and e["preset"] == "best" and e["summary"]:
        pairs.append((e["dataset"], e["name"], e))
rows = [line for line in headline.splitlines()[2:] if line.startswith("| ")]
assert len(rows) == len(pairs) > 0, (rows, [p[:2] for p in pairs])
for row, (dataset, name, e) in zip(rows, pairs):
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[0] == f"`{dataset}`" and cells[1].startswith(name), (cells, dataset, name)
    want = statistics.fmean(r["rms_mean"] for r in e["summary"])
    assert cells[2] == f"{want:.3f}", (cells[2], want)
    mae = statistics.fmean(r["mae_deg_mean"] for r in e["summary"])
    assert f"{mae:.2f}" in cells, (cells, mae)

for e in results["experiments"]:
    if not e["summary"]:
        continue
    assert f"### {e['name']} on `{e['dataset']}`" in tables, (e["name"], e["dataset"])
    label = e["method"] if e["preset"] == "best" else f"{e['method']} ({e['preset']})"
    s = e["summary"]
    cell = f"| {label} | " + " | ".join(f"{r['rms_mean']:.3f} ± {r['rms_sd']:.3f}" for r in s) + " |"
    assert cell in tables, cell

with tempfile.TemporaryDirectory() as tmp:
    root = pathlib.Path(tmp)
    (root / "docs").mkdir()
    block = "<!-- results_tables: {} -->\nold\n<!-- results_tables: end -->\n"
    (root / "README.md").write_text("before\n" + block.format("headline") + "after\n")
    for d in results["datasets"]:
        (root / "docs" / f"results-{d['name']}.md").write_text("top\n" + block.format(f"tables-{d['name']}") +
                                                              "bottom\n")
    run("--update", "--root", str(root))
    readme = (root / "README.md").read_text()
    assert readme.startswith("before\n<!-- results_tables: headline -->\n") and readme.endswith("end -->\nafter\n")
    assert "old" not in readme and headline.strip() in readme
    for d in results["datasets"]:
        res = (root / "docs" / f"results-{d['name']}.md").read_text()
        assert res.startswith("top\n") and res.endswith("bottom\n") and "old" not in res and "### " in res
    # A file without the markers is refused and no file is written.
    (root / "docs" / f"results-{results['datasets'][-1]['name']}.md").write_text("no markers\n")
    before = (root / "README.md").read_text()
    done = subprocess.run([sys.executable, script, str(out), "--update", "--root", str(root)],
                          capture_output=True, text=True)
    assert done.returncode != 0 and "has no block" in done.stderr, done.stderr
    assert (root / "README.md").read_text() == before
print(f"results_tables: {len(rows)} headline rows, tables of {len(results['experiments'])} entries checked")
