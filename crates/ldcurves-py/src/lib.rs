//! Python bindings of ldcurves: the compiled module `ldcurves._ldcurves`,
//! wrapped by the pure-Python package in `python/ldcurves` (type hints,
//! docstrings, scipy-style signatures).
//!
//! Every long kernel runs with the GIL released on a worker thread while
//! the calling thread checks for signals (`interrupt::run`): Ctrl-C raises
//! `KeyboardInterrupt` within a fraction of a second and cancels the kernel
//! through its budget. Errors of the library are `ValueError`s carrying the
//! library's message (what was wrong and what would be valid).

mod convert;
mod coverage;
mod curve;
mod curve_measures;
mod discrepancy;
mod fair_curve;
mod fairness;
mod interrupt;
mod robot;
mod spaces;
mod star;
mod user_metric;

use pyo3::prelude::*;

/// The compiled part of the `ldcurves` package.
#[pymodule]
fn _ldcurves(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<curve::CubeCurve>()?;
    discrepancy::register(m)?;
    star::register(m)?;
    curve_measures::register(m)?;
    spaces::register(m)?;
    fairness::register(m)?;
    fair_curve::register(m)?;
    coverage::register(m)?;
    m.add_function(wrap_pyfunction!(interrupt::_detached, m)?)?;
    robot::register(m)?;
    Ok(())
}
