//! The corner models of the cells of the vertex grid ([`Grid2`]), built
//! row by row from strip scans (module docs of `extreme2d`, *Cost*).

use super::*;

/// The part of [`root_bound`] owed to the two corners of one x parameter
/// (`c1` in cell `i`: `x = 0`; `r1` in cell `j`: `x = 1`) for a fixed y
/// cell pair: `(k0, c_x, c2, c3, kmin, kmax)` (`kmin, kmax` divided by `L`).
pub(super) fn half_bound(x: usize, ya: &Grid2, yb: &Grid2, ltot: f64) -> [f64; 6] {
    let mut h = [0.0f64; 6];
    for &(i, j, sg) in &CORNERS {
        if i != x {
            continue;
        }
        let g = if j == 3 { yb } else { ya };
        let (al, be, ga) = g.aff;
        h[0] += sg * al;
        h[1] += sg * be;
        h[j] += sg * ga;
        let (lo, hi) = (g.krange.0 / ltot, g.krange.1 / ltot);
        let (a, b) = if sg > 0.0 { (lo, hi) } else { (-hi, -lo) };
        h[4] += a;
        h[5] += b;
    }
    h
}

/// [`Cell4::model_bound`] of an elementary cell pair (each parameter a whole
/// grid cell) straight from the grid models, in `O(1)`.
pub(super) fn root_bound(iv: &[Interval; 4], grid: [&Grid2; 4], ltot: f64) -> f64 {
    let (mut kmin, mut kmax) = (0.0f64, 0.0f64);
    let mut aff = [(0.0, 0.0, 0.0); 4];
    for (ci, &(_, _, sg)) in CORNERS.iter().enumerate() {
        let (lo, hi) = (grid[ci].krange.0 / ltot, grid[ci].krange.1 / ltot);
        let (a, b) = if sg > 0.0 { (lo, hi) } else { (-hi, -lo) };
        kmin += a;
        kmax += b;
        aff[ci] = grid[ci].aff;
    }
    multilinear_bound(iv, &aff, ltot, kmin, kmax)
}

/// The corner function `S` on one cell of the vertex grid (a product of an
/// x cell and a y cell): the segments crossing the open cell, and the affine
/// sum of all others (computed once per grid cell, `O(n)`).
pub(super) struct Grid2 {
    pub(super) aff: (f64, f64, f64),
    pub(super) cross: Vec<usize>,
    /// Sum over `cross` of the lengths in `[0, lo] x [0, lo]` and in
    /// `[0, hi] x [0, hi]` (the range of their kinked terms).
    pub(super) krange: (f64, f64),
}

impl Grid2 {
    pub(super) fn new(curve: &Polyline, ca: Interval, cb: Interval) -> Self {
        let open = !same(ca.lo.x, ca.hi.x) && !same(cb.lo.x, cb.hi.x);
        let mut cross = Vec::new();
        let mut nk = Vec::with_capacity(curve.segments());
        for s in 0..curve.segments() {
            if open && crosses(curve, s, ca, cb) {
                cross.push(s);
            } else {
                nk.push(s);
            }
        }
        let sum = |a: Ext, b: Ext| {
            let mut acc = DdSum::new();
            for &s in &nk {
                acc.add(seg_box(curve, s, [ORIGIN; 2], [a, b]));
            }
            acc.value().to_f64()
        };
        let krange = cross.iter().fold((0.0, 0.0), |(l, h), &s| {
            (
                l + seg_box(curve, s, [ORIGIN; 2], [ca.lo, cb.lo]),
                h + seg_box(curve, s, [ORIGIN; 2], [ca.hi, cb.hi]),
            )
        });
        Grid2 {
            aff: fit(ca, cb, sum),
            cross,
            krange,
        }
    }
}

/// `S(x, y) = l([0^-, x] x [0^-, y])` at the extended copies of the x cuts
/// (index `2 k + plus`) for one extended `y`: one strip scan.
pub(super) fn s_row(curve: &Polyline, ey: Ext, xcuts: &[f64]) -> Vec<f64> {
    let mut ev = Vec::with_capacity(2 * curve.segments());
    strip_events(curve, Some((ORIGIN, ey)), &mut ev);
    ev.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut row = Vec::with_capacity(2 * xcuts.len());
    let mut g = DdSum::new();
    let (mut slope, mut x, mut i) = (Dd::ZERO, 0.0f64, 0usize);
    for &c in xcuts {
        while i < ev.len() && ev[i].0 < c && !same(ev[i].0, c) {
            g.add(ramp(slope, ev[i].0 - x));
            x = ev[i].0;
            slope = slope.add_f64(ev[i].1);
            g.add(ev[i].2);
            i += 1;
        }
        g.add(ramp(slope, c - x));
        x = c;
        row.push(g.value().to_f64());
        while i < ev.len() && same(ev[i].0, c) {
            slope = slope.add_f64(ev[i].1);
            g.add(ev[i].2);
            i += 1;
        }
        row.push(g.value().to_f64());
    }
    row
}

