"""Robot arms from URDF files (docs/robots.md): the urdf:FILE space and
ldcurves.Metric.from_urdf against the closed-form planar arm arm3 and a
pendulum, the shipped UR5e's joints, and bad files."""

import pathlib

import numpy as np
import pytest

import ldcurves

ROBOTS = pathlib.Path(__file__).resolve().parents[2] / "crates" / "ldc-robot" / "robots"


def point_link(name, m, x):
    return (
        f'<link name="{name}"><inertial><mass value="{m}"/><origin xyz="{x} 0 0"/>'
        '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>'
    )


def z_joint(name, kind, parent, child, x, limits=None):
    limit = "" if limits is None else f'<limit lower="{limits[0]}" upper="{limits[1]}" effort="1" velocity="1"/>'
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{x} 0 0"/><axis xyz="0 0 1"/>{limit}</joint>'
    )


@pytest.fixture
def arm3(tmp_path):
    """arm3 (l = 1, 0.8, 0.6; m = 1, 0.7, 0.4) written as URDF, with a tip frame."""
    links = ["base", "l1", "l2", "l3"]
    l, m = [1.0, 0.8, 0.6], [1.0, 0.7, 0.4]
    doc = '<robot name="arm3"><link name="base"/>'
    for i in range(3):
        doc += point_link(links[i + 1], m[i], l[i])
        doc += z_joint(f"q{i + 1}", "continuous", links[i], links[i + 1], 0.0 if i == 0 else l[i - 1])
    doc += '<link name="end"/><joint name="tool" type="fixed"><parent link="l3"/><child link="end"/><origin xyz="0.6 0 0"/></joint>'
    doc += "</robot>"
    path = tmp_path / "arm3.urdf"
    path.write_text(doc)
    return path


def arm3_tensor(p):
    """4 pi^2 M(2 pi p) of point masses at the link ends (docs/MATH.md section 7.3)."""
    l, m = np.array([1.0, 0.8, 0.6]), np.array([1.0, 0.7, 0.4])
    q = 2 * np.pi * np.asarray(p)
    th = np.cumsum(q)
    jac = []
    for i in range(3):
        j = np.zeros((2, 3))
        for k in range(i + 1):
            for a in range(k, i + 1):
                j[:, k] += l[a] * np.array([-np.sin(th[a]), np.cos(th[a])])
        jac.append(j)
    return 4 * np.pi**2 * sum(m[i] * jac[i].T @ jac[i] for i in range(3))


def test_from_urdf_is_the_closed_form(arm3):
    metric = ldcurves.Metric.from_urdf(str(arm3))
    assert metric.dim == 3 and metric.topology == ("wrap",) * 3
    assert metric.depends == "several" and metric.joints == ["q1", "q2", "q3"]
    rng = np.random.default_rng(4)
    for p in rng.random((20, 3)):
        want = arm3_tensor(p)
        assert np.abs(metric.tensor(p) - want).max() < 1e-12 * np.abs(want).max()


def test_time_fair_report_and_curve(arm3):
    spec = f"urdf:{arm3}"
    r = ldcurves.fairness(spec, fairness="time")
    assert r["fairness"] == "time" and r["route"] == "tables"
    assert [j["name"] for j in r["joints"]] == ["q1", "q2", "q3"]
    assert r["dependence"] == ["q2", "q3"] and (r["base"], r["tip"]) == ("base", "end")
    assert 0 < r["efficiency"] <= 1 and r["mean_speed"] <= r["max_speed"]
    # the same through the Metric, and the same report as the built-in arm3
    m = ldcurves.fairness(ldcurves.Metric.from_urdf(str(arm3)), fairness="time")
    builtin = ldcurves.fairness("arm3", fairness="time")
    assert abs(m["efficiency"] - builtin["efficiency"]) < 1e-9
    t, s, x = ldcurves.fair_curve(spec, length=2.0, step=0.5, fairness="time", embedded=True)
    assert t.tolist() == [0.0, 0.5, 1.0, 1.5, 2.0] and x.shape == (5, 3)
    # the tip is at distance at most l1 + l2 + l3 in the plane z = 0
    assert np.all(np.hypot(x[:, 0], x[:, 1]) <= 2.4 + 1e-12) and np.all(x[:, 2] == 0.0)
    assert np.all(np.diff(s) > 0)


def test_length_fair_is_refused_naming_time():
    with pytest.raises(ValueError, match='fairness="time"'):
        ldcurves.fairness(f"urdf:{ROBOTS / 'ur5e.urdf'}")


def test_shipped_ur5e_joints():
    m = ldcurves.Metric.from_urdf(str(ROBOTS / "ur5e.urdf"), armature=0.01)
    assert m.dim == 6 and m.topology == ("reflect",) * 6
    assert m.joints[0] == "shoulder_pan_joint" and m.joints[-1] == "wrist_3_joint"
    g = m.tensor(np.full(6, 0.5))
    assert np.allclose(g, g.T) and np.all(np.linalg.eigvalsh(g) > 0)
    assert "armature=0.01" in m.spec


@pytest.mark.parametrize(
    "doc, message",
    [
        ('<robot name="r"><link name="a"/>', "malformed XML"),
        ('<robot name="r"><link name="a"/><link name="b"/><joint name="weld" type="fixed"><parent link="a"/><child link="b"/></joint></robot>', "no movable joint"),
        (
            '<robot name="r"><link name="a"/><link name="b"/>'
            + z_joint("j", "continuous", "a", "b", 0.0)
            + "</robot>",
            'joint "j" moves no mass',
        ),
    ],
)
def test_bad_files(tmp_path, doc, message):
    path = tmp_path / "bad.urdf"
    path.write_text(doc)
    with pytest.raises(ValueError, match=message):
        ldcurves.Metric.from_urdf(str(path))
    with pytest.raises(ValueError, match=message):
        ldcurves.fairness(f"urdf:{path}", fairness="time")
    with pytest.raises(ValueError, match="cannot read"):
        ldcurves.Metric.from_urdf(str(tmp_path / "missing.urdf"))
