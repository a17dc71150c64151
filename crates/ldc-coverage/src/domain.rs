//! Flat domains made of axis-aligned cells (docs/MATH.md sections 8 and 9):
//! the unit square, a rectangle, and the free cells of an occupancy grid (a
//! floor plan, `ldc_floor::FloorMap`).
//!
//! What the coverage raster needs from a domain is its area, its bounding
//! box, and a pixel grid *aligned* with it: every pixel lies entirely inside
//! or entirely outside the domain, so the only raster error comes from the
//! sensor footprint's boundary (docs/coverage.md, section Accuracy).

use crate::error::DomainError;
use ldc_floor::{segment_in_free, FloorMap};
use std::fmt;

/// An axis-aligned rectangle `[lo_x, hi_x] x [lo_y, hi_y]` (closed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    lo: [f64; 2],
    hi: [f64; 2],
}

impl Rect {
    /// The rectangle with corners `lo` and `hi` (finite, `lo < hi`).
    pub fn new(lo: [f64; 2], hi: [f64; 2]) -> Result<Self, DomainError> {
        let ok = (0..2).all(|i| lo[i].is_finite() && hi[i].is_finite() && lo[i] < hi[i]);
        if !ok {
            return Err(DomainError::Rect { lo, hi });
        }
        Ok(Rect { lo, hi })
    }

    /// `[0, 1]^2`.
    pub fn unit() -> Self {
        Rect {
            lo: [0.0, 0.0],
            hi: [1.0, 1.0],
        }
    }

    /// Lower-left corner.
    pub fn lo(&self) -> [f64; 2] {
        self.lo
    }

    /// Upper-right corner.
    pub fn hi(&self) -> [f64; 2] {
        self.hi
    }

    /// Side lengths `(width, height)`.
    pub fn size(&self) -> [f64; 2] {
        [self.hi[0] - self.lo[0], self.hi[1] - self.lo[1]]
    }

    /// Area.
    pub fn area(&self) -> f64 {
        let [w, h] = self.size();
        w * h
    }

    /// Whether `p` lies in the closed rectangle.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        (0..2).all(|i| self.lo[i] <= p[i] && p[i] <= self.hi[i])
    }

    /// The first axis (0 or 1) on which `p` is outside, if any.
    fn outside_axis(&self, p: [f64; 2]) -> Option<usize> {
        (0..2).find(|&i| !(self.lo[i] <= p[i] && p[i] <= self.hi[i]))
    }
}

/// Whether `p` lies in a closed free cell of `map`: the map's one rule for
/// points on walls (`FloorMap::contains`: within `ldc_floor::SNAP` cell
/// units of a grid line, the cells on both sides count), the rule every
/// reader of paths on a map uses.
fn floor_contains(map: &FloorMap, p: [f64; 2]) -> bool {
    map.contains(p)
}

/// A flat domain `Omega` (docs/MATH.md sections 8 and 9).
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Domain {
    /// `[0, 1]^2`.
    #[default]
    UnitSquare,
    /// An axis-aligned rectangle.
    Rect(Rect),
    /// The free cells of an occupancy grid (a floor plan).
    Floor(FloorMap),
}

impl fmt::Display for Domain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Domain::UnitSquare => write!(f, "[0, 1] x [0, 1]"),
            Domain::Rect(r) => write!(f, "[{}, {}] x [{}, {}]", r.lo[0], r.hi[0], r.lo[1], r.hi[1]),
            Domain::Floor(m) => {
                let (lo, hi) = m.bbox();
                write!(
                    f,
                    "floor plan of {} free cells of side {} in [{}, {}] x [{}, {}]",
                    m.free_cells(),
                    m.cell(),
                    lo[0],
                    hi[0],
                    lo[1],
                    hi[1]
                )
            }
        }
    }
}

impl Domain {
    /// `|Omega|`.
    pub fn area(&self) -> f64 {
        match self {
            Domain::UnitSquare => 1.0,
            Domain::Rect(r) => r.area(),
            Domain::Floor(m) => m.area(),
        }
    }

    /// The bounding rectangle.
    pub fn bbox(&self) -> Rect {
        match self {
            Domain::UnitSquare => Rect::unit(),
            Domain::Rect(r) => *r,
            Domain::Floor(m) => {
                let (lo, hi) = m.bbox();
                Rect { lo, hi }
            }
        }
    }

    /// The rectangle, when the domain is one (the unit square included).
    pub fn as_rect(&self) -> Option<Rect> {
        match self {
            Domain::UnitSquare => Some(Rect::unit()),
            Domain::Rect(r) => Some(*r),
            Domain::Floor(_) => None,
        }
    }

