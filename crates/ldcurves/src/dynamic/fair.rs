//! Fair curves and fairness summaries of a space whose type is known only
//! at run time: a built-in [`Space`] (a command line's `--space`, a Python
//! spec) or a metric whose dimension is a run-time number (a Python
//! `ldcurves.Metric`).
//!
//! The metric is erased first ([`AnyMetric<D>`], a shared `dyn Metric<D>`
//! with its embedding), so the fair-curve machinery is built once per
//! dimension `D`, whatever the space: the front-ends call
//! [`AnyFairCurve`] and [`any_fairness_summary`] instead of writing a
//! [`SpaceVisitor`] each. A tensor evaluation costs one indirect call more
//! than through the space's own type (nanoseconds beside the tensor).
//!
//! ```
//! use ldcurves::dynamic::{AnyFairCurve, AnyFairOptions};
//! use ldcurves::metric::Space;
//! let space: Space = "torus:a=2,b=1".parse().unwrap();
//! let curve = AnyFairCurve::of_space(&space, &AnyFairOptions::default()).unwrap();
//! assert_eq!((curve.dim(), curve.embed_dim()), (2, 3));
//! let rows: Vec<_> = curve.samples_at(Box::new((0..5).map(|k| k as f64 * 0.5))).collect();
//! let last = rows[4].as_ref().unwrap();
//! assert!((last.s - 2.0).abs() < 1e-9 && last.x.len() == 3);
//! ```

use crate::fair::{
    fairness_summary, DensityGrid, FairCurve, FairCurveError, Fairness, FairnessSummary, Solver,
    SpectralOptions, SummaryError, SummaryOptions,
};
use ldc_core::{Boundary, Budget};
use ldc_cube::{CubeError, Direction};
use ldc_metric::{
    ClosedTransport, Dependence, DimError, Embedding, Metric, MetricError, Space, SpaceVisitor,
};
use nalgebra::{SMatrix, SVector};
use std::sync::Arc;
use thiserror::Error;

/// A metric of dimension `D` and its embedding (of run-time dimension),
/// with the type erased.
trait Erased<const D: usize>: Metric<D> + Send + Sync {
    /// Dimension of the embedding (0: none).
    fn embed_dim(&self) -> usize;
    /// Append the embedding of `u` (`embed_dim()` numbers).
    fn embed_into(&self, u: &SVector<f64, D>, out: &mut Vec<f64>);
}

/// A metric without an embedding.
struct Bare<M>(M);
/// A metric with its embedding into `R^E`.
struct Embedded<M, const E: usize>(M);

/// Forward every method of [`Metric`] (the defaults too: a space may
/// override them with closed forms) to the field.
macro_rules! forward_metric {
    () => {
        fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
            self.0.tensor(u)
        }
        fn boundaries(&self) -> [Boundary; D] {
            self.0.boundaries()
        }
        fn dependence(&self) -> Dependence {
            self.0.dependence()
        }
        fn describe(&self) -> String {
            self.0.describe()
        }
        fn default_direction(&self) -> SVector<f64, D> {
            self.0.default_direction()
        }
        fn volume_density(&self, u: &SVector<f64, D>) -> f64 {
            self.0.volume_density(u)
        }
        fn speed(&self, u: &SVector<f64, D>, a: &SVector<f64, D>) -> f64 {
            self.0.speed(u, a)
        }
        fn closed_transport(&self) -> Option<Arc<dyn ClosedTransport<D>>> {
            self.0.closed_transport()
        }
        fn checked_tensor(&self, u: &SVector<f64, D>) -> Result<SMatrix<f64, D, D>, MetricError> {
            self.0.checked_tensor(u)
        }
    };
}

