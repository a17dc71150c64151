//! `ldc curve` in the unit cube: class A/B/C or per-axis rules, samples or
//! the exact polyline.

use super::{columns, tick, ClassArg, CurveArgs, Rows};
use crate::args::{parse_list, DirectionArg};
use crate::output::{object, open_out, RowWriter};
use crate::progress::Progress;
use crate::CliError;
use ldcurves::cube::{Boundary, Class, DirectionFamily};
use ldcurves::dynamic::AnyCubeCurve;
use serde_json::json;
use std::io::Write;
use std::ops::ControlFlow;

/// Run `ldc curve` for `cube:d=D`.
pub fn run(
    args: &CurveArgs,
    d: usize,
    rows: Rows,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    let curve = build(args, d)?;
    // the rows are validated before the first byte of output
    if let Rows::Step(ds) = rows {
        curve
            .for_each_sample(ds, args.length, &mut |_, _| ControlFlow::Break(()))
            .map_err(|e| CliError::usage(format!("--step: {e}")))?;
    }
    let rules: Vec<&str> = curve.rules().iter().map(|r| r.name()).collect();
    let meta = object([
        ("space", json!(args.space.to_string())),
        ("d", json!(d)),
        ("m", json!(d)),
        ("rules", json!(rules)),
        ("alpha", json!(curve.direction())),
        ("length", json!(args.length)),
    ]);
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(d, d), meta)?;
    let mut row = vec![0.0; 1 + 2 * d];
    let mut k = 0u64;
    let mut failed: Option<CliError> = None;
    let mut put = |s: f64, p: &[f64]| {
        tick(progress, k, s, args.length);
        k += 1;
        row[0] = s;
        row[1..=d].copy_from_slice(p);
        row[1 + d..].copy_from_slice(p);
        match w.row(&row) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                failed = Some(e);
                ControlFlow::Break(())
            }
        }
    };
    let walked = match rows {
        Rows::Step(ds) => curve.for_each_sample(ds, args.length, &mut put),
        Rows::Samples(n) => curve.for_each_sample_n(args.length, n, &mut put),
        Rows::Polyline => curve.for_each_vertex(args.length, &mut put),
    };
    walked.map_err(|e| CliError::failure(format!("the curve: {e}")))?;
    if let Some(e) = failed {
        return Err(e);
    }
    w.finish()?;
    Ok(())
}

pub(super) fn rules_arg(args: &CurveArgs, d: usize) -> Result<Vec<Boundary>, CliError> {
    if let Some(r) = &args.rules {
        let parts: Vec<&str> = r.split(',').collect();
        if parts.len() != d {
            return Err(CliError::usage(format!(
                "--rules: expected {d} comma-separated rules (one per axis), got {}",
                parts.len()
            )));
        }
        return parts
            .iter()
            .enumerate()
            .map(|(i, p)| {
                p.parse::<Boundary>()
                    .map_err(|e| CliError::usage(format!("--rules: axis {}: {e}", i + 1)))
            })
            .collect();
    }
    let class = match args.class.unwrap_or(ClassArg::A) {
        ClassArg::A => Class::A,
        ClassArg::B => Class::B,
        ClassArg::C => Class::C,
    };
    AnyCubeCurve::class_rules(class, d).map_err(|e| CliError::usage(format!("--class: {e}")))
}

/// Build the cube curve the arguments describe.
fn build(args: &CurveArgs, d: usize) -> Result<AnyCubeCurve, CliError> {
    let rules = rules_arg(args, d)?;
    let direction = match (&args.alpha, args.direction) {
        (Some(a), _) => parse_list("--alpha", a, d)?,
        (None, f) => AnyCubeCurve::family(d, f.map_or(DirectionFamily::Golden, DirectionArg::into)),
    };
    let start = args
        .start
        .as_deref()
        .map(|s| parse_list("--start", s, d))
        .transpose()?;
    AnyCubeCurve::new(d, &rules, &direction, start.as_deref()).map_err(|e| {
        let arg = match e {
            ldcurves::cube::CubeError::StartOutside { .. } => "--start",
            ldcurves::cube::CubeError::Dimension { .. } => "--space",
            _ if args.alpha.is_some() => "--alpha",
            _ => "--space",
        };
        CliError::usage(format!("{arg}: {e}"))
    })
}
