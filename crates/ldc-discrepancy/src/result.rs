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
/// `[0, 1]`).
///
/// # The value
///
/// [`Bounds::value`] is the one number to read, by one rule everywhere (the
/// library, `ldc`'s JSON `"value"`, Python's `Bounds.value`):
///
/// * exact (`exact`): the value, `lower == upper`;
/// * otherwise the certified lower bound `lower`, which is always the value
///   of a box the algorithm evaluated (or a limit of boxes): a heuristic's
///   best box, a search's best box when it stopped at its budget or reached
///   its gap. The empty box attains 0, so every algorithm here has attained
///   something: the value is never absent, and never a number no box
///   attains (such as the midpoint of `[lower, upper]`). `upper` is a
///   proven bound, not a value (the trivial 1 where nothing better is
///   proven).
///
/// # Construction
///
/// [`Bounds::new`] keeps what it is given: no clamping, no repair. Debug
/// builds assert that both ends are finite, `lower <= upper`, and
/// `lower == upper` when exact, so a bug giving crossed or NaN bounds
/// fails loudly instead of being repaired. A call site that knows a
/// mathematical bound (a discrepancy is at most 1) applies it itself.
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
    /// `[lower, upper]` as given (type docs: debug builds assert finite
    /// ends, `lower <= upper`, and `lower == upper` when `exact`).
    pub fn new(lower: f64, upper: f64, exact: bool, method: &'static str) -> Self {
        debug_assert!(
            lower.is_finite() && upper.is_finite() && lower <= upper,
            "{method}: bounds [{lower}, {upper}] are not finite and ordered"
        );
        debug_assert!(
            !exact || lower.total_cmp(&upper).is_eq(),
            "{method}: exact, but lower {lower} != upper {upper}"
        );
        Bounds {
            lower,
            upper,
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

    /// The bounds a search reached: stopped by its budget (`stop`), or run
    /// to its end (`None`: not exact all the same, `lower < upper` within
    /// the search's tolerance).
    pub fn reached(lower: f64, upper: f64, stop: Option<Stop>, method: &'static str) -> Self {
        match stop {
            Some(s) => Bounds::stopped(lower, upper, s, method),
            None => Bounds::new(lower, upper, false, method),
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

    /// The value by the rule of the type docs: exact, or the certified
    /// lower bound (attained by a box); never the midpoint.
    pub fn value(&self) -> f64 {
        self.lower
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::float_cmp)] // kept values are exact
    fn bounds_keep_what_they_are_given() {
        // no clamping: a bound above 1 or below 0 stays (the call site that
        // knows the trivial bound applies it)
        let b = Bounds::new(-1e-17, 1.0000000000000142, false, "t");
        assert_eq!((b.lower, b.upper), (-1e-17, 1.0000000000000142));
        let s = Bounds::stopped(0.25, 0.75, Stop::Time, "t");
        assert!(!s.exact && s.upper == 0.75 && s.stopped == Some(Stop::Time));
        // the value of an inexact result is its lower bound, not the midpoint
        assert!((s.gap() - 0.5).abs() < 1e-15 && s.value() == 0.25);
        let e = Bounds::exact(0.3, "t");
        assert!(e.exact && e.lower == 0.3 && e.upper == 0.3 && e.value() == 0.3);
    }

    /// Crossed bounds are caught (debug builds), not repaired.
    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "not finite and ordered")]
    fn crossed_bounds_are_caught() {
        let _ = Bounds::new(0.3, 0.2, false, "t");
    }

    /// NaN bounds are caught (debug builds), not turned into 0 or 1.
    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "not finite and ordered")]
    fn nan_bounds_are_caught() {
        let _ = Bounds::new(f64::NAN, 1.0, false, "t");
    }

    /// An exact result with different ends is caught.
    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "exact, but")]
    fn exact_with_a_gap_is_caught() {
        let _ = Bounds::new(0.2, 0.3, true, "t");
    }
}
