//! Star and extreme discrepancy of curves (paper eq. 8, MATH.md section 2):
//! `D(C) = sup_R |l(R)/L - vol(R)|` over boxes `R = [0, r]` (star) or
//! `R = [c, r]` (extreme), `l(R)` the length of the polyline inside `R`.
//!
//! * [`curve_star_exact_2d`]: exact in 2D. `l([0,a]x[0,b])` is piecewise
//!   linear in `(a, b)`, with kinks on the vertical and horizontal lines
//!   through the vertices and on the segments themselves; `F = l/L - ab` has
//!   no interior extremum on a linear piece, so `sup |F|` is attained at a
//!   vertex of that arrangement (including the one-sided limits where an
//!   axis-parallel segment makes `l` jump: open and closed boxes) or at the
//!   critical point of the quadratic `F` along a segment. We sweep every
//!   vertical line (events: where each clipped segment starts and stops
//!   growing in `b`), every horizontal line, and every oblique segment
//!   (events: where the moving corner crosses another segment's kink lines);
//!   `O(n^2 log n)`, parallel over lines.
//! * [`curve_bounds`]: certified `[lower, upper]` in any `d` by monotone
//!   bracketing: `l` is non-decreasing in `r` (non-increasing in `c`), so on
//!   a cell `r- <= r <= r+`,
//!   `l(r-)/L - vol(r+) <= l(r)/L - vol(r) <= l(r+)/L - vol(r-)`. Cells with
//!   the largest upper bound are bisected (in fixed-size batches evaluated in
//!   parallel: the result does not depend on the thread count) until
//!   `upper - lower <= gap`.

use crate::{DiscrepancyError, Polyline};
use ldc_core::geom::clip_interval;
use ldc_core::sum::DdSum;
use ldc_core::Par;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Which boxes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveMeasure {
    /// Anchored boxes `[0, r]`.
    Star,
    /// Any axis-parallel box `[c, r]`.
    Extreme,
}

/// Options of the certified computation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveOptions {
    /// Requested `upper - lower` (default `1e-4`).
    pub gap: f64,
    /// Largest number of `l(R)` evaluations (default `50_000_000`).
    pub budget: usize,
    /// Threads.
    pub par: Par,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            gap: 1e-4,
            budget: 50_000_000,
            par: Par::Auto,
        }
    }
}

/// Result of a curve discrepancy computation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveBounds {
    /// Certified lower bound (attained by a box, or a limit of boxes).
    pub lower: f64,
    /// Certified upper bound.
    pub upper: f64,
    /// Whether the value is exact (`lower == upper`).
    pub exact: bool,
    /// Number of `l(R)` evaluations (0 for the exact 2D sweep).
    pub evaluations: usize,
}

/// Star or extreme discrepancy: exact for the star discrepancy in 2D,
/// certified to `options.gap` otherwise.
///
/// ```
/// use ldc_discrepancy::{curve_discrepancy, CurveMeasure, CurveOptions, Polyline, PointSet};
/// let diag = Polyline::from_vertices(&PointSet::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap()).unwrap();
/// let d = curve_discrepancy(&diag, CurveMeasure::Star, CurveOptions::default()).unwrap();
/// assert!(d.exact && (d.upper - 0.25).abs() < 1e-15);
/// ```
pub fn curve_discrepancy(
    curve: &Polyline,
    measure: CurveMeasure,
    options: CurveOptions,
) -> Result<CurveBounds, DiscrepancyError> {
    if measure == CurveMeasure::Star && curve.d() == 2 {
        let v = curve_star_exact_2d(curve, options.par)?;
        return Ok(CurveBounds {
            lower: v,
            upper: v,
            exact: true,
            evaluations: 0,
        });
    }
    curve_bounds(curve, measure, options)
}

