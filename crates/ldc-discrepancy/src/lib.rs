//! # ldc-discrepancy: how uniform is a point set or a curve?
//!
//! * `l2`: the L2 family of point sets (Warnock's L2-star, Hickernell's
//!   centered, wrap-around and mixture discrepancies) with the definitions of
//!   `scipy.stats.qmc.discrepancy`, accurate to about `1e-15` relative
//!   (double-double constants, single sums and reductions; i-j symmetry),
//!   bitwise independent of the thread count; L2-star in `O(n log n)` (2D)
//!   and `O(n log^2 n)` (3D).
//! * `ergodic`: the ergodic metric of Mathew and Mezic with the paper's
//!   weights, for point sets and (exactly, per segment) for polylines.
//! * [`curve`]: star and extreme discrepancy of polylines (paper eq. 8):
//!   exact star discrepancy in 2D, certified `[lower, upper]` in any `d`.
//! * `star`: the L-infinity star discrepancy of point sets (eq. 1).
//! * [`mod@dispersion`]: the covering radius of point sets (exact in 2D,
//!   certified bounds in any `d`).
//!
//! Inputs are validated once: [`PointSet`] (row-major `n x d` in `[0,1]^d`)
//! and [`Polyline`]; every entry point takes one of them, and every error
//! is a [`DiscrepancyError`]. Threads are explicit ([`ldc_core::Par`]).
//!
//! Every bounded measure (star of point sets, star and extreme of
//! polylines) returns one [`Bounds`] (`lower`, `upper`, `exact`, the
//! witness box where there is one) and takes its options ([`StarOptions`],
//! [`CurveOptions`]) with one [`ldc_core::Budget`] (time, work,
//! cancellation). An expired budget is not an error: the bounds reached
//! come back with `exact = false` and `stopped` set.
//!
//! ```
//! use ldc_core::Par;
//! use ldc_discrepancy::*;
//! // Points: the four centres of the quadrants.
//! let p = PointSet::new(vec![0.25, 0.25, 0.25, 0.75, 0.75, 0.25, 0.75, 0.75], 2).unwrap();
//! let cd = l2_discrepancy(&p, L2Kind::Centered, Par::Seq).unwrap();
//! assert!(cd.squared() > 0.0 && cd.scipy() == cd.squared()); // scipy reports CD squared
//! // A curve: the diagonal of the square has star discrepancy exactly 1/4.
//! let diag = Polyline::from_vertices(&PointSet::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap()).unwrap();
//! let d = curve_discrepancy(&diag, CurveMeasure::Star, &CurveOptions::default()).unwrap();
//! assert!(d.exact && (d.upper - 0.25).abs() < 1e-15);
//! // Its ergodic metric (k_i in 0..9): the reference value.
//! let phi2 = ergodic_polyline(&diag, ErgodicParams::default(), Par::Seq).unwrap();
//! assert!((phi2 - 0.25336390784746216).abs() < 1e-15);
//! ```
#![warn(missing_docs)]

mod cost;
pub mod curve;
pub mod dispersion;
mod ergodic;
mod error;
mod l2;
pub mod l2_update;
mod points;
mod polyline;
mod result;
pub mod sequences;
pub mod star;

pub use cost::{ergodic_cost_estimate, l2_cost_estimate, l2_cost_estimate_with, ErgodicInput};
pub use curve::{
    curve_bounds, curve_discrepancy, curve_extreme_exact_2d, curve_star_exact_2d, CurveMeasure,
    CurveOptions,
};
pub use dispersion::{dispersion, Dispersion, DispersionOptions};
pub use ergodic::{ergodic_points, ergodic_polyline, ErgodicParams};
pub use error::DiscrepancyError;
pub use l2::{
    kronecker_prefix, l2_algorithm, l2_discrepancy, l2_discrepancy_with, l2_evaluate,
    l2_evaluate_in_place, l2_prefix, L2Discrepancy, L2Kind, L2Method, L2Partial, Weights,
    METHOD_NAMES,
};
pub use ldc_core::{Budget, Stop};
pub use points::PointSet;
pub use polyline::Polyline;
pub use result::{Bounds, BoxKind, BoxWitness};
pub use star::{star_discrepancy, StarMethod, StarOptions};
