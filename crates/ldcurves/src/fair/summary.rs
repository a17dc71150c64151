//! The fairness summary of a space for one direction: what
//! `ldc fairness --format json` prints and Python's `ldcurves.fairness()`
//! returns, built once here for both. Every summary names its `fairness`,
//! `solver` and `axis`:
//!
//! * one-coordinate (docs/MATH.md section 4): `Q` of eq. 27 and `q_min`,
//!   the feasibility limit, the statistics of `Q` over the naive
//!   parametrisation, the solved `h` on `grid` intervals and its residual;
//! * spectral (section 7.2): `q` in section 4's normalisation, the
//!   refinement checks (`residual` on the check grid, `q_change`, `tail`,
//!   `min_j`) and the accepted grid;
//! * time (section 7.1): the transport (tabulated or in closed form), its
//!   residual and cells, its `route` (`tables`, or `tensor-train` beyond
//!   four dependent axes, section 7.4, with `tt`: ranks, cells, the error
//!   at held-back points and the share error it implies), and the speed
//!   profile of the time-fair curve (`efficiency` = mean / max speed).

use super::{FairCurve, FairCurveError, Fairness, Solver};
use ldc_fair::{
    feasibility, q_stats, FairError, Reparam, SolveOptions, Spectral, SpectralError,
    SpectralOptions,
};
use ldc_metric::{Dependence, Metric};
use nalgebra::SVector;
use serde_json::{json, Value};
use thiserror::Error;

/// Speed samples of the time-fair summary's profile.
pub const SPEED_SAMPLES: usize = 20_000;
/// Time (cube arc length) of the time-fair summary's profile.
pub const SPEED_LENGTH: f64 = 200.0;

/// Options of [`fairness_summary`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SummaryOptions {
    /// Intervals of the `h` table and of the grid of `Q` statistics per
    /// axis, 1 to 100000 (default 100).
    pub grid: usize,
    /// Length- or time-fair (default length).
    pub fairness: Fairness,
    /// The length-fair solver (default automatic).
    pub solver: Solver,
    /// Points per axis of the first spectral grid, 4 to 1024 (default 64
    /// for a metric that depends on one coordinate, 32 for several).
    pub spectral_grid: Option<usize>,
}

impl Default for SummaryOptions {
    fn default() -> Self {
        SummaryOptions {
            grid: 100,
            fairness: Fairness::Length,
            solver: Solver::Auto,
            spectral_grid: None,
        }
    }
}

/// Why a summary could not be made. The first four are bad input (a
/// command line exits 2), the last two failures of the computation.
#[derive(Debug, Error)]
pub enum SummaryError {
    /// `grid` out of range.
    #[error("{0} is not valid (1 to 100000 intervals)")]
    Grid(usize),
    /// `spectral_grid` out of range.
    #[error("{0} is not valid (4 to 1024 points per axis)")]
    SpectralGrid(usize),
    /// The direction is not valid for the space.
    #[error("the direction is not valid for {space}: {reason}")]
    Direction {
        /// The space.
        space: String,
        /// Why.
        reason: String,
    },
    /// The one-coordinate solver on a metric that depends on several
    /// coordinates.
    #[error("{0}")]
    Solver(String),
    /// The fair curve could not be built (among these: no certified
    /// length-fair curve, [`FairCurveError::NoLengthFair`]).
    #[error(transparent)]
    Curve(#[from] FairCurveError),
    /// A solve failed.
    #[error("{0}")]
    Failure(String),
}

/// The summary of `metric` for direction `a` (see the module docs).
pub fn fairness_summary<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    o: &SummaryOptions,
) -> Result<Value, SummaryError> {
    if o.grid == 0 || o.grid > 100_000 {
        return Err(SummaryError::Grid(o.grid));
    }
    let several = metric.dependence() == Dependence::Several;
    match (o.fairness, o.solver) {
        (Fairness::Time, _) => time_summary(metric, a),
        (Fairness::Length, Solver::Spectral) => spectral_summary(metric, a, o),
        (Fairness::Length, Solver::Auto) if several => spectral_summary(metric, a, o),
        (Fairness::Length, _) => one_coordinate_summary(metric, a, o.grid),
    }
}

/// The time-fair map and the speed profile of its curve.
fn time_summary<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
) -> Result<Value, SummaryError> {
    let curve = FairCurve::builder(metric.clone())
        .direction(*a)
        .fairness(Fairness::Time)
        .build()?;
    let r = curve
        .fairness_report(SPEED_LENGTH, SPEED_SAMPLES)
        .map_err(|e| SummaryError::Failure(format!("speed profile: {e}")))?;
    Ok(json!({
        "space": metric.describe(),
        "alpha": a.as_slice(),
        "fairness": "time",
        "solver": r.solver,
        "axis": Value::Null,
        "transport_axes": curve.transport().map(|t| t.axes()),
        "route": curve.transport().map(|t| t.route_name()),
        "tt": curve.transport().and_then(|t| t.tt_report()).map(|t| json!({
            "ranks": t.ranks,
            "cells": t.cells,
            "max_error": t.max_error,
            "mean_error": t.mean_error,
            "share_error": t.share_error,
            "checks": t.checks,
            "evaluations": t.evaluations,
        })),
        "cells": r.grid,
        "residual": r.residual,
        "efficiency": r.speed.efficiency,
        "mean_speed": r.speed.mean,
        "max_speed": r.speed.max,
        "min_speed": r.speed.min,
        "speed_samples": r.speed.samples,
        "speed_length": SPEED_LENGTH,
    }))
}

