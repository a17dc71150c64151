//! Certified bounds by branch and bound over cells of upper corners (after
//! Thiemard, "An algorithm to compute bounds for the star discrepancy",
//! 2001, with the bracketing of Gnewuch, "Bracketing numbers for
//! axis-parallel boxes", 2008).
//!
//! A cell is a set of corners between `a` and `b` (`a < b` on every axis).
//! Point counts and volume are non-decreasing in the corner `r`, so with
//! `C(a) = #[0, a]` and `O(b) = #[0, b)`:
//!
//! * open boxes, corners `a < r <= b`: `vol r - #[0,r)/n <= vol b - C(a)/n`;
//! * closed boxes, corners `a <= r < b`: `#[0,r]/n - vol r <= O(b)/n - vol a`.
//!
//! These half-open cells tile the corners when cells are split at a value
//! `m` into `[a, b with b_k = m]` and `[a with a_k = m, b]`; the root is
//! `[0, 1+]^d` with `1+` the float after 1 (so closed boxes reaching 1 are
//! inside it; open corners beyond 1 only loosen the bound by an ulp, and
//! cells with some `a_k = 1` hold no real open corner).
//!
//! Cells are split at point coordinates only: the counts change only there,
//! so a cell whose boundary set (the points `p < b` that are not `<= a`) is
//! empty has no coordinate strictly inside it, and its bounds are attained
//! (open at `b`, closed at `a`): it is solved exactly. Each cell carries
//! `C(a)` and its boundary points only, so counting is `O(#boundary)`.
//!
//! The bound of a cell that must be split is sharpened by DEM's cell
//! programme ([`Ctx::refine`]): boundary points above `a` on one axis are
//! handled exactly; a point above `a` on several axes `S` is replaced by
//! one-axis terms that bound its indicator from the safe side (closed boxes:
//! counted once the corner passes it on its deepest axis of `S`; open
//! boxes: counted by copies on each axis of `S` less `|S| - 1` when most
//! corners of the cell lie above it, else never). At d = 8, n = 1000 these
//! two relaxations cut the cells needed for gap 0.04 thirtyfold against
//! "always in" / "never in".
//!
//! Every corner evaluated is an actual box, so the best of them is a
//! certified lower bound (started from the heuristic's). A cell is split
//! only while its upper bound exceeds `lower + gap`; cells are taken best
//! first (largest upper bound first, from a heap) in fixed-size batches that
//! run in parallel, each task expanding a fixed number of cells depth first
//! against the lower bound of its batch. Batches, tasks and merges do not
//! depend on the thread count, so neither does the result.

use super::exact::{make_box, programme_sides, Choices, Rows};
use super::heuristic;
use super::input::{volume, Pts};
use super::StarOptions;
use crate::{Bounds, BoxKind, DiscrepancyError};
use ldc_core::search::{At, Driver, Expansion, Problem};
use ldc_core::Meter;

/// Share of a cell's corners above a multi point beyond which the open
/// side counts it by copies (see [`Ctx::refine`]). Tuned on Halton sets:
/// at d = 8, n = 1000 the cells needed for gap 0.01 are fewest near 0.15
/// (0.1: +20 %, 0.25: +60 %; never: gap 0.01 not reached in minutes).
const COPY_SHARE: f64 = 0.15;

/// The float after 1: the upper end of the root cell.
const ONE_PLUS: f64 = 1.0 + f64::EPSILON;

struct Cell {
    a: Vec<f64>,
    b: Vec<f64>,
    /// `C(a) = #[0, a]`.
    base: usize,
    /// Points `p < b` that are not `<= a`.
    pts: Vec<u32>,
    /// Upper bound of the local discrepancy over the cell's corners.
    upper: f64,
}

/// The best box found so far.
#[derive(Clone)]
struct Low {
    value: f64,
    corner: Vec<f64>,
    kind: BoxKind,
}

impl Low {
    fn offer(&mut self, value: f64, corner: &[f64], kind: BoxKind) {
        if value > self.value {
            self.value = value;
            self.corner.clear();
            self.corner.extend_from_slice(corner);
            self.kind = kind;
        }
    }
}

