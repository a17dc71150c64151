//! The JSON report of `ldc discrepancy`.

use ldcurves::discrepancy::Bounds;
use serde::Serialize;

/// One result, as printed.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// The measure's command-line name.
    pub measure: &'static str,
    /// Data rows read.
    pub n: usize,
    /// Dimension.
    pub d: usize,
    /// Segments of a polyline (absent for points).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segments: Option<usize>,
    /// The value by the library's one rule ([`Bounds::value`]): exact, or
    /// the certified lower bound (the value of a box found; never the
    /// midpoint of the bounds).
    pub value: f64,
    /// Certified lower bound.
    pub lower: f64,
    /// Certified upper bound (the heuristic's is the trivial 1).
    pub upper: f64,
    /// Whether `lower == upper` is the exact value.
    pub exact: bool,
    /// Whether L2-type values are squared.
    pub squared: bool,
    /// Why the computation stopped before it finished (`"time"`, `"work"`,
    /// `"cancelled"`), if it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped: Option<&'static str>,
    /// The algorithm that ran (star, extreme).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub method: Option<&'static str>,
    /// The coordinate weights of an L2 kernel (absent: the classical definition).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weights: Option<serde_json::Value>,
    /// `--prefix`: the value of the first `k` points for `k = 1..n`, in the form of `value`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prefix: Option<Vec<f64>>,
    /// A point of the cube at distance `lower` from the set (dispersion).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub point: Option<Vec<f64>>,
    /// The attaining box (star on points).
    #[serde(rename = "box", skip_serializing_if = "Option::is_none")]
    pub witness: Option<Witness>,
}

/// A box attaining (or bounding from below) the star discrepancy.
#[derive(Debug, Clone, Serialize)]
pub struct Witness {
    /// Upper corner.
    pub corner: Vec<f64>,
    /// `open` or `closed`.
    pub kind: &'static str,
    /// Points in the box.
    pub count: usize,
    /// Its volume.
    pub volume: f64,
    /// Its local discrepancy.
    pub local: f64,
}

impl Report {
    /// An exact value.
    pub fn exact(measure: &'static str, n: usize, d: usize, value: f64, squared: bool) -> Self {
        Report {
            measure,
            n,
            d,
            segments: None,
            value,
            lower: value,
            upper: value,
            exact: true,
            squared,
            stopped: None,
            method: None,
            weights: None,
            prefix: None,
            point: None,
            witness: None,
        }
    }

    /// The bounds of a star or extreme computation as the library returns
    /// them, with the box attaining `lower` if known.
    pub fn of_bounds(measure: &'static str, (n, d): (usize, usize), b: &Bounds) -> Self {
        Report {
            value: b.value(),
            lower: b.lower,
            upper: b.upper,
            exact: b.exact,
            stopped: b.stopped.map(|s| s.name()),
            method: Some(b.method),
            witness: b.witness.as_ref().map(|w| Witness {
                corner: w.corner.clone(),
                kind: w.kind.name(),
                count: w.count,
                volume: w.volume,
                local: w.local,
            }),
            ..Report::exact(measure, n, d, b.lower, false)
        }
    }
}
