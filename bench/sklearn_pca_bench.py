#!/usr/bin/python3
"""scikit-learn peer of BM_PcaFit (bench/nn_bench.cpp): PCA(30,
svd_solver="randomized") of 2,000 images of 135 x 98 pixels (float32), built
the same way (60 sinusoid patterns with weights ~ N(0, 1/(1+k)^2), scaled by
0.1 around 0.5, plus N(0, 0.01^2) pixel noise; numpy's generator, so not the
same numbers). Prints one JSON line with the median fit time over REPS fits.

Run with 2 threads, OpenBLAS left to choose its own kernels:
  OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 /usr/bin/python3 bench/sklearn_pca_bench.py
(needs python3-sklearn and OpenBLAS: `GRASPTUNE_WITH_SKLEARN=1 make setup`)."""
import json
import os
import platform
import statistics
import time

import numpy as np
import sklearn
from sklearn.decomposition import PCA

W, H, N, PATTERNS, COMPONENTS = 135, 98, 2000, 60, 30


def images(rng):
    x = np.arange(W) / W * 6.28
    y = np.arange(H) / H * 6.28
    patterns = np.empty((PATTERNS, H * W), dtype=np.float32)
    for k in range(PATTERNS):
        fx, fy, ph = rng.uniform(0.5, 6), rng.uniform(0.5, 6), rng.uniform(0, 6.28)
        patterns[k] = (np.cos(fy * y)[:, None] * np.sin(fx * x + ph)[None, :]).ravel()
    c = (rng.standard_normal((N, PATTERNS)) / (1 + np.arange(PATTERNS))).astype(np.float32)
    out = (c @ patterns) * np.float32(0.1) + np.float32(0.5)
    out += (0.01 * rng.standard_normal((N, H * W))).astype(np.float32)
    return out


def main():
    x = images(np.random.default_rng(3))
    reps = int(os.environ.get("REPS", "5"))
    PCA(COMPONENTS, svd_solver="randomized", random_state=0).fit(x)  # warm-up
    times = []
    for _ in range(reps):
        start = time.perf_counter()
        pca = PCA(COMPONENTS, svd_solver="randomized", random_state=0).fit(x)
        times.append(time.perf_counter() - start)
    print(json.dumps(dict(benchmark="sklearn PCA(30, randomized)", n=N, pixels=W * H,
                          median_s=statistics.median(times), all_s=times,
                          evr_sum=float(pca.explained_variance_ratio_.sum()),
                          sklearn=sklearn.__version__, numpy=np.__version__,
                          machine=platform.processor() or platform.machine(),
                          load=float(open("/proc/loadavg").read().split()[0]))))


if __name__ == "__main__":
    main()
