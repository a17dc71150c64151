"""The L2 family against scipy.stats.qmc.discrepancy (exact closed forms in
both: agreement to rounding), and the errors."""

import numpy as np
import pytest
from scipy.stats import qmc

import ldcurves

METHODS = ["CD", "WD", "MD", "L2-star"]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("d", [1, 2, 3, 5, 10])
def test_matches_scipy(method, d):
    rng = np.random.default_rng(20261215 + d)
    x = rng.random((257, d))
    want = qmc.discrepancy(x, method=method)
    got = ldcurves.discrepancy(x, method=method)
    # scipy sums n^2 terms of size up to 1.5^d in plain floating point: its
    # own error reaches 5e-14 at n = 257, d = 1 (see the exact test below)
    assert got == pytest.approx(want, rel=1e-10, abs=1e-12 * 1.5**d)


def exact_cd(x):
    """Hickernell's centered discrepancy squared in exact rationals."""
    from fractions import Fraction as F

    pts = [[F(float(v)) for v in row] for row in x]
    n, d = len(pts), len(pts[0])
    h = F(1, 2)

    def prod(vals):
        p = F(1)
        for v in vals:
            p *= v
        return p

    s1 = sum(prod(1 + h * abs(a - h) - h * abs(a - h) ** 2 for a in p) for p in pts)
    s2 = sum(
        prod(1 + h * abs(a - h) + h * abs(b - h) - h * abs(a - b) for a, b in zip(p, q))
        for p in pts
        for q in pts
    )
    return F(13, 12) ** d - F(2, n) * s1 + s2 / (n * n)


@pytest.mark.parametrize("d", [1, 2, 3])
def test_centered_is_exact_to_rounding(d):
    x = np.random.default_rng(7 + d).random((60, d))
    want = float(exact_cd(x))
    assert ldcurves.discrepancy(x, method="CD") == pytest.approx(want, rel=1e-13, abs=1e-17)


@pytest.mark.parametrize("method", METHODS)
def test_workers_never_change_the_result(method):
    x = qmc.Halton(d=4, seed=3).random(3000)
    one = ldcurves.discrepancy(x, method=method, workers=1)
    for w in (2, 3, -1):
        assert ldcurves.discrepancy(x, method=method, workers=w) == one


def test_array_likes_and_orders():
    x = np.random.default_rng(1).random((100, 3))
    v = ldcurves.discrepancy(x)
    assert ldcurves.discrepancy(np.asfortranarray(x)) == v
    assert ldcurves.discrepancy(x.tolist()) == v
    assert ldcurves.discrepancy(x.astype(np.float32)) == pytest.approx(
        ldcurves.discrepancy(x.astype(np.float32).astype(np.float64))
    )
    assert ldcurves.discrepancy(x[::2]) == ldcurves.discrepancy(np.ascontiguousarray(x[::2]))


@pytest.mark.parametrize(
    "bad, needle",
    [
        (np.array([[0.1, 1.5]]), "outside"),
        (np.array([[0.1, np.nan]]), "non-finite"),
        (np.zeros((0, 2)), "at least one point"),
        (np.array([0.1, 0.2]), "2-D"),
    ],
)
def test_bad_input_is_a_value_error(bad, needle):
    with pytest.raises(ValueError, match=needle):
        ldcurves.discrepancy(bad)


def test_bad_method_and_workers():
    x = np.full((4, 2), 0.5)
    with pytest.raises(ValueError, match="one of"):
        ldcurves.discrepancy(x, method="XD")
    with pytest.raises(ValueError, match="workers"):
        ldcurves.discrepancy(x, workers=0)