/// Scratch space of the split search.
#[derive(Default)]
struct Scratch {
    /// Per axis: coordinates of the boundary points above `a` on that axis only.
    above: Vec<Vec<f64>>,
    corner: Vec<f64>,
    /// Per axis: the one-axis points plus the multi points assigned to it.
    assigned: Vec<Vec<f64>>,
    /// Rows of the bound-only programme ([`super::exact::programme_sides`]).
    rows: Rows,
}

/// The programme's bound of a cell.
struct Refined {
    upper: f64,
    /// Whether the bound is the cell's exact maximum (no boundary point
    /// leaves `a` on two or more axes).
    exact: bool,
    /// Kind and number of one-axis points of the best entry.
    best: (BoxKind, usize),
}

struct Ctx<'a> {
    p: &'a Pts,
    nf: f64,
    gap: f64,
    slack: f64,
}

impl Ctx<'_> {
    /// Upper bound of a cell from `C(a)` and its number of boundary points.
    fn upper(&self, a: &[f64], b: &[f64], base: usize, npts: usize) -> f64 {
        let closed = (base + npts) as f64 / self.nf - volume(a);
        let open = if a.iter().any(|&x| x >= 1.0) {
            f64::NEG_INFINITY
        } else {
            volume(b) - base as f64 / self.nf
        };
        open.max(closed) + self.slack
    }

    /// Offer the cell's actual boxes to `low`: closed at `a`, closed at the
    /// corner snapped onto its points, open at `b` (clamped to 1).
    fn offer(&self, c: &Cell, low: &mut Low, s: &mut Scratch) {
        let nf = self.nf;
        low.offer(c.base as f64 / nf - volume(&c.a), &c.a, BoxKind::Closed);
        if !c.pts.is_empty() {
            s.corner.clone_from(&c.a);
            for &i in &c.pts {
                for (m, &x) in s.corner.iter_mut().zip(self.p.row(i as usize)) {
                    if x > *m {
                        *m = x;
                    }
                }
            }
            let v = (c.base + c.pts.len()) as f64 / nf - volume(&s.corner);
            low.offer(v, &s.corner, BoxKind::Closed);
        }
        if c.a.iter().all(|&x| x < 1.0) {
            s.corner.clear();
            s.corner.extend(c.b.iter().map(|&x| x.min(1.0)));
            let clamped = c.b.iter().any(|&x| x > 1.0);
            let inside = if clamped {
                let r = &s.corner;
                c.pts
                    .iter()
                    .filter(|&&i| self.p.row(i as usize).iter().zip(r).all(|(&x, &y)| x < y))
                    .count()
            } else {
                c.pts.len()
            };
            let v = volume(&s.corner) - (c.base + inside) as f64 / nf;
            low.offer(v, &s.corner, BoxKind::Open);
        }
    }

    /// Where to split by volume (Thiemard's rule): per axis the value `m*`
    /// that equalises the children's volume widths `vol b - vol a`; the axis
    /// whose larger child width is smallest wins (then the one cutting the
    /// most volume). Splitting between point coordinates is allowed: the
    /// bounds hold for any `m`. `None` for an exact cell (no boundary point).
    fn choose(&self, c: &Cell) -> Option<(usize, f64)> {
        let d = self.p.d;
        if c.pts.is_empty() {
            return None;
        }
        // per axis: (products of the other axes of a and of b, m*)
        let mut star = Vec::with_capacity(d);
        for k in 0..d {
            let (mut pa, mut pb) = (1.0, 1.0);
            for j in 0..d {
                if j != k {
                    pa *= c.a[j];
                    pb *= c.b[j];
                }
            }
            let (ak, bk) = (c.a[k], c.b[k]);
            let m = (ak * pa + bk * pb) / (pa + pb);
            let m = if m > ak && m < bk { m } else { 0.5 * (ak + bk) };
            star.push((pa, pb, m));
        }
        // (larger child width, minus the slab volume: ties go to the axis
        // cutting most volume, as when a is 0 on several axes)
        let mut best: Option<(f64, f64, usize, f64)> = None;
        for (k, &(pa, pb, m)) in star.iter().enumerate() {
            let (ak, bk) = (c.a[k], c.b[k]);
            if !(m > ak && m < bk) {
                continue;
            }
            let worst = (m * pb - ak * pa).max(bk * pb - m * pa);
            let slab = -(bk - ak) * pb;
            if best.is_none_or(|b| worst < b.0 || (worst <= b.0 && slab < b.1)) {
                best = Some((worst, slab, k, m));
            }
        }
        best.map(|(_, _, k, m)| (k, m))
    }

    /// Where to split once the cell programme has run: its slack comes from
    /// the boundary points above `a` on two or more axes ("multi" points),
    /// so split the axis and at the median coordinate that leave the fewest
    /// multi points in the worse child (a multi point leaves the lower child
    /// when `p_k >= m` and loses axis `k` in the upper one when `p_k <= m`).
    /// Falls back to [`Ctx::choose`] when no multi point is left.
    #[allow(clippy::needless_range_loop)] // rows, corners and lists indexed by axis
    fn choose_multi(&self, c: &Cell, s: &mut Scratch) -> Option<(usize, f64)> {
        let d = self.p.d;
        s.above.resize_with(d, Vec::new);
        for v in s.above.iter_mut() {
            v.clear();
        }
        // per axis: coordinates of multi points above a there, and of those
        // with three or more axes above a
        let mut multi = 0usize;
        let mut deep: Vec<Vec<f64>> = vec![Vec::new(); d];
        for &i in &c.pts {
            let row = self.p.row(i as usize);
            let cnt = (0..d).filter(|&k| row[k] > c.a[k]).count();
            if cnt < 2 {
                continue;
            }
            multi += 1;
            for k in 0..d {
                if row[k] > c.a[k] {
                    s.above[k].push(row[k]);
                    if cnt >= 3 {
                        deep[k].push(row[k]);
                    }
                }
            }
        }
        if multi == 0 {
            return self.choose(c);
        }
        let mut best: Option<((usize, usize), usize, f64)> = None;
        for k in 0..d {
            let v = &mut s.above[k];
            if v.is_empty() {
                continue;
            }
            v.sort_unstable_by(f64::total_cmp);
            let m = v[v.len() / 2];
            let out = multi - v.len();
            let below = v.partition_point(|&x| x < m);
            let above = v.len() - v.partition_point(|&x| x <= m);
            let still = deep[k].iter().filter(|&&x| x <= m).count();
            let m1 = out + below;
            let m2 = out + above + still;
            let key = (m1.max(m2), m1 + m2);
            if best.is_none_or(|b| key < b.0) {
                best = Some((key, k, m));
            }
        }
        best.map(|(_, k, m)| (k, m))
    }

    /// Split at `(k, m)` into the lower and the upper child.
    fn split(&self, c: Cell, k: usize, m: f64) -> (Cell, Cell) {
        let mut b1 = c.b.clone();
        b1[k] = m;
        let mut a2 = c.a.clone();
        a2[k] = m;
        let mut p1 = Vec::new();
        let mut p2 = Vec::with_capacity(c.pts.len());
        let mut base2 = c.base;
        for &i in &c.pts {
            let row = self.p.row(i as usize);
            if row[k] < m {
                p1.push(i);
            }
            if row.iter().zip(&a2).all(|(&x, &y)| x <= y) {
                base2 += 1;
            } else {
                p2.push(i);
            }
        }
        let u1 = self.upper(&c.a, &b1, c.base, p1.len());
        let u2 = self.upper(&a2, &c.b, base2, p2.len());
        (
            Cell {
                a: c.a,
                b: b1,
                base: c.base,
                pts: p1,
                upper: u1,
            },
            Cell {
                a: a2,
                b: c.b,
                base: base2,
                pts: p2,
                upper: u2,
            },
        )
    }

    /// A sharper bound by DEM's cell programme (Dobkin, Eppstein and
    /// Mitchell; Wahlstrom's `oydiscr_cell`): the boundary points above `a`
    /// on one axis `k` only ("one-axis" points) enter the box exactly when
    /// `r_k` passes their coordinate, so for them the best corner is a
    /// dynamic programme over the axes. A point above `a` on the axes `S`,
    /// `|S| >= 2` (a "multi" point), couples the axes; it is replaced by
    /// one-axis terms that bound its indicator from the safe side:
    ///
    /// * closed boxes, `[p in [0, r]] = prod_{k in S} [r_k >= p_k] <= [r_h >= p_h]`
    ///   for any `h in S`: the point counts as a one-axis point on `h`, the
    ///   axis where it lies deepest in the cell (largest
    ///   `(p_h - a_h) / (b_h - a_h)`, the one a corner passes least often),
    ///   so counts are overestimated;
    /// * open boxes, `[p in [0, r)] >= max(0, sum_{k in S} [r_k > p_k] - (|S| - 1))`:
    ///   a point likely inside (the share `prod_{k in S} (b_k - p_k) / (b_k - a_k)`
    ///   of the cell's corners above it exceeds [`COPY_SHARE`]) enters as
    ///   one-axis copies on each of its axes with `|S| - 1` subtracted from
    ///   the count (exact when the corner is above it on all axes or all but
    ///   one), any other counts as never in; counts are underestimated.
    ///
    /// Closed and open sides then run separate one-sided programmes; the
    /// bound is exact when there is no multi point.
    #[allow(clippy::needless_range_loop)] // rows and corners indexed by axis
    fn refine(&self, c: &Cell, meter: &Meter, s: &mut Scratch) -> Refined {
        let d = self.p.d;
        let nf = self.nf;
        for v in [&mut s.above, &mut s.assigned] {
            v.resize_with(d, Vec::new);
            for w in v.iter_mut() {
                w.clear();
            }
        }
        let mut multi = 0usize;
        // copies subtracted from the open count
        let mut extra = 0usize;
        let mut inside = 0usize;
        for &i in &c.pts {
            let row = self.p.row(i as usize);
            let mut cnt = 0;
            let mut axis = 0;
            let mut deepest = f64::NEG_INFINITY;
            let mut share = 1.0;
            for k in 0..d {
                if row[k] > c.a[k] {
                    cnt += 1;
                    let w = c.b[k] - c.a[k];
                    let depth = (row[k] - c.a[k]) / w;
                    if depth > deepest {
                        deepest = depth;
                        axis = k;
                    }
                    share *= (c.b[k] - row[k]) / w;
                }
            }
            if cnt == 0 {
                // `p <= a` (not left in a boundary set by the search; kept
                // safe): in every box of the cell, closed and open
                inside += 1;
                continue;
            }
            s.assigned[axis].push(row[axis]);
            if cnt == 1 {
                s.above[axis].push(row[axis]);
            } else {
                multi += 1;
                if share > COPY_SHARE {
                    extra += cnt - 1;
                    for k in 0..d {
                        if row[k] > c.a[k] {
                            s.above[k].push(row[k]);
                        }
                    }
                }
            }
        }
        for v in s.above.iter_mut().chain(s.assigned.iter_mut()) {
            v.sort_unstable_by(f64::total_cmp);
        }
        let mut best = (f64::NEG_INFINITY, (BoxKind::Closed, 0));
        // out of time inside a big cell: no refinement (the cell's own bound
        // stands; the caller stops before the next cell)
        let stop = || meter.interrupted().is_some();
        let unrefined = Refined {
            upper: f64::INFINITY,
            exact: false,
            best: best.1,
        };
        let Some(maxc) =
            programme_sides::<true, false>(&s.assigned, &c.a, &c.b, &mut s.rows, &stop)
        else {
            return unrefined;
        };
        for j in 0..=maxc {
            let closed = (c.base + inside + j) as f64 / nf - s.rows.small[j];
            if closed > best.0 {
                best = (closed, (BoxKind::Closed, j));
            }
        }
        // no open corner in a cell with some a_k = 1 (see the module docs)
        if c.a.iter().all(|&x| x < 1.0) {
            let Some(maxp) =
                programme_sides::<false, true>(&s.above, &c.a, &c.b, &mut s.rows, &stop)
            else {
                return unrefined;
            };
            for j in 0..=maxp {
                // count c.base + j - extra, an underestimate
                let open = (s.rows.big[j] - (c.base + inside + j) as f64 / nf) + extra as f64 / nf;
                if open > best.0 {
                    best = (open, (BoxKind::Open, j));
                }
            }
        }
        Refined {
            upper: best.0 + self.slack,
            exact: multi == 0 && inside == 0,
            best: best.1,
        }
    }

    /// The corner of the programme's entry `(kind, j)` (after [`Ctx::refine`]
    /// on the same cell), offered to `low` with its true local discrepancy.
    fn offer_refined(&self, c: &Cell, (kind, j): (BoxKind, usize), low: &mut Low, s: &Scratch) {
        // exact cells only: `s.above` holds every boundary point
        let mut r = Choices::new(&s.above, &c.a, &c.b).corner(kind, j);
        if kind == BoxKind::Open {
            for x in r.iter_mut() {
                *x = x.min(1.0);
            }
        }
        let inside = c
            .pts
            .iter()
            .filter(|&&i| {
                let row = self.p.row(i as usize);
                match kind {
                    BoxKind::Closed => row.iter().zip(&r).all(|(&x, &y)| x <= y),
                    BoxKind::Open => row.iter().zip(&r).all(|(&x, &y)| x < y),
                }
            })
            .count();
        let cnt = (c.base + inside) as f64 / self.nf;
        let v = match kind {
            BoxKind::Closed => cnt - volume(&r),
            BoxKind::Open => volume(&r) - cnt,
        };
        low.offer(v, &r, kind);
    }

    /// Expand cells depth first from `root` until their estimated cost
    /// reaches `budget` (a count of operations, so tasks of a batch are of
    /// similar size whatever their cells), pruning against
    /// `low` (raised by every box met), or until `meter`'s time runs out or
    /// the caller cancels (checked before every cell: a batch must not run
    /// far past the deadline). Returns the largest upper bound of the cells
    /// settled and the cells left over.
    fn task(
        &self,
        root: Cell,
        mut low: Low,
        budget: u64,
        meter: &Meter,
        s: &mut Scratch,
    ) -> TaskOut {
        let mut stack = vec![root];
        let mut settled = f64::NEG_INFINITY;
        let mut expanded = 0u64;
        let mut work = 0u64;
        while let Some(c) = stack.pop() {
            if c.upper <= low.value + self.gap {
                settled = settled.max(c.upper);
                continue;
            }
            if work >= budget || (expanded > 0 && meter.interrupted().is_some()) {
                stack.push(c);
                break;
            }
            expanded += 1;
            // the cell programme costs about K^2 / d for K boundary points
            let k = c.pts.len() as u64;
            work += 1 + k + k * k / self.p.d as u64;
            let r = self.refine(&c, meter, s);
            let mut c = c;
            c.upper = c.upper.min(r.upper);
            if r.exact {
                if c.upper > low.value + self.gap {
                    self.offer_refined(&c, r.best, &mut low, s);
                }
                settled = settled.max(c.upper);
                continue;
            }
            if c.upper <= low.value + self.gap {
                settled = settled.max(c.upper);
                continue;
            }
            let cap = c.upper;
            match self.choose_multi(&c, s) {
                None => settled = settled.max(c.upper),
                Some((k, m)) => {
                    let (mut c1, mut c2) = self.split(c, k, m);
                    c1.upper = c1.upper.min(cap);
                    c2.upper = c2.upper.min(cap);
                    self.offer(&c1, &mut low, s);
                    self.offer(&c2, &mut low, s);
                    if c1.upper >= c2.upper {
                        stack.push(c2);
                        stack.push(c1);
                    } else {
                        stack.push(c1);
                        stack.push(c2);
                    }
                }
            }
        }
        TaskOut {
            settled,
            low,
            left: stack,
            expanded,
        }
    }
}

