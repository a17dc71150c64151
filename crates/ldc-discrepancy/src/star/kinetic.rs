//! A kinetic segment tree over lines `v_j(t) = k_j / n - t m_j`: range
//! addition of integers to the intercepts `k_j`, time `t` that only grows,
//! and the maximum over `j` (docs/qmc.md, "Exact star discrepancy in 2D").
//!
//! Every node keeps the line winning in its subtree at the current time and
//! its *melt* time, the earliest time at which a winner below it may change
//! (the crossing of its two children's winners, or a child's melt). Adding a
//! constant to every line of a subtree keeps its winner and melt, so a range
//! addition recomputes only the `O(log n)` nodes it cuts; advancing the time
//! recomputes the nodes whose melt has passed. Values are computed exactly
//! as the rest of the star code computes a local discrepancy,
//! `fl(fl(k / n) - fl(t m))`; winners are chosen in floating point, so a
//! node's winner may trail the node's best line by rounding errors, at most
//! [`SLACK`] (see [`Kinetic::report`], which finds every line above a
//! threshold regardless).

use ldc_core::search::same;

/// Bound on how far a node's winner may trail the best value in its subtree.
///
/// Each level adds at most two evaluation errors (`3 * 2^-54` each, for
/// values in `[-1, 1]`) and the error of a crossing time (3 roundings,
/// times the slope difference: `< 4e-16`), so 64 levels trail by less than
/// `64 * 8e-16 = 5.2e-14`; `1e-12` leaves a factor of 19.
pub(crate) const SLACK: f64 = 1e-12;

/// One node: the winner's intercept and slope, its melt, the addition
/// pending for the children (already in `k`). 32 bytes, aligned so that a
/// node never straddles two cache lines.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
struct Node {
    /// Intercept of the node's winner, with every addition at or below the node.
    k: i64,
    /// Addition pending for the children.
    lazy: i64,
    /// Earliest time at which the winner may change.
    melt: f64,
    /// Slope of the node's winner.
    m: f64,
}

/// Lines per leaf of the tree: a leaf scans its lines (contiguous in
/// memory) instead of holding four more levels of nodes.
const BUCKET: usize = 16;

/// The tree. Node `v` covering buckets `[l, r)` has its left child at
/// `v + 1` and its right child at `v + 2 (mid - l)` (`2 buckets - 1`
/// nodes); a leaf's pending addition is for its bucket's lines. Slopes must
/// be distinct: a line is named by its slope.
pub(crate) struct Kinetic {
    nf: f64,
    /// Buckets.
    nb: usize,
    /// Intercepts of the lines, without the pending additions of their leaves.
    k: Vec<i64>,
    /// Slopes of the lines.
    m: Vec<f64>,
    nodes: Vec<Node>,
    t: f64,
}

impl Kinetic {
    /// Lines with distinct slopes `m` and intercepts 0 at time `t0`; `n`
    /// scales the intercepts (`k / n`). `m` must not be empty.
    pub(crate) fn new(m: &[f64], n: usize, t0: f64) -> Self {
        let nb = m.len().div_ceil(BUCKET);
        let leaf = Node {
            k: 0,
            lazy: 0,
            melt: f64::INFINITY,
            m: 0.0,
        };
        let mut tree = Kinetic {
            nf: n as f64,
            nb,
            k: vec![0; m.len()],
            m: m.to_vec(),
            nodes: vec![leaf; 2 * nb - 1],
            t: t0,
        };
        tree.build(0, 0, nb);
        tree
    }

    fn build(&mut self, v: usize, l: usize, r: usize) {
        if r - l == 1 {
            self.scan(v, l);
            return;
        }
        let mid = (l + r) / 2;
        let (a, b) = (v + 1, v + 2 * (mid - l));
        self.build(a, l, mid);
        self.build(b, mid, r);
        self.pull(v, a, b);
    }

    fn lines(&self, bucket: usize) -> std::ops::Range<usize> {
        bucket * BUCKET..((bucket + 1) * BUCKET).min(self.m.len())
    }

