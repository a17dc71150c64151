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

/// Bound on how far a node's winner may trail the best value in its subtree.
///
/// Each level adds at most two evaluation errors (`3 * 2^-54` each, for
/// values in `[-1, 1]`) and the error of a crossing time (3 roundings,
/// times the slope difference: `< 4e-16`), so 64 levels trail by less than
/// `64 * 8e-16 = 5.2e-14`; `1e-12` leaves a factor of 19.
pub(crate) const SLACK: f64 = 1e-12;

/// The tree. Node `v` covering leaves `[l, r)` has its left child at `v + 1`
/// and its right child at `v + 2 (mid - l)` (`2 len - 1` nodes).
pub(crate) struct Kinetic {
    nf: f64,
    /// Slopes of the lines, by leaf.
    m: Vec<f64>,
    /// Intercept of the node's winner, with every addition at or below the node.
    k: Vec<i64>,
    /// The node's winner (a leaf index).
    win: Vec<u32>,
    /// Earliest time at which the winner may change.
    melt: Vec<f64>,
    /// Addition pending for the children (already in `k` of the node).
    lazy: Vec<i64>,
    t: f64,
}

impl Kinetic {
    /// Lines with slopes `m` and intercepts 0 at time `t0`; `n` scales the
    /// intercepts (`k / n`). `m` must not be empty.
    pub(crate) fn new(m: Vec<f64>, n: usize, t0: f64) -> Self {
        let len = m.len();
        let nodes = 2 * len - 1;
        let mut tree = Kinetic {
            nf: n as f64,
            m,
            k: vec![0; nodes],
            win: vec![0; nodes],
            melt: vec![f64::INFINITY; nodes],
            lazy: vec![0; nodes],
            t: t0,
        };
        tree.build(0, 0, len);
        tree
    }

    fn len(&self) -> usize {
        self.m.len()
    }

    fn build(&mut self, v: usize, l: usize, r: usize) {
        if r - l == 1 {
            self.win[v] = l as u32;
            return;
        }
        let mid = (l + r) / 2;
        let (a, b) = (v + 1, v + 2 * (mid - l));
        self.build(a, l, mid);
        self.build(b, mid, r);
        self.pull(v, a, b);
    }

    /// `fl(fl(k / n) - fl(t m))`, the value of a line at the current time.
    #[inline]
    fn value(&self, k: i64, j: u32) -> f64 {
        k as f64 / self.nf - self.t * self.m[j as usize]
    }

    /// The winner and melt of `v` from its children `a`, `b` (no addition pending).
    fn pull(&mut self, v: usize, a: usize, b: usize) {
        let (ka, wa, kb, wb) = (self.k[a], self.win[a], self.k[b], self.win[b]);
        let (va, vb) = (self.value(ka, wa), self.value(kb, wb));
        let (ma, mb) = (self.m[wa as usize], self.m[wb as usize]);
        // the larger value now; on a tie the flatter line (it stays ahead)
        let a_wins = va > vb || (va == vb && ma <= mb);
        let (kw, ww, mw, kl, ml) = if a_wins {
            (ka, wa, ma, kb, mb)
        } else {
            (kb, wb, mb, ka, ma)
        };
        let mut melt = self.melt[a].min(self.melt[b]);
        if ml < mw {
            // the loser falls more slowly: it overtakes at the crossing
            let cross = ((kw - kl) as f64 / self.nf) / (mw - ml);
            melt = melt.min(cross.max(next_up(self.t)));
        }
        self.k[v] = kw;
        self.win[v] = ww;
        self.melt[v] = melt;
    }

    fn push(&mut self, v: usize, a: usize, b: usize) {
        let z = self.lazy[v];
        if z != 0 {
            for c in [a, b] {
                self.k[c] += z;
                self.lazy[c] += z;
            }
            self.lazy[v] = 0;
        }
    }

    /// Add `delta` to the intercepts of lines `lo..hi`.
    pub(crate) fn add(&mut self, lo: usize, hi: usize, delta: i64) {
        if lo < hi {
            self.add_in(0, 0, self.len(), lo, hi, delta);
        }
    }

    fn add_in(&mut self, v: usize, l: usize, r: usize, lo: usize, hi: usize, delta: i64) {
        if hi <= l || r <= lo {
            return;
        }
        if lo <= l && r <= hi {
            self.k[v] += delta;
            self.lazy[v] += delta;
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
        self.advance_in(0, 0, self.len());
    }

    fn advance_in(&mut self, v: usize, l: usize, r: usize) {
        if self.melt[v] > self.t {
            return;
        }
        let mid = (l + r) / 2;
        let (a, b) = (v + 1, v + 2 * (mid - l));
        self.push(v, a, b);
        self.advance_in(a, l, mid);
        self.advance_in(b, mid, r);
        self.pull(v, a, b);
    }

    /// The root's winner and its value now.
    pub(crate) fn top(&self) -> (u32, f64) {
        (self.win[0], self.value(self.k[0], self.win[0]))
    }

    /// Every line whose value now is above `threshold`, with its value:
    /// subtrees whose winner trails `threshold` by more than [`SLACK`] hold
    /// none.
    pub(crate) fn report(&self, threshold: f64, out: &mut Vec<(u32, f64)>) {
        self.report_in(0, 0, self.len(), 0, threshold, out);
    }

    fn report_in(
        &self,
        v: usize,
        l: usize,
        r: usize,
        above: i64,
        threshold: f64,
        out: &mut Vec<(u32, f64)>,
    ) {
        let val = self.value(self.k[v] + above, self.win[v]);
        if r - l == 1 {
            if val > threshold {
                out.push((l as u32, val));
            }
            return;
        }
        if val + SLACK < threshold {
            return;
        }
        let mid = (l + r) / 2;
        let above = above + self.lazy[v];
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
        for len in [1usize, 2, 3, 7, 40] {
            let m: Vec<f64> = (0..len).map(|_| r.uniform() * 2.0 - 1.0).collect();
            let n = 50;
            let mut tree = Kinetic::new(m.clone(), n, 0.0);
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
                let want: Vec<(u32, f64)> = (0..len)
                    .filter(|&j| vals[j] > thr)
                    .map(|j| (j as u32, vals[j]))
                    .collect();
                assert_eq!(got, want);
            }
        }
    }
}