struct TaskOut {
    settled: f64,
    low: Low,
    left: Vec<Cell>,
    expanded: u64,
}

/// Cells taken from the heap per batch (fixed: the result must not depend
/// on the thread count).
const BATCH: usize = 64;

impl Problem for Ctx<'_> {
    type Node = Cell;
    type Found = Low;

    fn bound(&self, c: &Cell) -> f64 {
        c.upper
    }

    /// A bounded depth-first task from the cell: one level while few cells
    /// are open (the lower bound rises fastest best first), then up to
    /// `2^20` operations.
    fn expand(&self, c: Cell, at: &At<'_>) -> Expansion<Cell, Low> {
        let budget = if at.open < 1 << 8 { 1 } else { 1 << 20 };
        let low = Low {
            value: at.lower,
            corner: Vec::new(),
            kind: BoxKind::Open,
        };
        let mut s = Scratch::default();
        let o = self.task(c, low, budget, at.meter, &mut s);
        Expansion {
            children: o.left,
            found: Some((o.low.value, o.low)),
            settled: o.settled,
            leaves: Vec::new(),
            work: 2 * o.expanded,
        }
    }
}

/// Certified bounds (module docs); `opts.gap` was checked by the caller.
/// `meter` is checked before every cell (by the driver before every task,
/// by a task before every cell); a quarter of its time goes to the
/// heuristic warm start. The work limit counts cells evaluated.
pub(crate) fn run(p: &Pts, opts: &StarOptions, meter: &Meter) -> Result<Bounds, DiscrepancyError> {
    let d = p.d;
    let mut low = Low {
        value: f64::NEG_INFINITY,
        corner: vec![1.0; d],
        kind: BoxKind::Open,
    };
    if opts.warm_start > 0 {
        let r = heuristic::warm_start(p, opts, opts.warm_start, &meter.share(0.25))?;
        low = Low {
            value: r.value,
            corner: r.attained.corner,
            kind: r.attained.kind,
        };
    }
    search(p, opts, meter, (vec![0.0; d], vec![ONE_PLUS; d]), low)
}

