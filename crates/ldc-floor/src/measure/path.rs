//! A path on a map, in cell units: validated, and walked cell by cell.
//!
//! Measures work in cell units (`u = (x - ox)/h`), where grid lines are
//! integers; local discrepancies `l/L - A/|Omega|` are ratios and do not
//! change. Vertex coordinates within [`SNAP`] cell units of a grid line are
//! put on it, so that a vertex written as `ox + h k` in map coordinates
//! (which rounds) lies exactly on the wall it touches.

use crate::error::MeasureError;
use crate::FloorMap;

/// Snapping tolerance, in cell units: the map's one rule for points on
/// walls (`ldc_floor::map`, "Points on walls").
pub use crate::map::SNAP;

/// A straight piece in cell units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Seg {
    pub a: [f64; 2],
    pub b: [f64; 2],
    /// Length in cell units.
    pub len: f64,
}

/// A validated path in cell units: positive-length segments in the closed
/// free region.
#[derive(Clone, Debug)]
pub(crate) struct CellPath {
    pub segs: Vec<Seg>,
    /// Total length in cell units.
    pub total: f64,
}

fn snap(v: f64) -> f64 {
    let r = v.round();
    if (v - r).abs() <= SNAP {
        r
    } else {
        v
    }
}

/// One piece of a segment inside one cell, or on a grid line between two.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Piece {
    /// Parameter range along the segment.
    pub t0: f64,
    pub t1: f64,
    /// The cell holding the piece; on a grid line, the two cells beside it.
    pub cells: [(i64, i64); 2],
    /// Whether the piece lies on a grid line (then `cells` are both sides).
    pub on_line: bool,
}

/// The pieces of `a -> b` (cell units), in order along it; zero-length
/// pieces (through a grid vertex) are skipped. Crossings closer than
/// [`SNAP`] cell units along the segment are one crossing: through a
/// vertex the two lines' parameters differ by rounding, and the sliver
/// between them would land in a diagonal cell the segment only touches.
/// Cost: the cells crossed.
pub(crate) fn pieces(a: [f64; 2], b: [f64; 2], mut f: impl FnMut(Piece)) {
    let d = [b[0] - a[0], b[1] - a[1]];
    // parameters where the segment crosses grid lines, per axis, in order
    let mut ts: Vec<f64> = vec![0.0, 1.0];
    for k in 0..2 {
        if d[k] != 0.0 {
            let (lo, hi) = (a[k].min(b[k]), a[k].max(b[k]));
            let mut g = lo.floor() + 1.0;
            while g < hi {
                ts.push((g - a[k]) / d[k]);
                g += 1.0;
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    let len = d[0].hypot(d[1]);
    ts.dedup_by(|t, kept| (*t - *kept) * len <= SNAP);
    let n = ts.len();
    if n < 2 {
        ts = vec![0.0, 1.0];
    } else {
        ts[n - 1] = 1.0;
    }
    for w in ts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        if t1 <= t0 {
            continue;
        }
        let tm = 0.5 * (t0 + t1);
        let m = [a[0] + tm * d[0], a[1] + tm * d[1]];
        let axis_line = (0..2).find(|&k| d[k] == 0.0 && a[k].fract() == 0.0);
        let c = (m[0].floor() as i64, m[1].floor() as i64);
        let piece = match axis_line {
            Some(0) => Piece {
                t0,
                t1,
                cells: [(a[0] as i64 - 1, c.1), (a[0] as i64, c.1)],
                on_line: true,
            },
            Some(_) => Piece {
                t0,
                t1,
                cells: [(c.0, a[1] as i64 - 1), (c.0, a[1] as i64)],
                on_line: true,
            },
            None => Piece {
                t0,
                t1,
                cells: [c, c],
                on_line: false,
            },
        };
        f(piece);
    }
}

impl CellPath {
    /// Validate map-coordinate vertices: finite, at least one positive
    /// length, every segment in the closed free region.
    pub fn new(map: &FloorMap, vertices: &[[f64; 2]]) -> Result<Self, MeasureError> {
        let mut pts = Vec::with_capacity(vertices.len());
        for (index, &p) in vertices.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(MeasureError::NotFinite {
                    index,
                    x: p[0],
                    y: p[1],
                });
            }
            let u = map.to_cell_units(p);
            pts.push([snap(u[0]), snap(u[1])]);
        }
        let mut segs = Vec::with_capacity(pts.len().saturating_sub(1));
        let mut total = 0.0;
        for (index, w) in pts.windows(2).enumerate() {
            let (a, b) = (w[0], w[1]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            if len <= 0.0 {
                continue;
            }
            if let Some(t) = first_outside(map, a, b) {
                let q = map.grid_point(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
                return Err(MeasureError::Outside {
                    index,
                    x: q[0],
                    y: q[1],
                });
            }
            segs.push(Seg { a, b, len });
            total += len;
        }
        if segs.is_empty() {
            return Err(MeasureError::ZeroLength);
        }
        Ok(CellPath { segs, total })
    }
}

/// Parameter of a point of `a -> b` outside the closed free region, if any.
fn first_outside(map: &FloorMap, a: [f64; 2], b: [f64; 2]) -> Option<f64> {
    let mut out = None;
    let free = |c: (i64, i64)| map.is_free_at(c.0, c.1);
    pieces(a, b, |p| {
        let ok = free(p.cells[0]) || (p.on_line && free(p.cells[1]));
        if !ok && out.is_none() {
            out = Some(0.5 * (p.t0 + p.t1));
        }
    });
    out
}

/// Whether `a -> b` (map coordinates) stays in free space and never passes
/// between two occupied cells through a grid vertex (a pinch point, where
/// two free cells touch only at a corner). Used to check planned paths.
pub fn segment_in_free(map: &FloorMap, a: [f64; 2], b: [f64; 2]) -> bool {
    let (ua, ub) = (map.to_cell_units(a), map.to_cell_units(b));
    let (ua, ub) = ([snap(ua[0]), snap(ua[1])], [snap(ub[0]), snap(ub[1])]);
    let free = |c: (i64, i64)| map.is_free_at(c.0, c.1);
    let mut ok = true;
    let mut prev: Option<(i64, i64)> = None;
    pieces(ua, ub, |p| {
        ok &= free(p.cells[0]) || (p.on_line && free(p.cells[1]));
        if !p.on_line {
            if let Some(q) = prev {
                let c = p.cells[0];
                // diagonal step through a vertex: one side cell must be free
                if q.0 != c.0 && q.1 != c.1 {
                    ok &= free((q.0, c.1)) || free((c.0, q.1));
                }
            }
            prev = Some(p.cells[0]);
        }
    });
    ok
}
