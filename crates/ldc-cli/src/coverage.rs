//! `ldc coverage`: how well a path covers a flat domain with a sensor of
//! radius `R` (docs/MATH.md section 8; the measures and their accuracy are
//! in docs/coverage.md): the footprint coverage `P` at normalised lengths
//! `tau = 2 R L / |Omega|`, the expected detection length of a uniform
//! target, the fraction never detected, the cover length, the ergodic
//! metric, the turns and the turning angle.
//!
//! The path is a file in the curve contract (`s, p1, p2, x1, x2`, as `ldc
//! curve --polyline` and `ldc baseline` write it; a repeated `s` is a jump
//! that no segment joins), read by [`crate::input`]: on `--domain unit` the
//! columns `p1, p2` (the point of the unit square), on `--domain grid:FILE`
//! the map coordinates `x1, x2`. Without an `s` column the rows are one
//! continuous polyline. Every vertex and segment must lie in the domain;
//! an error names the file, line and column at fault (exit 2).
//!
//! Output (`--format json`, the default): one object `{"length", "radius",
//! "area", "coverage": [{"tau", "length", "fraction", "share_error"}, ...],
//! "expected_detection_length", "uncovered", "cover_length", "ergodic",
//! "turns", "turning_angle"}` (`cover_length` is `null` when the path never
//! covers the domain, `ergodic` is `null` on floor plans, `share_error` is
//! the worst cell's time-share error at the stop on floor plans, `null` on
//! the square). On floor plans (and on the square with `--unknown-radius`)
//! the scenarios of docs/coverage.md follow: `"interrupted": {"horizon",
//! "mean_coverage", "worst_share_error"}` (a stop uniform in `[0, L]`) and
//! `"unknown_radius": [{"radius", "fraction"}, ...]` (true radii `F R`,
//! default `F = 0.5, 0.2`). `--format csv` writes the `coverage` rows
//! (`tau,length,fraction`, and `share_error` on plans) after `#` comment
//! lines `# key = value` with the other fields (the reader of
//! [`crate::input`] and `numpy.loadtxt` skip them).
//!
//! A timed path (a `t` column, as `ldc drive` writes it with limits) is
//! also measured against time (docs/missions.md section 8): the report
//! gains `"time"` (the total) and `"coverage_by_time": [{"time", "length",
//! "fraction"}, ...]` at the times of `--time LIST` (default: 20 evenly
//! spaced); in CSV they are `# coverage_by_time = ...` comment lines.

use crate::args::{DomainArg, DomainArgs};
use crate::floor::load_map;
use crate::input::{read_table_as, Coords, HeaderArg, Table};
use crate::output::{open_out, write_json, Format, RowWriter};
use crate::CliError;
use ldcurves::coverage::{
    coverage, coverage_by_time, scenario_fractions, scenarios, CoverageError, CoverageOptions,
    CoverageReport, Domain, Path, PathError, ReportWithScenarios, Timing,
};
use ldcurves::Budget;
use serde_json::{Map, Value};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `ldc coverage`.
#[derive(Debug, clap::Args)]
pub struct CoverageArgs {
    /// The path in the curve contract (`s, p1, p2, x1, x2`; a repeated `s`
    /// is a jump); `-` reads standard input.
    #[arg(long)]
    pub input: PathBuf,
    /// Whether the first row of a text file is a header (auto: unless it is all numbers).
    #[arg(long, value_enum, default_value = "auto")]
    pub header: HeaderArg,
    /// Sensor radius R (domain units).
    #[arg(long, value_name = "R")]
    pub radius: f64,
    /// Normalised lengths `tau = 2 R L / |Omega|` at which to report the
    /// coverage, comma-separated (default: 20 evenly spaced up to the
    /// measured length's).
    #[arg(long, value_name = "LIST")]
    pub tau: Option<String>,
    /// Times at which to report the coverage of a timed path (a `t`
    /// column), comma-separated (default: 20 evenly spaced).
    #[arg(long, value_name = "LIST")]
    pub time: Option<String>,
    /// Measure only the first L of arc length.
    #[arg(long, value_name = "L")]
    pub length: Option<f64>,
    /// Modes per axis of the ergodic metric.
    #[arg(long, value_name = "K", default_value_t = 10)]
    pub modes: usize,
    /// The unknown-radius scenario: the coverage at the whole length with
    /// true sensor radii `F R` for these fractions `F` in (0, 1],
    /// comma-separated (default on floor plans: 0.5,0.2; one more raster
    /// pass each)
    #[arg(long, value_name = "LIST")]
    pub unknown_radius: Option<String>,
    /// Where the path lives.
    #[command(flatten)]
    pub domain: DomainArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: Format,
    /// Write to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `--domain` as a coverage domain: the unit square or a floor plan.
pub fn load_domain(d: &DomainArgs) -> Result<Domain, CliError> {
    match &d.domain {
        DomainArg::Grid(file) => Ok(Domain::Floor(load_map("--domain", file, d.cell)?)),
        DomainArg::Unit => {
            if d.cell.size.is_some() || d.cell.inflate.is_some() {
                return Err(CliError::usage(
                    "--cell: the cell size belongs to a floor plan; use it with --domain grid:FILE",
                ));
            }
            Ok(Domain::UnitSquare)
        }
    }
}

/// `--unknown-radius`: fractions of the sensor radius in (0, 1].
fn parse_fractions(text: &str) -> Result<Vec<f64>, CliError> {
    let f = parse_nonnegative(
        "--unknown-radius",
        text,
        "fractions of --radius in (0, 1], e.g. 0.5,0.2",
    )?;
    if let Some(&bad) = f.iter().find(|&&x| !(x > 0.0 && x <= 1.0)) {
        return Err(CliError::usage(format!(
            "--unknown-radius: {bad} is not a fraction of --radius in (0, 1] (e.g. 0.5,0.2)"
        )));
    }
    Ok(f)
}

/// `--tau LIST`: comma-separated finite numbers >= 0.
fn parse_taus(text: &str) -> Result<Vec<f64>, CliError> {
    parse_nonnegative(
        "--tau",
        text,
        "normalised lengths 2 R L / |Omega|, e.g. 0.5,1,2",
    )
}

/// `ARG LIST`: comma-separated finite numbers >= 0 (`what` they are).
fn parse_nonnegative(arg: &str, text: &str, what: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|t| match t.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
            _ => Err(CliError::usage(format!(
                "{arg}: `{}` in `{text}` is not a finite number >= 0 (give {what})",
                t.trim()
            ))),
        })
        .collect()
}

