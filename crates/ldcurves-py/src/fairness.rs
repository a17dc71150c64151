//! The fairness report of a space (`ldc fairness --format json`) and its
//! fair curve sampled at equal Riemannian arc length (`ldc curve --space`).

use crate::convert::{value_error, Arrays};
use crate::curve::arrays;
use crate::interrupt;
use ldcurves::core::Budget;
use ldcurves::cube::Direction;
use ldcurves::fair::{FairCurve, RolledCurve};
use ldcurves::fairness::{feasibility, q_stats, Reparam, SolveOptions};
use ldcurves::metric::{Boundary, Embedding, Euclidean, Metric, Space};
use nalgebra::SVector;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use serde_json::json;

/// Largest number of rows of a fair curve.
const MAX_ROWS: f64 = 1e8;

fn space_of(text: &str) -> PyResult<Space> {
    text.parse::<Space>().map_err(value_error)
}

/// `alpha` as a direction of dimension `D`, or the default.
fn direction<const D: usize>(
    alpha: Option<&[f64]>,
    default: Option<SVector<f64, D>>,
) -> PyResult<SVector<f64, D>> {
    match alpha {
        Some(a) if a.len() != D => Err(PyValueError::new_err(format!(
            "alpha has {} components: the space has dimension {D}",
            a.len()
        ))),
        Some(a) => Ok(*Direction::<D>::from_slice(a).map_err(value_error)?.vector()),
        None => Ok(default.unwrap_or_else(|| *Direction::<D>::golden().vector())),
    }
}

/// The report of `ldc fairness` (its keys and values, the same library
/// calls): Q of eq. 27, its statistics over the naive parametrisation, the
/// solved reparametrisation `h` on `grid` intervals, the feasibility limit.
fn report<M: Metric<D> + Clone, const D: usize>(
    metric: M,
    alpha: Option<&[f64]>,
    default: Option<SVector<f64, D>>,
    grid: usize,
) -> PyResult<serde_json::Value> {
    let a = direction::<D>(alpha, default)?;
    // as `ldc fairness`: (n + 1)^D statistics points, within q_stats's limit
    let fit = (5e7_f64.powf(1.0 / D as f64).floor() as usize).saturating_sub(1);
    let cap = if D >= 3 { 64 } else { 1000 };
    let n_stats = grid.min(cap).min(fit).max(1);
    let stats = q_stats(&metric, &a, n_stats).map_err(value_error)?;
    let feas = feasibility(&metric, &a).map_err(value_error)?;
    let r = Reparam::solve(&metric, &a, &SolveOptions::default()).map_err(value_error)?;
    let fine = r.residual_on(10 * grid.max(200));
    let h: Vec<[f64; 2]> = (0..=grid)
        .map(|i| {
            let w = i as f64 / grid as f64;
            [w, r.h(w)]
        })
        .collect();
    Ok(json!({
        "space": metric.describe(),
        "alpha": a.as_slice(),
        "axis": r.axis(),
        "q": r.q(),
        "q_min": r.q_min(),
        "w_qmin": feas.w_qmin,
        "max_feasible_ratio": feas.max_ratio,
        "sheared": feas.shear,
        "residual": fine.max(r.residual()),
        "naive_q_ratio": stats.ratio,
        "naive_q_min": stats.min,
        "naive_q_max": stats.max,
        "h": h,
    }))
}

