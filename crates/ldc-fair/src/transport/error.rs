//! What can go wrong building or using a time-fair transport, or reading a
//! density grid (docs/MATH.md section 7.1).

use thiserror::Error;

/// Largest number of axes a transport's density may depend on: the level
/// tables have `N^j` entries at level `j` (docs/MATH.md section 7.1).
pub const MAX_TRANSPORT_AXES: usize = 4;

/// Largest polynomial degree per cell of the transport tables.
pub const MAX_DEGREE: usize = 8;

/// Errors of [`crate::transport`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TransportError {
    /// The density depends on too many axes for tensor tables.
    #[error("time-fair transport supports densities that depend on at most {max} axes; this one depends on {} (axes {}); tensor tables with N^j entries at level j are out of reach beyond that (docs/MATH.md section 7.1)", depends.len(), axes_list(depends))]
    TooManyAxes {
        /// 0-based axes the density depends on.
        depends: Vec<usize>,
        /// The limit, [`MAX_TRANSPORT_AXES`].
        max: usize,
    },
    /// The density is negative or not finite at a point.
    #[error(
        "density is {value} at u = {point:?}: a density must be finite and >= 0 everywhere in [0,1]^d"
    )]
    BadDensity {
        /// The point.
        point: Vec<f64>,
        /// The value there.
        value: f64,
    },
    /// The density integrates to zero.
    #[error("the density is zero on every table node: a density needs positive mass")]
    ZeroMass,
    /// The interpolated density is not positive at a point where the
    /// density is (the polynomial dipped below zero).
    #[error(
        "the degree-{degree} table of the density is {value:e} <= 0 at u = {point:?} where the density is {exact:e}: use degree 1 (piecewise linear, never negative) or a finer grid"
    )]
    NotPositive {
        /// Polynomial degree per cell.
        degree: usize,
        /// The point.
        point: Vec<f64>,
        /// The interpolated value.
        value: f64,
        /// The density there.
        exact: f64,
    },
    /// The tables did not reach the requested accuracy within the grid limit.
    #[error(
        "the density tables reach accuracy {reached:.3e} (max |rho_table - rho| / mean rho at {checks} check points) with {cells} cells of degree {degree} per axis, not the requested {tol:.1e}: raise max_grid or the degree, or loosen tol"
    )]
    Accuracy {
        /// Accuracy reached on the finest grid tried.
        reached: f64,
        /// Requested accuracy.
        tol: f64,
        /// Cells per axis of the finest grid tried.
        cells: usize,
        /// Polynomial degree per cell.
        degree: usize,
        /// Number of check points.
        checks: usize,
    },
    /// The tables would be too large.
    #[error(
        "transport tables would hold {entries} numbers (limit {limit}): use fewer cells per axis or a lower degree"
    )]
    TooLarge {
        /// Numbers the tables would hold.
        entries: usize,
        /// The limit (`TransportOptions::max_entries`).
        limit: usize,
    },
    /// An option is out of range.
    #[error("{what} = {value}: {valid}")]
    Option {
        /// Which option.
        what: &'static str,
        /// Its value.
        value: String,
        /// What is valid.
        valid: String,
    },
    /// A point given to the map is outside the box.
    #[error(
        "point {point:?} is outside [0,1]^d (axis {axis}): transport maps act on the unit box"
    )]
    Point {
        /// The point.
        point: Vec<f64>,
        /// 0-based axis.
        axis: usize,
    },
    /// The budget ran out.
    #[error("budget exhausted ({stop}) while {during}")]
    Budget {
        /// Why (`time`, `work`, `cancelled`).
        stop: &'static str,
        /// What was being computed.
        during: &'static str,
    },
    /// A density grid or its cell-centre rows are invalid.
    #[error(transparent)]
    Grid(#[from] GridError),
    /// A unit-cube curve could not be sampled.
    #[error(transparent)]
    Curve(#[from] ldc_cube::CubeError),
    /// A thread pool could not be built.
    #[error("{0}")]
    Threads(String),
    /// The dimension of a grid does not match the transport's.
    #[error("density grid has {got} axes, the transport {expected}")]
    Dimension {
        /// Axes of the grid.
        got: usize,
        /// Axes expected.
        expected: usize,
    },
}

/// Errors of [`crate::transport::DensityGrid`] (validation and reading
/// cell-centre rows).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GridError {
    /// No axes or a zero cell count.
    #[error("grid shape {shape:?}: at least one axis and at least one cell per axis are needed")]
    Shape {
        /// The shape given.
        shape: Vec<usize>,
    },
    /// The number of values does not match the shape.
    #[error("grid shape {shape:?} has {expected} cells but {got} values were given")]
    Count {
        /// The shape.
        shape: Vec<usize>,
        /// Cells of the shape.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A cell value is negative.
    #[error("cell {cell:?} has density {value}: densities must be >= 0")]
    Negative {
        /// 0-based cell index per axis.
        cell: Vec<usize>,
        /// The value.
        value: f64,
    },
    /// A cell value is not finite.
    #[error("cell {cell:?} has density {value}: densities must be finite")]
    NonFinite {
        /// 0-based cell index per axis.
        cell: Vec<usize>,
        /// The value.
        value: f64,
    },
    /// Every value is zero.
    #[error("every cell of the grid has density 0: at least one must be positive")]
    AllZero,
    /// A row has the wrong number of coordinates.
    #[error(
        "row {row} has {got} coordinates, expected {expected} (the header p1..pd,density fixes d)"
    )]
    RowLength {
        /// 0-based row.
        row: usize,
        /// Coordinates in the row.
        got: usize,
        /// Coordinates expected.
        expected: usize,
    },
    /// A centre coordinate is not finite or outside `(0, 1)`.
    #[error("row {row}, p{}: centre coordinate {value} must be a finite number in (0, 1)", axis + 1)]
    Centre {
        /// 0-based row.
        row: usize,
        /// 0-based axis.
        axis: usize,
        /// The value.
        value: f64,
    },
    /// The centres along an axis are not those of a regular grid.
    #[error("axis p{}: the {n} distinct centres are not those of a regular grid of {n} cells: centre {value} should be {expected} ((k + 1/2)/{n}, to {tol:e})", axis + 1)]
    NotRegular {
        /// 0-based axis.
        axis: usize,
        /// Distinct centres found along the axis.
        n: usize,
        /// The offending centre.
        value: f64,
        /// The centre expected there.
        expected: f64,
        /// Tolerance of the match.
        tol: f64,
    },
    /// A cell of the inferred grid has no row.
    #[error("cell {cell:?} (centre {centre:?}) of the inferred {shape:?} grid has no row")]
    Missing {
        /// 0-based cell index per axis.
        cell: Vec<usize>,
        /// Its centre.
        centre: Vec<f64>,
        /// The inferred shape.
        shape: Vec<usize>,
    },
    /// Two rows give the same cell.
    #[error("rows {first} and {second} both give cell {cell:?} (centre {centre:?})")]
    Duplicate {
        /// 0-based cell index per axis.
        cell: Vec<usize>,
        /// Its centre.
        centre: Vec<f64>,
        /// First row (0-based).
        first: usize,
        /// Second row (0-based).
        second: usize,
    },
    /// No rows at all.
    #[error("no rows: a density grid needs at least one cell")]
    Empty,
}

fn axes_list(a: &[usize]) -> String {
    a.iter()
        .map(|i| (i + 1).to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
