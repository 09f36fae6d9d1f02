# The module under test comes from PYTHONPATH (build/python, set by CTest);
# the command line from $GRASPTUNE_CLI, for the files shared with it.
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GRASPTUNE_CLI")
    if not path or not os.path.exists(path):
        pytest.fail("GRASPTUNE_CLI must name the grasptune executable (CTest sets it)")

    def run(*args, check=True):
        # The CLI carries its own sanitizer runtime in a sanitizer build; the
        # one preloaded into python3 (LD_PRELOAD, set by CTest) must not reach it.
        env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, env=env)
        if check and done.returncode != 0:
            raise AssertionError(f"grasptune {' '.join(map(str, args))} failed:\n{done.stderr}")
        return done

    return run
