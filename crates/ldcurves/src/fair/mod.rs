//! Fair curves on spaces: a space (any [`Metric`], built-in or the
//! caller's own), a map from the unit cube to it and a unit-cube curve with
//! the space's boundary rules, returned in the original normalised
//! parameters (and in the embedding, when the space has one). The solvers
//! they are built from (ldc-fair: [`Reparam`], [`Spectral`], [`Transport`],
//! the measures of [`measure`]) are re-exported here under their own names.
//!
//! Two kinds of fairness ([`Fairness`]):
//! * **length-fair** (the default): the curve's Riemannian length in a
//!   region is proportional to its volume; sampled at equal steps of
//!   Riemannian arc length. A metric that depends on one coordinate is
//!   solved by the one-coordinate reparametrisation (paper Algorithm 1,
//!   docs/MATH.md section 4); one that depends on several by the
//!   pseudo-spectral deformation of docs/MATH.md section 7.2, accepted only
//!   if it holds up under refinement ([`Solver`]); when none is certified,
//!   the error says so and names time-fair curves;
//! * **time-fair**: `u(t) = T(y(t))` with `T` the Knothe-Rosenblatt transport
//!   of the volume density (or of a target density), docs/MATH.md section
//!   7.1: the time spent in a region is proportional to its volume (or its
//!   mass), for any metric; sampled at equal time, the speed varies
//!   ([`FairCurve::fairness_report`]).
//!
//! ```
//! use ldcurves::fair::FairCurve;
//! use ldcurves::metric::Torus;
//! let c = FairCurve::builder(Torus::default()).build().unwrap();
//! let (p, x) = c.point(10.0).unwrap();
//! assert!(p.iter().all(|v| (0.0..=1.0).contains(v)));
//! assert!((x[2].abs()) <= 1.0 + 1e-12); // |b sin| <= b = 1
//! // The same space, drawn naively (no reparametrisation), from a start point.
//! let n = FairCurve::builder(Torus::default())
//!     .start(nalgebra::SVector::from([0.5, 0.25]))
//!     .naive(true)
//!     .build()
//!     .unwrap();
//! assert!(n.reparam().is_none());
//! ```

// The fairness solvers of ldc-fair, by name: this module is the facade's
// one name for fair curves and what they are built from.
pub use ldc_fair::{
    check_direction, feasibility, measure, q_at, q_of_tensor, q_stats, spectral, transport,
    Density, DensityGrid, FairError, Feasibility, FoldedArc, QStats, Reparam, Shot, SolveOptions,
    Spectral, SpectralError, SpectralOptions, SpeedOptions, SpeedProfile, Transport,
    TransportError, TransportOptions, TransportRoute, TtOptions, TtReport, VolumeDensity,
};

mod map;
mod odometer;
mod report;
mod rolled;
pub mod summary;

pub use odometer::{Odometer, OdometerError, STEPS_PER_UNIT};
pub use report::{FairnessReport, SpeedSummary};
pub use rolled::{RolledCurve, RolledCurveBuilder};
pub use summary::{
    fairness_summary, with_joints, ArmSummary, FairnessSummary, JointSummary, OneCoordinateSummary,
    SpectralSummary, SummaryDetail, SummaryError, SummaryOptions, TimeSummary, TtSummary,
};

use ldc_core::{Budget, Meter};
use ldc_cube::{check_length, CubeCurve, CubeError, Direction};
use ldc_metric::metric::check_dependence;
use ldc_metric::{Dependence, Embedding, Metric, MetricError};
use map::CubeMap;
use nalgebra::SVector;
use thiserror::Error;

