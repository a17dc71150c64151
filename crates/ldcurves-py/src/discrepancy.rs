//! Discrepancy of point sets (scipy's conventions for the L2 family) and of
//! curves.

use crate::convert::{par, rows, value_error};
use crate::interrupt;
use ldcurves::core::Budget;
use ldcurves::discrepancy::{l2_discrepancy, L2Kind, PointSet};
use numpy::PyReadonlyArray2;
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
#[pyfunction]
#[pyo3(signature = (sample, method = "CD", workers = 1))]
fn discrepancy(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    method: &str,
    workers: i64,
) -> PyResult<f64> {
    let k = kind(method)?;
    let par = par(workers)?;
    let (data, d) = rows(&sample)?;
    let p = PointSet::new(data, d).map_err(value_error)?;
    let v = interrupt::run(py, Budget::default(), move |_budget| {
        l2_discrepancy(&p, k, par)
    })?;
    Ok(v.map_err(value_error)?.scipy())
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(discrepancy, m)?)?;
    Ok(())
}
