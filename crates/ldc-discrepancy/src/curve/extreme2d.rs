//! Exact extreme (any box) discrepancy of a 2D polyline, paper eq. 8:
//! `D = sup over boxes B = [c1, r1] x [c2, r2] of |l(B)/L - vol(B)|`, boxes
//! open, closed or half-open.
//!
//! # Mathematics
//!
//! *Strips.* For a fixed horizontal strip `c2 <= y <= r2` let `G(x)` be the
//! length of the curve inside the strip and left of `x`. Then
//! `l(B) = G(r1) - G(c1)` and `F = l/L - vol = phi(r1) - phi(c1)` with
//! `phi(x) = G(x)/L - h x`, `h = r2 - c2`. `G` is piecewise linear in `x`
//! (breakpoints: clipped segment ends; steps: vertical segments), so the best
//! `(c1, r1)` of a strip is a max-difference (and min-difference) scan over
//! the breakpoints of `phi`, `O(k log k)` ([`scan`]).
//!
//! *Extended coordinates and cells.* Every coordinate lives on the extended
//! line where a value `v` has two copies `v^- < v^+` (the convention of
//! `cells.rs`): a segment lying in the line `x = v` is in `[c1, r1]` iff
//! `c1 < v < r1` there, so `[0^-, 1^+]` holds every closed, open and
//! half-open box and every limit of boxes. Cut each axis at the vertex
//! coordinates (with 0 and 1): the cells are the open intervals between
//! consecutive cuts (whose closures end at `lo^+` and `hi^-`, the limits
//! from inside) and the two points `0^-`, `1^+`; their closures cover the
//! extended line. A box is a choice of one cell for each of the four
//! parameters `(c1, r1, c2, r2)`.
//!
//! *Bounds.* `l` is monotone under inclusion of boxes (docs/MATH.md section 2.5,
//! the bracketing), so over all strips with `c2` in a range of cells and `r2`
//! in another, `F <= scan(outer strip, h_min)` and
//! `-F <= -scan(inner strip, h_max)`: a proven bound of a whole family of
//! strips with one scan, and the scan at one strip of the family is an
//! attained value. A best-first branch and bound over pairs of cell ranges
//! (first for `(c2, r2)`, then on the transposed curve for `(c1, r1)`)
//! leaves the few cell pairs whose bound exceeds the best attained value.
//!
//! *Exact cells.* A surviving 4D cell (a `(c1, r1)` cell pair times a
//! `(c2, r2)` cell pair) is solved exactly. By inclusion-exclusion
//! `l = sum over corners of +-S(corner)` with `S(a, b) = l([0, a] x [0, b])`
//! (docs/MATH.md section 2.6: piecewise linear, kinks on the vertex lines and on the
//! segments). Inside a cell no vertex line passes, so a corner's `S` is affine
//! except for the segments crossing the corner's 2D cell (each adds one
//! oblique kink plane); `F = affine - w1 w2` on every piece of that
//! arrangement. The quadratic part is a saddle on any face whose image in
//! `(w1, w2)` is two-dimensional and constant along some direction otherwise,
//! so the maximum of `|F|` over the cell is at a vertex of the arrangement or
//! at the critical point of `F` on an edge (the argument of `cells.rs`). We
//! enumerate every line through three of the planes (cell facets and kinks),
//! its breakpoints with the other planes, and the critical point of the
//! quadratic on every piece.
//!
//! Some maxima genuinely need the edges with two or three sliding corners
//! (for example a `V` whose two arms carry the top corners of the best box,
//! or the largest box avoiding a closed diamond), which a scan over fixed
//! strips alone would miss; the exact cells catch them.
//!
//! *Cost.* The 4D cells stay inside cells of the vertex grid, so each
//! corner's function is modelled once per grid cell ([`Grid2`]: the affine
//! sum of the segments not crossing the grid cell, and the few that cross);
//! a row of the grid (one y cell, every x cell) costs two strip scans for
//! `S` at its vertices plus the crossings ([`grid_row`]). A sub-cell's model
//! then only re-examines the segments crossing its grid cells, and the model
//! bound of an elementary pair is `O(1)` ([`root_bound`]). For a surviving
//! `(c2, r2)` pair the x cell pairs passing the localised strip bounds are
//! listed output-sensitively (max trees over the per-cell `phi` ranges,
//! [`MaxTree`]) and kept only if their model bound exceeds the best value.
//!
//! Every value reported is `|F|` of an actual (extended) box; pruning uses a
//! rounding tolerance of [`TOL`]. The batches of the branch and bound have a
//! fixed size, so the result does not depend on the thread count.

use super::CurveOptions;
use crate::{Bounds, DiscrepancyError, Polyline};
use ldc_core::geom::clip_interval;
use ldc_core::search::{same, At, Driver, Expansion, Ext, Interval, Outcome, Problem};
use ldc_core::sum::DdSum;
use ldc_core::{Meter, Par, Stop};

/// Pruning tolerance (rounding of the bounds).
const TOL: f64 = 1e-13;
/// Nodes evaluated per parallel batch (fixed: results independent of threads).
const BATCH: usize = 64;

/// Whether a segment lying in the line `coordinate = v` is inside `[c, r]`.
fn incl(v: f64, c: Ext, r: Ext) -> bool {
    Interval { lo: c, hi: r }.holds(v)
}

fn cells_of(cuts: &[f64]) -> Vec<Interval> {
    let mut v = vec![Interval {
        lo: Ext {
            x: 0.0,
            plus: false,
        },
        hi: Ext {
            x: 0.0,
            plus: false,
        },
    }];
    for w in cuts.windows(2) {
        v.push(Interval {
            lo: Ext {
                x: w[0],
                plus: true,
            },
            hi: Ext {
                x: w[1],
                plus: false,
            },
        });
    }
    v.push(Interval {
        lo: Ext { x: 1.0, plus: true },
        hi: Ext { x: 1.0, plus: true },
    });
    v
}