/// The spectral length-fair solve with its refinement checks.
fn spectral_summary<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    o: &SummaryOptions,
) -> Result<Value, SummaryError> {
    let n = o.spectral_grid.unwrap_or(match metric.dependence() {
        Dependence::Several => 32,
        _ => 64,
    });
    if !(4..=1024).contains(&n) {
        return Err(SummaryError::SpectralGrid(n));
    }
    let opts = SpectralOptions {
        grid: n,
        ..SpectralOptions::default()
    };
    let s = Spectral::solve(metric, a, &opts).map_err(|e| match e {
        FairError::Spectral(
            e @ (SpectralError::Rejected { .. }
            | SpectralError::Continuation { .. }
            | SpectralError::NotPeriodic { .. }
            | SpectralError::TooLarge { .. }),
        ) => FairCurveError::NoLengthFair {
            space: metric.describe(),
            reason: e.to_string(),
        }
        .into(),
        e @ (FairError::Direction { .. } | FairError::Infeasible { .. }) => {
            SummaryError::Direction {
                space: metric.describe(),
                reason: e.to_string(),
            }
        }
        e => SummaryError::Failure(format!("spectral solve: {e}")),
    })?;
    let acc = s.acceptance();
    Ok(json!({
        "space": metric.describe(),
        "alpha": a.as_slice(),
        "fairness": "length",
        "solver": "spectral",
        "axis": s.axis(),
        "q": s.q_section4(),
        "q_spectral": s.q(),
        "residual": acc.residual,
        "grid": s.solution().grid(),
        "check_grid": acc.check_grid,
        "q_coarse": acc.q_coarse,
        "q_change": acc.q_change,
        "tail": acc.tail,
        "min_j": acc.min_j,
        "grid_axes": s.solution().axes(),
    }))
}

/// The one-coordinate reparametrisation (docs/MATH.md section 4).
fn one_coordinate_summary<M: Metric<D> + Clone, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    grid: usize,
) -> Result<Value, SummaryError> {
    let direction = |e: FairError| SummaryError::Direction {
        space: metric.describe(),
        reason: e.to_string(),
    };
    // Q-statistics grid: (n + 1)^D points, capped for D >= 3 and within
    // q_stats's limit of 5e7 points.
    let fit = (5e7_f64.powf(1.0 / D as f64).floor() as usize).saturating_sub(1);
    let cap = if D >= 3 { 64 } else { 1000 };
    let n_stats = grid.min(cap).min(fit).max(1);
    let stats = q_stats(metric, a, n_stats).map_err(direction)?;
    let feas = feasibility(metric, a).map_err(|e| match e {
        FairError::NotOneCoordinate { .. } => SummaryError::Solver(e.to_string()),
        e => direction(e),
    })?;
    let r = Reparam::solve(metric, a, &SolveOptions::default()).map_err(|e| match e {
        e @ FairError::Infeasible { .. } => direction(e),
        e => SummaryError::Failure(format!("solving: {e}")),
    })?;
    let fine = r.residual_on(10 * grid.max(200));
    let h: Vec<[f64; 2]> = (0..=grid)
        .map(|i| {
            let w = i as f64 / grid as f64;
            [w, r.h(w)]
        })
        .collect();
    Ok(json!({
        "space": metric.describe(),
        "fairness": "length",
        "solver": "one-coordinate",
        "alpha": a.as_slice(),
        "axis": r.axis(),
        "q": r.q(),
        "q_min": r.q_min(),
        "w_qmin": feas.w_qmin,
        "max_feasible_ratio": feas.max_ratio,
        "sheared": feas.shear,
        "residual": fine.max(r.residual()),
        "naive_q_ratio": stats.ratio,
        "naive_q_min": stats.min,
        "naive_q_max": stats.max,
        "h": h,
    }))
}

/// A summary with the joints of a robot arm (`urdf:FILE`) added:
/// `joints` (name, type, lower and upper limit of each movable joint, in
/// the order of `p1..pn`), `base`, `tip`, and `dependence`: the names of
/// the joints the density depends on (the transport's axes, detected by
/// sampling; docs/MATH.md section 7.5).
pub fn with_joints(mut report: Value, arm: &ldc_metric::UrdfArm) -> Value {
    let chain = arm.chain();
    let joints: Vec<Value> = chain
        .joints
        .iter()
        .map(|j| {
            json!({
                "name": j.name,
                "type": j.kind.name(),
                "lower": j.lower,
                "upper": j.upper,
            })
        })
        .collect();
    let dependence: Option<Vec<&str>> =
        report
            .get("transport_axes")
            .and_then(Value::as_array)
            .map(|axes| {
                axes.iter()
                    .filter_map(Value::as_u64)
                    .filter_map(|k| chain.joints.get(k as usize).map(|j| j.name.as_str()))
                    .collect()
            });
    if let Value::Object(map) = &mut report {
        map.insert("joints".into(), Value::from(joints));
        map.insert("base".into(), Value::from(chain.base.clone()));
        map.insert("tip".into(), Value::from(chain.tip.clone()));
        if let Some(d) = dependence {
            map.insert("dependence".into(), json!(d));
        }
    }
    report
}
