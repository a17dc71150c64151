"""ldcurves.Metric: metrics written in Python give the reports and curves
of the same metric built in (tight tolerances: the solvers call the
Python tensor itself, no tabulation), the time-fair curve against closed
forms and volume shares, and the errors of a bad callable."""

import numpy as np
import pytest

import ldcurves

TAU = 2.0 * np.pi
GOLDEN = [1.0, (np.sqrt(5.0) - 1.0) / 2.0]


def torus(a=2.0, b=1.0, **kw):
    """torus:a,b of crates/ldc-metric (g = diag((2 pi (a + b cos 2 pi v))^2, (2 pi b)^2))."""
    return ldcurves.Metric(
        lambda p: np.diag([(TAU * (a + b * np.cos(TAU * p[1]))) ** 2, (TAU * b) ** 2]),
        2, ("wrap", "wrap"), name="torus-py", **kw,
    )


def annulus(r0=1.0, r1=2.0):
    """annulus:r0,r1 (r = r0 + (r1 - r0) u1, g = diag((r1 - r0)^2, (2 pi r)^2))."""
    return ldcurves.Metric(
        lambda p: [[(r1 - r0) ** 2, 0.0], [0.0, (TAU * (r0 + (r1 - r0) * p[0])) ** 2]],
        2, ("reflect", "wrap"), name="annulus-py",
    )


def terrain(amp):
    """terrain:amp (g = I + grad h grad h^T, h of docs/MATH.md section 7.3)."""

    def g(p):
        x, y = TAU * p[0], TAU * p[1]
        s, w = TAU * amp, x + 2.0 * y
        hx = s * (np.cos(x) * np.cos(y) - 0.5 * np.sin(w))
        hy = s * (-(np.sin(x) * np.sin(y)) - np.sin(w))
        return np.array([[1.0 + hx * hx, hx * hy], [hx * hy, 1.0 + hy * hy]])

    return ldcurves.Metric(g, 2, "wrap", name="terrain-py")


def same_report(mine, builtin, rel=1e-12):
    """Every key but the name equal: numbers to ``rel``, residuals (the
    rounding of a solve, ~1e-12) to 1e-10 absolute."""
    assert set(mine) == set(builtin)
    for k, v in builtin.items():
        if k == "space" or v is None or isinstance(v, (str, bool)):
            assert k == "space" or mine[k] == v, k
        elif k == "residual":
            assert abs(mine[k] - v) < 1e-10, k
        else:
            assert np.allclose(mine[k], v, rtol=rel, atol=1e-13), k


def test_python_torus_and_annulus_give_the_builtin_one_coordinate_reports():
    t = torus()
    assert t.dim == 2 and t.topology == ("wrap", "wrap")
    mine = ldcurves.fairness(t, alpha=GOLDEN)
    builtin = ldcurves.fairness("torus:a=2,b=1", alpha=GOLDEN)
    assert mine["solver"] == "one-coordinate" and mine["axis"] == 1  # detected
    assert mine["space"] == "torus-py"
    same_report(mine, builtin)
    assert mine["q"] == pytest.approx(0.2762017631668548, rel=1e-13)
    assert np.abs(np.array(mine["h"]) - np.array(builtin["h"])).max() < 1e-13
    a = ldcurves.fairness(annulus(), alpha=[0.3, 0.1], grid=2)
    assert a["q"] == pytest.approx(3.5190552962061807, rel=1e-12)
    assert np.array(a["h"])[1, 1] == pytest.approx(0.5094706807609709, rel=1e-12)
    # the declared axis gives the same; the spectral solver agrees with both
    d = ldcurves.fairness(torus(depends=1), alpha=GOLDEN)
    assert d["q"] == mine["q"] and d["h"] == mine["h"]
    sp = ldcurves.fairness(t, alpha=GOLDEN, solver="spectral")
    sb = ldcurves.fairness("torus:a=2,b=1", alpha=GOLDEN, solver="spectral")
    assert sp["q"] == pytest.approx(sb["q"], rel=1e-13) and sp["grid"] == sb["grid"]


def test_python_metrics_give_the_builtin_fair_curves():
    a = [0.3, 1.0]
    s, u = ldcurves.fair_curve(annulus(), length=20.0, step=0.05, alpha=a)
    s2, u2 = ldcurves.fair_curve("annulus:r0=1,r1=2", length=20.0, step=0.05, alpha=a)
    assert np.array_equal(s, s2) and np.abs(u - u2).max() < 1e-12
    s, u = ldcurves.fair_curve(torus(), length=5.0, step=0.05, fairness="naive")
    s2, u2 = ldcurves.fair_curve("torus:a=2,b=1", length=5.0, step=0.05, fairness="naive")
    assert np.abs(u - u2).max() < 1e-12
    with pytest.raises(ValueError, match="no embedding"):
        ldcurves.fair_curve(torus(), length=1.0, step=0.1, embedded=True)