/// Length of segment `s` inside the box `[lo, hi]`, closed or open (the open
/// box excludes axis-parallel pieces lying in its boundary).
fn seg_len(curve: &Polyline, s: usize, lo: &[f64], hi: &[f64], open: bool) -> f64 {
    let (a, b) = (curve.start(s), curve.end(s));
    if open {
        for i in 0..a.len() {
            if same(a[i], b[i]) && (a[i] <= lo[i] || a[i] >= hi[i]) {
                return 0.0;
            }
            if lo[i] >= hi[i] {
                return 0.0;
            }
        }
    }
    match clip_interval(a, b, lo, hi) {
        Some((t0, t1)) => (t1 - t0) * curve.segment_length(s),
        None => 0.0,
    }
}

/// Exact equality of coordinates: the geometry here needs exact ties (a
/// segment lying in a box face), not a tolerance.
#[allow(clippy::float_cmp)]
fn same(a: f64, b: f64) -> bool {
    a == b
}

fn total_order(a: &f64, b: &f64) -> Ordering {
    a.total_cmp(b)
}

/// Exact star discrepancy of a 2D polyline (see the module docs).
pub fn curve_star_exact_2d(curve: &Polyline, par: Par) -> Result<f64, DiscrepancyError> {
    curve.check_nonempty()?;
    if curve.d() != 2 {
        return Err(DiscrepancyError::UnsupportedDimension {
            what: "the exact curve star discrepancy",
            d: curve.d(),
            valid: "exact only in d = 2; use the certified bounds (curve_bounds) elsewhere",
        });
    }
    let swapped = curve.swap_axes(0, 1);
    let v = par.install(|| {
        let a = line_sweeps(curve, par.is_parallel());
        let b = line_sweeps(&swapped, par.is_parallel());
        let c = segment_sweeps(curve, par.is_parallel());
        a.max(b).max(c)
    })?;
    Ok(v)
}

fn par_max(n: usize, parallel: bool, f: impl Fn(usize) -> f64 + Sync + Send) -> f64 {
    if parallel {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(f).reduce(|| 0.0, f64::max)
    } else {
        (0..n).map(f).fold(0.0, f64::max)
    }
}

/// Sweep every vertical line `x = a` (`a` a vertex abscissa, 0 or 1): for
/// fixed `a`, `l(a, b)` is piecewise linear in `b` with breakpoints where a
/// clipped segment starts or stops; evaluate `|F|` at every breakpoint, for
/// closed and open boxes in both variables.
fn line_sweeps(curve: &Polyline, parallel: bool) -> f64 {
    let n = curve.segments();
    let mut xs: Vec<f64> = (0..n)
        .flat_map(|s| [curve.start(s)[0], curve.end(s)[0]])
        .chain([0.0, 1.0])
        .collect();
    xs.sort_by(total_order);
    xs.dedup();
    let has_vertical =
        |a: f64| (0..n).any(|s| same(curve.start(s)[0], a) && same(curve.end(s)[0], a));
    par_max(xs.len(), parallel, |ia| {
        let a = xs[ia];
        let mut best = sweep_b(curve, a, false);
        if has_vertical(a) {
            best = best.max(sweep_b(curve, a, true));
        }
        best
    })
}

/// Event of a sweep in `b`: slope change or step.
#[derive(Clone, Copy)]
struct Event {
    at: f64,
    dslope: f64,
    step: f64,
}

