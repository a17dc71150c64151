//! The cell walk of the billiard on the square-tiled surface
//! (docs/MATH.md section 9; docs/floorplans.md, "The cell walk").
//!
//! Unfolded, the billiard is the straight line `X = fx0 + tau ax`,
//! `Y = fy0 + tau ay` (cell units, `ax, ay >= 0` the absolute direction
//! components, `fx0, fy0` in `[0, 1)` the start's offsets in its cell,
//! measured along the direction of motion). Every time `X` passes an
//! integer the ball crosses a vertical grid line: into the neighbour cell
//! if it is free, otherwise it is reflected and stays (the x velocity
//! flips). The `k`-th crossing of vertical lines is at `X = k` whatever
//! happened before, so the walk keeps only integer counters `kx, ky`, the
//! cell and the velocity signs; positions are computed from the counters in
//! closed form (double-double), so no error accumulates along the path.
//!
//! Which crossing comes next is decided in `f64` with a safety margin and,
//! when the two are closer than the margin, exactly (the sign of
//! `(kx + 1 - fx0) ay - (ky + 1 - fy0) ax` as an exact sum of products). An
//! exact tie is a grid vertex: it is processed as the x crossing followed
//! by the y crossing. That is the limit of the paths started at
//! `fx0 + eps` as `eps -> 0+` (every x crossing comes a little earlier), so
//! the corner rule is a genuine one-sided limit of billiard paths: at a
//! convex corner both components flip, at a straight wall the normal one
//! does, and at a reflex corner (270 degrees) the ball continues as if it
//! had passed the vertex on the side where the vertical line is met first.

use ldc_core::{two_prod, two_sum, Dd};

/// Relative margin under which the `f64` crossing times are not trusted.
const MARGIN: f64 = 1e-12;

/// The padded occupancy grid the walk reads: one byte per cell, a border of
/// occupied cells around the map, row-major from the bottom.
#[derive(Clone, Debug)]
pub(crate) struct Grid {
    pub stride: usize,
    pub free: Vec<bool>,
}

impl Grid {
    pub fn new(map: &crate::FloorMap) -> Self {
        let (nx, ny) = map.size();
        let stride = nx + 2;
        let mut free = vec![false; stride * (ny + 2)];
        for j in 0..ny {
            for i in 0..nx {
                free[(j + 1) * stride + i + 1] = map.is_free(i, j);
            }
        }
        Grid { stride, free }
    }

    pub fn index(&self, i: i64, j: i64) -> usize {
        (j + 1) as usize * self.stride + (i + 1) as usize
    }
}

/// The constant data of one billiard: the unfolded line.
#[derive(Clone, Debug)]
pub(crate) struct Line {
    /// Start offsets along the motion, in `[0, 1)`.
    pub fx0: f64,
    pub fy0: f64,
    /// Absolute direction components (any scale; zero allowed, not both).
    pub ax: f64,
    pub ay: f64,
    /// `1/ax`, `fx0/ax` (`tau` of the k-th x crossing is `k/ax - fx0/ax`).
    inv_ax: f64,
    bx: f64,
    inv_ay: f64,
    by: f64,
    /// Cells per unit of arc length along x and y (double-double).
    pub ux: Dd,
    pub uy: Dd,
    /// `ay / ax` and `ax / ay` (double-double; 0 where undefined).
    ryx: Dd,
    rxy: Dd,
    /// Arc length (map units) per unit of `tau`.
    pub s_per_tau: f64,
}

impl Line {
    /// `cell` is the map's cell side (arc length is in map units).
    pub fn new(fx0: f64, fy0: f64, ax: f64, ay: f64, cell: f64) -> Self {
        let norm = ax.hypot(ay);
        let (inv_ax, bx) = if ax > 0.0 {
            (1.0 / ax, fx0 / ax)
        } else {
            (0.0, 0.0)
        };
        let (inv_ay, by) = if ay > 0.0 {
            (1.0 / ay, fy0 / ay)
        } else {
            (0.0, 0.0)
        };
        let len = Dd::from(ax) * Dd::from(ax) + Dd::from(ay) * Dd::from(ay);
        let per = len.sqrt().scale(cell);
        let ratio = |a: f64, b: f64| {
            if b > 0.0 {
                Dd::from(a) / Dd::from(b)
            } else {
                Dd::ZERO
            }
        };
        Line {
            fx0,
            fy0,
            ax,
            ay,
            inv_ax,
            bx,
            inv_ay,
            by,
            ux: Dd::from(ax) / per,
            uy: Dd::from(ay) / per,
            ryx: ratio(ay, ax),
            rxy: ratio(ax, ay),
            s_per_tau: norm * cell,
        }
    }

