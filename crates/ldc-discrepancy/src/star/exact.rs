//! Exact star discrepancy: the 1-D closed form, brute force over the critical
//! grid (for tests), and the Dobkin-Eppstein-Mitchell decomposition for any d.
//!
//! The sup in paper eq. 1 is over anchored boxes. With `Gamma_k` the set of
//! point coordinates on axis `k` (and `Gamma_k + {1}` for open boxes),
//! `D* = max( max_{r in Gamma} (#[0,r]/n - vol r), max_{r in Gamma+1} (vol r - #[0,r)/n) )`
//! (docs/MATH.md section 2.1): the first term is the limit of open boxes shrinking
//! onto a closed one.

use super::input::{counts, volume, Pts};
use super::StarResult;
use crate::{BoxKind, BoxWitness, DiscrepancyError};
use ldc_core::Par;
use ldc_core::{Meter, Stop};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The attaining box of a value, for an upper corner and a kind.
pub(crate) fn make_box(p: &Pts, corner: Vec<f64>, kind: BoxKind) -> BoxWitness {
    let (open, closed) = counts(p, &corner);
    let volume = volume(&corner);
    let nf = p.n as f64;
    let (count, local) = match kind {
        BoxKind::Closed => (closed, closed as f64 / nf - volume),
        BoxKind::Open => (open, volume - open as f64 / nf),
    };
    BoxWitness {
        corner,
        kind,
        count,
        volume,
        local,
    }
}

/// d = 1 exactly, from the sorted coordinates.
pub(crate) fn exact_1d(p: &Pts) -> StarResult {
    let mut xs: Vec<f64> = p.x.clone();
    xs.sort_unstable_by(f64::total_cmp);
    let nf = p.n as f64;
    // best: (value, corner, kind)
    let mut best = (f64::NEG_INFINITY, 1.0, BoxKind::Open);
    let mut i = 0;
    while i < xs.len() {
        let v = xs[i];
        let mut j = i;
        while j < xs.len() && xs[j] <= v {
            j += 1;
        }
        // closed [0, v] holds j points; open [0, v) holds i points
        let closed = j as f64 / nf - v;
        if closed > best.0 {
            best = (closed, v, BoxKind::Closed);
        }
        let open = v - i as f64 / nf;
        if open > best.0 {
            best = (open, v, BoxKind::Open);
        }
        i = j;
    }
    let below_one = xs.iter().filter(|&&x| x < 1.0).count();
    let last = 1.0 - below_one as f64 / nf;
    if last > best.0 {
        best = (last, 1.0, BoxKind::Open);
    }
    let b = make_box(p, vec![best.1], best.2);
    StarResult {
        value: b.local,
        attained: b,
    }
}

/// Brute force over the critical grid, `O(n^(d+1))`: every corner with
/// coordinates in `Gamma_k + {1}`, both kinds. For tests and tiny sets.
pub(crate) fn brute_force(p: &Pts) -> StarResult {
    let d = p.d;
    let grids: Vec<Vec<f64>> = (0..d)
        .map(|k| {
            let mut g: Vec<f64> = (0..p.n).map(|i| p.c(i, k)).collect();
            g.push(1.0);
            g.sort_unstable_by(f64::total_cmp);
            g.dedup();
            g
        })
        .collect();
    let nf = p.n as f64;
    let mut idx = vec![0usize; d];
    let mut r = vec![0.0; d];
    let mut best = (f64::NEG_INFINITY, vec![0.0; d], BoxKind::Open);
    loop {
        for k in 0..d {
            r[k] = grids[k][idx[k]];
        }
        let (open, closed) = counts(p, &r);
        let v = volume(&r);
        let c = closed as f64 / nf - v;
        if c > best.0 {
            best = (c, r.clone(), BoxKind::Closed);
        }
        let o = v - open as f64 / nf;
        if o > best.0 {
            best = (o, r.clone(), BoxKind::Open);
        }
        let mut k = 0;
        loop {
            if k == d {
                let b = make_box(p, best.1, best.2);
                return StarResult {
                    value: b.local,
                    attained: b,
                };
            }
            idx[k] += 1;
            if idx[k] < grids[k].len() {
                break;
            }
            idx[k] = 0;
            k += 1;
        }
    }
}