fn sweep_b(curve: &Polyline, a: f64, open_a: bool) -> f64 {
    let n = curve.segments();
    let ltot = curve.length();
    let mut ev: Vec<Event> = Vec::with_capacity(2 * n);
    for s in 0..n {
        let (p, q) = (curve.start(s), curve.end(s));
        if open_a && same(p[0], a) && same(q[0], a) {
            continue;
        }
        let Some((t0, t1)) = clip_interval(p, q, &[0.0, 0.0], &[a, 1.0]) else {
            continue;
        };
        let len = (t1 - t0) * curve.segment_length(s);
        let y0 = p[1] + t0 * (q[1] - p[1]);
        let y1 = p[1] + t1 * (q[1] - p[1]);
        let (ylo, yhi) = if y0 <= y1 { (y0, y1) } else { (y1, y0) };
        if yhi > ylo {
            let slope = len / (yhi - ylo);
            ev.push(Event {
                at: ylo,
                dslope: slope,
                step: 0.0,
            });
            ev.push(Event {
                at: yhi,
                dslope: -slope,
                step: 0.0,
            });
        } else if len > 0.0 {
            ev.push(Event {
                at: ylo,
                dslope: 0.0,
                step: len,
            });
        }
    }
    ev.push(Event {
        at: 1.0,
        dslope: 0.0,
        step: 0.0,
    });
    ev.sort_by(|x, y| total_order(&x.at, &y.at));
    let mut best = 0.0f64;
    let mut l = DdSum::new();
    let mut slope = 0.0;
    let mut b = 0.0;
    let mut i = 0;
    // F at b = 0 (closed, before any ramp)
    while i < ev.len() {
        let at = ev[i].at;
        l.add(slope * (at - b));
        b = at;
        let open_val = l.value().to_f64();
        let mut j = i;
        while j < ev.len() && ev[j].at.total_cmp(&at).is_eq() {
            slope += ev[j].dslope;
            l.add(ev[j].step);
            j += 1;
        }
        let closed_val = l.value().to_f64();
        let vol = a * b;
        best = best
            .max((open_val / ltot - vol).abs())
            .max((closed_val / ltot - vol).abs());
        i = j;
    }
    best
}

/// Sweep along every oblique segment: the corner `c(t) = p + t (q - p)`
/// crosses the kink lines of every other segment at known `t`; between them
/// `l` is linear and `F` quadratic. Evaluate `|F|` at every breakpoint and at
/// the critical point of each quadratic piece.
fn segment_sweeps(curve: &Polyline, parallel: bool) -> f64 {
    let n = curve.segments();
    let ltot = curve.length();
    par_max(n, parallel, |s| {
        let (p, q) = (curve.start(s), curve.end(s));
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        if dx == 0.0 || dy == 0.0 {
            return 0.0; // on a grid line: covered by the line sweeps
        }
        let corner = |t: f64| [p[0] + t * dx, p[1] + t * dy];
        let (cmax, cmin) = (
            [p[0].max(q[0]), p[1].max(q[1])],
            [p[0].min(q[0]), p[1].min(q[1])],
        );
        let mut base = DdSum::new();
        let mut ev: Vec<(f64, f64)> = Vec::new(); // (t, slope change)
        let mut slope0 = 0.0;
        let mut ts: Vec<f64> = Vec::with_capacity(8);
        for o in 0..n {
            let (u, v) = (curve.start(o), curve.end(o));
            let omin = [u[0].min(v[0]), u[1].min(v[1])];
            let omax = [u[0].max(v[0]), u[1].max(v[1])];
            if omin[0] > cmax[0] || omin[1] > cmax[1] {
                continue; // never inside a box with corner on this segment
            }
            if omax[0] <= cmin[0] && omax[1] <= cmin[1] {
                base.add(curve.segment_length(o)); // always entirely inside
                continue;
            }
            ts.clear();
            ts.push(0.0);
            ts.push(1.0);
            for x in [u[0], v[0]] {
                ts.push((x - p[0]) / dx);
            }
            for y in [u[1], v[1]] {
                ts.push((y - p[1]) / dy);
            }
            // intersection of the supporting lines
            let (ex, ey) = (v[0] - u[0], v[1] - u[1]);
            let den = dx * ey - dy * ex;
            if den != 0.0 {
                ts.push(((u[0] - p[0]) * ey - (u[1] - p[1]) * ex) / den);
            }
            ts.retain(|t| (0.0..=1.0).contains(t));
            ts.sort_by(total_order);
            ts.dedup();
            let h = |t: f64| {
                let c = corner(t);
                seg_len(curve, o, &[0.0, 0.0], &c, false)
            };
            let mut prev_t = ts[0];
            let mut prev_h = h(prev_t);
            base.add(prev_h);
            let mut prev_slope = 0.0;
            for (k, &t) in ts.iter().enumerate().skip(1) {
                let ht = h(t);
                let sl = if t > prev_t {
                    (ht - prev_h) / (t - prev_t)
                } else {
                    0.0
                };
                if k == 1 {
                    slope0 += sl;
                } else {
                    ev.push((prev_t, sl - prev_slope));
                }
                prev_slope = sl;
                prev_t = t;
                prev_h = ht;
            }
        }
        ev.push((1.0, 0.0));
        ev.sort_by(|a, b| total_order(&a.0, &b.0));
        let mut best = 0.0f64;
        let mut l = base;
        let mut slope = slope0;
        let mut t = 0.0;
        let f = |t: f64, lt: f64| {
            let c = corner(t);
            (lt / ltot - c[0] * c[1]).abs()
        };
        best = best.max(f(0.0, l.value().to_f64()));
        let mut i = 0;
        while i < ev.len() {
            let at = ev[i].0;
            // critical point of F on (t, at): d/dt [l/L - cx cy] = 0
            if at > t {
                let l0 = l.value().to_f64();
                let tc = (slope / ltot - dx * p[1] - dy * p[0]) / (2.0 * dx * dy);
                if tc > t && tc < at {
                    best = best.max(f(tc, l0 + slope * (tc - t)));
                }
            }
            l.add(slope * (at - t));
            t = at;
            while i < ev.len() && ev[i].0.total_cmp(&at).is_eq() {
                slope += ev[i].1;
                i += 1;
            }
            best = best.max(f(t, l.value().to_f64()));
        }
        best
    })
}