    /// `tau` of the `k`-th vertical-line crossing (`f64::MAX`: never).
    #[inline(always)]
    fn tx(&self, k: u64) -> f64 {
        if self.ax > 0.0 {
            (k as f64).mul_add(self.inv_ax, -self.bx)
        } else {
            f64::MAX
        }
    }

    #[inline(always)]
    fn ty(&self, k: u64) -> f64 {
        if self.ay > 0.0 {
            (k as f64).mul_add(self.inv_ay, -self.by)
        } else {
            f64::MAX
        }
    }

    /// Exact comparison of the `kx`-th x crossing with the `ky`-th y
    /// crossing: `Less` if the x crossing comes first.
    fn order(&self, kx: u64, ky: u64) -> std::cmp::Ordering {
        let (a, b) = two_prod(kx as f64, self.ay);
        let (c, d) = two_prod(self.fx0, self.ay);
        let (e, f) = two_prod(ky as f64, self.ax);
        let (g, h) = two_prod(self.fy0, self.ax);
        exact_sign(&[a, b, -c, -d, -e, -f, g, h])
    }

    /// Unfolded y offset in its cell at the `k`-th x crossing, `ky` y
    /// crossings done: `fy0 + (k - fx0) ay/ax - ky`.
    fn y_at_x(&self, k: u64, ky: u64) -> f64 {
        let t = (Dd::from(k as f64) - Dd::from(self.fx0)) * self.ryx;
        ((t + Dd::from(self.fy0)) - Dd::from(ky as f64))
            .to_f64()
            .clamp(0.0, 1.0)
    }

    fn x_at_y(&self, k: u64, kx: u64) -> f64 {
        let t = (Dd::from(k as f64) - Dd::from(self.fy0)) * self.rxy;
        ((t + Dd::from(self.fx0)) - Dd::from(kx as f64))
            .to_f64()
            .clamp(0.0, 1.0)
    }

    /// Unfolded offsets at arc length `s` with `kx, ky` crossings done.
    pub fn offsets_at(&self, s: f64, kx: u64, ky: u64) -> [f64; 2] {
        let x = (self.ux.scale(s) + Dd::from(self.fx0)) - Dd::from(kx as f64);
        let y = (self.uy.scale(s) + Dd::from(self.fy0)) - Dd::from(ky as f64);
        [x.to_f64().clamp(0.0, 1.0), y.to_f64().clamp(0.0, 1.0)]
    }
}

/// Sign of an exact sum of doubles (Shewchuk's expansion sum with zero
/// elimination; the largest component of the expansion has the sign).
fn exact_sign(terms: &[f64; 8]) -> std::cmp::Ordering {
    let mut e = [0.0f64; 9];
    let mut len = 0;
    for &b in terms {
        let mut q = b;
        let mut k = 0;
        let mut out = [0.0f64; 9];
        for &c in &e[..len] {
            let (s, h) = two_sum(q, c);
            if h != 0.0 {
                out[k] = h;
                k += 1;
            }
            q = s;
        }
        if q != 0.0 {
            out[k] = q;
            k += 1;
        }
        e = out;
        len = k;
    }
    if len == 0 {
        std::cmp::Ordering::Equal
    } else {
        e[len - 1].total_cmp(&0.0)
    }
}

/// What one step of the walk did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Hit {
    /// Reflected on a vertical wall (x flipped).
    X,
    /// Reflected on a horizontal wall.
    Y,
    /// Both components flipped (a convex corner).
    Both,
}

/// A reflection: where (cell units) and when.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Wall {
    pub tau: f64,
    pub at: [f64; 2],
    pub hit: Hit,
}

/// The moving state: cell, velocity signs, crossing counters.
#[derive(Clone, Debug)]
pub(crate) struct Walker {
    pub i: i64,
    pub j: i64,
    idx: usize,
    pub sx: i64,
    pub sy: i64,
    pub kx: u64,
    pub ky: u64,
    tx: f64,
    ty: f64,
    /// Cell crossings done.
    pub crossings: u64,
}

/// Which crossing comes next.
enum Next {
    X,
    Y,
    Corner,
}

impl Walker {
    pub fn new(line: &Line, grid: &Grid, cell: (i64, i64), signs: (i64, i64)) -> Self {
        Walker {
            i: cell.0,
            j: cell.1,
            idx: grid.index(cell.0, cell.1),
            sx: signs.0,
            sy: signs.1,
            kx: 0,
            ky: 0,
            tx: line.tx(1),
            ty: line.ty(1),
            crossings: 0,
        }
    }

    /// `tau` of the next crossing.
    #[inline(always)]
    pub fn next_tau(&self) -> f64 {
        self.tx.min(self.ty)
    }

