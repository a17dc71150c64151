//! The surface of the unit cube by *rolling* (paper section 5.1, docs/MATH.md section 5.4).
//!
//! The cube `[0,1]^3` stands on the unit square `[0,1]^2 x {0}` of the
//! plane. A straight line is drawn in the plane from a start point in that
//! square; every time the line crosses a grid line the cube rolls over the
//! edge it is standing on, so it always stands on the square containing the
//! current point, and the contact point is the curve point on the surface.
//! The faces are flat, so no reparametrisation is needed: equal plane length
//! is equal surface length, and an irrational slope gives each face 1/6 of
//! the length.
//!
//! Rolling is path dependent (rolling around a vertex of the grid turns the
//! cube), so the map is defined along a line: [`Roller`] walks the line
//! forwards in arc length, [`roll`] is the one-shot version.
//!
//! Faces are numbered `2 * axis + side` in body coordinates: 0 is `x = 0`,
//! 1 is `x = 1`, 2 is `y = 0`, 3 is `y = 1`, 4 is `z = 0` (the face the cube
//! first stands on), 5 is `z = 1`. A face's own coordinates `(p1, p2)` are
//! the other two body coordinates in increasing axis order.

use crate::spec::{BuiltIn, SpaceInfo};
use crate::MetricError;
use nalgebra::{Matrix3, Vector3};
use std::fmt;

/// `cube-surface`: the surface of the unit cube as a built-in space. It
/// has no metric of its own (flat faces): its curve is drawn by rolling
/// ([`Roller`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CubeSurface;

impl BuiltIn for CubeSurface {
    const INFO: SpaceInfo = SpaceInfo {
        name: "cube-surface",
        dim: "2",
        params: &[],
        about: "surface of the unit cube, drawn by rolling the cube along a straight line (paper section 5.1)",
        parametrisation: "p1, p2: the point in the current face's own coordinates (the other two body coordinates in axis order)",
        embedding: "the point of [0,1]^3, plus a `face` column 0..5 (2*axis + side: 0 x=0, 1 x=1, 2 y=0, 3 y=1, 4 z=0, 5 z=1)",
        boundary: "none: the cube rolls over an edge whenever the line crosses a grid line; flat faces, no reparametrisation",
        depends: &[],
    };

    fn from_params(_: &[f64], _: &[(String, f64)]) -> Result<Self, MetricError> {
        Ok(CubeSurface)
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("cube-surface")
    }
}

/// A point of the cube surface reached by rolling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RolledPoint {
    /// Face index `0..6` (`2 * axis + side`, see the module docs).
    pub face: usize,
    /// The point in the face's own coordinates, in `[0,1]^2`.
    pub face_coords: [f64; 2],
    /// The point on the cube `[0,1]^3` (body coordinates).
    pub point: [f64; 3],
    /// Grid cell of the plane the cube stands on.
    pub cell: [i64; 2],
}

/// Rolls the cube along the line `start + t (c, s)`, `(c, s)` the unit
/// direction, for non-decreasing `t` (arc length in the plane = on the
/// surface).
#[derive(Debug, Clone)]
pub struct Roller {
    start: [f64; 2],
    unit: [f64; 2],
    // Orientation: world = rot * (body - 1/2) + centre of the cell.
    rot: Matrix3<f64>,
    cell: [i64; 2],
    t: f64,
}

fn rot_x_pos() -> Matrix3<f64> {
    // Roll over the edge x = i + 1 (moving +x): rotation about y by +90 deg.
    Matrix3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0)
}
fn rot_x_neg() -> Matrix3<f64> {
    Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0)
}
fn rot_y_pos() -> Matrix3<f64> {
    // Roll over y = j + 1 (moving +y): rotation about x by -90 deg.
    Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0)
}
fn rot_y_neg() -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0)
}