/// One cell (or sub-slab) of the decomposition at some level.
#[derive(Clone, Copy, Debug)]
struct Slab {
    low: f64,
    high: f64,
    /// `rem[..nrem]` are at most `low` on this axis (and on all earlier ones).
    nrem: usize,
    /// `forced[..nforced]` survive into the cell.
    nforced: usize,
    /// `rem[nrem..rem_hi]` lie strictly inside `(low, high)`: they become forced.
    rem_hi: usize,
}

/// One level's buffers: its forced points, and the points below its
/// current slab sorted on the next axis (the next level's `rem`), with
/// room to merge new ones in.
#[derive(Clone, Default)]
struct Lv {
    forced: Vec<u32>,
    below: Vec<u32>,
    fresh: Vec<u32>,
    tmp: Vec<u32>,
}

/// Thread-local best: value and box, found in sequential order.
struct Local {
    value: f64,
    corner: Vec<f64>,
    kind: BoxKind,
}

/// Scratch space for one cell evaluation.
#[derive(Default)]
struct CellScratch {
    coords: Vec<Vec<f64>>,
    rows: Rows,
}

/// The rows of [`programme_sides`]: after it, `small[j]` is the smallest volume of
/// a corner in the cell holding `j` more points in the closed box, `big[j]`
/// the biggest volume holding `j` more points in the open box.
#[derive(Default)]
pub(crate) struct Rows {
    pub(crate) small: Vec<f64>,
    pub(crate) big: Vec<f64>,
    small2: Vec<f64>,
    big2: Vec<f64>,
    /// A row with a margin of neutral entries ([`fold_products`]).
    pad: Vec<f64>,
}

/// Coordinates per pass of [`fold_products`].
const FOLD: usize = 4;

/// One axis of the programme: `out[j + t] = min (MIN) or max of itself and
/// `row[t] * cs[j]` over all `j`, `t`. The coordinates go [`FOLD`] at a
/// time, so that each output entry is loaded and stored once per pass, not
/// once per coordinate: entry `u` of a pass takes `row[u - b] * cs[j + b]`,
/// from `pad`, the row with `FOLD - 1` neutral entries (`+inf` for a
/// minimum, `-inf` for a maximum; the coordinates are positive) on each
/// side. Selects, not `f64::min` (whose NaN rule costs a blend): the rows
/// hold no NaN. `stop` is asked every [`STOP_EVERY`] coordinates.
#[inline(always)]
fn fold_products<const MIN: bool>(
    row: &[f64],
    cs: &[f64],
    out: &mut [f64],
    pad: &mut Vec<f64>,
    stop: &dyn Fn() -> bool,
) -> Option<()> {
    let better = |p: f64, o: f64| if MIN { p < o } else { p > o };
    let pick = |p: f64, o: f64| if better(p, o) { p } else { o };
    let neutral = if MIN {
        f64::INFINITY
    } else {
        f64::NEG_INFINITY
    };
    let m = row.len();
    pad.clear();
    pad.resize(FOLD - 1, neutral);
    pad.extend_from_slice(row);
    pad.resize(m + 2 * (FOLD - 1), neutral);
    let mut asked = 0;
    let mut j = 0;
    while j + FOLD <= cs.len() {
        asked += FOLD;
        if asked >= STOP_EVERY {
            asked = 0;
            if stop() {
                return None;
            }
        }
        let [c0, c1, c2, c3] = [cs[j], cs[j + 1], cs[j + 2], cs[j + 3]];
        let lanes = pad[3..].iter().zip(&pad[2..]).zip(&pad[1..]).zip(&pad[..]);
        for (o, (((&a, &b), &c), &d)) in out[j..j + m + FOLD - 1].iter_mut().zip(lanes) {
            let p = pick(pick(a * c0, b * c1), pick(c * c2, d * c3));
            *o = pick(p, *o);
        }
        j += FOLD;
    }
    for (j, &c) in cs.iter().enumerate().skip(j) {
        for (o, &v) in out[j..j + m].iter_mut().zip(row) {
            *o = pick(v * c, *o);
        }
    }
    Some(())
}

/// [`programme_sides`] for both sides, never stopped.
#[cfg(test)]
pub(crate) fn programme(
    coords: &[Vec<f64>],
    lower: &[f64],
    upper: &[f64],
    rows: &mut Rows,
) -> usize {
    // never stopped: always `Some`
    programme_sides::<true, true>(coords, lower, upper, rows, &|| false).unwrap_or(0)
}