/// The cuts of the first coordinate that split the corners into `parts`
/// slabs `cuts[k] <= r_0 < cuts[k + 1]` of about equal numbers of points:
/// `0`, the points' first coordinates at the quantiles `k / parts`, and the
/// float after 1. Repeated cuts (ties) leave a slab empty.
fn part_cuts(p: &Pts, parts: usize) -> Vec<f64> {
    let mut x0: Vec<f64> = (0..p.n).map(|i| p.row(i)[0]).collect();
    x0.sort_by(f64::total_cmp);
    let mut cuts = vec![0.0];
    cuts.extend((1..parts).map(|k| x0[k * p.n / parts].max(0.0)));
    cuts.push(ONE_PLUS);
    cuts
}

/// The certified bounds of the corners `r` in slab `part` of `parts`
/// ([`part_cuts`]; the slabs tile the corners as the search's own splits
/// do), pruned against `known` (the value of an actual box: a heuristic's
/// lower bound). `lower` is the best box found in the slab (its witness;
/// `0` for an empty slab), `upper` bounds every corner of the slab. The
/// bounds of the whole set: the largest `lower` (and `known`), the largest
/// `upper`; each slab stops at `upper <= max(lower, known) + gap`.
pub(crate) fn run_part(
    p: &Pts,
    opts: &StarOptions,
    meter: &Meter,
    (part, parts): (usize, usize),
    known: f64,
) -> Result<Bounds, DiscrepancyError> {
    let cuts = part_cuts(p, parts);
    let (lo, hi) = (cuts[part], cuts[part + 1]);
    if lo >= hi {
        return Ok(Bounds::exact(0.0, "bounds"));
    }
    let d = p.d;
    let (mut a, mut b) = (vec![0.0; d], vec![ONE_PLUS; d]);
    (a[0], b[0]) = (lo, hi);
    // a slab's own corner (1, .., 1) stands for `known` until a box beats it
    let low = Low {
        value: known,
        corner: vec![1.0; d],
        kind: BoxKind::Open,
    };
    search(p, opts, meter, (a, b), low)
}

