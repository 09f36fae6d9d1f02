# Eight Python threads loading, saving and estimating at once (the module
# releases the GIL in each) all finish, with the bytes one thread gets. Each
# load reads the file first in the helper process (grasptune-isolated-read);
# the fork this replaced could deadlock on libhdf5's lock, so the work runs
# in a child interpreter with a time limit: a hang fails the test.
import os
import subprocess
import sys
import textwrap

WORKER = textwrap.dedent(
    r"""
    import hashlib, sys, threading
    from pathlib import Path
    import numpy as np
    import grasptune as gt

    work = Path(sys.argv[1])
    threads, rounds = int(sys.argv[2]), int(sys.argv[3])
    ds = gt.generate(classes=["PG", "WH"], views=[0], actions=6, frames=6, seed=5, progress=False)
    source = work / "source.h5"
    gt.save_dataset(ds, source)
    gt.train(ds, classes=["PG", "WH"], views=[0], split=(2, 2, 2), quick=True, seed=1, components=8,
             progress=False).save(work / "m.gtm")

    def one_round(name):
        # Load, save, estimate, load what was saved; the digest of all of it.
        d = gt.load_dataset(source)
        out = work / name
        gt.save_dataset(d, out)
        e = gt.load_model(work / "m.gtm").estimate(d.images)
        again = gt.load_dataset(out)
        h = hashlib.sha256(out.read_bytes())
        for a in (e.angles, e.grasp_class, e.errors, again.images, again.joints):
            h.update(np.ascontiguousarray(a).tobytes())
        return h.hexdigest()

    alone = one_round("alone.h5")
    results, failures = [], []
    start = threading.Barrier(threads)

    def worker(t):
        start.wait()
        try:
            for r in range(rounds):
                results.append(one_round(f"t{t}.h5"))
        except Exception as exc:  # reported below, so that the test names it
            failures.append(f"thread {t}: {type(exc).__name__}: {exc}")

    pool = [threading.Thread(target=worker, args=(t,)) for t in range(threads)]
    for p in pool:
        p.start()
    for p in pool:
        p.join()
    print("failures:", failures)
    print("rounds:", len(results), "distinct:", len(set(results)), "same as alone:", set(results) == {alone})
    sys.exit(0 if not failures and len(results) == threads * rounds and set(results) == {alone} else 1)
    """
)


def test_threads_load_save_and_estimate_at_once(tmp_path):
    env = dict(os.environ)
    env.pop("GRASPTUNE_NO_ISOLATION", None)
    try:
        done = subprocess.run([sys.executable, "-c", WORKER, str(tmp_path), "8", "20"], env=env,
                              capture_output=True, text=True, timeout=300)
    except subprocess.TimeoutExpired as e:
        raise AssertionError(f"8 threads loading, saving and estimating did not finish in 300 s:\n{e.stdout}\n"
                             f"{e.stderr}")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "rounds: 160 distinct: 1 same as alone: True" in done.stdout, done.stdout
