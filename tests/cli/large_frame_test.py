#!/usr/bin/python3
"""`estimate` finds the hand in a PNG larger than the model's frame (issue 28,
item 5): test frames of a model trained with preset best (image
normalisation), each pasted at a random place and scale (0.8-1.5x) into a
black 640 x 480 PNG, estimate with a mean absolute error at most 1 degree
above that of the same frames estimated alone; --json reports the box the
model used (inside the pasted area), --render writes the sheet; a black PNG
is an error naming it; a model trained with preset paper (raw frames) has no
frame_box.

usage: large_frame_test.py GRASPTUNE HAND.glb WORK_DIR
"""
import json
import os
import sys

import h5py
import numpy as np

import script_support
from script_support import check, finish, fresh_dir, write_gray_png

EXE, HAND, WORK = sys.argv[1:4]
fresh_dir(WORK)


def run(*args):
    return script_support.run(EXE, *args, timeout=280)


def path(name):
    return os.path.join(WORK, name)


def write_png(file, img):
    write_gray_png(file, [img[y].astype(np.uint8).tobytes() for y in range(img.shape[0])], img.shape[1])


def rescale(img, s):
    """img magnified by s: area averaging when shrinking, bilinear when growing."""
    h, w = img.shape
    nh, nw = max(1, int(round(h * s))), max(1, int(round(w * s)))
    src = img.astype(np.float64)
    if s < 1:  # each output pixel the mean of 4 x 4 bilinear samples
        k = 4
        ys = (np.arange(nh * k) + 0.5) / (nh * k) * h - 0.5
        xs = (np.arange(nw * k) + 0.5) / (nw * k) * w - 0.5
    else:
        k = 1
        ys = (np.arange(nh) + 0.5) / s - 0.5
        xs = (np.arange(nw) + 0.5) / s - 0.5
    y0 = np.clip(np.floor(ys).astype(int), 0, h - 1)
    x0 = np.clip(np.floor(xs).astype(int), 0, w - 1)
    y1, x1 = np.clip(y0 + 1, 0, h - 1), np.clip(x0 + 1, 0, w - 1)
    ty = np.clip(ys - np.floor(ys), 0, 1)[:, None]
    tx = np.clip(xs - np.floor(xs), 0, 1)[None, :]
    out = ((1 - ty) * ((1 - tx) * src[np.ix_(y0, x0)] + tx * src[np.ix_(y0, x1)]) +
           ty * ((1 - tx) * src[np.ix_(y1, x0)] + tx * src[np.ix_(y1, x1)]))
    if k > 1:
        out = out.reshape(nh, k, nw, k).mean(axis=(1, 3))
    return np.clip(np.round(out), 0, 255).astype(np.uint8)


def estimates(model, pngs, name):
    out = path(name + ".json")
    rc, _, err = run("estimate", model, *pngs, "--json", out)
    check(rc == 0, f"estimate {name}: exit {rc} {err.strip()[:300]}")
    return json.load(open(out))["estimates"] if rc == 0 else []


train, test, model = path("train.h5"), path("test.h5"), path("best.gtm")
common = ["--dataset", "paper", "--classes", "PG,WH", "--views=0", "--hand", HAND, "-q"]
rc, _, err = run("generate", *common, "--actions", "9", "--frames", "12", "--seed", "1", "-o", train)
check(rc == 0, f"generate training set: exit {rc} {err.strip()}")
rc, _, err = run("generate", *common, "--actions", "2", "--frames", "8", "--seed", "7", "-o", test)
check(rc == 0, f"generate test set: exit {rc} {err.strip()}")
rc, _, err = run("train", train, "--classes", "PG,WH", "--views=0", "--split", "6/2/1", "--components", "20",
                 "--quick", "-q", "-o", model)
check(rc == 0, f"train (preset best): exit {rc} {err.strip()}")
finish()

with h5py.File(test, "r") as f:
    images = np.array(f["images"])
    angles = np.array(f["joints"], dtype=np.float64)
    joint = [j.decode() if isinstance(j, bytes) else str(j) for j in f.attrs["joint_names"]]
n, h, w = images.shape
rng = np.random.default_rng(28)
alone, pasted, where = [], [], []
for i in range(n):
    a = path(f"alone-{i}.png")
    write_png(a, images[i])
    alone.append(a)
    s = rng.uniform(0.8, 1.5)
    small = rescale(images[i], s)
    big = np.zeros((480, 640), dtype=np.uint8)
    y0 = int(rng.integers(0, 480 - small.shape[0] + 1))
    x0 = int(rng.integers(0, 640 - small.shape[1] + 1))
    big[y0:y0 + small.shape[0], x0:x0 + small.shape[1]] = small
    p = path(f"pasted-{i}.png")
    write_png(p, big)
    pasted.append(p)
    where.append((x0, y0, small.shape[1], small.shape[0]))

e_alone = estimates(model, alone, "alone")
e_pasted = estimates(model, pasted, "pasted")
if e_alone and e_pasted:
    est_a = np.array([[e["angles"][j] for j in joint] for e in e_alone])
    est_p = np.array([[e["angles"][j] for j in joint] for e in e_pasted])
    mae_a = float(np.mean(np.abs(est_a - angles)))
    mae_p = float(np.mean(np.abs(est_p - angles)))
    print(f"MAE alone {mae_a:.2f} deg, pasted into 640x480 {mae_p:.2f} deg ({n} frames)")
    check(mae_p <= mae_a + 1.0, f"pasted MAE {mae_p:.2f} within 1 degree of alone {mae_a:.2f}")
    inside = 0
    for e, (x0, y0, pw, ph) in zip(e_pasted, where):
        b = e.get("frame_box")
        if b and b["x"] >= x0 and b["y"] >= y0 and b["x"] + b["width"] <= x0 + pw and \
                b["y"] + b["height"] <= y0 + ph and b["width"] * b["height"] > 0.2 * pw * ph:
            inside += 1
    check(inside == n, f"--json frame_box inside the pasted area for {inside} of {n}")

sheet = path("sheet.png")
rc, _, err = run("estimate", model, pasted[0], pasted[1], "--render", sheet, "--hand", HAND)
check(rc == 0 and os.path.getsize(sheet) > 1000, f"--render of pasted frames: exit {rc} {err.strip()[:200]}")

black = path("black.png")
write_png(black, np.zeros((480, 640), dtype=np.uint8))
rc, _, err = run("estimate", model, black, "--json", path("black.json"))
check(rc != 0 and "black.png" in err and "no hand" in err and not os.path.exists(path("black.json")),
      f"a black PNG: exit {rc}, {err.strip()!r}")

raw = path("paper.gtm")
rc, _, err = run("train", train, "--classes", "PG,WH", "--views=0", "--split", "6/2/1", "--components", "20",
                 "--quick", "--preset", "paper", "-q", "-o", raw)
check(rc == 0, f"train --preset paper: exit {rc} {err.strip()}")
if rc == 0:
    e_raw = estimates(raw, alone[:2], "raw")
    check(len(e_raw) == 2 and all("frame_box" not in e for e in e_raw), "preset paper: no frame_box")

finish()
