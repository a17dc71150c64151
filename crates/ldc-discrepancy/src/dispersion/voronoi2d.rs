//! The exact dispersion in 2D: each point's Voronoi cell, clipped to the
//! square, by half-planes of its neighbours taken ring by ring from a
//! bucket grid until no farther point can cut the cell (a bisector at
//! distance `|x_j - x_i| / 2` cuts only if that is below the cell's
//! radius). The largest distance from a point to a vertex of its cell is
//! the dispersion (docs/qmc.md, "Dispersion").

use super::{dist2, nearest, Dispersion};
use crate::{Bounds, DiscrepancyError, PointSet};
use ldc_core::search::same;
use ldc_core::{Meter, Par};

/// Points per budget check and per parallel chunk.
const CHUNK: usize = 1 << 12;

struct Grid<'a> {
    p: &'a PointSet<'a>,
    g: usize,
    /// Start of each bucket in `order` (`g * g + 1` entries).
    start: Vec<u32>,
    order: Vec<u32>,
}

impl<'a> Grid<'a> {
    fn new(p: &'a PointSet<'a>) -> Self {
        let g = ((p.n() as f64 / 2.0).sqrt() as usize).clamp(1, 1 << 12);
        let cell = |x: &[f64]| bucket(x[0], g) + g * bucket(x[1], g);
        let mut count = vec![0u32; g * g + 1];
        for x in p.iter() {
            count[cell(x) + 1] += 1;
        }
        for b in 0..g * g {
            count[b + 1] += count[b];
        }
        let mut fill = count.clone();
        let mut order = vec![0u32; p.n()];
        for (i, x) in p.iter().enumerate() {
            let c = cell(x);
            order[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }
        Grid {
            p,
            g,
            start: count,
            order,
        }
    }

    fn bucket_points(&self, bx: usize, by: usize) -> &[u32] {
        let b = bx + self.g * by;
        &self.order[self.start[b] as usize..self.start[b + 1] as usize]
    }

    /// The farthest vertex of the cell of point `i` and its squared distance.
    fn cell(&self, i: usize, poly: &mut Vec<[f64; 2]>, tmp: &mut Vec<[f64; 2]>) -> (f64, [f64; 2]) {
        let xi = self.p.point(i);
        let xi = [xi[0], xi[1]];
        poly.clear();
        poly.extend_from_slice(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        let (g, h) = (self.g as isize, 1.0 / self.g as f64);
        let (bx, by) = (
            bucket(xi[0], self.g) as isize,
            bucket(xi[1], self.g) as isize,
        );
        let mut r = 0isize;
        loop {
            for (cx, cy) in ring(bx, by, r) {
                if cx < 0 || cy < 0 || cx >= g || cy >= g {
                    continue;
                }
                for &j in self.bucket_points(cx as usize, cy as usize) {
                    let xj = self.p.point(j as usize);
                    if j as usize != i && !(same(xj[0], xi[0]) && same(xj[1], xi[1])) {
                        clip(poly, tmp, xi, [xj[0], xj[1]]);
                    }
                }
            }
            let (r2, _) = farthest(poly, xi);
            // points of ring r + 1 are at least r buckets away
            let reach = r as f64 * h;
            if r >= g || reach * reach >= 4.0 * r2 {
                return farthest(poly, xi);
            }
            r += 1;
        }
    }
}

fn bucket(x: f64, g: usize) -> usize {
    ((x * g as f64) as usize).min(g - 1)
}

/// The buckets at Chebyshev distance `r` from `(bx, by)`.
fn ring(bx: isize, by: isize, r: isize) -> impl Iterator<Item = (isize, isize)> {
    let side = (-r..=r).flat_map(move |t| {
        let mut v = vec![(bx + t, by - r)];
        if r > 0 {
            v.push((bx + t, by + r));
        }
        v
    });
    let inner = (-r + 1..r).flat_map(move |t| [(bx - r, by + t), (bx + r, by + t)]);
    side.chain(inner)
}

/// Keep the part of `poly` nearer to `xi` than to `xj` (Sutherland-Hodgman).
fn clip(poly: &mut Vec<[f64; 2]>, tmp: &mut Vec<[f64; 2]>, xi: [f64; 2], xj: [f64; 2]) {
    let dir = [xj[0] - xi[0], xj[1] - xi[1]];
    let m = [(xi[0] + xj[0]) / 2.0, (xi[1] + xj[1]) / 2.0];
    let side = |u: [f64; 2]| (u[0] - m[0]) * dir[0] + (u[1] - m[1]) * dir[1];
    tmp.clear();
    let k = poly.len();
    for a in 0..k {
        let (p, q) = (poly[a], poly[(a + 1) % k]);
        let (sp, sq) = (side(p), side(q));
        if sp <= 0.0 {
            tmp.push(p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            let t = sp / (sp - sq);
            tmp.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
    }
    std::mem::swap(poly, tmp);
}

fn farthest(poly: &[[f64; 2]], xi: [f64; 2]) -> (f64, [f64; 2]) {
    let mut best = (f64::NEG_INFINITY, xi);
    for &v in poly {
        let d = dist2(&v, &xi);
        if d > best.0 {
            best = (d, v);
        }
    }
    best
}

pub(super) fn run(p: &PointSet, par: Par, meter: &Meter) -> Result<Dispersion, DiscrepancyError> {
    let grid = Grid::new(p);
    let chunks: Vec<usize> = (0..p.n()).step_by(CHUNK).collect();
    let stopped = std::sync::atomic::AtomicBool::new(false);
    let run = |s: usize| -> Option<(f64, [f64; 2])> {
        if meter.interrupted().is_some() {
            stopped.store(true, std::sync::atomic::Ordering::Relaxed);
            return None;
        }
        let (mut poly, mut tmp) = (Vec::new(), Vec::new());
        let mut best = (f64::NEG_INFINITY, [0.0; 2]);
        for i in s..(s + CHUNK).min(p.n()) {
            let c = grid.cell(i, &mut poly, &mut tmp);
            if c.0 > best.0 {
                best = c;
            }
        }
        Some(best)
    };
    let found = par.install(|| par.map(chunks, run))?;
    let mut best = (f64::NEG_INFINITY, [0.0; 2]);
    for c in found.into_iter().flatten() {
        if c.0 > best.0 {
            best = c;
        }
    }
    let point = vec![best.1[0].clamp(0.0, 1.0), best.1[1].clamp(0.0, 1.0)];
    // the value of the point found, recomputed against every point
    let v = nearest(p, &point);
    let bounds = if stopped.into_inner() {
        let stop = meter.interrupted().unwrap_or(ldc_core::Stop::Time);
        Bounds::stopped(v, 2f64.sqrt(), stop, "voronoi-2d")
    } else {
        Bounds::exact(v, "voronoi-2d")
    };
    Ok(Dispersion { bounds, point })
}
