//! `ldc curve`: samples at equal arc-length steps, or the exact polyline.
//!
//! CSV columns, in order: `s` (arc length from the start), `p1..pd` (the
//! point in normalised parameters `[0,1]^d`), `x1..xm` (the point embedded;
//! for the cube `m = d` and `x = p`). With `--polyline`, rows are the start,
//! every wall event and the end; where a wrapping axis jumps, two rows with
//! the same `s` (exit point, then re-entry point) mark a jump that no
//! segment joins.
//!
//! Other spaces (`ldc spaces`): rows at equal steps of *Riemannian* arc
//! length on the space, `p` the original normalised parameters (after the
//! fair reparametrisation is undone), `x` the embedding; `--naive` skips the
//! reparametrisation. The cube surface adds a `face` column after `x3` and
//! its `p1, p2` are the point in that face's own coordinates.
//!
//! A floor plan (`--space grid:FILE`, see [`grid`]): the billiard in its
//! free space, `x` in map coordinates and `p` normalised to the map's
//! bounding box; `--polyline` gives the wall-to-wall segments.
//!
//! `--fairness time` (docs/MATH.md section 7.1): the time-fair curve
//! `u(t) = T(y(t))`, `T` the transport of the volume density (or of
//! `--density FILE` on the cube), rows at equal *time*
//! `t = 0, DT, 2 DT, ...` with columns `t, s, p1..pd, x1..xm` (`t` the
//! time, `s` the Riemannian arc length so far). `--fairness length` (the
//! default) on a metric that depends on several coordinates uses the
//! spectral solver (section 7.2); when it certifies no solution the
//! command fails (exit 1) and names `--fairness time`.
//!
//! Everything (the space, the direction, the number of rows) is validated
//! before the first row is written, so an error leaves stdout empty.

mod cube;
pub mod density;
pub mod grid;
mod space;

use crate::args::{parse_space_arg, CellArg, DirectionArg, FairnessArg, SolverArg, SpaceArg};
use crate::output::Format;
use crate::progress::Progress;
use crate::CliError;
use ldcurves::cube::{check_length, MAX_ARC_LENGTH};
use ldcurves::metric::Space;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `ldc curve`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("what").required(true).args(["step", "samples", "polyline"])))]
pub struct CurveArgs {
    /// The space, e.g. `cube:d=3` (see `ldc spaces`), or a floor plan
    /// `grid:FILE` (a text grid, `.pgm` image or ROS map `.yaml`).
    #[arg(long, default_value = "cube:d=2", value_parser = parse_space_arg)]
    pub space: SpaceArg,
    /// The cell size of a `grid:` map.
    #[command(flatten)]
    pub cell: CellArg,
    /// Curve class in the cube: a (all axes wrap), b (axis 2 reflects), c (all reflect).
    #[arg(long, value_enum, conflicts_with = "rules")]
    pub class: Option<ClassArg>,
    /// Boundary rule per axis, comma-separated: wrap or reflect (e.g. `wrap,reflect,wrap`).
    #[arg(long)]
    pub rules: Option<String>,
    /// Direction, comma-separated, one non-zero component per dimension.
    #[arg(long, conflicts_with = "direction", allow_hyphen_values = true)]
    pub alpha: Option<String>,
    /// Built-in direction family (default: golden).
    #[arg(long, value_enum)]
    pub direction: Option<DirectionArg>,
    /// Start point in `[0,1]^d`, comma-separated (default: the origin); on a
    /// `grid:` map in map coordinates (default: the centre of the free cell
    /// nearest the lower-left corner).
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<String>,
    /// Curve length (arc length, 0 to 2^50).
    #[arg(long)]
    pub length: f64,
    /// Rows at `s = 0, DS, 2 DS, ...` up to the length.
    #[arg(long, value_name = "DS")]
    pub step: Option<f64>,
    /// N rows equally spaced in arc length, both ends included.
    #[arg(long, value_name = "N")]
    pub samples: Option<u64>,
    /// The exact polyline: the start, every wall event, the end.
    #[arg(long)]
    pub polyline: bool,
    /// No fairness reparametrisation (spaces other than the cube): the
    /// cube curve drawn straight in the original parameters.
    #[arg(long)]
    pub naive: bool,
    /// Length-fair (rows at equal Riemannian arc length, the default) or
    /// time-fair (rows at equal time, by transport; docs/MATH.md 7.1).
    #[arg(long, value_enum)]
    pub fairness: Option<FairnessArg>,
    /// The length-fair solver: auto, one-coordinate or spectral.
    #[arg(long, value_enum, default_value = "auto")]
    pub solver: SolverArg,
    /// Points per axis of the first spectral grid (the accepted solution is
    /// on twice this grid; default 64 for a metric that depends on one
    /// coordinate, 32 for several), as for `ldc fairness`.
    #[arg(long, value_name = "N")]
    pub spectral_grid: Option<usize>,
    /// A target density on the cube (`--space cube:d=D`): CSV with header
    /// `p1..pd,density`, the cell centres of a regular grid (any order),
    /// piecewise constant; time-fair coverage of it.
    #[arg(long, value_name = "FILE")]
    pub density: Option<PathBuf>,
    /// On a floor plan (`grid:FILE`): `rooms` (the default on grids) cuts
    /// free space into rooms joined by doors and drives a billiard in each
    /// on a repeated depth-first tour whose visits track the rooms' areas;
    /// `billiard` is the one billiard of the whole plan.
    #[arg(long, value_enum)]
    pub schedule: Option<grid::ScheduleArg>,
    /// Time budget in seconds of the fair curve: its solve (the spectral
    /// solve or the transport tables) and the lengths its sampling
    /// accumulates (default `inf`: no limit). When it runs out: exit 1;
    /// nothing on stdout if it ran out before the last row (which is
    /// computed first), the rows so far otherwise.
    #[arg(long, default_value_t = f64::INFINITY)]
    pub budget: f64,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
    /// Write to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `--class` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ClassArg {
    /// Every axis wraps.
    A,
    /// Axis 2 reflects, the others wrap.
    B,
    /// Every axis reflects.
    C,
}

