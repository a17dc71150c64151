//! The fairness report of a space, built-in or an `ldcurves.Metric`: the
//! library's fairness summary (`ldcurves::fair::summary`, what
//! `ldc fairness --format json` prints): the one-coordinate solve
//! (docs/MATH.md section 4), the pseudo-spectral one (section 7.2) or the
//! time-fair transport (section 7.1).

use crate::convert::{budget, value_error};
use crate::interrupt;
use crate::user_metric::{self, SpaceArg, UserSpec};
use ldcurves::cube::Direction;
use ldcurves::dynamic::{any_fairness_summary, metric_fairness_summary, AnyFairError, AnyMetric};
use ldcurves::fair::{
    FairCurveError, Fairness, FairnessSummary, Solver, SummaryError, SummaryOptions,
};
use ldcurves::metric::metric::check_dependence;
use ldcurves::metric::{with_dim, Space};
use ldcurves::Budget;
use nalgebra::SVector;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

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
        FairCurveError::NoLengthFair { space, source } => PyValueError::new_err(format!(
            "{space}: no certified length-fair curve ({source}); fairness=\"time\" gives a time-fair curve (transport, docs/MATH.md section 7.1) for any metric"
        )),
        e if e.stopped() => PyRuntimeError::new_err(format!("{e}; raise time_budget")),
        e => value_error(e),
    }
}

/// `alpha` as a direction of dimension `D`, or the golden direction.
pub fn direction<const D: usize>(alpha: Option<&[f64]>) -> PyResult<SVector<f64, D>> {
    match alpha {
        Some(a) if a.len() != D => Err(PyValueError::new_err(format!(
            "alpha has {} components: the space has dimension {D}",
            a.len()
        ))),
        Some(a) => Ok(*Direction::<D>::from_slice(a).map_err(value_error)?.vector()),
        None => Ok(*Direction::<D>::golden().vector()),
    }
}

/// A summary error in Python's terms (the options named as keyword
/// arguments).
fn summary_error(e: SummaryError) -> PyErr {
    match e {
        SummaryError::Grid(n) => {
            PyValueError::new_err(format!("grid = {n}: 1 to 100000 intervals"))
        }
        SummaryError::SpectralGrid(n) => {
            PyValueError::new_err(format!("spectral_grid = {n}: 4 to 1024 points per axis"))
        }
        SummaryError::Curve(e) => fair_curve_error(e),
        e if e.stopped() => PyRuntimeError::new_err(format!("{e}; raise time_budget")),
        e => value_error(e),
    }
}

/// A run-time fair-curve or summary error in Python's terms.
pub fn any_fair_error(e: AnyFairError) -> PyErr {
    match e {
        AnyFairError::Curve(e) => fair_curve_error(*e),
        AnyFairError::Summary(e) => summary_error(*e),
        AnyFairError::Length {
            what: "direction",
            got,
            d,
        } => PyValueError::new_err(format!(
            "alpha has {got} components: the space has dimension {d}"
        )),
        e => value_error(e),
    }
}

/// The report of a built-in space (the facade's run-time summary).
fn report_of(space: &Space, alpha: Option<&[f64]>, o: SummaryOptions) -> PyResult<FairnessSummary> {
    if matches!(space, Space::CubeSurface(_)) {
        return Err(PyValueError::new_err(
            "cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        ));
    }
    any_fairness_summary(space, alpha, &o).map_err(|e| match e {
        e @ AnyFairError::Dim(_) => PyValueError::new_err(format!("{space}: {e}")),
        e => any_fair_error(e),
    })
}

/// The report of a metric written in Python (dimension 1 to
/// [`ldcurves::metric::dim::MAX_SMALL_DIM`]), solved with the GIL released; each tensor evaluation
/// takes it. The metric's declared dependence is checked first.
fn user_report(
    py: Python<'_>,
    spec: &UserSpec,
    alpha: Option<Vec<f64>>,
    o: SummaryOptions,
    limit: Budget,
) -> PyResult<FairnessSummary> {
    with_dim!(spec.dim(), D <= 4 => {
        let m = spec.metric::<D>(py)?;
        user_metric::run(py, m, limit, move |m, budget| {
            let m = AnyMetric::new(m);
            check_dependence(&m).map_err(value_error)?;
            metric_fairness_summary(&m, alpha.as_deref(), &SummaryOptions { budget, ..o })
                .map_err(any_fair_error)
        })
    })
    .map_err(|e| user_metric::dim_error(spec, e))?
}

/// `ldc fairness --format json` as a JSON string (the Python layer decodes
/// it), for a built-in space (a spec) or an `ldcurves.Metric`, within
/// `time_budget` seconds ([`crate::convert::budget`], the rule of
/// `ldc fairness --budget`); Ctrl-C stops the solve (the budget's
/// cancellation flag).
#[pyfunction]
#[pyo3(signature = (space, alpha = None, grid = 100, fairness = "length", solver = "auto", spectral_grid = None, time_budget = None))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of ldcurves.fairness
fn fairness(
    py: Python<'_>,
    space: SpaceArg,
    alpha: Option<Vec<f64>>,
    grid: usize,
    fairness: &str,
    solver: &str,
    spectral_grid: Option<usize>,
    time_budget: Option<f64>,
) -> PyResult<String> {
    let o = SummaryOptions {
        grid,
        fairness: fairness_of(fairness)?,
        solver: solver_of(solver)?,
        spectral_grid,
        budget: Budget::default(),
    };
    let limit = budget(time_budget)?;
    let v = match space {
        SpaceArg::Spec(text) => {
            let space = space_of(&text)?;
            let arm = match &space {
                Space::Urdf(a) => Some(a.clone()),
                _ => None,
            };
            let v = interrupt::run(py, limit, move |budget| {
                report_of(&space, alpha.as_deref(), SummaryOptions { budget, ..o })
            })??;
            if let Some(a) = arm {
                let v = ldcurves::fair::with_joints(v, &a);
                return serde_json::to_string(&v).map_err(value_error);
            }
            v
        }
        SpaceArg::User(spec) => user_report(py, &spec, alpha, o, limit)?,
    };
    serde_json::to_string(&v).map_err(value_error)
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(fairness, m)?)?;
    Ok(())
}