impl<M: Metric<D>, const D: usize> Metric<D> for Bare<M> {
    forward_metric!();
}
impl<M: Metric<D>, const D: usize, const E: usize> Metric<D> for Embedded<M, E> {
    forward_metric!();
}
impl<M: Metric<D> + Send + Sync, const D: usize> Erased<D> for Bare<M> {
    fn embed_dim(&self) -> usize {
        0
    }
    fn embed_into(&self, _: &SVector<f64, D>, _: &mut Vec<f64>) {}
}
impl<M: Metric<D> + Embedding<D, E> + Send + Sync, const D: usize, const E: usize> Erased<D>
    for Embedded<M, E>
{
    fn embed_dim(&self) -> usize {
        E
    }
    fn embed_into(&self, u: &SVector<f64, D>, out: &mut Vec<f64>) {
        out.extend_from_slice(self.0.embed(u).as_slice());
    }
}

/// A metric on `[0,1]^D` of any type, shared (cloning is a reference
/// count), with its embedding if it has one. It is a [`Metric<D>`] itself,
/// so [`FairCurve`] and [`fairness_summary`] take it as they take the
/// space's own type.
#[derive(Clone)]
pub struct AnyMetric<const D: usize>(Arc<dyn Erased<D>>);

impl<const D: usize> std::fmt::Debug for AnyMetric<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "AnyMetric<{D}>({})", self.0.describe())
    }
}

impl<const D: usize> AnyMetric<D> {
    /// A metric without an embedding ([`AnyMetric::embed_dim`] is 0).
    pub fn new<M: Metric<D> + Send + Sync + 'static>(metric: M) -> Self {
        AnyMetric(Arc::new(Bare(metric)))
    }

    /// A metric with its embedding into `R^E`.
    pub fn embedded<M, const E: usize>(metric: M) -> Self
    where
        M: Metric<D> + Embedding<D, E> + Send + Sync + 'static,
    {
        AnyMetric(Arc::new(Embedded::<M, E>(metric)))
    }

    /// Dimension of the embedding (0: none).
    pub fn embed_dim(&self) -> usize {
        self.0.embed_dim()
    }

    /// Append the embedding of `u` to `out` ([`AnyMetric::embed_dim`]
    /// numbers).
    pub fn embed_into(&self, u: &SVector<f64, D>, out: &mut Vec<f64>) {
        self.0.embed_into(u, out);
    }
}

impl<const D: usize> Metric<D> for AnyMetric<D> {
    forward_metric!();
}

/// Why a run-time fair curve or summary could not be made.
#[derive(Debug, Error)]
pub enum AnyFairError {
    /// The cube surface has no metric of its own: its curve is drawn by
    /// rolling ([`crate::fair::RolledCurve`]).
    #[error(
        "the cube surface is flat on every face and drawn by rolling (RolledCurve): it has no fair-curve solve"
    )]
    Rolled,
    /// The space's dimension is outside the dispatch.
    #[error(transparent)]
    Dim(#[from] DimError),
    /// A direction or start of the wrong length.
    #[error("the {what} has {got} components: the space has dimension {d}")]
    Length {
        /// `"direction"` or `"start"`.
        what: &'static str,
        /// Components given.
        got: usize,
        /// The space's dimension.
        d: usize,
    },
    /// The direction is not a valid cube direction (a zero or non-finite
    /// component).
    #[error(transparent)]
    Direction(CubeError),
    /// The fair curve could not be built or sampled.
    #[error(transparent)]
    Curve(Box<FairCurveError>),
    /// The summary could not be made.
    #[error(transparent)]
    Summary(Box<SummaryError>),
}

impl From<FairCurveError> for AnyFairError {
    fn from(e: FairCurveError) -> Self {
        AnyFairError::Curve(Box::new(e))
    }
}

impl From<SummaryError> for AnyFairError {
    fn from(e: SummaryError) -> Self {
        AnyFairError::Summary(Box::new(e))
    }
}