/// What can go wrong building or sampling a fair curve.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FairCurveError {
    /// The fairness solve failed (e.g. infeasible direction).
    #[error(transparent)]
    Fair(#[from] FairError),
    /// The unit-cube curve could not be built.
    #[error(transparent)]
    Cube(#[from] CubeError),
    /// The space or a point is invalid.
    #[error(transparent)]
    Metric(#[from] MetricError),
    /// The metric depends on several coordinates and the one-coordinate
    /// solver was asked for.
    #[error(
        "{space}: the metric depends on several coordinates, so a length-fair curve by the one-coordinate reparametrisation (docs/MATH.md section 4) does not exist; use the spectral solver for several coordinates (docs/MATH.md section 7.2), or a time-fair curve by transport (section 7.1)"
    )]
    SeveralCoordinates {
        /// The space.
        space: String,
    },
    /// No length-fair curve could be certified (the spectral solve failed or
    /// did not hold up under refinement).
    #[error(
        "{space}: no certified length-fair curve: {source}; a time-fair curve (Fairness::Time, transport of docs/MATH.md section 7.1) exists for any metric"
    )]
    NoLengthFair {
        /// The space.
        space: String,
        /// What the spectral solve reached.
        source: SpectralError,
    },
    /// The Riemannian length along the curve could not be accumulated (the
    /// speed vanishes, or the budget ran out: its cost grows with the
    /// length).
    #[error(transparent)]
    Length(#[from] OdometerError),
    /// An option that does not go with the others.
    #[error("{what}: {reason}")]
    Option {
        /// Which option.
        what: &'static str,
        /// Why not, and what is valid.
        reason: String,
    },
}

impl FairCurveError {
    /// Whether the solve stopped at its budget (time, work or
    /// cancellation, [`FairCurveBuilder::budget`]): a front-end names its
    /// budget option.
    pub fn stopped(&self) -> bool {
        match self {
            FairCurveError::Fair(e) => stopped(e),
            FairCurveError::Length(e) => matches!(e, OdometerError::Stopped { .. }),
            _ => false,
        }
    }
}

/// Whether a solve stopped at its budget.
fn stopped(e: &FairError) -> bool {
    matches!(
        e,
        FairError::Spectral(SpectralError::Budget { .. })
            | FairError::Transport(ldc_fair::TransportError::Budget { .. })
    )
}

/// Which fairness the curve has (docs/MATH.md section 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Fairness {
    /// Riemannian length in a region proportional to its volume; samples at
    /// equal Riemannian arc length.
    #[default]
    Length,
    /// Time in a region proportional to its volume (or mass of a target
    /// density); samples at equal time.
    Time,
}

impl Fairness {
    /// `length` or `time`.
    pub fn name(self) -> &'static str {
        match self {
            Fairness::Length => "length",
            Fairness::Time => "time",
        }
    }
}

/// Which length-fair solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Solver {
    /// One-coordinate when the metric depends on one coordinate (or none),
    /// spectral when it depends on several.
    #[default]
    Auto,
    /// The one-coordinate reparametrisation (docs/MATH.md section 4).
    OneCoordinate,
    /// The pseudo-spectral deformation (docs/MATH.md section 7.2), also on
    /// one-coordinate metrics (a cross-check).
    Spectral,
}

/// What the curve's parameter is.
#[derive(Debug, Clone)]
enum Clock {
    /// Riemannian arc length, exact through the folded arc-length table
    /// (the speed depends on the reparametrised coordinate only).
    Folded(FoldedArc),
    /// Riemannian arc length, accumulated ([`Odometer`]).
    Accumulated,
    /// The time (cube arc length); the length is accumulated.
    Time,
}

/// Builder of a [`FairCurve`] (see [`FairCurve::builder`]).
#[derive(Debug, Clone)]
pub struct FairCurveBuilder<M, const D: usize> {
    space: M,
    direction: Option<SVector<f64, D>>,
    start: Option<SVector<f64, D>>,
    naive: bool,
    fairness: Fairness,
    solver: Solver,
    density: Option<DensityGrid>,
    solve: SolveOptions,
    spectral: SpectralOptions,
    transport: TransportOptions,
    closed_form: bool,
    budget: Option<Budget>,
}

impl<M: Metric<D> + Clone + Sync, const D: usize> FairCurveBuilder<M, D> {
    /// The direction in normalised coordinates (default: the generalised
    /// golden direction [`Direction::golden`]; some spaces need a gentler
    /// slope along their reparametrised axis, see `default_direction` of the
    /// built-in spaces).
    pub fn direction(mut self, a: SVector<f64, D>) -> Self {
        self.direction = Some(a);
        self
    }

