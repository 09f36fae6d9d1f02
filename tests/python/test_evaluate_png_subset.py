# gt.evaluate against `grasptune eval --json`, gt.read_png against what
# `grasptune estimate` reads from a PNG, and Dataset.subset.
import json
import struct
import zlib

import numpy as np
import pytest

import grasptune as gt

SMALL = dict(classes=["PG", "WH"], views=[-40, 0, 40], actions=6, frames=12, seed=4)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("gt_extras")


@pytest.fixture(scope="module")
def files(work):
    ds = gt.generate(**SMALL, progress=False)
    gt.save_dataset(ds, work / "d.h5")
    model = gt.train(ds, views=[-40, 0, 40], split=(2, 2, 2), quick=True, seed=2, progress=False)
    model.save(work / "m.gtm")
    return str(work / "m.gtm"), str(work / "d.h5")


def write_png(path, pixels, color_type):
    """A PNG of 8-bit samples: color_type 0 (gray, (H, W)) or 2 (RGB, (H, W, 3))."""
    h, w = pixels.shape[:2]
    raw = b"".join(b"\x00" + pixels[y].tobytes() for y in range(h))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", w, h, 8, color_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw))
                + chunk(b"IEND", b""))


def test_evaluate_gives_what_eval_json_writes(work, files, cli):
    model_path, data_path = files
    cli("eval", model_path, data_path, "--json", work / "eval.json")
    want = json.loads((work / "eval.json").read_text())
    got = gt.evaluate(gt.load_model(model_path), gt.load_dataset(data_path))
    assert got == want
    assert len(got["rows"]) == 6 and {r["class"] for r in got["rows"]} == {"PG", "WH"}
    assert all(r["frames"] > 0 and 0 < r["rms"] < 10 for r in got["rows"])
    # Options as the command line's: --paper, --soft, --views.
    cli("eval", model_path, data_path, "--json", work / "eval2.json", "--paper", "DA-TEST", "--soft", "0.5",
        "--views", "0")
    want = json.loads((work / "eval2.json").read_text())
    got = gt.evaluate(gt.load_model(model_path), gt.load_dataset(data_path), paper="DA-TEST", soft=0.5, views=[0])
    assert got == want and got["soft_temperature"] == 0.5
    assert any(r["paper"] is not None for r in got["rows"])


def test_evaluate_errors(files):
    model_path, data_path = files
    model, ds = gt.load_model(model_path), gt.load_dataset(data_path)
    with pytest.raises(ValueError, match="soft must be a positive temperature"):
        gt.evaluate(model, ds, soft=0)
    with pytest.raises(ValueError, match="d.h5"):
        gt.evaluate(model, ds, views=[20])  # no frame of that view: the error names the data set


