//! The L-infinity star discrepancy of a point set (paper eq. 1):
//! `D*(P) = sup_r | #(P in [0, r)) / n - vol [0, r) |` over `r in [0, 1]^d`.
//!
//! Computing it is NP-hard in the dimension, so there are three tools:
//!
//! * [`star_exact`]: `d = 1` in closed form, any `d >= 2` by the
//!   Dobkin-Eppstein-Mitchell (DEM) decomposition of the critical grid,
//!   `O(n^(1 + d/2))`, cells pruned against the best value so far, parallel
//!   over the first-axis slabs;
//! * [`star_bounds`]: certified `[lower, upper]` with `upper - lower <= gap`,
//!   by branch and bound over cells of upper corners in the spirit of
//!   Thiemard: half-open cells carry `#[0, a]` and their boundary points,
//!   each cell's bound is DEM's cell programme over the points that leave
//!   `a` on one axis only, the others replaced by one-axis terms that bound
//!   them from the safe side (exact when no other boundary point is left),
//!   and only cells whose bound exceeds `lower + gap` are split;
//! * [`star_heuristic`]: a lower bound by threshold accepting on the
//!   critical grid, with closed boxes snapped down to the points they hold
//!   (Winker-Fang; Gnewuch-Wahlstrom-Winzen), seeded and reproducible.
//!
//! [`star_discrepancy`] runs one of them or picks (`Auto`): exact when its
//! estimated cost fits the budget, certified bounds otherwise.
//!
//! The sup is over open boxes `[0, r)`; the excess of points is approached by
//! open boxes shrinking onto closed ones, so the attaining box reported is
//! either an open box (`vol - #/n` is the value) or a closed box
//! (`#/n - vol` is the value), see docs/MATH.md section 2.1.
//!
//! ```
//! use ldc_discrepancy::star::{star_exact, BoxKind};
//! use ldc_core::Par;
//! let g = (5f64.sqrt() - 1.0) / 2.0;
//! let r = star_exact(&[[g, g]], Par::Seq, None).unwrap();
//! assert!((r.value - g).abs() < 1e-15); // the open box [0, 1) x [0, g) is empty
//! assert_eq!(r.attained.kind, BoxKind::Open);
//! ```

mod bounds;
mod exact;
mod heuristic;
mod input;
mod rng;

pub use bounds::{star_bounds, BoundsOptions, StarBounds};
pub use heuristic::{star_heuristic, HeuristicOptions};

use crate::DiscrepancyError;
use input::Pts;
use ldc_core::Par;
use std::time::Duration;

/// Whether a box is the open `[0, r)` or the closed `[0, r]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoxKind {
    /// `[0, r)`: its local discrepancy is `vol - #/n` (too few points).
    Open,
    /// `[0, r]`: its local discrepancy is `#/n - vol` (too many points).
    Closed,
}

impl BoxKind {
    /// `"open"` or `"closed"`.
    pub fn name(self) -> &'static str {
        match self {
            BoxKind::Open => "open",
            BoxKind::Closed => "closed",
        }
    }
}

/// An anchored box and its local discrepancy.
#[derive(Clone, Debug, PartialEq)]
pub struct StarBox {
    /// Upper corner `r`.
    pub corner: Vec<f64>,
    /// Open or closed.
    pub kind: BoxKind,
    /// Points in the box (of that kind).
    pub count: usize,
    /// `r_1 r_2 ... r_d`, multiplied left to right.
    pub volume: f64,
    /// `vol - count/n` (open) or `count/n - vol` (closed).
    pub local: f64,
}

/// A value of the star discrepancy attained by a box.
#[derive(Clone, Debug, PartialEq)]
pub struct StarResult {
    /// The value (exact for [`star_exact`], a lower bound for the heuristic).
    pub value: f64,
    /// A box attaining it.
    pub attained: StarBox,
}

/// Exact star discrepancy and an attaining box.
///
/// `d = 1`: sorted coordinates (`1/(2n) + max_i |x_(i) - (2i-1)/(2n)|`);
/// `d >= 2`: the DEM decomposition, parallel per `par`. The value does not
/// depend on `par` or on the order of the points. `budget`, if set, stops the
/// computation with [`DiscrepancyError::TimeBudgetExceeded`] (carrying a lower bound).
pub fn star_exact<P: AsRef<[f64]>>(
    points: &[P],
    par: Par,
    budget: Option<Duration>,
) -> Result<StarResult, DiscrepancyError> {
    let p = Pts::from_rows(points)?;
    if p.d == 1 {
        return Ok(exact::exact_1d(&p));
    }
    exact_warm(&p, par, budget)
}

/// DEM from a zero starting bound (a heuristic warm start was tried: the
/// bound found by the first cells prunes as well, and the warm-up cost more).
fn exact_warm(p: &Pts, par: Par, budget: Option<Duration>) -> Result<StarResult, DiscrepancyError> {
    exact::exact_dem(p, par, budget, 0.0)
}

/// [`star_discrepancy`] of the crate's validated [`crate::PointSet`].
pub fn star_discrepancy_set(
    points: &crate::PointSet,
    opts: &StarOptions,
) -> Result<StarReport, DiscrepancyError> {
    let rows: Vec<&[f64]> = points.iter().collect();
    star_discrepancy(&rows, opts)
}

