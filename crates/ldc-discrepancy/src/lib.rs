//! # ldc-discrepancy: how uniform is a point set or a curve?
//!
//! Modules (filled by issues 5 and 6):
//! * L2 family of point sets (Warnock L2-star, centered, wrap-around, mixture);
//! * the ergodic metric of Mathew and Mezic, for points and polylines;
//! * star and extreme discrepancy of curves (paper eq. 8);
//! * the L-infinity star discrepancy of point sets (paper eq. 1), in `star`.
//!
//! ```
//! use ldc_discrepancy::PointSet;
//! let p = PointSet::new(vec![0.25, 0.75, 0.75, 0.25], 2).unwrap();
//! assert_eq!(p.n(), 2);
//! ```
#![warn(missing_docs)]

pub mod curve;
pub mod ergodic;
mod error;
pub mod l2;
mod points;
mod polyline;
pub mod star;

pub use curve::{curve_discrepancy, curve_star_exact_2d, CurveBounds, CurveMeasure, CurveOptions};
pub use ergodic::{ergodic_points, ergodic_polyline, ErgodicParams};
pub use error::DiscrepancyError;
pub use l2::{l2_discrepancy, l2_discrepancy_with, L2Discrepancy, L2Kind, L2Method};
pub use points::PointSet;
pub use polyline::Polyline;
