//! Discrepancy of point sets (scipy's conventions for the L2 family, and
//! the kernels, weights, prefixes and updates scipy lacks: docs/qmc.md).

use crate::convert::{par, points, value_error, vector};
use crate::interrupt;
use ldcurves::discrepancy::l2_update::{
    l2_iterative_weighted, l2_optimize_swaps, l2_swap_update, l2_update_weighted, SwapSearch,
};
use ldcurves::discrepancy::{
    kronecker_prefix, l2_cost_estimate_with, l2_evaluate, l2_prefix, L2Discrepancy, L2Kind,
    L2Method, L2Partial, Weights,
};
use ldcurves::Dd;
use ldcurves::ExactSum;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The kernel named `method` (scipy's names and `"L2"`, `"S2"`,
/// `"periodic"` with `alpha`).
fn kind(method: &str, alpha: Option<u32>) -> PyResult<L2Kind> {
    L2Kind::from_name(method, alpha).map_err(value_error)
}

/// `weights=` (product weights) and `order_weights=` (POD's `Gamma_l`).
fn weights(w: Option<Vec<f64>>, order: Option<Vec<f64>>) -> PyResult<Weights> {
    match (w, order) {
        (None, None) => Ok(Weights::Classical),
        (Some(w), None) => Ok(Weights::Product(w)),
        (Some(product), Some(order)) => Ok(Weights::Pod { product, order }),
        (None, Some(_)) => Err(PyValueError::new_err(
            "order_weights needs weights (POD weights: gamma_k per coordinate and Gamma_l per projection order)",
        )),
    }
}

/// The value in scipy's output form; unlike [`L2Discrepancy::scipy`], an
/// iterative L2-star value whose square is negative is NaN (as `sqrt` in
/// scipy), not 0.
fn scipy_form(v: L2Discrepancy) -> f64 {
    if v.kind.scipy_squared() {
        v.squared()
    } else {
        v.squared().sqrt()
    }
}

/// `scipy.stats.qmc.discrepancy` for every kernel: CD, WD, MD and the new
/// kernels squared, L2-star its root. `iterative`: the value as if there
/// were `n + 1` points (the starting value of [`update_discrepancy`]).
#[pyfunction]
#[pyo3(signature = (sample, method = "CD", workers = 1, iterative = false, weights = None, order_weights = None, alpha = None, exact = false))]
#[allow(clippy::too_many_arguments)]
fn discrepancy(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    method: &str,
    workers: i64,
    iterative: bool,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
    exact: bool,
) -> PyResult<f64> {
    let k = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let par = par(workers)?;
    let p = points(&sample)?;
    let m = if exact {
        L2Method::Exact
    } else {
        L2Method::Auto
    };
    let estimate = l2_cost_estimate_with(p.n(), p.d(), k, &w, m, par).as_secs_f64();
    let v = interrupt::run_on_points(py, estimate, p, move |p| {
        if iterative {
            l2_iterative_weighted(p, k, &w, par)
        } else {
            l2_evaluate(p, k, &w, m, par)
        }
    })?;
    Ok(scipy_form(v.map_err(value_error)?))
}

/// The value of every prefix `x_1..x_k`, `k = 1..n`, in scipy's form (one
/// `O(n^2 d)` pass, exact sums).
#[pyfunction]
#[pyo3(signature = (sample, method = "CD", workers = 1, weights = None, order_weights = None, alpha = None))]
fn discrepancy_prefix<'py>(
    py: Python<'py>,
    sample: PyReadonlyArray2<'_, f64>,
    method: &str,
    workers: i64,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let k = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let par = par(workers)?;
    let p = points(&sample)?;
    let estimate =
        2.0 * l2_cost_estimate_with(p.n(), p.d(), k, &w, L2Method::Exact, par).as_secs_f64();
    let v = interrupt::run_on_points(py, estimate, p, move |p| l2_prefix(p, k, &w, par))?
        .map_err(value_error)?;
    Ok(PyArray1::from_vec(py, forms(k, &v)))
}

fn forms(k: L2Kind, v: &[Dd]) -> Vec<f64> {
    v.iter()
        .map(|&squared_dd| {
            scipy_form(L2Discrepancy {
                kind: k,
                squared_dd,
            })
        })
        .collect()
}