fn cuts(curve: &Polyline, axis: usize) -> Vec<f64> {
    let n = curve.segments();
    let mut v: Vec<f64> = (0..n)
        .flat_map(|s| [curve.start(s)[axis], curve.end(s)[axis]])
        .chain([0.0, 1.0])
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| same(*a, *b));
    v
}

/// Length of segment `s` inside the extended box `[lo, hi]`.
fn seg_box(curve: &Polyline, s: usize, lo: [Ext; 2], hi: [Ext; 2]) -> f64 {
    let (p, q) = (curve.start(s), curve.end(s));
    for k in 0..2 {
        if same(p[k], q[k]) && !incl(p[k], lo[k], hi[k]) {
            return 0.0;
        }
    }
    if lo[0].x > hi[0].x || lo[1].x > hi[1].x {
        return 0.0;
    }
    match clip_interval(p, q, &[lo[0].x, lo[1].x], &[hi[0].x, hi[1].x]) {
        Some((t0, t1)) => (t1 - t0) * curve.segment_length(s),
        None => 0.0,
    }
}

/// The breakpoints of `G` for the strip (`None`: empty): `(x, slope change,
/// step)`, unsorted.
fn strip_events(curve: &Polyline, strip: Option<(Ext, Ext)>, ev: &mut Vec<(f64, f64, f64)>) {
    ev.clear();
    if let Some((c2, r2)) = strip {
        for s in 0..curve.segments() {
            let (p, q) = (curve.start(s), curve.end(s));
            if same(p[1], q[1]) {
                if incl(p[1], c2, r2) {
                    let (a, b) = (p[0].min(q[0]), p[0].max(q[0]));
                    let sl = curve.segment_length(s) / (b - a);
                    ev.push((a, sl, 0.0));
                    ev.push((b, -sl, 0.0));
                }
                continue;
            }
            if c2.x > r2.x {
                continue;
            }
            let Some((t0, t1)) = clip_interval(p, q, &[0.0, c2.x], &[1.0, r2.x]) else {
                continue;
            };
            let len = (t1 - t0) * curve.segment_length(s);
            if len <= 0.0 {
                continue;
            }
            let (x0, x1) = (p[0] + t0 * (q[0] - p[0]), p[0] + t1 * (q[0] - p[0]));
            let (a, b) = (x0.min(x1), x0.max(x1));
            if b > a {
                let sl = len / (b - a);
                ev.push((a, sl, 0.0));
                ev.push((b, -sl, 0.0));
            } else {
                ev.push((a, 0.0, len));
            }
        }
    }
}

/// A max tree over a slice, reporting every index of a suffix whose value
/// exceeds a threshold in `O((k + 1) log n)`.
struct MaxTree {
    size: usize,
    t: Vec<f64>,
}

impl MaxTree {
    fn new(v: &[f64]) -> Self {
        let size = v.len().next_power_of_two().max(1);
        let mut t = vec![f64::NEG_INFINITY; 2 * size];
        t[size..size + v.len()].copy_from_slice(v);
        for k in (1..size).rev() {
            t[k] = t[2 * k].max(t[2 * k + 1]);
        }
        MaxTree { size, t }
    }

    /// Push every index `>= from` with value `> thr` onto `out`, ascending.
    fn report(&self, from: usize, thr: f64, out: &mut Vec<usize>) {
        self.rec(1, 0, self.size, from, thr, out);
    }

    fn rec(&self, k: usize, lo: usize, hi: usize, from: usize, thr: f64, out: &mut Vec<usize>) {
        if hi <= from || self.t[k] <= thr {
            return;
        }
        if hi - lo == 1 {
            out.push(lo);
            return;
        }
        let mid = (lo + hi) / 2;
        self.rec(2 * k, lo, mid, from, thr, out);
        self.rec(2 * k + 1, mid, hi, from, thr, out);
    }
}

/// Scan of the strip `c2 <= y <= r2` (extended; `None`: the empty strip):
/// `(max, min)` over `c1 <= r1` (extended) of `(G(r1) - G(c1))/L - h (r1 - c1)`.
fn scan(
    curve: &Polyline,
    strip: Option<(Ext, Ext)>,
    h: f64,
    ev: &mut Vec<(f64, f64, f64)>,
) -> (f64, f64) {
    scan_rec(curve, strip, h, ev, None)
}

/// Cuts of the x axis and the per-cell `(min, max)` of `phi`.
type Recorder<'a> = (&'a [f64], &'a mut Vec<(f64, f64)>);

