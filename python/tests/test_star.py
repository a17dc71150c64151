"""Star discrepancy of point sets and of curves, the ergodic metric:
brute force in Python, closed forms, and the errors."""

import itertools

import numpy as np
import pytest
from scipy.stats import qmc

import ldcurves


def brute_star(x):
    """sup_r |#[0, r)/n - vol[0, r)| over the critical grid (paper eq. 1):
    open boxes with corners in {x_ik} u {1}, closed boxes with corners in
    {x_ik}."""
    n, d = x.shape
    best = 0.0
    grids = [np.unique(np.append(x[:, k], 1.0)) for k in range(d)]
    for r in itertools.product(*grids):
        r = np.array(r)
        vol = np.prod(r)
        open_count = np.sum(np.all(x < r, axis=1))
        closed_count = np.sum(np.all(x <= r, axis=1))
        best = max(best, vol - open_count / n, closed_count / n - vol)
    return best


@pytest.mark.parametrize("d, n", [(1, 30), (2, 20), (3, 12), (4, 7)])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_exact_is_the_brute_force(d, n, seed):
    x = np.random.default_rng(seed * 10 + d).random((n, d))
    want = brute_star(x)
    r = ldcurves.star_discrepancy(x, method="exact")
    assert r.exact and r.method == ("exact-sweep-2d" if d == 2 else "exact")
    assert r.lower == pytest.approx(want, abs=1e-14)
    assert r.upper == r.lower
    auto = ldcurves.star_discrepancy(x)
    assert auto.exact and auto.lower == pytest.approx(want, abs=1e-14)
    # the box attains the value
    b = r.box
    assert b.local == pytest.approx(r.lower, abs=1e-14)
    assert b.volume == pytest.approx(np.prod(b.corner), rel=1e-14)
    inside = np.all(x < b.corner, axis=1) if b.kind == "open" else np.all(x <= b.corner, axis=1)
    assert b.count == int(np.sum(inside))


@pytest.mark.parametrize("d", [2, 3])
def test_bounds_and_heuristic_bracket_the_value(d):
    x = np.random.default_rng(40 + d).random((14, d))
    want = brute_star(x)
    b = ldcurves.star_discrepancy(x, method="bounds", gap=1e-3)
    assert not b.exact and b.method == "bounds"
    assert b.lower - 1e-15 <= want <= b.upper + 1e-15
    assert b.upper - b.lower <= 1e-3 + 1e-12
    h = ldcurves.star_discrepancy(x, method="heuristic")
    assert h.upper == 1.0 and h.lower <= want + 1e-15


def test_an_expired_budget_returns_bounds():
    x = qmc.Halton(d=6, seed=1).random(3000)
    r = ldcurves.star_discrepancy(x, method="exact", time_budget=1e-3)
    assert not r.exact
    # how far 1 ms gets depends on the build and the machine: only the
    # bracket is certain
    assert 0.0 <= r.lower <= r.upper <= 1.0
    b = ldcurves.star_discrepancy(x, method="bounds", gap=1e-6, time_budget=1e-2)
    assert not b.exact and b.lower <= b.upper


def test_workers_never_change_the_result():
    x = qmc.Halton(d=3, seed=2).random(400)
    one = ldcurves.star_discrepancy(x, method="exact", workers=1)
    two = ldcurves.star_discrepancy(x, method="exact", workers=2)
    assert one.lower == two.lower and np.array_equal(one.box.corner, two.box.corner)
    b1 = ldcurves.star_discrepancy(x[:100], method="bounds", gap=1e-3, workers=1)
    b2 = ldcurves.star_discrepancy(x[:100], method="bounds", gap=1e-3, workers=2)
    assert (b1.lower, b1.upper) == (b2.lower, b2.upper)


def test_star_errors():
    with pytest.raises(ValueError, match="outside the unit cube"):
        ldcurves.star_discrepancy([[0.5, 1.5]])
    with pytest.raises(ValueError, match="one of"):
        ldcurves.star_discrepancy([[0.5, 0.5]], method="fast")
    with pytest.raises(ValueError, match="gap"):
        ldcurves.star_discrepancy([[0.5, 0.5]], gap=-1.0)
    with pytest.raises(ValueError, match="budget"):
        ldcurves.star_discrepancy([[0.5, 0.5]], time_budget=-1.0)
    with pytest.raises(ValueError, match="budget"):
        ldcurves.star_discrepancy([[0.5, 0.5]], time_budget=float("nan"))


def test_a_zero_budget_returns_bounds_not_an_error():
    x = np.random.default_rng(5).random((300, 4))
    b = ldcurves.star_discrepancy(x, method="bounds", gap=1e-6, time_budget=0.0)
    assert not b.exact and 0.0 <= b.lower <= b.upper <= 1.0


def test_curve_diagonal_of_the_square_is_a_quarter():
    r = ldcurves.curve_discrepancy([0.0, np.sqrt(2.0)], [[0.0, 0.0], [1.0, 1.0]])
    assert r.exact and r.lower == pytest.approx(0.25, abs=1e-15) and r.upper == r.lower


