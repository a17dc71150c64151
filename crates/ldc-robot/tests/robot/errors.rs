//! Bad URDF input: typed errors that name the element and what is valid;
//! real files' extensions are tolerated.

#![allow(clippy::unwrap_used)]

use crate::support::{point_link, robot, z_joint};
use ldc_robot::{load, parse, RobotError, UrdfOptions};
use std::path::Path;

fn err(doc: &str) -> RobotError {
    parse(doc, "t.urdf", &UrdfOptions::default()).unwrap_err()
}

fn two_links(joint: &str) -> String {
    format!(
        r#"<robot name="r"><link name="a"/>{}{joint}</robot>"#,
        point_link("b", 1.0, [1.0, 0.0, 0.0])
    )
}

#[test]
fn missing_file_and_malformed_xml() {
    let e = load(Path::new("no/such/arm.urdf"), &UrdfOptions::default()).unwrap_err();
    assert!(matches!(e, RobotError::Read { .. }), "{e}");
    assert!(e.to_string().contains("no/such/arm.urdf"), "{e}");
    // an unclosed attribute quote on line 3
    let e = err("<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b/>\n</robot>\n");
    match &e {
        RobotError::Xml { line, .. } => assert!(*line >= 3, "{e}"),
        other => panic!("{other}"),
    }
    assert!(e.to_string().starts_with("t.urdf:"), "{e}");
    // a missing closing tag
    let e = err("<robot name=\"r\">\n<link name=\"a\">\n</robot>\n");
    assert!(matches!(e, RobotError::Xml { .. }), "{e}");
    // not a robot
    let e = err("<model name=\"r\"/>");
    assert!(e.to_string().contains("<robot>"), "{e}");
}

#[test]
fn chains_without_motion_or_limits() {
    let e = err(&two_links(
        r#"<joint name="weld" type="fixed"><parent link="a"/><child link="b"/></joint>"#,
    ));
    assert!(e.to_string().contains("no movable joint"), "{e}");
    let e = err(&two_links(&z_joint(
        "j",
        "revolute",
        "a",
        "b",
        [0.0; 3],
        Some((0.5, 0.5)),
    )));
    assert!(
        e.to_string().contains("joint \"j\"") && e.to_string().contains("zero width"),
        "{e}"
    );
    // a revolute joint without <limit> has zero width too (and is told about continuous)
    let e = err(&two_links(&z_joint(
        "j", "revolute", "a", "b", [0.0; 3], None,
    )));
    assert!(e.to_string().contains("continuous"), "{e}");
}

