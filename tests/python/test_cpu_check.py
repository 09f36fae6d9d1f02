# On a CPU below the x86-64-v3 baseline (pretended: GRASPTUNE_TEST_CPU_LACKS=1)
# `import grasptune` raises ImportError with the check's message and the
# interpreter, the module's host, goes on.
import os
import subprocess
import sys

SCRIPT = """
try:
    import grasptune
except ImportError as e:
    print("ImportError:", e)
print("the interpreter goes on")
"""


def test_import_on_a_cpu_below_the_baseline_raises_import_error():
    env = dict(os.environ, GRASPTUNE_TEST_CPU_LACKS="1")
    done = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith(
        "ImportError: grasptune was built for x86-64-v3 (AVX2, FMA); this CPU lacks AVX2, FMA."), done.stdout
    assert "GRASPTUNE_NATIVE=ON" in done.stdout
    assert lines[-1] == "the interpreter goes on"


def test_import_on_this_cpu_works():
    done = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, timeout=120)
    assert done.stdout.splitlines() == ["the interpreter goes on"], done.stdout + done.stderr
