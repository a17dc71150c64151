//! # ldc-cube: low-discrepancy curves in the unit d-cube
//!
//! The straight line `y(t) = x0 + t a` folded into `[0,1]^D` by one boundary
//! rule per axis (wrap or reflect) is a continuous-time analogue of the
//! Kronecker sequence: for a direction whose components (divided by the
//! unfolded periods) are rationally independent it is equidistributed, and
//! its curve discrepancy (paper eq. 8) decays like `log^(2+e) L / L`
//! (Theorems 1-3). The paper's classes are A (all wrap), B (axis 2 reflects)
//! and C (all reflect; continuous).
//!
//! ```
//! use ldc_cube::{CubeCurve, Direction};
//! let c = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
//! // The exact polyline: straight segments between wall events.
//! let total: f64 = c.polyline(10.0).unwrap().map(|s| s.length()).sum();
//! assert!((total - 10.0).abs() < 1e-12);
//! // Samples at equal arc-length steps into a caller buffer.
//! let mut buf = vec![nalgebra::SVector::<f64, 2>::zeros(); 1000];
//! c.fill_samples(0.01, 0, &mut buf).unwrap();
//! assert!((buf[500] - c.position(5.0)).norm() < 1e-14);
//! ```
//!
//! Positions are computed in closed form from the arc length with the unit
//! direction in double-double, so there is no drift: the error at arc
//! length `1e9` is about `1e-16`, not `1e-7`.
#![warn(missing_docs)]

mod curve;
mod direction;
mod error;
mod rational;

pub use curve::{
    check_length, Class, CubeCurve, Polyline, SampleError, Samples, Segment, MAX_ARC_LENGTH,
    MAX_STEPS, SAMPLE_BLOCK,
};
pub use direction::{generalised_golden, Direction, DirectionFamily};
pub use error::CubeError;
/// The per-axis boundary rule, shared with the metrics (defined in `ldc-core`).
pub use ldc_core::{Boundary, BoundaryParseError};
pub use rational::{best_rational_approximations, RationalApprox, RationalDirection};
