//! `ldc curve --space grid:FILE`: coverage of the free space of a floor
//! plan (docs/MATH.md section 9, docs/floorplans.md) at unit speed.
//!
//! `--schedule rooms` (the default on grids): free space cut into rooms
//! joined by doors, a billiard in each room resumed where it stopped, and
//! a repeated depth-first tour of the rooms whose visits track their areas
//! (`ldcurves::floor::rooms`); the rooms' slopes are matched to their
//! aspects unless `--alpha` or `--direction golden|sqrt-primes` fixes one.
//! `--schedule billiard`: the one billiard of the whole plan, direction
//! `(+-c, +-s)`, reflected at every wall, exact; `--direction auto` picks
//! the slope that is badly approximable relative to every room's aspect.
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
use ldcurves::floor::rooms::{auto_direction, rooms_path, RoomsOptions};
use ldcurves::floor::{Billiard, BilliardError, BilliardOptions, CurvePoint, FloorMap, Keep};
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

/// `--schedule` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ScheduleArg {
    /// Rooms joined by doors, a billiard in each, a repeated depth-first tour.
    Rooms,
    /// One billiard of the whole plan.
    Billiard,
}

/// The direction `(c, s)` of `--alpha` or `--direction`, `None` for
/// `auto` (and, with `auto_default`, when neither is given).
fn direction(args: &CurveArgs, auto_default: bool) -> Result<Option<[f64; 2]>, CliError> {
    if let Some(a) = &args.alpha {
        let v = parse_list("--alpha", a, 2)?;
        return Ok(Some([v[0], v[1]]));
    }
    Ok(match args.direction {
        None if auto_default => None,
        None | Some(DirectionArg::Golden) => Some(BilliardOptions::default().direction),
        Some(DirectionArg::Auto) => None,
        Some(f) => {
            let v = *Direction::<2>::family(f.into()).vector();
            Some([v[0], v[1]])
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
    let length = args.length;
    let schedule = args.schedule.unwrap_or(ScheduleArg::Rooms);
    let mut meta = vec![
        ("space", json!(args.space.to_string())),
        ("d", json!(2)),
        ("m", json!(2)),
        ("rules", json!(["reflect", "reflect"])),
        ("map", map_json(&map)),
    ];
    match schedule {
        ScheduleArg::Billiard => {
            let dir = match direction(args, false)? {
                Some(d) => d,
                None => auto_direction(&map),
            };
            let options = BilliardOptions {
                direction: dir,
                start,
            };
            let b = Billiard::new(&map, &options).map_err(billiard_err)?;
            // every iterator is made (and its arguments checked) before the first byte
            let points: Box<dyn Iterator<Item = CurvePoint> + '_> = match rows {
                Rows::Polyline => Box::new(b.polyline(length).map_err(billiard_err)?),
                Rows::Step(ds) => Box::new(b.samples(ds, length).map_err(billiard_err)?),
                Rows::Samples(n) => samples_n(&b, length, n)?,
            };
            meta.extend([
                ("schedule", json!("billiard")),
                ("alpha", json!(b.direction())),
                ("start", json!(b.start())),
                ("length", json!(length)),
            ]);
            write_rows(args, object(meta), points, length, progress, stdout)
        }
        ScheduleArg::Rooms => {
            // the start as the billiard's: in the interior of free space
            if start.is_some() {
                let o = BilliardOptions {
                    start,
                    ..BilliardOptions::default()
                };
                Billiard::new(&map, &o).map_err(billiard_err)?;
            }
            let o = RoomsOptions {
                start,
                direction: direction(args, true)?,
                ..RoomsOptions::default()
            };
            let path = rooms_path(&map, length, &o).map_err(billiard_err)?;
            let pts = resample(&map, &path.vertices, rows, length)?;
            meta.extend([
                ("schedule", json!("rooms")),
                ("rooms", json!(path.rooms.regions.len())),
                ("doors", json!(path.rooms.doors.len())),
                ("alphas", json!(path.directions)),
                ("start", json!(path.vertices[0].x)),
                ("length", json!(length)),
            ]);
            write_rows(
                args,
                object(meta),
                Box::new(pts.into_iter()),
                length,
                progress,
                stdout,
            )
        }
    }
}

/// Write the rows of the curve contract.
fn write_rows(
    args: &CurveArgs,
    meta: serde_json::Map<String, serde_json::Value>,
    points: Box<dyn Iterator<Item = CurvePoint> + '_>,
    length: f64,
    progress: &Progress,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns(2, 2), meta)?;
    for (k, v) in (0u64..).zip(points) {
        tick(progress, k, v.s, length);
        w.row(&[v.s, v.p[0], v.p[1], v.x[0], v.x[1]])?;
    }
    w.finish()?;
    Ok(())
}

/// The rows of a polyline path: its vertices, or points at equal arc
/// length on it (`--step`, `--samples`, both ends included).
fn resample(
    map: &FloorMap,
    v: &[CurvePoint],
    rows: Rows,
    length: f64,
) -> Result<Vec<CurvePoint>, CliError> {
    let (ds, count) = match rows {
        Rows::Polyline => return Ok(v.to_vec()),
        Rows::Step(ds) => {
            if !(ds.is_finite() && ds > 0.0) {
                return Err(CliError::usage(format!(
                    "--step {ds}: a finite step > 0 is needed"
                )));
            }
            (ds, (length / ds).floor() as u64 + 1)
        }
        Rows::Samples(n) => (length / (n.max(2) - 1) as f64, n),
    };
    let mut out = Vec::with_capacity(count.min(1 << 24) as usize);
    let mut k = 0usize;
    for m in 0..count {
        let s = if m + 1 == count && matches!(rows, Rows::Samples(_)) {
            length
        } else {
            (m as f64 * ds).min(length)
        };
        while k + 2 < v.len() && v[k + 1].s < s {
            k += 1;
        }
        let (a, b) = (v[k], v[(k + 1).min(v.len() - 1)]);
        let t = if b.s > a.s {
            ((s - a.s) / (b.s - a.s)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let x = [
            a.x[0] + t * (b.x[0] - a.x[0]),
            a.x[1] + t * (b.x[1] - a.x[1]),
        ];
        out.push(CurvePoint {
            s,
            p: map.normalise(x),
            x,
        });
    }
    Ok(out)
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
