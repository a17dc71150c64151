//! `--space urdf:FILE` (docs/robots.md): the time-fair report and curve of
//! a robot arm, the length-fair refusal, and bad files.

use crate::{json, ok, parse_csv, refused, run, temp};

fn point_link(name: &str, m: f64, x: f64) -> String {
    format!(
        r#"<link name="{name}"><inertial><mass value="{m}"/><origin xyz="{x} 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>"#
    )
}

fn z_joint(name: &str, kind: &str, parent: &str, child: &str, x: f64) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="{x} 0 0"/><axis xyz="0 0 1"/></joint>"#
    )
}

/// The built-in arm3 as a URDF file (three continuous joints, point
/// masses at the link ends, a tip frame at the end).
fn arm3_file() -> String {
    let mut s = String::from(r#"<robot name="arm3"><link name="base"/>"#);
    let (l, m) = ([1.0, 0.8, 0.6], [1.0, 0.7, 0.4]);
    let names = ["base", "l1", "l2", "l3"];
    for i in 0..3 {
        s += &point_link(names[i + 1], m[i], l[i]);
        let at = if i == 0 { 0.0 } else { l[i - 1] };
        s += &z_joint(
            &format!("q{}", i + 1),
            "continuous",
            names[i],
            names[i + 1],
            at,
        );
    }
    s += r#"<link name="end"/><joint name="tool" type="fixed"><parent link="l3"/><child link="end"/><origin xyz="0.6 0 0"/></joint></robot>"#;
    temp("arm3.urdf", s)
}

fn ur5e() -> String {
    format!(
        "urdf:{}/../ldc-robot/robots/ur5e.urdf",
        env!("CARGO_MANIFEST_DIR")
    )
}

// The report names the joints and the ones the density depends on, and
// agrees with the built-in arm3's.
#[test]
fn time_fair_report() {
    let spec = format!("urdf:{}", arm3_file());
    let out = ok(&["fairness", "--space", &spec, "--fairness", "time"]);
    let v = json(&out);
    assert_eq!(v["route"], "tables");
    let names: Vec<&str> = v["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["q1", "q2", "q3"]);
    assert_eq!(v["dependence"], serde_json::json!(["q2", "q3"]));
    let builtin = json(&ok(&["fairness", "--space", "arm3", "--fairness", "time"]));
    let e = |x: &serde_json::Value| x["efficiency"].as_f64().unwrap();
    assert!(
        (e(&v) - e(&builtin)).abs() < 1e-9,
        "{} {}",
        e(&v),
        e(&builtin)
    );
}

// Columns t, s, p1..p3, x1..x3; the tip stays within reach in the plane.
#[test]
fn time_fair_curve() {
    let spec = format!("urdf:{}", arm3_file());
    let out = ok(&[
        "curve",
        "--space",
        &spec,
        "--fairness",
        "time",
        "--length",
        "2",
        "--step",
        "0.5",
    ]);
    let (head, rows) = parse_csv(&out);
    assert_eq!(head, ["t", "s", "p1", "p2", "p3", "x1", "x2", "x3"]);
    assert_eq!(rows.len(), 5);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r[0], 0.5 * k as f64);
        assert!(r[5].hypot(r[6]) <= 2.4 + 1e-12 && r[7] == 0.0, "{r:?}");
    }
}

// Length-fair on an arm with joint limits: exit 1 naming --fairness time.
#[test]
fn length_fair_is_refused() {
    let (code, out, err) = run(&["fairness", "--space", &ur5e(), "--fairness", "length"]);
    assert_eq!(code, 1, "{err}");
    assert!(out.is_empty());
    assert!(err.contains("--fairness time"), "{err}");
}

// Bad files: exit 2, nothing on stdout, the element named.
#[test]
fn bad_files() {
    let missing = refused(&[
        "fairness",
        "--space",
        "urdf:no/such.urdf",
        "--fairness",
        "time",
    ]);
    assert!(missing.contains("no/such.urdf"), "{missing}");
    let bad = temp(
        "bad.urdf",
        "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b/>\n</robot>\n",
    );
    let e = refused(&[
        "fairness",
        "--space",
        &format!("urdf:{bad}"),
        "--fairness",
        "time",
    ]);
    assert!(
        e.contains("bad.urdf:") && e.contains("malformed XML"),
        "{e}"
    );
    let mimic = temp(
        "mimic.urdf",
        format!(
            r#"<robot name="r"><link name="a"/>{}{}{}<joint name="m" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/><mimic joint="j"/></joint></robot>"#,
            point_link("b", 1.0, 1.0),
            point_link("c", 1.0, 1.0),
            z_joint("j", "continuous", "a", "b", 0.0)
        ),
    );
    let e = refused(&[
        "curve",
        "--space",
        &format!("urdf:{mimic}"),
        "--fairness",
        "time",
        "--length",
        "1",
        "--step",
        "0.5",
    ]);
    assert!(e.contains("joint \"m\""), "{e}");
    let e = refused(&["fairness", "--space", &format!("{},tip=nowhere", ur5e())]);
    assert!(e.contains("no such link"), "{e}");
    let e = refused(&["fairness", "--space", &format!("{},speed=3", ur5e())]);
    assert!(e.contains("base, tip, armature"), "{e}");
}
