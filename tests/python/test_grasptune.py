# The Python module against the issue's snippet, the command line's files
# (both ways), its errors, the GIL and progress, and the mixture's moments.
import ast
import json
import os
import threading

import numpy as np
import pytest

import grasptune as gt

# One small set and model shared by the tests that only read them.
SMALL = dict(classes=["PG", "WH"], views=[-40, 0, 40], actions=6, frames=20, seed=3)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("gt")


@pytest.fixture(scope="module")
def data_file(work):
    ds = gt.generate(**SMALL, progress=False)
    path = work / "x.h5"
    gt.save_dataset(ds, path)
    return path


@pytest.fixture(scope="module")
def model(data_file):
    ds = gt.load_dataset(data_file)
    return gt.train(ds, classes=["PG", "WH"], views=[-40, 0, 40], split=(2, 2, 2), quick=True, seed=1,
                    progress=False)


def test_issue_snippet_runs_as_written(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    ds = gt.generate(classes=["PG", "WH"], views=[-40, 0, 40], actions=6, frames=20, seed=3)
    n = 2 * 3 * 6 * 20
    assert ds.images.dtype == np.uint8 and ds.images.shape == (n, 135, 98)
    assert ds.joints.dtype == np.float32 and ds.joints.shape == (n, 16)
    for column in (ds.grasp_class, ds.view_azimuth_deg, ds.action, ds.frame):
        assert column.shape == (n,)
    assert ds.class_names == ["PG", "WH"]
    assert ds.joint_names == gt.joint_names and len(ds.joint_names) == 16
    assert sorted(set(ds.view_azimuth_deg.tolist())) == [-40, 0, 40]
    gt.save_dataset(ds, "x.h5")
    ds2 = gt.load_dataset("x.h5")
    np.testing.assert_array_equal(ds2.images, ds.images)
    np.testing.assert_array_equal(ds2.joints, ds.joints)
    model = gt.train(ds, classes=["PG", "WH"], views=[-40, 0, 40], split=(2, 2, 2), quick=True, seed=1)
    model.save("m.gtm")
    model = gt.load_model("m.gtm")
    est = model.estimate(ds.images)
    assert est.angles.dtype == np.float32 and est.angles.shape == (n, 16)
    assert est.grasp_class.shape == (n,) and est.view.shape == (n,)
    assert est.errors.shape == (n, 6)
    assert est.angle_sd.dtype == np.float32 and est.angle_sd.shape == (n, 16)
    assert np.all(np.isfinite(est.angle_sd)) and np.all(est.angle_sd > 0)
    # The errors pick the module: the selected one has the smallest error.
    np.testing.assert_array_equal(est.module, np.argmin(est.errors, axis=1))
    # A trained bank recognises most training-set frames' class.
    assert np.mean(est.grasp_class == ds.grasp_class) > 0.7


def test_arrays_are_read_only_views():
    ds = gt.generate(classes=["WH"], views=[0], actions=1, frames=3, size=(24, 33), seed=2, progress=False)
    assert ds.images.shape == (3, 33, 24)
    with pytest.raises(ValueError):
        ds.images[0, 0, 0] = 1
    images = ds.images
    del ds  # the view keeps the data set alive
    assert images.sum() > 0


def test_same_seed_same_bytes_as_the_cli(work, data_file, cli):
    # The command line's generate with the same options writes the same bytes.
    cli_file = work / "cli.h5"
    cli("generate", "--classes", "PG,WH", "--views=-40,0,40", "--actions", 6, "--frames", 20, "--seed", 3,
        "-q", "-o", cli_file)
    assert cli_file.read_bytes() == data_file.read_bytes()
    # And each reads the other's file.
    ds = gt.load_dataset(cli_file)
    assert ds.source == str(cli_file) and len(ds) == 720 and ds.seed == 3
    assert ds.generator_options["actions"] == 6
    stats = cli("stats", data_file)
    assert "PG" in stats.stdout and "WH" in stats.stdout


def test_models_cross_between_python_and_cli(work, data_file, model, cli):
    # Python's model file is read by the CLI and gives the same estimates.
    py_model = work / "py.gtm"
    model.save(py_model)
    out = work / "est.json"
    cli("estimate", py_model, data_file, "--json", out)
    rows = json.loads(out.read_text())["estimates"]
    ds = gt.load_dataset(data_file)
    est = model.estimate(ds.images)
    names = gt.joint_names
    cli_angles = np.array([[r["angles"][j] for j in names] for r in rows], dtype=np.float32)
    np.testing.assert_array_equal(cli_angles, est.angles)
    cli_sd = np.array([[r["angle_sd"][j] for j in names] for r in rows], dtype=np.float32)
    np.testing.assert_array_equal(cli_sd, est.angle_sd)
    assert [r["selected_class"] for r in rows] == [est.class_names[c] for c in est.grasp_class]
    # The CLI's model, trained with the same options on the same file, is
    # read by Python and estimates the same (training is deterministic).
    cli_model = work / "cli.gtm"
    cli("train", data_file, "--classes", "PG,WH", "--views=-40,0,40", "--split", "2/2/2", "--quick", "--seed", 1,
        "-q", "-o", cli_model)
    from_cli = gt.load_model(cli_model)
    assert from_cli.source == str(cli_model) and str(cli_model) in from_cli.describe()
    np.testing.assert_array_equal(from_cli.estimate(ds.images).angles, est.angles)
    info = cli("info", cli_model, "--json", "-").stdout
    assert json.loads(info)["info"]["split"] == model.info["info"]["split"]


def test_errors_are_python_exceptions_with_the_cli_messages(work, data_file, model, cli):
    missing = work / "missing.h5"
    with pytest.raises(FileNotFoundError) as e:
        gt.load_dataset(missing)
    assert str(missing) in str(e.value)
    assert str(e.value) in cli("stats", missing, check=False).stderr
    with pytest.raises(OSError) as e:
        gt.load_model(data_file)  # a data set, not a model
    assert str(e.value) in cli("info", data_file, check=False).stderr
    with pytest.raises(ValueError, match="unknown grasp class 'XX'"):
        gt.generate(classes=["XX"], progress=False)
    with pytest.raises(ValueError, match="data set"):
        gt.generate(dataset="nope", progress=False)
    # Images of any size are read as `grasptune estimate` reads a PNG: a
    # model that normalises finds the hand; in a black image there is none.
    with pytest.raises(ValueError, match=r"images\[0\]"):
        model.estimate(np.zeros((2, 135, 97), np.uint8))
    with pytest.raises(ValueError, match="uint8"):
        model.estimate(np.zeros((2, 135, 98), np.int32))
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        model.estimate(np.full((2, 135, 98), 1.5))
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        model.estimate(np.full((2, 135, 98), np.nan, np.float32))
    # The model normalises frames (preset best): a frame without a hand is an
    # error naming it, as in `grasptune estimate`, never a guess.
    frames = np.array(gt.load_dataset(data_file).images[:3])
    frames[1] = 0
    with pytest.raises(ValueError, match=r"images\[1\]: no hand found"):
        model.estimate(frames)
    ds = gt.load_dataset(data_file)
    with pytest.raises(ValueError, match="LP"):
        gt.train(ds, classes=["LP"], split=(2, 2, 2), quick=True, progress=False)
    with pytest.raises(ValueError):
        gt.train(ds, split="2/2", quick=True, progress=False)
    with pytest.raises(OSError):
        model.save(work / "no-such-dir" / "m.gtm")
    assert not (work / "no-such-dir").exists()


def test_long_calls_release_the_gil(data_file):
    ds = gt.load_dataset(data_file)
    ticks = 0
    worker = threading.Thread(
        target=lambda: gt.train(ds, classes=["PG"], views=[0], split=(2, 2, 2), quick=True, progress=False))
    worker.start()
    while worker.is_alive():
        ticks += 1
    worker.join()
    # With the GIL held for the whole training this loop could not run.
    assert ticks > 1000


def test_progress_unless_told_not_to(data_file, capfd):
    gt.generate(classes=["WH"], views=[0], actions=2, frames=5, size=(24, 33), progress=False)
    assert capfd.readouterr().err == ""
    gt.generate(classes=["WH"], views=[0], actions=2, frames=5, size=(24, 33))
    assert "generate" in capfd.readouterr().err


def test_mixture_moments_match_the_returned_mixture(data_file, model):
    ds = gt.load_dataset(data_file)
    est = model.estimate(ds.images[::7], mixture=True)
    assert est.mixture_priors is not None
    p, mu, sd = est.mixture_priors, est.mixture_means, est.mixture_sds
    np.testing.assert_allclose(p.sum(axis=1), 1, atol=1e-5)
    best = np.argmax(p, axis=1)
    rows = np.arange(len(best))
    # angle_sd: the most probable kernel's SD; its mean is the estimate.
    np.testing.assert_array_equal(est.angle_sd, sd[rows, best])
    np.testing.assert_allclose(est.angles, mu[rows, best], atol=1e-2)
    # mixture_sd: the whole mixture's moments.
    mean = np.einsum("nk,nkd->nd", p.astype(np.float64), mu)
    var = np.einsum("nk,nkd->nd", p.astype(np.float64), sd.astype(np.float64) ** 2 + (mu - mean[:, None, :]) ** 2)
    np.testing.assert_allclose(est.mixture_sd, np.sqrt(var), rtol=1e-4)
    assert model.estimate(ds.images[:1]).mixture_priors is None


def test_float_images_give_the_uint8_estimates(data_file, model):
    images = gt.load_dataset(data_file).images[:12]
    a = model.estimate(images)
    for dtype in (np.float32, np.float64):
        b = model.estimate((images / 255.0).astype(dtype))
        assert np.array_equal(a.angles, b.angles) and np.array_equal(a.errors, b.errors)


def test_soft_combination_and_single_image(data_file, model):
    ds = gt.load_dataset(data_file)
    one = model.estimate(ds.images[5])
    assert one.angles.shape == (1, 16)
    np.testing.assert_array_equal(one.angles[0], model.estimate(ds.images[:10]).angles[5])
    # A temperature far above the errors' differences: every module weighs in.
    soft = model.estimate(ds.images[:10], soft=1e4)
    assert not np.array_equal(soft.angles, model.estimate(ds.images[:10]).angles)
    with pytest.raises(ValueError):
        model.estimate(ds.images[:1], soft=-1.0)


def test_model_info(model):
    info = model.info
    assert [m["label"] for m in info["modules"]] == model.module_labels == ["PG@-40", "PG@0", "PG@40", "WH@-40",
                                                                             "WH@0", "WH@40"]
    for m in info["modules"]:
        assert m["mdn"]["hidden"] == 9 and m["mdn"]["kernels"] == 4  # the quick grid
        assert m["mdn"]["choice"] == 0 and len(m["mdn"]["grid"]) == 1
    assert info["features"] == {"name": "pca", "inputs": 98 * 135, "components": 50}  # preset best's D
    assert info["info"]["split"]["split"] == "2/2/2"
    assert model.class_names == ["PG", "WH"] and model.views == [-40, 0, 40]
    assert model.image_size == (98, 135)
    assert "MDN grid: H=9 K=4" in model.describe()


def test_dataset_from_arrays_trains(data_file):
    src = gt.load_dataset(data_file)
    pick = src.view_azimuth_deg == 0
    ds = gt.Dataset(src.images[pick], src.joints[pick], src.grasp_class[pick], src.view_azimuth_deg[pick],
                    src.action[pick], src.frame[pick], src.class_names)
    assert len(ds) == int(pick.sum())
    m = gt.train(ds, views=[0], split=(2, 2, 2), quick=True, progress=False)
    assert m.module_labels == ["PG@0", "WH@0"]
    with pytest.raises(ValueError, match="grasp_class"):
        gt.Dataset(src.images[:2], src.joints[:2], [0, 5], [0, 0], [0, 0], [0, 1], ["PG"])
    with pytest.raises(ValueError, match="joints"):
        gt.Dataset(src.images[:2], src.joints[:2, :3], [0, 0], [0, 0], [0, 0], [0, 1], ["PG"])


def test_type_stubs_name_what_the_module_has():
    stub = os.path.join(os.path.dirname(gt.__file__), "grasptune.pyi")
    tree = ast.parse(open(stub).read())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    declared |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {name for name in dir(gt) if not name.startswith("_")} | {"__version__"}
    assert declared - {"_Path"} == public
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        members = {n.name for n in cls.body if isinstance(n, ast.FunctionDef)} - {"__init__", "__len__"}
        assert members <= set(dir(getattr(gt, cls.name))), cls.name
        assert {m for m in dir(getattr(gt, cls.name)) if not m.startswith("_")} <= members, cls.name


def test_sequence_decodes_one_class_for_an_action(data_file, model):
    ds = gt.load_dataset(data_file)
    frames = ds.images[:20]  # one action, in frame order
    seq = model.estimate(frames, sequence=4.0)
    assert len(set(seq.grasp_class.tolist())) == 1
    # Where the decoded module is the frame-wise one, the estimate is the same.
    plain = model.estimate(frames)
    same = seq.module == plain.module
    np.testing.assert_array_equal(seq.angles[same], plain.angles[same])
    fixed = model.estimate(frames, sequence=float("inf"))
    assert len(set(fixed.module.tolist())) == 1  # an infinite step cost keeps the first frame's view
    with pytest.raises(ValueError):
        model.estimate(frames, sequence=-1.0)
    with pytest.raises(ValueError):
        model.estimate(frames, sequence=1.0, soft=1.0)
