//! `ldc curve` on the spaces other than the cube: fair (or `--naive`)
//! curves sampled at equal Riemannian arc-length steps.

use super::{columns, tick, time_columns, CurveArgs, Rows, MAX_ROWS};
use crate::args::{
    budget_arg, direction_arg, direction_vec, fair_curve_error, start_arg, start_vec,
};
use crate::output::{object, open_out, RowWriter};
use crate::progress::Progress;
use crate::CliError;
use ldcurves::cube::{Direction, DirectionFamily};
use ldcurves::dynamic::{AnyFairCurve, AnyFairError, AnyFairOptions};
use ldcurves::fair::{FairCurveError, Fairness, RolledCurve};
use ldcurves::metric::{Boundary, Space};
use serde_json::json;
use std::io::Write;

/// Run `ldc curve` for a space of the catalogue other than the cube's
/// polylines: a fair (or `--naive`) curve of a metric space, the time-fair
/// curve of a cube (`--fairness time` or `--density FILE`: the transport
/// of the uniform density, the identity, or of the target density, with
/// the cube's boundary rules), or the rolled cube surface.
pub fn run(
    args: &CurveArgs,
    space: &Space,
    rows: Rows,
    progress: &Progress,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let cube = matches!(space, Space::Cube { .. });
    if !cube && (args.class.is_some() || args.rules.is_some()) {
        return Err(CliError::usage(format!(
            "--class/--rules: the boundary rules of {} are fixed by the space ({}); they apply to the cube only",
            args.space,
            space.info().boundary
        )));
    }
    if matches!(rows, Rows::Polyline) {
        return Err(CliError::usage(if cube {
            "--polyline: a time-fair curve is not a polyline; use --step or --samples".to_string()
        } else {
            format!(
                "--polyline: only the cube's curves are polylines; use --step or --samples for {}",
                args.space
            )
        }));
    }
    if matches!(space, Space::CubeSurface(_)) {
        if args.fairness.is_some() {
            return Err(CliError::usage(
                "--fairness: the cube surface is flat on every face and drawn by rolling, so its curve is length- and time-fair at once; leave --fairness out",
            ));
        }
        return surface_curve(args, rows, progress, out);
    }
    let cube_rules = match space {
        Space::Cube { d } => Some(super::cube::rules_arg(args, *d)?),
        _ => None,
    };
    space_curve(args, space, cube_rules, rows, progress, out)
}

/// Arc lengths of the rows.
fn row_lengths(rows: Rows, length: f64) -> Result<Box<dyn Iterator<Item = f64>>, CliError> {
    match rows {
        Rows::Step(ds) => {
            let n = (length / ds).floor();
            if n > MAX_ROWS {
                return Err(CliError::usage(format!(
                    "--step: {ds} gives more than 1e12 rows for length {length}"
                )));
            }
            let n = n as u64;
            Ok(Box::new((0..=n).map(move |k| k as f64 * ds)))
        }
        Rows::Samples(n) => Ok(Box::new((0..n).map(move |k| {
            if k + 1 == n {
                length
            } else {
                length * (k as f64 / (n - 1) as f64)
            }
        }))),
        Rows::Polyline => Err(CliError::usage("--polyline is only for the cube")),
    }
}

