//! `ldc curve` on the spaces other than the cube: fair (or `--naive`)
//! curves sampled at equal Riemannian arc-length steps.

use super::curve::{columns, CurveArgs, DirectionArg, Rows};
use super::output::{json_number, json_string, open_out, RowWriter};
use super::spec::{parse_list, SpaceSpec};
use super::CliError;
use crate::fair::{FairCurve, RolledCurve};
use ldc_cube::{Direction, DirectionFamily};
use ldc_metric::{BuiltIn, Space};
use nalgebra::SVector;
use std::io::Write;

/// Parse and validate a built-in space from `--space`.
pub fn parse_space(spec: &SpaceSpec) -> Result<Space, CliError> {
    spec.text
        .parse::<Space>()
        .map_err(|e| CliError::usage(format!("--space: {e}")))
}

/// `--alpha` (or `--direction`) for a space of dimension `D`, if given.
pub fn direction_arg<const D: usize>(
    alpha: &Option<String>,
    family: Option<DirectionArg>,
) -> Result<Option<SVector<f64, D>>, CliError> {
    Ok(match (alpha, family) {
        (Some(a), _) => {
            let v = parse_list("--alpha", a, D)?;
            let d = Direction::<D>::from_slice(&v)
                .map_err(|e| CliError::usage(format!("--alpha: {e}")))?;
            Some(*d.vector())
        }
        (None, Some(DirectionArg::Golden)) => {
            Some(*Direction::<D>::family(DirectionFamily::Golden).vector())
        }
        (None, Some(DirectionArg::SqrtPrimes)) => {
            Some(*Direction::<D>::family(DirectionFamily::SqrtPrimes).vector())
        }
        (None, None) => None,
    })
}

/// Run `ldc curve` for a non-cube space.
pub fn run(args: &CurveArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let space = parse_space(&args.space)?;
    if args.class.is_some() || args.rules.is_some() {
        return Err(CliError::usage(format!(
            "--class/--rules: the boundary rules of {} are fixed by the space ({}); they apply to the cube only",
            args.space.text,
            space.info().boundary
        )));
    }
    let rows = args.rows()?;
    if matches!(rows, Rows::Polyline) {
        return Err(CliError::usage(format!(
            "--polyline: only the cube's curves are polylines; use --step or --samples for {}",
            args.space.text
        )));
    }
    match space {
        Space::Cube { .. } => Err(CliError::usage("--space: cube is handled by the cube path")),
        Space::Annulus(s) => space_curve::<_, 2, 2>(args, s, rows, out),
        Space::Torus(s) => space_curve::<_, 2, 3>(args, s, rows, out),
        Space::SphereZone(s) => space_curve::<_, 2, 3>(args, s, rows, out),
        Space::So3Zone(s) => space_curve::<_, 3, 9>(args, s, rows, out),
        Space::Arm2(s) => space_curve::<_, 2, 2>(args, s, rows, out),
        Space::CubeSurface => surface_curve(args, rows, out),
    }
}

/// Arc lengths of the rows.
fn row_lengths(rows: Rows, length: f64) -> Result<Box<dyn Iterator<Item = f64>>, CliError> {
    match rows {
        Rows::Step(ds) => {
            let n = (length / ds).floor();
            if n > 1e12 {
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

fn vec_json(v: &[f64]) -> String {
    format!(
        "[{}]",
        v.iter()
            .map(|x| json_number(*x))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

fn space_curve<M, const D: usize, const E: usize>(
    args: &CurveArgs,
    space: M,
    rows: Rows,
    stdout: &mut dyn Write,
) -> Result<(), CliError>
where
    M: BuiltIn<D, E> + Clone,
{
    let alpha = direction_arg::<D>(&args.alpha, args.direction)?;
    let start = match &args.start {
        Some(s) => Some(SVector::<f64, D>::from_column_slice(&parse_list(
            "--start", s, D,
        )?)),
        None => None,
    };
    let curve = FairCurve::<M, D, E>::new(space.clone(), alpha, start, args.naive)
        .map_err(|e| CliError::usage(format!("--alpha: {e}")))?;
    let a = *curve.cube_curve().direction().vector();
    let mut meta = vec![
        ("space".to_string(), json_string(&args.space.text)),
        ("d".to_string(), D.to_string()),
        ("m".to_string(), E.to_string()),
        (
            "rules".to_string(),
            format!(
                "[{}]",
                space
                    .topology()
                    .iter()
                    .map(|t| json_string(t.rule_name()))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
        ("alpha".to_string(), vec_json(a.as_slice())),
        ("length".to_string(), json_number(args.length)),
        ("naive".to_string(), args.naive.to_string()),
    ];
    if let Some(r) = curve.reparam() {
        meta.push(("axis".to_string(), r.axis().to_string()));
        meta.push(("q".to_string(), json_number(r.q())));
    }
    let lengths = row_lengths(rows, args.length)?;
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(D, E), meta)?;
    let mut row = vec![0.0; 1 + D + E];
    for r in lengths {
        let (p, x) = curve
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

fn surface_curve(args: &CurveArgs, rows: Rows, stdout: &mut dyn Write) -> Result<(), CliError> {
    let alpha = direction_arg::<2>(&args.alpha, args.direction)?
        .unwrap_or_else(|| *Direction::<2>::family(DirectionFamily::Golden).vector());
    let start = match &args.start {
        Some(s) => {
            let v = parse_list("--start", s, 2)?;
            [v[0], v[1]]
        }
        None => [0.0, 0.0],
    };
    let mut curve = RolledCurve::new([alpha[0], alpha[1]], start)
        .map_err(|e| CliError::usage(format!("--start/--alpha: {e}")))?;
    let meta = vec![
        ("space".to_string(), json_string(&args.space.text)),
        ("d".to_string(), "2".to_string()),
        ("m".to_string(), "3".to_string()),
        ("alpha".to_string(), vec_json(alpha.as_slice())),
        ("length".to_string(), json_number(args.length)),
    ];
    let mut cols = columns(2, 3);
    cols.push("face".to_string());
    let lengths = row_lengths(rows, args.length)?;
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &cols, meta)?;
    for r in lengths {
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