    /// Whether `p` lies in the closed domain.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        match self {
            Domain::Floor(m) => floor_contains(m, p),
            _ => self.bbox().contains(p),
        }
    }

    /// The column (1 = x, 2 = y) to blame when `p` is outside, or `None`
    /// when it is inside.
    pub(crate) fn outside_column(&self, p: [f64; 2]) -> Option<usize> {
        match self.bbox().outside_axis(p) {
            Some(ax) => Some(ax + 1),
            None if self.contains(p) => None,
            None => Some(1),
        }
    }

    /// Whether the segment `a -> b` lies in the closed domain (in a floor
    /// plan: `ldc_floor::segment_in_free`, which also refuses to slip
    /// between two obstacles through a grid vertex).
    pub fn contains_segment(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        match self {
            Domain::Floor(m) => segment_in_free(m, a, b),
            // convex: the endpoints decide
            _ => self.contains(a) && self.contains(b),
        }
    }

    /// The pixel grid aligned with the domain whose pixels have sides at
    /// most `h` (rectangles: the sides divided into whole numbers of pixels;
    /// grids: each cell divided into `m x m` pixels).
    pub(crate) fn pixel_grid(&self, h: f64) -> PixelGrid<'_> {
        match self {
            Domain::Floor(g) => {
                let m = (g.cell() / h).ceil().max(1.0) as usize;
                let p = g.cell() / m as f64;
                let (nx, ny) = g.size();
                PixelGrid {
                    origin: g.origin(),
                    pixel: [p, p],
                    n: [nx * m, ny * m],
                    cells: Some((g, m)),
                }
            }
            _ => {
                let r = self.bbox();
                let [w, ht] = r.size();
                let nx = (w / h).ceil().max(1.0) as usize;
                let ny = (ht / h).ceil().max(1.0) as usize;
                PixelGrid {
                    origin: r.lo,
                    pixel: [w / nx as f64, ht / ny as f64],
                    n: [nx, ny],
                    cells: None,
                }
            }
        }
    }

    /// The number of pixels [`Domain::pixel_grid`] would make (without
    /// making it), for the size check.
    pub(crate) fn pixel_count(&self, h: f64) -> u128 {
        match self {
            Domain::Floor(g) => {
                let m = (g.cell() / h).ceil().max(1.0) as u128;
                let (nx, ny) = g.size();
                nx as u128 * ny as u128 * m * m
            }
            _ => {
                let [w, ht] = self.bbox().size();
                ((w / h).ceil().max(1.0) as u128) * ((ht / h).ceil().max(1.0) as u128)
            }
        }
    }
}

/// Pixels aligned with a domain: pixel `(i, j)` is
/// `[ox + i hx, ox + (i+1) hx] x [oy + j hy, oy + (j+1) hy]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PixelGrid<'a> {
    pub origin: [f64; 2],
    pub pixel: [f64; 2],
    pub n: [usize; 2],
    cells: Option<(&'a FloorMap, usize)>,
}

impl PixelGrid<'_> {
    /// Whether pixel `(i, j)` belongs to the domain.
    #[inline]
    pub fn free(&self, i: usize, j: usize) -> bool {
        match self.cells {
            None => true,
            Some((g, m)) => g.is_free(i / m, j / m),
        }
    }

    /// Whether some pixels of the grid lie outside the domain.
    #[inline]
    pub fn has_holes(&self) -> bool {
        self.cells.is_some_and(|(g, _)| {
            let (nx, ny) = g.size();
            g.free_cells() < nx * ny
        })
    }

    /// The pixel diagonal: the largest distance between two points of one
    /// pixel.
    pub fn diagonal(&self) -> f64 {
        self.pixel[0].hypot(self.pixel[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rect_and_grid_basics() {
        assert!(Rect::new([0.0, 0.0], [0.0, 1.0]).is_err());
        assert!(Rect::new([0.0, f64::NAN], [1.0, 1.0]).is_err());
        let r = Rect::new([1.0, 2.0], [3.0, 3.0]).unwrap();
        assert_relative_eq!(Domain::Rect(r).area(), 2.0);
        assert_eq!(Domain::Rect(r).outside_column([0.5, 2.5]), Some(1));
        assert_eq!(Domain::Rect(r).outside_column([1.5, 3.5]), Some(2));
        assert_eq!(Domain::Rect(r).outside_column([3.0, 3.0]), None);
        // L-shaped room: free cells (0,0), (1,0), (1,1).
        let d = Domain::Floor(room());
        assert_relative_eq!(d.area(), 0.75);
        assert!(d.contains([0.25, 0.25]) && d.contains([0.75, 0.75]));
        assert!(!d.contains([0.25, 0.75]) && !d.contains([1.25, 0.25]));
        // on the edge between the occupied cell (0,1) and the free (0,0)
        assert!(d.contains([0.25, 0.5]));
        assert_eq!(d.outside_column([0.25, 0.75]), Some(1));
        // through the occupied corner cell: out; around it: in
        assert!(!d.contains_segment([0.1, 0.4], [0.4, 0.9]));
        assert!(d.contains_segment([0.1, 0.25], [0.75, 0.25]));
        assert!(d.contains_segment([0.75, 0.1], [0.75, 0.9]));
        // along the wall between the free (0,0) and the occupied (0,1)
        assert!(d.contains_segment([0.0, 0.5], [0.5, 0.5]));
    }

    fn room() -> FloorMap {
        let o = ldc_floor::TextOptions {
            cell: 0.5,
            origin: [0.0, 0.0],
        };
        FloorMap::from_text("#.\n..\n", &o).unwrap()
    }

    #[test]
    fn pixel_grids_are_aligned() {
        let d = Domain::Rect(Rect::new([0.0, 0.0], [1.0, 0.3]).unwrap());
        let p = d.pixel_grid(0.07);
        assert_eq!(p.n, [15, 5]);
        assert_relative_eq!(p.pixel[0] * 15.0, 1.0, max_relative = 1e-15);
        assert_relative_eq!(p.pixel[1] * 5.0, 0.3, max_relative = 1e-15);
        assert_eq!(d.pixel_count(0.07), 75);
        let d = Domain::Floor(room());
        let p = d.pixel_grid(0.2);
        assert_eq!(p.n, [6, 6]);
        assert!(p.free(0, 0) && p.free(5, 5) && !p.free(2, 3) && p.free(3, 3));
        let free = (0..6)
            .flat_map(|i| (0..6).map(move |j| (i, j)))
            .filter(|&(i, j)| p.free(i, j))
            .count();
        assert_relative_eq!(
            free as f64 * p.pixel[0] * p.pixel[1],
            d.area(),
            max_relative = 1e-14
        );
    }
}
