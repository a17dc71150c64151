//! The error type shared by every function of the crate.

use ldc_core::ParError;

/// What was wrong with the input or the parameters of a discrepancy
/// computation, and what would be valid.
///
/// Indices are 0-based (`point` is the row, `coord` the column). The command
/// line turns them into file, line and column positions.
#[derive(Debug, thiserror::Error)]
pub enum DiscrepancyError {
    /// No points (or no segments) at all.
    #[error("empty input: at least one point is needed")]
    Empty,
    /// `d = 0`.
    #[error("dimension 0: points need at least one coordinate")]
    ZeroDimension,
    /// A flat row-major buffer whose length is not a multiple of `d`.
    #[error("a buffer of {len} values cannot hold points of dimension {d} (length must be a multiple of d)")]
    RaggedBuffer {
        /// Buffer length.
        len: usize,
        /// Requested dimension.
        d: usize,
    },
    /// A point whose dimension differs from the first point's.
    #[error("point {point} has {found} coordinates, expected {expected} (as the first point)")]
    DimensionMismatch {
        /// Index of the offending point.
        point: usize,
        /// Dimension of the first point.
        expected: usize,
        /// Dimension found.
        found: usize,
    },
    /// NaN or an infinity.
    #[error("point {point}, coordinate {coord}: non-finite value {value} (coordinates must be finite numbers in [0, 1])")]
    NonFinite {
        /// Index of the offending point.
        point: usize,
        /// Index of the coordinate.
        coord: usize,
        /// The value.
        value: f64,
    },
    /// A coordinate outside `[0, 1]`.
    #[error("point {point}, coordinate {coord}: value {value} is outside the unit cube [0, 1]")]
    OutsideCube {
        /// Index of the offending point.
        point: usize,
        /// Index of the coordinate.
        coord: usize,
        /// The value.
        value: f64,
    },
    /// A polyline whose total length is zero.
    #[error(
        "the polyline has zero total length (at least one segment of positive length is needed)"
    )]
    ZeroLength,
    /// A parameter out of its valid range.
    #[error("invalid {name} = {value}: {valid}")]
    InvalidParameter {
        /// Name of the parameter.
        name: &'static str,
        /// Value given (formatted).
        value: String,
        /// What would be valid.
        valid: &'static str,
    },
    /// The method does not exist for this dimension.
    #[error("{what} is not available in dimension {d}: {valid}")]
    UnsupportedDimension {
        /// The method.
        what: &'static str,
        /// The dimension requested.
        d: usize,
        /// What would be valid.
        valid: &'static str,
    },
    /// A work budget ran out before the requested accuracy was reached.
    #[error("budget of {budget} evaluations exhausted with bounds [{lower}, {upper}] (gap {gap_reached:e} > requested {gap:e}); raise the budget or the gap")]
    BudgetExhausted {
        /// The budget.
        budget: usize,
        /// Certified lower bound reached.
        lower: f64,
        /// Certified upper bound reached.
        upper: f64,
        /// `upper - lower`.
        gap_reached: f64,
        /// The requested gap.
        gap: f64,
    },
    /// A wall-clock budget ran out before an exact value was found.
    #[error("{what} stopped at the time budget of {seconds} s; the best value so far, {lower}, is a lower bound (raise the budget, or ask for certified bounds)")]
    TimeBudgetExceeded {
        /// The computation.
        what: &'static str,
        /// The budget in seconds.
        seconds: f64,
        /// The best value found before stopping (a lower bound).
        lower: f64,
    },
    /// A wall-clock budget ran out before the requested accuracy of
    /// certified bounds was reached (the curve branch and bound,
    /// [`crate::CurveOptions::time_budget`]).
    #[error("time budget of {seconds} s exhausted with bounds [{lower}, {upper}] (gap {gap_reached:e} > requested {gap:e}); raise the budget or the gap")]
    TimeBudgetBounds {
        /// The budget in seconds.
        seconds: f64,
        /// Certified lower bound reached.
        lower: f64,
        /// Certified upper bound reached.
        upper: f64,
        /// `upper - lower`.
        gap_reached: f64,
        /// The requested gap (0 for exact computations).
        gap: f64,
    },
    /// The thread pool could not be built.
    #[error(transparent)]
    Par(#[from] ParError),
    /// A broken invariant (a bug): please report it.
    #[error("internal error: {0} (a bug: please report it)")]
    Internal(&'static str),
}
