//! `ldc fairness`: Q of eq. 27 for a direction, its statistics over the
//! naive parametrisation, the solved reparametrisation `h` and the
//! feasibility limit, as JSON.

use crate::args::{direction_arg, parse_space, DirectionArg};
use crate::output::write_json;
use crate::CliError;
use ldcurves::fairness::{feasibility, q_stats, FairError, Reparam, SolveOptions};
use ldcurves::metric::{Boundary, Euclidean, Metric, Space, MAX_CUBE_DIM};
use nalgebra::SVector;
use serde::Serialize;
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
    match args.space {
        Space::Cube { d } => {
            macro_rules! dispatch {
                ($($n:literal)*) => {
                    match d {
                        $($n => report::<_, $n>(&args, Euclidean::<$n>::new([Boundary::Wrap; $n]), None, out),)*
                        _ => Err(CliError::usage(format!("--space cube:d={d}: the fairness report supports d = 1 to {MAX_CUBE_DIM}"))),
                    }
                };
            }
            dispatch!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
        }
        Space::Annulus(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::Torus(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::SphereZone(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::So3Zone(s) => report::<_, 3>(&args, s, Some(s.default_direction()), out),
        Space::Arm2(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
        Space::Arm3(s) => report::<_, 3>(&args, s, Some(s.default_direction()), out),
        Space::Terrain(s) => report::<_, 2>(&args, s, Some(s.default_direction()), out),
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
    let a = direction_arg::<D>(args.alpha.as_deref(), args.direction)?
        .map(|d| *d.vector())
        .or(default)
        .unwrap_or_else(|| *ldcurves::cube::Direction::<D>::golden().vector());
    // Q-statistics grid: (n + 1)^D points, capped for D >= 3 and within
    // q_stats's limit of 5e7 points.
    let fit = (5e7_f64.powf(1.0 / D as f64).floor() as usize).saturating_sub(1);
    let n_stats = if D >= 3 {
        args.grid.min(64)
    } else {
        args.grid.min(1000)
    }
    .min(fit)
    .max(1);
    let stats =
        q_stats(&metric, &a, n_stats).map_err(|e| CliError::usage(format!("--alpha: {e}")))?;
    let feas = feasibility(&metric, &a).map_err(|e| match e {
        FairError::NotOneCoordinate { .. } => CliError::usage(format!("--space: {e}")),
        e => CliError::usage(format!("--alpha: {e}")),
    })?;
    let r = match Reparam::solve(&metric, &a, &SolveOptions::default()) {
        Ok(r) => r,
        Err(e @ FairError::Infeasible { .. }) => {
            return Err(CliError::usage(format!("--alpha: {e}")))
        }
        Err(e) => return Err(CliError::failure(format!("solving: {e}"))),
    };
    let fine = r.residual_on(10 * args.grid.max(200));
    let h: Vec<[f64; 2]> = (0..=args.grid)
        .map(|i| {
            let w = i as f64 / args.grid as f64;
            [w, r.h(w)]
        })
        .collect();
    let report = FairnessReport {
        space: metric.describe(),
        alpha: a.as_slice().to_vec(),
        axis: r.axis(),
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
    };
    write_json(out, &report)
}

/// What `ldc fairness --format json` prints.
#[derive(Debug, Serialize)]
struct FairnessReport {
    space: String,
    alpha: Vec<f64>,
    axis: usize,
    q: f64,
    q_min: f64,
    w_qmin: f64,
    max_feasible_ratio: f64,
    sheared: bool,
    residual: f64,
    naive_q_ratio: f64,
    naive_q_min: f64,
    naive_q_max: f64,
    /// `[w, h(w)]` on the grid.
    h: Vec<[f64; 2]>,
}
