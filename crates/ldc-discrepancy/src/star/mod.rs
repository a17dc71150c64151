//! The L-infinity star discrepancy of a point set (paper eq. 1):
//! `D*(P) = sup_r | #(P in [0, r)) / n - vol [0, r) |` over `r in [0, 1]^d`.
//!
//! Computing it is NP-hard in the dimension, so there are three tools:
//!
//! * [`star_exact`]: `d = 1` in closed form, `d = 2` by a sweep with a
//!   kinetic segment tree in `O(n log^2 n)` (docs/qmc.md, "Exact star
//!   discrepancy in 2D"), any `d >= 3` by the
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
//! Every tool returns [`crate::Bounds`] (`exact` only for [`star_exact`]
//! run to the end; the heuristic's upper bound is the trivial 1) with the
//! box attaining `lower`; an expired [`ldc_core::Budget`] returns the
//! bounds reached with `exact = false` and `stopped` set.
//!
//! ```
//! use ldc_discrepancy::star::{star_exact, StarOptions};
//! use ldc_discrepancy::{BoxKind, PointSet};
//! let g = (5f64.sqrt() - 1.0) / 2.0;
//! let p = PointSet::new(vec![g, g], 2).unwrap();
//! let r = star_exact(&p, &StarOptions::default()).unwrap();
//! assert!(r.exact && (r.lower - g).abs() < 1e-15); // the open box [0, 1) x [0, g) is empty
//! assert_eq!(r.witness.unwrap().kind, BoxKind::Open);
//! ```

mod bounds;
mod exact;
mod heuristic;
mod input;
mod kinetic;
pub(crate) mod rng;
mod sweep2d;

use crate::{Bounds, BoxWitness, DiscrepancyError, PointSet};
use input::Pts;
use ldc_core::{Budget, Meter, Par, Stop};
use std::time::Duration;

/// A value of the star discrepancy attained by a box (internal: the
/// algorithms' answer before it becomes [`Bounds`]).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct StarResult {
    /// The value (exact, or a lower bound).
    pub value: f64,
    /// A box attaining it.
    pub attained: BoxWitness,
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

/// Options of every star discrepancy entry point.
#[derive(Clone, Debug)]
pub struct StarOptions {
    /// Which method [`star_discrepancy`] runs (default `Auto`).
    pub method: StarMethod,
    /// Gap `upper - lower` of the certified bounds (default 0.01).
    pub gap: f64,
    /// Budget (default 60 s of wall-clock time; the bounds count cells as
    /// work, exact and heuristic honour time and cancellation). Exact returns the best
    /// value found as a lower bound (upper bound 1), bounds return what they
    /// reached, the heuristic stops searching; all with `exact = false`.
    pub budget: Budget,
    /// Threads.
    pub par: Par,
    /// Seed of the heuristic (also the warm start of the bounds).
    pub seed: u64,
    /// Iterations per restart of the heuristic (default 4000).
    pub iterations: usize,
    /// Independent restarts of the heuristic (default 8), run in parallel;
    /// their number, not the thread count, fixes the result.
    pub restarts: usize,
    /// Heuristic iterations per restart of the warm start of the bounds and
    /// of the exact decomposition in `d >= 3` (default 2000; 0 to skip).
    pub warm_start: usize,
}

impl Default for StarOptions {
    fn default() -> Self {
        StarOptions {
            method: StarMethod::Auto,
            gap: 0.01,
            budget: Budget::time(Duration::from_secs(60)),
            par: Par::Auto,
            seed: 0,
            iterations: 4000,
            restarts: 8,
            warm_start: 2000,
        }
    }
}

impl StarOptions {
    fn check_gap(&self) -> Result<(), DiscrepancyError> {
        if !(self.gap.is_finite() && self.gap > 0.0) {
            return Err(DiscrepancyError::InvalidParameter {
                name: "gap",
                value: self.gap.to_string(),
                valid: "a finite number > 0 (e.g. 0.01)",
            });
        }
        Ok(())
    }
}

/// Exact star discrepancy and an attaining box.
///
/// `d = 1`: sorted coordinates (`1/(2n) + max_i |x_(i) - (2i-1)/(2n)|`);
/// `d >= 2`: the DEM decomposition, parallel per `opts.par`. The value does
/// not depend on `par` or on the order of the points. An expired
/// `opts.budget` returns the best value found as the lower bound, upper 1.
pub fn star_exact(points: &PointSet, opts: &StarOptions) -> Result<Bounds, DiscrepancyError> {
    let p = Pts::from_set(points)?;
    exact_run(&p, opts, &opts.budget.start())
}

/// The name reported as `method` by the exact algorithm for dimension `d`:
/// `"exact"` (the closed form in 1D, the DEM decomposition for `d >= 3`) or
/// `"exact-sweep-2d"` (the `O(n log^2 n)` sweep, docs/qmc.md).
pub fn exact_method_name(d: usize) -> &'static str {
    if d == 2 {
        "exact-sweep-2d"
    } else {
        "exact"
    }
}

