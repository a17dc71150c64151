//! # ldc-robot: robot arms from URDF files
//!
//! A URDF file ([`load`]) gives the serial chain from a base link to a tip
//! link: its movable joints (revolute, continuous, prismatic; fixed joints
//! are composed into their parent) and the rigid body each moves. The
//! chain's joint-space kinetic-energy metric is the mass matrix `M(q)`
//! ([`Chain::mass_matrix`], the composite-rigid-body algorithm,
//! docs/MATH.md section 7.5). The crate sits below `ldc-metric`, which
//! makes a chain a space (`urdf:FILE`, `ldc_metric::RobotArm`: the metric
//! `g = D M D` on the unit box, `D = diag(upper - lower)`, whose volume
//! density weighs joint space by its kinetic-energy volume).
//!
//! ```
//! use ldc_robot::{parse, UrdfOptions};
//! let urdf = r#"<robot name="pendulum">
//!   <link name="base"/>
//!   <link name="bob"><inertial><mass value="2"/><origin xyz="0.5 0 0"/>
//!     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
//!   <joint name="swing" type="revolute"><parent link="base"/><child link="bob"/>
//!     <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
//! </robot>"#;
//! let chain = parse(urdf, "pendulum.urdf", &UrdfOptions::default()).unwrap();
//! let mut m = [0.0];
//! chain.mass_matrix(&[0.3], &mut m);
//! // m r^2 = 2 * 0.25
//! assert!((m[0] - 0.5).abs() < 1e-12);
//! ```
#![warn(missing_docs)]

mod chain;
mod error;
mod pose;
mod urdf;

pub use chain::{Body, Chain, Joint, JointKind, MAX_JOINTS};
pub use error::RobotError;
pub use pose::{axis_angle, rpy_matrix, Pose};
pub use urdf::{load, parse, UrdfOptions};
