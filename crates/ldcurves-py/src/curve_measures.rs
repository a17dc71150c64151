//! Measures of curves given as `(s, points)` in the curve CSV contract:
//! consecutive rows are joined by a segment, a repeated `s` is a jump.

use crate::convert::{self, par, rows, value_error, vector};
use crate::interrupt;
use crate::star::budget_over;
use ldcurves::discrepancy::{
    curve_discrepancy as curve_disc, ergodic_points, ergodic_polyline, CurveMeasure, CurveOptions,
    DiscrepancyError, ErgodicParams, Polyline,
};
use ldcurves::ArcLengthError;
use ldcurves::{Budget, Par};
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The polyline through the rows of `data` (`d` per row), jumps (equal
/// `s`) left open; `s` must have one finite, non-decreasing value per row
/// ([`Polyline::from_rows`], the curve-CSV contract).
fn polyline_of(s: &[f64], data: &[f64], d: usize) -> PyResult<Polyline> {
    Polyline::from_rows(Some(s), data, d).map_err(|e| match e {
        DiscrepancyError::ZeroLength => PyValueError::new_err(format!(
            "{e} ({} rows; a curve needs two distinct consecutive rows)",
            data.len() / d.max(1)
        )),
        DiscrepancyError::ArcLength(
            ArcLengthError::NonFinite { row, .. } | ArcLengthError::Decreasing { row, .. },
        ) => PyValueError::new_err(format!("s[{row}]: {e}")),
        e => value_error(e),
    })
}

/// `(exact, lower, upper)` of the star (`"star"`) or extreme (`"extreme"`)
/// discrepancy of a curve (paper eq. 8); an expired budget returns the
/// bounds reached with `exact = False`.
#[pyfunction]
#[pyo3(signature = (s, points, measure = "star", gap = 1e-4, time_budget = None, workers = None))]
fn curve_discrepancy(
    py: Python<'_>,
    s: PyReadonlyArray1<'_, f64>,
    points: PyReadonlyArray2<'_, f64>,
    measure: &str,
    gap: f64,
    time_budget: Option<f64>,
    workers: Option<i64>,
) -> PyResult<(bool, f64, f64)> {
    let measure = match measure {
        "star" => CurveMeasure::Star,
        "extreme" => CurveMeasure::Extreme,
        m => {
            return Err(PyValueError::new_err(format!(
                "measure = {m:?}: one of \"star\", \"extreme\""
            )));
        }
    };
    let (data, d) = rows(&points)?;
    let c = polyline_of(&vector(&s), &data, d)?;
    let defaults = CurveOptions::default();
    let limit = budget_over(&defaults.budget, time_budget)?;
    let mut opts = CurveOptions {
        gap,
        par: workers.map(par).transpose()?.unwrap_or(Par::Auto),
        ..defaults
    };
    let r = interrupt::run(py, limit, move |budget| {
        opts.budget = budget;
        curve_disc(&c, measure, &opts)
    })?;
    r.map(|b| (b.exact, b.lower, b.upper)).map_err(value_error)
}

/// The ergodic metric `Phi^2` (Mathew-Mezic, the paper's weights) of the
/// rows as points, or of the polyline through them (exact per segment).
#[pyfunction]
#[pyo3(signature = (points, polyline = false, modes = 10, workers = 1))]
fn ergodic_metric(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    polyline: bool,
    modes: usize,
    workers: i64,
) -> PyResult<f64> {
    let par = par(workers)?;
    // the kernel runs on a worker thread that may outlive the call (Ctrl-C):
    // it owns its points
    let p = convert::points(&points)?.into_owned();
    let params = ErgodicParams { modes };
    let c = if polyline {
        Some(Polyline::from_vertices(&p).map_err(value_error)?)
    } else {
        None
    };
    let v = interrupt::run(py, Budget::default(), move |_budget| match c {
        Some(c) => ergodic_polyline(&c, params, par),
        None => ergodic_points(&p, params, par),
    })?;
    v.map_err(value_error)
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(curve_discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(ergodic_metric, m)?)?;
    Ok(())
}
