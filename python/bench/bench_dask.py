"""ldcurves.dask against the in-memory call on this machine (docs/qmc.md
section 3): a LocalCluster of 2 worker processes of one thread each
against the in-memory call on 2 threads, same bits.

    python python/bench/bench_dask.py [N_CD] [N_STAR]

N_CD (default 100000) points in d = 5 for the CD discrepancy (exact
partials, as the dask route uses); N_STAR (default 4000) points in d = 5
for the star bounds at gap 0.02 (dask: 8 slabs). Prints wall-clock times
and their ratio; the machine's load average beside them.
"""

import os
import sys
import time

import numpy as np
import dask.array as da
from dask.distributed import Client, LocalCluster

import ldcurves
import ldcurves.dask as ldask


def timed(f):
    t = time.perf_counter()
    v = f()
    return v, time.perf_counter() - t


def main():
    n_cd = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    n_star = int(sys.argv[2]) if len(sys.argv) > 2 else 4000
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(cluster)
    print(f"load average before: {os.getloadavg()}")
    x = np.random.default_rng(1).random((n_cd, 5))
    mem, t_mem = timed(lambda: ldcurves.discrepancy(x, method="CD", exact=True, workers=2))
    xd = da.from_array(x, chunks=(n_cd // 8, 5)).persist()
    got, t_dask = timed(lambda: ldask.discrepancy(xd, method="CD"))
    print(f"CD n = {n_cd}, d = 5: in memory {t_mem:.2f} s, dask {t_dask:.2f} s "
          f"(ratio {t_dask / t_mem:.2f}; same bits: {got == mem})")
    y = np.random.default_rng(2).random((n_star, 5))
    b_mem, s_mem = timed(lambda: ldcurves.star_discrepancy(y, method="bounds", gap=0.02, workers=2))
    yd = da.from_array(y, chunks=(n_star // 4, 5)).persist()
    b_dask, s_dask = timed(lambda: ldask.star_bounds(yd, gap=0.02, parts=8))
    print(f"star bounds n = {n_star}, d = 5, gap 0.02: in memory {s_mem:.2f} s "
          f"[{b_mem.lower:.5f}, {b_mem.upper:.5f}], dask (8 slabs) {s_dask:.2f} s "
          f"[{b_dask.lower:.5f}, {b_dask.upper:.5f}] (ratio {s_dask / s_mem:.2f})")
    print(f"load average after: {os.getloadavg()}")
    client.close()
    cluster.close()


if __name__ == "__main__":
    main()
