# gt.reproduce: the experiments as a library call, writing the files that
# `grasptune reproduce` writes for the same options and returning results.json
# as a dict; a progress callback that raises cancels the run, and a rerun
# reuses what was finished.
import json
import os

import pytest

import grasptune as gt

OPTIONS = dict(datasets=["paper"], methods=["mean-pose", "ridge"], experiments=["DA-TEST"], actions=6, frames=3,
               views=[0], split=(2, 1, 3), components=4, quick=True, repeats=2)
CLI_OPTIONS = ["--datasets", "paper", "--methods", "mean-pose,ridge", "--experiments", "DA-TEST", "--actions", "6",
               "--frames", "3", "--views", "0", "--split", "2/1/3", "--components", "4", "--quick", "--repeats", "2"]


def untimed(results):
    results = json.loads(json.dumps(results))
    results.pop("seconds")
    for d in results["datasets"]:
        d.pop("file")  # the cache's names hash the code that made them
    for e in results["experiments"]:
        for r in e["runs"]:
            r.pop("seconds")
    return results


def csv_files(out):
    found = {}
    for root, _, names in os.walk(out):
        for n in names:
            if n.endswith(".csv"):
                p = os.path.join(root, n)
                found[os.path.relpath(p, out)] = open(p, "rb").read()
    return found


def test_reproduce_writes_what_the_command_writes(tmp_path, cli):
    events = []
    got = gt.reproduce(tmp_path / "py", cache=tmp_path / "cache-py", hand=os.environ["GRASPTUNE_HAND"],
                       progress=lambda kind, text, done, total: events.append((kind, done, total)), **OPTIONS)
    assert got == json.loads((tmp_path / "py" / "results.json").read_text())
    assert [e for e in events if e[0] == "repeat_done"] == [("repeat_done", 1, 2), ("repeat_done", 2, 2)]
    assert any(e[0] == "generating" for e in events)
    cli("reproduce", "--out", tmp_path / "cli", "--cache", tmp_path / "cache-cli", "--hand",
        os.environ["GRASPTUNE_HAND"], "-q", *CLI_OPTIONS)
    want = json.loads((tmp_path / "cli" / "results.json").read_text())
    assert untimed(got) == untimed(want)
    assert csv_files(tmp_path / "py") == csv_files(tmp_path / "cli") and len(csv_files(tmp_path / "py")) == 4
    assert (tmp_path / "py" / "report.md").exists()


def test_reproduce_cancelled_by_its_callback_resumes(tmp_path):
    class Stop(Exception):
        pass

    def stop_after_first_repeat(kind, text, done, total):
        if kind == "repeat_done":
            raise Stop(text)

    with pytest.raises(Stop):
        gt.reproduce(tmp_path / "out", cache=tmp_path / "cache", progress=stop_after_first_repeat, **OPTIONS)
    assert not (tmp_path / "out" / "results.json").exists()
    lines = []
    got = gt.reproduce(tmp_path / "out", cache=tmp_path / "cache",
                       progress=lambda kind, text, done, total: lines.append(text), **OPTIONS)
    assert any("all 2 runs reused from the cache" in t for t in lines), lines
    assert len(got["experiments"]) == 2 and all(len(e["runs"]) == 2 for e in got["experiments"])


def test_reproduce_bad_options_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="svm"):
        gt.reproduce(tmp_path / "out", cache=tmp_path / "cache", **dict(OPTIONS, methods=["svm"]))
    with pytest.raises(ValueError, match="nope"):
        gt.reproduce(tmp_path / "out", cache=tmp_path / "cache", **dict(OPTIONS, datasets=["nope"]))
    assert not (tmp_path / "out").exists() and not (tmp_path / "cache").exists()
