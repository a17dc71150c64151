//! `ldc discrepancy`: discrepancy of a point set or a polyline read from a
//! file (the [`crate::input`] reader: CSV, TSV, whitespace or `.npy`, `-` for
//! standard input).
//!
//! With `--as polyline`, consecutive rows are joined by segments, except
//! where two consecutive rows have the same `s` (the `ldc curve --polyline`
//! convention for a jump that no segment joins).
//!
//! Output (`--format json`): `{"measure", "n", "d", "value", "lower",
//! "upper", "exact", "squared"}`; `n` is the number of data rows read (for
//! a polyline, `segments` adds the number of segments); `lower == upper ==
//! value` when exact; otherwise `value` is `lower`, the value of the best
//! box found (one rule, [`ldcurves::discrepancy::Bounds::value`]: never a
//! number no box attains); `upper` is a proven bound (the heuristic's is
//! the trivial 1).
//! Star and extreme add `"method"` (the algorithm that ran).
//!
//! `--measure star` on points (the L-infinity star discrepancy, paper eq. 1)
//! takes `--method exact|bounds|heuristic|auto` and adds `"method"` (the one
//! that ran) and `"box"` (the attaining box: `corner`, `kind` open/closed,
//! `count`, `volume`, `local`).
//!
//! The L2 family (`--measure l2-star|centered|wrap-around|mixture|
//! unanchored|symmetric|periodic`, `--alpha 2|4|6` for periodic; see
//! docs/qmc.md) adds `"method"` (the algorithm that ran) and takes
//! `--weights g1,...,gd` (product weights; with `--order-weights`, POD
//! weights; then `"weights"` is printed), `--exact` (the double sum summed
//! exactly), `--prefix` (adds `"prefix"`: the value of every prefix of the
//! rows) and `--block I,J --blocks B --partial-out P` (only the exact
//! partial of one block pair, for a scheduler; `ldc combine` merges them:
//! [`combine`]).
//!
//! `--measure dispersion` on points (the covering radius: the largest
//! distance from a point of the cube to the nearest point; exact in 1D and
//! 2D, certified bounds to `--gap`, default 0.001, beyond) adds `"method"`
//! and `"point"` (a point of the cube at distance `lower` from the set).
//!
//! `--domain grid:FILE` measures a path on a floor plan instead, relative
//! to its free area (`--as polyline`, `--measure star|extreme`, the path in
//! map coordinates; see [`domain`]).
//!
//! `--budget SECONDS` bounds the computation. Where bounds exist (star on
//! points, star and extreme on polylines) an expired budget is not an
//! error: the bounds reached are printed with `"exact": false` and
//! `"stopped": "time"`, exit status 0, for points and polylines alike (one
//! library rule, [`ldcurves::discrepancy::Bounds`]). The L2 family and the
//! ergodic metric have no bounds to print: their cost is estimated first
//! (`l2_cost_estimate`, `ergodic_cost_estimate`) and a run whose estimate
//! exceeds the budget is refused up front (one line on stderr naming the
//! estimate, `--budget` and `--threads`; exit 1, nothing on stdout).

pub mod combine;
mod dispatch;
pub mod domain;
pub mod l2;
mod report;

use crate::args::{budget_arg, par_arg, DomainArg, DomainArgs};
use crate::input::{read_table, HeaderArg};
use crate::output::write_json;
use crate::progress::Progress;
use crate::CliError;
use std::io::Write;
use std::path::PathBuf;

/// How to read the rows of the input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum InputKind {
    /// Each row is a point.
    Points,
    /// Rows are the vertices of a polyline.
    Polyline,
}

/// Which discrepancy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Measure {
    /// Star discrepancy (anchored boxes `[0, r]`).
    Star,
    /// Extreme discrepancy (any box), polylines.
    Extreme,
    /// Warnock's L2-star (points).
    L2Star,
    /// Centered L2 discrepancy (points).
    Centered,
    /// Wrap-around L2 discrepancy (points).
    WrapAround,
    /// Mixture L2 discrepancy (points).
    Mixture,
    /// Morokoff-Caflisch unanchored L2 discrepancy (points; scipy-style name "L2").
    Unanchored,
    /// Hickernell's symmetric L2 discrepancy (points; "S2").
    Symmetric,
    /// The periodic kernel P_alpha of lattice rules (points; `--alpha` 2, 4, 6).
    Periodic,
    /// Mathew-Mezic ergodic metric (points or polylines).
    Ergodic,
    /// Dispersion (covering radius) of points: exact in 1D and 2D, certified bounds to `--gap` (default 0.001) beyond.
    Dispersion,
}

impl Measure {
    /// The name used on the command line and in the JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Measure::Star => "star",
            Measure::Extreme => "extreme",
            Measure::L2Star => "l2-star",
            Measure::Centered => "centered",
            Measure::WrapAround => "wrap-around",
            Measure::Mixture => "mixture",
            Measure::Unanchored => "unanchored",
            Measure::Symmetric => "symmetric",
            Measure::Periodic => "periodic",
            Measure::Ergodic => "ergodic",
            Measure::Dispersion => "dispersion",
        }
    }
}

/// Which form of an L2-type value to print.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Form {
    /// As `scipy.stats.qmc.discrepancy` returns it (CD, WD, MD squared; L2-star root); ergodic squared.
    Scipy,
    /// The square `D^2` (`Phi^2` for ergodic).
    Squared,
    /// The root `D` (`Phi` for ergodic).
    Root,
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One JSON object.
    Json,
}