/// Points of one axis between two calls of a programme's `stop` (each
/// point costs a row of up to `total` products).
const STOP_EVERY: usize = 256;

/// DEM's cell programme in rolling rows (no choices kept, so it
/// vectorises): over the cell `[lower, upper]` whose inner points lie above
/// `lower` on one axis only, `coords[k]` holding their sorted coordinates on
/// axis `k`. Fills `rows` for counts `0..=total` and returns `total`: the
/// closed side (`rows.small`) when `SMALL`, the open side (`rows.big`)
/// when `BIG`; a side not asked for is left unset.
/// `stop` is asked every [`STOP_EVERY`] points (a cell of `K` points costs
/// about `K^2 / d` products: seconds for `K = 10^5`); `None` when it said
/// stop, the rows then unusable.
pub(crate) fn programme_sides<const SMALL: bool, const BIG: bool>(
    coords: &[Vec<f64>],
    lower: &[f64],
    upper: &[f64],
    rows: &mut Rows,
    stop: &dyn Fn() -> bool,
) -> Option<usize> {
    // its min and max rows vectorise: 4 lanes where the CPU has AVX2
    ldc_core::simd::dispatch(Programme::<SMALL, BIG> {
        coords,
        lower,
        upper,
        rows,
        stop,
    })
}

/// The arguments of [`programme_sides`], run as a [`ldc_core::simd::Kernel`].
struct Programme<'a, const SMALL: bool, const BIG: bool> {
    coords: &'a [Vec<f64>],
    lower: &'a [f64],
    upper: &'a [f64],
    rows: &'a mut Rows,
    stop: &'a dyn Fn() -> bool,
}

impl<const SMALL: bool, const BIG: bool> ldc_core::simd::Kernel for Programme<'_, SMALL, BIG> {
    type Output = Option<usize>;
    #[inline(always)]
    fn run(self) -> Option<usize> {
        programme_body::<SMALL, BIG>(self.coords, self.lower, self.upper, self.rows, self.stop)
    }
}

/// The body of [`programme_sides`] (inlined into each instruction set's copy).
#[inline(always)]
fn programme_body<const SMALL: bool, const BIG: bool>(
    coords: &[Vec<f64>],
    lower: &[f64],
    upper: &[f64],
    rows: &mut Rows,
    stop: &dyn Fn() -> bool,
) -> Option<usize> {
    let d = coords.len();
    let total: usize = coords.iter().map(Vec::len).sum();
    let Rows {
        small,
        big,
        small2,
        big2,
        pad,
    } = rows;
    if SMALL {
        for v in [&mut *small, &mut *small2] {
            v.clear();
            v.resize(total + 1, f64::INFINITY);
        }
    }
    if BIG {
        for v in [&mut *big, &mut *big2] {
            v.clear();
            v.resize(total + 1, f64::NEG_INFINITY);
        }
    }
    let c0 = &coords[0];
    if SMALL {
        small[0] = lower[0];
        for (j, &c) in c0.iter().enumerate() {
            small[j + 1] = c;
        }
    }
    if BIG {
        for (j, &c) in c0.iter().enumerate() {
            big[j] = c;
        }
        big[c0.len()] = upper[0];
    }
    let mut maxp = c0.len();
    for i in 1..d {
        let ci = &coords[i];
        if SMALL {
            small2[maxp + 1..=maxp + ci.len()].fill(f64::INFINITY);
            for j in 0..=maxp {
                small2[j] = small[j] * lower[i];
            }
            // entry `j + 1 + t` may take coordinate `j` over entry `t`
            fold_products::<true>(&small[..=maxp], ci, &mut small2[1..], pad, stop)?;
            std::mem::swap(small, small2);
        }
        if BIG {
            big2[..=maxp + ci.len()].fill(f64::NEG_INFINITY);
            // entry `j + t` may take coordinate `j` over entry `t`
            fold_products::<false>(&big[..=maxp], ci, &mut big2[..], pad, stop)?;
            let add = ci.len();
            for k in 0..=maxp {
                let b = big[k] * upper[i];
                if b > big2[k + add] {
                    big2[k + add] = b;
                }
            }
            std::mem::swap(big, big2);
        }
        maxp += ci.len();
    }
    Some(maxp)
}