#[test]
fn masses_and_inertias() {
    let j = z_joint("j", "continuous", "a", "b", [0.0; 3], None);
    let neg = format!(
        r#"<robot name="r"><link name="a"/>{}{j}</robot>"#,
        point_link("b", -1.0, [1.0, 0.0, 0.0])
    );
    let e = err(&neg);
    assert!(
        e.to_string().contains("link \"b\" inertial") && e.to_string().contains(">= 0"),
        "{e}"
    );
    let bad = format!(
        r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>{j}</robot>"#
    );
    let e = err(&bad);
    assert!(e.to_string().contains("not positive semi-definite"), "{e}");
    // a slender rod along x (no moment about its axis) is a body: it loads
    let rod = format!(
        r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>{j}</robot>"#
    );
    let c = parse(&rod, "t.urdf", &UrdfOptions::default()).unwrap();
    let mut m = vec![0.0; 1];
    c.mass_matrix(&[0.2], &mut m);
    assert!((m[0] - 1.0).abs() < 1e-15, "{m:?}");
    // the same tensor on the base link, which no joint moves, is not read
    // (real files carry placeholders there: Unitree's b1-z1 has all six 1e-6)
    let base_bad = format!(
        r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>{}{j}</robot>"#,
        point_link("b", 1.0, [1.0, 0.0, 0.0])
    );
    let good = format!(
        r#"<robot name="r"><link name="a"/>{}{j}</robot>"#,
        point_link("b", 1.0, [1.0, 0.0, 0.0])
    );
    let (c1, c2) = (
        parse(&base_bad, "t.urdf", &UrdfOptions::default()).unwrap(),
        parse(&good, "t.urdf", &UrdfOptions::default()).unwrap(),
    );
    let (mut m1, mut m2) = (vec![0.0; 1], vec![0.0; 1]);
    c1.mass_matrix(&[0.3], &mut m1);
    c2.mass_matrix(&[0.3], &mut m2);
    assert_eq!(m1, m2);
    // a joint that moves no mass: a massless link, or a point on the axis
    let none = format!(r#"<robot name="r"><link name="a"/><link name="b"/>{j}</robot>"#);
    let e = err(&none);
    assert!(
        matches!(&e, RobotError::NoMass { joint, .. } if joint == "j"),
        "{e}"
    );
    assert!(e.to_string().contains("armature"), "{e}");
    let on_axis = format!(
        r#"<robot name="r"><link name="a"/>{}{j}</robot>"#,
        point_link("b", 1.0, [0.0, 0.0, 0.3])
    );
    assert!(matches!(err(&on_axis), RobotError::NoMass { .. }));
    // ... which armature makes valid
    let opts = UrdfOptions {
        armature: 0.1,
        ..UrdfOptions::default()
    };
    let c = parse(&none, "t.urdf", &opts).unwrap();
    assert_eq!(c.dof(), 1);
    let opts = UrdfOptions {
        armature: -0.1,
        ..UrdfOptions::default()
    };
    assert!(matches!(
        parse(&none, "t.urdf", &opts),
        Err(RobotError::Option { .. })
    ));
}

#[test]
fn joint_types_that_are_refused() {
    for kind in ["floating", "planar"] {
        let e = err(&two_links(&format!(
            r#"<joint name="free" type="{kind}"><parent link="a"/><child link="b"/></joint>"#
        )));
        assert!(
            matches!(&e, RobotError::JointType { joint, .. } if joint == "free"),
            "{e}"
        );
        assert!(e.to_string().contains(kind), "{e}");
    }
    let doc = format!(
        r#"<robot name="r"><link name="a"/>{}{}{}{}</robot>"#,
        point_link("b", 1.0, [1.0, 0.0, 0.0]),
        point_link("c", 1.0, [1.0, 0.0, 0.0]),
        z_joint("j1", "continuous", "a", "b", [0.0; 3], None),
        r#"<joint name="follower" type="continuous"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><mimic joint="j1" multiplier="1"/></joint>"#,
    );
    let e = err(&doc);
    assert!(
        matches!(&e, RobotError::JointType { joint, .. } if joint == "follower"),
        "{e}"
    );
    assert!(e.to_string().contains("j1"), "{e}");
}

// A tree with movable joints on two branches needs base/tip; the message
// names the branch links. With them, the chain is taken and the other
// branch rides along rigidly.
#[test]
fn branches_need_base_and_tip() {
    let doc = format!(
        r#"<robot name="r"><link name="a"/>{}{}{}{}{}{}</robot>"#,
        point_link("b", 1.0, [1.0, 0.0, 0.0]),
        point_link("left", 1.0, [1.0, 0.0, 0.0]),
        point_link("right", 1.0, [1.0, 0.0, 0.0]),
        z_joint("j", "continuous", "a", "b", [0.0; 3], None),
        z_joint("jl", "continuous", "b", "left", [1.0, 0.0, 0.0], None),
        z_joint("jr", "continuous", "b", "right", [1.0, 0.0, 0.0], None),
    );
    let e = err(&doc);
    let msg = e.to_string();
    assert!(
        msg.contains("\"left\"") && msg.contains("\"right\"") && msg.contains("base=LINK,tip=LINK"),
        "{msg}"
    );
    let opts = UrdfOptions {
        tip: Some("left".into()),
        ..UrdfOptions::default()
    };
    let c = parse(&doc, "t.urdf", &opts).unwrap();
    assert_eq!((c.dof(), c.tip.as_str()), (2, "left"));
    // "right" is held at q = 0 and moves with body 1: 2 kg at the elbow's body
    assert!((c.bodies[0].mass - 2.0).abs() < 1e-15);
    let bad = UrdfOptions {
        base: Some("left".into()),
        tip: Some("right".into()),
        ..UrdfOptions::default()
    };
    let e = parse(&doc, "t.urdf", &bad).unwrap_err();
    assert!(e.to_string().contains("not below"), "{e}");
    let bad = UrdfOptions {
        tip: Some("nowhere".into()),
        ..UrdfOptions::default()
    };
    let e = parse(&doc, "t.urdf", &bad).unwrap_err();
    assert!(e.to_string().contains("no such link"), "{e}");
}

// Vendor extensions of real files: drake namespaces, gazebo, transmission,
// frame, self_collision_checking, ros2_control, package:// meshes, capsule
// geometry; both shipped arms have some.
#[test]
fn extensions_are_tolerated() {
    let doc = r#"<?xml version="1.0"?>
<robot name="r" xmlns:drake="http://drake.mit.edu">
  <link name="a"><visual><geometry><mesh filename="package://x/a.dae"/></geometry></visual></link>
  <link name="b">
    <inertial><mass value="1"/><origin xyz="1 0 0"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><geometry><drake:capsule radius="1" length="2"/></geometry></collision>
    <self_collision_checking><geometry><capsule radius="0.1" length="0.2"/></geometry></self_collision_checking>
  </link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1" drake:acceleration="10"/>
    <drake:rotor_inertia value="0.1"/><drake:gear_ratio value="100"/>
  </joint>
  <frame name="tcp" link="b" xyz="0 0 0.1" rpy="0 0 0"/>
  <gazebo reference="b"><selfCollide>true</selfCollide></gazebo>
  <transmission name="t"><type>SimpleTransmission</type><joint name="j"/></transmission>
  <drake:collision_filter_group name="g"><drake:member link="a"/></drake:collision_filter_group>
</robot>"#;
    let c = parse(doc, "t.urdf", &UrdfOptions::default()).unwrap();
    assert_eq!(c.dof(), 1);
    for name in ["panda", "ur5e"] {
        let c = load(&robot(name), &UrdfOptions::default()).unwrap();
        assert_eq!(c.dof(), if name == "panda" { 7 } else { 6 });
    }
}