/// What rows to produce.
#[derive(Clone, Copy, Debug)]
pub enum Rows {
    /// Equal arc-length steps.
    Step(f64),
    /// N equally spaced rows.
    Samples(u64),
    /// The exact polyline.
    Polyline,
}

/// Most rows a sampled curve may have (the count is checked before any
/// output is written).
pub const MAX_ROWS: f64 = 1e12;

impl CurveArgs {
    /// The requested rows, validated.
    pub fn rows(&self) -> Result<Rows, CliError> {
        // the cube's own rule (every space's curve is drawn by one)
        check_length(self.length).map_err(|_| {
            CliError::usage(format!(
                "--length: {} is not valid (a finite arc length from 0 to 2^50 = {MAX_ARC_LENGTH:e}: positions lose accuracy beyond)",
                self.length
            ))
        })?;
        if let Some(ds) = self.step {
            if !(ds.is_finite() && ds > 0.0) {
                return Err(CliError::usage(format!(
                    "--step: {ds} is not valid (a finite arc-length step > 0)"
                )));
            }
            if self.length / ds > MAX_ROWS {
                return Err(CliError::usage(format!(
                    "--step {ds} with --length {} gives more than {MAX_ROWS:e} rows (use a larger step or a shorter length)",
                    self.length
                )));
            }
            return Ok(Rows::Step(ds));
        }
        if let Some(n) = self.samples {
            if n < 2 || n as f64 > MAX_ROWS {
                return Err(CliError::usage(format!(
                    "--samples: {n} is not valid (2 to {MAX_ROWS:e}: both ends are included)"
                )));
            }
            return Ok(Rows::Samples(n));
        }
        Ok(Rows::Polyline)
    }
}

/// Rows between two updates of the progress bar.
const PROGRESS_EVERY: u64 = 1 << 16;

/// Update `progress` now and then while writing row `k` at arc length `s`.
#[inline]
fn tick(progress: &Progress, k: u64, s: f64, length: f64) {
    if k.is_multiple_of(PROGRESS_EVERY) {
        progress.set_fraction(s / length);
    }
}

/// Column names `s, p1..pd, x1..xm`.
pub fn columns(d: usize, m: usize) -> Vec<String> {
    columns_from(vec!["s".to_string()], d, m)
}

/// Column names `t, s, p1..pd, x1..xm` of a time-fair curve.
pub fn time_columns(d: usize, m: usize) -> Vec<String> {
    columns_from(vec!["t".to_string(), "s".to_string()], d, m)
}

fn columns_from(mut c: Vec<String>, d: usize, m: usize) -> Vec<String> {
    c.extend((1..=d).map(|i| format!("p{i}")));
    c.extend((1..=m).map(|i| format!("x{i}")));
    c
}

/// Run `ldc curve`.
pub fn run(args: CurveArgs, show_progress: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let rows = args.rows()?;
    if (args.cell.size.is_some() || args.cell.inflate.is_some() || args.schedule.is_some())
        && !matches!(args.space, SpaceArg::Grid(_))
    {
        return Err(CliError::usage(
            "--cell/--inflate/--schedule belong to a floor plan; use them with --space grid:FILE",
        ));
    }
    if args.direction == Some(DirectionArg::Auto) && !matches!(args.space, SpaceArg::Grid(_)) {
        return Err(CliError::usage(
            "--direction auto: a slope matched to the rooms of a floor plan; use it with --space grid:FILE (elsewhere golden or sqrt-primes)",
        ));
    }
    let time_fair = args.fairness == Some(FairnessArg::Time) || args.density.is_some();
    if args.density.is_some() && !matches!(args.space, SpaceArg::Metric(Space::Cube { .. })) {
        return Err(CliError::usage(format!(
            "--density: a target density is given on the cube (--space cube:d=D), not on {}",
            args.space
        )));
    }
    if args.density.is_some() && args.fairness == Some(FairnessArg::Length) {
        return Err(CliError::usage(
            "--density makes a time-fair curve: leave out --fairness length (or give --fairness time)",
        ));
    }
    let progress = Progress::fraction(show_progress && args.length > 0.0, "writing the curve");
    let r = match &args.space {
        SpaceArg::Grid(_) if time_fair => Err(CliError::usage(
            "--fairness time: a floor plan's billiard is already uniform in time (unit speed); leave it out for grid:FILE",
        )),
        SpaceArg::Grid(file) => grid::run(&args, file, rows, &progress, out),
        SpaceArg::Metric(Space::Cube { d }) if !time_fair => {
            cube::run(&args, *d, rows, &progress, out)
        }
        SpaceArg::Metric(s) => space::run(&args, s, rows, &progress, out),
    };
    progress.finish();
    r
}
