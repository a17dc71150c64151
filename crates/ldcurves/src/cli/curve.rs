//! `ldc curve`: samples at equal arc-length steps, or the exact polyline.
//!
//! CSV columns, in order: `s` (arc length from the start), `p1..pd` (the
//! point in normalised parameters `[0,1]^d`), `x1..xm` (the point embedded;
//! for the cube `m = d` and `x = p`). With `--polyline`, rows are the start,
//! every wall event and the end; where a wrapping axis jumps, two rows with
//! the same `s` (exit point, then re-entry point) mark a jump that no
//! segment joins.

use super::output::{json_string, open_out, Format, RowWriter};
use super::spec::{parse_list, SpaceSpec};
use super::CliError;
use ldc_cube::{Boundary, Class, CubeCurve, Direction, DirectionFamily, Segment};
use nalgebra::SVector;
use std::io::Write;
use std::path::PathBuf;

/// Largest cube dimension the command line dispatches to.
pub const MAX_CLI_DIM: usize = 16;

/// Arguments of `ldc curve`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("what").required(true).args(["step", "samples", "polyline"])))]
pub struct CurveArgs {
    /// The space, e.g. `cube:d=3` (see `ldc spaces`).
    #[arg(long, default_value = "cube:d=2")]
    pub space: SpaceSpec,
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
    /// Start point in `[0,1]^d`, comma-separated (default: the origin).
    #[arg(long)]
    pub start: Option<String>,
    /// Curve length (arc length).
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

/// `--direction` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DirectionArg {
    /// `(1, phi^-1, ..., phi^-(d-1))`, phi the generalised golden ratio.
    Golden,
    /// Square roots of the first d primes.
    SqrtPrimes,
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

impl CurveArgs {
    /// The requested rows, validated.
    pub fn rows(&self) -> Result<Rows, CliError> {
        if !(self.length.is_finite() && self.length >= 0.0) {
            return Err(CliError::usage(format!(
                "--length: {} is not valid (a finite arc length >= 0)",
                self.length
            )));
        }
        if let Some(ds) = self.step {
            if !(ds.is_finite() && ds > 0.0) {
                return Err(CliError::usage(format!(
                    "--step: {ds} is not valid (a finite arc-length step > 0)"
                )));
            }
            return Ok(Rows::Step(ds));
        }
        if let Some(n) = self.samples {
            if n < 2 {
                return Err(CliError::usage(format!(
                    "--samples: {n} is not valid (at least 2: both ends are included)"
                )));
            }
            return Ok(Rows::Samples(n));
        }
        Ok(Rows::Polyline)
    }
}

/// Run `ldc curve`.
pub fn run(args: CurveArgs, out: &mut dyn Write) -> Result<(), CliError> {
    match args.space.name.as_str() {
        "cube" => run_cube(&args, out),
        other => Err(CliError::usage(format!(
            "--space: unknown space `{other}` (see `ldc spaces`; built in: cube)"
        ))),
    }
}

fn run_cube(args: &CurveArgs, out: &mut dyn Write) -> Result<(), CliError> {
    args.space.check_keys(&["d"])?;
    let d = args.space.usize_or("d", 2, 1..=MAX_CLI_DIM)?;
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match d {
                $($n => cube_curve::<$n>(args, out),)*
                _ => Err(CliError::usage(format!("--space: d = {d} is not supported (1 to {MAX_CLI_DIM})"))),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
}

/// Build the cube curve the arguments describe.
pub fn build_cube_curve<const D: usize>(args: &CurveArgs) -> Result<CubeCurve<D>, CliError> {
    let rules: [Boundary; D] = if let Some(r) = &args.rules {
        let parts: Vec<&str> = r.split(',').collect();
        if parts.len() != D {
            return Err(CliError::usage(format!(
                "--rules: expected {D} comma-separated rules (one per axis), got {}",
                parts.len()
            )));
        }
        let mut rules = [Boundary::Wrap; D];
        for (i, p) in parts.iter().enumerate() {
            rules[i] = Boundary::parse(p).ok_or_else(|| {
                CliError::usage(format!(
                    "--rules: `{p}` (axis {}) is not a rule (valid: wrap, reflect)",
                    i + 1
                ))
            })?;
        }
        rules
    } else {
        let class = match args.class.unwrap_or(ClassArg::A) {
            ClassArg::A => Class::A,
            ClassArg::B => Class::B,
            ClassArg::C => Class::C,
        };
        class
            .rules::<D>()
            .map_err(|e| CliError::usage(format!("--class: {e}")))?
    };
    let dir = match (&args.alpha, args.direction) {
        (Some(a), _) => {
            let v = parse_list("--alpha", a, D)?;
            Direction::<D>::from_slice(&v).map_err(|e| CliError::usage(format!("--alpha: {e}")))?
        }
        (None, Some(DirectionArg::SqrtPrimes)) => Direction::family(DirectionFamily::SqrtPrimes),
        (None, _) => Direction::family(DirectionFamily::Golden),
    };
    let mut curve =
        CubeCurve::new(dir, rules).map_err(|e| CliError::usage(format!("--space: {e}")))?;
    if let Some(s) = &args.start {
        let v = parse_list("--start", s, D)?;
        curve = curve
            .with_start(SVector::from_column_slice(&v))
            .map_err(|e| CliError::usage(format!("--start: {e}")))?;
    }
    Ok(curve)
}

/// Column names `s, p1..pd, x1..xm`.
pub fn columns(d: usize, m: usize) -> Vec<String> {
    let mut c = vec!["s".to_string()];
    c.extend((1..=d).map(|i| format!("p{i}")));
    c.extend((1..=m).map(|i| format!("x{i}")));
    c
}

fn cube_curve<const D: usize>(args: &CurveArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let rows = args.rows()?;
    let curve = build_cube_curve::<D>(args)?;
    let u = curve.direction().vector();
    let meta = vec![
        ("space".to_string(), json_string(&args.space.text)),
        ("d".to_string(), D.to_string()),
        ("m".to_string(), D.to_string()),
        (
            "rules".to_string(),
            format!(
                "[{}]",
                curve
                    .rules()
                    .iter()
                    .map(|r| json_string(match r {
                        Boundary::Wrap => "wrap",
                        Boundary::Reflect => "reflect",
                    }))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
        (
            "alpha".to_string(),
            format!(
                "[{}]",
                u.iter()
                    .map(|v| format!("{v:?}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
        ("length".to_string(), format!("{:?}", args.length)),
    ];
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(D, D), meta)?;
    let mut row = vec![0.0; 1 + 2 * D];
    let mut put = |w: &mut RowWriter, s: f64, p: &SVector<f64, D>| -> std::io::Result<()> {
        row[0] = s;
        for i in 0..D {
            row[1 + i] = p[i];
            row[1 + D + i] = p[i];
        }
        w.row(&row)
    };
    match rows {
        Rows::Step(ds) => {
            let it = curve
                .samples(ds, args.length)
                .map_err(|e| CliError::usage(format!("--step: {e}")))?;
            for (s, p) in it {
                put(&mut w, s, &p)?;
            }
        }
        Rows::Samples(n) => {
            let it = curve
                .samples_n(args.length, n)
                .map_err(|e| CliError::usage(format!("--samples: {e}")))?;
            for (s, p) in it {
                put(&mut w, s, &p)?;
            }
        }
        Rows::Polyline => {
            let mut prev: Option<Segment<D>> = None;
            for seg in curve
                .polyline(args.length)
                .map_err(|e| CliError::usage(format!("--length: {e}")))?
            {
                match &prev {
                    None => put(&mut w, seg.s0, &seg.a)?,
                    Some(p) if p.b != seg.a => put(&mut w, seg.s0, &seg.a)?,
                    Some(_) => {}
                }
                put(&mut w, seg.s1, &seg.b)?;
                prev = Some(seg);
            }
        }
    }
    w.finish()?;
    Ok(())
}
