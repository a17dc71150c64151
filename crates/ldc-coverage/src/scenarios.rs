//! The two robot scenarios of the coverage benchmark for one path
//! (docs/coverage.md, "Floor plans"): an **interrupted mission**, stopped at
//! a uniformly random length in `[0, L]`, and an **unknown radius**, the
//! true sensor radius a fraction of the one the path was measured for.

use crate::domain::Domain;
use crate::error::CoverageError;
use crate::path::Path;
use crate::report::{coverage, CoverageOptions, CoverageReport};
use serde::Serialize;

/// The interrupted mission: the robot stops at a uniformly random length
/// in `[0, horizon]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Interrupted {
    /// The measured length `L`.
    pub horizon: f64,
    /// `E[P(S)]` for `S` uniform in `[0, L]`: `(1/L) int_0^L P =
    /// 1 - E[min(T, L)] / L` (the report's expected detection length).
    pub mean_coverage: f64,
    /// On a floor plan, the largest worst-cell share error over the
    /// report's stops (`None` on the square).
    pub worst_share_error: Option<f64>,
}

/// Coverage with a smaller true sensor radius.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RadiusPoint {
    /// The true radius.
    pub radius: f64,
    /// `P(L)` at the whole measured length with that radius.
    pub fraction: f64,
}

/// The true-radius fractions of the unknown-radius scenario on a floor
/// plan when none are given.
pub const UNKNOWN_RADII: [f64; 2] = [0.5, 0.2];

/// The fractions the front-ends measure: the ones given, else
/// [`UNKNOWN_RADII`] on a floor plan, else none (no scenarios on the square
/// unless asked for).
pub fn scenario_fractions(domain: &Domain, given: Option<Vec<f64>>) -> Option<Vec<f64>> {
    given.or_else(|| matches!(domain, Domain::Floor(_)).then(|| UNKNOWN_RADII.to_vec()))
}

/// A report and its scenarios as one JSON object (the scenarios' keys
/// beside the report's; none when there are no scenarios): what `ldc
/// coverage` prints and Python's `coverage` returns.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ReportWithScenarios<'a> {
    /// The report.
    #[serde(flatten)]
    pub report: &'a CoverageReport,
    /// Its scenarios, if measured.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub scenarios: Option<&'a Scenarios>,
}

/// Both scenarios of one report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Scenarios {
    /// The interrupted mission over the measured length.
    pub interrupted: Interrupted,
    /// The coverage at each true radius asked for.
    pub unknown_radius: Vec<RadiusPoint>,
}

/// The scenarios of `report` (made by [`coverage`] from `path`, `domain`
/// and `options`), with true radii `fractions * options.radius` (each in
/// `(0, 1]`): one more raster pass per fraction, under `options.budget`.
///
/// ```
/// use ldc_coverage::{coverage, scenarios, CoverageOptions, Domain, Path};
/// // One horizontal pass across the unit square at mid-height.
/// let path = Path::from_rows(&[0.0, 1.0], &[[0.0, 0.5], [1.0, 0.5]]).unwrap();
/// let opts = CoverageOptions { radius: 0.1, taus: vec![0.1, 0.2], ..Default::default() };
/// let rep = coverage(&path, &Domain::UnitSquare, &opts).unwrap();
/// let s = scenarios(&path, &Domain::UnitSquare, &opts, &rep, &[0.5]).unwrap();
/// // P(l) = 2 r l plus the half disc ahead (the one behind is outside), so
/// // the mean over stops is r + (1 - r) pi r^2 / 2 + r^3 (pi / 2 - 2 / 3)
/// let pi = std::f64::consts::PI;
/// let want = 0.1 + 0.9 * pi * 0.01 / 2.0 + 0.001 * (pi / 2.0 - 2.0 / 3.0);
/// assert!((s.interrupted.mean_coverage - want).abs() < 2e-3); // 0.1150
/// // half the radius, half the band
/// assert!((s.unknown_radius[0].fraction - 0.1).abs() < 2e-3);
/// ```
pub fn scenarios(
    path: &Path,
    domain: &Domain,
    options: &CoverageOptions,
    report: &CoverageReport,
    fractions: &[f64],
) -> Result<Scenarios, CoverageError> {
    let worst = report
        .coverage
        .iter()
        .filter_map(|c| c.share_error)
        .fold(None, |m: Option<f64>, e| Some(m.map_or(e, |m| m.max(e))));
    let interrupted = Interrupted {
        horizon: report.length,
        mean_coverage: 1.0 - report.expected_detection_length / report.length,
        worst_share_error: worst,
    };
    let mut unknown_radius = Vec::with_capacity(fractions.len());
    for &f in fractions {
        if !(f.is_finite() && f > 0.0 && f <= 1.0) {
            return Err(CoverageError::InvalidOption {
                name: "unknown radius",
                value: f.to_string(),
                valid: "fractions of the sensor radius in (0, 1]".into(),
            });
        }
        let o = CoverageOptions {
            radius: f * options.radius,
            taus: vec![],
            length: Some(report.length),
            ..options.clone()
        };
        let r = coverage(path, domain, &o)?;
        unknown_radius.push(RadiusPoint {
            radius: o.radius,
            fraction: 1.0 - r.uncovered,
        });
    }
    Ok(Scenarios {
        interrupted,
        unknown_radius,
    })
}
