#!/usr/bin/python3
"""SIGINT and SIGTERM during `grasptune generate`, `train` and `reproduce`
leave no partial output, exit 130 / 143 with a message; a reproduce rerun
with the same options reuses every finished run and gives the results of an
uninterrupted run (timings aside).

usage: interrupt_test.py GRASPTUNE HAND.glb WORK_DIR
"""
import filecmp
import json
import os
import shutil
import signal
import subprocess
import sys
import time

from script_support import check, files_under, finish, fresh_dir

EXE, HAND, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
fresh_dir(WORK)


def temporaries(d):
    return [f for f in files_under(d) if ".tmp-" in f]


GEN = [EXE, "generate", "--hand", HAND, "--views=-80:40:80", "--actions", "10", "--frames", "40", "-q"]
# With its progress report (a line on stderr, not a terminal, at every tenth):
# the signal comes once the command says it has started generating (12,000
# frames; about 1.4 s on 2 idle cores), whatever the machine's speed.
GEN_BIG = [EXE, "generate", "--hand", HAND, "--views=-80:40:80", "--actions", "20", "--frames", "100"]


def first_progress(p, label):
    """Reads p's stderr up to its first progress line of `label` ("generate
    [...] 0.1% 12/12000 ..."); that line, or "" when p ends first."""
    for line in p.stderr:
        if line.startswith(label + " ") and "[" in line:
            return line.strip()
    return ""


