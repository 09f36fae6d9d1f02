# reproduce's cache is keyed by content: the hand mesh's SHA-256 keys a data
# set and its runs, so another mesh behind the same option ("default", from
# $GRASPTUNE_HAND) generates and computes afresh, and the same mesh under
# another path is reused.
import json
import os
import shutil
import struct
import subprocess


def remade_mesh(source, target):
    # The same mesh with another generator string in its glTF JSON: other
    # bytes, the same hand.
    data = open(source, "rb").read()
    magic, version, _ = struct.unpack_from("<III", data, 0)
    length, kind = struct.unpack_from("<II", data, 12)
    doc = json.loads(data[20:20 + length])
    doc.setdefault("asset", {})["generator"] = "grasptune test: same hand, other bytes"
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    rest = data[20 + length:]
    body = struct.pack("<II", len(text), kind) + text + rest
    open(target, "wb").write(struct.pack("<III", magic, version, 12 + len(body)) + body)


def test_another_mesh_behind_the_default_computes_afresh(tmp_path):
    hand = os.environ["GRASPTUNE_HAND"]
    other = tmp_path / "other.glb"
    remade_mesh(hand, other)
    same = tmp_path / "same.glb"
    shutil.copyfile(hand, same)
    cache = tmp_path / "cache"

    def reproduce(mesh):
        env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
        env["GRASPTUNE_HAND"] = str(mesh)
        done = subprocess.run(
            [os.environ["GRASPTUNE_CLI"], "reproduce", "--out", tmp_path / "out", "--cache", cache, "--datasets",
             "paper", "--methods", "mean-pose", "--experiments", "DA-TEST", "--actions", "6",
             "--frames", "3", "--views", "0", "--split", "2/1/3", "--components", "4", "--quick", "--repeats", "1", "--quiet"],
            env=env, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stdout + done.stderr
        generated = "frames generated in" in done.stdout
        computed = [line for line in done.stdout.splitlines() if line.startswith("reproduce: reused")]
        assert computed, done.stdout
        return generated, computed[0].endswith("computed 0")

    assert reproduce(hand) == (True, False)
    assert reproduce(hand) == (False, True)  # all from the cache
    assert reproduce(other) == (True, False)  # another mesh: its own data set and runs
    assert reproduce(same) == (False, True)  # the first mesh's bytes under another name
    assert len([f for f in os.listdir(cache) if f.endswith(".h5")]) == 2
