//! What can go wrong reading a robot.

use thiserror::Error;

/// Why a URDF file does not give an arm. Every message names the file and
/// the element, and says what would be valid.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RobotError {
    /// The file cannot be read.
    #[error("{file}: cannot read the URDF file: {reason}")]
    Read {
        /// The file.
        file: String,
        /// The system's reason.
        reason: String,
    },
    /// The file is not well-formed XML.
    #[error("{file}:{line}:{column}: malformed XML: {reason}")]
    Xml {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What the XML reader found.
        reason: String,
    },
    /// Well-formed XML that is not a URDF robot (as the URDF reader says).
    #[error("{file}: not a valid URDF robot: {reason}")]
    Urdf {
        /// The file.
        file: String,
        /// What the URDF reader found.
        reason: String,
    },
    /// An element with a value that is not valid.
    #[error("{file}: {element}: {reason}")]
    Element {
        /// The file.
        file: String,
        /// The element, e.g. `joint \"elbow\"` or `link \"forearm\" inertial`.
        element: String,
        /// What is wrong and what would be valid.
        reason: String,
    },
    /// A joint type the arm metric does not take, on the chain.
    #[error("{file}: joint \"{joint}\" is {kind}: {reason}")]
    JointType {
        /// The file.
        file: String,
        /// The joint's name.
        joint: String,
        /// Its type (`mimic`, `floating`, `planar`, `spherical`).
        kind: String,
        /// Why, and what would be valid.
        reason: String,
    },
    /// The link tree is not a chain and no `base`/`tip` were given, or they
    /// do not name a chain.
    #[error("{file}: {reason}")]
    Chain {
        /// The file.
        file: String,
        /// What is wrong and what would be valid.
        reason: String,
    },
    /// A joint moves no mass (a zero column of the mass matrix).
    #[error(
        "{file}: joint \"{joint}\" moves no mass (M(q) is singular: its diagonal entry is {diagonal:e}); give the links it moves an <inertial>, or give every joint a rotor inertia with armature=A (A > 0, kg m^2 or kg)"
    )]
    NoMass {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
        /// Its diagonal entry of `M`.
        diagonal: f64,
    },
    /// The mass matrix is singular (joints that move the same mass the same
    /// way).
    #[error(
        "{file}: the mass matrix M(q) is singular at q = {q:?} (joints {joints}); give every joint a rotor inertia with armature=A (A > 0)"
    )]
    Singular {
        /// The file.
        file: String,
        /// The joint values.
        q: Vec<f64>,
        /// The joint names.
        joints: String,
    },
    /// An option of the specification is not valid.
    #[error("urdf option {name}: {reason}")]
    Option {
        /// The option.
        name: String,
        /// What is wrong and what would be valid.
        reason: String,
    },
}
