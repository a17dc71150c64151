//! The fairness report of a space, built-in or an `ldcurves.Metric`
//! (`ldc fairness --format json`: the same keys, values and library calls
//! as crates/ldc-cli/src/fairness.rs): the one-coordinate solve
//! (docs/MATH.md section 4), the pseudo-spectral one (section 7.2) or the
//! time-fair transport (section 7.1).

use crate::convert::value_error;
use crate::interrupt;
use crate::user_metric::{self, SpaceArg, UserSpec, MAX_USER_DIM};
use ldcurves::core::Budget;
use ldcurves::cube::Direction;
use ldcurves::fair::{FairCurve, FairCurveError, Fairness, Solver};
use ldcurves::fairness::{
    feasibility, q_stats, FairError, Reparam, SolveOptions, Spectral, SpectralError,
    SpectralOptions,
};
use ldcurves::metric::metric::check_dependence;
use ldcurves::metric::{Boundary, Dependence, Euclidean, Metric, Space};
use nalgebra::SVector;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use serde_json::{json, Value};

/// A built-in space from its spec.
pub fn space_of(text: &str) -> PyResult<Space> {
    text.parse::<Space>().map_err(value_error)
}

/// `fairness = "length" | "time"`.
pub fn fairness_of(name: &str) -> PyResult<Fairness> {
    match name {
        "length" => Ok(Fairness::Length),
        "time" => Ok(Fairness::Time),
        f => Err(PyValueError::new_err(format!(
            "fairness = {f:?}: \"length\" (length-fair) or \"time\" (time-fair, transport)"
        ))),
    }
}

/// `solver = "auto" | "one-coordinate" | "spectral"`.
pub fn solver_of(name: &str) -> PyResult<Solver> {
    match name {
        "auto" => Ok(Solver::Auto),
        "one-coordinate" => Ok(Solver::OneCoordinate),
        "spectral" => Ok(Solver::Spectral),
        s => Err(PyValueError::new_err(format!(
            "solver = {s:?}: \"auto\", \"one-coordinate\" or \"spectral\""
        ))),
    }
}

/// A fair-curve error in Python's terms (the library's message; the
/// time-fair alternative named as the keyword argument).
pub fn fair_curve_error(e: FairCurveError) -> PyErr {
    match e {
        FairCurveError::NoLengthFair { space, reason } => PyValueError::new_err(format!(
            "{space}: no certified length-fair curve ({}); fairness=\"time\" gives a time-fair curve (transport, docs/MATH.md section 7.1) for any metric",
            reason.split("; time-fair").next().unwrap_or(&reason)
        )),
        e => value_error(e),
    }
}

/// The options of a report.
#[derive(Debug, Clone, Copy)]
struct Options {
    grid: usize,
    fairness: Fairness,
    solver: Solver,
    spectral_grid: Option<usize>,
}

/// `alpha` as a direction of dimension `D`, or the default.
pub fn direction<const D: usize>(
    alpha: Option<&[f64]>,
    default: Option<SVector<f64, D>>,
) -> PyResult<SVector<f64, D>> {
    match alpha {
        Some(a) if a.len() != D => Err(PyValueError::new_err(format!(
            "alpha has {} components: the space has dimension {D}",
            a.len()
        ))),
        Some(a) => Ok(*Direction::<D>::from_slice(a).map_err(value_error)?.vector()),
        None => Ok(default.unwrap_or_else(|| *Direction::<D>::golden().vector())),
    }
}

/// The report of `ldc fairness` for `metric` (checked: its declared
/// dependence, every tensor on the check's points).
fn report<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: M,
    alpha: Option<&[f64]>,
    default: Option<SVector<f64, D>>,
    o: Options,
) -> PyResult<Value> {
    let a = direction::<D>(alpha, default)?;
    check_dependence(&metric).map_err(value_error)?;
    let several = metric.dependence() == Dependence::Several;
    match (o.fairness, o.solver) {
        (Fairness::Time, _) => time_report(&metric, &a),
        (Fairness::Length, Solver::Spectral) => spectral_report(&metric, &a, o),
        (Fairness::Length, Solver::Auto) if several => spectral_report(&metric, &a, o),
        (Fairness::Length, _) => one_coordinate_report(&metric, &a, o.grid),
    }
}

/// Speed samples and time (cube arc length) of the time-fair report's
/// profile (as `ldc fairness --fairness time`).
const SPEED_SAMPLES: usize = 20_000;
const SPEED_LENGTH: f64 = 200.0;