/// [`scan`], also recording the range `(min, max)` of `phi` on every cell of
/// `rec.0` (the cuts of the x axis) into `rec.1`.
fn scan_rec(
    curve: &Polyline,
    strip: Option<(Ext, Ext)>,
    h: f64,
    ev: &mut Vec<(f64, f64, f64)>,
    mut rec: Option<Recorder<'_>>,
) -> (f64, f64) {
    let ltot = curve.length();
    strip_events(curve, strip, ev);
    ev.push((0.0, 0.0, 0.0));
    ev.push((1.0, 0.0, 0.0));
    if let Some((cuts, r)) = rec.as_mut() {
        ev.extend(cuts.iter().map(|&x| (x, 0.0, 0.0)));
        r.clear();
        r.resize(cuts.len() + 1, (f64::INFINITY, f64::NEG_INFINITY));
    }
    ev.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let (mut best_max, mut best_min) = (0.0f64, 0.0f64);
    let (mut lo_phi, mut hi_phi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut g = DdSum::new();
    let (mut slope, mut x) = (0.0f64, 0.0f64);
    let mut i = 0;
    while i < ev.len() {
        let at = ev[i].0;
        g.add(slope * (at - x));
        x = at;
        // cells of x^- and x^+ (cell k = (cuts[k-1], cuts[k]), 0 = {0^-})
        let cells_at = rec.as_ref().map(|(cuts, _)| {
            let k = cuts.partition_point(|&c| c < x);
            if k < cuts.len() && same(cuts[k], x) {
                (k, k + 1)
            } else {
                (k, k)
            }
        });
        let mut side = 0;
        // x^-: before the steps at x
        let mut visit = |gv: f64| {
            let phi = gv / ltot - h * x;
            if let (Some((cm, cp)), Some((_, r))) = (cells_at, rec.as_mut()) {
                let c = if side == 0 { cm } else { cp };
                r[c].0 = r[c].0.min(phi);
                r[c].1 = r[c].1.max(phi);
            }
            side += 1;
            lo_phi = lo_phi.min(phi);
            hi_phi = hi_phi.max(phi);
            best_max = best_max.max(phi - lo_phi);
            best_min = best_min.min(phi - hi_phi);
        };
        visit(g.value().to_f64());
        while i < ev.len() && same(ev[i].0, at) {
            slope += ev[i].1;
            g.add(ev[i].2);
            i += 1;
        }
        visit(g.value().to_f64());
    }
    (best_max, best_min)
}

/// A node of the strip branch and bound: `c2` in cells `a0..=a1`, `r2` in
/// `b0..=b1`.
#[derive(Clone, Copy, Debug)]
struct Node {
    a: (usize, usize),
    b: (usize, usize),
    upper: f64,
}

/// The name of the algorithm in [`Bounds::method`].
const NAME: &str = "strips";

/// The work done so far across the phases, against one meter.
struct Work {
    used: u64,
    meter: Meter,
    par: Par,
}

/// The budget ran out: the bounds reached (`lower` attained, `upper` proven).
struct Halt(Bounds);

impl Work {
    /// Counts `k` units of work; past the budget, [`Halt`] carries the
    /// bounds reached.
    fn spend(&mut self, k: usize, lower: f64, upper: f64) -> Result<(), Halt> {
        self.used += k as u64;
        match self.meter.check(self.used) {
            None => Ok(()),
            Some(stop) => Err(Halt(self.halt(lower, upper, stop))),
        }
    }

    fn halt(&self, lower: f64, upper: f64, stop: Stop) -> Bounds {
        Bounds::stopped(lower, upper.min(1.0), stop, NAME).with_work(self.used)
    }

    /// The driver of a phase, continuing the work count.
    fn driver(&self, batch: usize) -> Driver<'_> {
        Driver {
            batch,
            tol: TOL,
            par: self.par,
            meter: &self.meter,
            work: self.used,
        }
    }

    /// The end of a phase: its work counted; a stop is a [`Halt`].
    fn finish<N, F>(&mut self, out: &Outcome<N, F>) -> Result<(), Halt> {
        self.used = out.work;
        match out.stop {
            None => Ok(()),
            Some(stop) => Err(Halt(self.halt(out.lower, out.upper, stop))),
        }
    }
}

/// Evaluate a node: (upper bound, attained value).
fn eval_node(
    curve: &Polyline,
    cells: &[Interval],
    a: (usize, usize),
    b: (usize, usize),
) -> (f64, f64) {
    let mut ev = Vec::with_capacity(2 * curve.segments() + 2);
    let (ca0, ca1, cb0, cb1) = (cells[a.0], cells[a.1], cells[b.0], cells[b.1]);
    let h_min = (cb0.lo.x - ca1.hi.x).max(0.0);
    let h_max = cb1.hi.x - ca0.lo.x;
    let (out_max, _) = scan(curve, Some((ca0.lo, cb1.hi)), h_min, &mut ev);
    let inner = if ca1.hi.le(cb0.lo) {
        Some((ca1.hi, cb0.lo))
    } else {
        None
    };
    let (_, in_min) = scan(curve, inner, h_max, &mut ev);
    let upper = out_max.max(-in_min).min(1.0);
    // attained: the outermost strip of the node, exactly
    let (m, n) = scan(curve, Some((ca0.lo, cb1.hi)), h_max, &mut ev);
    (upper, m.max(-n))
}

/// Strip pairs expanded per batch (fixed: results independent of threads).
const STRIP_BATCH: usize = 32;

/// The strip branch and bound over `(c2, r2)` cell pairs as a problem of
/// the one driver: a node's expansion splits its wider range and scans
/// both halves (one unit of work per half); an elementary pair is a leaf.
struct Strips<'a> {
    curve: &'a Polyline,
    cells: Vec<Interval>,
}

impl Problem for Strips<'_> {
    type Node = Node;
    type Found = ();

    fn bound(&self, n: &Node) -> f64 {
        n.upper
    }

    fn expand(&self, nd: Node, _: &At<'_>) -> Expansion<Node, ()> {
        if nd.a.0 == nd.a.1 && nd.b.0 == nd.b.1 {
            return Expansion::leaf(nd);
        }
        let (wa, wb) = (nd.a.1 - nd.a.0, nd.b.1 - nd.b.0);
        let halves = |r: (usize, usize)| {
            let mid = (r.0 + r.1) / 2;
            [(r.0, mid), (mid + 1, r.1)]
        };
        let kids = if wa >= wb {
            halves(nd.a).map(|a| (a, nd.b))
        } else {
            halves(nd.b).map(|b| (nd.a, b))
        };
        let mut e = Expansion::empty();
        for (a, b) in kids {
            // `c2 <= r2`: the pair holds a box
            if a.0 <= b.1 {
                let b = (b.0.max(a.0), b.1);
                let (u, v) = eval_node(self.curve, &self.cells, a, b);
                e.work += 1;
                e.children.push(Node { a, b, upper: u });
                e = e.with_found(v, ());
            }
        }
        e
    }
}

/// Branch and bound over `(c2, r2)` cell pairs; returns the surviving
/// elementary pairs `(a, b, upper)` and raises `lower`.
fn strip_bnb(
    curve: &Polyline,
    lower: &mut f64,
    work: &mut Work,
) -> Result<Vec<(usize, usize, f64)>, Halt> {
    let cells = cells_of(&cuts(curve, 1));
    let m = cells.len() - 1;
    let (u, v) = eval_node(curve, &cells, (0, m), (0, m));
    let root = Node {
        a: (0, m),
        b: (0, m),
        upper: u,
    };
    let first = Expansion::roots(vec![root], 1).with_found(v, ());
    let problem = Strips { curve, cells };
    let out = work.driver(STRIP_BATCH).run(&problem, *lower, first);
    *lower = out.lower;
    work.finish(&out)?;
    Ok(out.leaves.iter().map(|l| (l.a.0, l.b.0, l.upper)).collect())
}