    /// The start point in the original normalised parameters (default: the
    /// origin).
    pub fn start(mut self, u: SVector<f64, D>) -> Self {
        self.start = Some(u);
        self
    }

    /// `true`: no reparametrisation (the cube curve drawn straight in the
    /// original parameters, to show the difference). Default `false`.
    pub fn naive(mut self, naive: bool) -> Self {
        self.naive = naive;
        self
    }

    /// Length-fair (default) or time-fair.
    pub fn fairness(mut self, f: Fairness) -> Self {
        self.fairness = f;
        self
    }

    /// The length-fair solver (default [`Solver::Auto`]).
    pub fn solver(mut self, s: Solver) -> Self {
        self.solver = s;
        self
    }

    /// A target density for a time-fair curve instead of the volume
    /// density (ergodic search of an information map).
    pub fn density(mut self, grid: DensityGrid) -> Self {
        self.density = Some(grid);
        self
    }

    /// Options of the one-coordinate solve.
    pub fn solve_options(mut self, opts: SolveOptions) -> Self {
        self.solve = opts;
        self
    }

    /// Options of the spectral solve.
    pub fn spectral_options(mut self, opts: SpectralOptions) -> Self {
        self.spectral = opts;
        self
    }

    /// Options of the transport tables.
    pub fn transport_options(mut self, opts: TransportOptions) -> Self {
        self.transport = opts;
        self
    }

    /// Time, work and cancellation of the solve the build runs: the
    /// spectral Newton steps (docs/MATH.md section 7.2) or the transport's
    /// tables (section 7.1); the one-coordinate solve and a closed-form map
    /// take no budget (they are quick). Replaces the budget of
    /// [`FairCurveBuilder::spectral_options`] and
    /// [`FairCurveBuilder::transport_options`], whichever is called first.
    /// Default: unlimited. A budget that runs out is an error (there is no
    /// partial curve). The same budget, started when the build begins,
    /// also bounds the lengths the curve's sampling accumulates later
    /// ([`FairCurve::odometer`]: on a metric of several coordinates their
    /// cost grows with the length): a curve kept past its deadline answers
    /// such queries with [`OdometerError::Stopped`].
    pub fn budget(mut self, budget: Budget) -> Self {
        self.budget = Some(budget);
        self
    }

    /// `true` (default): a time-fair curve uses the space's closed-form map
    /// when it has one ([`Metric::closed_transport`], e.g. the star-convex
    /// annulus) and no target density is given; `false`: always the
    /// tabulated Knothe-Rosenblatt transport (to compare the two).
    pub fn closed_form(mut self, yes: bool) -> Self {
        self.closed_form = yes;
        self
    }

    /// The length-fair map for direction `a`.
    fn length_map(&self, a: &SVector<f64, D>) -> Result<CubeMap<M, D>, FairCurveError> {
        let space = &self.space;
        let several = space.dependence() == Dependence::Several;
        match (self.solver, several) {
            (Solver::OneCoordinate, true) => Err(FairCurveError::SeveralCoordinates {
                space: space.describe(),
            }),
            (Solver::OneCoordinate, false) | (Solver::Auto, false) => Ok(CubeMap::OneCoordinate(
                Reparam::solve(space, a, &self.solve)?,
            )),
            (Solver::Spectral, _) | (Solver::Auto, true) => {
                match Spectral::solve(space, a, &self.spectral) {
                    Ok(s) => Ok(CubeMap::Spectral(s)),
                    Err(FairError::Spectral(
                        e @ (SpectralError::Rejected { .. }
                        | SpectralError::Continuation { .. }
                        | SpectralError::NotPeriodic { .. }
                        | SpectralError::TooLarge { .. }),
                    )) => Err(FairCurveError::NoLengthFair {
                        space: space.describe(),
                        source: e,
                    }),
                    Err(e) => Err(e.into()),
                }
            }
        }
    }

