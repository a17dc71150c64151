//! From numpy arrays to the library's validated inputs, and errors to
//! Python exceptions.

use ldcurves::discrepancy::PointSet;
use numpy::{PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::borrow::Cow;

/// A curve or path as numpy arrays: `(s, points)`.
pub type Arrays<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

/// A library error as `ValueError` with its message.
pub fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The rows of an `n x d` float64 array, row-major: borrowed in place when
/// the array is C-contiguous, gathered row by row (one copy) when it is in
/// Fortran order or strided.
pub fn rows<'a>(a: &'a PyReadonlyArray2<'_, f64>) -> PyResult<(Cow<'a, [f64]>, usize)> {
    let shape = a.shape();
    let (n, d) = (shape[0], shape[1]);
    if n == 0 || d == 0 {
        return Err(PyValueError::new_err(format!(
            "an array of shape ({n}, {d}): at least one point of at least one coordinate is needed"
        )));
    }
    let data = match a.as_slice() {
        Ok(s) if a.is_c_contiguous() => Cow::Borrowed(s),
        _ => Cow::Owned(a.as_array().iter().copied().collect()),
    };
    Ok((data, d))
}

/// The rows of an `n x d` float64 array as a validated point set, borrowing
/// the array's buffer when it is C-contiguous (see [`rows`]).
pub fn points<'a>(a: &'a PyReadonlyArray2<'_, f64>) -> PyResult<PointSet<'a>> {
    let (data, d) = rows(a)?;
    PointSet::from_cow(data, d).map_err(value_error)
}

/// A 1-D float64 array as a vector.
pub fn vector(a: &PyReadonlyArray1<'_, f64>) -> Vec<f64> {
    a.as_array().iter().copied().collect()
}

/// `workers` as the library's thread choice (scipy's convention: `-1` means
/// all cores).
pub fn par(workers: i64) -> PyResult<ldcurves::Par> {
    match workers {
        -1 => Ok(ldcurves::Par::Auto),
        n if (1..=1024).contains(&n) => Ok(ldcurves::Par::threads_n(n as usize)),
        n => Err(PyValueError::new_err(format!(
            "workers = {n}: a number of threads from 1 to 1024, or -1 for all cores"
        ))),
    }
}

/// A time budget in seconds (`None`: no limit).
pub fn budget(seconds: Option<f64>) -> PyResult<ldcurves::Budget> {
    match seconds {
        None => Ok(ldcurves::Budget::default()),
        Some(s) => ldcurves::Budget::seconds(s).map_err(value_error),
    }
}
