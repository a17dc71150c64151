use thiserror::Error;

/// What can go wrong when measuring or solving fairness.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FairError {
    /// The direction has the wrong length, a zero or a non-finite component.
    #[error("direction {direction:?}: {reason}")]
    Direction {
        /// The direction given.
        direction: Vec<f64>,
        /// What is wrong.
        reason: String,
    },
    /// The metric does not depend on a single coordinate.
    #[error(
        "{space}: the metric depends on several coordinates; the one-coordinate reparametrisation (docs/MATH.md section 4) needs a metric that depends on one coordinate (for several: the spectral length-fair solve, docs/MATH.md section 7.2, or time-fair transport, section 7.1)"
    )]
    NotOneCoordinate {
        /// The space.
        space: String,
    },
    /// No constant Q exists for this direction.
    #[error("direction too steep along axis {} for {space}: ratio {ratio:.6} > max feasible {max_ratio:.6} (W(q_min) = {w_qmin:.6} > 1)", axis + 1)]
    Infeasible {
        /// The space.
        space: String,
        /// 0-based reparametrised axis.
        axis: usize,
        /// `|a_k| / |a_others|` as given.
        ratio: f64,
        /// Largest feasible ratio.
        max_ratio: f64,
        /// `W(q_min)`.
        w_qmin: f64,
    },
    /// A region is not a box of the parameter box.
    #[error("region bounds [{lo}, {hi}] on axis p{}: a region is a box of [0,1]^d, so 0 <= lo <= hi <= 1 with finite numbers", axis + 1)]
    Region {
        /// 0-based axis.
        axis: usize,
        /// Lower bound given.
        lo: f64,
        /// Upper bound given.
        hi: f64,
    },
    /// The first level of a volume quadrature does not fit the budget.
    #[error(
        "volume quadrature over {axes} varying axes needs {evals} tensor evaluations for its first level, beyond the budget (stopped by {stop}); raise the budget's work limit or use fewer nodes"
    )]
    ShareBudget {
        /// Number of axes the density varies along.
        axes: usize,
        /// Evaluations the first level needs.
        evals: u64,
        /// What stopped it (`work`, `time`, `cancelled`).
        stop: &'static str,
    },
    /// A volume share did not reach its accuracy.
    #[error(
        "the volume share of region {index} did not reach its accuracy (estimate {value}, error estimate {error:e}, stopped by {stop}); raise the budget or loosen rel_tol"
    )]
    ShareNotConverged {
        /// Index of the region.
        index: usize,
        /// The estimate reached.
        value: f64,
        /// Its error estimate.
        error: f64,
        /// What stopped it.
        stop: &'static str,
    },
    /// The metric is invalid somewhere.
    #[error(transparent)]
    Metric(#[from] ldc_metric::MetricError),
    /// A numerical step failed.
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// Time-fair transport (docs/MATH.md section 7.1).
    #[error(transparent)]
    Transport(#[from] crate::transport::TransportError),
    /// Length-fair for several coordinates (docs/MATH.md section 7.2).
    #[error(transparent)]
    Spectral(#[from] crate::spectral::SpectralError),
    /// A bad argument.
    #[error("{what} = {value}: {valid}")]
    Argument {
        /// Which argument.
        what: &'static str,
        /// Its value.
        value: f64,
        /// What is valid.
        valid: &'static str,
    },
}

impl From<ldc_ode::Error> for FairError {
    fn from(e: ldc_ode::Error) -> Self {
        FairError::Numerical(e.to_string())
    }
}