def test_python_terrain_gives_the_builtin_time_fair_report_and_curve():
    # several coordinates (detected): the transport of docs/MATH.md 7.1
    m = terrain(0.05)
    mine = ldcurves.fairness(m, alpha=GOLDEN, fairness="time")
    builtin = ldcurves.fairness("terrain:amp=0.05", alpha=GOLDEN, fairness="time")
    assert mine["solver"] == "transport" and mine["fairness"] == "time"
    same_report(mine, builtin)
    t, s, u = ldcurves.fair_curve(m, length=10.0, step=0.1, fairness="time", alpha=GOLDEN)
    t2, s2, u2 = ldcurves.fair_curve("terrain:amp=0.05", length=10.0, step=0.1, fairness="time", alpha=GOLDEN)
    assert np.array_equal(t, t2) and np.abs(s - s2).max() < 1e-12 and np.abs(u - u2).max() < 1e-12


def test_time_fair_annulus_against_the_closed_form_transport():
    """Annulus r = r0 + (r1 - r0) u1: the volume density is proportional to
    r, so the transport is u1 = F^-1(y1) with F(u) = (r0 u + (r1 - r0)
    u^2 / 2) / ((r0 + r1) / 2), u2 = y2, applied to the cube curve with the
    annulus's rules; s is the length of the (isometric) embedding."""
    r0, r1 = 1.0, 3.0
    t, s, u = ldcurves.fair_curve(f"annulus:r0={r0},r1={r1}", length=20.0, step=0.002, fairness="time", alpha=GOLDEN)
    y = ldcurves.CubeCurve(2, rules=["reflect", "wrap"], direction=GOLDEN).position(t)
    dr, mean = r1 - r0, (r0 + r1) / 2.0
    u1 = (-r0 + np.sqrt(r0 * r0 + 2.0 * dr * mean * y[:, 0])) / dr
    assert np.abs(u[:, 0] - u1).max() < 1e-8
    assert np.abs(u[:, 1] - y[:, 1]).max() < 1e-8
    _, _, x = ldcurves.fair_curve(f"annulus:r0={r0},r1={r1}", length=20.0, step=0.002, fairness="time", alpha=GOLDEN, embedded=True)
    chords = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(x, axis=0), axis=1))])
    # chords cut the corners at the radial walls (~ one step of length each)
    assert np.abs(s - chords).max() < 1e-3 * s[-1]


def test_time_fair_one_dimensional_python_metric_closed_form():
    """g(u) = (1 + u)^2 on [0, 1]: F(u) = (u + u^2/2) / (3/2), so u(t) =
    sqrt(1 + 3 y(t)) - 1 with y the billiard 0 -> 1 -> 0; the speed is the
    constant volume 3/2 (time-fair in 1D is length-fair), s = 1.5 t."""
    m = ldcurves.Metric(lambda p: [[(1.0 + p[0]) ** 2]], 1, name="line")
    t, s, u = ldcurves.fair_curve(m, length=3.0, step=0.01, fairness="time")
    y = 1.0 - np.abs(1.0 - np.mod(t, 2.0))
    assert np.abs(u[:, 0] - (np.sqrt(1.0 + 3.0 * y) - 1.0)).max() < 1e-9
    assert np.abs(s - 1.5 * t).max() < 1e-9
    r = ldcurves.fairness(m, fairness="time")
    assert r["mean_speed"] == pytest.approx(1.5, rel=1e-12) and r["efficiency"] == pytest.approx(1.0, rel=1e-12)


def cell_shares(points, k):
    i = np.minimum((points * k).astype(int), k - 1)
    return np.bincount(i[:, 0] * k + i[:, 1], minlength=k * k).reshape(k, k) / len(points)


def test_time_shares_of_cells_are_volume_shares():
    """Annulus r in [1, 3]: cell [a, b] x [c, d] of the parameters has the
    area share (d - c)(r(b)^2 - r(a)^2) / (r1^2 - r0^2); the time-fair
    curve's samples at equal time track it (the curve's discrepancy at
    this length: about 1e-3), the untransported cube curve does not."""
    r0, r1, k = 1.0, 3.0, 3
    e = np.linspace(0.0, 1.0, k + 1)
    r = r0 + (r1 - r0) * e
    volume = np.outer(np.diff(r**2), np.diff(e)) / (r1**2 - r0**2)
    t, _, u = ldcurves.fair_curve("annulus:r0=1,r1=3", length=300.0, step=0.02, fairness="time")
    assert np.abs(cell_shares(u, k) - volume).max() < 5e-3
    y = ldcurves.CubeCurve(2, rules=["reflect", "wrap"], direction=[0.618033988749895, 1.0]).position(t)
    assert np.abs(cell_shares(y, k) - volume).max() > 0.03  # the test can fail