/// Largest number of kinked terms of a cell solved exactly (more: split).
const SOLVE_KINKS: usize = 3;

/// A 4D cell of the best-first search.
#[derive(Clone, Copy, Debug)]
struct C4 {
    iv: [Interval; 4],
    /// Indices of the grid cells holding the four parameters.
    g: [usize; 4],
    upper: f64,
    /// Whether the cell is an elementary pair (its O(1) bound is tried first).
    root: bool,
}

/// A plane `n . z = c` of the 4D parameter space `z = (c1, r1, c2, r2)`.
#[derive(Clone, Copy, Debug)]
struct Plane {
    n: [f64; 4],
    c: f64,
}

/// Corners of a box: (x parameter, y parameter, sign in the inclusion-exclusion).
const CORNERS: [(usize, usize, f64); 4] = [(1, 3, 1.0), (0, 3, -1.0), (1, 2, -1.0), (0, 2, 1.0)];

/// The exact solver of one 4D cell (module docs).
struct Cell4<'a> {
    curve: &'a Polyline,
    iv: [Interval; 4],
    /// Per corner: affine part `(alpha, beta, gamma)` and the kinked segments.
    aff: [(f64, f64, f64); 4],
    kinked: [Vec<usize>; 4],
}

const ORIGIN: Ext = Ext {
    x: 0.0,
    plus: false,
};

/// [`Cell4::model_bound`] from the affine parts and the sums `kmin, kmax`
/// (divided by `L`) of the ranges of the kinked terms.
fn multilinear_bound(
    iv: &[Interval; 4],
    aff: &[(f64, f64, f64); 4],
    ltot: f64,
    kmin: f64,
    kmax: f64,
) -> f64 {
    // the affine parts summed to `k0 + c . z`, then the 16 vertices as
    // 4 x-choices times 4 y-choices of `(k0 + c.z) / L - w1 w2`
    let mut c = [0.0f64; 4];
    let mut k0 = 0.0f64;
    for (ci, &(i, j, sg)) in CORNERS.iter().enumerate() {
        let (al, be, ga) = aff[ci];
        k0 += sg * al;
        c[i] += sg * be;
        c[j] += sg * ga;
    }
    vertex_bound(iv, k0, c, ltot, kmin, kmax)
}

/// The bound of [`multilinear_bound`] from the summed affine part `k0 + c . z`.
fn vertex_bound(iv: &[Interval; 4], k0: f64, c: [f64; 4], ltot: f64, kmin: f64, kmax: f64) -> f64 {
    let inv = 1.0 / ltot;
    let k0 = k0 * inv;
    let side = |p: usize| {
        let (l0, h0, l1, h1) = (iv[p].lo.x, iv[p].hi.x, iv[p + 1].lo.x, iv[p + 1].hi.x);
        [(l0, l1), (h0, l1), (l0, h1), (h0, h1)]
            .map(|(z0, z1)| ((c[p] * z0 + c[p + 1] * z1) * inv, z1 - z0))
    };
    let (sx, sy) = (side(0), side(2));
    let (mut mmax, mut mmin) = (f64::NEG_INFINITY, f64::INFINITY);
    for &(ax, w1) in &sx {
        for &(ay, w2) in &sy {
            let m = k0 + ax + ay - w1 * w2;
            mmax = mmax.max(m);
            mmin = mmin.min(m);
        }
    }
    // rounding of the affine fit and the sums
    let slack = 1e-14 * (1.0 + mmax.abs() + mmin.abs());
    ((mmax + kmax).max(-(mmin + kmin)) + slack).min(1.0)
}

