//! The catalogue of built-in spaces.

use ldcurves::metric::CATALOGUE;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Every built-in space: name, dimension, parameters with defaults, and
/// what its coordinates, embedding and boundaries are.
#[pyfunction]
fn spaces(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    CATALOGUE
        .iter()
        .map(|s| {
            let d = PyDict::new(py);
            d.set_item("name", s.name)?;
            d.set_item("dim", s.dim)?;
            d.set_item("about", s.about)?;
            d.set_item("parametrisation", s.parametrisation)?;
            d.set_item("embedding", s.embedding)?;
            d.set_item("boundary", s.boundary)?;
            let params = PyDict::new(py);
            for p in s.params {
                params.set_item(p.name, p.default)?;
            }
            d.set_item("params", params)?;
            Ok(d)
        })
        .collect()
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(spaces, m)?)?;
    Ok(())
}
