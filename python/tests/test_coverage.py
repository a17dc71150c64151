"""Coverage measures and baselines against closed forms and a brute force,
and the derived sequence as a scipy QMC engine."""

import math

import numpy as np
import pytest
from scipy.stats import qmc

import ldcurves


def test_single_segment_closed_form():
    # a segment of length l well inside the square: the footprint is a
    # stadium of area 2 r l + pi r^2
    r, l = 0.02, 0.5
    s = np.array([0.0, l])
    x = np.array([[0.25, 0.5], [0.75, 0.5]])
    tau_end = 2 * r * l
    rep = ldcurves.coverage(s, x, radius=r, taus=[tau_end])
    want = 2 * r * l + math.pi * r * r
    assert rep["coverage"][0]["fraction"] == pytest.approx(want, abs=1e-3)
    assert rep["cover_length"] is None
    assert rep["uncovered"] == pytest.approx(1 - want, abs=1e-3)
    assert rep["turns"] == 0 and rep["length"] == pytest.approx(l)


def brute_force_first_hit(s, x, r, targets):
    """The first arc length at which the path comes within r of each target
    (exact point-to-segment geometry), inf if never."""
    first = np.full(len(targets), np.inf)
    for k in range(len(s) - 1):
        if s[k + 1] == s[k]:
            continue  # a jump
        a, b = x[k], x[k + 1]
        d = b - a
        length = np.linalg.norm(d)
        u = d / length
        w = targets - a
        along = w @ u
        perp2 = np.einsum("ij,ij->i", w, w) - along**2
        inside = perp2 <= r * r
        back = np.sqrt(np.maximum(r * r - perp2, 0.0))
        t = np.clip(along - back, 0.0, None)
        hit = inside & (along + back >= 0.0) & (t <= length)
        first = np.where(hit, np.minimum(first, s[k] + t), first)
    return first


@pytest.mark.parametrize("pattern", ["random-walk", "spiral"])
def test_against_a_brute_force(pattern):
    r = 0.03
    s, x = ldcurves.baseline(pattern, radius=r, length=8.0, seed=5)
    rng = np.random.default_rng(11)
    targets = rng.random((20000, 2))
    first = brute_force_first_hit(s, x, r, targets)
    taus = [0.2, 0.4]
    rep = ldcurves.coverage(s, x, radius=r, taus=taus)
    for point in rep["coverage"]:
        mc = np.mean(first <= point["length"])
        # Monte-Carlo standard error sqrt(p(1-p)/n) <= 0.0036; raster 1e-3
        assert point["fraction"] == pytest.approx(mc, abs=0.015)
    mc_edl = np.mean(np.minimum(first, s[-1]))
    assert rep["expected_detection_length"] == pytest.approx(mc_edl, rel=0.03)


@pytest.mark.parametrize("pattern", ["boustrophedon", "spiral", "hilbert"])
def test_planned_patterns_cover_the_square(pattern):
    r = 0.04
    s, x = ldcurves.baseline(pattern, radius=r)
    rep = ldcurves.coverage(s, x, radius=r * 1.05, taus=[0.5])
    assert rep["cover_length"] is not None and rep["uncovered"] == 0.0
    assert np.all((x >= 0) & (x <= 1))
    steps = np.linalg.norm(np.diff(x, axis=0), axis=1)
    np.testing.assert_allclose(steps, np.diff(s), atol=1e-9)  # unit speed


def test_errors():
    with pytest.raises(ValueError, match="pattern"):
        ldcurves.baseline("zigzag", radius=0.1)
    with pytest.raises(ValueError):
        ldcurves.coverage([0.0, 1.0], [[0.1, 0.1], [1.5, 0.1]], radius=0.1)
    with pytest.raises(ValueError, match="domain"):
        ldcurves.coverage([0.0, 1.0], [[0.1, 0.1], [0.5, 0.1]], radius=0.1, domain="moon")


def test_curve_sequence_is_a_qmc_engine():
    eng = ldcurves.CurveSequence(3, step=0.37)
    assert isinstance(eng, qmc.QMCEngine)
    a = eng.random(10)
    b = eng.random(5)
    c = ldcurves.CubeCurve(3, kind="C")
    np.testing.assert_allclose(np.vstack([a, b]), c.position(0.37 * np.arange(15)), atol=1e-12)
    eng.reset()
    np.testing.assert_array_equal(eng.random(10), a)
    eng.reset().fast_forward(10)
    np.testing.assert_array_equal(eng.random(5), b)
    # it is a low-discrepancy sequence: far better than random points
    x = ldcurves.CurveSequence(2).random(1024)
    assert qmc.discrepancy(x) < 0.2 * qmc.discrepancy(np.random.default_rng(0).random((1024, 2)))


def test_floor_plan_share_errors_and_scenarios(tmp_path):
    # a corridor one unit high and 40 long, swept once along its axis
    plan = tmp_path / "corridor.txt"
    plan.write_text("." * 40 + "\n")
    s = np.array([0.0, 40.0])
    x = np.array([[0.0, 0.5], [40.0, 0.5]])
    rep = ldcurves.coverage(s, x, radius=0.5, taus=[0.0, 0.5, 1.0], domain=f"grid:{plan}")
    errs = [c["share_error"] for c in rep["coverage"]]
    # nothing yet: 1; half way: 20 cells hold everything, |2 - 1|; the end: fair
    assert errs[0] == 1.0
    assert errs[1] == pytest.approx(1.0, abs=1e-12)
    assert errs[2] == pytest.approx(0.0, abs=1e-12)
    # a uniform stop: half the band plus the half disc ahead, pi r^2 / 2 / 40
    want = 0.5 + math.pi * 0.25 / 2 / 40 * (1 - 0.5 / 40)
    assert rep["interrupted"]["mean_coverage"] == pytest.approx(want, abs=3e-3)
    assert [u["radius"] for u in rep["unknown_radius"]] == [0.25, 0.1]
    for u, f in zip(rep["unknown_radius"], [0.5, 0.2]):
        assert u["fraction"] == pytest.approx(f, abs=3e-3)
    one = ldcurves.coverage(s, x, radius=0.5, domain=f"grid:{plan}", unknown_radius=[0.7])
    assert len(one["unknown_radius"]) == 1
    # the square: no share error, no scenarios unless asked
    sq = ldcurves.coverage(np.array([0.0, 1.0]), np.array([[0.0, 0.5], [1.0, 0.5]]), radius=0.1)
    assert all(c["share_error"] is None for c in sq["coverage"])
    assert "interrupted" not in sq
    with pytest.raises(ValueError, match="unknown radius"):
        ldcurves.coverage(s, x, radius=0.5, domain=f"grid:{plan}", unknown_radius=[1.5])
