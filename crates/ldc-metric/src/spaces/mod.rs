//! The built-in spaces, in normalised coordinates `p in [0,1]^D` (the
//! paper's parameter order, each parameter mapped affinely to `[0,1]`).
//!
//! Every space gives its metric in closed form (the [`crate::Metric`] impl)
//! and an embedding (the [`crate::Embedding`] impl); the tests check the
//! closed form against `J^T J` of an embedding by automatic differentiation
//! (for the three-link arm, of its mass-weighted link ends [`Arm3Links`]:
//! its embedding proper is the end effector).

use crate::embed::Real;
use crate::MetricError;
use nalgebra::SVector;
use std::f64::consts::PI;

mod arms;
mod cone;
mod cube;
mod so3;
mod star;
mod surfaces;
mod terrain;
mod urdf;

pub use arms::{planar_arm_kinetic_metric, Arm2, Arm3, Arm3Links};
pub use cone::Cone;
pub use cube::Euclidean;
pub(crate) use cube::CUBE;
pub use so3::So3Zone;
pub use star::{Fourier, StarAnnulus, MAX_HARMONIC};
pub use surfaces::{Annulus, SphereZone, Torus};
pub use terrain::Terrain;
pub use urdf::{RobotArm, UrdfArm};

pub(crate) const TAU: f64 = 2.0 * PI;

pub(crate) fn k<T: Real>(x: f64) -> T {
    <T as From<f64>>::from(x)
}

pub(crate) fn param(
    space: &'static str,
    name: &'static str,
    value: f64,
    ok: bool,
    valid: &str,
) -> Result<(), MetricError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(MetricError::Parameter {
            space,
            name,
            value,
            valid: valid.to_string(),
        })
    }
}

/// Golden direction `(1, (sqrt5-1)/2)`.
pub(crate) fn golden2() -> SVector<f64, 2> {
    SVector::from([1.0, (5.0_f64.sqrt() - 1.0) / 2.0])
}