def test_time_shares_on_a_python_metric_are_volume_shares():
    """Several coordinates: the conformal metric g = rho I (volume density
    rho = 1 + 0.8 sin 2 pi x sin 2 pi y + 0.5 x, the density of the Rust
    transport tests); the time-fair curve's cell shares against the mass
    of rho (midpoint rule), the untransported cube curve far off."""

    def rho(x, y):
        return 1.0 + 0.8 * np.sin(TAU * x) * np.sin(TAU * y) + 0.5 * x

    m, k, n = ldcurves.Metric(lambda p: rho(p[0], p[1]) * np.eye(2), 2, name="conformal"), 2, 400
    assert m([0.25, 0.25]) == pytest.approx(1.925 * np.eye(2))
    c = (np.arange(n) + 0.5) / n
    dens = rho(c[:, None], c[None, :])
    volume = dens.reshape(k, n // k, k, n // k).sum(axis=(1, 3)) / dens.sum()
    a = [1.0, 0.618033988749895]
    t, _, u = ldcurves.fair_curve(m, length=200.0, step=0.05, fairness="time", alpha=a)
    y = ldcurves.CubeCurve(2, rules=["reflect", "reflect"], direction=a).position(t)
    got, off = np.abs(cell_shares(u, k) - volume).max(), np.abs(cell_shares(y, k) - volume).max()
    assert got < 5e-3 and off > 0.03, (got, off)


@pytest.mark.parametrize(
    "tensor, match",
    [
        (lambda p: np.eye(3), r"p = \[.*\] returned shape \[3, 3\]: a \(2, 2\) array"),
        (lambda p: [[1.0, 0.0], [0.0, np.nan]], r"at \[.*\] has a non-finite entry"),
        (lambda p: [[1.0, 0.5], [0.0, 1.0]], "not symmetric"),
        (lambda p: [[1.0, 2.0], [2.0, 1.0]], "not positive definite"),
        (lambda p: "metric", "returned|2-D array"),
        (lambda p: [[1.0, 0.0], [0.0, 1.0 if p[0] < 0.5 else -1.0]], "not positive definite"),
    ],
)
def test_a_bad_tensor_is_a_value_error_naming_the_point(tensor, match):
    m = ldcurves.Metric(tensor, 2, name="bad")
    for call in (
        lambda: ldcurves.fairness(m),
        lambda: ldcurves.fairness(m, fairness="time"),
        lambda: ldcurves.fair_curve(m, length=1.0, step=0.1, fairness="time"),
    ):
        with pytest.raises(ValueError, match=match):
            call()


class Boom(Exception):
    pass


def test_an_exception_in_the_tensor_propagates_as_itself():
    calls = []

    def tensor(p):
        calls.append(1)
        if len(calls) > 40:
            raise Boom(f"at {p}")
        return np.eye(2)

    m = ldcurves.Metric(tensor, 2, name="boom", depends="constant")
    with pytest.raises(Boom):
        ldcurves.fairness(terrain_like(tensor), fairness="time")
    calls.clear()
    with pytest.raises(Boom):
        ldcurves.fair_curve(m, length=50.0, step=0.5, fairness="time")
    m2 = ldcurves.Metric(lambda p: 1 / 0, 2)
    with pytest.raises(ZeroDivisionError):
        ldcurves.fairness(m2)


def terrain_like(tensor):
    return ldcurves.Metric(tensor, 2, "wrap", name="boom2", depends="several")


def test_bad_metric_arguments():
    with pytest.raises(ValueError, match="callable"):
        ldcurves.Metric(np.eye(2), 2)
    with pytest.raises(ValueError, match="1 to 4"):
        ldcurves.Metric(lambda p: np.eye(5), 5)
    with pytest.raises(ValueError, match="topology"):
        ldcurves.Metric(lambda p: np.eye(2), 2, ("wrap",))
    with pytest.raises(ValueError, match="topology"):
        ldcurves.Metric(lambda p: np.eye(2), 2, "periodic")
    with pytest.raises(ValueError, match="depends"):
        ldcurves.Metric(lambda p: np.eye(2), 2, depends=2)
    # a declared dependence that the tensor does not have
    with pytest.raises(ValueError, match="depend"):
        ldcurves.fairness(torus(depends=0))
    with pytest.raises(ValueError, match="spec string|Metric"):
        ldcurves.fairness(42)
    with pytest.raises(ValueError, match="fairness"):
        ldcurves.fairness(torus(), fairness="fast")
    with pytest.raises(ValueError, match="solver"):
        ldcurves.fairness(torus(), solver="newton")


def test_a_constant_metric_is_detected_and_its_curve_is_the_straight_line():
    """g = diag(4, 1) (constant, reflecting): Q is constant, h is the
    identity and the fair curve is the cube curve, with Riemannian arc
    length s = t sqrt(4 a1^2 + a2^2) for the unit direction a."""
    m = ldcurves.Metric(lambda p: np.diag([4.0, 1.0]), 2)
    r = ldcurves.fairness(m, alpha=GOLDEN)
    assert r["naive_q_ratio"] == pytest.approx(1.0, abs=1e-14)
    w, h = np.array(r["h"]).T
    assert np.abs(w - h).max() < 1e-12
    a = np.array(GOLDEN) / np.linalg.norm(GOLDEN)
    speed = np.sqrt(4 * a[0] ** 2 + a[1] ** 2)
    s, u = ldcurves.fair_curve(m, length=5.0, step=0.25, alpha=GOLDEN)
    y = ldcurves.CubeCurve(2, rules=["reflect", "reflect"], direction=GOLDEN).position(s / speed)
    assert np.abs(u - y).max() < 1e-10


def test_ctrl_c_stops_a_solve_on_a_python_metric():
    """SIGINT while the transport calls a slow Python tensor raises
    KeyboardInterrupt, and the detached solver calls Python no more."""
    import os
    import signal
    import threading
    import time

    calls = []

    def slow(p):
        calls.append(1)
        time.sleep(1e-4)
        return (1.0 + 0.5 * p[0] * p[1]) * np.eye(2)

    m = ldcurves.Metric(slow, 2, depends="several")
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            ldcurves.fairness(m, fairness="time")
    finally:
        timer.cancel()
    time.sleep(0.5)
    n = len(calls)
    time.sleep(0.5)
    assert len(calls) == n > 0


def test_star_annulus_time_fair_by_its_closed_form():
    """The built-in star-convex annulus: time-fair by the closed-form map
    (solver "closed-form"), time share of x > 0.5 against polar quadrature,
    every point in the region; length fairness is refused."""
    spec = "star-annulus:r1=1,r1c1=0.3,r1c3=0,r2=2.5,r2s1=0.4,r2s2=0"
    r1 = lambda th: 1.0 + 0.3 * np.cos(th)
    r2 = lambda th: 2.5 + 0.4 * np.sin(th)
    rep = ldcurves.fairness(spec, fairness="time")
    assert rep["solver"] == "closed-form"
    assert rep["residual"] < 1e-12
    t, s, x = ldcurves.fair_curve(spec, length=300.0, step=0.05, fairness="time", embedded=True)
    assert x.shape == (6001, 2) and np.all(np.diff(s) > 0)
    rad, th = np.hypot(x[:, 0], x[:, 1]), np.arctan2(x[:, 1], x[:, 0])
    assert np.all(rad >= r1(th) - 1e-9) and np.all(rad <= r2(th) + 1e-9)
    # area share of x > 0.5: radial integral of r dr per angle
    th = TAU * (np.arange(20000) + 0.5) / 20000
    a, b = r1(th), r2(th)
    c = np.cos(th)
    lo = np.where(c > 0, np.clip(0.5 / np.where(c > 0, c, 1.0), a, b), b)
    want = np.sum(0.5 * (b * b - lo * lo)) / np.sum(0.5 * (b * b - a * a))
    # (the naive curve's share is 0.43 against 0.376: tests/integration and
    # the ldc-cli tests check that it fails the same comparison)
    assert abs(np.mean(x[:, 0] > 0.5) - want) < 6e-3
    with pytest.raises(ValueError, match="fairness=.time"):
        ldcurves.fair_curve(spec, length=1.0, step=1.0)


def test_a_bare_callable_with_topology_is_a_metric():
    """fairness(g, topology=...) and fair_curve(g, ..., topology=...) make the
    callable a Metric: the same report and curve as the torus built in."""
    g = lambda p: np.diag([(TAU * (2.0 + np.cos(TAU * p[1]))) ** 2, TAU ** 2])
    built = ldcurves.fairness("torus:a=2,b=1", alpha=GOLDEN)
    bare = ldcurves.fairness(g, alpha=GOLDEN, topology=("wrap", "wrap"))
    assert bare["solver"] == built["solver"] == "one-coordinate"
    assert abs(bare["q"] - built["q"]) < 1e-12 * built["q"]
    s, p = ldcurves.fair_curve(g, length=3.0, step=0.5, alpha=GOLDEN, topology=["wrap", "wrap"])
    s0, p0 = ldcurves.fair_curve("torus:a=2,b=1", length=3.0, step=0.5, alpha=GOLDEN)
    assert np.allclose(p, p0, atol=1e-10) and np.array_equal(s, s0)
    with pytest.raises(ValueError, match="needs topology="):
        ldcurves.fairness(g)
    with pytest.raises(ValueError, match="topology= is for a space given as a tensor callable"):
        ldcurves.fairness("torus", topology=("wrap", "wrap"))
