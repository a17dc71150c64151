//! Where the turns keep away from the walls (docs/missions.md section 4):
//! the standoff of every turn grouped by wall family (the direction of the
//! wall a billiard bounced off), the band along each family's walls that
//! the path never reaches and the part of it a sensor of radius `r` misses;
//! the check that every turn stays in the free space of a floor plan; and
//! the overfly margin that moves the band outside the area.

use crate::drive::DrivePath;
use crate::error::MissionError;
use crate::geom::Piece;
use ldc_floor::{segment_in_free, FloorMap};
use serde::Serialize;
use std::collections::HashMap;

/// The corners of one wall orientation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WallFamily {
    /// Name: `vertical walls`, `horizontal walls`, or `walls with normal at A degrees`.
    pub name: String,
    /// Angle of the wall normal, degrees in `[0, 180)`.
    pub normal_degrees: f64,
    /// Corners in the family.
    pub corners: usize,
    /// Smallest standoff: the width of the band along these walls the path
    /// never enters.
    pub standoff: f64,
    /// Largest standoff of the family.
    pub standoff_max: f64,
    /// `max(0, standoff - r)`: the band a sensor of radius `r` never sees
    /// (when a sensor radius was given).
    pub uncovered_band: Option<f64>,
}

/// Normals within this angle (radians) are one family.
const FAMILY_TOL: f64 = 1e-6;

/// The corners of `path` by wall family, in order of first appearance. A
/// corner joins the first family whose normal is within 1e-6 rad of
/// its own; the families are found through bins of that width (a match
/// lies in the corner's bin or a neighbour), so a path whose every turn
/// has its own normal (a survey path, not a billiard) costs `O(n)`, not
/// `O(n^2)`.
pub fn wall_families(path: &DrivePath, sensor: Option<f64>) -> Vec<WallFamily> {
    let mut out: Vec<WallFamily> = Vec::new();
    let mut angles: Vec<f64> = Vec::new();
    let mut bins: HashMap<i64, usize> = HashMap::new();
    for c in &path.corners {
        let a = c.normal[1]
            .atan2(c.normal[0])
            .rem_euclid(std::f64::consts::PI);
        let a = if std::f64::consts::PI - a < FAMILY_TOL {
            0.0
        } else {
            a
        };
        let bin = (a / FAMILY_TOL).floor() as i64;
        let found = (bin - 1..=bin + 1)
            .filter_map(|b| bins.get(&b).copied())
            .filter(|&i| (angles[i] - a).abs() < FAMILY_TOL)
            .min();
        match found {
            Some(i) => {
                let f = &mut out[i];
                f.corners += 1;
                f.standoff = f.standoff.min(c.standoff);
                f.standoff_max = f.standoff_max.max(c.standoff);
            }
            None => {
                bins.entry(bin).or_insert(out.len());
                angles.push(a);
                out.push(WallFamily {
                    name: family_name(a),
                    normal_degrees: a.to_degrees(),
                    corners: 1,
                    standoff: c.standoff,
                    standoff_max: c.standoff,
                    uncovered_band: None,
                });
            }
        }
    }
    for f in &mut out {
        f.uncovered_band = sensor.map(|r| (f.standoff - r).max(0.0));
    }
    out
}

fn family_name(a: f64) -> String {
    if a < FAMILY_TOL {
        "vertical walls".into()
    } else if (a - std::f64::consts::FRAC_PI_2).abs() < FAMILY_TOL {
        "horizontal walls".into()
    } else {
        format!("walls with normal at {:.3} degrees", a.to_degrees())
    }
}

/// Overfly margin (docs/missions.md section 4.2): the largest uncovered
/// band over the families, by which the billiard's square is grown on
/// every side so that the band lies outside the area.
pub fn overfly_margin(families: &[WallFamily]) -> f64 {
    families
        .iter()
        .filter_map(|f| f.uncovered_band)
        .fold(0.0, f64::max)
}

/// Sub-pieces of heading change at most this (radians) in the free-space check.
const CHECK_DPSI: f64 = 0.25;

/// Check that every turn of `path` stays in the free space of `map`
/// (docs/missions.md section 4.3): each turn is cut into sub-pieces of
/// heading change `<= 0.25` rad and chord `<= cell / 4`; a sub-piece lies in
/// the triangle of its chord and its two end tangents, whose height is
/// below one cell, so an occupied cell meets it only by crossing one of the
/// three edges, each checked by [`segment_in_free`]. The straight pieces
/// are checked as segments.
pub fn check_free(path: &DrivePath, map: &FloorMap) -> Result<(), MissionError> {
    let mut corner = path.corners.iter().peekable();
    for (k, p) in path.pieces.iter().enumerate() {
        while corner.peek().is_some_and(|c| c.first_piece + c.pieces <= k) {
            corner.next();
        }
        let bad = if p.sigma == 0.0 && p.kappa == 0.0 {
            (!segment_in_free(map, p.start, p.end())).then_some(p.start)
        } else {
            curved_outside(p, map)
        };
        if let Some(q) = bad {
            let (row, at) = corner.peek().map_or((0, p.start), |c| (c.row, c.point));
            return Err(MissionError::LeavesFreeSpace {
                row,
                x: at[0],
                y: at[1],
                px: q[0],
                py: q[1],
            });
        }
    }
    Ok(())
}

/// A point of a curved piece where the triangle check fails, if any.
fn curved_outside(p: &Piece, map: &FloorMap) -> Option<[f64; 2]> {
    let turn = (p.heading_at(p.length) - p.heading)
        .abs()
        .max(p.max_abs_kappa() * p.length);
    let n = ((turn / CHECK_DPSI).ceil() as usize)
        .max((4.0 * p.length / map.cell()).ceil() as usize)
        .max(1);
    let h = p.length / n as f64;
    let mut a = p.start;
    let mut ha = p.heading;
    for k in 1..=n {
        let u = k as f64 * h;
        let (b, hb) = (p.point_at(u), p.heading_at(u));
        // the apex of the tangents at a and b
        let (ca, sa, cb, sb) = (ha.cos(), ha.sin(), hb.cos(), hb.sin());
        let det = ca * sb - sa * cb;
        let apex = if det.abs() < 1e-15 {
            [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
        } else {
            let t = ((b[0] - a[0]) * sb - (b[1] - a[1]) * cb) / det;
            [a[0] + t * ca, a[1] + t * sa]
        };
        if !(segment_in_free(map, a, b)
            && segment_in_free(map, a, apex)
            && segment_in_free(map, apex, b))
        {
            return Some(a);
        }
        (a, ha) = (b, hb);
    }
    None
}
