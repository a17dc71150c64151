//! Cut lines, extended coordinates, and the anchored length function
//! `S(a, b) = l(C ∩ [0, a] x [0, b])` (cell units).
//!
//! *Extended coordinates.* A segment lying in the line `x = v` is inside a
//! box whose edge is at `v` or not, depending on whether the edge is closed.
//! Every value `v` therefore has two copies `v^- < v^+` (as in
//! ldc-discrepancy's exact algorithms): an upper box edge at `v^+` holds
//! what lies on `x = v`, one at `v^-` does not; a lower edge at `v^-` holds
//! it, one at `v^+` does not. All box limits live on this extended line.
//!
//! *Cuts.* On each axis the cuts are the grid lines and the vertex
//! coordinates of the path. The extended line splits into cells: the point
//! `v_0^-`, the open intervals `(v_{k-1}, v_k)` (whose closures run from
//! `v_{k-1}^+` to `v_k^-`), and the point `v_m^+`. Inside a cell no vertex
//! and no grid line passes, which is what makes the local models of the
//! `model` module exact.

use super::path::{CellPath, Seg};
use super::same;
use ldc_core::geom::clip_interval;
use ldc_core::sum::DdSum;

pub(crate) use ldc_core::search::Ext;

/// Extended cell `c` of an axis: its closure `[lo, hi]` (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Span {
    pub lo: Ext,
    pub hi: Ext,
    /// Cut indices of `lo.x` and `hi.x`.
    pub lo_k: usize,
    pub hi_k: usize,
}

/// The cuts of one axis.
#[derive(Clone, Debug)]
pub(crate) struct Axis {
    pub cuts: Vec<f64>,
}

impl Axis {
    /// Grid lines `0..=n` and the vertex coordinates of the path on `axis`.
    pub fn new(path: &CellPath, axis: usize, n: usize) -> Self {
        let mut cuts: Vec<f64> = (0..=n).map(|k| k as f64).collect();
        for s in &path.segs {
            cuts.push(s.a[axis]);
            cuts.push(s.b[axis]);
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|a, b| a.total_cmp(b).is_eq());
        Axis { cuts }
    }

    /// Number of extended cells, `cuts + 1`.
    pub fn cells(&self) -> usize {
        self.cuts.len() + 1
    }

    /// Closure of cell `c`.
    pub fn span(&self, c: usize) -> Span {
        let m = self.cuts.len() - 1;
        if c == 0 {
            let e = Ext {
                x: self.cuts[0],
                plus: false,
            };
            Span {
                lo: e,
                hi: e,
                lo_k: 0,
                hi_k: 0,
            }
        } else if c <= m {
            Span {
                lo: Ext {
                    x: self.cuts[c - 1],
                    plus: true,
                },
                hi: Ext {
                    x: self.cuts[c],
                    plus: false,
                },
                lo_k: c - 1,
                hi_k: c,
            }
        } else {
            let e = Ext {
                x: self.cuts[m],
                plus: true,
            };
            Span {
                lo: e,
                hi: e,
                lo_k: m,
                hi_k: m,
            }
        }
    }

    /// The interval cells overlapping the open range `(lo, hi)`.
    pub fn cells_in(&self, lo: f64, hi: f64) -> std::ops::RangeInclusive<usize> {
        let first = self.cuts.partition_point(|&c| c <= lo).max(1);
        let last = self
            .cuts
            .partition_point(|&c| c < hi)
            .min(self.cuts.len() - 1);
        first..=last
    }
}

/// Whether a segment lying in the line `coordinate = v` is in `[.., e]`.
#[inline]
pub(crate) fn below(v: f64, e: Ext) -> bool {
    e.holds_below(v)
}

/// Length of one segment in the anchored box `[0^-, a] x [0^-, b]`.
pub(crate) fn seg_star(s: &Seg, a: Ext, b: Ext) -> f64 {
    for (k, e) in [a, b].into_iter().enumerate() {
        if same(s.a[k], s.b[k]) && !below(s.a[k], e) {
            return 0.0;
        }
    }
    match clip_interval(&s.a, &s.b, &[f64::NEG_INFINITY; 2], &[a.x, b.x]) {
        Some((t0, t1)) => (t1 - t0) * s.len,
        None => 0.0,
    }
}

/// `S(a, b)`, by clipping every segment (`O(n)`).
pub(crate) fn star_length(path: &CellPath, a: Ext, b: Ext) -> f64 {
    let mut acc = DdSum::new();
    for s in &path.segs {
        acc.add(seg_star(s, a, b));
    }
    acc.value().to_f64()
}

/// `[S(x_k^-, b), S(x_k^+, b)]` for every cut `x_k` of `xs`: one sweep in x
/// over the pieces of the path below `b` (`O(n log n + cuts)`).
pub(crate) fn level(path: &CellPath, xs: &Axis, b: Ext) -> Vec<[f64; 2]> {
    // (x, slope change, step)
    let mut ev: Vec<(f64, f64, f64)> = Vec::with_capacity(2 * path.segs.len());
    for s in &path.segs {
        let horizontal = same(s.a[1], s.b[1]);
        if horizontal && !below(s.a[1], b) {
            continue;
        }
        let (t0, t1) = if horizontal {
            (0.0, 1.0)
        } else {
            match clip_interval(&s.a, &s.b, &[f64::NEG_INFINITY; 2], &[f64::INFINITY, b.x]) {
                Some(t) => t,
                None => continue,
            }
        };
        let len = (t1 - t0) * s.len;
        if len <= 0.0 {
            continue;
        }
        let x0 = s.a[0] + t0 * (s.b[0] - s.a[0]);
        let x1 = s.a[0] + t1 * (s.b[0] - s.a[0]);
        let (lo, hi) = (x0.min(x1), x0.max(x1));
        if hi > lo {
            let slope = len / (hi - lo);
            ev.push((lo, slope, 0.0));
            ev.push((hi, -slope, 0.0));
        } else {
            ev.push((lo, 0.0, len));
        }
    }
    ev.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut out = Vec::with_capacity(xs.cuts.len());
    let mut acc = DdSum::new();
    let (mut slope, mut pos) = (0.0f64, f64::NEG_INFINITY);
    let mut e = 0;
    for &x in &xs.cuts {
        while e < ev.len() && ev[e].0 < x {
            if pos > f64::NEG_INFINITY {
                acc.add(slope * (ev[e].0 - pos));
            }
            pos = ev[e].0;
            slope += ev[e].1;
            acc.add(ev[e].2);
            e += 1;
        }
        if pos > f64::NEG_INFINITY {
            acc.add(slope * (x - pos));
        }
        pos = x;
        let minus = acc.value().to_f64();
        while e < ev.len() && same(ev[e].0, x) {
            slope += ev[e].1;
            acc.add(ev[e].2);
            e += 1;
        }
        out.push([minus, acc.value().to_f64()]);
    }
    out
}