    /// The time-fair map.
    fn time_map(&self) -> Result<CubeMap<M, D>, FairCurveError> {
        if let (None, true, Some(t)) = (
            &self.density,
            self.closed_form,
            self.space.closed_transport(),
        ) {
            return Ok(CubeMap::Closed(t));
        }
        let t = match &self.density {
            Some(g) => Transport::from_grid(g, &self.transport)?,
            None => {
                // a constant tensor (declared, checked by `build`) has a
                // constant volume density: no axes to detect, the identity
                let mut opts = self.transport.clone();
                if opts.depends.is_none() && self.space.dependence() == Dependence::Constant {
                    opts.depends = Some(vec![]);
                }
                Transport::from_metric(&self.space, &opts)?
            }
        };
        Ok(CubeMap::Transport(t))
    }

    /// Check the space and the direction, solve, and build the curve.
    pub fn build(mut self) -> Result<FairCurve<M, D>, FairCurveError> {
        let meter = self.budget.as_ref().map(Budget::start);
        if let Some(b) = self.budget.take() {
            self.spectral.budget = b.clone();
            self.transport.budget = b;
        }
        check_dependence(&self.space)?;
        if self.density.is_some() && self.fairness != Fairness::Time {
            return Err(FairCurveError::Option {
                what: "density",
                reason: "a target density makes a time-fair curve: use Fairness::Time".into(),
            });
        }
        let dir = match self.direction {
            Some(a) => Direction::new(a)?,
            None => Direction::golden(),
        };
        let a = *dir.vector();
        let start = self.start.unwrap_or_else(SVector::zeros);
        ldc_metric::check_point(&start)?;
        let map = match (self.naive, self.fairness) {
            (true, _) => CubeMap::Identity,
            (false, Fairness::Length) => self.length_map(&a)?,
            (false, Fairness::Time) => self.time_map()?,
        };
        let space = self.space;
        let rules = space.boundaries();
        let y0 = map.to_cube(&start);
        let curve = CubeCurve::new(dir, rules)?.with_start(y0)?;
        let axis = match (&map, space.dependence()) {
            (CubeMap::Spectral(s), _) => s.axis(),
            (_, Dependence::One(k)) => k,
            _ => D - 1,
        };
        let clock = match (self.fairness, &map, space.dependence()) {
            (Fairness::Time, _, _) => Clock::Time,
            (_, CubeMap::Identity | CubeMap::OneCoordinate(_), Dependence::One(_))
            | (_, CubeMap::Identity | CubeMap::OneCoordinate(_), Dependence::Constant) => {
                Clock::Folded(folded_arc(&space, &map, &curve, axis)?)
            }
            _ => Clock::Accumulated,
        };
        Ok(FairCurve {
            space,
            map,
            curve,
            clock,
            axis,
            fairness: self.fairness,
            meter,
        })
    }
}

/// The Riemannian speed of the cube curve depends on `y_k` only
/// (docs/MATH.md section 4), so its arc length is a folded table.
fn folded_arc<M: Metric<D> + Clone, const D: usize>(
    space: &M,
    map: &CubeMap<M, D>,
    curve: &CubeCurve<D>,
    axis: usize,
) -> Result<FoldedArc, FairError> {
    let unit = curve.unit_direction();
    let y0 = curve.position(0.0);
    let rho = |w: f64| {
        let mut y = SVector::<f64, D>::zeros();
        y[axis] = w.clamp(0.0, 1.0);
        map.speed(space, &y, &unit)
    };
    FoldedArc::new(rho, curve.rules()[axis], y0[axis], unit[axis])
}

/// One row of a sampled curve: time, Riemannian arc length, parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample<const D: usize> {
    /// Cube arc length (the time of a robot driving the cube curve at unit
    /// speed).
    pub t: f64,
    /// Riemannian arc length from the start.
    pub s: f64,
    /// Original normalised parameters.
    pub p: SVector<f64, D>,
}

/// A curve on a space: length-fair, time-fair or naive.
///
/// Any [`Metric`] works, including the caller's own types; the embedding is
/// optional ([`FairCurve::point`] needs `M: Embedding<D, E>`,
/// [`FairCurve::params`] does not).
#[derive(Debug, Clone)]
pub struct FairCurve<M, const D: usize> {
    space: M,
    map: CubeMap<M, D>,
    curve: CubeCurve<D>,
    clock: Clock,
    axis: usize,
    fairness: Fairness,
    /// The build's budget, started when the build began: it also bounds the
    /// accumulated lengths of the sampling ([`Odometer::with_meter`]).
    meter: Option<Meter>,
}