def test_read_png_gives_what_estimate_reads(work, files, cli):
    model_path, data_path = files
    model, ds = gt.load_model(model_path), gt.load_dataset(data_path)
    w, h = model.image_size
    # A frame of the model's size, as gray: read back unchanged.
    frame = np.ascontiguousarray(ds.images[len(ds) // 2])
    write_png(work / "frame.png", frame, 0)
    np.testing.assert_array_equal(gt.read_png(work / "frame.png"), frame)
    np.testing.assert_array_equal(gt.read_png(work / "frame.png", size=(w, h)), frame)
    # Twice the size, in colour: fitted to the model's size as estimate fits it.
    big = np.repeat(np.repeat(frame, 2, axis=0), 2, axis=1)
    rgb = np.stack([big, big, big], axis=-1)
    write_png(work / "big.png", rgb, 2)
    read = gt.read_png(work / "big.png")
    assert read.shape == (2 * h, 2 * w) and read.dtype == np.uint8
    np.testing.assert_array_equal(read, big)  # gray in RGB keeps its value
    fitted = gt.read_png(work / "big.png", size=model.image_size)
    assert fitted.shape == (h, w)
    np.testing.assert_array_equal(fitted, frame)  # 2x2 area averages of equal pixels
    cli("estimate", model_path, work / "big.png", work / "frame.png", "--json", work / "est.json")
    want = json.loads((work / "est.json").read_text())["estimates"]
    # The images as read, of any size: estimated as the command estimates the
    # PNG files (a model that normalises finds the hand in the full image).
    for i, image in enumerate([read, gt.read_png(work / "frame.png")]):
        est = model.estimate(image)
        got = dict(zip(gt.joint_names, est.angles[0].tolist()))
        assert got == pytest.approx(want[i]["angles"], abs=1e-4)
        if "frame_box" in want[i]:
            box = want[i]["frame_box"]
            assert est.frame_box[0].tolist() == [box["x"], box["y"], box["width"], box["height"]]
        assert est.class_names[est.grasp_class[0]] == want[i]["selected_class"]
        assert float(est.view[0]) == want[i]["selected_view"]
    # Another aspect ratio is fitted keeping it, centred, with black margins.
    write_png(work / "white.png", np.full((2 * h, 2 * w), 255, np.uint8), 0)
    wide = gt.read_png(work / "white.png", size=(3 * w, h))
    assert wide.shape == (h, 3 * w)
    assert wide[:, :w].max() == 0 and wide[:, 2 * w:].max() == 0 and wide[:, w:2 * w].min() == 255


def test_read_png_errors(work):
    with pytest.raises(FileNotFoundError, match="missing.png"):
        gt.read_png(work / "missing.png")
    (work / "not.png").write_bytes(b"this is not a PNG")
    with pytest.raises(OSError, match="not.png"):
        gt.read_png(work / "not.png")
    write_png(work / "tiny.png", np.zeros((2, 3), np.uint8), 0)
    with pytest.raises(ValueError, match="size must be a positive"):
        gt.read_png(work / "tiny.png", size=(0, 5))


def test_subset_by_class_view_and_action(files):
    ds = gt.load_dataset(files[1])
    sub = ds.subset(classes=["WH"], views=[0, 40], actions=[1, 3])
    keep = ((np.array(ds.class_names)[ds.grasp_class] == "WH") & np.isin(ds.view_azimuth_deg, [0, 40])
            & np.isin(ds.action, [1, 3]))
    assert len(sub) == keep.sum() == 2 * 2 * SMALL["frames"]
    np.testing.assert_array_equal(sub.images, ds.images[keep])
    np.testing.assert_array_equal(sub.joints, ds.joints[keep])
    for name in ("grasp_class", "view_azimuth_deg", "view_elevation_deg", "action", "frame"):
        np.testing.assert_array_equal(getattr(sub, name), getattr(ds, name)[keep])
    assert sub.class_names == ds.class_names and sub.source == ds.source and sub.seed == ds.seed
    assert sub.generator_options == ds.generator_options
    # None keeps every value; each label alone.
    assert len(ds.subset()) == len(ds)
    assert len(ds.subset(classes=["PG"])) == len(ds) // 2
    assert len(ds.subset(views=[-40])) == len(ds) // 3
    assert len(ds.subset(actions=[0])) == len(ds) // SMALL["actions"]


def test_subset_errors_and_use(files, work):
    ds = gt.load_dataset(files[1])
    with pytest.raises(ValueError, match="no grasp class 'LP'"):
        ds.subset(classes=["LP"])
    with pytest.raises(ValueError, match=r"no view 20 \(views: -40, 0, 40\)"):
        ds.subset(views=[20])
    with pytest.raises(ValueError, match="no action 6"):
        ds.subset(actions=[6])
    # A subset is a data set like any other: saved, read back, trained on.
    sub = ds.subset(views=[0])
    gt.save_dataset(sub, work / "sub.h5")
    back = gt.load_dataset(work / "sub.h5")
    np.testing.assert_array_equal(back.images, sub.images)
    model = gt.train(sub, views=[0], split=(2, 2, 2), quick=True, progress=False)
    assert model.module_labels == ["PG@0", "WH@0"]


def test_estimate_finds_the_hand_in_a_large_frame_as_the_command_does(work, files, cli):
    # A frame of the data set pasted at a random place of a 640 x 480 black
    # image: Model.estimate gives what `grasptune estimate --json` gives for
    # the PNG, and the box where the hand is.
    model_path, data_path = files
    model, ds = gt.load_model(model_path), gt.load_dataset(data_path)
    assert model.info["normalization"]["enabled"]
    w, h = model.image_size
    rng = np.random.default_rng(7)
    frames, boxes = [], []
    for k, i in enumerate([3, len(ds) // 2, len(ds) - 5]):
        big = np.zeros((480, 640), np.uint8)
        x, y = int(rng.integers(0, 640 - w)), int(rng.integers(0, 480 - h))
        big[y:y + h, x:x + w] = ds.images[i]
        write_png(work / f"large{k}.png", big, 0)
        frames.append(big)
        boxes.append((x, y))
    cli("estimate", model_path, *[work / f"large{k}.png" for k in range(3)], "--json", work / "large.json")
    want = json.loads((work / "large.json").read_text())["estimates"]
    est = model.estimate(np.stack(frames))
    alone = model.estimate(np.stack([ds.images[i] for i in [3, len(ds) // 2, len(ds) - 5]]))
    for k in range(3):
        assert dict(zip(gt.joint_names, est.angles[k].tolist())) == pytest.approx(want[k]["angles"], abs=1e-4)
        box = want[k]["frame_box"]
        assert est.frame_box[k].tolist() == [box["x"], box["y"], box["width"], box["height"]]
        # The box lies inside the pasted frame; the estimate is the frame's own.
        x, y = boxes[k]
        assert x <= box["x"] and box["x"] + box["width"] <= x + w
        assert y <= box["y"] and box["y"] + box["height"] <= y + h
        np.testing.assert_allclose(est.angles[k], alone.angles[k], atol=1e-4)
    # A black image has no hand: an error naming it, not a guess.
    with pytest.raises(ValueError, match=r"images\[1\]"):
        model.estimate(np.stack([frames[0], np.zeros((480, 640), np.uint8)]))