/// Slack of the cells' pruning: a cell is skipped when its bound is below
/// the best value so far by more than this (a few units in the last place
/// of values at most 1: the bounds' products round differently from the
/// programme's, and no cell is lost to that).
const SLACK: f64 = 1e-15;

struct Dem<'a> {
    p: &'a Pts,
    /// The coordinates by axis (`cols[k][i]`): the sorts on one axis read
    /// one contiguous column, in cache, not every `d`-th number.
    cols: Vec<Vec<f64>>,
    nf: f64,
    threshold: f64,
    /// Best value found by any thread, as `f64` bits (values compared here
    /// are non-negative, whose bit patterns order like the values).
    best: &'a AtomicU64,
    meter: &'a Meter,
    expired: &'a AtomicBool,
}

impl Dem<'_> {
    fn coord(&self, i: u32, k: usize) -> f64 {
        self.cols[k][i as usize]
    }

    fn global(&self) -> f64 {
        f64::from_bits(self.best.load(Ordering::Relaxed))
    }

    /// The cells of one level along axis `cdim`; `rem` and `forced` sorted on it.
    ///
    /// A new boundary is placed at every forced coordinate and after about
    /// `sqrt(n)` remaining points, so that each forced point lies strictly
    /// inside a cell on at most one axis (DEM's decomposition).
    fn slabs(&self, rem: &[u32], forced: &[u32], cdim: usize) -> Vec<Slab> {
        let c = |i: u32| self.coord(i, cdim);
        let mut out = Vec::new();
        let (mut i, mut fi, mut newcount, mut low, mut previdx) = (0usize, 0usize, 0usize, 0.0, 0);
        while i < rem.len() || fi < forced.len() {
            let coord = if i < rem.len() { c(rem[i]) } else { 1.0 };
            let fcoord = if fi < forced.len() {
                c(forced[fi])
            } else {
                1.0
            };
            let high;
            if fcoord > coord && (newcount as f64) <= self.threshold {
                newcount += 1;
                i += 1;
                if i < rem.len() || fi < forced.len() {
                    continue;
                }
                high = 1.0;
            } else if fcoord <= coord {
                high = fcoord;
            } else {
                high = coord;
            }
            let nforced = forced.partition_point(|&f| c(f) < high);
            let mut j = previdx;
            while j < rem.len() && c(rem[j]) <= low {
                j += 1;
            }
            let nrem = j;
            while j < rem.len() && c(rem[j]) < high {
                j += 1;
            }
            out.push(Slab {
                low,
                high,
                nrem,
                nforced,
                rem_hi: j,
            });
            while fi < forced.len() && c(forced[fi]) <= high {
                fi += 1;
            }
            while i < rem.len() && c(rem[i]) <= high {
                i += 1;
            }
            low = high;
            previdx = i;
            newcount = 0;
        }
        // the border case: boxes reaching 1 on this axis
        out.push(Slab {
            low,
            high: 1.0,
            nrem: rem.len(),
            nforced: forced.len(),
            rem_hi: rem.len(),
        });
        out
    }

    fn sort_on(&self, v: &mut [u32], k: usize) {
        // the bits of a non-negative double order like its value (and
        // integer keys sort faster than `total_cmp`)
        v.sort_unstable_by_key(|&a| self.coord(a, k).to_bits());
    }

    /// Adds `new` (any order) to `lv.below`, kept sorted on axis `k`.
    fn extend_sorted(&self, lv: &mut Lv, new: &[u32], k: usize) {
        if new.is_empty() {
            return;
        }
        lv.fresh.clear();
        lv.fresh.extend_from_slice(new);
        self.sort_on(&mut lv.fresh, k);
        let key = |i: u32| self.coord(i, k).to_bits();
        lv.tmp.clear();
        let (mut a, mut b) = (0, 0);
        let (below, fresh) = (&lv.below, &lv.fresh);
        while a < below.len() && b < fresh.len() {
            if key(below[a]) <= key(fresh[b]) {
                lv.tmp.push(below[a]);
                a += 1;
            } else {
                lv.tmp.push(fresh[b]);
                b += 1;
            }
        }
        lv.tmp.extend_from_slice(&below[a..]);
        lv.tmp.extend_from_slice(&fresh[b..]);
        std::mem::swap(&mut lv.below, &mut lv.tmp);
    }

    /// Recursive level on axis `cdim`: `rem` (sorted on `cdim`) lie below
    /// the cells on the axes before, `lv[0].forced` are this level's forced
    /// points. Each slab's `rem` is a prefix of this level's, which grows
    /// slab by slab: it is kept sorted on the next axis by merging in the
    /// new points (`lv[0].below`), not sorted again for every slab.
    #[allow(clippy::too_many_arguments)]
    fn level(
        &self,
        rem: &[u32],
        lv: &mut [Lv],
        cdim: usize,
        lower: &mut [f64],
        upper: &mut [f64],
        local: &mut Local,
        scratch: &mut CellScratch,
    ) {
        let d = self.p.d;
        // Once expired, unwind at once (every level, every thread); the
        // clock itself is read once per innermost level.
        if self.expired.load(Ordering::Relaxed) {
            return;
        }
        if cdim + 1 == d && self.meter.interrupted().is_some() {
            self.expired.store(true, Ordering::Relaxed);
            return;
        }
        let Some((this, rest)) = lv.split_first_mut() else {
            return;
        };
        self.sort_on(&mut this.forced, cdim);
        let slabs = self.slabs(rem, &this.forced, cdim);
        this.below.clear();
        let mut have = 0;
        for s in slabs {
            lower[cdim] = s.low;
            upper[cdim] = s.high;
            if cdim + 1 == d {
                // the last axis: the slabs are the cells, and the points of
                // `rem` inside the slab are inside the cell on this axis only
                let (forced, inner) = (&this.forced[..s.nforced], &rem[s.nrem..s.rem_hi]);
                self.cell(s.nrem, forced, inner, lower, upper, local, scratch);
                continue;
            }
            let next = &mut rest[0].forced;
            next.clear();
            next.extend_from_slice(&this.forced[..s.nforced]);
            next.extend_from_slice(&rem[s.nrem..s.rem_hi]);
            self.extend_sorted(this, &rem[have..s.nrem], cdim + 1);
            have = s.nrem;
            self.level(&this.below, rest, cdim + 1, lower, upper, local, scratch);
        }
    }

    /// Evaluate one cell: `nrem` points lie in every box with corner in the
    /// cell, the `forced` points are inside the cell on at most one axis,
    /// and the `inner` points (sorted on the last axis) are known to lie
    /// below the cell on every axis but the last and inside it on the last,
    /// so they need no classification.
    #[allow(clippy::too_many_arguments)]
    fn cell(
        &self,
        nrem: usize,
        forced: &[u32],
        inner: &[u32],
        lower: &[f64],
        upper: &[f64],
        local: &mut Local,
        s: &mut CellScratch,
    ) {
        let d = self.p.d;
        let nf = self.nf;
        let vol_lo = volume(lower);
        let vol_hi = volume(upper);
        let most = nrem + forced.len() + inner.len();
        let bound = (vol_hi - nrem as f64 / nf).max(most as f64 / nf - vol_lo);
        let floor = self.global().max(local.value) - SLACK;
        if bound < floor {
            return;
        }
        s.coords.resize_with(d, Vec::new);
        for c in s.coords.iter_mut() {
            c.clear();
        }
        let mut rem = nrem;
        for &f in forced {
            let row = self.p.row(f as usize);
            let mut inside_on = None;
            let mut out = false;
            for k in 0..d {
                let x = row[k];
                if x <= lower[k] {
                    continue;
                }
                if x >= upper[k] {
                    out = true;
                    break;
                }
                inside_on = Some(k);
            }
            if out {
                continue;
            }
            match inside_on {
                Some(k) => s.coords[k].push(row[k]),
                None => rem += 1,
            }
        }
        s.coords[d - 1].extend(inner.iter().map(|&i| self.coord(i, d - 1)));
        // Each side's bound, now that the cell's points are known: a closed
        // box holds at most all of them and has at least the volume of
        // `lower`, an open one holds at least `rem` and at most `upper`'s
        // volume. Only a side that may beat the best so far is computed.
        let total: usize = s.coords.iter().map(Vec::len).sum();
        let closed = (rem + total) as f64 / nf - vol_lo >= floor;
        let open = vol_hi - rem as f64 / nf >= floor;
        if !closed && !open {
            return;
        }
        for c in s.coords.iter_mut() {
            // all above `lower >= 0`: the bits order like the values
            c.sort_unstable_by_key(|x| x.to_bits());
        }
        let (co, lo, up, rows, never) = (&s.coords, lower, upper, &mut s.rows, &|| false);
        let maxp = match (closed, open) {
            (true, true) => programme_sides::<true, true>(co, lo, up, rows, never),
            (true, false) => programme_sides::<true, false>(co, lo, up, rows, never),
            _ => programme_sides::<false, true>(co, lo, up, rows, never),
        }
        .unwrap_or(0);
        let mut best = f64::NEG_INFINITY;
        // selects, not `f64::max` (no NaN here)
        if closed {
            for (j, &v) in s.rows.small[..=maxp].iter().enumerate() {
                let a = (rem + j) as f64 / nf - v;
                best = if a > best { a } else { best };
            }
        }
        if open {
            for (j, &v) in s.rows.big[..=maxp].iter().enumerate() {
                let b = v - (rem + j) as f64 / nf;
                best = if b > best { b } else { best };
            }
        }
        if best > local.value {
            let (corner, kind) = self.cell_box(rem, lower, upper, &s.coords, best);
            local.value = best;
            local.corner = corner;
            local.kind = kind;
            self.best
                .fetch_max(best.max(0.0).to_bits(), Ordering::Relaxed);
        }
    }

    /// Recover the corner attaining `target` in a cell (run rarely: only when
    /// a thread's best improves), by the programme with its choices kept.
    fn cell_box(
        &self,
        rem: usize,
        lower: &[f64],
        upper: &[f64],
        coords: &[Vec<f64>],
        target: f64,
    ) -> (Vec<f64>, BoxKind) {
        let t = Choices::new(coords, lower, upper);
        let nf = self.nf;
        let mut pick = None;
        for j in 0..=t.total() {
            let cnt = (rem + j) as f64 / nf;
            if cnt - t.small(j) >= target {
                pick = Some((j, BoxKind::Closed));
                break;
            }
            if t.big(j) - cnt >= target {
                pick = Some((j, BoxKind::Open));
                break;
            }
        }
        let (j, kind) = pick.unwrap_or((0, BoxKind::Closed));
        (t.corner(kind, j), kind)
    }
}

