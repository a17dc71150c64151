//! # ldcurves
//!
//! Continuous curves that cover space uniformly: their *length* inside any
//! region is proportional to the region's volume, so a robot driving one at
//! constant speed covers equal area in equal time and can stop at any moment.
//!
//! This is the facade of the workspace: it re-exports each concern's crate
//! and composes them; the `ldc` command line lives in [`cli`].
//!
//! ```
//! use ldcurves::prelude::*;
//! // A class C (billiard) curve in the unit square along the golden direction.
//! let curve = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
//! let p = curve.position(1000.0);
//! assert!(p.iter().all(|x| (0.0..=1.0).contains(x)));
//! ```
#![warn(missing_docs)]
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;

pub use ldc_core as core;
pub use ldc_cube as cube;
pub use ldc_discrepancy as discrepancy;

pub mod cli;
pub mod coverage;

/// The types most programs need.
pub mod prelude {
    pub use ldc_core::Par;
    pub use ldc_cube::{Boundary, CubeCurve, Direction};
}
