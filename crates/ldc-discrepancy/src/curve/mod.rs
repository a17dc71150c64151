//! Star and extreme discrepancy of curves (paper eq. 8, docs/MATH.md sections 2.4-2.6):
//! `D(C) = sup_R |l(R)/L - vol(R)|` over boxes `R = [0, r]` (star) or
//! `R = [c, r]` (extreme), `l(R)` the length of the polyline inside `R`.
//!
//! * [`curve_star_exact_2d`]: exact star discrepancy in 2D. `l([0,a]x[0,b])`
//!   is piecewise linear in `(a, b)`, with kinks on the vertical and
//!   horizontal lines through the vertices and on the segments themselves;
//!   `F = l/L - ab` has no interior extremum on a linear piece, so `sup |F|`
//!   is attained at a vertex of that arrangement (including the one-sided
//!   limits where an axis-parallel segment makes `l` jump: open and closed
//!   boxes) or at the critical point of the quadratic `F` along a segment.
//!   We sweep every vertical line, every horizontal line and every oblique
//!   segment; `O(n^2 log n)`, parallel over lines.
//! * [`curve_extreme_exact_2d`]: exact extreme discrepancy in 2D, by the
//!   direct algorithm of `extreme2d` (strip scans, a branch and bound over
//!   strip pairs, exactly solved 4D cells); the cell engine (`cells`, exact
//!   mode, [`curve_exact_2d_cells`]) is the independent cross-check.
//! * [`curve_bounds`]: certified `[lower, upper]` in any `d`. Best-first
//!   branch and bound over cells of box parameters; on every cell the
//!   segments whose clipped length is linear there are folded into an
//!   affine model (`F = affine - vol` is multilinear: its extremes are at
//!   the cell's vertices, exactly), only the others ("kinked", bracketed by
//!   monotonicity of `l`, the docs/MATH.md section 2.5 bracketing) are passed down,
//!   so the slack of a cell is the variation of a few segments, not of the
//!   whole curve. Cells are refined in fixed-size batches evaluated in
//!   parallel: the result does not depend on the thread count.

//!
//! Every entry point takes a [`Polyline`] and a [`CurveOptions`] and
//! returns [`Bounds`]; an expired [`Budget`] (time, or work counted in cells,
//! strips and scans evaluated) returns the bounds reached with
//! `exact = false` and `stopped` set, never an error.

mod cells;
mod extreme2d;
mod star2d;

use crate::{Bounds, DiscrepancyError, Polyline};
use ldc_core::search::same;
use ldc_core::{Budget, Par};
use std::cmp::Ordering;

/// Which boxes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveMeasure {
    /// Anchored boxes `[0, r]`.
    Star,
    /// Any axis-parallel box `[c, r]`.
    Extreme,
}

/// Options of every curve discrepancy entry point.
#[derive(Clone, Debug)]
pub struct CurveOptions {
    /// Requested `upper - lower` of the certified bounds (default `1e-4`;
    /// not used by the exact 2D algorithms).
    pub gap: f64,
    /// Budget (default: a work limit of `50_000_000` units, no time
    /// limit). A unit is a cell evaluated (the cell engine), a strip pair,
    /// 4D cell or segment scan (the exact 2D extreme algorithm); the exact
    /// 2D star sweep (`O(n^2 log n)`, 0.4 s for 1400 segments) honours
    /// only time and cancellation, checked between sweeps. Checked between
    /// batches of work.
    pub budget: Budget,
    /// Threads.
    pub par: Par,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            gap: 1e-4,
            budget: Budget::work(50_000_000),
            par: Par::Auto,
        }
    }
}

/// Star or extreme discrepancy: exact in 2D (both measures), certified to
/// `options.gap` otherwise.
///
/// ```
/// use ldc_discrepancy::{curve_discrepancy, CurveMeasure, CurveOptions, Polyline, PointSet};
/// let diag = Polyline::from_vertices(&PointSet::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap()).unwrap();
/// let d = curve_discrepancy(&diag, CurveMeasure::Star, &CurveOptions::default()).unwrap();
/// assert!(d.exact && (d.upper - 0.25).abs() < 1e-15);
/// ```
pub fn curve_discrepancy(
    curve: &Polyline,
    measure: CurveMeasure,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    match (measure, curve.d()) {
        (CurveMeasure::Star, 2) => curve_star_exact_2d(curve, options),
        (CurveMeasure::Extreme, 2) => curve_extreme_exact_2d(curve, options),
        _ => curve_bounds(curve, measure, options),
    }
}

/// Exact star discrepancy of a 2D polyline by sweeps (module docs);
/// `options.gap` is not used.
pub fn curve_star_exact_2d(
    curve: &Polyline,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    star2d::star_exact_2d(curve, options.par, &options.budget.start())
}

/// Exact extreme discrepancy of a 2D polyline (paper eq. 8; the direct
/// algorithm of the `extreme2d` module: strip scans, branch and bound over
/// strip pairs, exactly solved 4D cells). `options.gap` is not used;
/// `options.budget` bounds the work (scans, cells, line enumerations) and
/// the wall-clock time.
///
/// ```
/// use ldc_discrepancy::curve::{curve_extreme_exact_2d, CurveOptions};
/// use ldc_discrepancy::{PointSet, Polyline};
/// // a horizontal segment at height 0.3: the thin box around it has l = L, vol -> 0
/// let h = Polyline::from_vertices(&PointSet::new(vec![0.0, 0.3, 1.0, 0.3], 2).unwrap()).unwrap();
/// let d = curve_extreme_exact_2d(&h, &CurveOptions::default()).unwrap();
/// assert!(d.exact && (d.upper - 1.0).abs() < 1e-14);
/// ```
pub fn curve_extreme_exact_2d(
    curve: &Polyline,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    check_2d(
        curve,
        "the exact curve extreme discrepancy",
        "exact only in d = 2; use the certified bounds (curve_bounds) elsewhere",
    )?;
    extreme2d::extreme_exact_2d(curve, options)
}

/// Exact 2D values by the cell engine in exact mode, star or extreme (a
/// second, independent algorithm for the star sweep; for tests).
#[doc(hidden)]
pub fn curve_exact_2d_cells(
    curve: &Polyline,
    measure: CurveMeasure,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    check_2d(curve, "the exact cell engine", "d = 2")?;
    let model = cells::Model::new(curve, measure == CurveMeasure::Extreme);
    cells::branch_and_bound(&model, 0.0, true, options)
}

/// Certified bounds, any dimension (branch and bound, module docs).
pub fn curve_bounds(
    curve: &Polyline,
    measure: CurveMeasure,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    curve.check_nonempty()?;
    if !(options.gap > 0.0 && options.gap.is_finite()) {
        return Err(DiscrepancyError::InvalidParameter {
            name: "gap",
            value: options.gap.to_string(),
            valid: "a finite number > 0",
        });
    }
    let model = cells::Model::new(curve, measure == CurveMeasure::Extreme);
    cells::branch_and_bound(&model, options.gap, false, options)
}

/// The checks of the exact 2D algorithms: a non-empty polyline in `d = 2`
/// (`what` and `valid` name the algorithm and the alternative in the error).
fn check_2d(
    curve: &Polyline,
    what: &'static str,
    valid: &'static str,
) -> Result<(), DiscrepancyError> {
    curve.check_nonempty()?;
    if curve.d() != 2 {
        return Err(DiscrepancyError::UnsupportedDimension {
            what,
            d: curve.d(),
            valid,
        });
    }
    Ok(())
}

fn total_order(a: &f64, b: &f64) -> Ordering {
    a.total_cmp(b)
}
