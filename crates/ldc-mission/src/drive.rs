//! A polyline made drivable: every corner replaced by the turn of
//! [`TurnShape`] (docs/missions.md sections 2-4), the straight pieces
//! between them shortened by the turns' tangent lengths.

use crate::error::MissionError;
use crate::geom::Piece;
use crate::turn::TurnShape;
use serde::Serialize;
use std::f64::consts::PI;

/// Deflections closer than this to `pi` (radians) are reversals.
pub const REVERSAL_TOL: f64 = 1e-9;
/// Deflections below this (radians) are straight: no turn is made.
pub const STRAIGHT_TOL: f64 = 1e-12;
/// Relative slack of the fit test `T_i + T_{i+1} <= l_i` (rounding of
/// the tangent lengths, a few ulps of the segment length).
const FIT_SLACK: f64 = 1e-12;

/// One corner of the input and its turn.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Corner {
    /// 0-based input vertex.
    pub row: usize,
    /// The vertex.
    pub point: [f64; 2],
    /// Signed deflection (radians, positive: left).
    pub deflection: f64,
    /// Unit vector along `d_out - d_in`: the normal of the wall a billiard
    /// bounced off here, pointing back into the domain.
    pub normal: [f64; 2],
    /// Distance from the vertex to the turn's apex.
    pub standoff: f64,
    /// Tangent length of the turn.
    pub tangent: f64,
    /// Index of the turn's first piece in [`DrivePath::pieces`].
    pub first_piece: usize,
    /// Number of pieces of the turn.
    pub pieces: usize,
}

/// A path of lines, arcs and clothoids with curvature at most `1/R`.
#[derive(Clone, Debug, PartialEq)]
pub struct DrivePath {
    /// The pieces, in order, each starting where the previous one ends.
    pub pieces: Vec<Piece>,
    /// Arc length at the start of each piece.
    pub starts: Vec<f64>,
    /// Total length.
    pub length: f64,
    /// The corners of the input that were turned.
    pub corners: Vec<Corner>,
    /// The turn shape used.
    pub shape: TurnShape,
}

impl DrivePath {
    /// The piece containing arc length `s` (clamped to the path) and the
    /// offset into it.
    pub fn locate(&self, s: f64) -> (usize, f64) {
        let s = s.clamp(0.0, self.length);
        let k = self.starts.partition_point(|&a| a <= s).saturating_sub(1);
        let k = k.min(self.pieces.len() - 1);
        (k, (s - self.starts[k]).min(self.pieces[k].length))
    }

    /// Point, heading and signed curvature at arc length `s`.
    pub fn pose(&self, s: f64) -> ([f64; 2], f64, f64) {
        let (k, u) = self.locate(s);
        let p = &self.pieces[k];
        (p.point_at(u), p.heading_at(u), p.kappa_at(u))
    }
}

fn check_shape(shape: &TurnShape) -> Result<(), MissionError> {
    if !(shape.radius.is_finite() && shape.radius > 0.0) {
        return Err(MissionError::InvalidOption {
            name: "turn radius",
            value: shape.radius,
            valid: "must be a finite number > 0",
        });
    }
    if let Some(s) = shape.sigma
        && !(s.is_finite() && s > 0.0)
    {
        return Err(MissionError::InvalidOption {
            name: "sigma",
            value: s,
            valid: "the curvature rate must be a finite number > 0 (1/length^2)",
        });
    }
    Ok(())
}

/// The distinct consecutive vertices (a repeated vertex adds nothing) with
/// their input rows.
fn distinct(vertices: &[[f64; 2]]) -> Result<Vec<(usize, [f64; 2])>, MissionError> {
    let mut out: Vec<(usize, [f64; 2])> = Vec::with_capacity(vertices.len());
    for (row, v) in vertices.iter().enumerate() {
        if let Some(&value) = v.iter().find(|c| !c.is_finite()) {
            return Err(MissionError::NonFinite { row, value });
        }
        match out.last() {
            Some(&(_, q)) if crate::geom::same(q, *v) => {}
            _ => out.push((row, *v)),
        }
    }
    if out.len() < 2 {
        return Err(MissionError::TooShort {
            distinct: out.len(),
        });
    }
    Ok(out)
}

