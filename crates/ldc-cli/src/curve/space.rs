//! `ldc curve` on the spaces other than the cube: fair (or `--naive`)
//! curves sampled at equal Riemannian arc-length steps.

use super::{columns, tick, time_columns, CurveArgs, Rows, MAX_ROWS};
use crate::args::{budget_arg, direction_arg, fair_curve_error, start_arg};
use crate::output::{object, open_out, RowWriter};
use crate::progress::Progress;
use crate::CliError;
use ldcurves::cube::{Direction, DirectionFamily};
use ldcurves::fair::{FairCurve, Fairness, RolledCurve};
use ldcurves::metric::{Boundary, Embedding, Metric, Space, SpaceVisitor};
use nalgebra::SVector;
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
    let rules = match space {
        Space::Cube { d } => Some(super::cube::rules_arg(args, *d)?),
        _ => None,
    };
    let draw = Draw {
        args,
        rows,
        progress,
        out,
        rules,
    };
    space
        .visit(draw)
        .map_err(|e| CliError::usage(format!("--space {}: {e}", args.space)))?
}

/// The visitor of [`run`]: the curve of the typed space.
struct Draw<'a> {
    args: &'a CurveArgs,
    rows: Rows,
    progress: &'a Progress,
    out: &'a mut dyn Write,
    rules: Option<Vec<Boundary>>,
}

impl SpaceVisitor for Draw<'_> {
    type Output = Result<(), CliError>;

    fn metric<M, const D: usize, const E: usize>(self, space: M) -> Self::Output
    where
        M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static,
    {
        space_curve::<M, D, E>(self.args, space, self.rows, self.progress, self.out)
    }

    fn rolled(self) -> Self::Output {
        if self.args.fairness.is_some() {
            return Err(CliError::usage(
                "--fairness: the cube surface is flat on every face and drawn by rolling, so its curve is length- and time-fair at once; leave --fairness out",
            ));
        }
        surface_curve(self.args, self.rows, self.progress, self.out)
    }

    fn cube_rules(&self, d: usize) -> Vec<Boundary> {
        self.rules
            .clone()
            .unwrap_or_else(|| vec![Boundary::Wrap; d])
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
    rows: Rows,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError>
where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    let alpha = direction_arg::<D>(args.alpha.as_deref(), args.direction)?
        .map_or_else(|| space.default_direction(), |d| *d.vector());
    let fairness = match (args.fairness, &args.density) {
        (_, Some(_)) => Fairness::Time,
        (f, None) => f.unwrap_or_default().into(),
    };
    let mut builder = FairCurve::builder(space.clone())
        .direction(alpha)
        .naive(args.naive)
        .fairness(fairness)
        .solver(args.solver.into())
        .budget(budget_arg(args.budget)?);
    if let Some(start) = start_arg::<D>(args.start.as_deref())? {
        builder = builder.start(start);
    }
    if let Some(file) = &args.density {
        builder = builder.density(super::density::read(file, D)?);
    }
    let curve = builder.build().map_err(fair_curve_error)?;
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
        ("fairness", json!(fairness.name())),
        ("solver", json!(curve.solver_name())),
    ]);
    if let Some(r) = curve.reparam() {
        meta.insert("axis".into(), json!(r.axis()));
        meta.insert("q".into(), json!(r.q()));
    }
    if let Some(s) = curve.spectral() {
        meta.insert("axis".into(), json!(s.axis()));
        meta.insert("q".into(), json!(s.q_section4()));
    }
    // the last row is computed first: a failure leaves stdout empty
    curve
        .params(args.length)
        .map_err(|e| CliError::failure(format!("sampling at {}: {e}", args.length)))?;
    let time = fairness == Fairness::Time;
    let cols = if time {
        time_columns(D, E)
    } else {
        columns(D, E)
    };
    let lengths = row_lengths(rows, args.length)?;
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &cols, meta)?;
    let first = usize::from(time);
    let mut row = vec![0.0; 1 + first + D + E];
    for (k, sample) in (0u64..).zip(curve.samples_at(lengths)) {
        let sample = sample.map_err(|e| CliError::failure(format!("sampling: {e}")))?;
        let r = if time { sample.t } else { sample.s };
        tick(progress, k, r, args.length);
        let x: SVector<f64, E> = space.embed(&sample.p);
        if time {
            row[0] = sample.t;
        }
        row[first] = sample.s;
        row[first + 1..=first + D].copy_from_slice(sample.p.as_slice());
        row[first + 1 + D..].copy_from_slice(x.as_slice());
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
