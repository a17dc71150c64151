//! Largest and smallest `Phi` over dyadic blocks of cut cells: level `l`
//! holds the extremes over squares of `2^l x 2^l` cells, so the extremes
//! over a product of two dyadic ranges are a few lookups.

use crate::measure::star::Grid2;

/// A dyadic range of cells: `[idx 2^lev, (idx + 1) 2^lev)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Range {
    pub lev: u8,
    pub idx: u32,
}

impl Range {
    /// The whole axis of `n` cells.
    pub fn root(n: usize) -> Range {
        let mut lev = 0u8;
        while (1usize << lev) < n {
            lev += 1;
        }
        Range { lev, idx: 0 }
    }

    pub fn first(self) -> usize {
        (self.idx as usize) << self.lev
    }

    pub fn last(self) -> usize {
        (((self.idx as usize) + 1) << self.lev) - 1
    }

    pub fn children(self) -> [Range; 2] {
        let lev = self.lev - 1;
        [
            Range {
                lev,
                idx: 2 * self.idx,
            },
            Range {
                lev,
                idx: 2 * self.idx + 1,
            },
        ]
    }
}

struct Level {
    w: usize,
    h: usize,
    max: Vec<f64>,
    min: Vec<f64>,
}

pub(crate) struct Pyramid {
    levels: Vec<Level>,
}

impl Level {
    /// The next level: extremes over 2 x 2 blocks.
    fn halve(&self) -> Level {
        let (w, h) = (self.w.div_ceil(2), self.h.div_ceil(2));
        let mut max = vec![f64::NEG_INFINITY; w * h];
        let mut min = vec![f64::INFINITY; w * h];
        for j in 0..self.h {
            for i in 0..self.w {
                let (s, t) = (j * self.w + i, (j / 2) * w + i / 2);
                max[t] = max[t].max(self.max[s]);
                min[t] = min[t].min(self.min[s]);
            }
        }
        Level { w, h, max, min }
    }
}

impl Pyramid {
    pub fn new(g: &Grid2) -> Self {
        let mut levels = vec![Level {
            w: g.nxc,
            h: g.nyc,
            max: g.max.clone(),
            min: g.min.clone(),
        }];
        loop {
            let top = &levels[levels.len() - 1];
            if top.w <= 1 && top.h <= 1 {
                break;
            }
            let next = top.halve();
            levels.push(next);
        }
        Pyramid { levels }
    }

    /// `(max, min)` of `Phi` over the cells `x in xr`, `y in yr`
    /// (`(-inf, +inf)` if the ranges hold no cell).
    pub fn extremes(&self, xr: Range, yr: Range) -> (f64, f64) {
        let l = (xr.lev.min(yr.lev) as usize).min(self.levels.len() - 1);
        let lev = &self.levels[l];
        let (x0, x1) = (
            xr.first() >> l,
            (xr.last() >> l).min(lev.w.saturating_sub(1)),
        );
        let (y0, y1) = (
            yr.first() >> l,
            (yr.last() >> l).min(lev.h.saturating_sub(1)),
        );
        let (mut mx, mut mn) = (f64::NEG_INFINITY, f64::INFINITY);
        if x0 >= lev.w || y0 >= lev.h {
            return (mx, mn);
        }
        for j in y0..=y1 {
            for i in x0..=x1 {
                mx = mx.max(lev.max[j * lev.w + i]);
                mn = mn.min(lev.min[j * lev.w + i]);
            }
        }
        (mx, mn)
    }
}
