//! The billiard in a floor plan (docs/MATH.md section 9): unit speed,
//! direction `(+-c, +-s)`, reflected at every wall of free space.
//!
//! For a slope `s/c` irrational in cell units the path equidistributes over
//! the area of free space, obstacles and all; the default is the golden
//! slope `(sqrt5 - 1)/2`, badly approximable, for which Beck and Chen prove
//! the optimal covering rate (docs/floorplans.md). The walk is exact: see
//! the `walker` module for the unfolded coordinates and the corner rule.
//!
//! ```
//! use ldc_floor::{Billiard, BilliardOptions, FloorMap, TextOptions};
//! let room = FloorMap::from_text("....\n....\n....\n", &TextOptions::default()).unwrap();
//! let b = Billiard::new(&room, &BilliardOptions::default()).unwrap();
//! assert_eq!(b.start(), [0.5, 0.5]); // the centre of the bottom-left free cell
//! // The wall-to-wall polyline: vertices at the reflections.
//! let v: Vec<_> = b.polyline(20.0).unwrap().collect();
//! assert_eq!(v[0].s, 0.0);
//! assert!((v.last().unwrap().s - 20.0).abs() < 1e-12);
//! // every vertex but the ends is on a wall of the 4 x 3 room
//! for p in &v[1..v.len() - 1] {
//!     let on_wall = [p.x[0], 4.0 - p.x[0], p.x[1], 3.0 - p.x[1]].iter().any(|d| d.abs() < 1e-12);
//!     assert!(on_wall);
//! }
//! // Samples at equal arc length, x in map coordinates, p normalised to the box.
//! let s: Vec<_> = b.samples(0.5, 20.0).unwrap().collect();
//! assert_eq!(s.len(), 41);
//! assert!((s[8].p[0] - s[8].x[0] / 4.0).abs() < 1e-15);
//! ```

mod iter;
mod walker;

pub use iter::{CurvePoint, PolylineIter, SampleIter, Trace};

use crate::error::BilliardError;
use crate::FloorMap;
use walker::{Grid, Line, Walker};

/// The golden slope `(sqrt5 - 1)/2`.
pub const GOLDEN_SLOPE: f64 = 0.618_033_988_749_894_9;

/// Largest number of cell crossings of one path (counters stay exact).
pub const MAX_CROSSINGS: u64 = 1 << 52;

/// Options of a [`Billiard`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BilliardOptions {
    /// Direction `(c, s)` in map coordinates, signs included; only the ratio
    /// matters (default `(1, (sqrt5 - 1)/2)`, the golden slope).
    pub direction: [f64; 2],
    /// Start in map coordinates (default: the centre of the free cell
    /// nearest the lower-left corner of the map).
    pub start: Option<[f64; 2]>,
}

impl Default for BilliardOptions {
    fn default() -> Self {
        BilliardOptions {
            direction: [1.0, GOLDEN_SLOPE],
            start: None,
        }
    }
}

/// A billiard path in a floor map (module docs).
#[derive(Clone, Debug)]
pub struct Billiard<'m> {
    map: &'m FloorMap,
    grid: Grid,
    line: Line,
    cell: (i64, i64),
    signs: (i64, i64),
    start: [f64; 2],
    unit: [f64; 2],
}

impl<'m> Billiard<'m> {
    /// Validate the options against the map.
    pub fn new(map: &'m FloorMap, options: &BilliardOptions) -> Result<Self, BilliardError> {
        let [c, s] = options.direction;
        if !(c.is_finite() && s.is_finite()) || (c == 0.0 && s == 0.0) {
            return Err(BilliardError::Direction { c, s });
        }
        let start = match options.start {
            Some(p) => p,
            None => {
                let (i, j) = map.first_free_cell();
                map.centre(i, j)
            }
        };
        let signs = (if c < 0.0 { -1 } else { 1 }, if s < 0.0 { -1 } else { 1 });
        let (cell, off) = locate(map, start, signs)?;
        let line = Line::new(off[0], off[1], c.abs(), s.abs(), map.cell());
        let n = c.hypot(s);
        Ok(Billiard {
            map,
            grid: Grid::new(map),
            line,
            cell,
            signs,
            start,
            unit: [c / n, s / n],
        })
    }

    /// The map.
    pub fn map(&self) -> &FloorMap {
        self.map
    }

    /// The start point (map coordinates).
    pub fn start(&self) -> [f64; 2] {
        self.start
    }

