"""The QMC kernels, weights, exact sums, prefixes, Kronecker prefixes,
updates, swaps and the random-cd optimiser (docs/qmc.md): against scipy
where scipy has the kernel, against exact fractions where it does not."""

from fractions import Fraction as F
import math

import numpy as np
import pytest
from scipy.stats import qmc

import ldcurves

NEW = ["L2", "S2", "periodic"]


def exact(x, method, alpha=2):
    """The published closed forms in exact fractions (the periodic scale
    rounded to a double, 1e-16 relative)."""
    pts = [[F(float(v)) for v in row] for row in x]
    n, d = len(pts), len(pts[0])

    def prod(vals):
        p = F(1)
        for v in vals:
            p *= v
        return p

    def s1(g):
        return sum(prod(g(a) for a in p) for p in pts)

    def s2(g):
        return sum(prod(g(a, b) for a, b in zip(p, q)) for p in pts for q in pts)

    if method == "L2":  # Morokoff and Caflisch 1994
        return F(1, 12) ** d - F(2, 2**d) / n * s1(lambda a: a * (1 - a)) + s2(lambda a, b: min(a, b) * (1 - max(a, b))) / n**2
    if method == "S2":  # Hickernell 1998
        return F(4, 3) ** d - F(2, n) * s1(lambda a: 1 + 2 * a - 2 * a * a) + 2**d * s2(lambda a, b: 1 - abs(a - b)) / n**2
    bern = {
        2: lambda t: t * t - t + F(1, 6),
        4: lambda t: t**4 - 2 * t**3 + t * t - F(1, 30),
        6: lambda t: t**6 - 3 * t**5 + F(5, 2) * t**4 - F(1, 2) * t * t + F(1, 42),
    }[alpha]
    c = F((-1) ** (alpha // 2 + 1) * (2 * math.pi) ** alpha / math.factorial(alpha))
    return -1 + s2(lambda a, b: 1 + c * bern((a - b) % 1)) / n**2


@pytest.mark.parametrize("method", NEW)
@pytest.mark.parametrize("d", [1, 2, 3])
def test_new_kernels_against_exact_fractions(method, d):
    x = np.random.default_rng(5 + d).integers(0, 1025, size=(20, d)) / 1024.0
    want = float(exact(x, method))
    got = ldcurves.discrepancy(x, method=method)
    # double-double constants, pair terms rounded once per factor: ~1e-15
    assert got == pytest.approx(want, rel=1e-12)
    assert ldcurves.discrepancy(x, method=method, exact=True) == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize("alpha", [4, 6])
def test_periodic_smoothness(alpha):
    x = np.random.default_rng(alpha).integers(0, 1025, size=(16, 2)) / 1024.0
    want = float(exact(x, "periodic", alpha))
    assert ldcurves.discrepancy(x, method="periodic", alpha=alpha) == pytest.approx(want, rel=1e-12)
    assert ldcurves.discrepancy(x, method=f"P{alpha}") == ldcurves.discrepancy(x, method="periodic", alpha=alpha)


@pytest.mark.parametrize("method", ["CD", "WD", "MD", "L2-star"])
def test_unit_product_weights_exact_and_prefix_against_scipy(method):
    x = qmc.Halton(d=3, seed=4).random(200)
    want = qmc.discrepancy(x, method=method)
    tol = dict(rel=1e-10, abs=1e-13)
    if method != "L2-star":  # L2-star's classical value is the full projection alone
        assert ldcurves.discrepancy(x, method=method, weights=[1, 1, 1]) == pytest.approx(want, **tol)
    assert ldcurves.discrepancy(x, method=method, exact=True) == pytest.approx(want, **tol)
    pre = ldcurves.discrepancy(x, method=method, prefix=True)
    assert pre.shape == (200,)
    for k in (1, 2, 50, 200):
        assert pre[k - 1] == pytest.approx(qmc.discrepancy(x[:k], method=method), **tol)


def test_weights_scale_the_projections():
    # CD with weights: Hickernell's weighted form, against exact fractions
    x = np.random.default_rng(2).integers(0, 1025, size=(15, 2)) / 1024.0
    g = [0.5, 2.0]
    pts = [[F(float(v)) for v in r] for r in x]
    h = F(1, 2)
    n = len(pts)
    c = (1 + F(g[0]) / 12) * (1 + F(g[1]) / 12)
    s1 = sum(
        math.prod(1 + F(gk) * h * (abs(a - h) - abs(a - h) ** 2) for a, gk in zip(p, g)) for p in pts
    )
    s2 = sum(
        math.prod(1 + F(gk) * h * (abs(a - h) + abs(b - h) - abs(a - b)) for a, b, gk in zip(p, q, g))
        for p in pts
        for q in pts
    )
    want = float(c - F(2, n) * s1 + s2 / n**2)
    assert ldcurves.discrepancy(x, method="CD", weights=g) == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(weights=[1.0, -1.0]), "entry 1"),
        (dict(weights=[1.0, float("nan")]), "NaN"),
        (dict(weights=[1.0]), "d = 2"),
        (dict(method="periodic", alpha=3), "2, 4 or 6"),
        (dict(method="XD"), "one of"),
        (dict(order_weights=[1.0, 1.0]), "order_weights needs weights"),
    ],
)
def test_bad_weights_and_alpha(kwargs, needle):
    x = np.full((4, 2), 0.25)
    with pytest.raises(ValueError, match=needle):
        ldcurves.discrepancy(x, **kwargs)