/// Brute force over the whole critical grid, `O(n^(d+1))`: a reference for
/// tests on tiny sets (a few dozen points in d <= 3). Same result as
/// [`star_exact`].
pub fn star_brute_force<P: AsRef<[f64]>>(points: &[P]) -> Result<StarResult, DiscrepancyError> {
    let p = Pts::from_rows(points)?;
    Ok(exact::brute_force(&p))
}

/// Which algorithm [`star_discrepancy`] should run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum StarMethod {
    /// [`star_exact`].
    Exact,
    /// [`star_bounds`].
    Bounds,
    /// [`star_heuristic`].
    Heuristic,
    /// Exact if its estimated cost fits the budget, else bounds.
    #[default]
    Auto,
}

impl StarMethod {
    /// `"exact"`, `"bounds"`, `"heuristic"` or `"auto"`.
    pub fn name(self) -> &'static str {
        match self {
            StarMethod::Exact => "exact",
            StarMethod::Bounds => "bounds",
            StarMethod::Heuristic => "heuristic",
            StarMethod::Auto => "auto",
        }
    }
}

/// Options of [`star_discrepancy`].
#[derive(Clone, Debug)]
pub struct StarOptions {
    /// Which method (default `Auto`).
    pub method: StarMethod,
    /// Gap for the bounds (default 0.01).
    pub gap: f64,
    /// Time budget (default 60 s). Exact stops at it, bounds return what
    /// they reached, the heuristic stops searching.
    pub budget: Duration,
    /// Threads.
    pub par: Par,
    /// Seed of the heuristic.
    pub seed: u64,
}

impl Default for StarOptions {
    fn default() -> Self {
        StarOptions {
            method: StarMethod::Auto,
            gap: 0.01,
            budget: Duration::from_secs(60),
            par: Par::Auto,
            seed: 0,
        }
    }
}

/// What [`star_discrepancy`] found.
#[derive(Clone, Debug)]
pub struct StarReport {
    /// The method that ran (never `Auto`).
    pub method: StarMethod,
    /// Whether `value` is the exact star discrepancy.
    pub exact: bool,
    /// The best value: exact, or the certified lower bound / heuristic value.
    pub value: f64,
    /// Certified lower bound (equals `value`).
    pub lower: f64,
    /// Certified upper bound, if known (exact: `value`; heuristic: none).
    pub upper: Option<f64>,
    /// A box attaining `value`.
    pub attained: StarBox,
}

/// Estimated seconds of [`star_exact`] on one core: `~2e-9 n^(1 + d/2)`,
/// calibrated on Halton sets (it prunes less on worse sets).
pub fn exact_cost_estimate(n: usize, d: usize) -> f64 {
    let n = n as f64;
    match d {
        0 | 1 => 1e-8 * n * n.max(2.0).log2(),
        _ => 2e-9 * n.powf(1.0 + d as f64 / 2.0),
    }
}

/// Star discrepancy by the method in `opts` (see the module docs).
pub fn star_discrepancy<P: AsRef<[f64]>>(
    points: &[P],
    opts: &StarOptions,
) -> Result<StarReport, DiscrepancyError> {
    let p = Pts::from_rows(points)?;
    if !(opts.gap.is_finite() && opts.gap > 0.0) {
        return Err(DiscrepancyError::InvalidParameter {
            name: "gap",
            value: opts.gap.to_string(),
            valid: "a finite number > 0 (e.g. 0.01)",
        });
    }
    let method = match opts.method {
        StarMethod::Auto => {
            let est = exact_cost_estimate(p.n, p.d) / opts.par.threads().max(1) as f64;
            if est <= opts.budget.as_secs_f64() {
                StarMethod::Exact
            } else {
                StarMethod::Bounds
            }
        }
        m => m,
    };
    match method {
        StarMethod::Exact => {
            let r = if p.d == 1 {
                exact::exact_1d(&p)
            } else {
                exact_warm(&p, opts.par, Some(opts.budget))?
            };
            Ok(StarReport {
                method,
                exact: true,
                value: r.value,
                lower: r.value,
                upper: Some(r.value),
                attained: r.attained,
            })
        }
        StarMethod::Heuristic => {
            let h = HeuristicOptions {
                seed: opts.seed,
                par: opts.par,
                budget: Some(opts.budget),
                ..HeuristicOptions::default()
            };
            let r = heuristic::run(&p, &h)?;
            Ok(StarReport {
                method,
                exact: false,
                value: r.value,
                lower: r.value,
                upper: None,
                attained: r.attained,
            })
        }
        _ => {
            let b = BoundsOptions {
                gap: opts.gap,
                budget: Some(opts.budget),
                par: opts.par,
                seed: opts.seed,
                ..BoundsOptions::default()
            };
            let r = bounds::run(&p, &b)?;
            Ok(StarReport {
                method: StarMethod::Bounds,
                exact: false,
                value: r.lower,
                lower: r.lower,
                upper: Some(r.upper),
                attained: r.attained,
            })
        }
    }
}

#[cfg(test)]
mod tests;
