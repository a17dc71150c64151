//! The L-infinity star discrepancy of point sets (paper eq. 1): exact,
//! certified bounds or the heuristic, as the library picks or as asked.

use crate::convert::{par, rows, value_error};
use crate::interrupt;
use ldcurves::core::{Budget, Par};
use ldcurves::discrepancy::star::{star_discrepancy_set, StarMethod, StarOptions, StarReport};
use ldcurves::discrepancy::{DiscrepancyError, PointSet};
use numpy::PyReadonlyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::time::Duration;

/// Default gap of the certified bounds (as `ldc discrepancy --measure star`).
const STAR_GAP: f64 = 0.01;

/// The attaining box: `(corner, kind, count, volume, local)`.
pub type BoxTuple = (Vec<f64>, &'static str, usize, f64, f64);

/// What the Python layer turns into its result object:
/// `(method, exact, lower, upper, box)`.
pub type StarTuple = (&'static str, bool, f64, Option<f64>, Option<BoxTuple>);

fn method_of(name: &str) -> PyResult<StarMethod> {
    match name {
        "auto" => Ok(StarMethod::Auto),
        "exact" => Ok(StarMethod::Exact),
        "bounds" => Ok(StarMethod::Bounds),
        "heuristic" => Ok(StarMethod::Heuristic),
        m => Err(PyValueError::new_err(format!(
            "method = {m:?}: one of \"auto\", \"exact\", \"bounds\", \"heuristic\""
        ))),
    }
}

/// "No limit": 30 years (`Duration::MAX` would overflow the deadline
/// `Instant::now() + budget`).
const NO_LIMIT: Duration = Duration::from_secs(1_000_000_000);

/// A wall-clock budget in seconds (`None`: no limit, as `ldc` without `--budget`).
pub fn duration(seconds: Option<f64>) -> PyResult<Duration> {
    match seconds {
        None => Ok(NO_LIMIT),
        Some(s) if s.is_finite() && s > 0.0 => Ok(Duration::from_secs_f64(s.min(1e9))),
        Some(s) => Err(PyValueError::new_err(format!(
            "time_budget = {s}: a finite number of seconds > 0, or None for no limit"
        ))),
    }
}

fn tuple_of(r: &StarReport) -> StarTuple {
    let b = &r.attained;
    let bx = (b.corner.clone(), b.kind.name(), b.count, b.volume, b.local);
    (r.method.name(), r.exact, r.lower, r.upper, Some(bx))
}

/// Star discrepancy of `sample`; an expired budget of the exact method
/// returns its lower bound and the trivial upper bound 1, `exact = False`.
#[pyfunction]
#[pyo3(signature = (sample, method = "auto", gap = None, time_budget = None, workers = None, seed = 0))]
fn star_discrepancy(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    method: &str,
    gap: Option<f64>,
    time_budget: Option<f64>,
    workers: Option<i64>,
    seed: u64,
) -> PyResult<StarTuple> {
    let opts = StarOptions {
        method: method_of(method)?,
        gap: gap.unwrap_or(STAR_GAP),
        budget: duration(time_budget)?,
        par: workers.map(par).transpose()?.unwrap_or(Par::Auto),
        seed,
    };
    let (data, d) = rows(&sample)?;
    let p = PointSet::new(data, d).map_err(value_error)?;
    let r = interrupt::run(py, Budget::default(), move |_budget| {
        star_discrepancy_set(&p, &opts)
    })?;
    match r {
        Ok(r) => Ok(tuple_of(&r)),
        Err(DiscrepancyError::TimeBudgetExceeded { lower, .. }) => {
            Ok((StarMethod::Exact.name(), false, lower, Some(1.0), None))
        }
        Err(e) => Err(value_error(e)),
    }
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(star_discrepancy, m)?)?;
    Ok(())
}