fn exact_run(p: &Pts, opts: &StarOptions, meter: &Meter) -> Result<Bounds, DiscrepancyError> {
    let name = exact_method_name(p.d);
    let (r, stop) = match p.d {
        1 => (exact::exact_1d(p), None),
        2 => sweep2d::exact_sweep_2d(p, opts.par, meter)?,
        _ => exact_warm(p, opts, meter)?,
    };
    let b = match stop {
        None => Bounds::exact(r.value, name),
        Some(s) => Bounds::stopped(r.value, 1.0, s, name),
    };
    Ok(b.with_witness(r.attained))
}

/// Seconds per restart iteration of the heuristic and coordinate of a point
/// on one core (measured: 8 restarts of 4000 iterations take 0.71 s at
/// `n = 4096, d = 3` and 0.20 s at `n = 1000, d = 5`).
const HEURISTIC_COORD_SECONDS: f64 = 1.5e-9;

/// Share of the exact decomposition's estimated time given to the
/// heuristic that seeds it. The seed saves about 12 % of the decomposition's
/// instructions at `d = 5` and little at `d <= 4`, where cells are few and
/// cheap, so the heuristic gets a small share: 2000 iterations at
/// `n = 1000, d = 5`, about 80 at `d = 4` and 30 at `n = 4096, d = 3`.
const WARM_SHARE: f64 = 0.002;

/// Iterations per restart of the seeding heuristic (8 restarts).
fn warm_iterations(n: usize, d: usize) -> usize {
    let per_iteration = 8.0 * (n * d) as f64 * HEURISTIC_COORD_SECONDS;
    (WARM_SHARE * exact_cost_estimate(n, d) / per_iteration) as usize
}

/// DEM's decomposition seeded with the value of the heuristic run for
/// [`warm_iterations`] (at most `opts.warm_start`) iterations per restart
/// (docs/qmc.md section 10): a cell whose bound is below a value already
/// attained cannot hold the maximum, so the seed prunes cells from the
/// start. The value and the box (the first in slab order attaining it) are
/// the same with any seed. If the budget stops the decomposition, the
/// better of the two boxes found is the lower bound.
fn exact_warm(
    p: &Pts,
    opts: &StarOptions,
    meter: &Meter,
) -> Result<(StarResult, Option<Stop>), DiscrepancyError> {
    let iterations = warm_iterations(p.n, p.d).min(opts.warm_start);
    exact_seeded(p, opts, meter, iterations)
}

/// [`exact_warm`] with the heuristic's `iterations` per restart (0: no seed).
fn exact_seeded(
    p: &Pts,
    opts: &StarOptions,
    meter: &Meter,
    iterations: usize,
) -> Result<(StarResult, Option<Stop>), DiscrepancyError> {
    let warm = match iterations {
        0 => None,
        iterations => Some(heuristic::warm_start(p, opts, iterations, meter)?),
    };
    let seed = warm.as_ref().map_or(0.0, |w| w.value);
    let (r, stop) = exact::exact_dem(p, opts.par, meter, seed)?;
    match warm {
        Some(w) if stop.is_some() && w.value > r.value => Ok((w, stop)),
        _ => Ok((r, stop)),
    }
}

/// Certified `[lower, upper]` with `upper - lower <= opts.gap`, unless the
/// budget runs out first (then `stopped` says why). `work` counts cells.
pub fn star_bounds(points: &PointSet, opts: &StarOptions) -> Result<Bounds, DiscrepancyError> {
    opts.check_gap()?;
    let p = Pts::from_set(points)?;
    bounds::run(&p, opts, &opts.budget.start())
}

/// One part of [`star_bounds`] for a search spread over processes or
/// machines (docs/qmc.md section 3, "Star bounds on a cluster"): the
/// corners `r` are split into `parts` slabs of the first coordinate at its
/// quantiles over the points, and this searches slab `part` only, pruning
/// against `known`, the value of an actual box found beforehand (the
/// heuristic's lower bound, [`star_heuristic`]; `f64::NEG_INFINITY` if
/// none). `lower` is the best box of the slab (its witness attached),
/// `upper` bounds every corner of the slab; the bounds of the set are the
/// largest `lower` (or `known`) and the largest `upper` over the parts
/// ([`merge_star_parts`]), within `opts.gap` when every part finished.
/// `opts.warm_start` is not used (the warm start is `known`).
///
/// Errors: `part >= parts`, `parts = 0`, or `known` NaN or above 1, as
/// [`DiscrepancyError::InvalidParameter`]; a gap as [`star_bounds`].
pub fn star_bounds_part(
    points: &PointSet,
    opts: &StarOptions,
    part: usize,
    parts: usize,
    known: f64,
) -> Result<Bounds, DiscrepancyError> {
    opts.check_gap()?;
    if parts == 0 || part >= parts {
        return Err(DiscrepancyError::InvalidParameter {
            name: "part",
            value: format!("{part} of {parts}"),
            valid: "a part 0 <= part < parts, parts >= 1",
        });
    }
    if known.is_nan() || known > 1.0 {
        return Err(DiscrepancyError::InvalidParameter {
            name: "known",
            value: known.to_string(),
            valid: "the value of an actual box (at most 1), or -inf",
        });
    }
    let p = Pts::from_set(points)?;
    bounds::run_part(&p, opts, &opts.budget.start(), (part, parts), known)
}

