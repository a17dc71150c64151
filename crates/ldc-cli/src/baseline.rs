//! `ldc baseline`: classical coverage paths to compare the low-discrepancy
//! curves with (docs/MATH.md section 8), one `--pattern` each, in the
//! curve contract of `ldc curve`: rows `s, p1, p2, x1, x2` at the path's
//! vertices (`x` in map coordinates, `p` normalised to the domain's
//! bounding box; on `--domain unit` both are the point of the unit
//! square).
//!
//! * `boustrophedon`: free space cut into rectangles of free cells, each
//!   swept by passes at most `2R` apart from wall to wall, the rectangles
//!   visited nearest first and joined by shortest paths in free space
//!   (docs/MATH.md section 9; every free point is within `R` of the path).
//!   `--domain unit` is the unit square, a one-cell map.
//! * `spiral`: a square spiral inwards, rings `(1 + 1/sqrt 2) R` apart;
//! * `hilbert`: the generalised Hilbert curve through cells at most
//!   `sqrt 2 R` wide;
//! * `random-walk`: straight runs of exponential length (mean 0.1), uniform
//!   headings, reflecting at the walls, seeded by `--seed`;
//! * `smc`: Spectral Multiscale Coverage (Mathew and Mezic 2011) at unit
//!   speed, time step `R / 4`, 10 modes per axis;
//! * `random-bounce`: straight until an obstacle, then a new heading
//!   uniformly at random into free space, seeded by `--seed` (the cheapest
//!   vacuum robots); on floor plans and the unit square.
//!
//! The last four are `ldc_coverage`'s baselines (docs/coverage.md, section
//! Baselines, has their layout and why each planned one covers), on
//! `--domain unit` only; the random walk and SMC never end and need
//! `--length`.
//!
//! `--length L` keeps the first `L` of arc length (the last row
//! interpolated on its segment); a planned pattern shorter than `L` is
//! given whole, and a note on stderr says where it ends. JSON output (`--format json`) adds `pattern`, `domain`, `radius`,
//! `length`; for the boustrophedon also the plan: `sweep`, `plan_length`,
//! `join_length` (the part spent between rectangles), `rectangles`; for the
//! random walk the `seed`.

use crate::args::{DomainArg, DomainArgs};
use crate::coverage::load_domain;
use crate::curve::columns;
use crate::floor::{load_map, map_json};
use crate::output::{object, open_out, Format, RowWriter};
use crate::CliError;
use ldcurves::coverage::{baseline, BaselineError, BaselineOptions, Domain, Pattern};
use ldcurves::floor::{boustrophedon, CurvePoint, FloorMap, PlanError, PlanOptions, Sweep};
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;

/// `--pattern` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PatternArg {
    /// Lawnmower passes `2R` apart over a rectangle decomposition of free space.
    Boustrophedon,
    /// A square spiral inwards (unit square).
    Spiral,
    /// A generalised Hilbert curve through cells at most `sqrt 2 R` wide (unit square).
    Hilbert,
    /// Exponential runs, uniform headings, reflecting (unit square; needs --length).
    RandomWalk,
    /// Spectral Multiscale Coverage (unit square; needs --length).
    Smc,
    /// Straight until an obstacle, then a uniformly random heading into
    /// free space, seeded (floor plans and the unit square; needs --length).
    RandomBounce,
}

impl PatternArg {
    /// The library's pattern.
    pub fn pattern(self) -> Pattern {
        match self {
            PatternArg::Boustrophedon => Pattern::Boustrophedon,
            PatternArg::Spiral => Pattern::Spiral,
            PatternArg::Hilbert => Pattern::Hilbert,
            PatternArg::RandomWalk => Pattern::RandomWalk,
            PatternArg::Smc => Pattern::Smc,
            PatternArg::RandomBounce => Pattern::RandomBounce,
        }
    }

    /// The name used on the command line and in the JSON output.
    pub fn name(self) -> &'static str {
        self.pattern().name()
    }
}

/// `--sweep` values: the direction of the boustrophedon's passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SweepArg {
    /// Rectangles by rows, each swept along its longer side (fewer turns).
    Longest,
    /// Passes along x.
    Horizontal,
    /// Passes along y.
    Vertical,
}

impl SweepArg {
    fn sweep(self) -> Sweep {
        match self {
            SweepArg::Longest => Sweep::Longest,
            SweepArg::Horizontal => Sweep::Horizontal,
            SweepArg::Vertical => Sweep::Vertical,
        }
    }