/// The file position of a library error about the rows of `t` (the
/// library's 0-based row and column replaced by the file's line and column).
fn path_error(t: &Table, e: PathError) -> CliError {
    // PathError columns: 0 = s, 1 = x, 2 = y
    let at = |row: usize, column: usize| match column {
        0 => t.locate_s(row),
        c => t.locate(row, c - 1),
    };
    let msg = match e {
        PathError::NonFinite { row, column, value } => format!(
            "{}: non-finite value {value} (arc lengths and coordinates must be finite)",
            at(row, column)
        ),
        PathError::Outside {
            row,
            column,
            x,
            y,
            domain,
        } => format!(
            "{}: the point ({x}, {y}) is outside the domain {domain} (every vertex of the path must lie in it)",
            at(row, column)
        ),
        PathError::SegmentOutside { row, domain, .. } => format!(
            "{}: the segment from line {} to this one leaves the domain {domain} (it crosses an occupied cell; every segment must stay in free space)",
            at(row + 1, 1),
            t.line_of(row)
        ),
        PathError::Decreasing {
            row,
            previous,
            value,
        } => format!(
            "{}: s = {value} is smaller than the previous row's {previous} (s must not decrease; a repeated s marks a jump)",
            at(row, 0)
        ),
        e => format!("{}: {e}", t.source),
    };
    CliError::usage(msg)
}

/// Read the path of `--input`: the coordinate columns of the domain, `s`
/// if present (else the cumulative chord length, no jumps).
fn read_path(args: &CoverageArgs, domain: &Domain) -> Result<(Table, Path), CliError> {
    let coords = match domain {
        Domain::Floor(_) => Coords::Embedded,
        _ => Coords::Normalised,
    };
    let t = read_table_as(
        &args.input,
        args.header,
        coords,
        &Budget::unlimited().start(),
    )?;
    if t.d != 2 {
        return Err(CliError::usage(format!(
            "{}: {} coordinate columns; a path in a flat domain needs two (p1, p2 on --domain unit, x1, x2 on a floor plan)",
            t.source, t.d
        )));
    }
    if t.n() < 2 {
        return Err(CliError::usage(format!(
            "{}: {} data row: a path needs at least two rows (its vertices)",
            t.source,
            t.n()
        )));
    }
    let s = t.s.clone().unwrap_or_else(|| chord_lengths(&t.data));
    let path = Path::from_table(&s, &t.data, 2).map_err(|e| path_error(&t, e))?;
    path.check_inside(domain).map_err(|e| path_error(&t, e))?;
    Ok((t, path))
}

/// Cumulative chord lengths of row-major 2D points.
fn chord_lengths(xy: &[f64]) -> Vec<f64> {
    let mut s = Vec::with_capacity(xy.len() / 2);
    let mut acc = 0.0;
    for (k, p) in xy.chunks_exact(2).enumerate() {
        if k > 0 {
            acc += (p[0] - xy[2 * k - 2]).hypot(p[1] - xy[2 * k - 1]);
        }
        s.push(acc);
    }
    s
}

