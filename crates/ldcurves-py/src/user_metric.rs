//! A metric written in Python: `ldcurves.Metric(tensor, dim, topology)`,
//! the caller's callable `tensor(p) -> (dim, dim)` at a point `p` of the
//! unit cube (normalised coordinates), as a [`Metric`] for the solvers
//! (docs/MATH.md sections 4 and 7).
//!
//! The tensor is evaluated on demand, not tabulated: the solvers see the
//! caller's metric exactly. The solvers may call it from several threads
//! (rayon), so each call takes the GIL (`Python::attach`); calls are
//! serialised by the GIL and cost a Python call each (a few microseconds).
//! Every value is checked (a `(dim, dim)` array of numbers, finite,
//! symmetric, positive definite: [`check_tensor`]). The [`Metric`] trait
//! returns a tensor, not a result, so the first failure (the check's
//! `ValueError` naming the point, or whatever exception the callable
//! raised) is kept, every later call returns the identity without calling
//! Python (the solver runs out quickly), and the failure is raised when the
//! solver returns ([`PyMetric::failure`]), in place of its result.

use crate::convert::value_error;
use crate::interrupt;
use ldcurves::metric::metric::{check_dependence, check_tensor};
use ldcurves::metric::{Boundary, Dependence, DimError, Metric, MetricError};
use ldcurves::Budget;
use nalgebra::{SMatrix, SVector};
use numpy::{PyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// A Python metric's dimension outside `1..=4`: the small cap of the
/// dimension dispatch (`with_dim!(d, D <= 4 => ...)`,
/// [`ldcurves::metric::dim::MAX_SMALL_DIM`]: the transport's limit, and
/// the spectral solver's cost grows as `grid^D`).
pub fn dim_error(spec: &UserSpec, e: DimError) -> PyErr {
    PyValueError::new_err(format!(
        "{}: {} axes in topology: a Python metric has 1 to {}",
        spec.name(),
        e.d,
        e.max
    ))
}

/// An `ldcurves.Metric` (read from its attributes): the callable, the
/// boundary rule of each axis, the name, and the declared dependence
/// (`"auto"`, `"constant"`, `"several"` or an axis `"0"`, `"1"`, ...).
#[derive(FromPyObject)]
pub struct UserSpec {
    tensor: Py<PyAny>,
    topology: Vec<String>,
    name: String,
    #[pyo3(attribute("_depends"))]
    depends: String,
}

/// A space argument: a built-in space's spec or an `ldcurves.Metric`.
#[derive(FromPyObject)]
pub enum SpaceArg {
    /// `torus:a=2,b=1`, ...
    Spec(String),
    /// A metric written in Python.
    User(UserSpec),
}

impl UserSpec {
    /// The name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The dimension (one rule per axis).
    pub fn dim(&self) -> usize {
        self.topology.len()
    }

    /// The metric of dimension `D` (the dependence detected if `"auto"`).
    pub fn metric<const D: usize>(&self, py: Python<'_>) -> PyResult<PyMetric<D>> {
        let mut rules = [Boundary::Wrap; D];
        for (i, (r, t)) in rules.iter_mut().zip(&self.topology).enumerate() {
            *r = t
                .parse()
                .map_err(|e| PyValueError::new_err(format!("{}: topology[{i}]: {e}", self.name)))?;
        }
        let m = PyMetric {
            tensor: Arc::new(self.tensor.clone_ref(py)),
            rules,
            name: self.name.clone(),
            dependence: Dependence::Several,
            failed: Arc::new(Mutex::new(None)),
            stopped: Arc::new(AtomicBool::new(false)),
        };
        let dependence = match self.depends.as_str() {
            "auto" => return py.detach(|| m.detected()),
            "constant" => Dependence::Constant,
            "several" => Dependence::Several,
            k => match k.parse::<usize>() {
                Ok(k) if k < D => Dependence::One(k),
                _ => {
                    return Err(PyValueError::new_err(format!(
                        "{}: depends = {k}: None (detect), \"constant\", \"several\" or an axis 0 to {}",
                        self.name,
                        D - 1
                    )));
                }
            },
        };
        Ok(PyMetric { dependence, ..m })
    }
}

/// Run `kernel` on `metric` with [`interrupt::run`] (GIL released, Ctrl-C
/// checked) within `budget`, which the kernel gets with the cancellation
/// flag; the callable's failure, if any, in place of the result. After an
/// interruption the metric stops calling Python, so a kernel that has not
/// seen the flag yet runs out quickly.
pub fn run<T, F, const D: usize>(
    py: Python<'_>,
    metric: PyMetric<D>,
    budget: Budget,
    kernel: F,
) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce(PyMetric<D>, Budget) -> PyResult<T> + Send + 'static,
{
    let handle = metric.clone();
    // The worker thread attaches once and detaches at once: it keeps its
    // Python thread state, so each tensor call on it only takes the GIL
    // (without this, every call would create and destroy a thread state).
    let worker = move |b| Python::attach(|py| py.detach(|| kernel(metric, b)));
    match interrupt::run(py, budget, worker) {
        Ok(r) => handle.result(r),
        Err(e) => {
            handle.stop();
            Err(e)
        }
    }
}

/// A [`Metric`] whose tensor is a Python callable (see the module's notes).
#[derive(Clone)]
pub struct PyMetric<const D: usize> {
    tensor: Arc<Py<PyAny>>,
    rules: [Boundary; D],
    name: String,
    dependence: Dependence,
    /// The first failure of the callable or of its value.
    failed: Arc<Mutex<Option<PyErr>>>,
    /// Set when the caller has gone (Ctrl-C): no more Python calls.
    stopped: Arc<AtomicBool>,
}

impl<const D: usize> PyMetric<D> {
    /// The metric declaring the dependence that [`check_dependence`]
    /// accepts first among: none (constant), one axis (`0, 1, ...`),
    /// several; the same sampling as the check, so a metric is never
    /// declared something the solvers would reject.
    fn detected(self) -> PyResult<Self> {
        let candidates = std::iter::once(Dependence::Constant).chain((0..D).map(Dependence::One));
        for dependence in candidates {
            let m = PyMetric {
                dependence,
                ..self.clone()
            };
            let checked = check_dependence(&m);
            if let Some(e) = self.failure() {
                return Err(e);
            }
            match checked {
                Ok(()) => return Ok(m),
                Err(MetricError::Dependence { .. }) => {}
                Err(e) => return Err(value_error(format!("{}: {e}", self.name))),
            }
        }
        Ok(PyMetric {
            dependence: Dependence::Several,
            ..self
        })
    }

    /// The first failure recorded by a tensor evaluation, if any (taken:
    /// raised once).
    pub fn failure(&self) -> Option<PyErr> {
        self.failed.lock().ok().and_then(|mut f| f.take())
    }

    /// The solver's result, or the callable's failure in its place.
    pub fn result<T>(&self, r: PyResult<T>) -> PyResult<T> {
        match self.failure() {
            Some(e) => Err(e),
            None => r,
        }
    }

    /// No more Python calls (the caller has gone).
    pub fn stop(&self) {
        self.stopped.store(true, Ordering::Relaxed);
    }

    /// One checked evaluation.
    fn evaluate(&self, py: Python<'_>, u: &SVector<f64, D>) -> PyResult<SMatrix<f64, D, D>> {
        let at = || format!("{}: tensor(p) at p = {:?}", self.name, u.as_slice());
        let p = PyArray1::from_slice(py, u.as_slice());
        let value = self.tensor.bind(py).call1((p,))?;
        let valid = format!("a ({D}, {D}) array of finite numbers, symmetric positive definite");
        // a float64 array is read as it is; anything else through np.asarray
        let a: PyReadonlyArray2<'_, f64> = match value.extract() {
            Ok(a) => a,
            Err(_) => py
                .import("numpy")?
                .call_method1("asarray", (&value, "float64"))
                .map_err(|e| PyValueError::new_err(format!("{} returned {e}: {valid}", at())))?
                .extract()
                .map_err(|_| {
                    PyValueError::new_err(format!("{} did not return a 2-D array: {valid}", at()))
                })?,
        };
        if a.shape() != [D, D] {
            return Err(PyValueError::new_err(format!(
                "{} returned shape {:?}: {valid}",
                at(),
                a.shape()
            )));
        }
        let a = a.as_array();
        let g = SMatrix::<f64, D, D>::from_fn(|i, j| a[[i, j]]);
        check_tensor(u, &g).map_err(|e| PyValueError::new_err(format!("{}: {e}", self.name)))?;
        Ok(g)
    }
}

impl<const D: usize> Metric<D> for PyMetric<D> {
    fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let failed = self.failed.lock().map_or(true, |f| f.is_some());
        if failed || self.stopped.load(Ordering::Relaxed) {
            return SMatrix::identity();
        }
        match Python::attach(|py| self.evaluate(py, u)) {
            Ok(g) => g,
            Err(e) => {
                if let Ok(mut f) = self.failed.lock() {
                    f.get_or_insert(e);
                }
                SMatrix::identity()
            }
        }
    }

    fn boundaries(&self) -> [Boundary; D] {
        self.rules
    }

    fn dependence(&self) -> Dependence {
        self.dependence
    }

    fn describe(&self) -> String {
        self.name.clone()
    }
}