/// The branch and bound from the cell `[a, b)` with the best box `low`.
fn search(
    p: &Pts,
    opts: &StarOptions,
    meter: &Meter,
    (a, b): (Vec<f64>, Vec<f64>),
    mut low: Low,
) -> Result<Bounds, DiscrepancyError> {
    let ctx = Ctx {
        p,
        nf: p.n as f64,
        gap: opts.gap,
        slack: 4.0 * (p.d as f64 + 1.0) * f64::EPSILON,
    };
    let root = ctx.cell(a, b);
    let mut scratch = Scratch::default();
    ctx.offer(&root, &mut low, &mut scratch);
    let start = low.clone();
    let first = Expansion::roots(vec![root], 1).with_found(low.value, low);
    let out = Driver::new(BATCH, opts.gap, opts.par, meter).run_in_pool(
        &ctx,
        f64::NEG_INFINITY,
        first,
    )?;
    let (low, upper, cells, stop) = (out.found.unwrap_or(start), out.upper, out.work, out.stop);
    let attained = make_box(p, low.corner, low.kind);
    let lower = attained.local;
    // the cells' bound covers the box found (`max`: the box's local value
    // is recomputed); a discrepancy is at most 1 (the root reaches past 1
    // by an ulp)
    let upper = upper.max(lower).min(1.0);
    let b = Bounds::reached(lower, upper, stop, "bounds");
    Ok(b.with_witness(attained).with_work(cells))
}