/// Index of an extended cut value in [`s_row`].
pub(super) fn ext_index(cuts: &[f64], e: Ext) -> usize {
    let k = cuts.partition_point(|&c| c < e.x && !same(c, e.x));
    2 * k.min(cuts.len().saturating_sub(1)) + usize::from(e.plus)
}

/// The models ([`Grid2`]) of every grid cell in the row of y cell `cb`, in
/// `O(n log n)` plus the crossings: `S` at the row's vertices from two strip
/// scans, each segment tested only against the x cells its part inside the
/// band spans.
pub(super) fn grid_row(
    curve: &Polyline,
    xcuts: &[f64],
    cx: &[Interval],
    cb: Interval,
) -> Vec<Grid2> {
    let (lo_row, hi_row) = (s_row(curve, cb.lo, xcuts), s_row(curve, cb.hi, xcuts));
    let mut cross: Vec<Vec<usize>> = vec![Vec::new(); cx.len()];
    if !same(cb.lo.x, cb.hi.x) {
        for s in 0..curve.segments() {
            let (p, q) = (curve.start(s), curve.end(s));
            let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
            if same(dx, 0.0) || same(dy, 0.0) {
                continue;
            }
            if p[1].min(q[1]) > cb.lo.x || p[1].max(q[1]) < cb.hi.x {
                continue;
            }
            let xa = p[0] + (cb.lo.x - p[1]) / dy * dx;
            let xb = p[0] + (cb.hi.x - p[1]) / dy * dx;
            let (xa, xb) = (xa.min(xb), xa.max(xb));
            // cell i spans (xcuts[i - 1], xcuts[i]): a margin of one cell
            let i0 = xcuts.partition_point(|&c| c < xa).saturating_sub(1);
            let i1 = (xcuts.partition_point(|&c| c <= xb) + 2).min(cx.len());
            for (i, cr) in cross.iter_mut().enumerate().take(i1).skip(i0) {
                let ca = cx[i];
                if !same(ca.lo.x, ca.hi.x) && crosses(curve, s, ca, cb) {
                    cr.push(s);
                }
            }
        }
    }
    cx.iter()
        .zip(cross)
        .map(|(&ca, cross)| {
            let total = |a: Ext, b: Ext| {
                let k = ext_index(xcuts, a);
                if b == cb.lo {
                    lo_row[k]
                } else {
                    hi_row[k]
                }
            };
            let sum = |a: Ext, b: Ext| {
                let mut acc = DdSum::new();
                acc.add(total(a, b));
                for &s in &cross {
                    acc.add(-seg_box(curve, s, [ORIGIN; 2], [a, b]));
                }
                acc.value().to_f64()
            };
            let krange = cross.iter().fold((0.0, 0.0), |(l, h), &s| {
                (
                    l + seg_box(curve, s, [ORIGIN; 2], [ca.lo, cb.lo]),
                    h + seg_box(curve, s, [ORIGIN; 2], [ca.hi, cb.hi]),
                )
            });
            Grid2 {
                aff: fit(ca, cb, sum),
                cross,
                krange,
            }
        })
        .collect()
}

/// Affine fit `(alpha, beta, gamma)` of a function of the corner that is
/// affine on the cell `ca x cb`, from its values at three vertices.
pub(super) fn fit(ca: Interval, cb: Interval, sum: impl Fn(Ext, Ext) -> f64) -> (f64, f64, f64) {
    let s00 = sum(ca.lo, cb.lo);
    let beta = if same(ca.lo.x, ca.hi.x) {
        0.0
    } else {
        (sum(ca.hi, cb.lo) - s00) / (ca.hi.x - ca.lo.x)
    };
    let gamma = if same(cb.lo.x, cb.hi.x) {
        0.0
    } else {
        (sum(ca.lo, cb.hi) - s00) / (cb.hi.x - cb.lo.x)
    };
    (s00 - beta * ca.lo.x - gamma * cb.lo.x, beta, gamma)
}

/// Whether oblique segment `s` passes through the open 2D cell `ca x cb`.
pub(super) fn crosses(curve: &Polyline, s: usize, ca: Interval, cb: Interval) -> bool {
    let (p, q) = (curve.start(s), curve.end(s));
    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
    if same(dx, 0.0) || same(dy, 0.0) {
        return false;
    }
    let cover = |u: f64, v: f64, c: Interval| u.min(v) <= c.lo.x && u.max(v) >= c.hi.x;
    if !cover(p[0], q[0], ca) || !cover(p[1], q[1], cb) {
        return false;
    }
    let side = |x: f64, y: f64| (x - p[0]) * dy - (y - p[1]) * dx;
    let v = [
        side(ca.lo.x, cb.lo.x),
        side(ca.hi.x, cb.lo.x),
        side(ca.lo.x, cb.hi.x),
        side(ca.hi.x, cb.hi.x),
    ];
    v.iter().any(|&x| x > 0.0) && v.iter().any(|&x| x < 0.0)
}
