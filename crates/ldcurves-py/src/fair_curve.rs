//! The fair curve of a space, built-in or an `ldcurves.Metric` (`ldc curve
//! --space`): length-fair rows at equal steps of Riemannian arc length,
//! time-fair rows (the transport, docs/MATH.md section 7.1) at equal steps
//! of time, or the naive curve; each row `t, s, p` (and the embedding `x`
//! of a built-in space), as the columns of `ldc curve --fairness time`.

use crate::convert::{budget, value_error};
use crate::fairness::{any_fair_error, direction, fairness_of, solver_of, space_of};
use crate::interrupt;
use crate::user_metric::{self, SpaceArg, UserSpec};
use ldcurves::dynamic::{AnyFairCurve, AnyFairError, AnyFairOptions, AnyMetric};
use ldcurves::fair::{Fairness, RolledCurve, Solver};
use ldcurves::metric::{with_dim, Space};
use ldcurves::Budget;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Largest number of rows of a fair curve.
const MAX_ROWS: f64 = 1e8;

/// The curve parameters `0, step, 2 step, ...` up to `length` (arc length,
/// or time for a time-fair curve).
fn lengths(length: f64, step: f64) -> PyResult<Vec<f64>> {
    if !(length.is_finite() && length >= 0.0 && step.is_finite() && step > 0.0) {
        return Err(PyValueError::new_err(format!(
            "length = {length}, step = {step}: a finite length >= 0 and a finite step > 0"
        )));
    }
    let n = (length / step).floor();
    if n > MAX_ROWS {
        return Err(PyValueError::new_err(format!(
            "step = {step} gives more than 1e8 rows for length {length}"
        )));
    }
    Ok((0..=n as u64).map(|k| k as f64 * step).collect())
}

/// How the curve is drawn.
#[derive(Debug, Clone, Copy)]
struct Kind {
    naive: bool,
    fairness: Fairness,
    solver: Solver,
    /// Points per axis of the first spectral grid (`None`: the library's).
    spectral_grid: Option<usize>,
}

/// The rows: time, arc length, parameters (`d` per row), embedding (`e`
/// per row, `e = 0` for a Python metric).
struct Rows {
    t: Vec<f64>,
    s: Vec<f64>,
    p: Vec<f64>,
    x: Vec<f64>,
    d: usize,
    e: usize,
}

impl Kind {
    /// The facade's options for this kind, direction `alpha` and `budget`.
    fn options(self, alpha: Option<Vec<f64>>, budget: Budget) -> AnyFairOptions {
        AnyFairOptions {
            direction: alpha,
            naive: self.naive,
            fairness: self.fairness,
            solver: self.solver,
            spectral_grid: self.spectral_grid,
            budget,
            ..AnyFairOptions::default()
        }
    }
}

/// The rows of `curve` at the curve parameters `rs`.
fn curve_rows(curve: Result<AnyFairCurve, AnyFairError>, rs: Vec<f64>) -> PyResult<Rows> {
    let curve = curve.map_err(any_fair_error)?;
    let (n, d, e) = (rs.len(), curve.dim(), curve.embed_dim());
    let mut r = Rows {
        t: Vec::with_capacity(n),
        s: Vec::with_capacity(n),
        p: Vec::with_capacity(n * d),
        x: Vec::with_capacity(n * e),
        d,
        e,
    };
    for sample in curve.samples_at(Box::new(rs.into_iter())) {
        let sample = sample.map_err(value_error)?;
        r.t.push(sample.t);
        r.s.push(sample.s);
        r.p.extend_from_slice(&sample.p);
        r.x.extend_from_slice(&sample.x);
    }
    Ok(r)
}

/// The cube surface, rolled (flat faces: length- and time-fair at once).
fn rolled_rows(alpha: Option<&[f64]>, kind: Kind, rs: Vec<f64>) -> PyResult<Rows> {
    if kind.fairness == Fairness::Time {
        return Err(PyValueError::new_err(
            "cube-surface: the faces are flat and the curve is drawn by rolling, so it is length- and time-fair at once; use fairness=\"length\"",
        ));
    }
    let a = direction::<2>(alpha)?;
    let mut curve = RolledCurve::builder()
        .direction([a[0], a[1]])
        .build()
        .map_err(value_error)?;
    let n = rs.len();
    let (mut p, mut x) = (Vec::with_capacity(n * 2), Vec::with_capacity(n * 3));
    for &r in &rs {
        let q = curve.next_point(r).map_err(value_error)?;
        p.extend_from_slice(&q.face_coords);
        x.extend_from_slice(&q.point);
    }
    Ok(Rows {
        t: rs.clone(),
        s: rs,
        p,
        x,
        d: 2,
        e: 3,
    })
}

