//! The L-infinity star discrepancy of point sets (paper eq. 1): exact,
//! certified bounds or the heuristic, as the library picks or as asked;
//! and the dispersion (covering radius).

use crate::convert::{budget, par, points, value_error};
use crate::interrupt;
use ldcurves::discrepancy::dispersion::{dispersion as dispersion_of, DispersionOptions};
use ldcurves::discrepancy::star::{
    merge_star_parts, star_bounds_part, star_discrepancy as star_discrepancy_of, StarMethod,
    StarOptions,
};
use ldcurves::discrepancy::{Bounds, BoxKind, BoxWitness};
use ldcurves::{Budget, Par};
use numpy::PyReadonlyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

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

/// The caller's budget: `time_budget` seconds of wall-clock time (`None`:
/// no limit, as `ldc` without `--budget`), keeping the work limit of the
/// library's defaults (`default`).
pub fn budget_over(default: &Budget, seconds: Option<f64>) -> PyResult<Budget> {
    let b = budget(seconds)?;
    Ok(match default.work_limit() {
        Some(w) => b.with_work(w),
        None => b,
    })
}

fn tuple_of(r: &Bounds) -> StarTuple {
    let bx = r
        .witness
        .as_ref()
        .map(|b| (b.corner.clone(), b.kind.name(), b.count, b.volume, b.local));
    (r.method, r.exact, r.lower, Some(r.upper), bx)
}

/// Star discrepancy of `sample`; an expired budget returns the bounds
/// reached, `exact = False` (the exact method: its lower bound, upper 1).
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
    let defaults = StarOptions::default();
    let limit = budget_over(&defaults.budget, time_budget)?;
    let mut opts = StarOptions {
        method: method_of(method)?,
        gap: gap.unwrap_or(STAR_GAP),
        par: workers.map(par).transpose()?.unwrap_or(Par::Auto),
        seed,
        ..defaults
    };
    // the kernel runs on a worker thread that may outlive the call (Ctrl-C):
    // it owns its points
    let p = points(&sample)?.into_owned();
    let r = interrupt::run(py, limit, move |budget| {
        opts.budget = budget;
        star_discrepancy_of(&p, &opts)
    })?;
    r.map(|b| tuple_of(&b)).map_err(value_error)
}

/// `(method, exact, lower, upper, point)` of the dispersion.
pub type DispersionTuple = (&'static str, bool, f64, f64, Vec<f64>);

/// The dispersion (covering radius) of `sample`: exact in 1D and 2D,
/// certified bounds to `gap` beyond; an expired budget returns the bounds
/// reached, `exact = False`.
#[pyfunction]
#[pyo3(signature = (sample, gap = None, time_budget = None, workers = None))]
fn dispersion(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    gap: Option<f64>,
    time_budget: Option<f64>,
    workers: Option<i64>,
) -> PyResult<DispersionTuple> {
    let defaults = DispersionOptions::default();
    let limit = budget_over(&defaults.budget, time_budget)?;
    let mut opts = DispersionOptions {
        gap: gap.unwrap_or(defaults.gap),
        par: workers.map(par).transpose()?.unwrap_or(Par::Auto),
        ..defaults
    };
    let p = points(&sample)?.into_owned();
    let r = interrupt::run(py, limit, move |budget| {
        opts.budget = budget;
        dispersion_of(&p, &opts)
    })?;
    r.map(|d| {
        let b = &d.bounds;
        (b.method, b.exact, b.lower, b.upper, d.point)
    })
    .map_err(value_error)
}

/// One slab of the certified star bounds (the task of
/// `ldcurves.dask.star_bounds`): `part` of `parts`, pruned against
/// `known` (an actual box's value), one thread.
#[pyfunction]
#[pyo3(signature = (sample, part, parts, known, gap = None, time_budget = None))]
fn _star_bounds_part(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    part: usize,
    parts: usize,
    known: f64,
    gap: Option<f64>,
    time_budget: Option<f64>,
) -> PyResult<StarTuple> {
    let defaults = StarOptions::default();
    let limit = budget_over(&defaults.budget, time_budget)?;
    let mut opts = StarOptions {
        gap: gap.unwrap_or(STAR_GAP),
        par: Par::Seq,
        ..defaults
    };
    let p = points(&sample)?.into_owned();
    let r = interrupt::run(py, limit, move |budget| {
        opts.budget = budget;
        star_bounds_part(&p, &opts, part, parts, known)
    })?;
    r.map(|b| tuple_of(&b)).map_err(value_error)
}

/// A [`StarTuple`] as it comes back from Python.
type StarTupleIn = (
    String,
    bool,
    f64,
    Option<f64>,
    Option<(Vec<f64>, String, usize, f64, f64)>,
);

fn bounds_of((_, exact, lower, upper, bx): StarTupleIn) -> PyResult<Bounds> {
    let b = Bounds::new(lower, upper.unwrap_or(1.0), exact, "bounds");
    Ok(match bx {
        None => b,
        Some((corner, kind, count, volume, local)) => {
            let kind = match kind.as_str() {
                "open" => BoxKind::Open,
                "closed" => BoxKind::Closed,
                k => {
                    return Err(PyValueError::new_err(format!(
                        "box kind {k:?}: \"open\" or \"closed\""
                    )));
                }
            };
            b.with_witness(BoxWitness {
                corner,
                kind,
                count,
                volume,
                local,
            })
        }
    })
}

/// The bounds of the whole set from the slabs' (`_star_bounds_part`) and
/// the known box's.
#[pyfunction]
#[pyo3(signature = (parts, known = None))]
fn _star_bounds_merge(parts: Vec<StarTupleIn>, known: Option<StarTupleIn>) -> PyResult<StarTuple> {
    let parts = parts
        .into_iter()
        .map(bounds_of)
        .collect::<PyResult<Vec<_>>>()?;
    let known = known.map(bounds_of).transpose()?;
    merge_star_parts(&parts, known.as_ref())
        .map(|b| tuple_of(&b))
        .map_err(value_error)
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(star_discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(dispersion, m)?)?;
    m.add_function(wrap_pyfunction!(_star_bounds_part, m)?)?;
    m.add_function(wrap_pyfunction!(_star_bounds_merge, m)?)?;
    Ok(())
}