    fn name(self) -> &'static str {
        match self {
            SweepArg::Longest => "longest",
            SweepArg::Horizontal => "horizontal",
            SweepArg::Vertical => "vertical",
        }
    }
}

/// Arguments of `ldc baseline`.
#[derive(Debug, clap::Args)]
pub struct BaselineArgs {
    /// The coverage pattern.
    #[arg(long, value_enum)]
    pub pattern: PatternArg,
    /// Where the path is planned.
    #[command(flatten)]
    pub domain: DomainArgs,
    /// Sensor radius R (map units): every free point is within R of the path.
    #[arg(long, value_name = "R")]
    pub radius: Option<f64>,
    /// Only the first L of arc length (default: the whole plan; required
    /// for the random walk and SMC).
    #[arg(long, value_name = "L")]
    pub length: Option<f64>,
    /// Seed of the random walk and the random bounce.
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// Direction of the boustrophedon's passes.
    #[arg(long, value_enum, default_value = "longest")]
    pub sweep: SweepArg,
    /// The vehicle's smallest turning radius (map units; boustrophedon
    /// only): when 2 x this exceeds the pass spacing, the passes of each
    /// rectangle are visited in a skip order whose consecutive passes are
    /// at least 2 x this apart, so that `ldc drive --turn-radius` can join
    /// them by U-turns (docs/missions.md, section 10).
    #[arg(long, value_name = "RHO")]
    pub turn_radius: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
    /// Write to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// The domain as a map: a floor plan, or the unit square as one free cell.
fn domain_map(d: &DomainArgs) -> Result<FloorMap, CliError> {
    match &d.domain {
        DomainArg::Grid(file) => load_map("--domain", file, d.cell),
        DomainArg::Unit => {
            if d.cell.size.is_some() || d.cell.inflate.is_some() {
                return Err(CliError::usage(
                    "--cell: the cell size belongs to a floor plan; use it with --domain grid:FILE",
                ));
            }
            FloorMap::new([0.0, 0.0], 1.0, 1, 1, vec![true])
                .map_err(|e| CliError::failure(format!("the unit square as a map: {e}")))
        }
    }
}

/// The points of a path up to arc length `length`, the last one
/// interpolated on its segment.
fn truncate(points: Vec<CurvePoint>, map: &FloorMap, length: f64) -> Vec<CurvePoint> {
    let mut out = Vec::with_capacity(points.len());
    for (k, &v) in points.iter().enumerate() {
        if v.s <= length {
            out.push(v);
            continue;
        }
        if let Some(a) = k.checked_sub(1).map(|i| points[i]) {
            let t = (length - a.s) / (v.s - a.s);
            let x = [
                a.x[0] + t * (v.x[0] - a.x[0]),
                a.x[1] + t * (v.x[1] - a.x[1]),
            ];
            out.push(CurvePoint {
                s: length,
                p: map.normalise(x),
                x,
            });
        }
        break;
    }
    out
}

/// The radius of `--radius`, validated.
fn radius_arg(args: &BaselineArgs) -> Result<f64, CliError> {
    let radius = args.radius.ok_or_else(|| {
        CliError::usage(format!(
            "--radius: the {} needs the sensor radius R it is planned for",
            args.pattern.name()
        ))
    })?;
    if !(radius.is_finite() && radius > 0.0) {
        return Err(CliError::usage(format!(
            "--radius {radius}: the sensor radius must be a finite number > 0"
        )));
    }
    Ok(radius)
}

/// Run `ldc baseline`.
pub fn run(args: BaselineArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    // the random bounce is planned for no radius
    let radius = match (args.pattern, args.radius) {
        (PatternArg::RandomBounce, None) => 1.0,
        _ => radius_arg(&args)?,
    };
    match args.pattern {
        PatternArg::Boustrophedon => run_boustrophedon(&args, radius, stdout),
        _ if args.turn_radius.is_some() => Err(CliError::usage(format!(
            "--turn-radius: the {} has no pass order to choose; only the boustrophedon takes a turning radius",
            args.pattern.name()
        ))),
        _ => run_pattern(&args, radius, stdout),
    }
}

/// The boustrophedon: `ldc-floor`'s plan on the map (the unit square as a
/// one-cell map).
fn run_boustrophedon(
    args: &BaselineArgs,
    radius: f64,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    let map = domain_map(&args.domain)?;
    let turn_radius = args.turn_radius.unwrap_or(0.0);
    let o = PlanOptions {
        radius,
        sweep: args.sweep.sweep(),
        turn_radius,
        ..PlanOptions::default()
    };
    let plan = boustrophedon(&map, &o).map_err(|e| match e {
        PlanError::Budget { .. } => CliError::failure(format!("the plan: {e}")),
        PlanError::TurnRadius { .. } => {
            CliError::usage(format!("--turn-radius {turn_radius}: {e}"))
        }
        e => CliError::usage(format!("--radius {radius}: {e}")),
    })?;
    let mut points: Vec<CurvePoint> = plan.curve_points(&map).collect();
    if let Some(l) = args.length {
        if !(l.is_finite() && l >= 0.0) {
            return Err(CliError::usage(format!(
                "--length {l}: give a finite length >= 0 (or leave --length out for the whole plan)"
            )));
        }
        if l > plan.length {
            eprintln!(
                "note: --length {l}: the plan ends at length {}; the whole plan is given",
                map.fmt_length(plan.length)
            );
        }
        points = truncate(points, &map, l);
    }
    let meta = object([
        ("pattern", json!(args.pattern.name())),
        ("domain", json!(args.domain.domain.to_string())),
        ("map", map_json(&map)),
        ("radius", json!(radius)),
        ("sweep", json!(args.sweep.name())),
        ("plan_length", json!(plan.length)),
        ("join_length", json!(plan.join_length)),
        ("rectangles", json!(plan.cells.len())),
        (
            "length",
            json!(args.length.unwrap_or(plan.length).min(plan.length)),
        ),
    ]);
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(2, 2), meta)?;
    for v in &points {
        w.row(&[v.s, v.p[0], v.p[1], v.x[0], v.x[1]])?;
    }
    w.finish()?;
    Ok(())
}