fn builtin_rows(
    space: &Space,
    alpha: Option<Vec<f64>>,
    kind: Kind,
    budget: Budget,
    rs: Vec<f64>,
) -> PyResult<Rows> {
    match space {
        Space::Cube { .. } => Err(PyValueError::new_err(
            "cube: use CubeCurve (its curves are exact polylines)",
        )),
        Space::CubeSurface(_) => rolled_rows(alpha.as_deref(), kind, rs),
        _ => curve_rows(
            AnyFairCurve::of_space(space, &kind.options(alpha, budget)),
            rs,
        ),
    }
}

/// The rows of a metric written in Python (dimension 1 to
/// [`ldcurves::metric::dim::MAX_SMALL_DIM`]; no embedding).
fn user_rows(
    py: Python<'_>,
    spec: &UserSpec,
    alpha: Option<Vec<f64>>,
    kind: Kind,
    limit: Budget,
    rs: Vec<f64>,
) -> PyResult<Rows> {
    with_dim!(spec.dim(), D <= 4 => {
        let m = spec.metric::<D>(py)?;
        user_metric::run(py, m, limit, move |m, budget| {
            let curve = AnyFairCurve::of_metric(AnyMetric::new(m), &kind.options(alpha, budget));
            curve_rows(curve, rs)
        })
    })
    .map_err(|e| user_metric::dim_error(spec, e))?
}

/// `(t, s, p, x)` arrays: time, arc length, parameters, embedding (`None`
/// for a Python metric).
type CurveArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
    Option<Bound<'py, PyArray2<f64>>>,
);

/// The fair curve of `space` (a spec or an `ldcurves.Metric`) at curve
/// parameters `0, step, ...` up to `length`: Riemannian arc length for
/// `fairness = "length"` or `"naive"`, time for `"time"`; the solve and the
/// lengths the sampling accumulates within `time_budget` seconds
/// ([`crate::convert::budget`]), stopped by Ctrl-C.
#[pyfunction]
#[pyo3(signature = (space, length, step, alpha = None, fairness = "length", solver = "auto", time_budget = None, spectral_grid = None))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of ldcurves.fair_curve
fn fair_curve<'py>(
    py: Python<'py>,
    space: SpaceArg,
    length: f64,
    step: f64,
    alpha: Option<Vec<f64>>,
    fairness: &str,
    solver: &str,
    time_budget: Option<f64>,
    spectral_grid: Option<usize>,
) -> PyResult<CurveArrays<'py>> {
    if let Some(n) = spectral_grid.filter(|n| !(4..=1024).contains(n)) {
        return Err(PyValueError::new_err(format!(
            "spectral_grid = {n}: 4 to 1024 points per axis"
        )));
    }
    let naive = fairness == "naive";
    let kind = Kind {
        naive,
        fairness: if naive {
            Fairness::Length
        } else {
            fairness_of(fairness)?
        },
        solver: solver_of(solver)?,
        spectral_grid,
    };
    let rs = lengths(length, step)?;
    let limit = budget(time_budget)?;
    let r = match space {
        SpaceArg::Spec(text) => {
            let space = space_of(&text)?;
            interrupt::run(py, limit, move |budget| {
                builtin_rows(&space, alpha, kind, budget, rs)
            })??
        }
        SpaceArg::User(spec) => user_rows(py, &spec, alpha, kind, limit, rs)?,
    };
    let n = r.t.len();
    let p = PyArray1::from_vec(py, r.p).reshape([n, r.d])?;
    let x = match r.e {
        0 => None,
        e => Some(PyArray1::from_vec(py, r.x).reshape([n, e])?),
    };
    Ok((r.t.into_pyarray(py), r.s.into_pyarray(py), p, x))
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(fair_curve, m)?)?;
    Ok(())
}
