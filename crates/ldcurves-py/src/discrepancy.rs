//! Discrepancy of point sets (scipy's conventions for the L2 family) and of
//! curves.

use crate::convert::{par, points, value_error, vector};
use crate::interrupt;
use ldcurves::core::Dd;
use ldcurves::discrepancy::l2_update::{l2_iterative, l2_update};
use ldcurves::discrepancy::{l2_cost_estimate, l2_discrepancy, L2Discrepancy, L2Kind};
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// scipy's method names.
fn kind(method: &str) -> PyResult<L2Kind> {
    match method {
        "CD" => Ok(L2Kind::Centered),
        "WD" => Ok(L2Kind::WrapAround),
        "MD" => Ok(L2Kind::Mixture),
        "L2-star" => Ok(L2Kind::L2Star),
        m => Err(PyValueError::new_err(format!(
            "method = {m:?}: one of \"CD\", \"WD\", \"MD\", \"L2-star\""
        ))),
    }
}

/// `scipy.stats.qmc.discrepancy`: CD, WD, MD squared, L2-star its root.
/// `iterative`: the value as if there were `n + 1` points (the starting
/// value of [`update_discrepancy`]).
#[pyfunction]
#[pyo3(signature = (sample, method = "CD", workers = 1, iterative = false))]
fn discrepancy(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    method: &str,
    workers: i64,
    iterative: bool,
) -> PyResult<f64> {
    let k = kind(method)?;
    let par = par(workers)?;
    let p = points(&sample)?;
    // the library's cost model (what `ldc discrepancy --budget` refuses by)
    let estimate = l2_cost_estimate(p.n(), p.d(), k, par).as_secs_f64();
    let v = interrupt::run_on_points(py, estimate, p, move |p| {
        if iterative {
            l2_iterative(p, k, par)
        } else {
            l2_discrepancy(p, k, par)
        }
    })?;
    Ok(scipy_form(v.map_err(value_error)?))
}

/// scipy's output form; unlike [`L2Discrepancy::scipy`], an iterative
/// L2-star value whose square is negative is NaN (as `sqrt` in scipy), not 0.
fn scipy_form(v: L2Discrepancy) -> f64 {
    if v.kind.scipy_squared() {
        v.squared()
    } else {
        v.squared().sqrt()
    }
}

/// `scipy.stats.qmc.update_discrepancy` for every method: the value of
/// `sample` plus `x_new` from `initial_disc`, the iterative value of
/// `sample` in scipy's form (L2-star: the root).
#[pyfunction]
#[pyo3(signature = (x_new, sample, initial_disc, method = "CD"))]
fn update_discrepancy(
    py: Python<'_>,
    x_new: PyReadonlyArray1<'_, f64>,
    sample: PyReadonlyArray2<'_, f64>,
    initial_disc: f64,
    method: &str,
) -> PyResult<f64> {
    let k = kind(method)?;
    let squared = if k.scipy_squared() {
        initial_disc
    } else {
        initial_disc * initial_disc
    };
    let initial = L2Discrepancy {
        kind: k,
        squared_dd: Dd::from(squared),
    };
    let x = vector(&x_new);
    let p = points(&sample)?;
    let estimate = 1e-8 * (p.n() * p.d()) as f64;
    let v = interrupt::run_on_points(py, estimate, p, move |p| l2_update(&x, p, initial))?;
    Ok(scipy_form(v.map_err(value_error)?))
}

/// Seconds of the kernel alone (after the conversion, on this thread):
/// the reference of the call-overhead benchmark (python/bench).
#[pyfunction]
fn _kernel_seconds(sample: PyReadonlyArray2<'_, f64>, method: &str, workers: i64) -> PyResult<f64> {
    let k = kind(method)?;
    let par = par(workers)?;
    let p = points(&sample)?;
    let t = std::time::Instant::now();
    l2_discrepancy(&p, k, par).map_err(value_error)?;
    Ok(t.elapsed().as_secs_f64())
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(update_discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(_kernel_seconds, m)?)?;
    Ok(())
}