    #[inline(always)]
    fn next(&self, line: &Line) -> Next {
        let d = self.tx - self.ty;
        if d < -MARGIN * self.ty {
            Next::X
        } else if d > MARGIN * self.tx {
            Next::Y
        } else {
            match line.order(self.kx + 1, self.ky + 1) {
                std::cmp::Ordering::Less => Next::X,
                std::cmp::Ordering::Greater => Next::Y,
                std::cmp::Ordering::Equal => Next::Corner,
            }
        }
    }

    /// Cross the next vertical line; `true` if reflected.
    #[inline(always)]
    fn cross_x(&mut self, line: &Line, grid: &Grid) -> bool {
        self.kx += 1;
        self.crossings += 1;
        self.tx = line.tx(self.kx + 1);
        let n = (self.idx as i64 + self.sx) as usize;
        if grid.free[n] {
            self.idx = n;
            self.i += self.sx;
            false
        } else {
            self.sx = -self.sx;
            true
        }
    }

    #[inline(always)]
    fn cross_y(&mut self, line: &Line, grid: &Grid) -> bool {
        self.ky += 1;
        self.crossings += 1;
        self.ty = line.ty(self.ky + 1);
        let step = self.sy * grid.stride as i64;
        let n = (self.idx as i64 + step) as usize;
        if grid.free[n] {
            self.idx = n;
            self.j += self.sy;
            false
        } else {
            self.sy = -self.sy;
            true
        }
    }

    /// Actual cell-unit position from unfolded offsets.
    pub fn place(&self, off: [f64; 2]) -> [f64; 2] {
        let x = if self.sx > 0 { off[0] } else { 1.0 - off[0] };
        let y = if self.sy > 0 { off[1] } else { 1.0 - off[1] };
        [self.i as f64 + x, self.j as f64 + y]
    }

    /// Walk until the next reflection, or until the next crossing would be
    /// after `tau_end` or more than `max_crossings` crossings are done.
    pub fn next_wall(
        &mut self,
        line: &Line,
        grid: &Grid,
        tau_end: f64,
        max_crossings: u64,
    ) -> Option<Wall> {
        while self.next_tau() <= tau_end && self.crossings < max_crossings {
            match self.next(line) {
                Next::X => {
                    if self.cross_x(line, grid) {
                        let tau = line.tx(self.kx);
                        let off = [0.0, line.y_at_x(self.kx, self.ky)];
                        return Some(self.wall(tau, off, Hit::X));
                    }
                }
                Next::Y => {
                    if self.cross_y(line, grid) {
                        let tau = line.ty(self.ky);
                        let off = [line.x_at_y(self.ky, self.kx), 0.0];
                        return Some(self.wall(tau, off, Hit::Y));
                    }
                }
                Next::Corner => {
                    let tau = line.tx(self.kx + 1);
                    let fx = self.cross_x(line, grid);
                    let fy = self.cross_y(line, grid);
                    let hit = match (fx, fy) {
                        (false, false) => continue,
                        (true, false) => Hit::X,
                        (false, true) => Hit::Y,
                        (true, true) => Hit::Both,
                    };
                    return Some(self.wall(tau, [0.0, 0.0], hit));
                }
            }
        }
        None
    }

    /// Advance through every crossing up to `tau` (no reflection reported).
    pub fn advance(&mut self, line: &Line, grid: &Grid, tau: f64) {
        while self.next_wall(line, grid, tau, u64::MAX).is_some() {}
    }

    fn wall(&self, tau: f64, off: [f64; 2], hit: Hit) -> Wall {
        Wall {
            tau,
            at: self.place(off),
            hit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cmp::Ordering;

    #[test]
    fn exact_sign_sees_what_f64_rounds_away() {
        let big = 2f64.powi(60);
        assert_eq!(
            exact_sign(&[big, 1.0, -big, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Ordering::Greater
        );
        assert_eq!(
            exact_sign(&[big, -1.0, -big, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Ordering::Less
        );
        assert_eq!(
            exact_sign(&[0.1, 0.2, -0.1, -0.2, 0.0, 0.0, 0.0, 0.0]),
            Ordering::Equal
        );
        assert_eq!(
            exact_sign(&[1e-300, 1e300, -1e300, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Ordering::Greater
        );
    }

    #[test]
    fn crossing_order_is_exact_for_slope_one() {
        // slope 1 from (0.25, 0.25): every crossing is a tie
        let l = Line::new(0.25, 0.25, 1.0, 1.0, 1.0);
        for k in 1..1000u64 {
            assert_eq!(l.order(k, k), Ordering::Equal);
            assert_eq!(l.order(k, k + 1), Ordering::Less);
        }
        // a start offset 1 ulp larger in x makes every x crossing earlier
        let l = Line::new(0.25 + f64::EPSILON / 4.0, 0.25, 1.0, 1.0, 1.0);
        assert_eq!(l.order(1_000_000, 1_000_000), Ordering::Less);
    }
}
