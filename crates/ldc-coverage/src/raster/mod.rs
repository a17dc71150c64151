//! The first-hit raster (docs/coverage.md, section Raster).
//!
//! The domain's bounding box is cut into pixels aligned with the domain and
//! the pixels into square tiles of [`TILE`] x [`TILE`]. Each pixel gets one
//! sample point, uniform in the pixel (seeded per tile, so the samples do
//! not depend on the thread count). A segment is bucketed to the tiles its
//! capsule of radius `r + D` meets (`D` the pixel diagonal); a tile runs its
//! segments row by row over the pixels their capsule covers and keeps, per
//! pixel, the smallest first hit for the radii `r`, `r + D` and `r - D`.
//! The cost is the area the footprint sweeps, in pixels, plus one pass over
//! the domain's pixels; nothing is proportional to pixels times segments.

mod capsule;
mod tally;
mod tile;

pub(crate) use tally::Tally;

use crate::domain::PixelGrid;
use crate::path::Segment;
use ldc_core::{Meter, Stop};
use std::sync::atomic::{AtomicU64, Ordering};

/// Tile side in pixels.
pub(crate) const TILE: usize = 64;

/// One raster pass.
pub(crate) struct Pass<'a> {
    /// The pieces of the path.
    pub segs: &'a [Segment],
    /// The pixels.
    pub grid: PixelGrid<'a>,
    /// Sensor radius.
    pub radius: f64,
    /// Levels (arc lengths), sorted ascending, the last one the path's end.
    pub levels: &'a [f64],
    /// Seed of the sample points.
    pub seed: u64,
}

/// A pass stopped by the budget: why, and how many tiles were done.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Interrupted {
    pub stop: Stop,
    pub done: usize,
    pub total: usize,
}

/// The tiles of a grid.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tiles {
    nx: usize,
    ny: usize,
}

impl Tiles {
    fn of(grid: &PixelGrid<'_>) -> Self {
        Tiles {
            nx: grid.n[0].div_ceil(TILE),
            ny: grid.n[1].div_ceil(TILE),
        }
    }

    fn count(&self) -> usize {
        self.nx * self.ny
    }
}

impl Pass<'_> {
    fn outer(&self) -> f64 {
        self.radius + self.grid.diagonal()
    }

    /// Segment indices per tile (compressed rows, segment order inside a
    /// tile): a segment goes to every tile its outer capsule meets.
    fn buckets(&self, tiles: Tiles) -> (Vec<usize>, Vec<u32>) {
        let rho = self.outer();
        let th = TILE as f64 * self.grid.pixel[1];
        let tw = TILE as f64 * self.grid.pixel[0];
        let (ox, oy) = (self.grid.origin[0], self.grid.origin[1]);
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(self.segs.len() * 2);
        for (si, g) in self.segs.iter().enumerate() {
            let (ylo, yhi) = (g.a[1].min(g.b[1]) - rho, g.a[1].max(g.b[1]) + rho);
            let Some((tj0, tj1)) = cell_range((ylo - oy) / th, (yhi - oy) / th, tiles.ny) else {
                continue;
            };
            for tj in tj0..=tj1 {
                let y0 = oy + tj as f64 * th;
                let Some((xa, xb)) = capsule::strip_x_range(g, rho, y0, y0 + th) else {
                    continue;
                };
                let Some((ti0, ti1)) = cell_range((xa - ox) / tw, (xb - ox) / tw, tiles.nx) else {
                    continue;
                };
                for ti in ti0..=ti1 {
                    pairs.push(((tj * tiles.nx + ti) as u32, si as u32));
                }
            }
        }
        // counting sort by tile, stable in segment order
        let mut start = vec![0usize; tiles.count() + 1];
        for &(t, _) in &pairs {
            start[t as usize + 1] += 1;
        }
        for t in 0..tiles.count() {
            start[t + 1] += start[t];
        }
        let mut fill = start.clone();
        let mut list = vec![0u32; pairs.len()];
        for &(t, s) in &pairs {
            list[fill[t as usize]] = s;
            fill[t as usize] += 1;
        }
        (start, list)
    }

    /// Run the pass (on the current rayon pool when `parallel`): the tally
    /// of every pixel of the domain, or the budget stop. One unit of work is
    /// one pixel tested against one segment.
    pub fn run(&self, parallel: bool, meter: &Meter) -> Result<(Tally, u64), Interrupted> {
        let tiles = Tiles::of(&self.grid);
        let (start, list) = self.buckets(tiles);
        let work = AtomicU64::new(0);
        let one = |t: usize| -> Option<Tally> {
            if meter.check(work.load(Ordering::Relaxed)).is_some() {
                return None;
            }
            let (tally, w) = tile::run(self, tiles, t, &list[start[t]..start[t + 1]]);
            work.fetch_add(w, Ordering::Relaxed);
            Some(tally)
        };
        let n = tiles.count();
        let results: Vec<Option<Tally>> = ldc_core::par::map_range(parallel, n, one);
        let work = work.into_inner();
        let done = results.iter().filter(|r| r.is_some()).count();
        if done < n {
            return Err(Interrupted {
                stop: meter.check(work).unwrap_or(Stop::Work),
                done,
                total: n,
            });
        }
        let mut total = Tally::new(self.levels.len());
        for t in results.iter().flatten() {
            total.merge(t);
        }
        Ok((total, work))
    }
}

/// The cells `floor(a) ..= floor(b)` of `0..n` (clamped), or `None` when
/// `[a, b]` misses `[0, n)`. Truncation is the floor for the non-negative
/// values it is applied to (no `floor` call, which is a library call on
/// the baseline instruction set).
#[inline(always)]
pub(crate) fn cell_range(a: f64, b: f64, n: usize) -> Option<(usize, usize)> {
    if !(b >= 0.0 && a < n as f64) {
        return None;
    }
    Some((
        (a.max(0.0) as usize).min(n - 1),
        (b.min(n as f64 - 0.5) as usize).min(n - 1),
    ))
}
