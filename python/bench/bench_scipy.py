"""ldcurves against scipy.stats.qmc from Python (not run by CI).

    python python/bench/bench_scipy.py [--quick] [--no-scipy]

Prints, with the load average (the numbers mean little on a loaded machine):
* the call overhead: ``ldcurves.discrepancy`` from Python against the same
  kernel timed inside Rust (``_ldcurves._kernel_seconds``) at n = 16384;
* the ratio to scipy single-threaded (``workers=1`` both) at n = 16384 for
  d = 2, 5, 10 and every method;
* L2-star in 2D at n = 10^6;
* Latin-hypercube optimisation: ``ldcurves.optimize_lhs`` against scipy's
  ``LatinHypercube(optimization="random-cd")`` on the same starting
  design (the same moves, scipy's defaults), time and final CD.
"""

import os
import sys
import time

import numpy as np
from scipy.stats import qmc

import ldcurves
from ldcurves import _ldcurves

METHODS = ["CD", "WD", "MD", "L2-star"]


def best_of(f, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def main():
    quick = "--quick" in sys.argv
    n = 4096 if quick else 16384
    print(f"load average at start: {os.getloadavg()}")
    rng = np.random.default_rng(1)

    print(f"\ncall overhead at n = {n} (best of 5, interleaved; wall: the Python call against the kernel")
    print("timed inside Rust; CPU: process time of the call against that of the bare kernel call)")
    for d in (2, 5, 10):
        x = rng.random((n, d))
        for m in METHODS:
            py = rust = py_cpu = rust_cpu = float("inf")
            for _ in range(5):
                t, c = time.perf_counter(), time.process_time()
                ldcurves.discrepancy(x, method=m)
                py, py_cpu = min(py, time.perf_counter() - t), min(py_cpu, time.process_time() - c)
                c = time.process_time()
                k = _ldcurves._kernel_seconds(x, m, 1)
                rust, rust_cpu = min(rust, k), min(rust_cpu, time.process_time() - c)
            print(
                f"  d={d:2d} {m:8s} python {py * 1e3:9.3f} ms  kernel {rust * 1e3:9.3f} ms  "
                f"overhead wall {100 * (py - rust) / rust:6.2f} %  CPU {100 * (py_cpu - rust_cpu) / rust_cpu:6.2f} %"
            )

    if "--no-scipy" in sys.argv:
        pass
    else:
        scipy_ratios(rng, n)

    big = 100_000 if quick else 1_000_000
    x = rng.random((big, 2))
    t = best_of(lambda: ldcurves.discrepancy(x, method="L2-star"), 3)
    c = time.process_time()
    ldcurves.discrepancy(x, method="L2-star")
    cpu = time.process_time() - c
    print(f"\nL2-star 2D n = {big}: {t:.3f} s wall (best of 3, workers = 1), {cpu:.3f} s CPU")
    if "--no-scipy" not in sys.argv:
        lhs_ratios()
    print(f"load average at end: {os.getloadavg()}")


def lhs_ratios():
    from scipy.stats._qmc import _random_cd

    print("\nrandom-cd Latin-hypercube optimisation (scipy's defaults: 100 without change, 10000 at most)")
    for n, d in ((100, 2), (200, 5), (1000, 5)):
        x = qmc.LatinHypercube(d=d, seed=1).random(n)
        t = time.perf_counter()
        y = _random_cd(x.copy(), n_iters=10000, n_nochange=100, rng=np.random.default_rng(2))
        theirs = time.perf_counter() - t
        t = time.perf_counter()
        z, v = ldcurves.optimize_lhs(x, seed=2)
        ours = time.perf_counter() - t
        print(
            f"  n={n:5d} d={d:2d} scipy {theirs:7.3f} s CD {qmc.discrepancy(y):.6e}   "
            f"ldcurves {ours * 1e3:8.2f} ms CD {v:.6e}   ratio {theirs / ours:7.1f}x"
        )


def scipy_ratios(rng, n):
    print(f"\nratio to scipy at n = {n}, workers = 1 (best of 3 for ldcurves, 1 run of scipy)")
    for d in (2, 5, 10):
        x = rng.random((n, d))
        for m in METHODS:
            ours = best_of(lambda: ldcurves.discrepancy(x, method=m, workers=1), 3)
            theirs = best_of(lambda: qmc.discrepancy(x, method=m, workers=1), 1)
            print(f"  d={d:2d} {m:8s} scipy {theirs:8.3f} s  ldcurves {ours * 1e3:9.3f} ms  ratio {theirs / ours:9.1f}x")


if __name__ == "__main__":
    main()
