//! One error type for programs that use several concerns: every crate's
//! error converts into [`Error`] (`?` works across them), and the original
//! is its [`std::error::Error::source`] and its message.

use thiserror::Error;

/// Any error of the workspace's crates.
///
/// ```
/// use ldcurves::Error;
/// fn parse(spec: &str) -> Result<ldcurves::metric::Space, Error> {
///     Ok(spec.parse::<ldcurves::metric::Space>()?)
/// }
/// assert!(matches!(parse("torus:a=1,b=2"), Err(Error::Metric(_))));
/// ```
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// A time budget value ([`crate::Budget::seconds`]).
    #[error(transparent)]
    Budget(#[from] ldc_core::BudgetError),
    /// A thread count ([`crate::Par`]).
    #[error(transparent)]
    Par(#[from] ldc_core::ParError),
    /// A boundary rule's name.
    #[error(transparent)]
    Boundary(#[from] ldc_core::BoundaryParseError),
    /// A unit-cube curve.
    #[error(transparent)]
    Cube(#[from] ldc_cube::CubeError),
    /// Samples of a unit-cube curve.
    #[error(transparent)]
    Sample(#[from] ldc_cube::SampleError),
    /// A metric, a space or its specification.
    #[error(transparent)]
    Metric(#[from] ldc_metric::MetricError),
    /// A run-time dimension the dispatch does not cover.
    #[error(transparent)]
    Dim(#[from] ldc_metric::DimError),
    /// A fairness solve (one-coordinate, spectral, transport).
    #[error(transparent)]
    Fair(#[from] ldc_fair::FairError),
    /// A fair curve.
    #[error(transparent)]
    FairCurve(#[from] crate::fair::FairCurveError),
    /// A fairness summary.
    #[error(transparent)]
    Summary(#[from] crate::fair::SummaryError),
    /// A discrepancy.
    #[error(transparent)]
    Discrepancy(#[from] ldc_discrepancy::DiscrepancyError),
    /// A floor plan.
    #[error(transparent)]
    Map(#[from] ldc_floor::MapError),
    /// A floor plan's billiard.
    #[error(transparent)]
    Billiard(#[from] ldc_floor::BilliardError),
    /// A measure on a floor plan.
    #[error(transparent)]
    Measure(#[from] ldc_floor::MeasureError),
    /// A coverage plan on a floor plan.
    #[error(transparent)]
    Plan(#[from] ldc_floor::PlanError),
    /// A coverage path.
    #[error(transparent)]
    Path(#[from] ldc_coverage::PathError),
    /// A coverage domain.
    #[error(transparent)]
    Domain(#[from] ldc_coverage::DomainError),
    /// A coverage measure.
    #[error(transparent)]
    Coverage(#[from] ldc_coverage::CoverageError),
    /// A coverage baseline.
    #[error(transparent)]
    Baseline(#[from] ldc_coverage::BaselineError),
}
