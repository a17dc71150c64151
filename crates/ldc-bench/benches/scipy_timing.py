"""Time scipy.stats.qmc.discrepancy on the benchmark sets of benches/discrepancy.rs.

Run from the bench machine right after `cargo bench -p ldc-bench --bench discrepancy` (same
load), e.g. `python3 crates/ldc-bench/benches/scipy_timing.py`.
Prints one line per (method, d): best of 3 wall times, single-threaded
(workers=1), on the first 16384 unscrambled Halton points.
"""
import sys
import time

import numpy as np
from scipy.stats import qmc

N = 16384
for d in (2, 5, 10):
    x = qmc.Halton(d=d, scramble=False).random(N)
    for method in ("L2-star", "CD", "WD", "MD"):
        best = float("inf")
        for _ in range(3 if d < 10 else 1):
            t0 = time.perf_counter()
            v = qmc.discrepancy(x, method=method, workers=1)
            best = min(best, time.perf_counter() - t0)
        print(f"scipy {method:8s} d={d:2d} n={N}: {best:.4f} s  value={v!r}", flush=True)
if "--million" in sys.argv:
    print("scipy L2-star d=2 n=1e6 is O(n^2): not run (about 20 minutes)")
