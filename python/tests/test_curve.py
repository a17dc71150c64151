"""CubeCurve against closed forms: the folded line ``x0 + t a`` by hand."""

import numpy as np
import pytest

import ldcurves

GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def fold(y, rule):
    """wrap: frac(y); reflect: 1 - |1 - (y mod 2)| (docs/MATH.md section 1)."""
    if rule == "wrap":
        return y - np.floor(y)
    return 1.0 - np.abs(1.0 - np.mod(y, 2.0))


@pytest.mark.parametrize("kind, rules", [("A", ["wrap", "wrap"]), ("B", ["wrap", "reflect"]), ("C", ["reflect", "reflect"])])
def test_position_is_the_folded_line(kind, rules):
    c = ldcurves.CubeCurve(2, kind=kind, start=[0.1, 0.3])
    assert c.rules == rules
    a = np.array([1.0, GOLDEN])
    u = a / np.linalg.norm(a)
    s = np.linspace(0.0, 50.0, 101)
    want = np.stack([fold(0.1 + s * u[0], rules[0]), fold(0.3 + s * u[1], rules[1])], axis=1)
    np.testing.assert_allclose(c.position(s), want, atol=1e-12)
    np.testing.assert_allclose(c.position(12.5), want[25], atol=1e-12)
    assert c.position(s.reshape(101, 1)).shape == (101, 1, 2)


def test_sample_and_polyline_contract():
    c = ldcurves.CubeCurve(2, kind="A")
    s, x = c.sample(10.0, 0.5)
    assert s.shape == (21,) and x.shape == (21, 2)
    np.testing.assert_allclose(x, c.position(s), atol=1e-13)
    s, x = c.polyline(20.0)
    assert s[0] == 0.0 and s[-1] == 20.0
    jumps = np.flatnonzero(np.diff(s) == 0.0)
    assert len(jumps) > 10
    for j in jumps:
        # exit on one wall, re-entry on the opposite one
        moved = np.flatnonzero(x[j] != x[j + 1])
        assert len(moved) == 1 and abs(x[j, moved[0]] - x[j + 1, moved[0]]) == 1.0
    keep = np.diff(s) > 0.0
    chords = np.linalg.norm(np.diff(x, axis=0), axis=1)[keep]
    np.testing.assert_allclose(chords, np.diff(s)[keep], atol=1e-9)


def test_derived_sequence():
    c = ldcurves.CubeCurve(3, kind="C")
    x = c.derived(0.37, 100, first=5)
    np.testing.assert_allclose(x, c.position(0.37 * np.arange(5, 105)), atol=1e-12)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(d=0), "dimension"),
        (dict(d=17), "dimension"),
        (dict(d=2, kind="D"), "kind"),
        (dict(d=2, direction=[1.0, 0.0]), "zero"),
        (dict(d=2, direction="pi"), "direction"),
        (dict(d=2, start=[0.5, 1.5]), "start"),
        (dict(d=2, rules=["wrap", "bounce"]), "wrap"),
    ],
)
def test_bad_arguments(kwargs, needle):
    d = kwargs.pop("d")
    with pytest.raises(ValueError, match=needle):
        ldcurves.CubeCurve(d, **kwargs)


def test_spaces():
    names = [s["name"] for s in ldcurves.spaces()]
    assert "torus" in names and "cube" in names