/// How [`AnyFairCurve`] draws the curve (the [`FairCurve::builder`]
/// settings, with vectors of run-time length).
#[derive(Debug, Clone, Default)]
pub struct AnyFairOptions {
    /// The cube direction (`None`: the space's default direction).
    pub direction: Option<Vec<f64>>,
    /// The start in normalised parameters (`None`: the origin).
    pub start: Option<Vec<f64>>,
    /// The naive curve (no reparametrisation).
    pub naive: bool,
    /// Length- or time-fair.
    pub fairness: Fairness,
    /// The length-fair solver.
    pub solver: Solver,
    /// Points per axis of the first spectral grid (`None`: the library's).
    pub spectral_grid: Option<usize>,
    /// A target density for the time-fair curve (docs/MATH.md section 7.1).
    pub density: Option<DensityGrid>,
    /// The boundary rule of each axis of `cube:d=D` (`None`: every axis
    /// wraps); other spaces fix their own.
    pub cube_rules: Option<Vec<Boundary>>,
    /// Time, work and cancellation of the solve.
    pub budget: Budget,
}

/// One row of [`AnyFairCurve::samples_at`]: time, Riemannian arc length,
/// parameters (`dim()` numbers) and embedding (`embed_dim()` numbers).
#[derive(Debug, Clone, PartialEq)]
pub struct AnySample {
    /// Cube arc length.
    pub t: f64,
    /// Riemannian arc length from the start.
    pub s: f64,
    /// Normalised parameters.
    pub p: Vec<f64>,
    /// The embedding (empty for a metric without one).
    pub x: Vec<f64>,
}

/// The operations of a fair curve on vectors (one implementation per `D`).
trait DynFair: Send + Sync {
    fn dim(&self) -> usize;
    fn embed_dim(&self) -> usize;
    fn direction(&self) -> Vec<f64>;
    fn boundaries(&self) -> Vec<Boundary>;
    fn fairness(&self) -> Fairness;
    fn solver_name(&self) -> &'static str;
    fn axis_q(&self) -> Option<(usize, f64)>;
    fn params(&self, r: f64) -> Result<Vec<f64>, FairCurveError>;
    fn samples_at<'a>(
        &'a self,
        rs: Box<dyn Iterator<Item = f64>>,
    ) -> Box<dyn Iterator<Item = Result<AnySample, FairCurveError>> + 'a>;
}

impl<const D: usize> DynFair for FairCurve<AnyMetric<D>, D> {
    fn dim(&self) -> usize {
        D
    }
    fn embed_dim(&self) -> usize {
        self.space().embed_dim()
    }
    fn direction(&self) -> Vec<f64> {
        self.cube_curve().direction().vector().as_slice().to_vec()
    }
    fn boundaries(&self) -> Vec<Boundary> {
        self.space().boundaries().to_vec()
    }
    fn fairness(&self) -> Fairness {
        FairCurve::fairness(self)
    }
    fn solver_name(&self) -> &'static str {
        FairCurve::solver_name(self)
    }
    fn axis_q(&self) -> Option<(usize, f64)> {
        match (self.reparam(), self.spectral()) {
            (Some(r), _) => Some((r.axis(), r.q())),
            (None, Some(s)) => Some((s.axis(), s.q_section4())),
            _ => None,
        }
    }
    fn params(&self, r: f64) -> Result<Vec<f64>, FairCurveError> {
        Ok(FairCurve::params(self, r)?.as_slice().to_vec())
    }
    fn samples_at<'a>(
        &'a self,
        rs: Box<dyn Iterator<Item = f64>>,
    ) -> Box<dyn Iterator<Item = Result<AnySample, FairCurveError>> + 'a> {
        let space = self.space();
        Box::new(FairCurve::samples_at(self, rs).map(move |r| {
            r.map(|sample| {
                let mut x = Vec::with_capacity(space.embed_dim());
                space.embed_into(&sample.p, &mut x);
                AnySample {
                    t: sample.t,
                    s: sample.s,
                    p: sample.p.as_slice().to_vec(),
                    x,
                }
            })
        }))
    }
}