impl Roller {
    /// Start at `start` in `[0,1]^2` with direction `dir` (any non-zero
    /// finite vector; it is normalised). The cube stands on face 4.
    pub fn new(start: [f64; 2], dir: [f64; 2]) -> Result<Self, MetricError> {
        for (axis, &x) in start.iter().enumerate() {
            if !x.is_finite() || !(0.0..=1.0).contains(&x) {
                return Err(MetricError::OutOfRange { axis, value: x });
            }
        }
        let n = dir[0].hypot(dir[1]);
        if !n.is_finite() || n <= 0.0 || dir.iter().any(|x| !x.is_finite()) {
            return Err(MetricError::Direction {
                reason: format!(
                    "rolling direction ({}, {}) must be finite and non-zero",
                    dir[0], dir[1]
                ),
            });
        }
        Ok(Roller {
            start,
            unit: [dir[0] / n, dir[1] / n],
            rot: Matrix3::identity(),
            cell: [0, 0],
            t: 0.0,
        })
    }

    /// The unit direction.
    pub fn unit(&self) -> [f64; 2] {
        self.unit
    }

    /// Time of the next crossing of a grid line on `axis` from the current cell.
    fn next_crossing(&self, axis: usize) -> f64 {
        let c = self.unit[axis];
        if c > 0.0 {
            ((self.cell[axis] + 1) as f64 - self.start[axis]) / c
        } else if c < 0.0 {
            (self.cell[axis] as f64 - self.start[axis]) / c
        } else {
            f64::INFINITY
        }
    }

    fn roll_over(&mut self, axis: usize) {
        let forward = self.unit[axis] > 0.0;
        let r = match (axis, forward) {
            (0, true) => rot_x_pos(),
            (0, false) => rot_x_neg(),
            (_, true) => rot_y_pos(),
            (_, false) => rot_y_neg(),
        };
        self.rot = r * self.rot;
        self.cell[axis] += if forward { 1 } else { -1 };
    }

    /// The contact point at arc length `t` (must not decrease between calls).
    pub fn at(&mut self, t: f64) -> Result<RolledPoint, MetricError> {
        if !t.is_finite() || t < self.t {
            return Err(MetricError::Direction {
                reason: format!(
                    "rolling arc length {t} must be finite and >= the previous one ({})",
                    self.t
                ),
            });
        }
        self.t = t;
        loop {
            let tx = self.next_crossing(0);
            let ty = self.next_crossing(1);
            let (axis, tc) = if tx <= ty { (0, tx) } else { (1, ty) };
            if tc > t {
                break;
            }
            self.roll_over(axis);
        }
        let x = self.unit[0].mul_add(t, self.start[0]);
        let y = self.unit[1].mul_add(t, self.start[1]);
        let fx = (x - self.cell[0] as f64).clamp(0.0, 1.0);
        let fy = (y - self.cell[1] as f64).clamp(0.0, 1.0);
        let rel = Vector3::new(fx - 0.5, fy - 0.5, -0.5);
        let b = self.rot.transpose() * rel;
        let point = [b[0] + 0.5, b[1] + 0.5, b[2] + 0.5];
        // The face on the ground: the body direction that points down.
        let down = self.rot.transpose() * Vector3::new(0.0, 0.0, -1.0);
        let axis = (0..3)
            .max_by(|&i, &j| down[i].abs().total_cmp(&down[j].abs()))
            .unwrap_or(2);
        let side = usize::from(down[axis] > 0.0);
        let (i, j) = match axis {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let mut point = point;
        point[axis] = side as f64; // exact on the face
        Ok(RolledPoint {
            face: 2 * axis + side,
            face_coords: [point[i], point[j]],
            point,
            cell: self.cell,
        })
    }
}

/// The contact point after rolling the cube from `start` along `dir` for arc
/// length `t` (walks every crossing: O(t)). See [`Roller`] for sequences.
pub fn roll(start: [f64; 2], dir: [f64; 2], t: f64) -> Result<RolledPoint, MetricError> {
    Roller::new(start, dir)?.at(t)
}
