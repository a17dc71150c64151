//! `ldc fairness`: Q of eq. 27 for a direction, its statistics over the
//! naive parametrisation, the solved reparametrisation `h` and the
//! feasibility limit, as JSON; every report says its `fairness`, `solver`
//! and `axis`.
//!
//! * `--solver spectral` (or `auto` on a metric that depends on several
//!   coordinates): the pseudo-spectral length-fair solve of docs/MATH.md
//!   section 7.2 with its refinement checks: `q` in section 4's
//!   normalisation, `residual` on the check grid, `grid` (points per axis
//!   of the accepted solution), `check_grid`, `q_change`, `tail`, `min_j`.
//!   No certified solution: exit 1, naming `--fairness time`.
//! * `--fairness time`: the transport of docs/MATH.md section 7.1 and the
//!   speed profile of the time-fair curve: `efficiency` (mean / max speed),
//!   `mean_speed`, `max_speed`, `min_speed`, the tables' `cells` and
//!   `residual` (interpolation error of the density).

use crate::args::{
    direction_arg, fair_curve_error, parse_space, DirectionArg, FairnessArg, SolverArg,
};
use crate::output::write_json;
use crate::CliError;
use ldcurves::fair::{FairCurve, Fairness};
use ldcurves::fairness::{
    feasibility, q_stats, FairError, Reparam, SolveOptions, Spectral, SpectralError,
    SpectralOptions,
};
use ldcurves::metric::{Boundary, Dependence, Euclidean, Metric, Space, MAX_CUBE_DIM};
use nalgebra::SVector;
use serde::Serialize;
use serde_json::{json, Value};
use std::io::Write;

/// Arguments of `ldc fairness`.
#[derive(Debug, clap::Args)]
pub struct FairnessArgs {
    /// The space, e.g. `torus:a=2,b=1` (see `ldc spaces`).
    #[arg(long, value_parser = parse_space)]
    pub space: Space,
    /// Direction, comma-separated, one non-zero component per dimension
    /// (default: the space's default direction).
    #[arg(long, allow_hyphen_values = true)]
    pub alpha: Option<String>,
    /// Built-in direction family instead of `--alpha`.
    #[arg(long, value_enum, conflicts_with = "alpha")]
    pub direction: Option<DirectionArg>,
    /// Number of intervals of the `h` table (and of the grid of Q statistics per axis).
    #[arg(long, default_value_t = 100)]
    pub grid: usize,
    /// Length-fair (default) or time-fair (transport, docs/MATH.md 7.1).
    #[arg(long, value_enum, default_value = "length")]
    pub fairness: FairnessArg,
    /// The length-fair solver: auto (one-coordinate when the metric depends
    /// on one coordinate, spectral otherwise), one-coordinate or spectral.
    #[arg(long, value_enum, default_value = "auto")]
    pub solver: SolverArg,
    /// Points per axis of the first spectral grid (the accepted solution is
    /// on twice this grid; default 64 for a metric that depends on one
    /// coordinate, 32 for several).
    #[arg(long, value_name = "N")]
    pub spectral_grid: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: FairFormat,
}

/// Output formats of `ldc fairness`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FairFormat {
    /// One JSON object.
    Json,
}

