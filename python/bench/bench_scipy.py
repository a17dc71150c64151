"""ldcurves against scipy.stats.qmc from Python (not run by CI).

    python python/bench/bench_scipy.py [--quick] [--no-scipy]

Prints, with the load average (the numbers mean little on a loaded machine):
* the call overhead: ``ldcurves.discrepancy`` from Python against the same
  kernel timed inside Rust (``_ldcurves._kernel_seconds``) at n = 16384;
* the ratio to scipy single-threaded (``workers=1`` both) at n = 16384 for
  d = 2, 5, 10 and every method;
* L2-star in 2D at n = 10^6.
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
    print(f"load average at end: {os.getloadavg()}")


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
