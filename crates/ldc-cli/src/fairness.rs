//! `ldc fairness`: the fairness summary of `ldcurves::fair::summary` as
//! JSON (Q of eq. 27 for a direction, its statistics over the naive
//! parametrisation, the solved reparametrisation `h` and the feasibility
//! limit); every report says its `fairness`, `solver` and `axis`.
//!
//! * `--solver spectral` (or `auto` on a metric that depends on several
//!   coordinates): the pseudo-spectral length-fair solve of docs/MATH.md
//!   section 7.2 with its refinement checks: `q` in section 4's
//!   normalisation, `residual` on the check grid, `grid` (points per axis
//!   of the accepted solution), `check_grid`, `q_change`, `tail`, `min_j`.
//!   No certified solution: exit 1, naming `--fairness time`.
//! * `--fairness time`: the transport of docs/MATH.md section 7.1 and the
//!   speed profile of the time-fair curve: `efficiency` (mean / max speed),
//!   `mean_speed`, `max_speed`, `min_speed`, the tables' `cells` and
//!   `residual` (interpolation error of the density).

use crate::args::{
    budget_arg, direction_arg, fair_curve_error, parse_space, DirectionArg, FairnessArg, SolverArg,
};
use crate::output::write_json;
use crate::CliError;
use ldcurves::fair::{fairness_summary, with_joints, SummaryError, SummaryOptions};
use ldcurves::metric::{Embedding, Metric, Space, SpaceVisitor, UrdfArm};
use std::io::Write;

/// Arguments of `ldc fairness`.
#[derive(Debug, clap::Args)]
pub struct FairnessArgs {
    /// The space, e.g. `torus:a=2,b=1` (see `ldc spaces`).
    #[arg(long, value_parser = parse_space)]
    pub space: Space,
    /// Direction, comma-separated, one non-zero component per dimension
    /// (default: the space's default direction).
    #[arg(long, allow_hyphen_values = true)]
    pub alpha: Option<String>,
    /// Built-in direction family instead of `--alpha`.
    #[arg(long, value_enum, conflicts_with = "alpha")]
    pub direction: Option<DirectionArg>,
    /// Number of intervals of the `h` table (and of the grid of Q statistics per axis).
    #[arg(long, default_value_t = 100)]
    pub grid: usize,
    /// Length-fair (default) or time-fair (transport, docs/MATH.md 7.1).
    #[arg(long, value_enum, default_value = "length")]
    pub fairness: FairnessArg,
    /// The length-fair solver: auto (one-coordinate when the metric depends
    /// on one coordinate, spectral otherwise), one-coordinate or spectral.
    #[arg(long, value_enum, default_value = "auto")]
    pub solver: SolverArg,
    /// Points per axis of the first spectral grid (the accepted solution is
    /// on twice this grid; default 64 for a metric that depends on one
    /// coordinate, 32 for several).
    #[arg(long, value_name = "N")]
    pub spectral_grid: Option<usize>,
    /// Time budget in seconds of the spectral solve or the transport
    /// tables (default `inf`: no limit). When it runs out: exit 1, nothing
    /// on stdout.
    #[arg(long, default_value_t = f64::INFINITY)]
    pub budget: f64,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: FairFormat,
}

/// Output formats of `ldc fairness`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FairFormat {
    /// One JSON object.
    Json,
}

/// Run `ldc fairness`.
pub fn run(args: FairnessArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let arm = match &args.space {
        Space::Urdf(a) => Some(a.clone()),
        _ => None,
    };
    args.space
        .visit(Report {
            args: &args,
            arm: arm.as_ref(),
            out,
        })
        .map_err(|e| CliError::usage(format!("--space {}: {e}", args.space)))?
}

/// The visitor of [`run`]: the report of the typed space.
struct Report<'a> {
    args: &'a FairnessArgs,
    /// The arm of a `urdf:FILE` space (its joints go into the report).
    arm: Option<&'a UrdfArm>,
    out: &'a mut dyn Write,
}

impl SpaceVisitor for Report<'_> {
    type Output = Result<(), CliError>;

    fn metric<M, const D: usize, const E: usize>(self, space: M) -> Self::Output
    where
        M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static,
    {
        report::<M, D>(self.args, space, self.arm, self.out)
    }

    fn rolled(self) -> Self::Output {
        Err(CliError::usage(
            "--space cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        ))
    }
}

fn report<M: Metric<D> + Clone + Sync, const D: usize>(
    args: &FairnessArgs,
    metric: M,
    arm: Option<&UrdfArm>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let a = direction_arg::<D>(args.alpha.as_deref(), args.direction)?
        .map_or_else(|| metric.default_direction(), |d| *d.vector());
    let opts = SummaryOptions {
        grid: args.grid,
        fairness: args.fairness.into(),
        solver: args.solver.into(),
        spectral_grid: args.spectral_grid,
        budget: budget_arg(args.budget)?,
    };
    let report = fairness_summary(&metric, &a, &opts).map_err(|e| match e {
        e @ SummaryError::Grid(_) => CliError::usage(format!("--grid: {e}")),
        e @ SummaryError::SpectralGrid(_) => CliError::usage(format!("--spectral-grid: {e}")),
        e @ SummaryError::Direction { .. } => CliError::usage(format!("--alpha: {e}")),
        e @ SummaryError::Solver(_) => CliError::usage(format!("--solver: {e}")),
        SummaryError::Curve(e) => fair_curve_error(e),
        e if e.stopped() => CliError::failure(format!("{e}; raise --budget")),
        e @ (SummaryError::Spectral(_) | SummaryError::Solve(_) | SummaryError::Speed(_)) => {
            CliError::failure(e.to_string())
        }
    })?;
    match arm {
        Some(a) => write_json(out, &with_joints(report, a)),
        None => write_json(out, &report),
    }
}