impl<M: Metric<D> + Clone + Sync, const D: usize> FairCurve<M, D> {
    /// Start building a curve on `space` (golden direction, origin,
    /// length-fair, automatic solver).
    pub fn builder(space: M) -> FairCurveBuilder<M, D> {
        FairCurveBuilder {
            space,
            direction: None,
            start: None,
            naive: false,
            fairness: Fairness::Length,
            solver: Solver::Auto,
            density: None,
            solve: SolveOptions::default(),
            spectral: SpectralOptions::default(),
            transport: TransportOptions::default(),
            closed_form: true,
            budget: None,
        }
    }
}

impl<M: Metric<D> + Clone, const D: usize> FairCurve<M, D> {
    /// The solved one-coordinate reparametrisation (`None` otherwise).
    pub fn reparam(&self) -> Option<&Reparam<M, D>> {
        match &self.map {
            CubeMap::OneCoordinate(r) => Some(r),
            _ => None,
        }
    }

    /// The accepted spectral deformation (`None` otherwise).
    pub fn spectral(&self) -> Option<&Spectral<D>> {
        match &self.map {
            CubeMap::Spectral(s) => Some(s),
            _ => None,
        }
    }

    /// The time-fair transport (`None` otherwise).
    pub fn transport(&self) -> Option<&Transport<D>> {
        match &self.map {
            CubeMap::Transport(t) => Some(t),
            _ => None,
        }
    }

    /// Length-fair or time-fair.
    pub fn fairness(&self) -> Fairness {
        self.fairness
    }