/// The part of [`root_bound`] owed to the two corners of one x parameter
/// (`c1` in cell `i`: `x = 0`; `r1` in cell `j`: `x = 1`) for a fixed y
/// cell pair: `(k0, c_x, c2, c3, kmin, kmax)` (`kmin, kmax` divided by `L`).
fn half_bound(x: usize, ya: &Grid2, yb: &Grid2, ltot: f64) -> [f64; 6] {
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
fn root_bound(iv: &[Interval; 4], grid: [&Grid2; 4], ltot: f64) -> f64 {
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
struct Grid2 {
    aff: (f64, f64, f64),
    cross: Vec<usize>,
    /// Sum over `cross` of the lengths in `[0, lo] x [0, lo]` and in
    /// `[0, hi] x [0, hi]` (the range of their kinked terms).
    krange: (f64, f64),
}

impl Grid2 {
    fn new(curve: &Polyline, ca: Interval, cb: Interval) -> Self {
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
fn s_row(curve: &Polyline, ey: Ext, xcuts: &[f64]) -> Vec<f64> {
    let mut ev = Vec::with_capacity(2 * curve.segments());
    strip_events(curve, Some((ORIGIN, ey)), &mut ev);
    ev.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut row = Vec::with_capacity(2 * xcuts.len());
    let mut g = DdSum::new();
    let (mut slope, mut x, mut i) = (0.0f64, 0.0f64, 0usize);
    for &c in xcuts {
        while i < ev.len() && ev[i].0 < c && !same(ev[i].0, c) {
            g.add(slope * (ev[i].0 - x));
            x = ev[i].0;
            slope += ev[i].1;
            g.add(ev[i].2);
            i += 1;
        }
        g.add(slope * (c - x));
        x = c;
        row.push(g.value().to_f64());
        while i < ev.len() && same(ev[i].0, c) {
            slope += ev[i].1;
            g.add(ev[i].2);
            i += 1;
        }
        row.push(g.value().to_f64());
    }
    row
}

/// Index of an extended cut value in [`s_row`].
fn ext_index(cuts: &[f64], e: Ext) -> usize {
    let k = cuts.partition_point(|&c| c < e.x && !same(c, e.x));
    2 * k.min(cuts.len().saturating_sub(1)) + usize::from(e.plus)
}

/// The models ([`Grid2`]) of every grid cell in the row of y cell `cb`, in
/// `O(n log n)` plus the crossings: `S` at the row's vertices from two strip
/// scans, each segment tested only against the x cells its part inside the
/// band spans.
fn grid_row(curve: &Polyline, xcuts: &[f64], cx: &[Interval], cb: Interval) -> Vec<Grid2> {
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
fn fit(ca: Interval, cb: Interval, sum: impl Fn(Ext, Ext) -> f64) -> (f64, f64, f64) {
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

impl<'a> Cell4<'a> {
    /// The model of a cell inside the grid cells of `grid` (one per corner):
    /// only the segments crossing a corner's grid cell are examined, those
    /// not crossing the corner's own cell join the affine part.
    fn new(curve: &'a Polyline, iv: [Interval; 4], grid: [&Grid2; 4]) -> Self {
        let mut aff = [(0.0, 0.0, 0.0); 4];
        let mut kinked: [Vec<usize>; 4] = Default::default();
        for (ci, &(i, j, _)) in CORNERS.iter().enumerate() {
            let (ca, cb) = (iv[i], iv[j]);
            let g = grid[ci];
            let open = !same(ca.lo.x, ca.hi.x) && !same(cb.lo.x, cb.hi.x);
            let mut rest = Vec::new();
            for &s in &g.cross {
                if open && crosses(curve, s, ca, cb) {
                    kinked[ci].push(s);
                } else {
                    rest.push(s);
                }
            }
            let (al, be, ga) = g.aff;
            let sum = |a: Ext, b: Ext| {
                let mut acc = DdSum::new();
                acc.add(al);
                acc.add(be * a.x);
                acc.add(ga * b.x);
                for &s in &rest {
                    acc.add(seg_box(curve, s, [ORIGIN; 2], [a, b]));
                }
                acc.value().to_f64()
            };
            aff[ci] = fit(ca, cb, sum);
        }
        Cell4 {
            curve,
            iv,
            aff,
            kinked,
        }
    }

    /// Exact `l` of the (extended) box at a point of the cell's closure.
    fn length_at(&self, e: [Ext; 4]) -> f64 {
        let mut l = DdSum::new();
        for (ci, &(i, j, sg)) in CORNERS.iter().enumerate() {
            let (al, be, ga) = self.aff[ci];
            let mut s = DdSum::new();
            s.add(al);
            s.add(be * e[i].x);
            s.add(ga * e[j].x);
            for &k in &self.kinked[ci] {
                s.add(seg_box(self.curve, k, [ORIGIN; 2], [e[i], e[j]]));
            }
            l.add(sg * s.value().to_f64());
        }
        l.value().to_f64()
    }

    /// The bracket of the cell (monotonicity of `l` under inclusion): the
    /// outer box's length against the inner box's volume and conversely.
    fn bracket(&self) -> f64 {
        let ltot = self.curve.length();
        let [c1, r1, c2, r2] = self.iv;
        let l_out = self.length_at([c1.lo, r1.hi, c2.lo, r2.hi]);
        let v_out = (r1.hi.x - c1.lo.x) * (r2.hi.x - c2.lo.x);
        let (l_in, v_in) = if c1.hi.le(r1.lo) && c2.hi.le(r2.lo) {
            (
                self.length_at([c1.hi, r1.lo, c2.hi, r2.lo]),
                (r1.lo.x - c1.hi.x) * (r2.lo.x - c2.hi.x),
            )
        } else {
            (0.0, 0.0)
        };
        let slack = 1e-14;
        ((l_out / ltot - v_in).max(v_out - l_in / ltot) + slack).min(1.0)
    }

    fn kinks(&self) -> usize {
        self.kinked.iter().map(Vec::len).sum()
    }

    /// Extended coordinate of a value clamped into parameter `k`'s cell.
    fn ext(&self, k: usize, z: f64) -> Ext {
        let c = self.iv[k];
        if z <= c.lo.x {
            c.lo
        } else if z >= c.hi.x {
            c.hi
        } else {
            Ext { x: z, plus: true }
        }
    }

    /// `|F|` of the inclusion-exclusion at a point (clamped into the cell).
    fn value(&self, z: [f64; 4]) -> f64 {
        self.signed(z).abs()
    }

    /// Upper bound of `|F|` on the cell: the multilinear part (affine terms
    /// and `-w1 w2`) at the 16 vertices, plus the kinked terms bracketed by
    /// monotonicity of `S` (the slack is their variation only).
    fn model_bound(&self) -> f64 {
        let ltot = self.curve.length();
        let (mut kmax, mut kmin) = (0.0f64, 0.0f64);
        for (ci, &(i, j, sg)) in CORNERS.iter().enumerate() {
            let (ci_, cj) = (self.iv[i], self.iv[j]);
            for &s in &self.kinked[ci] {
                let lo = seg_box(self.curve, s, [ORIGIN; 2], [ci_.lo, cj.lo]) / ltot;
                let hi = seg_box(self.curve, s, [ORIGIN; 2], [ci_.hi, cj.hi]) / ltot;
                let (a, b) = if sg > 0.0 { (lo, hi) } else { (-hi, -lo) };
                kmin += a;
                kmax += b;
            }
        }
        multilinear_bound(&self.iv, &self.aff, ltot, kmin, kmax)
    }

    fn planes(&self) -> Vec<Plane> {
        let mut v = Vec::new();
        for k in 0..4 {
            let mut n = [0.0; 4];
            n[k] = 1.0;
            v.push(Plane {
                n,
                c: self.iv[k].lo.x,
            });
            if !same(self.iv[k].lo.x, self.iv[k].hi.x) {
                v.push(Plane {
                    n,
                    c: self.iv[k].hi.x,
                });
            }
        }
        for (ci, &(i, j, _)) in CORNERS.iter().enumerate() {
            for &s in &self.kinked[ci] {
                let (p, q) = (self.curve.start(s), self.curve.end(s));
                let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
                let mut n = [0.0; 4];
                n[i] = dy;
                n[j] = -dx;
                v.push(Plane {
                    n,
                    c: p[0] * dy - p[1] * dx,
                });
            }
        }
        v
    }

    /// Exact maximum of `|F|` over the cell.
    fn solve(&self) -> f64 {
        let pl = self.planes();
        let mut best = 0.0f64;
        let mut ts: Vec<f64> = Vec::new();
        for a in 0..pl.len() {
            for b in a + 1..pl.len() {
                for c in b + 1..pl.len() {
                    let Some((p, d)) = line3(&pl[a], &pl[b], &pl[c]) else {
                        continue;
                    };
                    let Some((t0, t1)) = self.clip(&p, &d) else {
                        continue;
                    };
                    ts.clear();
                    ts.push(t0);
                    ts.push(t1);
                    for o in &pl {
                        let nd: f64 = (0..4).map(|k| o.n[k] * d[k]).sum();
                        let nn: f64 = o.n.iter().map(|x| x * x).sum::<f64>().sqrt();
                        if nd.abs() > 1e-12 * nn {
                            let np: f64 = (0..4).map(|k| o.n[k] * p[k]).sum();
                            let t = (o.c - np) / nd;
                            if t > t0 && t < t1 {
                                ts.push(t);
                            }
                        }
                    }
                    ts.sort_by(f64::total_cmp);
                    ts.dedup_by(|x, y| same(*x, *y));
                    let at = |t: f64| std::array::from_fn(|k| p[k] + t * d[k]);
                    let fsigned = |t: f64| self.signed(at(t));
                    let mut fa = fsigned(ts[0]);
                    best = best.max(fa.abs());
                    for w in ts.windows(2) {
                        let (ta, tb) = (w[0], w[1]);
                        let tm = 0.5 * (ta + tb);
                        let (fm, fb) = (fsigned(tm), fsigned(tb));
                        best = best.max(fm.abs()).max(fb.abs());
                        let curv = fa - 2.0 * fm + fb;
                        if curv.abs() > 0.0 {
                            // vertex of the parabola through the three points
                            let ts_ = tm - 0.25 * (tb - ta) * (fb - fa) / curv;
                            if ts_ > ta && ts_ < tb {
                                best = best.max(self.value(at(ts_)));
                            }
                        }
                        fa = fb;
                    }
                }
            }
        }
        best
    }

    fn signed(&self, z: [f64; 4]) -> f64 {
        let e: [Ext; 4] = std::array::from_fn(|k| self.ext(k, z[k]));
        self.length_at(e) / self.curve.length() - (e[1].x - e[0].x) * (e[3].x - e[2].x)
    }

    /// Parameter range of the line `p + t d` inside the cell.
    fn clip(&self, p: &[f64; 4], d: &[f64; 4]) -> Option<(f64, f64)> {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        let dn = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        for k in 0..4 {
            let (lo, hi) = (self.iv[k].lo.x, self.iv[k].hi.x);
            if d[k].abs() <= 1e-14 * dn {
                if p[k] < lo - 1e-12 || p[k] > hi + 1e-12 {
                    return None;
                }
            } else {
                let (mut a, mut b) = ((lo - p[k]) / d[k], (hi - p[k]) / d[k]);
                if a > b {
                    std::mem::swap(&mut a, &mut b);
                }
                t0 = t0.max(a);
                t1 = t1.min(b);
            }
        }
        if t0 > t1 || !t0.is_finite() || !t1.is_finite() {
            return None;
        }
        Some((t0, t1))
    }
}

/// Whether oblique segment `s` passes through the open 2D cell `ca x cb`.
fn crosses(curve: &Polyline, s: usize, ca: Interval, cb: Interval) -> bool {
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

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The line through three planes (`None` unless they are independent):
/// a point and a direction.
fn line3(a: &Plane, b: &Plane, c: &Plane) -> Option<([f64; 4], [f64; 4])> {
    let rows = [a.n, b.n, c.n];
    let minor = |skip: usize| {
        let cols: Vec<usize> = (0..4).filter(|&k| k != skip).collect();
        det3(std::array::from_fn(|r| {
            std::array::from_fn(|cc| rows[r][cols[cc]])
        }))
    };
    let mut d = [0.0; 4];
    for (k, dk) in d.iter_mut().enumerate() {
        let s = if k % 2 == 0 { 1.0 } else { -1.0 };
        *dk = s * minor(k);
    }
    let scale: f64 = rows
        .iter()
        .map(|r| r.iter().map(|x| x * x).sum::<f64>().sqrt())
        .product();
    let dn = d.iter().map(|x| x * x).sum::<f64>().sqrt();
    if dn.is_nan() || dn <= 1e-12 * scale {
        return None;
    }
    // a point: solve with the coordinate of largest |d| set to 0
    let skip = (0..4)
        .max_by(|&i, &j| d[i].abs().total_cmp(&d[j].abs()))
        .unwrap_or(0);
    let cols: Vec<usize> = (0..4).filter(|&k| k != skip).collect();
    let m: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|cc| rows[r][cols[cc]]));
    let rhs = [a.c, b.c, c.c];
    let dm = det3(m);
    let mut p = [0.0; 4];
    for (cc, &col) in cols.iter().enumerate() {
        let mut mm = m;
        for r in 0..3 {
            mm[r][cc] = rhs[r];
        }
        p[col] = det3(mm) / dm;
    }
    let dd: [f64; 4] = std::array::from_fn(|k| d[k] / dn);
    Some((p, dd))
}

/// Exact extreme discrepancy of a 2D polyline (module docs).
pub(super) fn extreme_exact_2d(
    curve: &Polyline,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    let work = Work {
        used: 0,
        meter: options.budget.start(),
        par: options.par,
    };
    let r = options.par.install(|| run(curve, work))?;
    Ok(r.unwrap_or_else(|Halt(b)| b))
}

/// The phases of the algorithm (module docs): strips, candidate 4D cells,
/// best-first search over them.
fn run(curve: &Polyline, mut work: Work) -> Result<Bounds, Halt> {
    let mut lower = 0.0f64;
    let (ys, grid) = strips(curve, &mut lower, &mut work)?;
    let pairs = candidate_cells(&grid, &ys, lower, work.par);
    search_cells(&grid, &pairs, &mut lower, &mut work)?;
    Ok(Bounds::exact(lower, NAME).with_work(work.used))
}

/// A surviving y cell pair `(a, b, upper)` of the strip branch and bound.
type Strip = (usize, usize, f64);

/// A surviving elementary cell pair `(upper, i, j, a, b)`: x cells `i <= j`
/// for `(c1, r1)`, y cells `a <= b` for `(c2, r2)`.
type Pair = (f64, usize, usize, usize, usize);

/// What the strip phase leaves: the cells on both axes, the bounds of the
/// x cell pairs from the transposed strip search, and the corner models of
/// the grid rows the surviving y pairs touch.
struct Grid<'a> {
    curve: &'a Polyline,
    xcuts: Vec<f64>,
    cx: Vec<Interval>,
    cy: Vec<Interval>,
    /// Upper bound of x cell pair `(i, j)` at `i * cx.len() + j`.
    xub: Vec<f64>,
    rows: Vec<Option<Vec<Grid2>>>,
    ltot: f64,
}

impl Grid<'_> {
    /// The corner model of grid cell (x cell `i`, y cell `a`), if built.
    fn model(&self, i: usize, a: usize) -> Option<&Grid2> {
        self.rows[a].as_ref().and_then(|r| r.get(i))
    }
}

/// Phase 1: the strip branch and bound on both axes (raising `lower`), the
/// surviving y cell pairs, and the grid rows they need.
fn strips<'a>(
    curve: &'a Polyline,
    lower: &mut f64,
    work: &mut Work,
) -> Result<(Vec<Strip>, Grid<'a>), Halt> {
    let swapped = curve.swap_axes(0, 1);
    let ys = strip_bnb(curve, lower, work)?;
    let xs = strip_bnb(&swapped, lower, work)?;
    let (xcuts, ycuts) = (cuts(curve, 0), cuts(curve, 1));
    let (cx, cy) = (cells_of(&xcuts), cells_of(&ycuts));
    // x cell pairs that survive the transposed branch and bound
    let mx = cx.len();
    let mut xub = vec![f64::NEG_INFINITY; mx * mx];
    for x in &xs {
        xub[x.0 * mx + x.1] = x.2;
    }
    let ys: Vec<_> = ys.into_iter().filter(|y| y.2 > *lower + TOL).collect();
    work.spend(ys.len(), *lower, 1.0)?;
    // the corner models of every grid cell in the rows the pairs touch
    let mut need = vec![false; cy.len()];
    for &(a, b, _) in &ys {
        need[a] = true;
        need[b] = true;
    }
    let row_ids: Vec<usize> = (0..cy.len()).filter(|&r| need[r]).collect();
    work.spend(row_ids.len() * curve.segments(), *lower, 1.0)?;
    let built = work
        .par
        .map(row_ids.clone(), |r| grid_row(curve, &xcuts, &cx, cy[r]));
    let mut rows: Vec<Option<Vec<Grid2>>> = (0..cy.len()).map(|_| None).collect();
    for (r, g) in row_ids.into_iter().zip(built) {
        rows[r] = Some(g);
    }
    let ltot = curve.length();
    let grid = Grid {
        curve,
        xcuts,
        cx,
        cy,
        xub,
        rows,
        ltot,
    };
    Ok((ys, grid))
}

/// Phase 2: for every surviving `(c2, r2)` cell pair, the x cell pairs whose
/// bound (the strip scans, localised to the x cells) exceeds `lower`; best
/// first, ties in index order.
fn candidate_cells(g: &Grid<'_>, ys: &[Strip], lower: f64, par: Par) -> Vec<Pair> {
    let per_y = par.map(ys.to_vec(), |(a, b, _)| {
        pairs_of_strip(g, a, b, lower + TOL)
    });
    let mut pairs: Vec<Pair> = per_y.into_iter().flatten().collect();
    pairs.sort_by(|p, q| {
        q.0.total_cmp(&p.0)
            .then_with(|| (p.1, p.2, p.3, p.4).cmp(&(q.1, q.2, q.3, q.4)))
    });
    pairs
}

/// The x cell pairs `(i, j)` of the y cell pair `(a, b)` whose bound exceeds
/// `thr`, output-sensitive: `j >= i` with `out_max[j] > out_min[i] + thr` or
/// `inn_min[j] < inn_max[i] - thr`.
fn pairs_of_strip(g: &Grid<'_>, a: usize, b: usize, thr: f64) -> Vec<Pair> {
    let (ca, cb) = (g.cy[a], g.cy[b]);
    let (out, inn) = strip_scans(g, ca, cb);
    let t_out = MaxTree::new(&out.iter().map(|r| r.1).collect::<Vec<_>>());
    let t_in = MaxTree::new(&inn.iter().map(|r| -r.0).collect::<Vec<_>>());
    // the O(1) model bounds of the elementary pairs, split into the
    // parts of the corners of c1 (cell i) and of r1 (cell j)
    let halves = |x: usize| -> Vec<Option<[f64; 6]>> {
        (0..out.len())
            .map(|i| match (g.model(i, a), g.model(i, b)) {
                (Some(ga), Some(gb)) => Some(half_bound(x, ga, gb, g.ltot)),
                _ => None,
            })
            .collect()
    };
    let (left, right) = (halves(0), halves(1));
    let mx = g.cx.len();
    let mut found = Vec::new();
    let (mut ja, mut jb) = (Vec::new(), Vec::new());
    for i in 0..out.len() {
        ja.clear();
        jb.clear();
        t_out.report(i, out[i].0 + thr, &mut ja);
        t_in.report(i, thr - inn[i].1, &mut jb);
        // each j once: those of the second list not already in the first
        jb.retain(|&j| out[j].1 - out[i].0 <= thr);
        for &j in ja.iter().chain(&jb) {
            let u = (out[j].1 - out[i].0).max(inn[i].1 - inn[j].0);
            let ux = g.xub[i * mx + j];
            if u <= thr || ux <= thr {
                continue;
            }
            let ub = match (left[i], right[j]) {
                (Some(l), Some(r)) => {
                    let iv = [g.cx[i], g.cx[j], ca, cb];
                    let c = [l[1], r[1], l[2] + r[2], l[3] + r[3]];
                    vertex_bound(&iv, l[0] + r[0], c, g.ltot, l[4] + r[4], l[5] + r[5])
                }
                _ => 1.0,
            };
            let ub = ub.min(u).min(ux);
            if ub > thr {
                found.push((ub, i, j, a, b));
            }
        }
    }
    found
}

/// The outer and inner strip scans of the y cell pair `(ca, cb)`, localised
/// to the x cells: per x cell, `(min, max)` of the outer strip's `F` and of
/// the inner strip's.
#[allow(clippy::type_complexity)]
fn strip_scans(g: &Grid<'_>, ca: Interval, cb: Interval) -> (Vec<(f64, f64)>, Vec<(f64, f64)>) {
    let h_min = (cb.lo.x - ca.hi.x).max(0.0);
    let h_max = cb.hi.x - ca.lo.x;
    let mut ev = Vec::new();
    let (mut out, mut inn) = (Vec::new(), Vec::new());
    let outer = Some((ca.lo, cb.hi));
    scan_rec(g.curve, outer, h_min, &mut ev, Some((&g.xcuts, &mut out)));
    let inner = if ca.hi.le(cb.lo) {
        Some((ca.hi, cb.lo))
    } else {
        None
    };
    scan_rec(g.curve, inner, h_max, &mut ev, Some((&g.xcuts, &mut inn)));
    (out, inn)
}

/// Phase 3: best-first over 4D cells: bracket, split the widest parameter
/// at its midpoint (no vertex line inside, so the cells stay free of axis
/// kinks) until few segments cross the corners' cells, then solve exactly.
/// The pairs (sorted, best first) are the roots, in that order (ties: the
/// earlier pair first, and every pair before the cells split from it).
fn search_cells(
    g: &Grid<'_>,
    pairs: &[Pair],
    lower: &mut f64,
    work: &mut Work,
) -> Result<(), Halt> {
    let roots = pairs
        .iter()
        .map(|&(u, i, j, a, b)| C4 {
            iv: [g.cx[i], g.cx[j], g.cy[a], g.cy[b]],
            g: [i, j, a, b],
            upper: u,
            root: true,
        })
        .collect();
    let out = work
        .driver(BATCH)
        .run(&Cells4 { g }, *lower, Expansion::roots(roots, 0));
    *lower = out.lower;
    work.finish(&out)
}

/// The 4D cells as a problem of the one driver.
struct Cells4<'g, 'a> {
    g: &'g Grid<'a>,
}

impl Problem for Cells4<'_, '_> {
    type Node = C4;
    type Found = ();

    fn bound(&self, c: &C4) -> f64 {
        c.upper
    }

    fn expand(&self, c: C4, at: &At<'_>) -> Expansion<C4, ()> {
        expand(self.g, &c, at.lower)
    }
}

/// Evaluate one 4D cell against the best value `lo`: pruned (settled at the
/// bound that prunes it), solved exactly, or split in two along its widest
/// parameter. Work: one unit per bound, `(k + 8)^3` per exact solve with `k`
/// kinks.
fn expand(g: &Grid<'_>, c: &C4, lo: f64) -> Expansion<C4, ()> {
    // every corner's grid cell has a model (the keys cover all pairs)
    let own = CORNERS.map(|(p, q, _)| match g.model(c.g[p], c.g[q]) {
        Some(_) => None,
        None => Some(Grid2::new(g.curve, g.cx[c.g[p]], g.cy[c.g[q]])),
    });
    let ms: [Option<&Grid2>; 4] = std::array::from_fn(|k| {
        let (p, q, _) = CORNERS[k];
        own[k].as_ref().or_else(|| g.model(c.g[p], c.g[q]))
    });
    // (always all present: `own[k]` is built when the lookup fails)
    let [Some(m0), Some(m1), Some(m2), Some(m3)] = ms else {
        return Expansion::settle(c.upper, 1);
    };
    let ms = [m0, m1, m2, m3];
    // a root (an elementary pair): its model bound in O(1) first
    if c.root {
        let ub = root_bound(&c.iv, ms, g.ltot).min(c.upper);
        if ub <= lo + TOL {
            return Expansion::settle(ub, 1);
        }
    }
    let cell = Cell4::new(g.curve, c.iv, ms);
    // the model bound first (cheaper), then the bracket
    let k = cell.kinks();
    let ub = cell.model_bound().min(c.upper);
    if ub <= lo + TOL {
        return Expansion::settle(ub, 1);
    }
    let br = cell.bracket();
    if br <= lo + TOL {
        return Expansion::settle(br, 1);
    }
    let width = |k: usize| c.iv[k].hi.x - c.iv[k].lo.x;
    let widest = (0..4)
        .max_by(|&p, &q| width(p).total_cmp(&width(q)))
        .unwrap_or(0);
    let w = width(widest);
    if k <= SOLVE_KINKS || (k <= 3 * SOLVE_KINKS && w < 1e-3) || w < 1e-6 {
        let h = (k + 8) as u64;
        let v = cell.solve();
        return Expansion::settle(v, 1 + h * h * h).with_found(v, ());
    }
    let mid = 0.5 * (c.iv[widest].lo.x + c.iv[widest].hi.x);
    let halves = [
        Interval {
            lo: c.iv[widest].lo,
            hi: Ext::plus(mid),
        },
        Interval {
            lo: Ext::plus(mid),
            hi: c.iv[widest].hi,
        },
    ];
    let children = halves
        .into_iter()
        .map(|half| {
            let mut iv = c.iv;
            iv[widest] = half;
            C4 {
                iv,
                g: c.g,
                upper: ub,
                root: false,
            }
        })
        .collect();
    Expansion::roots(children, 3)
}