/// [`programme_sides`] with its choices kept, to recover the corner of an entry:
/// per axis and count, (value, coordinate chosen on the axis, count before it).
pub(crate) struct Choices {
    small: Vec<Vec<(f64, f64, usize)>>,
    big: Vec<Vec<(f64, f64, usize)>>,
    total: usize,
}

impl Choices {
    /// The tables over the cell `[lower, upper]` (as for [`programme_sides`]).
    #[allow(clippy::needless_range_loop)] // tables indexed by axis and by count
    pub(crate) fn new(coords: &[Vec<f64>], lower: &[f64], upper: &[f64]) -> Self {
        let d = coords.len();
        let total: usize = coords.iter().map(Vec::len).sum();
        let mut small = vec![vec![(f64::INFINITY, 0.0, 0usize); total + 1]; d];
        let mut big = vec![vec![(f64::NEG_INFINITY, 0.0, 0usize); total + 1]; d];
        small[0][0] = (lower[0], lower[0], 0);
        for (j, &c) in coords[0].iter().enumerate() {
            small[0][j + 1] = (c, c, 0);
            big[0][j] = (c, c, 0);
        }
        big[0][coords[0].len()] = (upper[0], upper[0], 0);
        let mut maxp = coords[0].len();
        for i in 1..d {
            for k in 0..=maxp {
                small[i][k] = (small[i - 1][k].0 * lower[i], lower[i], k);
            }
            for (j, &c) in coords[i].iter().enumerate() {
                for k in 0..=maxp {
                    let b = big[i - 1][k].0 * c;
                    if b > big[i][j + k].0 {
                        big[i][j + k] = (b, c, k);
                    }
                    let v = small[i - 1][k].0 * c;
                    if v < small[i][j + k + 1].0 {
                        small[i][j + k + 1] = (v, c, k);
                    }
                }
            }
            let add = coords[i].len();
            for k in 0..=maxp {
                let b = big[i - 1][k].0 * upper[i];
                if b > big[i][k + add].0 {
                    big[i][k + add] = (b, upper[i], k);
                }
            }
            maxp += add;
        }
        Choices { small, big, total }
    }