fn report_of(space: Space, alpha: Option<&[f64]>, grid: usize) -> PyResult<serde_json::Value> {
    macro_rules! cube {
        ($d:expr, $($n:literal)*) => {
            match $d {
                $($n => report::<_, $n>(Euclidean::<$n>::new([Boundary::Wrap; $n]), alpha, None, grid),)*
                d => Err(PyValueError::new_err(format!("cube:d={d}: the fairness report supports d = 1 to 16"))),
            }
        };
    }
    match space {
        Space::Cube { d } => cube!(d, 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16),
        Space::Annulus(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::Torus(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::SphereZone(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::So3Zone(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::Arm2(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::Arm3(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::Terrain(s) => report(s, alpha, Some(s.default_direction()), grid),
        Space::StarAnnulus(s) => {
            let a = s.default_direction();
            report(s, alpha, Some(a), grid)
        }
        Space::CubeSurface => Err(PyValueError::new_err(
            "cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        )),
    }
}

/// `ldc fairness --format json` as a JSON string (the Python layer decodes it).
#[pyfunction]
#[pyo3(signature = (space, alpha = None, grid = 100))]
fn fairness(py: Python<'_>, space: &str, alpha: Option<Vec<f64>>, grid: usize) -> PyResult<String> {
    if grid == 0 || grid > 100_000 {
        return Err(PyValueError::new_err(format!(
            "grid = {grid}: 1 to 100000 intervals"
        )));
    }
    let space = space_of(space)?;
    let v = interrupt::run(py, Budget::default(), move |_| {
        report_of(space, alpha.as_deref(), grid).map(|v| v.to_string())
    })??;
    Ok(v)
}

/// Arc lengths `0, step, 2 step, ...` up to `length`.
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

/// `(s, u, x)`: arc lengths, normalised coordinates (`D` per row) and the
/// embedding (`E` per row).
type Rows = (Vec<f64>, Vec<f64>, Vec<f64>);

fn curve_rows<M, const D: usize, const E: usize>(
    space: M,
    alpha: Option<&[f64]>,
    default: SVector<f64, D>,
    naive: bool,
    s: Vec<f64>,
) -> PyResult<(Rows, usize, usize)>
where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    let a = direction::<D>(alpha, Some(default))?;
    let curve = FairCurve::builder(space)
        .direction(a)
        .naive(naive)
        .build()
        .map_err(value_error)?;
    let (mut u, mut x) = (
        Vec::with_capacity(s.len() * D),
        Vec::with_capacity(s.len() * E),
    );
    for &r in &s {
        let (p, e): (SVector<f64, D>, SVector<f64, E>) = curve.point(r).map_err(value_error)?;
        u.extend_from_slice(p.as_slice());
        x.extend_from_slice(e.as_slice());
    }
    Ok(((s, u, x), D, E))
}

fn rolled_rows(alpha: Option<&[f64]>, s: Vec<f64>) -> PyResult<(Rows, usize, usize)> {
    let a = direction::<2>(alpha, None)?;
    let mut curve = RolledCurve::builder()
        .direction([a[0], a[1]])
        .build()
        .map_err(value_error)?;
    let (mut u, mut x) = (
        Vec::with_capacity(s.len() * 2),
        Vec::with_capacity(s.len() * 3),
    );
    for &r in &s {
        let p = curve.next_point(r).map_err(value_error)?;
        u.extend_from_slice(&p.face_coords);
        x.extend_from_slice(&p.point);
    }
    Ok(((s, u, x), 2, 3))
}

fn rows_of(
    space: Space,
    alpha: Option<&[f64]>,
    naive: bool,
    s: Vec<f64>,
) -> PyResult<(Rows, usize, usize)> {
    match space {
        Space::Cube { .. } => Err(PyValueError::new_err(
            "cube: use CubeCurve (its curves are exact polylines)",
        )),
        Space::Annulus(m) => curve_rows::<_, 2, 2>(m, alpha, m.default_direction(), naive, s),
        Space::Torus(m) => curve_rows::<_, 2, 3>(m, alpha, m.default_direction(), naive, s),
        Space::SphereZone(m) => curve_rows::<_, 2, 3>(m, alpha, m.default_direction(), naive, s),
        Space::So3Zone(m) => curve_rows::<_, 3, 9>(m, alpha, m.default_direction(), naive, s),
        Space::Arm2(m) => curve_rows::<_, 2, 2>(m, alpha, m.default_direction(), naive, s),
        Space::Arm3(m) => curve_rows::<_, 3, 2>(m, alpha, m.default_direction(), naive, s),
        Space::Terrain(m) => curve_rows::<_, 2, 3>(m, alpha, m.default_direction(), naive, s),
        Space::StarAnnulus(m) => {
            let a = m.default_direction();
            curve_rows::<_, 2, 2>(m, alpha, a, naive, s)
        }
        Space::CubeSurface => rolled_rows(alpha, s),
    }
}

/// The fair (or, `naive`, the unreparametrised) curve of `space` at
/// `s = 0, step, ...` up to `length` (Riemannian arc length): `(s, u, x)`
/// arrays as `((s, u), x)`, `u` the normalised coordinates and `x` the
/// embedding.
#[pyfunction]
#[pyo3(signature = (space, length, step, alpha = None, naive = false))]
fn fair_curve<'py>(
    py: Python<'py>,
    space: &str,
    length: f64,
    step: f64,
    alpha: Option<Vec<f64>>,
    naive: bool,
) -> PyResult<(Arrays<'py>, Bound<'py, PyArray2<f64>>)> {
    let space = space_of(space)?;
    let s = lengths(length, step)?;
    let ((s, u, x), d, e) = interrupt::run(py, Budget::default(), move |_| {
        rows_of(space, alpha.as_deref(), naive, s)
    })??;
    let n = s.len();
    let (s, u) = arrays(py, s, u, d)?;
    let x = PyArray1::from_vec(py, x).reshape([n, e])?;
    Ok(((s, u), x))
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(fairness, m)?)?;
    m.add_function(wrap_pyfunction!(fair_curve, m)?)?;
    Ok(())
}
