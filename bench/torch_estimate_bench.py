#!/usr/bin/python3
"""The estimation pipeline of BM_Estimate in PyTorch, for a side-by-side
comparison: 18 modules (MDN 30 -> 9 tanh -> K=10 kernels x (2 + 16), forward
MLP 16 -> 9 tanh -> 30), PCA projection of 135x98 uint8 images to D=30, the
most-probable-kernel mean per module, the forward error, argmin selection.
Two threads, batched (1024) and one image at a time. Skips if torch is absent.

Usage: /usr/bin/python3 bench/torch_estimate_bench.py
"""
import sys
import time

try:
    import torch
except ImportError:
    print("torch_estimate_bench: PyTorch not installed (Debian: python3-torch); skipped")
    sys.exit(0)

P, D, H, K, L, NDOF, M = 135 * 98, 30, 9, 10, 9, 16, 18
torch.set_num_threads(2)
g = torch.Generator().manual_seed(1)
basis = torch.randn(P, D, generator=g) / 255.0
offset = torch.randn(D, generator=g)
w1 = torch.randn(M, D, H, generator=g)
b1 = torch.randn(M, 1, H, generator=g)
wl = torch.randn(M, H, K, generator=g)
bl = torch.randn(M, 1, K, generator=g)
wm = torch.randn(M, H, K * NDOF, generator=g)
bm = torch.randn(M, 1, K * NDOF, generator=g)
f1 = torch.randn(M, NDOF, L, generator=g)
c1 = torch.randn(M, 1, L, generator=g)
f2 = torch.randn(M, L, D, generator=g)
c2 = torch.randn(M, 1, D, generator=g)


@torch.inference_mode()
def estimate(images_u8):
    x = images_u8.to(torch.float32) @ basis - offset  # N x D
    xm = x.unsqueeze(0).expand(M, -1, -1)  # M x N x D
    h = torch.tanh(torch.baddbmm(b1, xm, w1))
    best = torch.baddbmm(bl, h, wl).argmax(-1)  # M x N
    means = torch.baddbmm(bm, h, wm).view(M, -1, K, NDOF)
    t = torch.gather(means, 2, best[..., None, None].expand(-1, -1, 1, NDOF)).squeeze(2)  # M x N x 16
    back = torch.baddbmm(c2, torch.tanh(torch.baddbmm(c1, t, f1)), f2)
    err = ((back - xm) ** 2).sum(-1)  # M x N
    sel = err.argmin(0)
    return t[sel, torch.arange(t.shape[1])], sel


def bench(batch, seconds=2.0):
    images = torch.randint(0, 256, (batch, P), dtype=torch.uint8, generator=g)
    estimate(images)
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        estimate(images)
        n += batch
    return n / (time.perf_counter() - t0)


print(f"torch {torch.__version__}, 2 threads")
print(f"torch_estimate batched (1024): {bench(1024):,.0f} images/s")
print(f"torch_estimate single:         {bench(1):,.0f} images/s")
