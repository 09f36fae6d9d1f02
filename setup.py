"""Builds the extension module `grasptune` with CMake for pip (pyproject.toml).

The CMake build folder is $GRASPTUNE_BUILD_DIR, or build-pip/ in the
repository. A folder that CMake has configured already is only brought up to
date (so `GRASPTUNE_BUILD_DIR=build pip install ...` reuses the build of
`make`); an empty one is configured as a Release build without the tests.
The wheel holds the module, its type stubs and, when scripts/setup has
fetched it, the default hand mesh (installed as share/grasptune/hand/, where
the module looks for it).
"""
import os
import pathlib
import re
import shutil
import subprocess

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
BUILD = pathlib.Path(os.environ.get("GRASPTUNE_BUILD_DIR") or ROOT / "build-pip").resolve()


def version():
    match = re.search(r"project\(grasptune VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not match:
        raise RuntimeError("CMakeLists.txt: no 'project(grasptune VERSION x.y.z)'")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not (BUILD / "CMakeCache.txt").is_file():
            configure = ["cmake", "-S", str(ROOT), "-B", str(BUILD), "-DCMAKE_BUILD_TYPE=Release",
                         "-DGRASPTUNE_TESTS=OFF", "-DGRASPTUNE_PYTHON=ON"]
            if shutil.which("ninja"):
                configure += ["-G", "Ninja"]
            subprocess.run(configure, check=True)
        jobs = os.environ.get("GRASPTUNE_JOBS") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(BUILD), "--target", "grasptune_python", "-j", jobs], check=True)
        built = sorted((BUILD / "python").glob("grasptune*.so"))
        if len(built) != 1:
            raise RuntimeError(f"{BUILD / 'python'}: expected one grasptune*.so after the build, found {len(built)}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)
        shutil.copyfile(ROOT / "python" / "grasptune.pyi", target.parent / "grasptune.pyi")


hand = [f for f in ("data/hand/right.glb", "data/hand/LICENSE.md") if (ROOT / f).is_file()]
setuptools_dir = BUILD / "setuptools"
setuptools_dir.mkdir(parents=True, exist_ok=True)

setup(
    version=version(),
    ext_modules=[Extension("grasptune", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=[("share/grasptune/hand", hand)] if len(hand) == 2 else [],
    # setuptools' own build files go beside CMake's, not into the repository
    # (whose build/ is CMake's folder).
    options={"build": {"build_base": str(setuptools_dir)}, "egg_info": {"egg_base": str(setuptools_dir)}},
    zip_safe=False,
)
