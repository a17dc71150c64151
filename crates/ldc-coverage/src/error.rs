//! The error types of the crate: one per entry point family.
//!
//! Row and column indices are 0-based: `row` is the index of the row given
//! to [`crate::Path::from_rows`], `column` is 0 for `s`, 1 for the first
//! coordinate and 2 for the second (the order of the curve CSV contract
//! `s, p1, p2`), so the command line can turn them into file, line and
//! column positions.

use ldc_core::{ParError, Stop};

/// What was wrong with the rows of a path.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathError {
    /// Fewer than two rows.
    #[error("a path needs at least two rows (s, point), found {rows}")]
    TooFewRows {
        /// Number of rows given.
        rows: usize,
    },
    /// `s` and the points have different lengths.
    #[error("{s} arc lengths but {points} points (one s per point is needed)")]
    LengthMismatch {
        /// Number of `s` values.
        s: usize,
        /// Number of points.
        points: usize,
    },
    /// A row with a number of coordinates other than 2.
    #[error("row {row}: {found} coordinates, a path in a flat domain needs 2 (x, y)")]
    Dimension {
        /// The row.
        row: usize,
        /// Coordinates found.
        found: usize,
    },
    /// NaN or an infinity.
    #[error(
        "row {row}, column {column}: non-finite value {value} (arc lengths and coordinates must be finite)"
    )]
    NonFinite {
        /// The row.
        row: usize,
        /// 0 = `s`, 1 = x, 2 = y.
        column: usize,
        /// The value.
        value: f64,
    },
    /// `s` smaller than on the previous row.
    #[error(
        "row {row}, column 0: s = {value} is smaller than the previous row's {previous} (s must not decrease; a repeated s marks a jump)"
    )]
    Decreasing {
        /// The row.
        row: usize,
        /// `s` on the previous row.
        previous: f64,
        /// `s` on this row.
        value: f64,
    },
    /// Every segment has zero length.
    #[error(
        "the path has zero length (at least two distinct consecutive points without a jump are needed)"
    )]
    ZeroLength,
    /// A point outside the domain.
    #[error("row {row}, column {column}: point ({x}, {y}) is outside the domain {domain}")]
    Outside {
        /// The row.
        row: usize,
        /// The first coordinate out of range (1 = x, 2 = y), or 1 when the
        /// point is in the bounding box but in an occupied cell.
        column: usize,
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// The domain, described.
        domain: String,
    },
    /// A segment that leaves the domain between two points inside it
    /// (through an occupied cell of a grid domain).
    #[error("rows {row}-{}: the segment from ({}, {}) to ({}, {}) leaves the domain {domain} (it crosses an occupied cell)", row + 1, a[0], a[1], b[0], b[1])]
    SegmentOutside {
        /// The row of the segment's start.
        row: usize,
        /// Start.
        a: [f64; 2],
        /// End.
        b: [f64; 2],
        /// The domain, described.
        domain: String,
    },
    /// A requested length beyond the path's end.
    #[error(
        "length {requested} is beyond the path's end at {available} (ask for at most the path's length)"
    )]
    BeyondEnd {
        /// Requested length.
        requested: f64,
        /// The path's length.
        available: f64,
    },
}

/// What was wrong with a domain description.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DomainError {
    /// Non-finite or empty rectangle.
    #[error("invalid rectangle [{}, {}] x [{}, {}]: corners must be finite with lo < hi on both axes", lo[0], hi[0], lo[1], hi[1])]
    Rect {
        /// Lower corner.
        lo: [f64; 2],
        /// Upper corner.
        hi: [f64; 2],
    },
}

/// What was wrong with the options or the input of [`crate::coverage`].
#[derive(Debug, thiserror::Error)]
pub enum CoverageError {
    /// The path.
    #[error(transparent)]
    Path(#[from] PathError),
    /// An option out of its valid range.
    #[error("invalid {name} = {value}: {valid}")]
    InvalidOption {
        /// Name of the option.
        name: &'static str,
        /// Value given (formatted).
        value: String,
        /// What would be valid.
        valid: String,
    },
    /// A normalised length whose arc length is beyond the path's end.
    #[error(
        "tau = {tau} needs arc length {length} (tau |Omega| / (2 r)), beyond the measured path's length {available}: ask for tau <= {max_tau}"
    )]
    TauBeyondEnd {
        /// The normalised length.
        tau: f64,
        /// Its arc length.
        length: f64,
        /// The measured length.
        available: f64,
        /// The largest valid tau.
        max_tau: f64,
    },
    /// The raster would need too many pixels.
    #[error(
        "the raster would need {pixels} pixels of {pixel:e} (more than {max}); use a larger radius or a coarser pixel (docs/coverage.md, section Accuracy)"
    )]
    TooManyPixels {
        /// Pixels needed.
        pixels: u128,
        /// Pixel side.
        pixel: f64,
        /// The limit.
        max: u64,
    },
    /// The budget ran out during the first raster pass (later refinement
    /// passes that run out keep the previous pass: see
    /// [`crate::Accuracy::met`]).
    #[error("coverage stopped ({}) after {done} of {total} raster tiles; raise the budget", stop.name())]
    Budget {
        /// Why.
        stop: Stop,
        /// Tiles finished.
        done: usize,
        /// Tiles in the pass.
        total: usize,
    },
    /// The ergodic metric failed (options out of range).
    #[error("ergodic metric: {0}")]
    Ergodic(#[from] ldc_discrepancy::DiscrepancyError),
    /// The thread pool could not be built.
    #[error(transparent)]
    Par(#[from] ParError),
}

/// What was wrong with the options of [`crate::baseline`].
#[derive(Debug, thiserror::Error)]
pub enum BaselineError {
    /// An option out of its valid range.
    #[error("invalid {name} = {value}: {valid}")]
    InvalidOption {
        /// Name of the option.
        name: &'static str,
        /// Value given (formatted).
        value: String,
        /// What would be valid.
        valid: String,
    },
    /// The pattern is not defined on this kind of domain (yet).
    #[error(
        "the {pattern} baseline is defined on rectangles only, not on {domain} (on floor plans: boustrophedon; docs/coverage.md, section Baselines)"
    )]
    UnsupportedDomain {
        /// The pattern.
        pattern: &'static str,
        /// The domain, described.
        domain: String,
    },
    /// The budget ran out.
    #[error("the {pattern} baseline stopped ({}) at arc length {reached} of {length}; raise the budget", stop.name())]
    Budget {
        /// The pattern.
        pattern: &'static str,
        /// Why.
        stop: Stop,
        /// Arc length reached.
        reached: f64,
        /// Arc length requested.
        length: f64,
    },
    /// The floor plan's boustrophedon failed (`ldc_floor::boustrophedon`).
    #[error("floor plan boustrophedon: {0}")]
    Plan(#[from] ldc_floor::PlanError),
    /// The generated rows were rejected (a bug: please report it).
    #[error("internal error: the generated path is invalid: {0} (a bug: please report it)")]
    Internal(#[from] PathError),
}