/// The value of every prefix of the Kronecker sequence `{s + a generator}`
/// (a rank-1 lattice: `generator = z / N`) in `O(n d)`, for the
/// shift-invariant kernels (WD, periodic); independent of the shift.
#[pyfunction]
#[pyo3(signature = (generator, n, method = "periodic", weights = None, order_weights = None, alpha = None))]
fn kronecker_discrepancy<'py>(
    py: Python<'py>,
    generator: PyReadonlyArray1<'_, f64>,
    n: usize,
    method: &str,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let k = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let g = vector(&generator);
    let v = py
        .detach(move || kronecker_prefix(&g, n, k, &w))
        .map_err(value_error)?;
    Ok(PyArray1::from_vec(py, forms(k, &v)))
}

/// scipy's value form back to the squared value.
fn squared_of(k: L2Kind, value: f64) -> L2Discrepancy {
    let squared = if k.scipy_squared() {
        value
    } else {
        value * value
    };
    L2Discrepancy {
        kind: k,
        squared_dd: Dd::from(squared),
    }
}

/// `scipy.stats.qmc.update_discrepancy` for every method: the value of
/// `sample` plus `x_new` from `initial_disc`, the iterative value of
/// `sample` in scipy's form (L2-star: the root).
#[pyfunction]
#[pyo3(signature = (x_new, sample, initial_disc, method = "CD", weights = None, order_weights = None, alpha = None))]
#[allow(clippy::too_many_arguments)]
fn update_discrepancy(
    py: Python<'_>,
    x_new: PyReadonlyArray1<'_, f64>,
    sample: PyReadonlyArray2<'_, f64>,
    initial_disc: f64,
    method: &str,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<f64> {
    let k = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let initial = squared_of(k, initial_disc);
    let x = vector(&x_new);
    let p = points(&sample)?;
    let estimate = 1e-8 * (p.n() * p.d()) as f64;
    let v = interrupt::run_on_points(py, estimate, p, move |p| {
        l2_update_weighted(&x, p, initial, &w)
    })?;
    Ok(scipy_form(v.map_err(value_error)?))
}

/// The value after exchanging coordinate `k` of points `i` and `j` of
/// `sample` (whose value is `disc`, scipy's form), in `O(n d)`.
#[pyfunction]
#[pyo3(signature = (sample, i, j, k, disc, method = "CD", weights = None, order_weights = None, alpha = None))]
#[allow(clippy::too_many_arguments)]
fn swap_update(
    py: Python<'_>,
    sample: PyReadonlyArray2<'_, f64>,
    i: usize,
    j: usize,
    k: usize,
    disc: f64,
    method: &str,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<f64> {
    let kd = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let current = squared_of(kd, disc);
    let p = points(&sample)?;
    let v = py.detach(|| l2_swap_update(&p, i, j, k, current, &w));
    Ok(scipy_form(v.map_err(value_error)?))
}

/// scipy's `random-cd` optimisation for every kernel: returns the
/// optimised copy of `sample` and its value (scipy's form).
#[pyfunction]
#[pyo3(signature = (sample, method = "CD", n_nochange = 100, n_iters = 10000, seed = 0, weights = None, order_weights = None, alpha = None))]
#[allow(clippy::too_many_arguments)]
fn optimize_swaps<'py>(
    py: Python<'py>,
    sample: PyReadonlyArray2<'_, f64>,
    method: &str,
    n_nochange: usize,
    n_iters: usize,
    seed: u64,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, f64)> {
    let kd = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let p = points(&sample)?;
    let (n, d) = (p.n(), p.d());
    let mut data = p.data().to_vec();
    let search = SwapSearch {
        n_nochange,
        n_iters,
        seed,
    };
    let v = py
        .detach(|| l2_optimize_swaps(&mut data, d, kd, &w, search, ldcurves::Par::Seq))
        .map_err(value_error)?;
    let out = PyArray1::from_vec(py, data).reshape([n, d])?;
    Ok((out, scipy_form(v)))
}

/// A partial as plain Python data: `(points, S1 chunks, S2 chunks)`.
type PartialData = (usize, Vec<(usize, i64)>, Vec<(usize, i64)>);

/// The exact partial of one block `x` (`y` = None) or of the block pair
/// `(x, y)` (docs/qmc.md section 3), one thread, the GIL released: the
/// task of `ldcurves.dask`.
#[pyfunction]
#[pyo3(signature = (x, y = None, method = "CD", weights = None, order_weights = None, alpha = None))]
fn _l2_partial(
    py: Python<'_>,
    x: PyReadonlyArray2<'_, f64>,
    y: Option<PyReadonlyArray2<'_, f64>>,
    method: &str,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<PartialData> {
    let k = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let px = points(&x)?;
    let py_ = y.as_ref().map(points).transpose()?;
    let part = py
        .detach(|| match &py_ {
            None => L2Partial::single_block(&px, k, &w, ldcurves::Par::Seq),
            Some(q) => L2Partial::pair_block(&px, q, k, &w, ldcurves::Par::Seq),
        })
        .map_err(value_error)?;
    Ok(data_of(&part))
}

/// A partial as plain Python data.
fn data_of(p: &L2Partial) -> PartialData {
    let (s1, s2) = p.sums();
    (p.points(), s1.chunks(), s2.chunks())
}

/// Merge partials of `_l2_partial` (exact, any order) into one, the
/// kernel named as the Python functions name it.
fn merged(
    parts: &[PartialData],
    d: usize,
    method: &str,
    (weights, order_weights): (Option<Vec<f64>>, Option<Vec<f64>>),
    alpha: Option<u32>,
) -> PyResult<L2Partial> {
    let k = kind(method, alpha)?;
    let w = self::weights(weights, order_weights)?;
    let sum = |c: &[(usize, i64)]| {
        ExactSum::from_chunks(c).ok_or_else(|| PyValueError::new_err("not an exact-sum partial"))
    };
    let mut total: Option<L2Partial> = None;
    for (points, s1, s2) in parts {
        let p = L2Partial::from_parts(k, w.clone(), d, *points, sum(s1)?, sum(s2)?)
            .map_err(value_error)?;
        match &mut total {
            None => total = Some(p),
            Some(t) => t.merge(&p).map_err(value_error)?,
        }
    }
    total.ok_or_else(|| PyValueError::new_err("no partials to combine"))
}

/// Merge partials of `_l2_partial` (exact, any order) into the value of
/// the `n` points in `d` dimensions, scipy's form.
#[pyfunction]
#[pyo3(signature = (parts, n, d, method = "CD", weights = None, order_weights = None, alpha = None))]
#[allow(clippy::too_many_arguments)]
fn _l2_combine(
    parts: Vec<PartialData>,
    n: usize,
    d: usize,
    method: &str,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<f64> {
    let total = merged(&parts, d, method, (weights, order_weights), alpha)?;
    Ok(scipy_form(total.finish(n).map_err(value_error)?))
}

/// Merge partials of `_l2_partial` (exact, any order) into one partial,
/// the state `ldcurves.dask.update_discrepancy` carries from call to call.
#[pyfunction]
#[pyo3(signature = (parts, d, method = "CD", weights = None, order_weights = None, alpha = None))]
fn _l2_merge(
    parts: Vec<PartialData>,
    d: usize,
    method: &str,
    weights: Option<Vec<f64>>,
    order_weights: Option<Vec<f64>>,
    alpha: Option<u32>,
) -> PyResult<PartialData> {
    Ok(data_of(&merged(
        &parts,
        d,
        method,
        (weights, order_weights),
        alpha,
    )?))
}

/// Seconds of the kernel alone (after the conversion, on this thread):
/// the reference of the call-overhead benchmark (python/bench).
#[pyfunction]
fn _kernel_seconds(sample: PyReadonlyArray2<'_, f64>, method: &str, workers: i64) -> PyResult<f64> {
    let k = kind(method, None)?;
    let par = par(workers)?;
    let p = points(&sample)?;
    let t = std::time::Instant::now();
    l2_evaluate(&p, k, &Weights::Classical, L2Method::Auto, par).map_err(value_error)?;
    Ok(t.elapsed().as_secs_f64())
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(discrepancy_prefix, m)?)?;
    m.add_function(wrap_pyfunction!(kronecker_discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(update_discrepancy, m)?)?;
    m.add_function(wrap_pyfunction!(swap_update, m)?)?;
    m.add_function(wrap_pyfunction!(optimize_swaps, m)?)?;
    m.add_function(wrap_pyfunction!(_l2_partial, m)?)?;
    m.add_function(wrap_pyfunction!(_l2_combine, m)?)?;
    m.add_function(wrap_pyfunction!(_l2_merge, m)?)?;
    m.add_function(wrap_pyfunction!(_kernel_seconds, m)?)?;
    Ok(())
}
