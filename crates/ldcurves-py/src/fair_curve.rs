//! The fair curve of a space, built-in or an `ldcurves.Metric` (`ldc curve
//! --space`): length-fair rows at equal steps of Riemannian arc length,
//! time-fair rows (the transport, docs/MATH.md section 7.1) at equal steps
//! of time, or the naive curve; each row `t, s, p` (and the embedding `x`
//! of a built-in space), as the columns of `ldc curve --fairness time`.

use crate::convert::{budget, value_error};
use crate::fairness::{direction, fair_curve_error, fairness_of, solver_of, space_of};
use crate::interrupt;
use crate::user_metric::{self, SpaceArg, UserSpec};
use ldcurves::fair::SpectralOptions;
use ldcurves::fair::{FairCurve, Fairness, RolledCurve, Solver};
use ldcurves::metric::{with_dim, Embedding, Metric, Space, SpaceVisitor};
use ldcurves::Budget;
use nalgebra::SVector;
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

/// The rows of the fair curve of `space` at the curve parameters `rs`,
/// with `embed` appending a point's embedding (`e` numbers).
#[allow(clippy::too_many_arguments)] // the curve's parts, none of them optional
fn curve_rows<M: Metric<D> + Clone + Sync, const D: usize>(
    space: M,
    a: SVector<f64, D>,
    kind: Kind,
    budget: Budget,
    rs: Vec<f64>,
    e: usize,
    embed: impl Fn(&M, &SVector<f64, D>, &mut Vec<f64>),
) -> PyResult<Rows> {
    let curve = FairCurve::builder(space)
        .direction(a)
        .naive(kind.naive)
        .fairness(kind.fairness)
        .solver(kind.solver);
    let curve = match kind.spectral_grid {
        Some(grid) => curve.spectral_options(SpectralOptions {
            grid,
            ..SpectralOptions::default()
        }),
        None => curve,
    };
    let curve = curve.budget(budget).build().map_err(fair_curve_error)?;
    let n = rs.len();
    let mut r = Rows {
        t: Vec::with_capacity(n),
        s: Vec::with_capacity(n),
        p: Vec::with_capacity(n * D),
        x: Vec::with_capacity(n * e),
        d: D,
        e,
    };
    for sample in curve.samples_at(rs) {
        let sample = sample.map_err(value_error)?;
        r.t.push(sample.t);
        r.s.push(sample.s);
        r.p.extend_from_slice(sample.p.as_slice());
        embed(curve.space(), &sample.p, &mut r.x);
    }
    Ok(r)
}

/// The visitor of a built-in space's rows: [`curve_rows`] with its
/// embedding, or the rolled cube surface.
struct Draw<'a> {
    alpha: Option<&'a [f64]>,
    kind: Kind,
    budget: Budget,
    rs: Vec<f64>,
}

impl SpaceVisitor for Draw<'_> {
    type Output = PyResult<Rows>;

    fn metric<M, const D: usize, const E: usize>(self, space: M) -> Self::Output
    where
        M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static,
    {
        let a = direction::<D>(self.alpha, Some(space.default_direction()))?;
        curve_rows(space, a, self.kind, self.budget, self.rs, E, |m, p, x| {
            let y: SVector<f64, E> = m.embed(p);
            x.extend_from_slice(y.as_slice());
        })
    }

    fn rolled(self) -> Self::Output {
        rolled_rows(self.alpha, self.kind, self.rs)
    }
}

/// The cube surface, rolled (flat faces: length- and time-fair at once).
fn rolled_rows(alpha: Option<&[f64]>, kind: Kind, rs: Vec<f64>) -> PyResult<Rows> {
    if kind.fairness == Fairness::Time {
        return Err(PyValueError::new_err(
            "cube-surface: the faces are flat and the curve is drawn by rolling, so it is length- and time-fair at once; use fairness=\"length\"",
        ));
    }
    let a = direction::<2>(alpha, None)?;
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
    alpha: Option<&[f64]>,
    kind: Kind,
    budget: Budget,
    rs: Vec<f64>,
) -> PyResult<Rows> {
    if matches!(space, Space::Cube { .. }) {
        return Err(PyValueError::new_err(
            "cube: use CubeCurve (its curves are exact polylines)",
        ));
    }
    space
        .visit(Draw {
            alpha,
            kind,
            budget,
            rs,
        })
        .map_err(|e| PyValueError::new_err(format!("{space}: {e}")))?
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
            let a = direction::<D>(alpha.as_deref(), None)?;
            curve_rows(m, a, kind, budget, rs, 0, |_, _, _| {})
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
/// `fairness = "length"` or `"naive"`, time for `"time"`; the solve within
/// `time_budget` seconds ([`crate::convert::budget`]), stopped by Ctrl-C.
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
                builtin_rows(&space, alpha.as_deref(), kind, budget, rs)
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