/// A library error as a command-line error: bad options are usage errors
/// (exit 2), a budget or thread pool that fails is a failure (exit 1).
fn coverage_error(e: CoverageError, t: &Table) -> CliError {
    match e {
        CoverageError::Path(p) => path_error(t, p),
        CoverageError::InvalidOption { name, .. } => {
            let arg = match name {
                "radius" => "--radius",
                "length" => "--length",
                "time" => "--time",
                "tau" => "--tau",
                _ => "--modes",
            };
            CliError::usage(format!("{arg}: {e}"))
        }
        CoverageError::TauBeyondEnd { .. } => CliError::usage(format!("--tau: {e}")),
        CoverageError::TooManyPixels { .. } => CliError::usage(format!("--radius: {e}")),
        CoverageError::Ergodic(_) => CliError::usage(format!("--modes: {e}")),
        CoverageError::Budget { .. } | CoverageError::Par(_) => CliError::failure(e.to_string()),
    }
}

/// Run `ldc coverage`.
pub fn run(args: CoverageArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let domain = load_domain(&args.domain)?;
    let taus = args.tau.as_deref().map(parse_taus).transpose()?;
    if !(args.radius.is_finite() && args.radius > 0.0) {
        return Err(CliError::usage(format!(
            "--radius {}: the sensor radius must be a finite number > 0",
            args.radius
        )));
    }
    let (table, path) = read_path(&args, &domain)?;
    let o = CoverageOptions {
        radius: args.radius,
        taus: taus.unwrap_or_default(),
        length: args.length,
        modes: args.modes,
        ..CoverageOptions::default()
    };
    let (rep, by_time) = match table.column("t") {
        None if args.time.is_some() => {
            return Err(CliError::usage(format!(
                "--time: {} has no t column (a timed path, as `ldc drive --vmax V --amax A --alat B` writes it)",
                table.source
            )));
        }
        None => (
            coverage(&path, &domain, &o).map_err(|e| coverage_error(e, &table))?,
            None,
        ),
        Some(t) => {
            let times = args
                .time
                .as_deref()
                .map(|x| parse_nonnegative("--time", x, "times in seconds, e.g. 10,20,60"))
                .transpose()?;
            let times = times.unwrap_or_default();
            let s = table
                .s
                .clone()
                .unwrap_or_else(|| chord_lengths(&table.data));
            let timing = Timing {
                t,
                s: &s,
                v: table.column("v"),
            };
            let (rep, pts) = coverage_by_time(&path, &domain, &timing, &times, &o)
                .map_err(|e| coverage_error(e, &table))?;
            (rep, Some((timing.total(), pts)))
        }
    };
    let given = args
        .unknown_radius
        .as_deref()
        .map(parse_fractions)
        .transpose()?;
    let scen = scenario_fractions(&domain, given)
        .map(|f| {
            scenarios(&path, &domain, &o, &rep, &f).map_err(|e| match e {
                // the raster of a true radius, not of --radius
                e @ CoverageError::TooManyPixels { .. } => {
                    CliError::usage(format!("--unknown-radius: {e}"))
                }
                e => coverage_error(e, &table),
            })
        })
        .transpose()?;
    let mut value = serde_json::to_value(ReportWithScenarios {
        report: &rep,
        scenarios: scen.as_ref(),
    })?;
    if let (Some((total, pts)), Value::Object(m)) = (&by_time, &mut value) {
        m.insert("time".into(), serde_json::json!(total));
        m.insert("coverage_by_time".into(), serde_json::to_value(pts)?);
    }
    let mut out = open_out(args.out.as_deref(), stdout)?;
    match args.format {
        Format::Json => write_json(&mut *out, &value)?,
        Format::Csv => write_csv(&mut *out, &value, &rep)?,
    }
    out.flush()?;
    Ok(())
}

/// `# key = value` lines with the scalar fields, then the coverage rows.
fn write_csv(out: &mut dyn Write, value: &Value, rep: &CoverageReport) -> Result<(), CliError> {
    let Value::Object(fields) = value else {
        return Err(CliError::failure("internal: the report is not an object"));
    };
    for (k, v) in fields.iter().filter(|(k, _)| *k != "coverage") {
        writeln!(out, "# {k} = {v}")?;
    }
    // the share error on floor plans (where every stop has one)
    let shares = rep.coverage.iter().all(|c| c.share_error.is_some()) && !rep.coverage.is_empty();
    let mut columns: Vec<String> = ["tau", "length", "fraction"].map(String::from).into();
    if shares {
        columns.push("share_error".into());
    }
    let mut w = RowWriter::begin(out, Format::Csv, &columns, Map::new())?;
    for c in &rep.coverage {
        let mut row = vec![c.tau, c.length, c.fraction];
        row.extend(c.share_error.filter(|_| shares));
        w.row(&row)?;
    }
    w.finish()?;
    Ok(())
}
