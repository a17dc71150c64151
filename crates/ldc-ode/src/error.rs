//! Typed errors of the crate: each says where and why.

use thiserror::Error;

/// Everything that can go wrong in this crate.
///
/// Values are reported as `f64` whatever the scalar type, so that one error
/// type serves every scalar.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// An option is out of its valid range.
    #[error("invalid option `{name}` = {value}: {valid}")]
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// The offending value (as text, vectors are summarised).
        value: String,
        /// What would be valid.
        valid: &'static str,
    },
    /// An input value (time, interval, initial state) is not usable.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// The step size fell below what floating point can resolve at `t`.
    #[error("step size too small at t = {t}: h = {h:e}")]
    StepSizeTooSmall {
        /// Time of the failure.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },
    /// The step budget ran out.
    #[error("maximum number of steps ({max_steps}) exceeded at t = {t}")]
    MaxStepsExceeded {
        /// The budget.
        max_steps: usize,
        /// Time reached.
        t: f64,
    },
    /// The state or derivative became NaN or infinite.
    #[error("non-finite state at t = {t} (the solution may have a pole nearby)")]
    NonFinite {
        /// Time of the failure.
        t: f64,
    },
    /// Dense output was asked for outside the last step.
    #[error("t = {t} is outside the last step [{t_lo}, {t_hi}]")]
    OutOfRange {
        /// Requested time.
        t: f64,
        /// Start of the valid interval.
        t_lo: f64,
        /// End of the valid interval.
        t_hi: f64,
    },
    /// The function has the same sign at both ends of the bracket.
    #[error("no sign change in the bracket [{a}, {b}]: f(a) = {fa:e}, f(b) = {fb:e}")]
    NoSignChange {
        /// Left end.
        a: f64,
        /// Right end.
        b: f64,
        /// Value at the left end.
        fa: f64,
        /// Value at the right end.
        fb: f64,
    },
    /// A function value was NaN or infinite during root finding or quadrature.
    #[error("non-finite function value at x = {x}")]
    NonFiniteValue {
        /// Where it happened.
        x: f64,
    },
    /// A scalar iteration ran out of iterations.
    #[error(
        "root finder did not converge in {iterations} iterations (last x = {x}, f(x) = {fx:e})"
    )]
    RootNotConverged {
        /// Iterations used.
        iterations: usize,
        /// Last iterate.
        x: f64,
        /// Function value there.
        fx: f64,
    },
    /// Newton's method on a system did not converge.
    #[error("Newton did not converge after {iterations} iterations: residual norm {residual:e}")]
    NewtonNotConverged {
        /// Iterations used.
        iterations: usize,
        /// Euclidean norm of the last residual.
        residual: f64,
    },
    /// The Newton matrix is singular.
    #[error("singular Jacobian at Newton iteration {iteration}")]
    SingularJacobian {
        /// Iteration at which it happened.
        iteration: usize,
    },
    /// Adaptive quadrature did not reach the tolerance within its budget.
    #[error(
        "quadrature did not converge: estimate {estimate}, error estimate {error:e} after {evals} evaluations"
    )]
    QuadNotConverged {
        /// Best estimate of the integral.
        estimate: f64,
        /// Its error estimate.
        error: f64,
        /// Function evaluations used.
        evals: usize,
    },
}

/// Short alias for results of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;
