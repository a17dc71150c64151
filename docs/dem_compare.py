#!/usr/bin/env python3
"""Exact star discrepancy on one core, side by side with Wahlstrom's DEM code.

Writes the unscrambled Halton set (from the origin) of `n` points in `d`
coordinates as text, then runs DEM's `dem_discr` and `ldc discrepancy
--measure star --threads 1` on it alternately, `reps` times each, and
prints the minimum user times, their ratio and the run-by-run ratios
(docs/qmc.md section 10).

DEM: the `DEM/original` directory of the public `golden_ratio_nets`
repository, built with
    gcc -O3 -march=native -o dem_discr dem_main.c dem_discr.c bz_discr.c -lm

Usage: dem_compare.py DEM_BINARY LDC_BINARY D N [REPS]
"""
import os
import resource
import subprocess
import sys
import tempfile
from fractions import Fraction

PRIMES = [2, 3, 5, 7, 11, 13, 17, 19]


def radical_inverse(i, b):
    f, den = Fraction(0), 1
    while i > 0:
        den *= b
        i, r = divmod(i, b)
        f += Fraction(r, den)
    return float(f)


def user_time(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before


def main():
    dem, ldc, d, n = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    reps = int(sys.argv[5]) if len(sys.argv) > 5 else 5
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, f"halton_d{d}_n{n}.txt")
        with open(path, "w") as f:
            for i in range(n):
                f.write(" ".join(repr(radical_inverse(i, PRIMES[k])) for k in range(d)) + "\n")
        ours_cmd = [ldc, "discrepancy", "--input", path, "--measure", "star", "--threads", "1",
                    "--quiet", "--header", "no", "--budget", "inf"]
        t_dem, t_ours = [], []
        for _ in range(reps):
            t_dem.append(user_time([dem, str(d), str(n), path]))
            t_ours.append(user_time(ours_cmd))
    pairs = " ".join(f"{o / e:.2f}" for o, e in zip(t_ours, t_dem))
    print(f"d={d} n={n}: DEM {min(t_dem):.3f} s, ldc {min(t_ours):.3f} s, "
          f"ratio {min(t_ours) / min(t_dem):.3f}; run by run {pairs}")


if __name__ == "__main__":
    main()
