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
    #[error(
        "a buffer of {len} values cannot hold points of dimension {d} (length must be a multiple of d)"
    )]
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
    #[error(
        "point {point}, coordinate {coord}: non-finite value {value} (coordinates must be finite numbers in [0, 1])"
    )]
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
    /// The arc lengths of a curve's rows break the curve-CSV contract
    /// ([`ldc_core::curve_jumps`]), or there is not one per row.
    #[error("{0}")]
    ArcLength(#[from] ldc_core::ArcLengthError),
    /// A curve's `s` column and its points have different numbers of rows.
    #[error("s has {s} values and the points {rows} rows: one arc length per row is needed")]
    RowsMismatch {
        /// Values of `s`.
        s: usize,
        /// Rows of points.
        rows: usize,
    },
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
    /// Coordinate weights of an L2 kernel that are not valid.
    #[error("invalid {name}: {detail}")]
    InvalidWeights {
        /// Which weights (`weights`, `order weights`).
        name: &'static str,
        /// What was wrong, and what would be valid.
        detail: String,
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
    /// The thread pool could not be built.
    #[error(transparent)]
    Par(#[from] ParError),
    /// A broken invariant (a bug): please report it.
    #[error("internal error: {0} (a bug: please report it)")]
    Internal(&'static str),
}
