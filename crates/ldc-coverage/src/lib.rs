//! # ldc-coverage: how well does a path cover a floor with a sensor?
//!
//! A robot moves at unit speed along a path `gamma` in a flat domain
//! `Omega` and senses everything within radius `r` (docs/MATH.md section 8;
//! the derivations and the accuracy proof are in docs/coverage.md). For
//! such a path this crate measures
//!
//! * the **footprint coverage** `P(L) = |Omega ∩ U_{s<=L} B(gamma(s), r)| / |Omega|`
//!   at normalised lengths `tau = 2 r L / |Omega|`, beside Koopman's
//!   references ([`koopman`]);
//! * the **expected detection length** of a uniform stationary target,
//!   `int_0^L (1 - P(l)) dl`, and the fraction never detected;
//! * the **cover length** `T_cov = min {L : P(L) = 1}`;
//! * the **ergodic metric** (docs/MATH.md section 2.3) of the path;
//! * the **turns** and the total turning angle,
//!
//! all but the last two from one raster pass that keeps, per pixel, the
//! first arc length at which the sensor reaches it ([`coverage`]). Every
//! fraction comes with certified bounds and a high-probability error bound
//! ([`Accuracy`]), within `1e-3` by default.
//!
//! It also builds the classical **baselines** ([`baseline`]): boustrophedon,
//! square spiral, generalised Hilbert curve, random walk and Spectral
//! Multiscale Coverage.
//!
//! Paths follow the workspace's curve contract (rows `s, x, y`, a repeated
//! `s` is a jump: [`Path`]); domains are the unit square, rectangles and
//! floor plans (the free cells of an occupancy grid, [`FloorMap`] from
//! `ldc-floor`): [`Domain`].
//!
//! ```
//! use ldc_coverage::*;
//! // A boustrophedon planned for R = 0.05 covers the square at its end ...
//! let o = BaselineOptions { radius: 0.05, ..Default::default() };
//! let path = baseline(Pattern::Boustrophedon, &o, &Domain::UnitSquare).unwrap();
//! let opts = CoverageOptions { radius: 0.05, taus: vec![0.5, 1.0], ..Default::default() };
//! let rep = coverage(&path, &Domain::UnitSquare, &opts).unwrap();
//! assert!(rep.cover_length.is_some() && rep.uncovered == 0.0);
//! // ... and sweeps like an exhaustive search: P = min(1, tau) up to the
//! // turns along the walls.
//! assert!((rep.coverage[0].fraction - koopman::exhaustive(0.5)).abs() < 0.05);
//! assert!(rep.accuracy.met);
//! // A random walk only approaches coverage.
//! let o = BaselineOptions { radius: 0.05, length: 30.0, ..o };
//! let walk = baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).unwrap();
//! let rep = coverage(&walk, &Domain::UnitSquare, &opts).unwrap();
//! assert!(rep.coverage[1].fraction < 1.0);
//! ```
#![warn(missing_docs)]

mod baseline;
mod domain;
mod ergodic;
mod error;
pub mod koopman;
mod path;
mod raster;
mod report;
mod scenarios;
mod shares;
mod timed;
mod turns;

pub use baseline::{baseline, BaselineOptions, Pattern};
pub use domain::{Domain, Rect};
pub use error::{BaselineError, CoverageError, DomainError, PathError};
pub use ldc_floor::FloorMap;
pub use path::Path;
pub use report::{
    coverage, Accuracy, Bound, CoverBounds, CoverageOptions, CoveragePoint, CoverageReport,
    FAILURE_PROBABILITY, MAX_PIXELS,
};
pub use scenarios::{
    scenario_fractions, scenarios, Interrupted, RadiusPoint, ReportWithScenarios, Scenarios,
    UNKNOWN_RADII,
};
pub use timed::{coverage_by_time, TimePoint, Timing};
pub use turns::DEFAULT_TURN_THRESHOLD;