def test_kronecker_prefix_is_shift_free_and_non_negative():
    # QMCSoftware/qmcpy#612: randomly shifted Kronecker sets, d = 3, n = 32
    g = np.array([0.7548776662466927, 0.5698402909980532, 0.4301597090019468])
    pre = ldcurves.kronecker_discrepancy(g, 32)
    assert pre.shape == (32,) and (pre >= 0).all()
    rng = np.random.default_rng(7)
    for _ in range(20):
        x = (rng.random(3) + np.arange(32)[:, None] * g) % 1.0
        v = ldcurves.discrepancy(x, method="periodic")
        assert v >= 0 and v == pytest.approx(pre[-1], rel=1e-12)
    with pytest.raises(ValueError, match="shift-invariant"):
        ldcurves.kronecker_discrepancy(g, 32, method="CD")


@pytest.mark.parametrize("method", NEW + ["CD"])
def test_update_and_swap_against_recomputation(method):
    rng = np.random.default_rng(9)
    x = rng.random((60, 3))
    y = rng.random(3)
    w = [0.5, 1.0, 2.0]
    start = ldcurves.discrepancy(x, method=method, iterative=True, weights=w)
    got = ldcurves.update_discrepancy(y, x, start, method=method, weights=w)
    assert got == pytest.approx(ldcurves.discrepancy(np.vstack([x, y]), method=method, weights=w), rel=1e-12)
    now = ldcurves.discrepancy(x, method=method, weights=w)
    after = ldcurves.swap_update(x, 4, 9, 1, now, method=method, weights=w)
    z = x.copy()
    z[[4, 9], 1] = z[[9, 4], 1]
    assert after == pytest.approx(ldcurves.discrepancy(z, method=method, weights=w), rel=1e-12)


def test_optimize_lhs_keeps_the_hypercube_and_lowers_the_value():
    x = qmc.LatinHypercube(d=3, seed=1).random(64)
    before = ldcurves.discrepancy(x)
    y, v = ldcurves.optimize_lhs(x, seed=3)
    assert v < before and v == pytest.approx(ldcurves.discrepancy(y), rel=1e-12)
    for k in range(3):  # every column is a permutation of the original one
        assert np.array_equal(np.sort(y[:, k]), np.sort(x[:, k]))
    y2, v2 = ldcurves.optimize_lhs(x, method="periodic", seed=3)
    assert v2 < ldcurves.discrepancy(x, method="periodic")