/// Replace every corner of the polyline `vertices` by a turn of `shape`.
///
/// Errors: a reversal ([`MissionError::Reversal`]); a turn that does not
/// fit between its neighbours ([`MissionError::TurnDoesNotFit`], naming the
/// first such corner and the largest radius with which every turn fits).
///
/// ```
/// use ldc_mission::{drive, TurnShape};
/// // an L: one right angle, filleted with R = 0.5
/// let shape = TurnShape { radius: 0.5, sigma: None };
/// let p = drive(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]], &shape).unwrap();
/// assert_eq!(p.pieces.len(), 3); // line, quarter circle, line
/// assert!((p.length - (3.0 + std::f64::consts::PI / 4.0)).abs() < 1e-12);
/// ```
pub fn drive(vertices: &[[f64; 2]], shape: &TurnShape) -> Result<DrivePath, MissionError> {
    check_shape(shape)?;
    let v = distinct(vertices)?;
    let n = v.len();
    let seg: Vec<([f64; 2], f64)> = v
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0].1, w[1].1);
            let l = (b[0] - a[0]).hypot(b[1] - a[1]);
            ([(b[0] - a[0]) / l, (b[1] - a[1]) / l], l)
        })
        .collect();
    // deflection at every interior vertex; 0 at both ends
    let mut theta = vec![0.0; n];
    for i in 1..n - 1 {
        let (a, b) = (seg[i - 1].0, seg[i].0);
        let t = (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]);
        if PI - t.abs() < REVERSAL_TOL {
            let (row, p) = v[i];
            return Err(MissionError::Reversal {
                row,
                x: p[0],
                y: p[1],
                degrees: t.abs().to_degrees(),
            });
        }
        theta[i] = t;
    }
    let turns: Vec<Option<crate::turn::LocalTurn>> = theta
        .iter()
        .map(|&t| (t.abs() >= STRAIGHT_TOL).then(|| shape.local(t.abs())))
        .collect();
    let tan = |i: usize| turns[i].as_ref().map_or(0.0, |t| t.tangent);
    if let Some(i) = (0..n - 1).find(|&i| tan(i) + tan(i + 1) > seg[i].1 * (1.0 + FIT_SLACK)) {
        return Err(no_fit(&v, &seg, &theta, shape, i, tan(i), tan(i + 1)));
    }
    let mut pieces = Vec::with_capacity(3 * n);
    let mut corners = Vec::new();
    for i in 0..n - 1 {
        let (d, l) = seg[i];
        let a = v[i].1;
        let (t0, t1) = (tan(i), tan(i + 1));
        let heading = d[1].atan2(d[0]);
        let len = l - t0 - t1;
        if len > 0.0 {
            pieces.push(Piece::line(
                [a[0] + t0 * d[0], a[1] + t0 * d[1]],
                heading,
                len,
            ));
        }
        let Some(turn) = turns[i + 1].as_ref() else {
            continue;
        };
        let (row, p) = v[i + 1];
        let sign = theta[i + 1].signum();
        let first_piece = pieces.len();
        let mut start = [p[0] - t1 * d[0], p[1] - t1 * d[1]];
        let mut h = heading;
        for &(k, sg, len) in &turn.pieces {
            let piece = Piece {
                start,
                heading: h,
                kappa: sign * k,
                sigma: sign * sg,
                length: len,
            };
            start = piece.end();
            h = piece.heading_at(len);
            pieces.push(piece);
        }
        let out = seg[i + 1].0;
        let (nx, ny) = (out[0] - d[0], out[1] - d[1]);
        let nn = nx.hypot(ny);
        corners.push(Corner {
            row,
            point: p,
            deflection: theta[i + 1],
            normal: [nx / nn, ny / nn],
            standoff: turn.standoff,
            tangent: t1,
            first_piece,
            pieces: turn.pieces.len(),
        });
    }
    let mut starts = Vec::with_capacity(pieces.len());
    let mut acc = 0.0;
    for p in &pieces {
        starts.push(acc);
        acc += p.length;
    }
    Ok(DrivePath {
        pieces,
        starts,
        length: acc,
        corners,
        shape: *shape,
    })
}

/// The error for the first segment `i` whose turns do not fit, with the
/// largest radius that makes every turn fit.
fn no_fit(
    v: &[(usize, [f64; 2])],
    seg: &[([f64; 2], f64)],
    theta: &[f64],
    shape: &TurnShape,
    i: usize,
    t0: f64,
    t1: f64,
) -> MissionError {
    // name the corner of the segment's turn that needs more (the first on ties)
    let k = if t0 >= t1 && i > 0 { i } else { i + 1 };
    let (row, p) = v[k];
    let fits_at = |r: f64| {
        let s = TurnShape {
            radius: r,
            ..*shape
        };
        let tl: Vec<f64> = theta
            .iter()
            .map(|&t| {
                if t.abs() >= STRAIGHT_TOL {
                    s.local(t.abs()).tangent
                } else {
                    0.0
                }
            })
            .collect();
        (0..seg.len()).all(|j| tl[j] + tl[j + 1] <= seg[j].1 * (1.0 + FIT_SLACK))
    };
    let largest = match shape.sigma {
        // circular: every tangent length is R tan(theta/2), linear in R
        None => seg
            .iter()
            .enumerate()
            .map(|(j, s)| {
                let q = (0.5 * theta[j].abs()).tan() + (0.5 * theta[j + 1].abs()).tan();
                if q > 0.0 {
                    s.1 / q
                } else {
                    f64::INFINITY
                }
            })
            .fold(f64::INFINITY, f64::min),
        Some(_) => {
            // tangent lengths grow with R (docs/missions.md section 3):
            // bisection to 1e-12 relative
            let (mut lo, mut hi) = (0.0, shape.radius);
            if !fits_at(shape.radius * 1e-9) {
                lo = -1.0;
            } else {
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if fits_at(mid) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
            }
            if lo > 0.0 {
                lo
            } else {
                -1.0
            }
        }
    };
    let largest_radius = (largest > 0.0).then_some(largest);
    let fits = match largest_radius {
        Some(r) => format!("the largest turn radius with which every turn fits is {r:.9}"),
        None => "no turn radius fits at this --sigma; give a larger --sigma (shorter clothoids) or leave it out for circular fillets".to_string(),
    };
    MissionError::TurnDoesNotFit {
        row,
        x: p[0],
        y: p[1],
        needed: t0 + t1,
        available: seg[i].1,
        largest_radius,
        fits,
    }
}
