use thiserror::Error;

/// What can go wrong with a metric, a space or its specification.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MetricError {
    /// A normalised coordinate is outside `[0, 1]`.
    #[error("parameter p{} = {value} is out of range: normalised coordinates lie in [0, 1]", axis + 1)]
    OutOfRange {
        /// 0-based axis.
        axis: usize,
        /// The value.
        value: f64,
    },
    /// A coordinate is NaN or infinite.
    #[error("parameter p{} = {value}: coordinates must be finite numbers in [0, 1]", axis + 1)]
    NonFinitePoint {
        /// 0-based axis.
        axis: usize,
        /// The value.
        value: f64,
    },
    /// The tensor has a non-finite entry.
    #[error("metric tensor at {point:?} has a non-finite entry")]
    NonFiniteTensor {
        /// The point.
        point: Vec<f64>,
    },
    /// The tensor is not symmetric.
    #[error("metric tensor at {point:?} is not symmetric: g[{i}][{j}] != g[{j}][{i}]")]
    NotSymmetric {
        /// The point.
        point: Vec<f64>,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
    },
    /// The tensor is not positive definite.
    #[error(
        "metric tensor at {point:?} is not positive definite (Cholesky failed): the space is degenerate there"
    )]
    NotPositiveDefinite {
        /// The point.
        point: Vec<f64>,
    },
    /// A space parameter is invalid.
    #[error("{space}: parameter {name} = {value} is invalid: {valid}")]
    Parameter {
        /// Space name.
        space: &'static str,
        /// Parameter name.
        name: &'static str,
        /// The value.
        value: f64,
        /// What would be valid.
        valid: String,
    },
    /// Unknown space name.
    #[error("unknown space `{name}`: known spaces are {known}")]
    UnknownSpace {
        /// What was given.
        name: String,
        /// Valid names.
        known: String,
    },
    /// Unknown parameter of a space.
    #[error("space {space} has no parameter `{name}`: valid parameters are {valid}")]
    UnknownParameter {
        /// Space name.
        space: &'static str,
        /// What was given.
        name: String,
        /// Valid names.
        valid: String,
    },
    /// Malformed specification.
    #[error(
        "bad space specification `{spec}`: {reason} (expected NAME[:KEY=VALUE,...], see `ldc spaces`)"
    )]
    Spec {
        /// The specification.
        spec: String,
        /// What is wrong.
        reason: String,
    },
    /// The metric varies along an axis its declared dependence excludes.
    #[error("{space}: the metric is declared to depend on {declared}, but it changes along axis p{} (relative change {change:.2e} > 1e-9 between {from:?} and {to:?}); declare the coordinates it depends on (Dependence::Several if more than one)", axis + 1)]
    Dependence {
        /// The space.
        space: String,
        /// The declared dependence.
        declared: String,
        /// 0-based axis along which the tensor changes.
        axis: usize,
        /// The base point.
        from: Vec<f64>,
        /// The moved point.
        to: Vec<f64>,
        /// Largest entry change relative to the largest entry at `from`.
        change: f64,
    },
    /// A declared dependence axis does not exist.
    #[error("{space}: the metric is declared to depend on axis p{} only, but the space has dimension {dim}", axis + 1)]
    DependenceAxis {
        /// The space.
        space: String,
        /// The declared 0-based axis.
        axis: usize,
        /// The dimension.
        dim: usize,
    },
    /// A radius function of the star-convex annulus is invalid.
    #[error("star-annulus: {which}: {reason}")]
    Radius {
        /// The radius or the condition (`inner radius R1`, `R2(th) - R1(th) > 0`, ...).
        which: &'static str,
        /// What is wrong and what is valid.
        reason: String,
    },
    /// A URDF file that does not give an arm (`urdf:FILE`).
    #[error(transparent)]
    Robot(#[from] ldc_robot::RobotError),
    /// Bad direction or arc length for rolling.
    #[error("{reason}")]
    Direction {
        /// What is wrong.
        reason: String,
    },
}
