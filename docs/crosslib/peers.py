#!/usr/bin/env python3
"""The point sets of the cross-library table (docs/crosslib.md) and the
values scipy, QMCPy and DEM give for them.

Writes, next to this script:
  halton_d2.csv, halton_d5.csv   the unscrambled Halton set from the origin,
                                 1000 points: x_ik = phi_{p_k}(i), i = 0..999,
                                 p = 2, 3, 5, 7, 11, each the correctly
                                 rounded double (computed with fractions),
                                 printed by repr (read back bit for bit)
  values_scipy.csv               scipy.stats.qmc.discrepancy: CD, WD, MD, L2-star
  values_qmcpy.csv               QMCPy's shift-invariant kernel
                                 (qmcpy.KernelShiftInvar, smoothness a = alpha/2,
                                 unit lengthscales and scale): the periodic
                                 P_alpha as its mean kernel value minus 1
  values_dem.csv                 exact star discrepancy by Wahlstrom's DEM
                                 (only if its binary is given)

Each values file has rows `kernel,d,form,value` (`form`: squared, root or
sup, the form the library returns), after a `#` line naming the library and
version. `cargo xtask verify` (section crosslib) reads them beside our own
values and writes docs/crosslib.md.

DEM: the `DEM/original` directory of the public `golden_ratio_nets`
repository, built with
    gcc -O3 -march=native -o dem_discr dem_main.c dem_discr.c bz_discr.c -lm

Usage: peers.py [DEM_BINARY]   (needs numpy, scipy, qmcpy)
"""
import os
import subprocess
import sys

import numpy as np
import qmcpy
import scipy
from scipy.stats import qmc

HERE = os.path.dirname(os.path.abspath(__file__))
# the same radical inverse as the DEM timings' sets (docs/dem_compare.py)
sys.path.insert(0, os.path.dirname(HERE))
from dem_compare import PRIMES, radical_inverse  # noqa: E402

N = 1000
DIMS = [2, 5]


def halton(n, d):
    return [[radical_inverse(i, PRIMES[k]) for k in range(d)] for i in range(n)]


def write_values(name, library, rows):
    with open(os.path.join(HERE, f"values_{name}.csv"), "w") as f:
        f.write(f"# {library}\n")
        for kernel, d, form, value in rows:
            f.write(f"{kernel},{d},{form},{value!r}\n")


def periodic_qmcpy(x, alpha):
    d = x.shape[1]
    k = qmcpy.KernelShiftInvar(d, alpha=alpha // 2, lengthscales=1.0, scale=1.0)
    gram = np.asarray(k(x[:, None, :], x[None, :, :]))
    return float(gram.mean() - 1.0)


def dem_value(dem, path, d):
    out = subprocess.run([dem, str(d), str(N), path], capture_output=True, text=True,
                         check=True).stdout
    # DEM prints "... discrepancy: VALUE" on its last non-empty line
    return float(out.strip().split()[-1])


def main():
    dem = sys.argv[1] if len(sys.argv) > 1 else None
    scipy_rows, qmcpy_rows, dem_rows = [], [], []
    for d in DIMS:
        pts = halton(N, d)
        path = os.path.join(HERE, f"halton_d{d}.csv")
        with open(path, "w") as f:
            for p in pts:
                f.write(",".join(repr(v) for v in p) + "\n")
        x = np.loadtxt(path, delimiter=",")
        assert x.tolist() == pts, "the file reads back bit for bit"
        for method in ["CD", "WD", "MD", "L2-star"]:
            form = "root" if method == "L2-star" else "squared"
            scipy_rows.append((method, d, form, float(qmc.discrepancy(x, method=method))))
        for alpha in [2, 4, 6]:
            qmcpy_rows.append((f"P{alpha}", d, "squared", periodic_qmcpy(x, alpha)))
        if dem:
            txt = os.path.join(HERE, f".dem_d{d}.txt")
            with open(txt, "w") as f:
                for p in pts:
                    f.write(" ".join(repr(v) for v in p) + "\n")
            dem_rows.append(("star", d, "sup", dem_value(dem, txt, d)))
            os.remove(txt)
    write_values("scipy", f"scipy {scipy.__version__}", scipy_rows)
    write_values("qmcpy", f"QMCPy {qmcpy.__version__}", qmcpy_rows)
    if dem:
        write_values("dem", "DEM (golden_ratio_nets DEM/original, gcc -O3 -march=native)",
                     dem_rows)


if __name__ == "__main__":
    main()
