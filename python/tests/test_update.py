"""update_discrepancy: scipy's for CD (same formula, same contract), and for
every method the value of the extended set."""

import numpy as np
import pytest
from scipy.stats import qmc

import ldcurves

METHODS = ["CD", "WD", "MD", "L2-star"]


@pytest.mark.parametrize("d", [1, 2, 5])
def test_centered_update_matches_scipy(d):
    rng = np.random.default_rng(11 + d)
    x = rng.random((200, d))
    y = rng.random(d)
    start = qmc.discrepancy(x, iterative=True)
    want = qmc.update_discrepancy(y, x, start)
    assert ldcurves.update_discrepancy(y, x, start) == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("d", [1, 2, 3, 5])
def test_iterative_matches_scipy(method, d):
    x = np.random.default_rng(3 + d).random((150, d))
    want = qmc.discrepancy(x, iterative=True, method=method)
    got = ldcurves.discrepancy(x, iterative=True, method=method)
    assert got == pytest.approx(want, rel=1e-10, abs=1e-13 * 1.5**d)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("d", [1, 2, 3, 5, 10])
def test_update_is_the_value_of_the_extended_set(method, d):
    rng = np.random.default_rng(100 + d)
    x = rng.random((300, d))
    y = rng.random(d)
    start = ldcurves.discrepancy(x, iterative=True, method=method)
    got = ldcurves.update_discrepancy(y, x, start, method=method)
    want = ldcurves.discrepancy(np.vstack([x, y]), method=method)
    assert got == pytest.approx(want, rel=1e-12)


def test_update_chain_builds_a_sample():
    """Adding points one at a time, as scipy's LHS optimiser does."""
    x = qmc.Halton(d=3, seed=5).random(64)
    for k in range(8, 64):
        start = ldcurves.discrepancy(x[:k], iterative=True, method="MD")
        got = ldcurves.update_discrepancy(x[k], x[:k], start, method="MD")
        assert got == pytest.approx(ldcurves.discrepancy(x[: k + 1], method="MD"), rel=1e-12)


def test_update_errors():
    x = np.full((4, 2), 0.25)
    with pytest.raises(ValueError, match="point 4 has 3 coordinates, expected 2"):
        ldcurves.update_discrepancy([0.5, 0.5, 0.5], x, 0.1)
    with pytest.raises(ValueError, match="outside the unit cube"):
        ldcurves.update_discrepancy([0.5, 1.5], x, 0.1)
    with pytest.raises(ValueError, match="non-finite"):
        ldcurves.update_discrepancy([np.nan, 0.5], x, 0.1)
    with pytest.raises(ValueError, match="1-D"):
        ldcurves.update_discrepancy([[0.5, 0.5]], x, 0.1)
    with pytest.raises(ValueError, match="one of"):
        ldcurves.update_discrepancy([0.5, 0.5], x, 0.1, method="XD")
