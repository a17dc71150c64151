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
    #[error("{space}: the metric depends on several coordinates; the one-coordinate reparametrisation (MATH.md section 4) does not apply")]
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
    /// The metric is invalid somewhere.
    #[error(transparent)]
    Metric(#[from] ldc_metric::MetricError),
    /// A numerical step failed.
    #[error("numerical failure: {0}")]
    Numerical(String),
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
