# A user-defined grasp class in a JSON file (examples/grasp_tripod.json: TP)
# generates, trains and estimates through Python, as through the CLI.
import json
import pathlib

import numpy as np
import pytest

import grasptune as gt

TABLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "grasp_tripod.json"
ARGS = dict(dataset="varied", classes=["PG", "TP"], views=[0], actions=3, frames=8, size=(24, 33), seed=2)


@pytest.fixture(scope="module")
def tripod_set():
    return gt.generate(**ARGS, grasp_table=TABLE, progress=False)


def test_generate_train_estimate_a_user_class(tripod_set, tmp_path):
    ds = tripod_set
    assert ds.class_names == ["PG", "TP"]
    assert ds.images.shape == (2 * 3 * 8, 33, 24)
    stored = ds.generator_options["grasp_classes"]
    assert [g["name"] for g in stored] == ["PG", "TP"]
    assert stored[1]["contact_digits"] == ["thumb", "index", "middle"]
    # Training and estimating need only the class names the data set holds.
    model = gt.train(ds, classes=["PG", "TP"], views=[0], split=(1, 1, 1), components=5, quick=True, seed=1,
                     progress=False)
    assert model.class_names == ["PG", "TP"]
    model.save(tmp_path / "tp.gtm")
    model = gt.load_model(tmp_path / "tp.gtm")
    est = model.estimate(ds.images)
    assert est.angles.shape == (len(ds), 16)
    assert est.class_names == ["PG", "TP"]
    picked = {est.class_names[c] for c in est.grasp_class.tolist()}
    assert picked <= {"PG", "TP"} and "TP" in picked


def test_same_bytes_as_the_cli(tripod_set, tmp_path, cli):
    path = tmp_path / "tp.h5"
    cli("generate", "--grasp-table", TABLE, "--dataset", "varied", "--classes", "PG,TP", "--views=0", "--actions", 3,
        "--frames", 8, "--size", "24x33", "--seed", 2, "-q", "-o", path)
    from_cli = gt.load_dataset(path)
    np.testing.assert_array_equal(from_cli.images, tripod_set.images)
    np.testing.assert_array_equal(from_cli.joints, tripod_set.joints)
    assert from_cli.generator_options == tripod_set.generator_options


def test_table_errors(tmp_path):
    with pytest.raises(ValueError, match="unknown grasp class 'TP'"):
        gt.generate(**ARGS, progress=False)  # not built in
    missing = tmp_path / "missing.json"
    with pytest.raises(FileNotFoundError, match="missing.json"):
        gt.generate(**ARGS, grasp_table=missing, progress=False)
    table = json.loads(TABLE.read_text())
    table["varied"][0]["placement"] = "fist"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(table))
    with pytest.raises(ValueError) as e:
        gt.generate(**ARGS, grasp_table=str(bad), progress=False)
    assert f'grasp table {bad}: class "TP" (varied entry 0): field "placement": unknown placement "fist"' in str(e.value)
    bad.write_text('{"format": 1, "varied": [')
    with pytest.raises(ValueError, match="not valid JSON at line 1"):
        gt.generate(**ARGS, grasp_table=bad, progress=False)
