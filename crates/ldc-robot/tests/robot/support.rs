//! URDF documents built in the tests, and the shipped arms.
#![allow(dead_code)]

use std::path::PathBuf;

/// A shipped arm, `robots/NAME.urdf`.
pub fn robot(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(format!("{name}.urdf"))
}

/// A link with a point mass `m` at `xyz` (zero inertia tensor).
pub fn point_link(name: &str, m: f64, xyz: [f64; 3]) -> String {
    format!(
        r#"<link name="{name}"><inertial><mass value="{m}"/><origin xyz="{} {} {}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>"#,
        xyz[0], xyz[1], xyz[2]
    )
}

/// A joint about z between two links, at `xyz` in the parent's frame.
pub fn z_joint(
    name: &str,
    kind: &str,
    parent: &str,
    child: &str,
    xyz: [f64; 3],
    limits: Option<(f64, f64)>,
) -> String {
    let limit = limits.map_or(String::new(), |(lo, hi)| {
        format!(r#"<limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/>"#)
    });
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="{} {} {}"/><axis xyz="0 0 1"/>{limit}</joint>"#,
        xyz[0], xyz[1], xyz[2]
    )
}

/// The built-in `arm3` (planar, point masses at the link ends, joints
/// without limits) as a URDF.
pub fn arm3_urdf(l: [f64; 3], m: [f64; 3]) -> String {
    let mut s = String::from(r#"<robot name="arm3"><link name="base"/>"#);
    let names = ["base", "l1", "l2", "l3"];
    for i in 0..3 {
        s += &point_link(names[i + 1], m[i], [l[i], 0.0, 0.0]);
        let at = if i == 0 { 0.0 } else { l[i - 1] };
        s += &z_joint(
            &format!("q{}", i + 1),
            "continuous",
            names[i],
            names[i + 1],
            [at, 0.0, 0.0],
            None,
        );
    }
    // the end effector: a frame at the end of link 3
    s += &format!(
        r#"<link name="end"/><joint name="tool" type="fixed"><parent link="l3"/><child link="end"/><origin xyz="{} 0 0"/></joint>"#,
        l[2]
    );
    s + "</robot>"
}

/// The built-in `arm2` (end-effector metric = a unit point mass at the
/// end of massless links) as a URDF: shoulder continuous, elbow in
/// `[t0, t1]`.
pub fn arm2_urdf(l1: f64, l2: f64, t0: f64, t1: f64) -> String {
    format!(
        r#"<robot name="arm2"><link name="base"/><link name="upper"/>{}{}{}</robot>"#,
        point_link("fore", 1.0, [l2, 0.0, 0.0]),
        z_joint("shoulder", "continuous", "base", "upper", [0.0; 3], None),
        z_joint(
            "elbow",
            "revolute",
            "upper",
            "fore",
            [l1, 0.0, 0.0],
            Some((t0, t1))
        ),
    )
}
