//! The JSON report of `ldc discrepancy`.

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
    /// The value: exact, or the midpoint of the bounds.
    pub value: f64,
    /// Certified lower bound.
    pub lower: f64,
    /// Certified upper bound (`null` when none is known).
    pub upper: Option<f64>,
    /// Whether `lower == upper` is the exact value.
    pub exact: bool,
    /// Whether L2-type values are squared.
    pub squared: bool,
    /// Why the computation stopped before it finished (`"time"`), if it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped: Option<&'static str>,
    /// The star algorithm that ran (points).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub method: Option<&'static str>,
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
            upper: Some(value),
            exact: true,
            squared,
            stopped: None,
            method: None,
            witness: None,
        }
    }

    /// Bounds (clamped to `[0, 1]`, where every discrepancy of this family
    /// lies), exact or not as the computation says.
    pub fn bounds(
        measure: &'static str,
        (n, d): (usize, usize),
        lower: f64,
        upper: Option<f64>,
        exact: bool,
    ) -> Self {
        let lower = lower.clamp(0.0, 1.0);
        let upper = upper.map(|u| u.clamp(lower, 1.0));
        Report {
            value: upper.map_or(lower, |u| 0.5 * (lower + u)),
            lower,
            upper,
            exact,
            ..Report::exact(measure, n, d, lower, false)
        }
    }
}
