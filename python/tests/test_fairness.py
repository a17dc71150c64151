"""fairness, fair_curve and spaces against the reference values of
docs/MATH.md section 4.8 and the geometry of the spaces."""

import numpy as np
import pytest

import ldcurves

GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0
KEYS = {
    "space", "alpha", "fairness", "solver", "axis", "q", "q_min", "w_qmin", "max_feasible_ratio", "sheared",
    "residual", "naive_q_ratio", "naive_q_min", "naive_q_max", "h",
}


def test_torus_reference_values():
    r = ldcurves.fairness("torus:a=2,b=1", alpha=[1.0, GOLDEN])
    assert set(r) == KEYS
    assert r["q"] == pytest.approx(0.2762017631668548, rel=1e-10)
    w, h = np.array(r["h"]).T
    assert len(w) == 101 and w[25] == 0.25
    assert h[25] == pytest.approx(0.23896911401312268, rel=1e-10)
    assert r["max_feasible_ratio"] == pytest.approx(1.3476623123626543, rel=1e-8)
    assert r["residual"] < 1e-9
    r2 = ldcurves.fairness("torus:a=2,b=1", alpha=[1.0, np.sqrt(2.0) - 1.0], grid=4)
    assert r2["q"] == pytest.approx(0.3968402868055655, rel=1e-10)
    assert np.array(r2["h"])[1, 1] == pytest.approx(0.24500412591584408, rel=1e-10)


def test_annulus_and_sphere_zone_reference_values():
    a = ldcurves.fairness("annulus:r0=1,r1=2", alpha=[0.3, 0.1], grid=2)
    assert a["q"] == pytest.approx(3.5190552962061807, rel=1e-10)
    assert np.array(a["h"])[1, 1] == pytest.approx(0.5094706807609709, rel=1e-10)
    z = ldcurves.fairness("sphere-zone:v0=0.2,v1=0.8", alpha=[1.0, 1.0], grid=4)
    assert z["q"] == pytest.approx(0.5644342861310907, rel=1e-10)
    assert np.array(z["h"])[1, 1] == pytest.approx(0.25425175534072914, rel=1e-10)


def test_fairness_errors():
    with pytest.raises(ValueError, match="infeasible|feasible"):
        ldcurves.fairness("annulus:r0=1,r1=2", alpha=[1.0, 0.1])
    with pytest.raises(ValueError, match="torus"):
        ldcurves.fairness("doughnut")
    with pytest.raises(ValueError, match="dimension 2"):
        ldcurves.fairness("torus", alpha=[1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="grid"):
        ldcurves.fairness("torus", grid=0)
    with pytest.raises(ValueError, match="unknown option"):
        ldcurves.fairness("torus", gird=10)
    with pytest.raises(ValueError, match="rolling"):
        ldcurves.fairness("cube-surface")


def test_fair_curve_steps_are_riemannian_arc_length():
    """The torus embedding is isometric: chords of the 3D curve between
    samples a step apart are the step (to the curvature's second order)."""
    step = 1e-3
    s, x = ldcurves.fair_curve("torus:a=2,b=1", length=5.0, step=step, embedded=True)
    assert x.shape == (len(s), 3) and s[0] == 0.0 and s[-1] <= 5.0
    chords = np.linalg.norm(np.diff(x, axis=0), axis=1)
    assert np.all(np.abs(chords - step) < 1e-6)
    s2, u = ldcurves.fair_curve("torus:a=2,b=1", length=5.0, step=step)
    assert u.shape == (len(s2), 2) and np.all((u >= 0) & (u <= 1))


def test_fair_curve_length_tracks_area():
    """Annulus r in [1, 2] (r = 1 + u_1): the band [r_k, r_k+1] holds
    (r_k+1^2 - r_k^2) / 3 of the area, and the fair curve's samples at
    equal arc length (its length fractions) track it."""
    s, u = ldcurves.fair_curve("annulus:r0=1,r1=2", length=3000.0, step=0.01)
    edges = np.linspace(1.0, 2.0, 5)
    got = np.histogram(1.0 + u[:, 0], edges)[0] / len(s)
    assert got == pytest.approx(np.diff(edges**2) / 3.0, abs=2e-3)
    s, v = ldcurves.fair_curve("annulus:r0=1,r1=2", length=10.0, step=0.01, fairness="naive")
    assert v.shape == (len(s), 2) and not np.allclose(v, u[: len(s)])
    with pytest.raises(ValueError, match="fairness"):
        ldcurves.fair_curve("torus", length=1.0, step=0.1, fairness="fast")
    with pytest.raises(ValueError, match="step"):
        ldcurves.fair_curve("torus", length=1.0, step=0.0)


def test_spaces_lists_the_catalogue():
    names = {s["name"] for s in ldcurves.spaces()}
    assert {"cube", "annulus", "torus", "sphere-zone", "cube-surface"} <= names
