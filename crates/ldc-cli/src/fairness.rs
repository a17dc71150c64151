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
    budget_arg, direction_vec, fair_curve_error, parse_space, DirectionArg, FairnessArg, SolverArg,
};
use crate::output::write_json;
use crate::CliError;
use ldcurves::dynamic::{any_fairness_summary, AnyFairError};
use ldcurves::fair::{with_joints, SummaryError, SummaryOptions};
use ldcurves::metric::Space;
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

/// Run `ldc fairness`: the facade's summary of the space
/// ([`any_fairness_summary`]), with the joints of a `urdf:FILE` arm.
pub fn run(args: FairnessArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if matches!(args.space, Space::CubeSurface(_)) {
        return Err(CliError::usage(
            "--space cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        ));
    }
    let d = args.space.dim();
    let a = direction_vec(args.alpha.as_deref(), args.direction, d)?;
    let opts = SummaryOptions {
        grid: args.grid,
        fairness: args.fairness.into(),
        solver: args.solver.into(),
        spectral_grid: args.spectral_grid,
        budget: budget_arg(args.budget)?,
    };
    let report = any_fairness_summary(&args.space, a.as_deref(), &opts).map_err(|e| match e {
        AnyFairError::Summary(e) => summary_error(*e),
        AnyFairError::Curve(e) => fair_curve_error(*e),
        e @ AnyFairError::Direction(_) => CliError::usage(format!("--alpha: {e}")),
        e => CliError::usage(format!("--space {}: {e}", args.space)),
    })?;
    match &args.space {
        Space::Urdf(arm) => write_json(out, &with_joints(report, arm)),
        _ => write_json(out, &report),
    }
}

/// A summary error in the options' terms.
fn summary_error(e: SummaryError) -> CliError {
    match e {
        e @ SummaryError::Grid(_) => CliError::usage(format!("--grid: {e}")),
        e @ SummaryError::SpectralGrid(_) => CliError::usage(format!("--spectral-grid: {e}")),
        e @ SummaryError::Direction { .. } => CliError::usage(format!("--alpha: {e}")),
        e @ SummaryError::Solver(_) => CliError::usage(format!("--solver: {e}")),
        SummaryError::Curve(e) => fair_curve_error(e),
        e if e.stopped() => CliError::failure(format!("{e}; raise --budget")),
        e @ (SummaryError::Spectral(_) | SummaryError::Solve(_) | SummaryError::Speed(_)) => {
            CliError::failure(e.to_string())
        }
    }
}
