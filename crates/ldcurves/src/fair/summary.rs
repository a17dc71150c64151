//! The fairness summary of a space for one direction: what
//! `ldc fairness --format json` prints and Python's `ldcurves.fairness()`
//! returns, built once here for both. Every summary names its `fairness`,
//! `solver` and `axis`:
//!
//! * one-coordinate (docs/MATH.md section 4): `Q` of eq. 27 and `q_min`,
//!   the feasibility limit, the statistics of `Q` over the naive
//!   parametrisation, the solved `h` on `grid` intervals and its residual;
//! * spectral (section 7.2): `q` in section 4's normalisation, the
//!   refinement checks (`residual` on the check grid, `q_change`, `tail`,
//!   `min_j`) and the accepted grid;
//! * time (section 7.1): the transport (tabulated or in closed form), its
//!   residual and cells, its `route` (`tables`, or `tensor-train` beyond
//!   four dependent axes, section 7.4, with `tt`: ranks, cells, the error
//!   at held-back points and the share error it implies), and the speed
//!   profile of the time-fair curve (`efficiency` = mean / max speed).

use super::{FairCurve, FairCurveError, Fairness, Solver};
use ldc_core::Budget;
use ldc_fair::{
    feasibility, q_stats, FairError, Reparam, SolveOptions, Spectral, SpectralError,
    SpectralOptions,
};
use ldc_metric::{Dependence, Metric};
use nalgebra::SVector;
use serde::Serialize;
use thiserror::Error;

/// Speed samples of the time-fair summary's profile.
pub const SPEED_SAMPLES: usize = 20_000;
/// Time (cube arc length) of the time-fair summary's profile.
pub const SPEED_LENGTH: f64 = 200.0;

/// Options of [`fairness_summary`].
#[derive(Debug, Clone)]
pub struct SummaryOptions {
    /// Intervals of the `h` table and of the grid of `Q` statistics per
    /// axis, 1 to 100000 (default 100).
    pub grid: usize,
    /// Length- or time-fair (default length).
    pub fairness: Fairness,
    /// The length-fair solver (default automatic).
    pub solver: Solver,
    /// Points per axis of the first spectral grid, 4 to 1024 (default 64
    /// for a metric that depends on one coordinate, 32 for several).
    pub spectral_grid: Option<usize>,
    /// Time, work and cancellation of the spectral solve or the transport
    /// ([`FairCurveBuilder::budget`](super::FairCurveBuilder::budget);
    /// default unlimited).
    pub budget: Budget,
}

impl Default for SummaryOptions {
    fn default() -> Self {
        SummaryOptions {
            grid: 100,
            fairness: Fairness::Length,
            solver: Solver::Auto,
            spectral_grid: None,
            budget: Budget::default(),
        }
    }
}

/// The fairness summary of a space for one direction (what
/// `ldc fairness` prints as JSON): the fields every summary has, and those
/// of its solver, flattened into the same JSON object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FairnessSummary {
    /// The space ([`Metric::describe`]).
    pub space: String,
    /// The direction (normalised coordinates).
    pub alpha: Vec<f64>,
    /// `length` or `time`.
    pub fairness: &'static str,
    /// `one-coordinate`, `spectral`, `transport` or `closed-form`.
    pub solver: &'static str,
    /// The deformed axis of a length-fair map (`None` for time-fair).
    pub axis: Option<usize>,
    /// The solver's numbers.
    #[serde(flatten)]
    pub detail: SummaryDetail,
}

/// The numbers of one solver (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SummaryDetail {
    /// The one-coordinate reparametrisation (docs/MATH.md section 4).
    OneCoordinate(OneCoordinateSummary),
    /// The spectral length-fair solve (section 7.2).
    Spectral(SpectralSummary),
    /// The time-fair map (section 7.1).
    Time(TimeSummary),
}

/// [`SummaryDetail::OneCoordinate`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OneCoordinateSummary {
    /// `Q` of eq. 27 after reparametrisation.
    pub q: f64,
    /// The smallest `Q` over the reparametrised axis (the feasibility limit).
    pub q_min: f64,
    /// Where `Q` is smallest.
    pub w_qmin: f64,
    /// The largest feasible direction ratio.
    pub max_feasible_ratio: f64,
    /// Whether a shear removed a cross term first.
    pub sheared: bool,
    /// Residual of the solved `h` (the larger of the solver's and a finer check's).
    pub residual: f64,
    /// `max / min` of `Q` over the naive parametrisation's grid.
    pub naive_q_ratio: f64,
    /// Smallest `Q` over that grid.
    pub naive_q_min: f64,
    /// Largest `Q` over that grid.
    pub naive_q_max: f64,
    /// `[w, h(w)]` on `grid` intervals.
    pub h: Vec<[f64; 2]>,
}