def test_curve_jump_two_horizontal_segments():
    """Segments y = 0.1 and y = 0.7 joined by a jump: D* = sup_y |#(heights
    <= y)/2 - y| = 0.4 (just below y = 0.7 with x = 1)."""
    s = [0.0, 1.0, 1.0, 2.0]
    pts = [[0.0, 0.1], [1.0, 0.1], [0.0, 0.7], [1.0, 0.7]]
    r = ldcurves.curve_discrepancy(s, pts)
    assert r.exact and r.lower == pytest.approx(0.4, abs=1e-14)
    # without the jump the connecting segment changes the value
    joined = ldcurves.curve_discrepancy([0.0, 1.0, 2.0, 3.0], pts)
    assert abs(joined.lower - 0.4) > 1e-3


def test_curve_diagonal_of_the_cube():
    """D* of the diagonal t (1, 1, 1): sup_r (r - r^3) = 2 / (3 sqrt 3)."""
    want = 2.0 / (3.0 * np.sqrt(3.0))
    r = ldcurves.curve_discrepancy([0.0, np.sqrt(3.0)], [[0, 0, 0], [1, 1, 1]], gap=1e-4)
    assert r.lower - 1e-12 <= want <= r.upper + 1e-12
    assert r.upper - r.lower <= 1e-4 + 1e-12


def test_curve_extreme_of_a_segment_is_one():
    r = ldcurves.curve_discrepancy([0.0, 1.0], [[0.0, 0.3], [1.0, 0.3]], measure="extreme")
    assert r.upper == pytest.approx(1.0, abs=1e-9) and r.lower == pytest.approx(1.0, abs=1e-6)


def test_curve_of_a_cube_curve_polyline():
    c = ldcurves.CubeCurve(2, kind="A")
    s, p = c.polyline(30.0)
    assert np.any(np.diff(s) == 0.0)  # class A jumps
    r = ldcurves.curve_discrepancy(s, p)
    assert r.exact and 0.0 < r.lower < 0.1


def test_curve_errors():
    with pytest.raises(ValueError, match="one arc length per row"):
        ldcurves.curve_discrepancy([0.0], [[0.0, 0.0], [1.0, 1.0]])
    with pytest.raises(ValueError, match="non-decreasing"):
        ldcurves.curve_discrepancy([1.0, 0.0], [[0.0, 0.0], [1.0, 1.0]])
    with pytest.raises(ValueError, match="outside the unit cube"):
        ldcurves.curve_discrepancy([0.0, 1.0], [[0.0, 0.0], [1.0, 2.0]])
    with pytest.raises(ValueError, match="zero total length"):
        ldcurves.curve_discrepancy([0.0, 0.0], [[0.5, 0.5], [0.5, 0.5]])
    with pytest.raises(ValueError, match="one of"):
        ldcurves.curve_discrepancy([0.0, 1.0], [[0.0, 0.0], [1.0, 1.0]], measure="l2")


def test_ergodic_of_the_diagonal():
    """The library's reference value of the diagonal (modes 10), and the
    midpoint rule along it converging to the same value."""
    diag = [[0.0, 0.0], [1.0, 1.0]]
    phi2 = ldcurves.ergodic_metric(diag, polyline=True)
    assert phi2 == pytest.approx(0.25336390784746216, rel=1e-14)
    t = (np.arange(20000) + 0.5) / 20000
    pts = np.column_stack([t, t])
    assert ldcurves.ergodic_metric(pts) == pytest.approx(phi2, rel=1e-6)
    with pytest.raises(ValueError, match="modes"):
        ldcurves.ergodic_metric(diag, modes=0)


def test_dispersion_closed_forms_and_grid_bracket():
    # one point at the centre: half the diagonal; a k x k grid of cell centres: sqrt(2)/(2k)
    r = ldcurves.dispersion([[0.5, 0.5]])
    assert r.exact and r.method == "voronoi-2d"
    assert r.value == pytest.approx(np.sqrt(2) / 2, abs=1e-15)
    for k in (2, 5):
        c = (np.arange(k) + 0.5) / k
        g = np.array([(a, b) for a in c for b in c])
        assert ldcurves.dispersion(g).value == pytest.approx(np.sqrt(2) / (2 * k), abs=1e-15)
    # a random set: within the bracket of a dense grid (distance is 1-Lipschitz)
    x = np.random.default_rng(3).random((9, 2))
    m = 101
    u = np.stack(np.meshgrid(np.linspace(0, 1, m), np.linspace(0, 1, m)), -1).reshape(-1, 2)
    lo = np.sqrt(((u[:, None, :] - x[None]) ** 2).sum(-1)).min(1).max()
    r = ldcurves.dispersion(x)
    assert lo <= r.value + 1e-15 and r.value <= lo + np.sqrt(2) / 2 / (m - 1)
    assert np.sqrt(((x - r.point) ** 2).sum(1)).min() == pytest.approx(r.value, abs=1e-15)
    # 3D: certified bounds around sqrt(3)/2
    b = ldcurves.dispersion([[0.5, 0.5, 0.5]], gap=1e-3)
    assert not b.exact and b.method == "bounds"
    assert b.lower <= np.sqrt(3) / 2 + 1e-15 <= b.upper + 2e-15 and b.upper - b.lower <= 1e-3
    with pytest.raises(ValueError, match="gap"):
        ldcurves.dispersion(x, gap=0.0)