    /// Number of coordinates: entries run over `0..=total`.
    pub(crate) fn total(&self) -> usize {
        self.total
    }

    /// Smallest volume of a closed corner taking `j` points.
    pub(crate) fn small(&self, j: usize) -> f64 {
        self.small.last().map_or(f64::INFINITY, |t| t[j].0)
    }

    /// Biggest volume of an open corner taking `j` points.
    pub(crate) fn big(&self, j: usize) -> f64 {
        self.big.last().map_or(f64::NEG_INFINITY, |t| t[j].0)
    }

    /// The corner of entry `j` of the `kind` table.
    pub(crate) fn corner(&self, kind: BoxKind, mut j: usize) -> Vec<f64> {
        let table = match kind {
            BoxKind::Closed => &self.small,
            BoxKind::Open => &self.big,
        };
        let mut corner = vec![0.0; table.len()];
        for i in (0..table.len()).rev() {
            let (_, c, prev) = table[i][j];
            corner[i] = c;
            j = prev;
        }
        corner
    }
}

/// Exact star discrepancy by the DEM decomposition, `d >= 2`, parallel over
/// the first-axis slabs. The value is the max over cells, each evaluated
/// exactly, so it does not depend on the thread count; the attaining box is
/// the first in slab order. When `meter` stops it, the best value found
/// (a lower bound) comes back with the reason.
pub(crate) fn exact_dem(
    p: &Pts,
    par: Par,
    meter: &Meter,
    warm: f64,
) -> Result<(StarResult, Option<Stop>), DiscrepancyError> {
    let d = p.d;
    let best = AtomicU64::new(warm.max(0.0).to_bits());
    let expired = AtomicBool::new(false);
    let dem = Dem {
        p,
        // `+ 0.0`: a `-0` becomes `+0`, so that the bits order like the values
        cols: (0..d)
            .map(|k| (0..p.n).map(|i| p.c(i, k) + 0.0).collect())
            .collect(),
        nf: p.n as f64,
        threshold: (p.n as f64).sqrt(),
        best: &best,
        meter,
        expired: &expired,
    };
    let mut order: Vec<u32> = (0..p.n as u32).collect();
    dem.sort_on(&mut order, 0);
    let slabs = dem.slabs(&order, &[], 0);
    let run = |s: &Slab| -> Local {
        let mut rem: Vec<u32> = order[..s.nrem].to_vec();
        dem.sort_on(&mut rem, 1);
        let mut lvs = vec![Lv::default(); d + 1];
        lvs[1].forced.extend_from_slice(&order[s.nrem..s.rem_hi]);
        let mut lower = vec![0.0; d];
        let mut upper = vec![1.0; d];
        lower[0] = s.low;
        upper[0] = s.high;
        let mut local = Local {
            value: f64::NEG_INFINITY,
            corner: Vec::new(),
            kind: BoxKind::Closed,
        };
        let mut scratch = CellScratch::default();
        dem.level(
            &rem,
            &mut lvs[1..],
            1,
            &mut lower,
            &mut upper,
            &mut local,
            &mut scratch,
        );
        local
    };
    let locals: Vec<Local> = par.install(|| par.map(slabs.iter().collect(), run))?;
    let stop = if expired.load(Ordering::Relaxed) {
        Some(meter.interrupted().unwrap_or(Stop::Time))
    } else {
        None
    };
    let mut win: Option<&Local> = None;
    for l in &locals {
        if l.value.is_finite() && win.is_none_or(|w| l.value > w.value) {
            win = Some(l);
        }
    }
    let b = match (win, stop) {
        (Some(w), _) => make_box(p, w.corner.clone(), w.kind),
        // stopped before any cell: the open box [0, 1)^d is a lower bound
        (None, Some(_)) => make_box(p, vec![1.0; d], BoxKind::Open),
        (None, None) => return Err(DiscrepancyError::Internal("no cell evaluated")),
    };
    Ok((
        StarResult {
            value: b.local,
            attained: b,
        },
        stop,
    ))
}