/// A fair (or naive) curve of a space of run-time type and dimension: a
/// [`FairCurve<AnyMetric<D>, D>`] behind one indirection.
pub struct AnyFairCurve(Box<dyn DynFair>);

impl std::fmt::Debug for AnyFairCurve {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AnyFairCurve")
            .field("dim", &self.dim())
            .field("solver", &self.solver_name())
            .finish()
    }
}

/// `v` as a vector of dimension `D` (`what` names it in the error).
fn vector<const D: usize>(what: &'static str, v: &[f64]) -> Result<SVector<f64, D>, AnyFairError> {
    if v.len() != D {
        return Err(AnyFairError::Length {
            what,
            got: v.len(),
            d: D,
        });
    }
    Ok(SVector::from_column_slice(v))
}

/// The direction of `o` for `metric` (its default if none is given).
fn direction_of<const D: usize>(
    metric: &AnyMetric<D>,
    direction: Option<&[f64]>,
) -> Result<SVector<f64, D>, AnyFairError> {
    match direction {
        None => Ok(metric.default_direction()),
        Some(a) => {
            vector::<D>("direction", a)?;
            Ok(*Direction::<D>::from_slice(a)
                .map_err(AnyFairError::Direction)?
                .vector())
        }
    }
}

/// The curve of `metric` drawn as `o` says (the one place the run-time
/// options become a [`FairCurve::builder`]).
fn build<const D: usize>(
    metric: AnyMetric<D>,
    o: &AnyFairOptions,
) -> Result<AnyFairCurve, AnyFairError> {
    let mut b = FairCurve::builder(metric.clone())
        .direction(direction_of(&metric, o.direction.as_deref())?)
        .naive(o.naive)
        .fairness(o.fairness)
        .solver(o.solver)
        .budget(o.budget.clone());
    if let Some(start) = &o.start {
        b = b.start(vector::<D>("start", start)?);
    }
    if let Some(grid) = o.spectral_grid {
        b = b.spectral_options(SpectralOptions {
            grid,
            ..SpectralOptions::default()
        });
    }
    if let Some(density) = &o.density {
        b = b.density(density.clone());
    }
    Ok(AnyFairCurve(Box::new(b.build()?)))
}

/// The summary of `metric` (the one place the run-time direction becomes
/// a [`fairness_summary`] call).
fn summary<const D: usize>(
    metric: &AnyMetric<D>,
    direction: Option<&[f64]>,
    o: &SummaryOptions,
) -> Result<FairnessSummary, AnyFairError> {
    let a = direction_of(metric, direction)?;
    Ok(fairness_summary(metric, &a, o)?)
}

/// The visitor that erases a built-in space's type.
struct Erase<'a> {
    rules: Option<&'a [Boundary]>,
}

impl SpaceVisitor for Erase<'_> {
    type Output = Erase1;

    fn metric<M, const D: usize, const E: usize>(self, space: M) -> Erase1
    where
        M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static,
    {
        Erase1::of(AnyMetric::<D>::embedded::<M, E>(space))
    }

    fn rolled(self) -> Erase1 {
        Erase1::Rolled
    }

    fn cube_rules(&self, d: usize) -> Vec<Boundary> {
        self.rules
            .map_or_else(|| vec![Boundary::Wrap; d], <[Boundary]>::to_vec)
    }
}

/// A built-in space after [`Erase`]: the erased metric (its dimension
/// dispatched once more through a function table), or the cube surface.
enum Erase1 {
    Rolled,
    Metric(Box<dyn ErasedOps>),
}

impl Erase1 {
    fn of<const D: usize>(m: AnyMetric<D>) -> Erase1 {
        Erase1::Metric(Box::new(m))
    }
}

/// What the front-ends do with an erased metric, by its run-time `D`.
trait ErasedOps {
    fn curve(self: Box<Self>, o: &AnyFairOptions) -> Result<AnyFairCurve, AnyFairError>;
    fn summary(
        &self,
        direction: Option<&[f64]>,
        o: &SummaryOptions,
    ) -> Result<FairnessSummary, AnyFairError>;
}

