#!/usr/bin/env bash
# pip install of the Python module as README.md and docs/python.md give it:
# a fresh virtual environment that sees Debian's numpy, then
# `pip install --no-build-isolation .`, offline (--no-index). The CMake build
# is BUILD_DIR's own (GRASPTUNE_BUILD_DIR), which is up to date under CTest,
# so pip only packs and installs. Then the installed module, not the build
# tree's, runs the README's Python quick start as written.
# Usage: pip_install.sh SOURCE_DIR BUILD_DIR WORK_DIR PYTHON
set -euo pipefail
src=$1 build=$2 work=$3 python=$4
rm -rf "$work"
mkdir -p "$work"
"$python" -m venv --system-site-packages "$work/venv"
venv=$work/venv
# No PYTHONPATH (CTest's, for the build tree's module), no user site and no
# $GRASPTUNE_HAND: the installed module must find the installed hand mesh.
# A sanitizer build preloads ASan's runtime for python3 (LD_PRELOAD, from
# CTest): only the programs that load the module get it, not pip and CMake.
preload=${LD_PRELOAD:-}
unset PYTHONPATH GRASPTUNE_HAND LD_PRELOAD
export PYTHONNOUSERSITE=1 PIP_DISABLE_PIP_VERSION_CHECK=1
(cd "$src" && GRASPTUNE_BUILD_DIR="$build" "$venv/bin/pip" install --no-build-isolation --no-index --no-cache-dir . \
   > "$work/pip.log" 2>&1) || { cat "$work/pip.log"; exit 1; }

site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
ls "$site"/grasptune*.so > /dev/null || { echo "no module in $site"; exit 1; }
[ -f "$site/grasptune.pyi" ] || { echo "no type stubs in $site"; exit 1; }
if [ -f "$src/data/hand/right.glb" ]; then
  cmp "$src/data/hand/right.glb" "$venv/share/grasptune/hand/right.glb"
fi
# (Into a file: grep -q closing the pipe early would fail pip under pipefail.)
"$venv/bin/pip" show grasptune > "$work/show.txt"
grep -q '^Version: ' "$work/show.txt"

# The module imported is the installed one.
cd "$work"
LD_PRELOAD=$preload "$venv/bin/python" -c "
import grasptune, sys
assert grasptune.__file__.startswith('$venv/'), grasptune.__file__
print('installed', grasptune.__version__, grasptune.__file__)
"
# The README's Python quick start: the first python block after its heading.
"$python" - "$src/README.md" > quick_start.py <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
section = text.split("## Quick start: Python", 1)[1]
print(re.search(r"```python\n(.*?)```", section, re.S).group(1))
PY
[ -s quick_start.py ] || { echo "README.md has no Python quick start"; exit 1; }
LD_PRELOAD=$preload "$venv/bin/python" quick_start.py | tee quick_start.txt
grep -q '^(36, 16)' quick_start.txt
grep -q 'grasps recognised' quick_start.txt
[ "$(grep -c ' RMS ' quick_start.txt)" = 6 ]  # gt.evaluate: one row per (class, view)
[ -f small.h5 ] && [ -f small.gtm ]
echo "pip_install: installed into $venv and ran the README's Python quick start"