/// [`SummaryDetail::Spectral`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectralSummary {
    /// `Q` in section 4's normalisation.
    pub q: f64,
    /// `q` of the spectral solve itself.
    pub q_spectral: f64,
    /// Residual on the check grid, relative to `|a|_g`.
    pub residual: f64,
    /// Points per axis of the accepted grid.
    pub grid: usize,
    /// Points per axis of the check grid.
    pub check_grid: usize,
    /// `q` on the coarse grid.
    pub q_coarse: f64,
    /// Relative change of `q` from the coarse to the accepted grid.
    pub q_change: f64,
    /// Largest Fourier coefficient beyond the coarse band.
    pub tail: f64,
    /// Smallest Jacobian determinant of the map.
    pub min_j: f64,
    /// The axes of the grid.
    pub grid_axes: Vec<usize>,
}

/// [`SummaryDetail::Time`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeSummary {
    /// The axes the tabulated transport acts on (`None`: closed form).
    pub transport_axes: Option<Vec<usize>>,
    /// `tables`, or `tensor-train` beyond four dependent axes (section
    /// 7.4); `None`: closed form.
    pub route: Option<&'static str>,
    /// The tensor train's ranks and measured error (`None`: tables or
    /// closed form).
    pub tt: Option<TtSummary>,
    /// Cells per axis of the tables.
    pub cells: Vec<usize>,
    /// The map's residual ([`super::FairnessReport::residual`]).
    pub residual: Option<f64>,
    /// Mean / max speed.
    pub efficiency: f64,
    /// Mean speed.
    pub mean_speed: f64,
    /// Largest sampled speed.
    pub max_speed: f64,
    /// Smallest sampled speed.
    pub min_speed: f64,
    /// Speed samples ([`SPEED_SAMPLES`]).
    pub speed_samples: usize,
    /// Time of the profile ([`SPEED_LENGTH`]).
    pub speed_length: f64,
}

/// The tensor-train transport's build ([`ldc_fair::TtReport`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TtSummary {
    /// TT ranks after rounding.
    pub ranks: Vec<usize>,
    /// Cells per axis.
    pub cells: usize,
    /// `max |rho~ - rho| / mean rho` at held-back random points.
    pub max_error: f64,
    /// `mean |rho~ - rho| / mean rho` there.
    pub mean_error: f64,
    /// The share error it implies.
    pub share_error: f64,
    /// Held-back points.
    pub checks: usize,
    /// Density evaluations of the build.
    pub evaluations: u64,
}

impl From<&ldc_fair::TtReport> for TtSummary {
    fn from(t: &ldc_fair::TtReport) -> Self {
        TtSummary {
            ranks: t.ranks.clone(),
            cells: t.cells,
            max_error: t.max_error,
            mean_error: t.mean_error,
            share_error: t.share_error,
            checks: t.checks,
            evaluations: t.evaluations,
        }
    }
}