def generate_interrupted_while(what, sig, wait, command=GEN):
    d = os.path.join(WORK, "generate-" + what)
    os.makedirs(d)
    out = os.path.join(d, "set.h5")
    p = subprocess.Popen(command + ["-o", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait(p, d)
    p.send_signal(sig)
    stdout, stderr = p.communicate(timeout=60)
    name = signal.Signals(sig).name
    check(p.returncode == 128 + sig, f"generate, {name} while {what}: exit status {p.returncode} (want {128 + sig})")
    check(("interrupted" if sig == signal.SIGINT else "terminated") in stderr and name in stderr,
          f"generate, {name} while {what}: a message on stderr ({stderr.strip()!r})")
    check(files_under(d) == [], f"generate, {name} while {what}: no file left ({files_under(d)})")


def while_generating(p, d):
    line = first_progress(p, "generate")
    check(line != "" and "100.0%" not in line, f"generate reports its progress ({line!r})")
    check(p.poll() is None and files_under(d) == [], "generate still generating (nothing written yet)")


def while_writing(p, d):
    deadline = time.time() + 120
    while time.time() < deadline and p.poll() is None and not temporaries(d):
        time.sleep(0.001)
    check(p.poll() is None and len(temporaries(d)) == 1, f"generate caught writing its temporary ({files_under(d)})")


generate_interrupted_while("generating", signal.SIGINT, while_generating, GEN_BIG)
generate_interrupted_while("writing", signal.SIGTERM, while_writing)


# The data set both train runs read, outside their folders.
TRAIN_DATA = os.path.join(WORK, "train-data.h5")
made = subprocess.run(GEN + ["-o", TRAIN_DATA], capture_output=True, text=True)
check(made.returncode == 0, f"train: its data set is generated ({made.stderr[-300:]})")


def train_interrupted(sig):
    """A signal while `train` runs its grid: no model file, no temporary."""
    d = os.path.join(WORK, "train-" + signal.Signals(sig).name)
    os.makedirs(d)
    data = TRAIN_DATA
    model = os.path.join(d, "model.gtm")
    # The full grid on 3 views without early stopping: tens of seconds of
    # training (2 s with early stopping), so the signal comes mid-run.
    # The signal comes after its first progress line: a grid job finished,
    # most still to come.
    p = subprocess.Popen([EXE, "train", data, "--views=-40:40:40", "--split", "4/3/3", "--mdn-patience", "0",
                          "--mlp-patience", "0", "-o", model],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = first_progress(p, "train")
    check(line != "" and "100.0%" not in line, f"train reports its progress ({line!r})")
    check(p.poll() is None, "train still training")
    p.send_signal(sig)
    _, stderr = p.communicate(timeout=60)
    name = signal.Signals(sig).name
    check(p.returncode == 128 + sig, f"train, {name}: exit status {p.returncode} (want {128 + sig})")
    check(name in stderr, f"train, {name}: a message on stderr ({stderr.strip()!r})")
    check(files_under(d) == [], f"train, {name}: no model file or temporary left ({files_under(d)})")


train_interrupted(signal.SIGINT)
train_interrupted(signal.SIGTERM)

REPRODUCE = ["reproduce", "--hand", HAND, "--datasets", "paper", "--actions", "6", "--frames", "24",
             "--views", "0,20,40", "--split", "2/1/3", "--components", "8", "--quick", "--repeats", "3", "--quiet",
             "--experiments", "DA-TEST,DV-TEST-1,DV-TEST-2"]


def reproduce(name, extra=()):
    """The command and its folder (its working directory, so that results.json
    names the same relative data set file in every folder)."""
    base = os.path.join(WORK, name)
    os.makedirs(base, exist_ok=True)
    return dict(args=[EXE] + REPRODUCE + ["--out", "out", "--cache", "cache"] + list(extra), cwd=base)


def without_timings(path):
    j = json.load(open(path))
    j.pop("seconds")
    for e in j["experiments"]:
        for r in e["runs"]:
            r.pop("seconds")
    return j


# The reference: one uninterrupted run.
fresh = subprocess.run(**reproduce("fresh"), capture_output=True, text=True)
check(fresh.returncode == 0, f"fresh reproduce exits 0 ({fresh.stderr[-500:]})")
check("reused 0 runs" in fresh.stdout, "a fresh reproduce reuses nothing")
# One run (and one predictions CSV) per experiment, method, preset and repeat.
RUNS = len([f for f in files_under(os.path.join(WORK, "fresh", "out")) if f.endswith(".csv")])
check(RUNS >= 90, f"the fresh run wrote a predictions CSV per run ({RUNS})")

# Interrupted after its first finished repeat.
p = subprocess.Popen(**reproduce("resumed"), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
for line in p.stdout:
    if " done in " in line:
        p.send_signal(signal.SIGINT)
        break
rest, stderr = p.communicate(timeout=120)
resumed = os.path.join(WORK, "resumed")
check(p.returncode == 130, f"reproduce, SIGINT after the first repeat: exit status {p.returncode} (want 130)")
check("interrupted (SIGINT)" in stderr, "reproduce, SIGINT: a message on stderr")
check(temporaries(resumed) == [], f"reproduce, SIGINT: no temporary left ({temporaries(resumed)})")
check(not os.path.exists(os.path.join(resumed, "out", "results.json")), "reproduce, SIGINT: no results.json")
finished = [f for f in files_under(os.path.join(resumed, "cache")) if f.endswith(".run")]
check(0 < len(finished) < RUNS, f"reproduce, SIGINT: some but not all of the {RUNS} runs finished ({len(finished)})")

# The rerun recomputes only what was not finished; a third reuses everything.
again = subprocess.run(**reproduce("resumed"), capture_output=True, text=True)
check(again.returncode == 0, f"resumed reproduce exits 0 ({again.stderr[-500:]})")
check(f"reused {len(finished)} runs" in again.stdout, f"the rerun reuses the {len(finished)} finished runs")
third = subprocess.run(**reproduce("resumed"), capture_output=True, text=True)
check(third.returncode == 0 and f"reused {RUNS} runs" in third.stdout and "computed 0" in third.stdout,
      f"a third run reuses all {RUNS} runs and computes none")

ref = os.path.join(WORK, "fresh", "out")
got = os.path.join(resumed, "out")
check(without_timings(os.path.join(got, "results.json")) == without_timings(os.path.join(ref, "results.json")),
      "results.json of the resumed run equals the fresh run's, timings aside")
csvs = [f for f in files_under(ref) if f.endswith(".csv")]
check(len(csvs) == RUNS and files_under(got) == files_under(ref), "the same files as the fresh run")
_, mismatch, errors = filecmp.cmpfiles(ref, got, csvs + [f for f in files_under(ref) if f.endswith(".png")],
                                       shallow=False)
check(mismatch == [] and errors == [], f"every CSV and picture byte for byte the fresh run's ({mismatch + errors})")

# --fresh recomputes every run.
forced = subprocess.run(**reproduce("resumed", ["--fresh"]), capture_output=True, text=True)
check(forced.returncode == 0 and "reused 0 runs" in forced.stdout and f"computed {RUNS}" in forced.stdout,
      "--fresh recomputes every run")

finish("check(s) failed")
shutil.rmtree(WORK, ignore_errors=True)
