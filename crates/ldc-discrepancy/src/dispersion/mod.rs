//! The dispersion (covering radius) of a point set: the largest distance
//! from a point of `[0, 1]^d` to the nearest point of the set,
//! `disp(P) = sup_{u in [0,1]^d} min_i |u - x_i|` (Euclidean; docs/qmc.md,
//! "Dispersion").
//!
//! * `d = 1`: in closed form from the sorted coordinates;
//! * `d = 2`: exactly (to rounding), as the largest distance from a point
//!   to a vertex of its Voronoi cell clipped to the square (the maximum of
//!   a distance over a convex polygon is at a vertex; the vertices are the
//!   Voronoi vertices inside, the edges' crossings of the boundary and the
//!   corners);
//! * any `d`: certified `[lower, upper]` to a gap by branch and bound over
//!   boxes ([`ldc_core::search`]): a box's bound is the smallest over the
//!   points of the distance to the box's farthest corner, its value the
//!   distance from its centre to the nearest point.
//!
//! ```
//! use ldc_discrepancy::dispersion::{dispersion, DispersionOptions};
//! use ldc_discrepancy::PointSet;
//! // one point at the centre of the square: half the diagonal
//! let p = PointSet::new(vec![0.5, 0.5], 2).unwrap();
//! let r = dispersion(&p, &DispersionOptions::default()).unwrap();
//! assert!(r.bounds.exact && (r.bounds.lower - 0.5f64.sqrt()).abs() < 1e-15);
//! ```

mod search;
mod voronoi2d;

use crate::{Bounds, DiscrepancyError, PointSet};
use ldc_core::{Budget, Par};
use std::time::Duration;

/// Options of [`dispersion`].
#[derive(Clone, Debug)]
pub struct DispersionOptions {
    /// Gap `upper - lower` of the certified bounds (`d >= 3`; default `1e-3`).
    pub gap: f64,
    /// Budget (default 60 s): an expired budget returns the bounds reached.
    pub budget: Budget,
    /// Threads.
    pub par: Par,
}

impl Default for DispersionOptions {
    fn default() -> Self {
        DispersionOptions {
            gap: 1e-3,
            budget: Budget::time(Duration::from_secs(60)),
            par: Par::Auto,
        }
    }
}

/// The dispersion of a point set: certified bounds (exact in `d <= 2`) and
/// the point of the cube attaining `lower`.
#[derive(Clone, Debug, PartialEq)]
pub struct Dispersion {
    /// `lower` (the distance from [`Dispersion::point`] to the nearest
    /// point of the set), `upper`, `exact`, `method` (`"closed-form-1d"`,
    /// `"voronoi-2d"` or `"bounds"`).
    pub bounds: Bounds,
    /// A point of `[0, 1]^d` whose distance to the set is `bounds.lower`.
    pub point: Vec<f64>,
}

/// The dispersion (covering radius) of `points` (module docs).
///
/// Errors: [`DiscrepancyError::InvalidParameter`] for a gap that is not a
/// finite number `> 0`.
pub fn dispersion(
    points: &PointSet,
    opts: &DispersionOptions,
) -> Result<Dispersion, DiscrepancyError> {
    if !(opts.gap.is_finite() && opts.gap > 0.0) {
        return Err(DiscrepancyError::InvalidParameter {
            name: "gap",
            value: opts.gap.to_string(),
            valid: "a finite number > 0 (e.g. 0.001)",
        });
    }
    let meter = opts.budget.start();
    match points.d() {
        1 => Ok(one_dimensional(points)),
        2 => voronoi2d::run(points, opts.par, &meter),
        _ => search::run(points, opts, &meter),
    }
}

/// The distance from `u` to the nearest point (brute force).
pub(crate) fn nearest(points: &PointSet, u: &[f64]) -> f64 {
    points
        .iter()
        .map(|x| dist2(x, u))
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

#[inline]
pub(crate) fn dist2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// `max(x_(1), 1 - x_(n), max_i (x_(i+1) - x_(i)) / 2)`.
fn one_dimensional(points: &PointSet) -> Dispersion {
    let mut xs = points.column(0);
    xs.sort_unstable_by(f64::total_cmp);
    let (first, last) = (xs[0], xs[xs.len() - 1]);
    let mut best = (first, 0.0);
    if 1.0 - last > best.0 {
        best = (1.0 - last, 1.0);
    }
    for w in xs.windows(2) {
        let h = (w[1] - w[0]) / 2.0;
        if h > best.0 {
            best = (h, w[0] + h);
        }
    }
    let v = nearest(points, &[best.1]);
    Dispersion {
        bounds: Bounds::exact(v, "closed-form-1d"),
        point: vec![best.1],
    }
}

#[cfg(test)]
mod tests;
