#!/usr/bin/env bash
# The installed package as a consumer sees it: cmake --install into a fresh
# prefix, examples/cpp built against it with find_package, both programs run
# and agree, the inference-only one needs no HDF5, glTF or renderer, and the
# installed CLI and Python module read the model the example wrote.
# Usage: consumer.sh BUILD_DIR SOURCE_DIR WORK_DIR CXX PYTHON|none PYTHON_INSTALL_DIR
# (a sanitizer build sets GT_CONSUMER_LINK_FLAGS and GT_PYTHON_PRELOAD).
set -euo pipefail
build=$1 src=$2 work=$3 cxx=$4 python=$5 python_dir=${6:-lib/python3/dist-packages}
rm -rf "$work"
mkdir -p "$work/out"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in include/grasptune/grasptune.h include/grasptune/model.h lib/cmake/grasptune/grasptuneConfig.cmake bin/grasptune \
         libexec/grasptune/grasptune-isolated-read share/grasptune/hand/right.glb; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
ls "$prefix"/lib/libgrasptune.so* "$prefix"/lib/libgrasptune_inference.so* > /dev/null
if grep -rq "wt-\|/src/" "$prefix/include/grasptune"; then echo "public headers name internal paths"; exit 1; fi

# No GRASPTUNE_HAND: the library finds the installed mesh itself.
unset GRASPTUNE_HAND
cmake -S "$src/examples/cpp" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_BUILD_TYPE=Release ${GT_CONSUMER_LINK_FLAGS:+-DCMAKE_EXE_LINKER_FLAGS="$GT_CONSUMER_LINK_FLAGS"} \
      > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }

"$work/build/train_and_estimate" "$work/out" | tee "$work/full.txt"
"$work/build/estimate_only" "$work/out/model.gtm" "$work/out/images.raw" | tee "$work/inference.txt"
# The same frames give the same estimates through either library.
diff <(grep '^frame' "$work/full.txt") "$work/inference.txt"
[ "$(grep -c '^frame' "$work/inference.txt")" = 4 ]
grep -q '^DA-TEST PG@0: RMS' "$work/full.txt"
grep -q "^expected error: data set file '.*missing.h5' does not exist" "$work/full.txt"
grep -q '^eval PG@0: RMS' "$work/full.txt"
grep -q '^reproduce: wrote .* files, computed 1 runs' "$work/full.txt"
[ -f "$work/out/reproduce/results.json" ]

# A PNG of the model's size and a 640 x 480 one with the same frame pasted
# at (400, 300) on black: estimate_png finds the hand in both, at the box
# shifted by the offset, with the estimate of the raw frame.
/usr/bin/python3 - "$work/out/images.raw" "$work/out" <<'PY'
import struct, sys, zlib
raw, out = open(sys.argv[1], "rb").read(), sys.argv[2]
w, h = 16, 12
for line in open(out + "/size.txt"):
    w, h = map(int, line.split())
frame = raw[:w * h]
def png(path, width, height, pixels):
    rows = b"".join(b"\0" + pixels[y * width:(y + 1) * width] for y in range(height))
    chunk = lambda k, d: struct.pack(">I", len(d)) + k + d + struct.pack(">I", zlib.crc32(k + d) & 0xFFFFFFFF)
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
png(out + "/frame.png", w, h, frame)
big = bytearray(640 * 480)
for y in range(h):
    big[(300 + y) * 640 + 400:(300 + y) * 640 + 400 + w] = frame[y * w:(y + 1) * w]
png(out + "/large.png", 640, 480, bytes(big))
PY
"$work/build/estimate_png" "$work/out/model.gtm" "$work/out/frame.png" "$work/out/large.png" | tee "$work/png.txt"
grep -q "^model: .* classes PG WH, views 0$" "$work/png.txt"
grep -q "large.png: 640x480 pixels$" "$work/png.txt"
first=$(grep '^frame 0:' "$work/inference.txt" | sed 's/^frame 0: //')
[ "$(grep '^estimate 0:' "$work/png.txt" | sed 's/^estimate 0: //; s/, [0-9]* kernels.*//')" = "$first" ]
[ "$(grep '^estimate 1:' "$work/png.txt" | sed 's/^estimate 1: //; s/, [0-9]* kernels.*//')" = "$first" ]
read -r x0 y0 < <(sed -n 's/^estimate 0: .*hand at x \([0-9]*\) y \([0-9]*\),.*/\1 \2/p' "$work/png.txt")
read -r x1 y1 < <(sed -n 's/^estimate 1: .*hand at x \([0-9]*\) y \([0-9]*\),.*/\1 \2/p' "$work/png.txt")
[ "$((x1 - x0))" = 400 ] && [ "$((y1 - y0))" = 300 ] || { echo "the hand's box did not move with the frame"; exit 1; }

# Inference alone links none of HDF5, tinygltf or the renderer.
needed() { readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'; }
needed "$work/build/estimate_only" | tee "$work/needed.txt"
grep -q '^libgrasptune_inference.so' "$work/needed.txt"
if needed "$work/build/estimate_only" | grep -q '^libgrasptune\.so'; then echo "estimate_only links libgrasptune"; exit 1; fi
# (zlib comes only as libpng's own dependency.)
if ldd "$work/build/estimate_only" | grep -Eiq 'hdf5|tinygltf|libgrasptune\.so'; then
  echo "the inference-only program loads HDF5, tinygltf or libgrasptune:"; ldd "$work/build/estimate_only"; exit 1
fi
if needed "$prefix"/lib/libgrasptune_inference.so | grep -Eq 'hdf5|tinygltf|libz\.'; then
  echo "libgrasptune_inference.so links HDF5, tinygltf or zlib"; exit 1
fi
needed "$prefix"/lib/libgrasptune.so | grep -q hdf5  # and the full library does
if nm -D --defined-only "$prefix"/lib/libgrasptune_inference.so | grep -Eq 'Renderer|HandModel|ReadDataset'; then
  echo "libgrasptune_inference.so holds the renderer, hand or data set code"; exit 1
fi

# The installed CLI and Python module read the example's model.
"$prefix/bin/grasptune" info "$work/out/model.gtm" | grep -q "2 modules"
# ... and the example's data set, through the installed helper program of the
# isolated read (libexec/grasptune), found from bin/ and from the module.
"$prefix/bin/grasptune" stats "$work/out/small.h5" > /dev/null
if [ "$python" != none ]; then
  # (GT_PYTHON_PRELOAD: a sanitizer build's runtime, which python3 lacks.)
  LD_PRELOAD="${GT_PYTHON_PRELOAD:-}" ASAN_OPTIONS=detect_leaks=0 PYTHONPATH="$prefix/$python_dir" "$python" -c "
import grasptune as gt, numpy as np
m = gt.load_model('$work/out/model.gtm')
w, h = m.image_size
e = m.estimate(np.fromfile('$work/out/images.raw', np.uint8).reshape(-1, h, w))
print('python:', e.angles.shape, gt.__file__)
d = gt.load_dataset('$work/out/small.h5')
assert d.images.shape[0] > 0
assert gt.__file__.startswith('$prefix')
"
fi
echo "installed consumer: ok"
