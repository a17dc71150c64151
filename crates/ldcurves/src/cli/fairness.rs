//! `ldc fairness`: Q of eq. 27 for a direction, its statistics over the
//! naive parametrisation, the solved reparametrisation `h` and the
//! feasibility limit, as JSON.

use super::curve::DirectionArg;
use super::output::json_number;
use super::space_curve::{direction_arg, parse_space};
use super::spec::SpaceSpec;
use super::CliError;
use ldc_fair::{feasibility, q_stats, FairError, Reparam, SolveOptions};
use ldc_metric::{BuiltIn, Euclidean, Metric, Space, Topology};
use nalgebra::SVector;
use std::io::Write;

/// Arguments of `ldc fairness`.
#[derive(Debug, clap::Args)]
pub struct FairnessArgs {
    /// The space, e.g. `torus:a=2,b=1` (see `ldc spaces`).
    #[arg(long)]
    pub space: SpaceSpec,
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
    if args.grid == 0 || args.grid > 100_000 {
        return Err(CliError::usage(format!(
            "--grid: {} is not valid (1 to 100000 intervals)",
            args.grid
        )));
    }
    let space = parse_space(&args.space)?;
    match space {
        Space::Cube { d } => {
            macro_rules! dispatch {
                ($($n:literal)*) => {
                    match d {
                        $($n => report::<_, $n>(&args, Euclidean::<$n>::new([Topology::Periodic; $n]), None, out),)*
                        _ => Err(CliError::usage(format!("--space: d = {d} is not supported"))),
                    }
                };
            }
            dispatch!(1 2 3 4 5 6 7 8)
        }
        Space::Annulus(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::Torus(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::SphereZone(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::So3Zone(s) => report::<_, 3>(&args, s, Some(s.default_direction()), out),
        Space::Arm2(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::CubeSurface => Err(CliError::usage(
            "--space cube-surface: the faces are flat and the curve is drawn by rolling, so there is no reparametrisation (Q is constant)",
        )),
    }
}

fn report<M: Metric<D> + Clone, const D: usize>(
    args: &FairnessArgs,
    metric: M,
    default: Option<SVector<f64, D>>,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let a = direction_arg::<D>(&args.alpha, args.direction)?
        .or(default)
        .unwrap_or_else(|| *ldc_cube::Direction::<D>::golden().vector());
    // Q-statistics grid: (n + 1)^D points, capped for D = 3.
    let n_stats = if D >= 3 {
        args.grid.min(64)
    } else {
        args.grid.min(1000)
    };
    let stats =
        q_stats(&metric, &a, n_stats).map_err(|e| CliError::usage(format!("--alpha: {e}")))?;
    let feas = feasibility(&metric, &a).map_err(|e| CliError::usage(format!("--alpha: {e}")))?;
    let r = match Reparam::solve(&metric, &a, &SolveOptions::default()) {
        Ok(r) => r,
        Err(e @ FairError::Infeasible { .. }) => {
            return Err(CliError::usage(format!("--alpha: {e}")))
        }
        Err(e) => return Err(CliError::failure(format!("solving: {e}"))),
    };
    let fine = r.residual_on(10 * args.grid.max(200));
    let h: Vec<String> = (0..=args.grid)
        .map(|i| {
            let w = i as f64 / args.grid as f64;
            format!("[{}, {}]", json_number(w), json_number(r.h(w)))
        })
        .collect();
    let alpha: Vec<String> = a.iter().map(|v| json_number(*v)).collect();
    writeln!(
        out,
        "{{\"space\": {}, \"alpha\": [{}], \"axis\": {}, \"q\": {}, \"q_min\": {}, \"w_qmin\": {}, \"max_feasible_ratio\": {}, \"sheared\": {}, \"residual\": {}, \"naive_q_ratio\": {}, \"naive_q_min\": {}, \"naive_q_max\": {}, \"h\": [{}]}}",
        super::output::json_string(&metric.describe()),
        alpha.join(", "),
        r.axis(),
        json_number(r.q()),
        json_number(r.q_min()),
        json_number(feas.w_qmin),
        json_number(feas.max_ratio),
        feas.shear,
        json_number(fine.max(r.residual())),
        json_number(stats.ratio),
        json_number(stats.min),
        json_number(stats.max),
        h.join(", ")
    )?;
    Ok(())
}
