#!/usr/bin/env python3
"""The exact D^2 of every L2 kernel of the cross-library table
(docs/crosslib.md) for its two point sets, in rational arithmetic.

Every coordinate is a double, hence a dyadic rational, and every kernel's
closed form (docs/qmc.md table 1 and eq. (1) with unit product weights; the
classical L2-star and unanchored forms of Warnock and of Morokoff and
Caflisch) has rational coefficients, so the double sum is a rational number
computed here without rounding. The periodic kernels' scale
s_alpha = (-1)^(alpha/2+1) (2 pi)^alpha / alpha! is irrational; it is taken
as a dyadic rational within 2^-200 of its value (pi to 60 digits), which
moves D^2 by less than 1e-50.

Writes values_exact.csv next to this script: rows `kernel,d,squared,value`,
the value the double nearest to the exact D^2 (correct rounding of the
rational). Takes about thirteen minutes on two cores.

Usage: exact.py
"""
import math
import os
from decimal import Decimal, getcontext
from fractions import Fraction as F
from multiprocessing import Pool

HERE = os.path.dirname(os.path.abspath(__file__))
PI60 = "3.14159265358979323846264338327950288419716939937510582097494459"
HALF = F(1, 2)


def periodic_scale(alpha):
    getcontext().prec = 80
    s = (2 * Decimal(PI60)) ** alpha
    for k in range(2, alpha + 1):
        s /= k
    s = F(s)
    dyadic = F(round(s * 2**200), 2**200)
    return dyadic if (alpha // 2) % 2 == 1 else -dyadic


def bernoulli(alpha, t):
    if alpha == 2:
        return t * t - t + F(1, 6)
    if alpha == 4:
        return t**4 - 2 * t**3 + t * t - F(1, 30)
    return t**6 - 3 * t**5 + F(5, 2) * t**4 - HALF * t * t + F(1, 42)


def kernel(name):
    """(constant c, single factor p(x), pair factor q(x, y)) of one
    coordinate, D^2 = c^d - (2/n) sum_i prod p + (1/n^2) sum_ij prod q."""
    z = lambda x: abs(x - HALF)
    if name == "L2-star":
        return F(1, 3), lambda x: (1 - x * x) / 2, lambda x, y: 1 - max(x, y)
    if name == "M2":
        return F(4, 3), lambda x: 1 + (1 - x * x) / 2, lambda x, y: 2 - max(x, y)
    if name == "CD":
        return (F(13, 12), lambda x: 1 + (z(x) - z(x) ** 2) / 2,
                lambda x, y: 1 + (z(x) + z(y) - abs(x - y)) / 2)
    if name == "WD":
        return (F(4, 3), lambda x: F(4, 3),
                lambda x, y: F(3, 2) - abs(x - y) + (x - y) ** 2)
    if name == "MD":
        return (F(19, 12), lambda x: F(5, 3) - z(x) / 4 - z(x) ** 2 / 4,
                lambda x, y: F(15, 8) - z(x) / 4 - z(y) / 4 - F(3, 4) * abs(x - y)
                + (x - y) ** 2 / 2)
    if name == "L2":
        return F(1, 12), lambda x: x * (1 - x) / 2, lambda x, y: min(x, y) * (1 - max(x, y))
    if name == "S2":
        return F(4, 3), lambda x: 1 + 2 * x * (1 - x), lambda x, y: 2 - 2 * abs(x - y)
    alpha = int(name[1:])
    s = periodic_scale(alpha)
    return (F(1), lambda x: F(1),
            lambda x, y: 1 + s * bernoulli(alpha, (x - y) - math.floor(x - y)))


def read(d):
    with open(os.path.join(HERE, f"halton_d{d}.csv")) as f:
        return [[F(float(v)) for v in line.split(",")] for line in f]


def exact(task):
    name, d = task
    x = read(d)
    n = len(x)
    c, p, q = kernel(name)
    s1 = F(0)
    for xi in x:
        t = F(1)
        for v in xi:
            t *= p(v)
        s1 += t
    # the pair sum by rows, each row's factor tables first
    s2 = F(0)
    for xi in x:
        for xj in x:
            t = F(1)
            for a, b in zip(xi, xj):
                t *= q(a, b)
            s2 += t
    return name, d, float(c**d - 2 * s1 / n + s2 / (n * n))


def main():
    names = ["CD", "WD", "MD", "L2-star", "M2", "L2", "S2", "P2", "P4", "P6"]
    tasks = [(k, d) for d in [2, 5] for k in names]
    with Pool(2) as pool:
        rows = pool.map(exact, tasks, chunksize=1)
    with open(os.path.join(HERE, "values_exact.csv"), "w") as f:
        f.write("# exact rational arithmetic (docs/crosslib/exact.py)\n")
        for name, d, v in rows:
            f.write(f"{name},{d},squared,{v!r}\n")


if __name__ == "__main__":
    main()