    /// `fl(fl(k / n) - fl(t m))`, the value of a line at the current time.
    #[inline]
    fn value(&self, k: i64, m: f64) -> f64 {
        k as f64 / self.nf - self.t * m
    }

    /// The crossing after which a flatter loser `(kl, ml)` overtakes the
    /// winner `(kw, mw)` (at least the next double after now).
    #[inline]
    fn cross(&self, kw: i64, mw: f64, kl: i64, ml: f64) -> f64 {
        let c = ((kw - kl) as f64 / self.nf) / (mw - ml);
        c.max(next_up(self.t))
    }

    /// The winner and melt of leaf `v` from its bucket's lines (its
    /// pending addition applied to them first).
    fn scan(&mut self, v: usize, bucket: usize) {
        let z = std::mem::take(&mut self.nodes[v].lazy);
        let range = self.lines(bucket);
        if z != 0 {
            self.k[range.clone()].iter_mut().for_each(|k| *k += z);
        }
        let (ks, ms) = (&self.k[range.clone()], &self.m[range]);
        let mut w = 0;
        let mut wv = self.value(ks[0], ms[0]);
        for j in 1..ks.len() {
            let v = self.value(ks[j], ms[j]);
            if v > wv || (same(v, wv) && ms[j] < ms[w]) {
                (w, wv) = (j, v);
            }
        }
        let mut melt = f64::INFINITY;
        for j in 0..ks.len() {
            if ms[j] < ms[w] {
                melt = melt.min(self.cross(ks[w], ms[w], ks[j], ms[j]));
            }
        }
        self.nodes[v] = Node {
            k: ks[w],
            lazy: 0,
            melt,
            m: ms[w],
        };
    }

    /// The winner and melt of `v` from its children `a`, `b` (no addition pending).
    #[inline]
    fn pull(&mut self, v: usize, a: usize, b: usize) {
        let (na, nb) = (self.nodes[a], self.nodes[b]);
        let (va, vb) = (self.value(na.k, na.m), self.value(nb.k, nb.m));
        // the larger value now; on a tie the flatter line (it stays ahead)
        let a_wins = va > vb || (same(va, vb) && na.m <= nb.m);
        let (w, l) = if a_wins { (na, nb) } else { (nb, na) };
        let mut melt = na.melt.min(nb.melt);
        if l.m < w.m {
            // the loser falls more slowly: it overtakes at the crossing
            melt = melt.min(self.cross(w.k, w.m, l.k, l.m));
        }
        let node = &mut self.nodes[v];
        node.k = w.k;
        node.m = w.m;
        node.melt = melt;
    }

    #[inline]
    fn push(&mut self, v: usize, a: usize, b: usize) {
        let z = self.nodes[v].lazy;
        if z != 0 {
            for c in [a, b] {
                self.nodes[c].k += z;
                self.nodes[c].lazy += z;
            }
            self.nodes[v].lazy = 0;
        }
    }

    /// Add `delta` to the intercepts of lines `lo..hi`.
    pub(crate) fn add(&mut self, lo: usize, hi: usize, delta: i64) {
        if lo < hi {
            self.add_in(0, 0, self.nb, lo, hi, delta);
        }
    }

    fn add_in(&mut self, v: usize, l: usize, r: usize, lo: usize, hi: usize, delta: i64) {
        let (first, last) = (l * BUCKET, (r * BUCKET).min(self.m.len()));
        if hi <= first || last <= lo {
            return;
        }
        if lo <= first && last <= hi {
            self.nodes[v].k += delta;
            self.nodes[v].lazy += delta;
            return;
        }
        if r - l == 1 {
            let z = std::mem::take(&mut self.nodes[v].lazy);
            for j in first..last {
                self.k[j] += z + if (lo..hi).contains(&j) { delta } else { 0 };
            }
            self.scan(v, l);
            return;
        }
        let mid = (l + r) / 2;
        let (a, b) = (v + 1, v + 2 * (mid - l));
        self.push(v, a, b);
        self.add_in(a, l, mid, lo, hi, delta);
        self.add_in(b, mid, r, lo, hi, delta);
        self.pull(v, a, b);
    }

