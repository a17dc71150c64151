//! The one result type of every bounded discrepancy computation: the star
//! discrepancy of point sets (exact, certified bounds, heuristic) and the
//! star and extreme discrepancy of polylines (exact in 2D, certified
//! bounds in any `d`).
//!
//! Every one of them returns [`Bounds`]: a certified `[lower, upper]`,
//! whether it is the exact value, the box attaining `lower` where the
//! algorithm knows one, and why it stopped early if it did. The rule for a
//! [`ldc_core::Budget`] that runs out is the same everywhere: the bounds
//! reached are returned with `exact = false` and [`Bounds::stopped`] set;
//! it is never an error.

use ldc_core::Stop;

/// Whether a box is the open `[0, r)` or the closed `[0, r]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoxKind {
    /// `[0, r)`: its local discrepancy is `vol - #/n` (too few points).
    Open,
    /// `[0, r]`: its local discrepancy is `#/n - vol` (too many points).
    Closed,
}

impl BoxKind {
    /// `"open"` or `"closed"`.
    pub fn name(self) -> &'static str {
        match self {
            BoxKind::Open => "open",
            BoxKind::Closed => "closed",
        }
    }
}

/// An anchored box `[0, r)` or `[0, r]` and its local discrepancy: the
/// witness of a lower bound.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxWitness {
    /// Upper corner `r`.
    pub corner: Vec<f64>,
    /// Open or closed.
    pub kind: BoxKind,
    /// Points in the box (of that kind).
    pub count: usize,
    /// `r_1 r_2 ... r_d`, multiplied left to right.
    pub volume: f64,
    /// `vol - count/n` (open) or `count/n - vol` (closed).
    pub local: f64,
}

/// Certified bounds on a discrepancy (every discrepancy here lies in
/// `[0, 1]`: `0 <= lower <= upper <= 1`, rounding at the ends clamped).
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    /// Certified lower bound (attained by a box, or a limit of boxes).
    pub lower: f64,
    /// Certified upper bound.
    pub upper: f64,
    /// Whether `lower == upper` is the exact value.
    pub exact: bool,
    /// A box attaining `lower`, where the algorithm reports one (the star
    /// discrepancy of point sets).
    pub witness: Option<BoxWitness>,
    /// Why the computation stopped before it finished (`None`: it
    /// finished: exact, or certified to the requested gap).
    pub stopped: Option<Stop>,
    /// Units of work done (cells, strips or scans evaluated; 0 where the
    /// algorithm does not count).
    pub work: u64,
    /// The algorithm that ran (e.g. `"exact"`, `"bounds"`, `"heuristic"`).
    pub method: &'static str,
}

impl Bounds {
    /// `[lower, upper]` clamped to `[0, 1]` (and `upper >= lower`).
    pub fn new(lower: f64, upper: f64, exact: bool, method: &'static str) -> Self {
        let lower = if lower.is_nan() {
            0.0
        } else {
            lower.clamp(0.0, 1.0)
        };
        let upper = if upper.is_nan() {
            1.0
        } else {
            upper.clamp(lower, 1.0)
        };
        Bounds {
            lower,
            upper: if exact { lower } else { upper },
            exact,
            witness: None,
            stopped: None,
            work: 0,
            method,
        }
    }

    /// The exact value `v`.
    pub fn exact(v: f64, method: &'static str) -> Self {
        Bounds::new(v, v, true, method)
    }

    /// The bounds reached when the budget ran out (never exact).
    pub fn stopped(lower: f64, upper: f64, stop: Stop, method: &'static str) -> Self {
        Bounds {
            stopped: Some(stop),
            ..Bounds::new(lower, upper, false, method)
        }
    }

    /// The same bounds with a witness box.
    pub fn with_witness(self, w: BoxWitness) -> Self {
        Bounds {
            witness: Some(w),
            ..self
        }
    }

    /// The same bounds with a count of work.
    pub fn with_work(self, work: u64) -> Self {
        Bounds { work, ..self }
    }

    /// `upper - lower`.
    pub fn gap(&self) -> f64 {
        self.upper - self.lower
    }

    /// The midpoint of `[lower, upper]` (the value when exact).
    pub fn value(&self) -> f64 {
        0.5 * (self.lower + self.upper)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::float_cmp)] // clamped values are exact
    fn bounds_are_clamped_to_the_unit_interval() {
        // rounding above 1 (the star bounds round volumes up) and below 0
        let b = Bounds::new(-1e-17, 1.0000000000000142, false, "t");
        assert_eq!((b.lower, b.upper), (0.0, 1.0));
        let b = Bounds::new(0.3, 0.2, false, "t");
        assert_eq!((b.lower, b.upper), (0.3, 0.3));
        let b = Bounds::new(f64::NAN, f64::NAN, false, "t");
        assert_eq!((b.lower, b.upper), (0.0, 1.0));
        let b = Bounds::exact(1.0 + 1e-15, "t");
        assert!(b.exact && b.lower == 1.0 && b.upper == 1.0);
        let s = Bounds::stopped(0.25, 2.0, Stop::Time, "t");
        assert!(!s.exact && s.upper == 1.0 && s.stopped == Some(Stop::Time));
        assert!((s.gap() - 0.75).abs() < 1e-15 && (s.value() - 0.625).abs() < 1e-15);
    }
}
