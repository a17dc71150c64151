//! Outputs of the billiard: the wall-to-wall polyline and equal-arc-length
//! samples, as iterators of [`CurvePoint`] (the workspace's curve contract:
//! arc length `s`, `p` normalised to the map's bounding box, `x` in map
//! coordinates), and a budgeted [`Trace`].

use super::walker::{Hit, Walker};
use super::Billiard;
use crate::error::BilliardError;
use ldc_core::Budget;

/// One point of a curve: arc length, normalised position, map position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// Arc length from the start (map units).
    pub s: f64,
    /// Position normalised to the map's bounding box (`[0, 1]^2`).
    pub p: [f64; 2],
    /// Position in map coordinates.
    pub x: [f64; 2],
}

/// The vertices of the wall-to-wall polyline (see [`Billiard::polyline`]).
#[derive(Clone, Debug)]
pub struct PolylineIter<'b, 'm> {
    b: &'b Billiard<'m>,
    w: Walker,
    length: f64,
    tau_end: f64,
    stage: u8,
}

impl<'b, 'm> PolylineIter<'b, 'm> {
    pub(super) fn new(b: &'b Billiard<'m>, length: f64) -> Self {
        PolylineIter {
            b,
            w: b.walker(),
            length,
            tau_end: length / b.line.s_per_tau,
            stage: 0,
        }
    }

    /// Cell crossings so far.
    pub fn crossings(&self) -> u64 {
        self.w.crossings
    }
}

impl Iterator for PolylineIter<'_, '_> {
    type Item = CurvePoint;

    fn next(&mut self) -> Option<CurvePoint> {
        match self.stage {
            0 => {
                self.stage = if self.length > 0.0 { 1 } else { 2 };
                let x = self.b.start;
                Some(CurvePoint {
                    s: 0.0,
                    p: self.b.map.normalise(x),
                    x,
                })
            }
            1 => {
                let line = &self.b.line;
                if let Some(wall) = self.w.next_wall(line, &self.b.grid, self.tau_end, u64::MAX) {
                    let s = (wall.tau * line.s_per_tau).min(self.length);
                    return Some(self.b.point(s, wall.at));
                }
                self.stage = 2;
                let off = line.offsets_at(self.length, self.w.kx, self.w.ky);
                Some(self.b.point(self.length, self.w.place(off)))
            }
            _ => None,
        }
    }
}

/// Samples at equal arc length (see [`Billiard::samples`]).
#[derive(Clone, Debug)]
pub struct SampleIter<'b, 'm> {
    b: &'b Billiard<'m>,
    w: Walker,
    ds: f64,
    n: u64,
    count: u64,
}

impl<'b, 'm> SampleIter<'b, 'm> {
    pub(super) fn new(b: &'b Billiard<'m>, ds: f64, length: f64) -> Self {
        let mut count = (length / ds).floor() as u64 + 1;
        while count > 1 && (count - 1) as f64 * ds > length {
            count -= 1;
        }
        SampleIter {
            b,
            w: b.walker(),
            ds,
            n: 0,
            count,
        }
    }

    /// Number of samples in all.
    pub fn total(&self) -> u64 {
        self.count
    }
}

impl Iterator for SampleIter<'_, '_> {
    type Item = CurvePoint;

    fn next(&mut self) -> Option<CurvePoint> {
        if self.n >= self.count {
            return None;
        }
        let s = self.n as f64 * self.ds;
        self.n += 1;
        let line = &self.b.line;
        self.w.advance(line, &self.b.grid, s / line.s_per_tau);
        let off = line.offsets_at(s, self.w.kx, self.w.ky);
        Some(self.b.point(s, self.w.place(off)))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let r = (self.count - self.n) as usize;
        (r, Some(r))
    }
}

/// A billiard path collected under a budget.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The polyline's vertices: start, reflections, end.
    pub vertices: Vec<CurvePoint>,
    /// Cell crossings (grid lines passed, reflections included).
    pub crossings: u64,
    /// Reflections on one wall (one velocity component flipped).
    pub reflections: u64,
    /// Convex corners hit exactly (both components flipped).
    pub corners: u64,
}

/// Crossings between two looks at the budget.
const CHUNK: u64 = 1 << 16;

impl Billiard<'_> {
    /// The polyline of [`Billiard::polyline`], collected, with counts. The
    /// budget's work unit is one cell crossing.
    pub fn trace(&self, length: f64, budget: &Budget) -> Result<Trace, BilliardError> {
        self.check_length(length)?;
        let meter = budget.start();
        let mut w = self.walker();
        let tau_end = length / self.line.s_per_tau;
        let mut t = Trace {
            vertices: vec![CurvePoint {
                s: 0.0,
                p: self.map.normalise(self.start),
                x: self.start,
            }],
            crossings: 0,
            reflections: 0,
            corners: 0,
        };
        let mut next_check = CHUNK;
        loop {
            match w.next_wall(&self.line, &self.grid, tau_end, next_check) {
                Some(wall) => {
                    match wall.hit {
                        Hit::Both => t.corners += 1,
                        _ => t.reflections += 1,
                    }
                    let s = (wall.tau * self.line.s_per_tau).min(length);
                    t.vertices.push(self.point(s, wall.at));
                }
                None if w.crossings >= next_check => {}
                None => break,
            }
            if w.crossings >= next_check {
                next_check = w.crossings.saturating_add(CHUNK);
                if let Some(stop) = meter.check(w.crossings) {
                    return Err(BilliardError::Budget {
                        stop: stop.name(),
                        crossings: w.crossings,
                        reached: t.vertices.last().map_or(0.0, |v| v.s),
                        length,
                    });
                }
            }
        }
        if length > 0.0 {
            let off = self.line.offsets_at(length, w.kx, w.ky);
            t.vertices.push(self.point(length, w.place(off)));
        }
        t.crossings = w.crossings;
        Ok(t)
    }
}