    /// The solver behind the map: `one-coordinate`, `spectral`,
    /// `transport`, `closed-form` or `none` (naive).
    pub fn solver_name(&self) -> &'static str {
        self.map.name()
    }

    /// The underlying unit-cube curve (in the reparametrised coordinates).
    pub fn cube_curve(&self) -> &CubeCurve<D> {
        &self.curve
    }

    /// The space.
    pub fn space(&self) -> &M {
        &self.space
    }

    /// 0-based axis whose coordinate a length-fair map changes (the last
    /// axis for a time-fair curve).
    pub fn axis(&self) -> usize {
        self.axis
    }

    /// An [`Odometer`] of the Riemannian length along the curve, stopping
    /// when the build's budget ([`FairCurveBuilder::budget`]) runs out.
    pub fn odometer(&self) -> Odometer<impl Fn(f64) -> f64 + '_> {
        Odometer::new(move |t| self.speed_at_cube_arc(t)).with_meter(self.meter.clone())
    }

    /// Riemannian length up to cube arc length `s` (exact for the folded
    /// table; accumulated from 0 otherwise, cost proportional to `s`).
    pub fn length_at_cube_arc(&self, s: f64) -> Result<f64, FairCurveError> {
        check_length(s)?;
        Ok(match &self.clock {
            Clock::Folded(arc) => arc.length(s),
            Clock::Accumulated | Clock::Time => self.odometer().length_at(s)?,
        })
    }

    /// Cube arc length at the curve parameter `r` (Riemannian arc length,
    /// or the time of a time-fair curve).
    fn cube_arc(&self, r: f64) -> Result<f64, FairCurveError> {
        if !(r.is_finite() && r >= 0.0) {
            return Err(FairError::Argument {
                what: "curve parameter",
                value: r,
                valid: "must be finite and >= 0",
            }
            .into());
        }
        check_length(r)?;
        let t = match &self.clock {
            Clock::Folded(arc) => arc.cube_arc(r)?,
            Clock::Time => r,
            Clock::Accumulated => self.odometer().time_at(r)?,
        };
        check_length(t)?;
        Ok(t)
    }

    /// Riemannian speed per unit cube arc length at cube arc length `s`
    /// (`|J(y) y'|_g`, `y'` the cube curve's unit velocity).
    pub fn speed_at_cube_arc(&self, s: f64) -> f64 {
        let y = self.curve.position(s);
        self.map.speed(&self.space, &y, &self.curve.tangent(s))
    }

    /// Original normalised parameters at cube arc length `s`.
    pub fn params_at_cube_arc(&self, s: f64) -> SVector<f64, D> {
        self.map.to_original(&self.curve.position(s))
    }

    /// Original normalised parameters at curve parameter `r >= 0`: the
    /// Riemannian arc length of a length-fair or naive curve, the time of a
    /// time-fair one.
    pub fn params(&self, r: f64) -> Result<SVector<f64, D>, FairCurveError> {
        let s = self.cube_arc(r)?;
        Ok(self.params_at_cube_arc(s))
    }

    /// Rows at `r = 0, step, 2 step, ...` up to `length` in the curve
    /// parameter (Riemannian arc length, or time for a time-fair curve).
    pub fn samples(
        &self,
        step: f64,
        length: f64,
    ) -> Result<impl Iterator<Item = Result<Sample<D>, FairCurveError>> + '_, FairCurveError> {
        if !(step.is_finite() && step > 0.0 && length.is_finite() && length >= 0.0) {
            return Err(FairError::Argument {
                what: "sample step",
                value: step,
                valid: "must be finite and > 0, with a finite length >= 0",
            }
            .into());
        }
        let n = (length / step + 1e-9).floor() as u64;
        Ok(self.samples_at((0..=n).map(move |k| k as f64 * step)))
    }

    /// Rows at the curve parameters `rs` (non-decreasing, `>= 0`: Riemannian
    /// arc length, or time for a time-fair curve), streamed: the
    /// accumulated length is carried from row to row.
    pub fn samples_at<I: IntoIterator<Item = f64>>(
        &self,
        rs: I,
    ) -> impl Iterator<Item = Result<Sample<D>, FairCurveError>> + '_
    where
        I::IntoIter: 'static,
    {
        let mut odo = self.odometer();
        rs.into_iter().map(move |r| {
            if !(r.is_finite() && r >= 0.0) {
                return Err(FairError::Argument {
                    what: "curve parameter",
                    value: r,
                    valid: "must be finite and >= 0",
                }
                .into());
            }
            check_length(r)?;
            let (t, s) = match (&self.clock, self.fairness) {
                (_, Fairness::Time) => (r, odo.length_at(r)?),
                (Clock::Folded(arc), _) => (arc.cube_arc(r)?, r),
                _ => (odo.time_at(r)?, r),
            };
            check_length(t)?;
            Ok(Sample {
                t,
                s,
                p: self.params_at_cube_arc(t),
            })
        })
    }

    /// Parameters at the midpoints `(i + 1/2) ds`, `i = 0..n`, of `n`
    /// equal steps of the curve parameter (the samples whose fraction in a
    /// region is a Riemann sum of the length fraction, or of the time
    /// fraction of a time-fair curve, see [`ldc_fair::measure`]).
    pub fn midpoint_samples(
        &self,
        n: usize,
        ds: f64,
    ) -> Result<Vec<SVector<f64, D>>, FairCurveError> {
        if !(ds > 0.0 && ds.is_finite()) {
            return Err(FairError::Argument {
                what: "sample step",
                value: ds,
                valid: "must be finite and > 0",
            }
            .into());
        }
        if let Clock::Accumulated = self.clock {
            let mut odo = self.odometer();
            return (0..n)
                .map(|i| {
                    let r = (i as f64 + 0.5) * ds;
                    check_length(r)?;
                    let t = odo.time_at(r)?;
                    check_length(t)?;
                    Ok(self.params_at_cube_arc(t))
                })
                .collect();
        }
        (0..n).map(|i| self.params((i as f64 + 0.5) * ds)).collect()
    }

    /// Original normalised parameters and the embedding at curve parameter
    /// `r >= 0` (see [`FairCurve::params`]).
    pub fn point<const E: usize>(
        &self,
        r: f64,
    ) -> Result<(SVector<f64, D>, SVector<f64, E>), FairCurveError>
    where
        M: Embedding<D, E>,
    {
        let p = self.params(r)?;
        Ok((p, self.space.embed(&p)))
    }
}
