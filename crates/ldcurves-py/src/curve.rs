//! `CubeCurve`: the unit-cube curves of classes A, B, C in any dimension.

use crate::convert::value_error;
use ldcurves::cube::{Boundary, Class, DirectionFamily};
use ldcurves::dynamic::AnyCubeCurve;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::ops::ControlFlow;

/// A unit-cube curve (the compiled part of `ldcurves.CubeCurve`).
#[pyclass(module = "ldcurves._ldcurves", frozen)]
pub struct CubeCurve {
    curve: AnyCubeCurve,
}

fn rules_of(d: usize, kind: &str, rules: Option<Vec<String>>) -> PyResult<Vec<Boundary>> {
    if let Some(r) = rules {
        return r
            .iter()
            .enumerate()
            .map(|(i, s)| {
                s.parse::<Boundary>()
                    .map_err(|e| PyValueError::new_err(format!("rules[{i}]: {e}")))
            })
            .collect();
    }
    let class = match kind.to_ascii_uppercase().as_str() {
        "A" => Class::A,
        "B" => Class::B,
        "C" => Class::C,
        _ => {
            return Err(PyValueError::new_err(format!(
                "kind = {kind:?}: \"A\" (every axis wraps), \"B\" (axis 2 reflects) or \"C\" (every axis reflects)"
            )));
        }
    };
    AnyCubeCurve::class_rules(class, d).map_err(value_error)
}

fn direction_of(d: usize, name: Option<&str>, values: Option<Vec<f64>>) -> PyResult<Vec<f64>> {
    if let Some(v) = values {
        return Ok(v);
    }
    let family = match name.unwrap_or("golden").to_ascii_lowercase().as_str() {
        "golden" => DirectionFamily::Golden,
        "sqrt-primes" | "sqrt_primes" => DirectionFamily::SqrtPrimes,
        other => {
            return Err(PyValueError::new_err(format!(
                "direction = {other:?}: \"golden\", \"sqrt-primes\" or an array of {d} non-zero numbers"
            )));
        }
    };
    Ok(AnyCubeCurve::family(d, family))
}

/// `(s, points)` arrays from rows collected by a walk.
pub(crate) fn arrays<'py>(
    py: Python<'py>,
    s: Vec<f64>,
    x: Vec<f64>,
    d: usize,
) -> PyResult<crate::convert::Arrays<'py>> {
    let n = s.len();
    let points = PyArray1::from_vec(py, x).reshape([n, d])?;
    Ok((s.into_pyarray(py), points))
}

#[pymethods]
impl CubeCurve {
    /// Build from the dimension, the class (or per-axis rules), a direction
    /// family name or vector, and a start point.
    #[new]
    #[pyo3(signature = (d, kind = "C", rules = None, direction = None, direction_vector = None, start = None))]
    fn new(
        d: usize,
        kind: &str,
        rules: Option<Vec<String>>,
        direction: Option<&str>,
        direction_vector: Option<Vec<f64>>,
        start: Option<Vec<f64>>,
    ) -> PyResult<Self> {
        let r = rules_of(d, kind, rules)?;
        let a = direction_of(d, direction, direction_vector)?;
        let curve = AnyCubeCurve::new(d, &r, &a, start.as_deref()).map_err(value_error)?;
        Ok(CubeCurve { curve })
    }

    /// Dimension.
    #[getter]
    fn d(&self) -> usize {
        self.curve.d()
    }

    /// The direction (as given, not normalised).
    #[getter]
    fn direction(&self) -> Vec<f64> {
        self.curve.direction()
    }

    /// The rule of each axis, `"wrap"` or `"reflect"`.
    #[getter]
    fn rules(&self) -> Vec<&'static str> {
        self.curve.rules().iter().map(|r| r.name()).collect()
    }

    /// The start point.
    #[getter]
    fn start(&self) -> Vec<f64> {
        self.curve.start()
    }

    /// Positions at the arc lengths `s` (a 1-D array): an `(n, d)` array.
    fn positions<'py>(
        &self,
        py: Python<'py>,
        s: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let s = crate::convert::vector(&s);
        if let Some(bad) = s.iter().find(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "s = {bad}: arc lengths must be finite"
            )));
        }
        let d = self.curve.d();
        let mut out = vec![0.0; s.len() * d];
        for (row, &si) in out.chunks_exact_mut(d).zip(&s) {
            self.curve.position_into(si, row);
        }
        PyArray1::from_vec(py, out).reshape([s.len(), d])
    }

    /// Samples at `s = 0, step, 2 step, ...` up to `length`: `(s, points)`.
    fn sample<'py>(
        &self,
        py: Python<'py>,
        length: f64,
        step: f64,
    ) -> PyResult<crate::convert::Arrays<'py>> {
        let d = self.curve.d();
        let (mut s, mut x) = (Vec::new(), Vec::new());
        let walk = py.detach(|| {
            self.curve.for_each_sample(step, length, &mut |si, p| {
                s.push(si);
                x.extend_from_slice(p);
                ControlFlow::Continue(())
            })
        });
        walk.map_err(value_error)?;
        arrays(py, s, x, d)
    }

    /// The exact polyline up to `length`: `(s, points)` with the start,
    /// every wall event and the end; a wrap-around jump is two rows with
    /// the same `s`.
    fn polyline<'py>(&self, py: Python<'py>, length: f64) -> PyResult<crate::convert::Arrays<'py>> {
        let d = self.curve.d();
        let (mut s, mut x) = (Vec::new(), Vec::new());
        let walk = py.detach(|| {
            self.curve.for_each_vertex(length, &mut |si, p| {
                s.push(si);
                x.extend_from_slice(p);
                ControlFlow::Continue(())
            })
        });
        walk.map_err(value_error)?;
        arrays(py, s, x, d)
    }

    /// The derived sequence `C(n step)` for `n = first .. first + count`.
    fn derived<'py>(
        &self,
        py: Python<'py>,
        step: f64,
        first: u64,
        count: usize,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let d = self.curve.d();
        let mut out = vec![0.0; count * d];
        py.detach(|| self.curve.fill_samples(step, first, &mut out))
            .map_err(value_error)?;
        PyArray1::from_vec(py, out).reshape([count, d])
    }
}
