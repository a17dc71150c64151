//! One tile of the raster: its sample points, the first hits of its
//! segments at them, and its tally (docs/coverage.md, section Raster).
//!
//! The whole tile runs inside one [`ldc_core::simd::dispatch`], so that the
//! per-pixel loop is compiled for AVX2 where the CPU has it; the loop has no
//! branch and no reduction, so both code paths give the same bits.

use super::capsule::{hit_from as hit, Capsule};
use super::{cell_range, Pass, Tally, Tiles, TILE};
use crate::path::Segment;
use ldc_core::simd::{dispatch, Kernel};
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The tally and the work of tile `t`.
pub(super) fn run(pass: &Pass<'_>, tiles: Tiles, t: usize, bucket: &[u32]) -> (Tally, u64) {
    dispatch(Job {
        pass,
        tiles,
        t,
        bucket,
    })
}

struct Job<'a> {
    pass: &'a Pass<'a>,
    tiles: Tiles,
    t: usize,
    bucket: &'a [u32],
}

impl Kernel for Job<'_> {
    type Output = (Tally, u64);
    #[inline(always)]
    fn run(self) -> (Tally, u64) {
        self.tile()
    }
}

/// Squared radii `r + D`, `r`, `r - D` (the last negative when `D >= r`:
/// then no pixel is certainly reached, which the certificate reports).
struct Radii {
    outer: f64,
    o2: f64,
    r2: f64,
    i2: f64,
}

impl Radii {
    #[inline(always)]
    fn new(r: f64, d: f64) -> Self {
        let inner = r - d;
        Radii {
            outer: r + d,
            o2: (r + d) * (r + d),
            r2: r * r,
            i2: if inner > 0.0 { inner * inner } else { -1.0 },
        }
    }
}

/// Per-pixel first hits of one tile (radii `r`, `r + D`, `r - D`).
struct Buffers {
    est: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Buffers {
    #[inline(always)]
    fn new(n: usize) -> Self {
        Buffers {
            est: vec![f64::INFINITY; n],
            lo: vec![f64::INFINITY; n],
            hi: vec![f64::INFINITY; n],
        }
    }

    /// The first hits of segment `g` at the samples of `span` (the kernel).
    #[inline(always)]
    fn span(
        &mut self,
        g: &Segment,
        xs: &[f64],
        ys: &[f64],
        span: std::ops::Range<usize>,
        r: &Radii,
    ) {
        let est = &mut self.est[span.clone()];
        let lo = &mut self.lo[span.clone()];
        let hi = &mut self.hi[span.clone()];
        let pts = xs[span.clone()].iter().zip(&ys[span]);
        let ([ax, ay], [ux, uy], len, s0) = (g.a, g.u, g.len, g.s0);
        // nothing to gain where every pixel is certainly reached before
        // this segment starts (segments come in path order)
        if hi.iter().fold(f64::NEG_INFINITY, |m, &v| m.max(v)) <= s0 {
            return;
        }
        for (((e, l), h), (&x, &y)) in est.iter_mut().zip(lo).zip(hi).zip(pts) {
            let (wx, wy) = (x - ax, y - ay);
            let proj = wx * ux + wy * uy;
            let perp = wx * uy - wy * ux;
            let p2 = perp * perp;
            *l = l.min(hit(proj, p2, r.o2, len, s0));
            *e = e.min(hit(proj, p2, r.r2, len, s0));
            *h = h.min(hit(proj, p2, r.i2, len, s0));
        }
    }
}

impl Job<'_> {
    #[inline(always)]
    fn tile(&self) -> (Tally, u64) {
        let p = self.pass;
        let (ti, tj) = (self.t % self.tiles.nx, self.t / self.tiles.nx);
        let (i0, j0) = (ti * TILE, tj * TILE);
        let w = TILE.min(p.grid.n[0] - i0);
        let h = TILE.min(p.grid.n[1] - j0);
        let mut tally = Tally::new(p.levels.len());
        let free: Option<Vec<bool>> = p.grid.has_holes().then(|| {
            (0..w * h)
                .map(|k| p.grid.free(i0 + k % w, j0 + k / w))
                .collect()
        });
        let n_free = free
            .as_ref()
            .map_or(w * h, |f| f.iter().filter(|&&b| b).count()) as u64;
        if n_free == 0 {
            return (tally, 0);
        }
        if self.bucket.is_empty() {
            tally.add_unreached(n_free, p.levels);
            return (tally, 0);
        }
        let (xs, ys) = self.samples(i0, j0, w, h);
        let mut bufs = Buffers::new(w * h);
        let radii = Radii::new(p.radius, p.grid.diagonal());
        let [hx, hy] = p.grid.pixel;
        let [ox, oy] = p.grid.origin;
        let mut work = 0u64;
        for &si in self.bucket {
            let g = &p.segs[si as usize];
            let cap = Capsule::new(g, radii.outer);
            let (ylo, yhi) = cap.y_range();
            let Some((ja, jb)) = cell_range((ylo - oy) / hy, (yhi - oy) / hy, p.grid.n[1]) else {
                continue;
            };
            let (ja, jb) = (ja.max(j0), jb.min(j0 + h - 1));
            // each grid line's cut serves the rows below and above it
            let mut lower = cap.line(oy + ja as f64 * hy);
            for j in ja..=jb {
                let (y0, y1) = (oy + j as f64 * hy, oy + (j + 1) as f64 * hy);
                let upper = cap.line(y1);
                let range = cap.strip(lower, upper, y0, y1);
                lower = upper;
                let Some((xa, xb)) = range else {
                    continue;
                };
                let Some((ia, ib)) = cell_range((xa - ox) / hx, (xb - ox) / hx, p.grid.n[0]) else {
                    continue;
                };
                let (ia, ib) = (ia.max(i0), ib.min(i0 + w - 1));
                if ia > ib {
                    continue;
                }
                let row = (j - j0) * w;
                let span = row + ia - i0..row + ib - i0 + 1;
                work += span.len() as u64;
                bufs.span(g, &xs, &ys, span, &radii);
            }
        }
        tally.add_tile(&bufs.est, &bufs.lo, &bufs.hi, free.as_deref(), p.levels);
        (tally, work)
    }

    /// Sample points uniform in each pixel, one 64-bit draw per pixel, from
    /// the tile's own stream of the seed.
    #[inline(always)]
    fn samples(&self, i0: usize, j0: usize, w: usize, h: usize) -> (Vec<f64>, Vec<f64>) {
        let p = self.pass;
        let mut rng = ChaCha8Rng::seed_from_u64(p.seed);
        rng.set_stream(self.t as u64);
        let [hx, hy] = p.grid.pixel;
        let [ox, oy] = p.grid.origin;
        let mut xs = Vec::with_capacity(w * h);
        let mut ys = Vec::with_capacity(w * h);
        const U32: f64 = 1.0 / 4294967296.0;
        for j in j0..j0 + h {
            for i in i0..i0 + w {
                let v = rng.next_u64();
                let (fx, fy) = (
                    ((v >> 32) as f64 + 0.5) * U32,
                    ((v as u32) as f64 + 0.5) * U32,
                );
                xs.push(ox + (i as f64 + fx) * hx);
                ys.push(oy + (j as f64 + fy) * hy);
            }
        }
        (xs, ys)
    }
}