/// The `--length` of a pattern: required for the ones without a natural
/// end, `inf` (the natural end) otherwise.
fn length_arg(args: &BaselineArgs) -> Result<f64, CliError> {
    let p = args.pattern.pattern();
    match args.length {
        None if p.is_planned() => Ok(f64::INFINITY),
        None => Err(CliError::usage(format!(
            "--length: the {} has no natural end; give its arc length L",
            p.name()
        ))),
        Some(l) if l.is_finite() && l > 0.0 => Ok(l),
        Some(l) => Err(CliError::usage(format!(
            "--length {l}: give a finite arc length > 0"
        ))),
    }
}

/// The patterns of `ldc_coverage::baseline` (unit square).
fn run_pattern(args: &BaselineArgs, radius: f64, stdout: &mut dyn Write) -> Result<(), CliError> {
    let domain = load_domain(&args.domain)?;
    let length = length_arg(args)?;
    let o = BaselineOptions {
        radius,
        length,
        seed: args.seed,
        ..BaselineOptions::default()
    };
    let path = baseline(args.pattern.pattern(), &o, &domain).map_err(|e| match e {
        BaselineError::InvalidOption { name, .. } => CliError::usage(format!("--{name}: {e}")),
        BaselineError::UnsupportedDomain { .. } => CliError::usage(format!("--domain: {e}")),
        e => CliError::failure(e.to_string()),
    })?;
    if length.is_finite() && path.length() < length * (1.0 - 1e-12) {
        eprintln!(
            "note: --length {length}: the {} ends at length {}; the whole pattern is given",
            args.pattern.name(),
            path.length()
        );
    }
    let mut meta = object([
        ("pattern", json!(args.pattern.name())),
        ("domain", json!(args.domain.domain.to_string())),
        ("radius", json!(radius)),
        ("length", json!(path.length())),
    ]);
    if matches!(
        args.pattern,
        PatternArg::RandomWalk | PatternArg::RandomBounce
    ) {
        meta.insert("seed".into(), json!(args.seed));
    }
    if let Domain::Floor(m) = &domain {
        meta.insert("map".into(), map_json(m));
    }
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(2, 2), meta)?;
    for (&s, x) in path.s().iter().zip(path.points()) {
        // p normalised to the domain's bounding box, x in its coordinates
        let p = match &domain {
            Domain::Floor(m) => m.normalise(*x),
            _ => *x,
        };
        w.row(&[s, p[0], p[1], x[0], x[1]])?;
    }
    w.finish()?;
    Ok(())
}