/// Run `ldc fairness`.
pub fn run(args: FairnessArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if args.grid == 0 || args.grid > 100_000 {
        return Err(CliError::usage(format!(
            "--grid: {} is not valid (1 to 100000 intervals)",
            args.grid
        )));
    }
    match &args.space {
        &Space::Cube { d } => {
            macro_rules! dispatch {
                ($($n:literal)*) => {
                    match d {
                        $($n => report::<_, $n>(&args, Euclidean::<$n>::new([Boundary::Wrap; $n]), None, out),)*
                        _ => Err(CliError::usage(format!("--space cube:d={d}: the fairness report supports d = 1 to {MAX_CUBE_DIM}"))),
                    }
                };
            }
            dispatch!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
        }
        Space::Annulus(s) => report::<_, 2>(&args, *s, Some(s.default_direction()), out),
        Space::Torus(s) => report::<_, 2>(&args, *s, Some(s.default_direction()), out),
        Space::SphereZone(s) => report::<_, 2>(&args, *s, Some(s.default_direction()), out),
        Space::So3Zone(s) => report::<_, 3>(&args, *s, Some(s.default_direction()), out),
        Space::Arm2(s) => report::<_, 2>(&args, *s, Some(s.default_direction()), out),
        Space::Arm3(s) => report::<_, 3>(&args, *s, Some(s.default_direction()), out),
        Space::Terrain(s) => report::<_, 2>(&args, *s, Some(s.default_direction()), out),
        Space::StarAnnulus(s) => report::<_, 2>(&args, s.clone(), Some(s.default_direction()), out),
        Space::CubeSurface => Err(CliError::usage(
            "--space cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        )),
    }
}

fn report<M: Metric<D> + Clone + Sync, const D: usize>(
    args: &FairnessArgs,
    metric: M,
    default: Option<SVector<f64, D>>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let a = direction_arg::<D>(args.alpha.as_deref(), args.direction)?
        .map(|d| *d.vector())
        .or(default)
        .unwrap_or_else(|| *ldcurves::cube::Direction::<D>::golden().vector());
    let several = metric.dependence() == Dependence::Several;
    let report = match (args.fairness, args.solver) {
        (FairnessArg::Time, _) => time_report(&metric, &a)?,
        (FairnessArg::Length, SolverArg::Spectral) => spectral_report(args, &metric, &a)?,
        (FairnessArg::Length, SolverArg::Auto) if several => spectral_report(args, &metric, &a)?,
        (FairnessArg::Length, _) => one_coordinate_report(args, &metric, &a)?,
    };
    write_json(out, &report)
}

/// Speed samples of the time-fair report's profile.
const SPEED_SAMPLES: usize = 20_000;
/// Time (cube arc length) of the time-fair report's profile.
const SPEED_LENGTH: f64 = 200.0;

/// The time-fair transport and the speed profile of its curve.
fn time_report<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
) -> Result<Value, CliError> {
    let curve = FairCurve::builder(metric.clone())
        .direction(*a)
        .fairness(Fairness::Time)
        .build()
        .map_err(fair_curve_error)?;
    let r = curve
        .fairness_report(SPEED_LENGTH, SPEED_SAMPLES)
        .map_err(|e| CliError::failure(format!("speed profile: {e}")))?;
    let t = curve.transport();
    Ok(json!({
        "space": metric.describe(),
        "alpha": a.as_slice(),
        "fairness": "time",
        "solver": r.solver,
        "axis": Value::Null,
        "transport_axes": t.map(|t| t.axes()),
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
fn spectral_report<M: Metric<D> + Clone + Sync, const D: usize>(
    args: &FairnessArgs,
    metric: &M,
    a: &SVector<f64, D>,
) -> Result<Value, CliError> {
    let n = args.spectral_grid.unwrap_or(match metric.dependence() {
        Dependence::Several => 32,
        _ => 64,
    });
    if !(4..=1024).contains(&n) {
        return Err(CliError::usage(format!(
            "--spectral-grid: {n} is not valid (4 to 1024 points per axis)"
        )));
    }
    let opts = SpectralOptions {
        grid: n,
        ..SpectralOptions::default()
    };
    let s = match Spectral::solve(metric, a, &opts) {
        Ok(s) => s,
        Err(FairError::Spectral(
            e @ (SpectralError::Rejected { .. }
            | SpectralError::Continuation { .. }
            | SpectralError::NotPeriodic { .. }),
        )) => {
            return Err(fair_curve_error(
                ldcurves::fair::FairCurveError::NoLengthFair {
                    space: metric.describe(),
                    reason: e.to_string(),
                },
            ))
        }
        Err(FairError::Direction { .. }) | Err(FairError::Infeasible { .. }) => {
            return Err(CliError::usage(format!(
                "--alpha: the direction is not valid for {}",
                metric.describe()
            )))
        }
        Err(e) => return Err(CliError::failure(format!("spectral solve: {e}"))),
    };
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
fn one_coordinate_report<M: Metric<D> + Clone, const D: usize>(
    args: &FairnessArgs,
    metric: &M,
    a: &SVector<f64, D>,
) -> Result<Value, CliError> {
    let a = *a;
    // Q-statistics grid: (n + 1)^D points, capped for D >= 3 and within
    // q_stats's limit of 5e7 points.
    let fit = (5e7_f64.powf(1.0 / D as f64).floor() as usize).saturating_sub(1);
    let n_stats = if D >= 3 {
        args.grid.min(64)
    } else {
        args.grid.min(1000)
    }
    .min(fit)
    .max(1);
    let stats =
        q_stats(metric, &a, n_stats).map_err(|e| CliError::usage(format!("--alpha: {e}")))?;
    let feas = feasibility(metric, &a).map_err(|e| match e {
        FairError::NotOneCoordinate { .. } => CliError::usage(format!("--solver: {e}")),
        e => CliError::usage(format!("--alpha: {e}")),
    })?;
    let r = match Reparam::solve(metric, &a, &SolveOptions::default()) {
        Ok(r) => r,
        Err(e @ FairError::Infeasible { .. }) => {
            return Err(CliError::usage(format!("--alpha: {e}")))
        }
        Err(e) => return Err(CliError::failure(format!("solving: {e}"))),
    };
    let fine = r.residual_on(10 * args.grid.max(200));
    let h: Vec<[f64; 2]> = (0..=args.grid)
        .map(|i| {
            let w = i as f64 / args.grid as f64;
            [w, r.h(w)]
        })
        .collect();
    let report = FairnessReport {
        space: metric.describe(),
        fairness: "length",
        solver: "one-coordinate",
        alpha: a.as_slice().to_vec(),
        axis: r.axis(),
        q: r.q(),
        q_min: r.q_min(),
        w_qmin: feas.w_qmin,
        max_feasible_ratio: feas.max_ratio,
        sheared: feas.shear,
        residual: fine.max(r.residual()),
        naive_q_ratio: stats.ratio,
        naive_q_min: stats.min,
        naive_q_max: stats.max,
        h,
    };
    serde_json::to_value(&report).map_err(CliError::from)
}

/// What `ldc fairness --format json` prints.
#[derive(Debug, Serialize)]
struct FairnessReport {
    space: String,
    fairness: &'static str,
    solver: &'static str,
    alpha: Vec<f64>,
    axis: usize,
    q: f64,
    q_min: f64,
    w_qmin: f64,
    max_feasible_ratio: f64,
    sheared: bool,
    residual: f64,
    naive_q_ratio: f64,
    naive_q_min: f64,
    naive_q_max: f64,
    /// `[w, h(w)]` on the grid.
    h: Vec<[f64; 2]>,
}