impl<const D: usize> ErasedOps for AnyMetric<D> {
    fn curve(self: Box<Self>, o: &AnyFairOptions) -> Result<AnyFairCurve, AnyFairError> {
        build(*self, o)
    }
    fn summary(
        &self,
        direction: Option<&[f64]>,
        o: &SummaryOptions,
    ) -> Result<FairnessSummary, AnyFairError> {
        summary(self, direction, o)
    }
}

/// The erased metric of a built-in space.
fn erase(space: &Space, rules: Option<&[Boundary]>) -> Result<Box<dyn ErasedOps>, AnyFairError> {
    match space.visit(Erase { rules })? {
        Erase1::Rolled => Err(AnyFairError::Rolled),
        Erase1::Metric(m) => Ok(m),
    }
}

impl AnyFairCurve {
    /// The curve of a built-in space ([`AnyFairError::Rolled`] for the
    /// cube surface, whose curve is [`crate::fair::RolledCurve`]).
    pub fn of_space(space: &Space, o: &AnyFairOptions) -> Result<Self, AnyFairError> {
        erase(space, o.cube_rules.as_deref())?.curve(o)
    }

    /// The curve of a metric of dimension `D` (the caller's own; erased
    /// first, so no fair-curve code is built for its type).
    pub fn of_metric<const D: usize>(
        metric: AnyMetric<D>,
        o: &AnyFairOptions,
    ) -> Result<Self, AnyFairError> {
        build(metric, o)
    }

    /// Dimension of the parameter box.
    pub fn dim(&self) -> usize {
        self.0.dim()
    }
    /// Dimension of the embedding (0: none).
    pub fn embed_dim(&self) -> usize {
        self.0.embed_dim()
    }
    /// The cube curve's direction.
    pub fn direction(&self) -> Vec<f64> {
        self.0.direction()
    }
    /// The boundary rule of each axis.
    pub fn boundaries(&self) -> Vec<Boundary> {
        self.0.boundaries()
    }
    /// Length- or time-fair.
    pub fn fairness(&self) -> Fairness {
        self.0.fairness()
    }
    /// The solver that made the curve ([`FairCurve::solver_name`]).
    pub fn solver_name(&self) -> &'static str {
        self.0.solver_name()
    }
    /// The reparametrised axis and `Q` of a length-fair solve (the
    /// one-coordinate `Q`, or the spectral `Q` of paper section 4), if the
    /// curve has one.
    pub fn axis_q(&self) -> Option<(usize, f64)> {
        self.0.axis_q()
    }
    /// Parameters at curve parameter `r` ([`FairCurve::params`]).
    pub fn params(&self, r: f64) -> Result<Vec<f64>, FairCurveError> {
        self.0.params(r)
    }
    /// Rows at the curve parameters `rs` ([`FairCurve::samples_at`]:
    /// non-decreasing, `>= 0`), streamed.
    pub fn samples_at(
        &self,
        rs: Box<dyn Iterator<Item = f64>>,
    ) -> impl Iterator<Item = Result<AnySample, FairCurveError>> + '_ {
        self.0.samples_at(rs)
    }
}

/// The fairness summary of a built-in space ([`fairness_summary`]) for
/// `direction` (`None`: the space's default); `cube:d=D` with every axis
/// wrapping.
pub fn any_fairness_summary(
    space: &Space,
    direction: Option<&[f64]>,
    o: &SummaryOptions,
) -> Result<FairnessSummary, AnyFairError> {
    erase(space, None)?.summary(direction, o)
}

/// The fairness summary of a metric of dimension `D` (erased, as
/// [`AnyFairCurve::of_metric`]).
pub fn metric_fairness_summary<const D: usize>(
    metric: &AnyMetric<D>,
    direction: Option<&[f64]>,
    o: &SummaryOptions,
) -> Result<FairnessSummary, AnyFairError> {
    summary(metric, direction, o)
}