/// Why a summary could not be made. `Grid`, `SpectralGrid`, `Direction`
/// and `Solver` are bad input (a command line exits 2), the rest failures
/// of the computation; each carries its cause.
#[derive(Debug, Error)]
pub enum SummaryError {
    /// `grid` out of range.
    #[error("{0} is not valid (1 to 100000 intervals)")]
    Grid(usize),
    /// `spectral_grid` out of range.
    #[error("{0} is not valid (4 to 1024 points per axis)")]
    SpectralGrid(usize),
    /// The direction is not valid for the space.
    #[error("the direction is not valid for {space}: {source}")]
    Direction {
        /// The space.
        space: String,
        /// Why.
        source: Box<FairError>,
    },
    /// The one-coordinate solver on a metric that depends on several
    /// coordinates ([`FairError::NotOneCoordinate`]).
    #[error(transparent)]
    Solver(FairError),
    /// The fair curve could not be built (among these: no certified
    /// length-fair curve, [`FairCurveError::NoLengthFair`]).
    #[error(transparent)]
    Curve(#[from] FairCurveError),
    /// The spectral solve failed (among these: its budget ran out,
    /// [`SpectralError::Budget`]).
    #[error("spectral solve: {0}")]
    Spectral(FairError),
    /// The one-coordinate solve failed.
    #[error("solving: {0}")]
    Solve(FairError),
    /// The speed profile of the time-fair curve failed.
    #[error("speed profile: {0}")]
    Speed(FairCurveError),
}

impl SummaryError {
    /// Whether the computation stopped at its budget (time, work or
    /// cancellation): a front-end names its budget option.
    pub fn stopped(&self) -> bool {
        match self {
            SummaryError::Spectral(e) => super::stopped(e),
            SummaryError::Curve(e) | SummaryError::Speed(e) => e.stopped(),
            _ => false,
        }
    }
}

/// The summary of `metric` for direction `a` (see the module docs).
pub fn fairness_summary<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    o: &SummaryOptions,
) -> Result<FairnessSummary, SummaryError> {
    if o.grid == 0 || o.grid > 100_000 {
        return Err(SummaryError::Grid(o.grid));
    }
    let several = metric.dependence() == Dependence::Several;
    match (o.fairness, o.solver) {
        (Fairness::Time, _) => time_summary(metric, a, &o.budget),
        (Fairness::Length, Solver::Spectral) => spectral_summary(metric, a, o),
        (Fairness::Length, Solver::Auto) if several => spectral_summary(metric, a, o),
        (Fairness::Length, _) => one_coordinate_summary(metric, a, o.grid),
    }
}

/// The time-fair map and the speed profile of its curve.
fn time_summary<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    budget: &Budget,
) -> Result<FairnessSummary, SummaryError> {
    let curve = FairCurve::builder(metric.clone())
        .direction(*a)
        .fairness(Fairness::Time)
        .budget(budget.clone())
        .build()?;
    let r = curve
        .fairness_report(SPEED_LENGTH, SPEED_SAMPLES)
        .map_err(SummaryError::Speed)?;
    Ok(FairnessSummary {
        space: metric.describe(),
        alpha: a.as_slice().to_vec(),
        fairness: "time",
        solver: r.solver,
        axis: None,
        detail: SummaryDetail::Time(TimeSummary {
            transport_axes: curve.transport().map(|t| t.axes()),
            route: curve.transport().map(|t| t.route_name()),
            tt: curve
                .transport()
                .and_then(|t| t.tt_report())
                .map(TtSummary::from),
            cells: r.grid,
            residual: r.residual,
            efficiency: r.speed.efficiency,
            mean_speed: r.speed.mean,
            max_speed: r.speed.max,
            min_speed: r.speed.min,
            speed_samples: r.speed.samples,
            speed_length: SPEED_LENGTH,
        }),
    })
}

/// The spectral length-fair solve with its refinement checks.
fn spectral_summary<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    o: &SummaryOptions,
) -> Result<FairnessSummary, SummaryError> {
    let n = o.spectral_grid.unwrap_or(match metric.dependence() {
        Dependence::Several => 32,
        _ => 64,
    });
    if !(4..=1024).contains(&n) {
        return Err(SummaryError::SpectralGrid(n));
    }
    let opts = SpectralOptions {
        grid: n,
        budget: o.budget.clone(),
        ..SpectralOptions::default()
    };
    let s = Spectral::solve(metric, a, &opts).map_err(|e| match e {
        FairError::Spectral(
            e @ (SpectralError::Rejected { .. }
            | SpectralError::Continuation { .. }
            | SpectralError::NotPeriodic { .. }
            | SpectralError::TooLarge { .. }),
        ) => FairCurveError::NoLengthFair {
            space: metric.describe(),
            source: e,
        }
        .into(),
        e @ (FairError::Direction { .. } | FairError::Infeasible { .. }) => {
            SummaryError::Direction {
                space: metric.describe(),
                source: Box::new(e),
            }
        }
        e => SummaryError::Spectral(e),
    })?;
    let acc = s.acceptance();
    Ok(FairnessSummary {
        space: metric.describe(),
        alpha: a.as_slice().to_vec(),
        fairness: "length",
        solver: "spectral",
        axis: Some(s.axis()),
        detail: SummaryDetail::Spectral(SpectralSummary {
            q: s.q_section4(),
            q_spectral: s.q(),
            residual: acc.residual,
            grid: s.solution().grid(),
            check_grid: acc.check_grid,
            q_coarse: acc.q_coarse,
            q_change: acc.q_change,
            tail: acc.tail,
            min_j: acc.min_j,
            grid_axes: s.solution().axes().to_vec(),
        }),
    })
}