/// The fair (or naive) curve of a metric space, through the facade's
/// run-time curve ([`AnyFairCurve`]: the one place a space's type meets the
/// fair-curve machinery).
fn space_curve(
    args: &CurveArgs,
    space: &Space,
    cube_rules: Option<Vec<Boundary>>,
    rows: Rows,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    let d = space.dim();
    let fairness = match (args.fairness, &args.density) {
        (_, Some(_)) => Fairness::Time,
        (f, None) => f.unwrap_or_default().into(),
    };
    let density = match &args.density {
        Some(file) => Some(super::density::read(file, d)?),
        None => None,
    };
    let opts = AnyFairOptions {
        direction: direction_vec(args.alpha.as_deref(), args.direction, d)?,
        start: start_vec(args.start.as_deref(), d)?,
        naive: args.naive,
        fairness,
        solver: args.solver.into(),
        spectral_grid: args.spectral_grid,
        density,
        cube_rules,
        budget: budget_arg(args.budget)?,
    };
    let curve = AnyFairCurve::of_space(space, &opts).map_err(|e| match e {
        AnyFairError::Curve(e) => fair_curve_error(*e),
        e @ AnyFairError::Direction(_) => CliError::usage(format!("--alpha: {e}")),
        e => CliError::usage(format!("--space {}: {e}", args.space)),
    })?;
    let e = curve.embed_dim();
    let rules: Vec<&str> = curve.boundaries().iter().map(|t| t.name()).collect();
    let mut meta = object([
        ("space", json!(args.space.to_string())),
        ("d", json!(d)),
        ("m", json!(e)),
        ("rules", json!(rules)),
        ("alpha", json!(curve.direction())),
        ("length", json!(args.length)),
        ("naive", json!(args.naive)),
        ("fairness", json!(fairness.name())),
        ("solver", json!(curve.solver_name())),
    ]);
    if let Some((axis, q)) = curve.axis_q() {
        meta.insert("axis".into(), json!(axis));
        meta.insert("q".into(), json!(q));
    }
    // the last row is computed first: a failure leaves stdout empty
    curve
        .params(args.length)
        .map_err(|e| sampling_error(&format!("sampling at {}", args.length), e))?;
    let time = fairness == Fairness::Time;
    let cols = if time {
        time_columns(d, e)
    } else {
        columns(d, e)
    };
    let lengths = row_lengths(rows, args.length)?;
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &cols, meta)?;
    let first = usize::from(time);
    let mut row = vec![0.0; 1 + first + d + e];
    for (k, sample) in (0u64..).zip(curve.samples_at(lengths)) {
        let sample = sample.map_err(|e| sampling_error("sampling", e))?;
        let r = if time { sample.t } else { sample.s };
        tick(progress, k, r, args.length);
        if time {
            row[0] = sample.t;
        }
        row[first] = sample.s;
        row[first + 1..=first + d].copy_from_slice(&sample.p);
        row[first + 1 + d..].copy_from_slice(&sample.x);
        w.row(&row)?;
    }
    w.finish()?;
    Ok(())
}

/// A failed sample: the budget (`--budget`, the whole call) or the length.
fn sampling_error(at: &str, e: FairCurveError) -> CliError {
    match e {
        e if e.stopped() => CliError::failure(format!("{at}: {e}; raise --budget")),
        e @ FairCurveError::Cube(_) => CliError::usage(format!("--length: {e}")),
        e => CliError::failure(format!("{at}: {e}")),
    }
}

fn surface_curve(
    args: &CurveArgs,
    rows: Rows,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    let alpha = direction_arg::<2>(args.alpha.as_deref(), args.direction)?
        .unwrap_or_else(|| Direction::<2>::family(DirectionFamily::Golden));
    let alpha = *alpha.vector();
    let start = start_arg::<2>(args.start.as_deref())?.unwrap_or_default();
    let start = [start[0], start[1]];
    let mut curve = RolledCurve::builder()
        .direction([alpha[0], alpha[1]])
        .start(start)
        .build()
        .map_err(|e| CliError::usage(format!("--start/--alpha: {e}")))?;
    let meta = object([
        ("space", json!(args.space.to_string())),
        ("d", json!(2)),
        ("m", json!(3)),
        ("alpha", json!(alpha.as_slice())),
        ("length", json!(args.length)),
    ]);
    let mut cols = columns(2, 3);
    cols.push("face".to_string());
    let lengths = row_lengths(rows, args.length)?;
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &cols, meta)?;
    for (k, r) in (0u64..).zip(lengths) {
        tick(progress, k, r, args.length);
        let p = curve
            .next_point(r)
            .map_err(|e| CliError::failure(format!("rolling: {e}")))?;
        let row = [
            r,
            p.face_coords[0],
            p.face_coords[1],
            p.point[0],
            p.point[1],
            p.point[2],
            p.face as f64,
        ];
        w.row(&row)?;
    }
    w.finish()?;
    Ok(())
}
