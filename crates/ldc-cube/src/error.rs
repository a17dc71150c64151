use thiserror::Error;

/// What can go wrong when building or querying a unit-cube curve.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CubeError {
    /// The dimension is not supported.
    #[error("dimension {d} is not supported: use 1 <= d <= {max}")]
    Dimension {
        /// Requested dimension.
        d: usize,
        /// Largest supported dimension.
        max: usize,
    },
    /// The number of given values does not match the dimension.
    #[error("{what} has {got} components but the curve has dimension {d}")]
    Length {
        /// Which argument.
        what: &'static str,
        /// Number of components given.
        got: usize,
        /// The dimension.
        d: usize,
    },
    /// A direction component is zero (the flow would never cover that axis).
    #[error(
        "direction component {axis} is zero: every component must be non-zero so the flow moves along every axis"
    )]
    ZeroComponent {
        /// 0-based axis.
        axis: usize,
    },
    /// A value is NaN or infinite.
    #[error("{what} component {axis} is {value}: it must be a finite number")]
    NonFinite {
        /// Which argument.
        what: &'static str,
        /// 0-based axis.
        axis: usize,
        /// The value.
        value: f64,
    },
    /// The start point is outside the unit cube.
    #[error("start point component {axis} is {value}: it must lie in [0, 1]")]
    StartOutside {
        /// 0-based axis.
        axis: usize,
        /// The value.
        value: f64,
    },
    /// Class B needs an axis 2.
    #[error("class B reflects on axis 2, so it needs dimension >= 2 (got {d})")]
    ClassB {
        /// The dimension.
        d: usize,
    },
    /// A scalar argument is out of range.
    #[error("{what} is {value}: {valid}")]
    Argument {
        /// Which argument.
        what: &'static str,
        /// The value.
        value: f64,
        /// What would be valid.
        valid: &'static str,
    },
    /// A rational direction has a zero or unrepresentable component.
    #[error(
        "rational direction component {axis} is {value}: components must be non-zero integers with |n| < 2^53"
    )]
    Rational {
        /// 0-based axis.
        axis: usize,
        /// The value.
        value: i64,
    },
}