/// The time-fair transport and the speed profile of its curve.
fn time_report<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
) -> PyResult<Value> {
    let curve = FairCurve::builder(metric.clone())
        .direction(*a)
        .fairness(Fairness::Time)
        .build()
        .map_err(fair_curve_error)?;
    let r = curve
        .fairness_report(SPEED_LENGTH, SPEED_SAMPLES)
        .map_err(fair_curve_error)?;
    Ok(json!({
        "space": metric.describe(),
        "alpha": a.as_slice(),
        "fairness": "time",
        "solver": r.solver,
        "axis": Value::Null,
        "transport_axes": curve.transport().map(|t| t.axes()),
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
    metric: &M,
    a: &SVector<f64, D>,
    o: Options,
) -> PyResult<Value> {
    let n = o.spectral_grid.unwrap_or(match metric.dependence() {
        Dependence::Several => 32,
        _ => 64,
    });
    if !(4..=1024).contains(&n) {
        return Err(PyValueError::new_err(format!(
            "spectral_grid = {n}: 4 to 1024 points per axis"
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
            return Err(fair_curve_error(FairCurveError::NoLengthFair {
                space: metric.describe(),
                reason: e.to_string(),
            }))
        }
        Err(e) => return Err(value_error(e)),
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

/// The one-coordinate reparametrisation (docs/MATH.md section 4): Q of
/// eq. 27, its statistics over the naive parametrisation, the solved `h`
/// on `grid` intervals, the feasibility limit.
fn one_coordinate_report<M: Metric<D> + Clone, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    grid: usize,
) -> PyResult<Value> {
    // as `ldc fairness`: (n + 1)^D statistics points, within q_stats's limit
    let fit = (5e7_f64.powf(1.0 / D as f64).floor() as usize).saturating_sub(1);
    let cap = if D >= 3 { 64 } else { 1000 };
    let n_stats = grid.min(cap).min(fit).max(1);
    let stats = q_stats(metric, a, n_stats).map_err(value_error)?;
    let feas = feasibility(metric, a).map_err(value_error)?;
    let r = Reparam::solve(metric, a, &SolveOptions::default()).map_err(value_error)?;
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

fn report_of(space: Space, alpha: Option<&[f64]>, o: Options) -> PyResult<Value> {
    macro_rules! cube {
        ($d:expr, $($n:literal)*) => {
            match $d {
                $($n => report::<_, $n>(Euclidean::<$n>::new([Boundary::Wrap; $n]), alpha, None, o),)*
                d => Err(PyValueError::new_err(format!("cube:d={d}: the fairness report supports d = 1 to 16"))),
            }
        };
    }
    match space {
        Space::Cube { d } => cube!(d, 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16),
        Space::Annulus(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::Torus(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::SphereZone(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::So3Zone(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::Arm2(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::Arm3(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::Terrain(s) => report(s, alpha, Some(s.default_direction()), o),
        Space::StarAnnulus(s) => {
            let a = s.default_direction();
            report(s, alpha, Some(a), o)
        }
        Space::CubeSurface => Err(PyValueError::new_err(
            "cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        )),
    }
}

/// The report of a metric written in Python (dimension 1 to 4), solved
/// with the GIL released; each tensor evaluation takes it.
fn user_report(
    py: Python<'_>,
    spec: &UserSpec,
    alpha: Option<Vec<f64>>,
    o: Options,
) -> PyResult<Value> {
    macro_rules! dims {
        ($($n:literal)*) => {
            match spec.dim() {
                $($n => {
                    let m = spec.metric::<$n>(py)?;
                    user_metric::run(py, m, move |m| report(m, alpha.as_deref(), None, o))
                })*
                d => Err(PyValueError::new_err(format!(
                    "{}: {d} axes in topology: a Python metric has 1 to {MAX_USER_DIM}", spec.name()
                ))),
            }
        };
    }
    dims!(1 2 3 4)
}

/// `ldc fairness --format json` as a JSON string (the Python layer decodes
/// it), for a built-in space (a spec) or an `ldcurves.Metric`.
#[pyfunction]
#[pyo3(signature = (space, alpha = None, grid = 100, fairness = "length", solver = "auto", spectral_grid = None))]
fn fairness(
    py: Python<'_>,
    space: SpaceArg,
    alpha: Option<Vec<f64>>,
    grid: usize,
    fairness: &str,
    solver: &str,
    spectral_grid: Option<usize>,
) -> PyResult<String> {
    if grid == 0 || grid > 100_000 {
        return Err(PyValueError::new_err(format!(
            "grid = {grid}: 1 to 100000 intervals"
        )));
    }
    let o = Options {
        grid,
        fairness: fairness_of(fairness)?,
        solver: solver_of(solver)?,
        spectral_grid,
    };
    let v = match space {
        SpaceArg::Spec(text) => {
            let space = space_of(&text)?;
            interrupt::run(py, Budget::default(), move |_| {
                report_of(space, alpha.as_deref(), o)
            })??
        }
        SpaceArg::User(spec) => user_report(py, &spec, alpha, o)?,
    };
    Ok(v.to_string())
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(fairness, m)?)?;
    Ok(())
}
