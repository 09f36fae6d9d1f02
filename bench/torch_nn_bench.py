#!/usr/bin/python3
"""PyTorch peer of bench/nn_bench.cpp: one full-batch loss + gradient of the
same MDN (N=2000, D=30, H=9, K=10, Ndof=16) and MLP (16 -> 9 tanh -> 30,
N=2000), on CPU with 2 threads, in PyTorch's default float32 (what a user
runs) or, with --float64, in double precision like ours.

Run: /usr/bin/python3 bench/torch_nn_bench.py [--float64]  (needs python3-torch)."""
import math
import sys
import time

import torch

torch.set_num_threads(2)
torch.manual_seed(1)
DTYPE = torch.float64 if "--float64" in sys.argv[1:] else torch.float32


def timeit(fn, min_seconds=1.0):
    for _ in range(20):
        fn()
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < min_seconds:
        fn()
        n += 1
    return (time.perf_counter() - start) / n


def mdn_case(n=2000, d=30, h=9, k=10, dof=16, floor=1e-3):
    x, t = torch.randn(n, d, dtype=DTYPE), torch.randn(n, dof, dtype=DTYPE)
    l1 = torch.nn.Linear(d, h).to(DTYPE)
    l2 = torch.nn.Linear(h, k * (2 + dof)).to(DTYPE)
    params = list(l1.parameters()) + list(l2.parameters())

    def step():
        for p in params:
            p.grad = None
        y = l2(torch.tanh(l1(x)))
        log_c = torch.log_softmax(y[:, :k], dim=1)
        sigma = torch.exp(y[:, k:2 * k]) + floor
        mu = y[:, 2 * k:].reshape(n, k, dof)
        r2 = ((mu - t[:, None, :]) ** 2).sum(dim=2)
        log_phi = -dof * torch.log(sigma) - 0.5 * dof * math.log(2 * math.pi) - 0.5 * r2 / sigma ** 2
        loss = -torch.logsumexp(log_c + log_phi, dim=1).sum()
        loss.backward()
        return loss

    return step


def mlp_case(n=2000, sizes=(16, 9, 30)):
    x, t = torch.randn(n, sizes[0], dtype=DTYPE), torch.randn(n, sizes[-1], dtype=DTYPE)
    net = torch.nn.Sequential(torch.nn.Linear(sizes[0], sizes[1]), torch.nn.Tanh(),
                              torch.nn.Linear(sizes[1], sizes[2])).to(DTYPE)

    def step():
        net.zero_grad(set_to_none=True)
        loss = 0.5 * ((net(x) - t) ** 2).sum()
        loss.backward()
        return loss

    return step


if __name__ == "__main__":
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, {str(DTYPE).replace('torch.', '')}")
    for name, case in (("MdnEpoch", mdn_case()), ("MlpEpoch", mlp_case())):
        print(f"torch_{name}: {timeit(case) * 1e6:.0f} us per loss+gradient")