/// The bounds of the whole set from its parts ([`star_bounds_part`]) and
/// the `known` box they were pruned against (`None`: none): `lower` and its
/// witness from the best part (or `known`), `upper` the largest, never
/// exact (as [`star_bounds`]), `stopped` the first part's reason, `work`
/// the sum.
///
/// Errors: no parts, as [`DiscrepancyError::InvalidParameter`].
pub fn merge_star_parts(
    parts: &[Bounds],
    known: Option<&Bounds>,
) -> Result<Bounds, DiscrepancyError> {
    let Some(first) = parts.first() else {
        return Err(DiscrepancyError::InvalidParameter {
            name: "parts",
            value: "none".into(),
            valid: "the bounds of every part",
        });
    };
    // the first of the largest (`max_by` would take the last)
    let best = parts
        .iter()
        .chain(known)
        .fold(first, |b, x| if x.lower > b.lower { x } else { b });
    let upper = parts.iter().map(|b| b.upper).fold(best.lower, f64::max);
    let stop = parts.iter().find_map(|b| b.stopped);
    let work = parts.iter().map(|b| b.work).sum();
    let mut out = Bounds::reached(best.lower, upper, stop, "bounds").with_work(work);
    out.witness = best.witness.clone();
    Ok(out)
}

/// A lower bound on the star discrepancy by threshold accepting, with the
/// box attaining it (upper bound: the trivial 1). Reproducible for a given
/// seed and options, unless the time budget cuts a run short.
pub fn star_heuristic(points: &PointSet, opts: &StarOptions) -> Result<Bounds, DiscrepancyError> {
    let p = Pts::from_set(points)?;
    heuristic_run(&p, opts, &opts.budget.start())
}

fn heuristic_run(p: &Pts, opts: &StarOptions, meter: &Meter) -> Result<Bounds, DiscrepancyError> {
    let h = heuristic::HeuristicOptions {
        seed: opts.seed,
        iterations: opts.iterations,
        restarts: opts.restarts,
        par: opts.par,
    };
    let r = heuristic::run(p, &h, meter)?;
    let b = Bounds::new(r.value, 1.0, false, "heuristic");
    let b = Bounds {
        stopped: meter.interrupted(),
        ..b
    };
    Ok(b.with_witness(r.attained))
}

/// Brute force over the whole critical grid, `O(n^(d+1))`: a reference for
/// tests on tiny sets (a few dozen points in d <= 3). Same result as
/// [`star_exact`].
pub fn star_brute_force(points: &PointSet) -> Result<Bounds, DiscrepancyError> {
    let p = Pts::from_set(points)?;
    let r = exact::brute_force(&p);
    Ok(Bounds::exact(r.value, "brute force").with_witness(r.attained))
}

/// Seconds per `n log2(n)^2` of the 2D sweep on one core (calibrated on
/// Halton and random sets of `10^6` and `10^7` points, docs/qmc.md).
const SWEEP_2D_SECONDS: f64 = 6e-9;

/// Estimated seconds of [`star_exact`] on one core: `~2e-9 n^(1 + d/2)`
/// for `d >= 3` (the DEM decomposition), calibrated on Halton sets (it
/// prunes less on worse sets); `~C n log2(n)^2` for the 2D sweep.
pub fn exact_cost_estimate(n: usize, d: usize) -> f64 {
    let n = n as f64;
    let lg = n.max(2.0).log2();
    match d {
        0 | 1 => 1e-8 * n * lg,
        2 => SWEEP_2D_SECONDS * n * lg * lg,
        _ => 2e-9 * n.powf(1.0 + d as f64 / 2.0),
    }
}

/// Star discrepancy by the method in `opts` (see the module docs); `Auto`
/// runs exact when its estimated cost fits the time budget, else bounds.
pub fn star_discrepancy(points: &PointSet, opts: &StarOptions) -> Result<Bounds, DiscrepancyError> {
    opts.check_gap()?;
    let p = Pts::from_set(points)?;
    let meter = opts.budget.start();
    let method = match opts.method {
        StarMethod::Auto => {
            let est = exact_cost_estimate(p.n, p.d) / opts.par.threads().max(1) as f64;
            let fits = meter.remaining().is_none_or(|r| est <= r.as_secs_f64());
            if fits {
                StarMethod::Exact
            } else {
                StarMethod::Bounds
            }
        }
        m => m,
    };
    match method {
        StarMethod::Exact => exact_run(&p, opts, &meter),
        StarMethod::Heuristic => heuristic_run(&p, opts, &meter),
        _ => bounds::run(&p, opts, &meter),
    }
}

#[cfg(test)]
mod tests;