/// The one-coordinate reparametrisation (docs/MATH.md section 4).
fn one_coordinate_summary<M: Metric<D> + Clone, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    grid: usize,
) -> Result<FairnessSummary, SummaryError> {
    let direction = |e: FairError| SummaryError::Direction {
        space: metric.describe(),
        source: Box::new(e),
    };
    // Q-statistics grid: (n + 1)^D points, capped for D >= 3 and within
    // q_stats's limit of 5e7 points.
    let fit = (5e7_f64.powf(1.0 / D as f64).floor() as usize).saturating_sub(1);
    let cap = if D >= 3 { 64 } else { 1000 };
    let n_stats = grid.min(cap).min(fit).max(1);
    let stats = q_stats(metric, a, n_stats).map_err(direction)?;
    let feas = feasibility(metric, a).map_err(|e| match e {
        FairError::NotOneCoordinate { .. } => SummaryError::Solver(e),
        e => direction(e),
    })?;
    let r = Reparam::solve(metric, a, &SolveOptions::default()).map_err(|e| match e {
        e @ FairError::Infeasible { .. } => direction(e),
        e => SummaryError::Solve(e),
    })?;
    let fine = r.residual_on(10 * grid.max(200));
    let h: Vec<[f64; 2]> = (0..=grid)
        .map(|i| {
            let w = i as f64 / grid as f64;
            [w, r.h(w)]
        })
        .collect();
    Ok(FairnessSummary {
        space: metric.describe(),
        alpha: a.as_slice().to_vec(),
        fairness: "length",
        solver: "one-coordinate",
        axis: Some(r.axis()),
        detail: SummaryDetail::OneCoordinate(OneCoordinateSummary {
            q: r.q(),
            q_min: r.q_min(),
            w_qmin: feas.w_qmin,
            max_feasible_ratio: feas.max_ratio,
            sheared: feas.shear,
            residual: fine.max(r.residual()),
            naive_q_ratio: stats.ratio,
            naive_q_min: stats.min,
            naive_q_max: stats.max,
            h,
        }),
    })
}

/// A fairness summary with the joints of a robot arm (`urdf:FILE`):
/// what `ldc fairness` prints for such a space.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmSummary {
    /// The space's summary.
    #[serde(flatten)]
    pub summary: FairnessSummary,
    /// Every movable joint, in the order of `p1..pn`.
    pub joints: Vec<JointSummary>,
    /// The chain's base link.
    pub base: String,
    /// The chain's tip link.
    pub tip: String,
    /// The names of the joints the density depends on (the transport's
    /// axes, detected by sampling; docs/MATH.md section 7.5); `None`
    /// without a tabulated transport.
    pub dependence: Option<Vec<String>>,
}

/// One movable joint of [`ArmSummary`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointSummary {
    /// The joint's name in the URDF.
    pub name: String,
    /// `revolute`, `continuous` or `prismatic`.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// Lower limit (rad or m).
    pub lower: f64,
    /// Upper limit (rad or m).
    pub upper: f64,
}

/// `report` with the joints of `arm` added ([`ArmSummary`]).
pub fn with_joints(report: FairnessSummary, arm: &ldc_metric::UrdfArm) -> ArmSummary {
    let chain = arm.chain();
    let joints = chain
        .joints
        .iter()
        .map(|j| JointSummary {
            name: j.name.clone(),
            kind: j.kind.name(),
            lower: j.lower,
            upper: j.upper,
        })
        .collect();
    let dependence = match &report.detail {
        SummaryDetail::Time(t) => t.transport_axes.as_ref().map(|axes| {
            axes.iter()
                .filter_map(|&k| chain.joints.get(k).map(|j| j.name.clone()))
                .collect()
        }),
        _ => None,
    };
    ArmSummary {
        summary: report,
        joints,
        base: chain.base.clone(),
        tip: chain.tip.clone(),
        dependence,
    }
}
