//! `ldc curve` on the spaces other than the cube: fair (or `--naive`)
//! curves sampled at equal Riemannian arc-length steps.

use super::{columns, tick, CurveArgs, Rows, MAX_ROWS};
use crate::args::{direction_arg, start_arg};
use crate::output::{object, open_out, RowWriter};
use crate::progress::Progress;
use crate::CliError;
use ldcurves::cube::{Direction, DirectionFamily};
use ldcurves::fair::{FairCurve, FairCurveError, RolledCurve};
use ldcurves::metric::{Embedding, Metric, Space};
use nalgebra::SVector;
use serde_json::json;
use std::io::Write;

/// Run `ldc curve` for a non-cube space.
pub fn run(
    args: &CurveArgs,
    space: Space,
    rows: Rows,
    progress: &Progress,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    if args.class.is_some() || args.rules.is_some() {
        return Err(CliError::usage(format!(
            "--class/--rules: the boundary rules of {} are fixed by the space ({}); they apply to the cube only",
            args.space,
            space.info().boundary
        )));
    }
    if matches!(rows, Rows::Polyline) {
        return Err(CliError::usage(format!(
            "--polyline: only the cube's curves are polylines; use --step or --samples for {}",
            args.space
        )));
    }
    match space {
        Space::Cube { .. } => Err(CliError::usage("--space: cube is handled by the cube path")),
        Space::Annulus(s) => {
            space_curve::<_, 2, 2>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::Torus(s) => {
            space_curve::<_, 2, 3>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::SphereZone(s) => {
            space_curve::<_, 2, 3>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::So3Zone(s) => {
            space_curve::<_, 3, 9>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::Arm2(s) => {
            space_curve::<_, 2, 2>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::Arm3(s) => {
            space_curve::<_, 3, 2>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::Terrain(s) => {
            space_curve::<_, 2, 3>(args, s, s.default_direction(), rows, progress, out)
        }
        Space::CubeSurface => surface_curve(args, rows, progress, out),
    }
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
                length * k as f64 / (n - 1) as f64
            }
        }))),
        Rows::Polyline => Err(CliError::usage("--polyline is only for the cube")),
    }
}

fn space_curve<M, const D: usize, const E: usize>(
    args: &CurveArgs,
    space: M,
    default_direction: SVector<f64, D>,
    rows: Rows,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError>
where
    M: Metric<D> + Embedding<D, E> + Clone,
{
    let alpha = direction_arg::<D>(args.alpha.as_deref(), args.direction)?
        .map_or(default_direction, |d| *d.vector());
    let mut builder = FairCurve::builder(space.clone())
        .direction(alpha)
        .naive(args.naive);
    if let Some(start) = start_arg::<D>(args.start.as_deref())? {
        builder = builder.start(start);
    }
    let curve = builder.build().map_err(|e| match e {
        FairCurveError::SeveralCoordinates { .. } => CliError::usage(format!("--space: {e}")),
        e => CliError::usage(format!("--alpha: {e}")),
    })?;
    let a = *curve.cube_curve().direction().vector();
    let rules: Vec<&str> = space.boundaries().iter().map(|t| t.name()).collect();
    let mut meta = object([
        ("space", json!(args.space.to_string())),
        ("d", json!(D)),
        ("m", json!(E)),
        ("rules", json!(rules)),
        ("alpha", json!(a.as_slice())),
        ("length", json!(args.length)),
        ("naive", json!(args.naive)),
    ]);
    if let Some(r) = curve.reparam() {
        meta.insert("axis".into(), json!(r.axis()));
        meta.insert("q".into(), json!(r.q()));
    }
    // the last row is computed first: a failure leaves stdout empty
    curve
        .params(args.length)
        .map_err(|e| CliError::failure(format!("sampling at s = {}: {e}", args.length)))?;
    let lengths = row_lengths(rows, args.length)?;
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(D, E), meta)?;
    let mut row = vec![0.0; 1 + D + E];
    for (k, r) in (0u64..).zip(lengths) {
        tick(progress, k, r, args.length);
        let (p, x): (SVector<f64, D>, SVector<f64, E>) = curve
            .point(r)
            .map_err(|e| CliError::failure(format!("sampling: {e}")))?;
        row[0] = r;
        row[1..=D].copy_from_slice(p.as_slice());
        row[1 + D..].copy_from_slice(x.as_slice());
        w.row(&row)?;
    }
    w.finish()?;
    Ok(())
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
