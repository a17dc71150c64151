//! What can go wrong in the length-fair solve for metrics that depend on
//! several coordinates (docs/MATH.md section 7.2).

use thiserror::Error;

/// Errors of [`crate::spectral`]. A failure to find (or to trust) a
/// solution says what was reached; the caller names the alternative
/// (time-fair transport, exact for any metric: `ldcurves`'s
/// `FairCurveError::NoLengthFair`, and the front-ends' own hints).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpectralError {
    /// The metric depends on an axis that does not wrap.
    #[error("the metric depends on axis {} which does not wrap: the spectral length-fair solve needs every axis the metric depends on to be periodic (docs/MATH.md section 7.2)", axis + 1)]
    NotPeriodic {
        /// 0-based axis.
        axis: usize,
    },
    /// Continuation from the averaged metric did not reach the metric.
    #[error(
        "no length-fair deformation found: continuation g_s = (1 - s) gbar + s g stalled at s = {s:.6} on the {grid}^{dims} grid (Newton residual {residual:.3e} of |a|_g at the next step)"
    )]
    Continuation {
        /// Points per axis.
        grid: usize,
        /// Number of grid axes.
        dims: usize,
        /// Continuation parameter reached.
        s: f64,
        /// Residual of the failed step, relative to `|a|_g`.
        residual: f64,
    },
    /// A discrete solution was found but does not hold up under refinement.
    #[error(
        "the {grid}^{dims} solution (q = {q:.12}) does not hold up under refinement: {reason} (q at twice the grid {q_fine:.12}, residual on the finer grid {residual:.3e} of |a|_g, Fourier tail {tail:.3e}, min J {min_j:.3e}); it is not a solution of the continuous problem"
    )]
    Rejected {
        /// Points per axis of the first solve.
        grid: usize,
        /// Number of grid axes.
        dims: usize,
        /// `q` at `grid`.
        q: f64,
        /// `q` at twice the grid (NaN if no solution there).
        q_fine: f64,
        /// Residual on the 4x finer grid, relative to `|a|_g` (NaN if not reached).
        residual: f64,
        /// Largest Fourier coefficient beyond the first grid's band.
        tail: f64,
        /// Smallest `J = 1 + d_k f` on the finer grid.
        min_j: f64,
        /// Which check failed.
        reason: String,
    },
    /// Too many unknowns.
    #[error("{unknowns} unknowns exceed the limit {limit}: use a smaller grid")]
    TooLarge {
        /// Unknowns asked for.
        unknowns: usize,
        /// The limit (`SpectralOptions::max_unknowns`).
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
    /// The budget ran out.
    #[error("budget exhausted ({stop}) while {during}")]
    Budget {
        /// Why (`time`, `work`, `cancelled`).
        stop: &'static str,
        /// What was being computed.
        during: &'static str,
    },
}