impl Ctx<'_> {
    /// The cell `[a, b)` as the search builds it: `C(a)` and the boundary
    /// set (the root's points at the origin are its `C(0)`).
    fn cell(&self, a: Vec<f64>, b: Vec<f64>) -> Cell {
        let p = self.p;
        let mut base = 0;
        let mut pts = Vec::new();
        for i in 0..p.n {
            let row = p.row(i);
            if row.iter().zip(&a).all(|(&x, &y)| x <= y) {
                base += 1;
            } else if row.iter().zip(&b).all(|(&x, &y)| x < y) {
                pts.push(i as u32);
            }
        }
        let upper = self.upper(&a, &b, base, pts.len());
        Cell {
            a,
            b,
            base,
            pts,
            upper,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::star::rng::Rng;

    /// A cell programme stops when asked (the time budget inside one big
    /// cell), and otherwise gives the rows of the unstoppable programme.
    #[test]
    fn the_programme_stops_when_asked() {
        let mut r = Rng::new(5, 0);
        let d = 3;
        let coords: Vec<Vec<f64>> = (0..d)
            .map(|_| {
                let mut v: Vec<f64> = (0..700).map(|_| r.uniform()).collect();
                v.sort_unstable_by(f64::total_cmp);
                v
            })
            .collect();
        let (lo, hi) = (vec![0.0; d], vec![1.0; d]);
        let mut rows = Rows::default();
        let total = super::super::exact::programme(&coords, &lo, &hi, &mut rows);
        let (small, big) = (rows.small.clone(), rows.big.clone());
        let asked = std::cell::Cell::new(0);
        let stop = || {
            asked.set(asked.get() + 1);
            asked.get() >= 3
        };
        assert_eq!(
            programme_sides::<true, true>(&coords, &lo, &hi, &mut rows, &stop),
            None
        );
        assert_eq!(asked.get(), 3);
        let again = programme_sides::<true, true>(&coords, &lo, &hi, &mut rows, &|| false);
        assert_eq!(again, Some(total));
        assert_eq!((rows.small, rows.big), (small, big));
    }

    /// Brute force over the corners of a cell: closed `a <= r < b` with
    /// `r_k` in `{a_k}` and the coordinates in `(a_k, b_k)`, open
    /// `a < r <= b` with `r_k` in the coordinates in `(a_k, b_k]` and `b_k`
    /// (the sup of each kind is attained there: counts only change at
    /// coordinates).
    fn brute_cell(p: &Pts, a: &[f64], b: &[f64]) -> f64 {
        let d = p.d;
        let nf = p.n as f64;
        let mut best = f64::NEG_INFINITY;
        for open in [false, true] {
            if open && a.iter().any(|&x| x >= 1.0) {
                continue;
            }
            let grids: Vec<Vec<f64>> = (0..d)
                .map(|k| {
                    let mut g: Vec<f64> = (0..p.n)
                        .map(|i| p.c(i, k))
                        .filter(|&x| x > a[k] && if open { x <= b[k] } else { x < b[k] })
                        .collect();
                    g.push(if open { b[k] } else { a[k] });
                    g.sort_unstable_by(f64::total_cmp);
                    g.dedup();
                    g
                })
                .collect();
            let mut idx = vec![0usize; d];
            'corners: loop {
                let r: Vec<f64> = (0..d).map(|k| grids[k][idx[k]]).collect();
                let cnt = (0..p.n)
                    .filter(|&i| {
                        p.row(i)
                            .iter()
                            .zip(&r)
                            .all(|(&x, &y)| if open { x < y } else { x <= y })
                    })
                    .count() as f64
                    / nf;
                let v = volume(&r);
                best = best.max(if open { v - cnt } else { cnt - v });
                for k in 0..d {
                    idx[k] += 1;
                    if idx[k] < grids[k].len() {
                        continue 'corners;
                    }
                    idx[k] = 0;
                }
                break;
            }
        }
        best
    }

    /// The cell bounds (volume bound and programme bound) are at least the
    /// brute-force maximum over the cell's corners, equal to it when the
    /// programme calls itself exact; random cells on random small sets,
    /// half of them with coordinates on a coarse grid (ties).
    #[test]
    fn cell_bounds_dominate_brute_force() {
        let mut rng = Rng::new(7, 0);
        let mut exact_seen = 0;
        let mut multi_seen = 0;
        for set in 0..40 {
            let d = 2 + set % 3;
            let n = 6 + rng.below(10);
            let coarse = set % 2 == 1;
            let rows: Vec<Vec<f64>> = (0..n)
                .map(|_| {
                    (0..d)
                        .map(|_| {
                            let u = rng.uniform();
                            if coarse {
                                (u * 5.0).floor() / 4.0
                            } else {
                                u
                            }
                        })
                        .collect()
                })
                .collect();
            let p = Pts::from_set(&crate::PointSet::from_rows(&rows).unwrap()).unwrap();
            let ctx = Ctx {
                p: &p,
                nf: n as f64,
                gap: 0.01,
                slack: 4.0 * (d as f64 + 1.0) * f64::EPSILON,
            };
            let grids: Vec<Vec<f64>> = (0..d)
                .map(|k| {
                    let mut g: Vec<f64> = (0..n).map(|i| p.c(i, k)).collect();
                    g.extend([0.0, 1.0, ONE_PLUS]);
                    g.sort_unstable_by(f64::total_cmp);
                    g.dedup();
                    g
                })
                .collect();
            let mut s = Scratch::default();
            let unlimited = ldc_core::Budget::unlimited().start();
            for _ in 0..30 {
                let (mut a, mut b) = (vec![0.0; d], vec![0.0; d]);
                for k in 0..d {
                    let g = &grids[k];
                    let i = rng.below(g.len() - 1);
                    let j = i + 1 + rng.below(g.len() - 1 - i);
                    a[k] = g[i];
                    b[k] = g[j];
                }
                let c = ctx.cell(a, b);
                let bf = brute_cell(&p, &c.a, &c.b);
                assert!(c.upper >= bf, "volume bound {} < {bf}", c.upper);
                let r = ctx.refine(&c, &unlimited, &mut s);
                assert!(
                    r.upper >= bf,
                    "programme bound {} < {bf} ({:?}, {:?})",
                    r.upper,
                    c.a,
                    c.b
                );
                if r.exact {
                    exact_seen += 1;
                    assert!(
                        r.upper - ctx.slack <= bf + 1e-12,
                        "exact {} > {bf}",
                        r.upper
                    );
                } else {
                    multi_seen += 1;
                }
            }
        }
        assert!(
            exact_seen > 50 && multi_seen > 50,
            "{exact_seen} {multi_seen}"
        );
    }
}
