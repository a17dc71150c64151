//! `ldc curve --space grid:FILE`: the billiard in the free space of a floor
//! plan (docs/MATH.md section 9): unit speed, direction `(+-c, +-s)`,
//! reflected at every wall, exact (the walk of `ldcurves::floor`).
//!
//! Rows follow the curve contract `s, p1, p2, x1, x2`: `x` in map
//! coordinates, `p` normalised to the map's bounding box. `--polyline`
//! gives the start, every reflection and the end (the wall-to-wall
//! segments); `--step`/`--samples` equal arc-length steps. `--start x,y` is
//! in map coordinates (default: the centre of the free cell nearest the
//! lower-left corner of the map); `--alpha c,s` or `--direction` give the
//! direction (default golden: slope `(sqrt5 - 1)/2`). A slope irrational in
//! cell units covers the free area uniformly; a rational one is periodic.

use super::{columns, tick, CurveArgs, Rows};
use crate::args::{parse_list, start_arg, DirectionArg};
use crate::floor::{load_map_keeping, map_json};
use crate::output::{object, open_out, RowWriter};
use crate::progress::Progress;
use crate::CliError;
use ldcurves::cube::Direction;
use ldcurves::floor::{Billiard, BilliardError, BilliardOptions, CurvePoint, Keep};
use serde_json::json;
use std::io::Write;
use std::path::Path;

/// A billiard error as a command-line error naming the argument.
fn billiard_err(e: BilliardError) -> CliError {
    let arg = match &e {
        BilliardError::Direction { .. } => "--alpha",
        BilliardError::StartNotFinite { .. } | BilliardError::StartOutside { .. } => "--start",
        BilliardError::Parameter { name: "step", .. } => "--step",
        BilliardError::Parameter { .. } | BilliardError::TooLong { .. } => "--length",
        BilliardError::Budget { .. } => return CliError::failure(format!("the billiard: {e}")),
    };
    CliError::usage(format!("{arg}: {e}"))
}

/// The direction `(c, s)` of `--alpha` or `--direction` (default golden:
/// the library's default, `(1, GOLDEN_SLOPE)`).
fn direction(args: &CurveArgs) -> Result<[f64; 2], CliError> {
    if let Some(a) = &args.alpha {
        let v = parse_list("--alpha", a, 2)?;
        return Ok([v[0], v[1]]);
    }
    Ok(match args.direction {
        None | Some(DirectionArg::Golden) => BilliardOptions::default().direction,
        Some(f) => {
            let v = *Direction::<2>::family(f.into()).vector();
            [v[0], v[1]]
        }
    })
}

/// Run `ldc curve` on the floor plan in `file`.
pub fn run(
    args: &CurveArgs,
    file: &Path,
    rows: Rows,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    if args.class.is_some() || args.rules.is_some() {
        return Err(CliError::usage(
            "--class/--rules: on a floor plan every wall reflects; the rules apply to the cube only",
        ));
    }
    if args.naive {
        return Err(CliError::usage(
            "--naive: a floor plan has no fairness reparametrisation to skip (the billiard is fair as it is)",
        ));
    }
    let start = start_arg::<2>(args.start.as_deref())?.map(|v| [v[0], v[1]]);
    let keep = start.map_or(Keep::Largest, Keep::Containing);
    let map = load_map_keeping("--space", file, args.cell, keep)?;
    let options = BilliardOptions {
        direction: direction(args)?,
        start,
    };
    let b = Billiard::new(&map, &options).map_err(billiard_err)?;
    let length = args.length;
    // every iterator is made (and its arguments checked) before the first byte
    let points: Box<dyn Iterator<Item = CurvePoint> + '_> = match rows {
        Rows::Polyline => Box::new(b.polyline(length).map_err(billiard_err)?),
        Rows::Step(ds) => Box::new(b.samples(ds, length).map_err(billiard_err)?),
        Rows::Samples(n) => samples_n(&b, length, n)?,
    };
    let meta = object([
        ("space", json!(args.space.to_string())),
        ("d", json!(2)),
        ("m", json!(2)),
        ("rules", json!(["reflect", "reflect"])),
        ("map", map_json(&map)),
        ("alpha", json!(b.direction())),
        ("start", json!(b.start())),
        ("length", json!(length)),
    ]);
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(2, 2), meta)?;
    for (k, v) in (0u64..).zip(points) {
        tick(progress, k, v.s, length);
        w.row(&[v.s, v.p[0], v.p[1], v.x[0], v.x[1]])?;
    }
    w.finish()?;
    Ok(())
}

/// `n` rows equally spaced in arc length, both ends included (the last row
/// at exactly `length`).
fn samples_n<'b>(
    b: &'b Billiard<'_>,
    length: f64,
    n: u64,
) -> Result<Box<dyn Iterator<Item = CurvePoint> + 'b>, CliError> {
    let end = b.position(length).map_err(billiard_err)?;
    let last = CurvePoint {
        s: length,
        p: b.map().normalise(end),
        x: end,
    };
    let ds = length / (n - 1) as f64;
    if ds > 0.0 {
        let first = b.samples(ds, length).map_err(billiard_err)?;
        Ok(Box::new(first.take((n - 1) as usize).chain([last])))
    } else {
        Ok(Box::new((0..n).map(move |_| last)))
    }
}