    /// Move the time forward to `t` (not before the current time).
    pub(crate) fn advance(&mut self, t: f64) {
        debug_assert!(t >= self.t);
        self.t = t;
        self.advance_in(0, 0, self.nb);
    }

    fn advance_in(&mut self, v: usize, l: usize, r: usize) {
        if self.nodes[v].melt > self.t {
            return;
        }
        if r - l == 1 {
            self.scan(v, l);
            return;
        }
        let mid = (l + r) / 2;
        let (a, b) = (v + 1, v + 2 * (mid - l));
        self.push(v, a, b);
        self.advance_in(a, l, mid);
        self.advance_in(b, mid, r);
        self.pull(v, a, b);
    }

    /// The root's winner (its slope) and its value now.
    pub(crate) fn top(&self) -> (f64, f64) {
        let n = self.nodes[0];
        (n.m, self.value(n.k, n.m))
    }

    /// Every line whose value now is above `threshold`: its slope and
    /// value. Subtrees whose winner trails `threshold` by more than
    /// [`SLACK`] hold none.
    pub(crate) fn report(&self, threshold: f64, out: &mut Vec<(f64, f64)>) {
        self.report_in(0, 0, self.nb, 0, threshold, out);
    }

    fn report_in(
        &self,
        v: usize,
        l: usize,
        r: usize,
        above: i64,
        threshold: f64,
        out: &mut Vec<(f64, f64)>,
    ) {
        let n = self.nodes[v];
        if self.value(n.k + above, n.m) + SLACK < threshold {
            return;
        }
        let above = above + n.lazy;
        if r - l == 1 {
            for j in self.lines(l) {
                let val = self.value(self.k[j] + above, self.m[j]);
                if val > threshold {
                    out.push((self.m[j], val));
                }
            }
            return;
        }
        let mid = (l + r) / 2;
        self.report_in(v + 1, l, mid, above, threshold, out);
        self.report_in(v + 2 * (mid - l), mid, r, above, threshold, out);
    }
}

/// The next double above `t` (for `t` finite and non-negative, the times here).
fn next_up(t: f64) -> f64 {
    if t == 0.0 {
        f64::from_bits(1)
    } else {
        f64::from_bits(t.to_bits() + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::star::rng::Rng;

    /// Against direct evaluation of every line after random additions and
    /// time steps: the reported set is exactly the lines above a threshold,
    /// and the top is the maximum.
    #[test]
    #[allow(clippy::float_cmp)] // the values are computed by one expression
    fn matches_direct_evaluation() {
        let mut r = Rng::new(5, 1);
        for len in [1usize, 2, 3, 7, 40, 300] {
            let m: Vec<f64> = (0..len).map(|_| r.uniform() * 2.0 - 1.0).collect();
            let n = 50;
            let mut tree = Kinetic::new(&m, n, 0.0);
            let mut k = vec![0i64; len];
            let mut t = 0.0;
            for _ in 0..60 {
                let lo = r.below(len);
                let hi = lo + 1 + r.below(len - lo);
                let delta = r.below(5) as i64 - 2;
                tree.add(lo, hi, delta);
                k[lo..hi].iter_mut().for_each(|x| *x += delta);
                t += r.uniform() * 0.1;
                tree.advance(t);
                let vals: Vec<f64> = (0..len)
                    .map(|j| k[j] as f64 / n as f64 - t * m[j])
                    .collect();
                let best = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                assert_eq!(tree.top().1, best);
                let thr = best - 0.05;
                let mut got = Vec::new();
                tree.report(thr, &mut got);
                let want: Vec<(f64, f64)> = (0..len)
                    .filter(|&j| vals[j] > thr)
                    .map(|j| (m[j], vals[j]))
                    .collect();
                assert_eq!(got, want);
            }
        }
    }
}
