#!/usr/bin/python3
"""A user-defined grasp class in a JSON file generates, trains and estimates
through the command line (examples/grasp_tripod.json: TP); a bad table is an
exit status 1 naming the file, the class and the field, and writes nothing.

usage: grasp_table_test.py GRASPTUNE HAND.glb SOURCE_DIR WORK_DIR
"""
import csv
import json
import os
import sys

import script_support
from script_support import check, finish, fresh_dir, write_gray_png as write_png

EXE, HAND, SRC, WORK = sys.argv[1:5]
TABLE = os.path.join(SRC, "examples", "grasp_tripod.json")
fresh_dir(WORK)


def run(*args):
    return script_support.run(EXE, *args, timeout=240)


def path(name):
    return os.path.join(WORK, name)


def write_gray_png(file, width, height):
    """A plain 8-bit gray PNG (a gradient): any image goes into estimate."""
    write_png(file, [bytes((x * 7 + y * 3) % 256 for x in range(width)) for y in range(height)], width)


data, model = path("tp.h5"), path("tp.gtm")
rc, out, err = run("generate", "--grasp-table", TABLE, "--dataset", "varied", "--classes", "PG,TP", "--views=0",
                   "--actions", "3", "--frames", "8", "--size", "24x33", "--supersample", "1", "--hand", HAND,
                   "-q", "-o", data)
check(rc == 0 and os.path.exists(data), f"generate --grasp-table --classes PG,TP: exit {rc} {err.strip()}")
rc, out, err = run("generate", "--help")
check("--grasp-table" in out, "generate --help names --grasp-table")

# Raw frames (no image normalisation), so that any PNG goes into estimate.
rc, out, err = run("train", data, "--classes", "PG,TP", "--views=0", "--split", "1/1/1", "--components", "5",
                   "--quick", "--preset", "no-frame-normalisation", "-q", "-o", model)
check(rc == 0 and os.path.exists(model), f"train --classes PG,TP without the table: exit {rc} {err.strip()}")

info = path("info.json")
rc, out, err = run("info", model, "--json", info)
labels = [m["label"] for m in json.load(open(info))["modules"]] if rc == 0 else []
check(labels == ["PG@0", "TP@0"], f"info: the model's modules are PG@0 and TP@0 ({labels})")

png, csv_png, csv_data = path("frame.png"), path("png.csv"), path("data.csv")
write_gray_png(png, 24, 33)
rc, out, err = run("estimate", model, png, "--csv", csv_png)
check(rc == 0, f"estimate on a PNG: exit {rc} {err.strip()}")
rows = list(csv.DictReader(open(csv_png))) if rc == 0 else []
check(len(rows) == 1 and rows[0]["selected_class"] in ("PG", "TP"), f"estimate on a PNG: one row, PG or TP ({rows})")
rc, out, err = run("estimate", model, data, "--csv", csv_data)
rows = list(csv.DictReader(open(csv_data))) if rc == 0 else []
classes = {r["selected_class"] for r in rows}
check(rc == 0 and len(rows) == 48 and classes <= {"PG", "TP"} and "TP" in classes,
      f"estimate on the data set: 48 rows, TP selected for some ({sorted(classes)}, exit {rc})")
rc, out, err = run("eval", model, data)
check(rc == 0 and "TP" in out, f"eval names TP: exit {rc}")

# Bad tables: exit 1, a message naming file, class and field, no output.
bad = path("bad.json")
entry = json.load(open(TABLE))
entry["varied"][0]["open"] = list(range(15))
json.dump(entry, open(bad, "w"))
out_h5 = path("bad.h5")
rc, out, err = run("generate", "--grasp-table", bad, "--dataset", "varied", "--classes", "TP", "-q", "-o", out_h5)
want = f'grasp table {bad}: class "TP" (varied entry 0): field "open": expected 16 angles, got 15'
check(rc == 1 and want in err, f"generate with a 15-angle posture: exit {rc}, message {err.strip()!r}")
check(not os.path.exists(out_h5) and sorted(os.listdir(WORK)).count("bad.h5") == 0, "no output file after a bad table")
rc, out, err = run("generate", "--grasp-table", path("missing.json"), "--classes", "PG", "-q", "-o", out_h5)
check(rc == 1 and "missing.json" in err and "does not exist" in err, f"missing table: exit {rc} {err.strip()!r}")
with open(bad, "w") as f:
    f.write('{"format": 1,\n "varied": [}\n')
rc, out, err = run("reproduce", "--grasp-table", bad, "--out", path("rep"), "--cache", path("cache"), "--quick", "-q")
check(rc == 1 and "not valid JSON at line 2" in err, f"reproduce with malformed JSON: exit {rc} {err.strip()!r}")
check(not os.path.exists(path("rep")) and not os.path.exists(out_h5), "reproduce with a bad table writes nothing")
leftovers = [f for f in os.listdir(WORK) if ".tmp-" in f]
check(leftovers == [], f"no temporaries left ({leftovers})")

finish()