/// `--method` of `--measure star` on points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StarMethodArg {
    /// Exact (the 2D sweep, the DEM decomposition in d >= 3).
    Exact,
    /// Certified bracketing bounds to `--gap`.
    Bounds,
    /// Threshold-accepting lower bound.
    Heuristic,
    /// Exact when its estimated cost fits `--budget`, else bounds.
    Auto,
}

/// Arguments of `ldc discrepancy`.
#[derive(Debug, clap::Args)]
pub struct DiscrepancyArgs {
    /// Input file: CSV, TSV, whitespace-delimited text or `.npy`; `-` reads standard input.
    #[arg(long)]
    pub input: PathBuf,
    /// Whether the first row of a text file is a header (auto: unless it is all numbers).
    #[arg(long, value_enum, default_value = "auto")]
    pub header: HeaderArg,
    /// Read rows as points or as polyline vertices.
    #[arg(long = "as", value_enum, default_value = "points")]
    pub kind: InputKind,
    /// The discrepancy to compute.
    #[arg(long, value_enum)]
    pub measure: Measure,
    /// Requested gap `upper - lower` of certified bounds (star bounds on points, curves in d >= 3; 2D curves are exact).
    #[arg(long)]
    pub gap: Option<f64>,
    /// Threads (1 = sequential; default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Squared or root form of L2-type values and the ergodic metric.
    #[arg(long, value_enum, default_value = "scipy")]
    pub form: Form,
    /// Modes per axis of the ergodic metric (`k_i in 0..modes`).
    #[arg(long, default_value_t = 10)]
    pub modes: usize,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: Format,
    /// Algorithm of `--measure star` on points.
    #[arg(long, value_enum, default_value = "auto")]
    pub method: StarMethodArg,
    /// Time budget in seconds for the whole command, reading included
    /// (default 60; `inf` for none). Star and extreme print the bounds
    /// reached when it runs out (`"exact": false`, exit 0); the L2 family
    /// and ergodic are refused up front (exit 1) when their estimated cost
    /// exceeds it.
    #[arg(long, default_value_t = 60.0)]
    pub budget: f64,
    /// Seed of the heuristic lower bound (`--measure star`).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Smoothness of `--measure periodic`: 2, 4 or 6 (default 2).
    #[arg(long)]
    pub alpha: Option<u32>,
    /// Coordinate weights of an L2 kernel, one per coordinate, comma-separated
    /// (product weights; with `--order-weights`, POD weights).
    #[arg(long)]
    pub weights: Option<String>,
    /// POD order weights `Gamma_1,...,Gamma_d` (with `--weights`).
    #[arg(long)]
    pub order_weights: Option<String>,
    /// Sum the L2 double sum exactly (the bits of any split into block partials).
    #[arg(long)]
    pub exact: bool,
    /// Also print the value of every prefix `x_1..x_k` (`"prefix"`, one pass, exact sums).
    #[arg(long)]
    pub prefix: bool,
    /// Compute only the exact partial of blocks `I,J` (`0 <= I <= J < B`) of the
    /// points split into `--blocks B` contiguous blocks; `ldc combine` merges them.
    #[arg(long, value_name = "I,J")]
    pub block: Option<String>,
    /// Number of blocks of `--block`.
    #[arg(long, value_name = "B")]
    pub blocks: Option<usize>,
    /// Where `--block` writes its partial (JSON).
    #[arg(long, value_name = "P")]
    pub partial_out: Option<PathBuf>,
    /// The domain: the unit cube, or a floor plan.
    #[command(flatten)]
    pub domain: DomainArgs,
}

/// Run `ldc discrepancy`.
pub fn run(
    args: DiscrepancyArgs,
    show_progress: bool,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    if let Some(g) = args.gap
        && !(g > 0.0 && g.is_finite())
    {
        return Err(CliError::usage(format!(
            "--gap {g}: must be a finite number > 0"
        )));
    }
    let par = par_arg(args.threads)?;
    let budget = budget_arg(args.budget)?;
    if let DomainArg::Grid(file) = &args.domain.domain {
        return domain::run(&args, file, par, &budget, show_progress, out);
    }
    if args.domain.cell.size.is_some() || args.domain.cell.inflate.is_some() {
        return Err(CliError::usage(
            "--cell: the cell size belongs to a floor plan; use it with --domain grid:FILE",
        ));
    }
    let meter = budget.start();
    let progress = Progress::timer(show_progress, budget.time_limit(), args.measure.name());
    let table = read_table(&args.input, args.header, &meter)?;
    if let Some(block) = &args.block {
        let v = dispatch::partial(&args, table, block, par)?;
        progress.finish();
        return write_json(out, &v);
    }
    if args.blocks.is_some() || args.partial_out.is_some() {
        return Err(CliError::usage(
            "--blocks and --partial-out belong to --block I,J (one block pair's partial)",
        ));
    }
    let report = match args.kind {
        InputKind::Points => dispatch::points(&args, table, par, &meter)?,
        InputKind::Polyline => dispatch::polyline(&args, &table, par, &meter)?,
    };
    progress.finish();
    match args.format {
        Format::Json => write_json(out, &report),
    }
}