    /// The initial unit direction.
    pub fn direction(&self) -> [f64; 2] {
        self.unit
    }

    fn walker(&self) -> Walker {
        Walker::new(&self.line, &self.grid, self.cell, self.signs)
    }

    /// Map coordinates of a walker position in cell units.
    fn to_map(&self, u: [f64; 2]) -> [f64; 2] {
        self.map.grid_point(u[0], u[1])
    }

    fn point(&self, s: f64, u: [f64; 2]) -> CurvePoint {
        let x = self.to_map(u);
        CurvePoint {
            s,
            p: self.map.normalise(x),
            x,
        }
    }

    /// The exact wall-to-wall polyline of the first `length` units of arc
    /// length: the start, every reflection, and the end point.
    pub fn polyline(&self, length: f64) -> Result<PolylineIter<'_, 'm>, BilliardError> {
        self.check_length(length)?;
        Ok(PolylineIter::new(self, length))
    }

    /// Samples at arc lengths `0, ds, 2 ds, ... <= length`.
    pub fn samples(&self, ds: f64, length: f64) -> Result<SampleIter<'_, 'm>, BilliardError> {
        self.check_length(length)?;
        if !(ds.is_finite() && ds > 0.0) {
            return Err(BilliardError::Parameter {
                name: "step",
                value: ds,
                valid: "a finite step > 0 is needed",
            });
        }
        Ok(SampleIter::new(self, ds, length))
    }

    /// The position at arc length `s` (walks the cells from the start).
    pub fn position(&self, s: f64) -> Result<[f64; 2], BilliardError> {
        self.check_length(s)?;
        let mut w = self.walker();
        let tau = s / self.line.s_per_tau;
        w.advance(&self.line, &self.grid, tau);
        Ok(self.to_map(w.place(self.line.offsets_at(s, w.kx, w.ky))))
    }

    fn check_length(&self, length: f64) -> Result<(), BilliardError> {
        if !(length.is_finite() && length >= 0.0) {
            return Err(BilliardError::Parameter {
                name: "length",
                value: length,
                valid: "a finite length >= 0 is needed",
            });
        }
        let cells = length / self.map.cell() * (self.unit[0].abs() + self.unit[1].abs());
        if cells > MAX_CROSSINGS as f64 {
            return Err(BilliardError::TooLong { max: MAX_CROSSINGS });
        }
        Ok(())
    }
}

/// The cell (in the direction of motion) and the unfolded offsets of a
/// start point, or why it is not in the interior of free space.
fn locate(
    map: &FloorMap,
    p: [f64; 2],
    signs: (i64, i64),
) -> Result<((i64, i64), [f64; 2]), BilliardError> {
    if !(p[0].is_finite() && p[1].is_finite()) {
        return Err(BilliardError::StartNotFinite { x: p[0], y: p[1] });
    }
    let u = map.to_cell_units(p);
    let (nx, ny) = map.size();
    let err = |what| BilliardError::StartOutside {
        x: p[0],
        y: p[1],
        what,
    };
    if !(u[0] >= 0.0 && u[1] >= 0.0 && u[0] <= nx as f64 && u[1] <= ny as f64) {
        return Err(err("outside the map"));
    }
    // the cells whose closure holds the point on each axis
    let around = |v: f64| {
        let f = v.floor();
        if v.fract() == 0.0 {
            vec![f as i64 - 1, f as i64]
        } else {
            vec![f as i64]
        }
    };
    let (ci, cj) = (around(u[0]), around(u[1]));
    let all_free = ci.iter().all(|&i| cj.iter().all(|&j| map.is_free_at(i, j)));
    if !all_free {
        let any_free = ci.iter().any(|&i| cj.iter().any(|&j| map.is_free_at(i, j)));
        return Err(err(if any_free {
            "on a wall"
        } else {
            "in an occupied cell"
        }));
    }
    let (i, fx) = axis_offset(u[0], signs.0);
    let (j, fy) = axis_offset(u[1], signs.1);
    Ok(((i, j), [fx, fy]))
}

/// The cell index in the direction of motion and the offset travelled in it.
fn axis_offset(v: f64, sign: i64) -> (i64, f64) {
    if sign > 0 {
        let i = v.floor();
        (i as i64, v - i)
    } else {
        let i = v.ceil() - 1.0;
        (i as i64, 1.0 - (v - i))
    }
}

#[cfg(test)]
mod tests;