/// A cell of the certified search: per axis, the interval of the lower corner
/// `c` and of the upper corner `r` (for the star measure `c = 0` always).
#[derive(Clone, Debug)]
struct Cell {
    c_lo: Vec<f64>,
    c_hi: Vec<f64>,
    r_lo: Vec<f64>,
    r_hi: Vec<f64>,
    upper: f64,
    /// Total length of the segments inside every box of the cell.
    base: f64,
    /// Segments that may be partly inside some box of the cell.
    active: Vec<u32>,
}

impl PartialEq for Cell {
    fn eq(&self, o: &Self) -> bool {
        self.upper.total_cmp(&o.upper).is_eq()
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cell {
    fn cmp(&self, o: &Self) -> Ordering {
        self.upper
            .total_cmp(&o.upper)
            .then_with(|| {
                o.r_hi
                    .iter()
                    .zip(&self.r_hi)
                    .map(|(a, b)| a.total_cmp(b))
                    .find(|x| x.is_ne())
                    .unwrap_or(Ordering::Equal)
            })
            .then_with(|| {
                o.c_lo
                    .iter()
                    .zip(&self.c_lo)
                    .map(|(a, b)| a.total_cmp(b))
                    .find(|x| x.is_ne())
                    .unwrap_or(Ordering::Equal)
            })
    }
}

/// Parameter interval of segment `s` inside the box `[lo, hi]`; with `open`
/// the box is open (on its lower faces too when `open_lo`), which only
/// matters for axis-parallel pieces lying in a face.
fn seg_clip(
    curve: &Polyline,
    s: usize,
    lo: &[f64],
    hi: &[f64],
    open: bool,
    open_lo: bool,
) -> Option<(f64, f64)> {
    let (a, b) = (curve.start(s), curve.end(s));
    if open {
        for i in 0..a.len() {
            if lo[i] >= hi[i] && (open_lo || hi[i] <= 0.0) {
                return None;
            }
            if same(a[i], b[i]) && (a[i] >= hi[i] || (open_lo && a[i] <= lo[i])) {
                return None;
            }
        }
    }
    clip_interval(a, b, lo, hi)
}

/// Evaluate a cell: its certified upper bound and the best attained value
/// (the lower-bound candidate). Segments inside every box of the cell move
/// to `base`, segments outside every box are dropped: children only look
/// at the rest, so small cells are cheap.
fn eval_cell(curve: &Polyline, cell: &mut Cell, extreme: bool) -> f64 {
    let d = curve.d();
    // largest box: [c_lo, r_hi] closed; smallest: (c_hi, r_lo) open
    let empty = (0..d).any(|i| cell.c_hi[i] >= cell.r_lo[i] && (extreme || cell.r_lo[i] <= 0.0));
    let mut lmax = DdSum::new();
    let mut lmin = DdSum::new();
    lmax.add(cell.base);
    lmin.add(cell.base);
    let mut base = DdSum::new();
    base.add(cell.base);
    let mut keep = Vec::with_capacity(cell.active.len());
    for &s in &cell.active {
        let si = s as usize;
        let len = curve.segment_length(si);
        let Some((t0, t1)) = clip_interval(curve.start(si), curve.end(si), &cell.c_lo, &cell.r_hi)
        else {
            continue; // outside every box of the cell
        };
        lmax.add((t1 - t0) * len);
        if !empty {
            if let Some((u0, u1)) = seg_clip(curve, si, &cell.c_hi, &cell.r_lo, true, extreme) {
                if u0 <= 0.0 && u1 >= 1.0 {
                    lmin.add(len);
                    base.add(len); // inside every box of the cell
                    continue;
                }
                lmin.add((u1 - u0) * len);
            }
        }
        keep.push(s);
    }
    cell.active = keep;
    cell.base = base.value().to_f64();
    let ltot = curve.length();
    let lmax = lmax.value().to_f64() / ltot;
    let vmax: f64 = (0..d)
        .map(|i| (cell.r_hi[i] - cell.c_lo[i]).max(0.0))
        .product();
    let (lmin, vmin) = if empty {
        (0.0, 0.0)
    } else {
        (
            lmin.value().to_f64() / ltot,
            (0..d).map(|i| cell.r_lo[i] - cell.c_hi[i]).product(),
        )
    };
    cell.upper = (lmax - vmin).max(vmax - lmin);
    let mut attained = (lmax - vmax).abs();
    if !empty {
        attained = attained.max((lmin - vmin).abs());
    }
    attained
}

/// Star cells with an exact sweep in the last coordinate: the cell
/// brackets the first `d - 1` corner coordinates (`A- <= A <= A+`), and for
/// every `z` the bounds
/// `l([0,A-) x [0,z))/L - V+ z <= F(A, z) <= l([0,A+] x [0,z])/L - V- z`
/// (`V = prod A_i`) are piecewise linear in `z`, so their extremes over
/// `z in [0,1]` are found exactly at the breakpoints (one-sided limits at
/// steps). Far fewer cells than bracketing all `d` coordinates.
fn eval_cell_star_sweep(curve: &Polyline, cell: &mut Cell) -> f64 {
    let d = curve.d();
    let k = d - 1;
    let ltot = curve.length();
    let vmin: f64 = cell.r_lo[..k].iter().product();
    let vmax: f64 = cell.r_hi[..k].iter().product();
    let mut hi_box = cell.r_hi.clone();
    hi_box[k] = 1.0;
    let mut lo_box = cell.r_lo.clone();
    lo_box[k] = 1.0;
    let zero = vec![0.0; d];
    let empty = cell.r_lo[..k].iter().any(|&x| x <= 0.0);
    let mut ev_max: Vec<Event> = Vec::with_capacity(2 * cell.active.len());
    let mut ev_min: Vec<Event> = Vec::with_capacity(2 * cell.active.len());
    let mut keep = Vec::with_capacity(cell.active.len());
    let push = |ev: &mut Vec<Event>, s: usize, t0: f64, t1: f64| {
        let (p, q) = (curve.start(s), curve.end(s));
        let len = (t1 - t0) * curve.segment_length(s);
        let z0 = p[k] + t0 * (q[k] - p[k]);
        let z1 = p[k] + t1 * (q[k] - p[k]);
        let (lo, hi) = if z0 <= z1 { (z0, z1) } else { (z1, z0) };
        if hi > lo {
            let sl = len / (hi - lo);
            ev.push(Event {
                at: lo,
                dslope: sl,
                step: 0.0,
            });
            ev.push(Event {
                at: hi,
                dslope: -sl,
                step: 0.0,
            });
        } else if len > 0.0 {
            ev.push(Event {
                at: lo,
                dslope: 0.0,
                step: len,
            });
        }
    };
    for &s in &cell.active {
        let si = s as usize;
        let Some((t0, t1)) = clip_interval(curve.start(si), curve.end(si), &zero, &hi_box) else {
            continue;
        };
        keep.push(s);
        push(&mut ev_max, si, t0, t1);
        if !empty {
            if let Some((u0, u1)) = seg_clip(curve, si, &zero, &lo_box, true, false) {
                // open in the first k axes; the last axis is handled by one-sided limits
                let (p, q) = (curve.start(si), curve.end(si));
                let on_face = (0..k).any(|i| same(p[i], q[i]) && p[i] >= lo_box[i]);
                if !on_face {
                    push(&mut ev_min, si, u0, u1);
                }
            }
        }
    }
    cell.active = keep;
    // sweep: returns (max over z of (l/L - a z), max over z of (b z - l/L)) using
    // one-sided values, and the attained |l/L - c z| for closed boxes.
    let sweep = |ev: &mut Vec<Event>, use_open: bool| -> Vec<(f64, f64, f64)> {
        ev.push(Event {
            at: 1.0,
            dslope: 0.0,
            step: 0.0,
        });
        ev.push(Event {
            at: 0.0,
            dslope: 0.0,
            step: 0.0,
        });
        ev.sort_by(|x, y| total_order(&x.at, &y.at));
        let mut out = Vec::with_capacity(ev.len());
        let mut l = DdSum::new();
        let (mut slope, mut z, mut i) = (0.0, 0.0, 0);
        while i < ev.len() {
            let at = ev[i].at;
            l.add(slope * (at - z));
            z = at;
            let before = l.value().to_f64() / ltot;
            while i < ev.len() && ev[i].at.total_cmp(&at).is_eq() {
                slope += ev[i].dslope;
                l.add(ev[i].step);
                i += 1;
            }
            let after = l.value().to_f64() / ltot;
            out.push((z, if use_open { before } else { after }, after));
        }
        out
    };
    let mut upper = f64::NEG_INFINITY;
    let mut attained = 0.0f64;
    for (z, _, closed) in sweep(&mut ev_max, false) {
        upper = upper.max(closed - vmin * z);
        attained = attained.max((closed - vmax * z).abs());
    }
    if empty {
        upper = upper.max(vmax);
    } else {
        for (z, open, _) in sweep(&mut ev_min, true) {
            upper = upper.max(vmax * z - open);
            attained = attained.max((open - vmin * z).abs());
        }
    }
    cell.upper = upper;
    attained
}

/// Cells refined per batch (fixed, so results do not depend on the thread count).
const BATCH: usize = 256;

/// Certified bounds by adaptive monotone bracketing, any dimension.
pub fn curve_bounds(
    curve: &Polyline,
    measure: CurveMeasure,
    options: CurveOptions,
) -> Result<CurveBounds, DiscrepancyError> {
    curve.check_nonempty()?;
    if !(options.gap > 0.0 && options.gap.is_finite()) {
        return Err(DiscrepancyError::InvalidParameter {
            name: "gap",
            value: options.gap.to_string(),
            valid: "a finite number > 0",
        });
    }
    let d = curve.d();
    let extreme = measure == CurveMeasure::Extreme;
    let root = Cell {
        c_lo: vec![0.0; d],
        c_hi: vec![0.0; d],
        r_lo: vec![0.0; d],
        r_hi: vec![1.0; d],
        upper: f64::INFINITY,
        base: 0.0,
        active: (0..curve.segments() as u32).collect(),
    };
    let root = if extreme {
        Cell {
            c_hi: vec![1.0; d],
            ..root
        }
    } else {
        root
    };
    let par = options.par;
    let sweep_last = !extreme && d >= 2;
    let run = || -> Result<CurveBounds, DiscrepancyError> {
        let mut heap = BinaryHeap::new();
        let mut lower = 0.0f64;
        let mut evals = 0usize;
        // largest upper bound among the cells set aside (within the gap of `lower`)
        let mut settled = 0.0f64;
        let mut batch = vec![root];
        loop {
            // split and evaluate the batch
            let children: Vec<Cell> = batch
                .into_iter()
                .flat_map(|c| split(c, if sweep_last { d - 1 } else { d }, extreme))
                .collect();
            let evaluated: Vec<(Cell, f64)> = if par.is_parallel() {
                use rayon::prelude::*;
                children
                    .into_par_iter()
                    .map(|mut c| {
                        let a = if sweep_last {
                            eval_cell_star_sweep(curve, &mut c)
                        } else {
                            eval_cell(curve, &mut c, extreme)
                        };
                        (c, a)
                    })
                    .collect()
            } else {
                children
                    .into_iter()
                    .map(|mut c| {
                        let a = if sweep_last {
                            eval_cell_star_sweep(curve, &mut c)
                        } else {
                            eval_cell(curve, &mut c, extreme)
                        };
                        (c, a)
                    })
                    .collect()
            };
            evals += 2 * evaluated.len();
            for (c, a) in evaluated {
                lower = lower.max(a);
                if c.upper > lower + options.gap {
                    heap.push(c);
                } else {
                    settled = settled.max(c.upper);
                }
            }
            // drop cells that can no longer matter
            let top = heap.peek().map_or(lower, |c| c.upper);
            let upper = top.max(lower).max(settled);
            if upper - lower <= options.gap {
                return Ok(CurveBounds {
                    lower,
                    upper,
                    exact: false,
                    evaluations: evals,
                });
            }
            if evals >= options.budget {
                return Err(DiscrepancyError::BudgetExhausted {
                    budget: options.budget,
                    lower,
                    upper,
                    gap_reached: upper - lower,
                    gap: options.gap,
                });
            }
            batch = Vec::with_capacity(BATCH);
            while batch.len() < BATCH {
                match heap.pop() {
                    Some(c) if c.upper > lower + options.gap => batch.push(c),
                    Some(c) => settled = settled.max(c.upper),
                    None => break,
                }
            }
        }
    };
    par.install(run)?
}

/// Bisect a cell along its widest interval (the lower-corner intervals only
/// for the extreme measure). Children with `c > r` on some axis are dropped.
fn split(c: Cell, d: usize, extreme: bool) -> Vec<Cell> {
    if c.upper.is_infinite() {
        // the root: evaluate it as it is
        return vec![c];
    }
    let mut best = (0usize, false, -1.0);
    for i in 0..d {
        let w = c.r_hi[i] - c.r_lo[i];
        if w > best.2 {
            best = (i, false, w);
        }
        if extreme {
            let w = c.c_hi[i] - c.c_lo[i];
            if w > best.2 {
                best = (i, true, w);
            }
        }
    }
    let (i, is_c, _) = best;
    let mut a = c.clone();
    let mut b = c;
    if is_c {
        let m = 0.5 * (a.c_lo[i] + a.c_hi[i]);
        a.c_hi[i] = m;
        b.c_lo[i] = m;
    } else {
        let m = 0.5 * (a.r_lo[i] + a.r_hi[i]);
        a.r_hi[i] = m;
        b.r_lo[i] = m;
    }
    [a, b]
        .into_iter()
        .filter(|x| (0..d).all(|k| x.c_lo[k] <= x.r_hi[k]))
        .collect()
}
