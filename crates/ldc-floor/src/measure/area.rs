//! The area of free space in anchored boxes, `A(a, b) = |Omega ∩ [0, a] x [0, b]|`
//! in cell units (docs/floorplans.md, "Discrepancy relative to the domain").
//!
//! With `P(i, j)` the number of free cells in columns `< i` and rows `< j`,
//! `A` is the bilinear interpolant of `P` on the grid: on the cell
//! `[i, i+1] x [j, j+1]`, with `a = i + alpha`, `b = j + beta`,
//!
//! ```text
//! A = P(i,j) + alpha (P(i+1,j) - P(i,j)) + beta (P(i,j+1) - P(i,j)) + alpha beta f(i,j),
//! ```
//!
//! `f(i,j) = P(i+1,j+1) - P(i+1,j) - P(i,j+1) + P(i,j)` being 1 if the cell
//! is free and 0 if not. `A` is continuous and piecewise bilinear, with kinks
//! on the grid lines only.

use crate::FloorMap;

/// Prefix counts of free cells and the bilinear area function.
#[derive(Clone, Debug)]
pub(crate) struct AreaTable {
    nx: usize,
    ny: usize,
    /// `P(i, j)` at `j * (nx + 1) + i`.
    p: Vec<u64>,
}

/// `A` on one grid cell: `p00 + px (a - x0) + py (b - y0) + pxy (a - x0)(b - y0)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bilinear {
    pub x0: f64,
    pub y0: f64,
    pub p00: f64,
    pub px: f64,
    pub py: f64,
    pub pxy: f64,
}

impl Bilinear {
    #[inline]
    pub fn eval(&self, a: f64, b: f64) -> f64 {
        let (u, v) = (a - self.x0, b - self.y0);
        self.p00 + self.px * u + self.py * v + self.pxy * u * v
    }
}

impl AreaTable {
    pub fn new(map: &FloorMap) -> Self {
        let (nx, ny) = map.size();
        let w = nx + 1;
        let mut p = vec![0u64; w * (ny + 1)];
        for j in 0..ny {
            let mut row = 0u64;
            for i in 0..nx {
                row += u64::from(map.is_free(i, j));
                p[(j + 1) * w + i + 1] = p[j * w + i + 1] + row;
            }
        }
        AreaTable { nx, ny, p }
    }

    fn at(&self, i: usize, j: usize) -> f64 {
        self.p[j * (self.nx + 1) + i] as f64
    }

    /// The bilinear piece of the grid cell holding `(a, b)` (clamped to the
    /// map; on a grid line either neighbour gives the same values there).
    pub fn piece(&self, a: f64, b: f64) -> Bilinear {
        let i = (a.floor().max(0.0) as usize).min(self.nx - 1);
        let j = (b.floor().max(0.0) as usize).min(self.ny - 1);
        let (p00, p10, p01, p11) = (
            self.at(i, j),
            self.at(i + 1, j),
            self.at(i, j + 1),
            self.at(i + 1, j + 1),
        );
        Bilinear {
            x0: i as f64,
            y0: j as f64,
            p00,
            px: p10 - p00,
            py: p01 - p00,
            pxy: p11 - p10 - p01 + p00,
        }
    }

    /// `A(a, b)`, for `(a, b)` in the map (cell units).
    pub fn area(&self, a: f64, b: f64) -> f64 {
        self.piece(a, b).eval(a, b)
    }
}
