//! # ldcurves
//!
//! Continuous curves that cover space uniformly: their *length* inside any
//! region is proportional to the region's volume, so a robot driving one at
//! constant speed covers equal area in equal time and can stop at any moment.
//!
//! This is the facade of the workspace: it re-exports each concern's crate
//! and composes them. The `ldc` command line is a crate of its own
//! (`ldc-cli`), built on this one.
//!
//! ```
//! use ldcurves::prelude::*;
//! // A class C (billiard) curve in the unit square along the golden direction.
//! let curve = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
//! let p = curve.position(1000.0);
//! assert!(p.iter().all(|x| (0.0..=1.0).contains(x)));
//! ```
//!
//! A configuration space of your own is a [`metric::Metric`]: the tensor in
//! normalised coordinates, the boundary rule of each axis and the
//! coordinate it depends on (checked). The fair curve, its samples at equal
//! Riemannian arc length and the fairness measure come with it:
//!
//! ```
//! use ldcurves::fair::measure::{compare, Region, ShareOptions};
//! use ldcurves::prelude::*;
//! use nalgebra::{SMatrix, SVector};
//! // A tube whose circumference varies along it: g = diag(1, (1 + u1)^2).
//! #[derive(Clone)]
//! struct Tube;
//! impl Metric<2> for Tube {
//!     fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
//!         SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, (1.0 + u[0]).powi(2))
//!     }
//!     fn boundaries(&self) -> [Boundary; 2] {
//!         [Boundary::Reflect, Boundary::Wrap]
//!     }
//!     fn dependence(&self) -> Dependence {
//!         Dependence::One(0)
//!     }
//!     fn describe(&self) -> String {
//!         "tube".into()
//!     }
//! }
//! let curve = FairCurve::builder(Tube)
//!     .direction(SVector::from([0.3, 1.0]))
//!     .build()
//!     .unwrap();
//! let samples = curve.midpoint_samples(50_000, 0.02).unwrap();
//! // Length fractions track the area shares (the wide end has more area).
//! let bands = Region::bands(0, 2).unwrap();
//! let c = compare(&Tube, &samples, &bands, &ShareOptions::default()).unwrap();
//! assert!((c.shares()[1] - 1.75 / 3.0).abs() < 1e-12);
//! assert!(c.worst().error < 5e-3);
//! ```
//!
//! Floor plans with obstacles ([`floor`]): occupancy grids, the billiard
//! that covers their free space uniformly, and exact measures of how
//! uniformly a path covers a plan (docs/MATH.md section 9):
//!
//! ```
//! use ldcurves::floor::{cell_shares, TextOptions};
//! use ldcurves::prelude::*;
//! // A room with a pillar (first line = top row; `#` occupied).
//! let map = FloorMap::from_text("......\n..##..\n......\n", &TextOptions::default()).unwrap();
//! let billiard = Billiard::new(&map, &BilliardOptions::default()).unwrap(); // golden slope
//! let path: Vec<[f64; 2]> = billiard.polyline(500.0).unwrap().map(|v| v.x).collect();
//! // every free cell gets close to its fair share 1/16 of the length
//! assert!(cell_shares(&map, &path).unwrap().worst_relative_error() < 0.5);
//! ```
#![warn(missing_docs)]
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;

/// The shared foundations of every crate, by name: run-time budgets
/// ([`Budget`], [`Meter`], [`Stop`]), thread counts ([`Par`]), boundary
/// rules ([`Boundary`]), double-double arithmetic ([`Dd`]), exact sums
/// ([`ExactSum`]) and the length of a segment inside a box
/// ([`segment_box_length`], the measure of a path's share of a cell), and
/// the curve-CSV contract ([`curve_jumps`]: a repeated `s` is a jump).
pub use ldc_core::{
    curve_jumps, exact::ExactSum, geom::segment_box_length, ArcLengthError, Boundary,
    BoundaryParseError, Budget, BudgetError, Dd, Meter, Par, ParError, Stop,
};
pub use ldc_cube as cube;
pub use ldc_metric as metric;
pub use ldc_robot as robot;

pub mod dynamic;
mod error;
pub mod fair;
pub use error::Error;
pub use ldc_coverage as coverage;
pub use ldc_discrepancy as discrepancy;
pub use ldc_floor as floor;
pub use ldc_mission as mission;

pub mod boxes;

/// The types most programs need.
pub mod prelude {
    pub use crate::fair::{FairCurve, RolledCurve};
    pub use ldc_core::{Boundary, Par};
    pub use ldc_cube::{CubeCurve, Direction};
    pub use ldc_fair::measure::{volume_share, Region, ShareOptions};
    pub use ldc_fair::{Reparam, SolveOptions};
    pub use ldc_floor::{Billiard, BilliardOptions, FloorMap};
    pub use ldc_metric::{Dependence, Embedding, Metric, Space};
}
