//! Coverage with a sensor footprint and the baseline patterns.

use crate::convert::{budget, par, rows, value_error, vector};
use crate::interrupt;
use ldc_coverage::{
    baseline as make_baseline, coverage as measure, scenario_fractions, scenarios, BaselineOptions,
    CoverageOptions, Domain, Path, Pattern, ReportWithScenarios,
};
use ldc_floor::FloorMap;
use numpy::{IntoPyArray, PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// `"unit"` (the unit square) or `"grid:FILE"` (a floor plan: a text grid,
/// a PGM image or a ROS map_server YAML).
fn domain(spec: &str) -> PyResult<Domain> {
    match spec.split_once(':') {
        None if spec.eq_ignore_ascii_case("unit") => Ok(Domain::UnitSquare),
        Some((kind, file)) if kind.eq_ignore_ascii_case("grid") => {
            let map = FloorMap::load(std::path::Path::new(file)).map_err(value_error)?;
            Ok(Domain::Floor(map))
        }
        _ => Err(PyValueError::new_err(format!(
            "domain = {spec:?}: \"unit\" (the unit square) or \"grid:FILE\" (a floor plan)"
        ))),
    }
}

/// All coverage measures of a path `(s, points)`: the `ldc coverage` JSON
/// report as a string (the Python layer decodes it).
#[pyfunction]
#[pyo3(signature = (s, points, radius, taus = None, length = None, modes = 10, domain_spec = "unit", time_budget = None, workers = 1, unknown_radius = None))]
#[allow(clippy::too_many_arguments)]
fn coverage(
    py: Python<'_>,
    s: PyReadonlyArray1<'_, f64>,
    points: PyReadonlyArray2<'_, f64>,
    radius: f64,
    taus: Option<Vec<f64>>,
    length: Option<f64>,
    modes: usize,
    domain_spec: &str,
    time_budget: Option<f64>,
    workers: i64,
    unknown_radius: Option<Vec<f64>>,
) -> PyResult<String> {
    let (xy, d) = rows(&points)?;
    let path = Path::from_table(&vector(&s), &xy, d).map_err(value_error)?;
    let dom = domain(domain_spec)?;
    path.check_inside(&dom).map_err(value_error)?;
    let opts = CoverageOptions {
        radius,
        taus: taus.unwrap_or_default(),
        length,
        modes,
        par: par(workers)?,
        ..CoverageOptions::default()
    };
    let b = budget(time_budget)?;
    let (report, scen) = interrupt::run(py, b, move |budget| {
        let o = CoverageOptions { budget, ..opts };
        let report = measure(&path, &dom, &o)?;
        let scen = scenario_fractions(&dom, unknown_radius)
            .map(|f| scenarios(&path, &dom, &o, &report, &f))
            .transpose()?;
        Ok::<_, ldc_coverage::CoverageError>((report, scen))
    })?
    .map_err(value_error)?;
    serde_json::to_string(&ReportWithScenarios {
        report: &report,
        scenarios: scen.as_ref(),
    })
    .map_err(value_error)
}

/// A baseline pattern's path: `(s, points)`.
#[pyfunction]
#[pyo3(signature = (pattern, radius, length = f64::INFINITY, seed = 0, domain_spec = "unit"))]
fn baseline<'py>(
    py: Python<'py>,
    pattern: &str,
    radius: f64,
    length: f64,
    seed: u64,
    domain_spec: &str,
) -> PyResult<crate::convert::Arrays<'py>> {
    let p = Pattern::parse(pattern).ok_or_else(|| {
        let names: Vec<&str> = Pattern::ALL.iter().map(|p| p.name()).collect();
        PyValueError::new_err(format!(
            "pattern = {pattern:?}: one of {}",
            names.join(", ")
        ))
    })?;
    let dom = domain(domain_spec)?;
    let opts = BaselineOptions {
        radius,
        length,
        seed,
        ..BaselineOptions::default()
    };
    let path = interrupt::run(py, ldcurves::Budget::default(), move |budget| {
        make_baseline(p, &BaselineOptions { budget, ..opts }, &dom)
    })?
    .map_err(value_error)?;
    let n = path.rows();
    let flat: Vec<f64> = path.points().iter().flatten().copied().collect();
    let pts = PyArray1::from_vec(py, flat).reshape([n, 2])?;
    Ok((path.s().to_vec().into_pyarray(py), pts))
}

/// Register the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(coverage, m)?)?;
    m.add_function(wrap_pyfunction!(baseline, m)?)?;
    Ok(())
}
