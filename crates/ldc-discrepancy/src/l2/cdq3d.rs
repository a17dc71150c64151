//! L2-star in 3D by divide and conquer over `x` with Fenwick trees over
//! `z` ranks, `O(n log^2 n)`, exact in fixed point.

use super::*;

/// Per-point accumulators of the 3D divide and conquer (fixed point, scale 2^100):
/// `[#Q1, sum_Q2 (1 - z_j), sum_Q3 (1 - y_j), sum_Q4 (1 - y_j)(1 - z_j)]`.
pub(super) type Acc3 = [i128; 4];

/// State of the 3D divide and conquer: positions in `x` order, their `y`
/// slots (`sy`, distinct) and tie-group ends (`ly`), `z` ranks, the values
/// `[1, y, z, y z]` in fixed point, the accumulators, two Fenwick trees over
/// `z` ranks, and the positions of each finished range sorted by `y`.
pub(super) struct Cdq3 {
    pub(super) sy: Vec<u32>,
    pub(super) ly: Vec<u32>,
    pub(super) sz: Vec<u32>,
    pub(super) lz: Vec<u32>,
    pub(super) rz: Vec<usize>,
    pub(super) vals: Vec<Acc3>,
    pub(super) acc: Vec<Acc3>,
    pub(super) fw: StampedFenwick,
    pub(super) sorted: Vec<u32>,
    pub(super) zsorted: Vec<u32>,
    pub(super) zle: Vec<Acc3>,
    pub(super) tmp: Vec<u32>,
}

/// A Fenwick tree over `[i128; 4]` that is emptied in `O(1)` by a new stamp
/// (stale nodes read as zero).
pub(super) struct StampedFenwick {
    pub(super) t: Vec<Acc3>,
    pub(super) stamp: Vec<u32>,
    pub(super) cur: u32,
}

impl StampedFenwick {
    pub(super) fn new(n: usize) -> Self {
        StampedFenwick {
            t: vec![[0; 4]; n + 1],
            stamp: vec![0; n + 1],
            cur: 0,
        }
    }
    pub(super) fn clear(&mut self) {
        self.cur += 1;
    }
    #[allow(clippy::needless_range_loop)]
    pub(super) fn add(&mut self, rank: usize, v: &Acc3) {
        let mut i = rank + 1;
        while i < self.t.len() {
            if self.stamp[i] != self.cur {
                self.stamp[i] = self.cur;
                self.t[i] = [0; 4];
            }
            for k in 0..4 {
                self.t[i][k] += v[k];
            }
            i += i & i.wrapping_neg();
        }
    }
    #[allow(clippy::needless_range_loop)]
    pub(super) fn prefix(&self, rank: usize) -> Acc3 {
        let mut s = [0; 4];
        let mut i = rank + 1;
        while i > 0 {
            if self.stamp[i] == self.cur {
                for k in 0..4 {
                    s[k] += self.t[i][k];
                }
            }
            i -= i & i.wrapping_neg();
        }
        s
    }
}

impl Cdq3 {
    /// Adds the cross pairs of `[lo, hi)` to the accumulators (recursively:
    /// depth `log2 n`) and leaves `sorted[lo..hi]` ordered by `y` (merge sort;
    /// the integer sums do not depend on the processing order).
    pub(super) fn rec(&mut self, lo: usize, hi: usize) {
        if hi - lo < 2 {
            if hi > lo {
                self.sorted[lo] = lo as u32;
                self.zsorted[lo] = lo as u32;
            }
            return;
        }
        let mid = (lo + hi) / 2;
        self.rec(lo, mid);
        self.rec(mid, hi);
        self.cross(lo, mid, hi);
        merge_by(&mut self.sorted, &mut self.tmp, &self.sy, lo, mid, hi);
        merge_by(&mut self.zsorted, &mut self.tmp, &self.sz, lo, mid, hi);
    }

    /// Pairs `j` in `[lo, mid)`, `i` in `[mid, hi)` (`j` before `i` in `x`).
    #[allow(clippy::needless_range_loop)]
    pub(super) fn cross(&mut self, lo: usize, mid: usize, hi: usize) {
        let one = 1i128 << FIX_BITS;
        // z <= z_i over the whole left half: merge by z.
        let mut all = [0i128; 4];
        let mut li = lo;
        for t in mid..hi {
            let i = self.zsorted[t] as usize;
            while li < mid && self.sz[self.zsorted[li] as usize] <= self.lz[i] {
                let j = self.zsorted[li] as usize;
                for k in 0..4 {
                    all[k] += self.vals[j][k];
                }
                li += 1;
            }
            self.zle[i] = all;
        }
        for t in li..mid {
            let j = self.zsorted[t] as usize;
            for k in 0..4 {
                all[k] += self.vals[j][k];
            }
        }
        self.fw.clear();
        let mut ins = [0i128; 4];
        let mut li = lo;
        for t in mid..hi {
            let i = self.sorted[t] as usize;
            while li < mid && self.sy[self.sorted[li] as usize] <= self.ly[i] {
                let j = self.sorted[li] as usize;
                self.fw.add(self.rz[j], &self.vals[j]);
                for k in 0..4 {
                    ins[k] += self.vals[j][k];
                }
                li += 1;
            }
            let q1 = self.fw.prefix(self.rz[i]); // y<=, z<=
            let zle = self.zle[i]; // any y, z<=
            let mut q2 = [0i128; 4]; // y<=, z>
            let mut q3 = [0i128; 4]; // y>, z<=
            let mut q4 = [0i128; 4]; // y>, z>
            for k in 0..4 {
                q2[k] = ins[k] - q1[k];
                q3[k] = zle[k] - q1[k];
                q4[k] = all[k] - ins[k] - zle[k] + q1[k];
            }
            let a = &mut self.acc[i];
            a[0] += q1[0];
            a[1] += q2[0] * one - q2[2];
            a[2] += q3[0] * one - q3[1];
            a[3] += q4[0] * one - q4[1] - q4[2] + q4[3];
        }
    }
}

/// Merges the sorted runs `idx[lo..mid]` and `idx[mid..hi]` by `key`.
pub(super) fn merge_by(
    idx: &mut [u32],
    tmp: &mut [u32],
    key: &[u32],
    lo: usize,
    mid: usize,
    hi: usize,
) {
    let (mut a, mut b) = (lo, mid);
    for t in tmp.iter_mut().take(hi).skip(lo) {
        if b >= hi || (a < mid && key[idx[a] as usize] < key[idx[b] as usize]) {
            *t = idx[a];
            a += 1;
        } else {
            *t = idx[b];
            b += 1;
        }
    }
    idx[lo..hi].copy_from_slice(&tmp[lo..hi]);
}

/// L2-star in 3D by divide and conquer over the `x` order (CDQ) with a
/// sweep in `y` and a Fenwick tree over `z` ranks: `O(n log^2 n)`.
///
/// For `j` before `i` in `x` order the pair term is `(1 - x_i)` times
/// `(1 - max(y_i, y_j)) (1 - max(z_i, z_j))`, split into the four quadrants
/// of `(y_j <= y_i, z_j <= z_i)`; every quadrant sum is an exact integer.
pub(super) fn l2star_cdq_3d(points: &PointSet, parallel: bool) -> (Dd, Dd) {
    let spec = Spec::classical(L2Kind::L2Star, 3);
    let order = lex_order(points, parallel);
    let n = order.len();
    let ys: Vec<f64> = order.iter().map(|&i| points.point(i)[1]).collect();
    let zs: Vec<f64> = order.iter().map(|&i| points.point(i)[2]).collect();
    let (rz, m) = ranks(&zs, parallel);
    let fy: Vec<i128> = ys.iter().map(|&y| to_fix(y)).collect();
    let fz: Vec<i128> = zs.iter().map(|&z| to_fix(z)).collect();
    let fyz: Vec<i128> = ys
        .iter()
        .zip(&zs)
        .map(|(&y, &z)| {
            let p = Dd::mul_f64(y, z);
            to_fix(p.hi) + to_fix(p.lo)
        })
        .collect();
    let (sy, ly) = slots(&ys, parallel);
    let (sz, lz) = slots(&zs, parallel);
    let mut cdq = Cdq3 {
        sy,
        ly,
        sz,
        lz,
        rz,
        vals: (0..n).map(|j| [1i128, fy[j], fz[j], fyz[j]]).collect(),
        acc: vec![[0; 4]; n],
        fw: StampedFenwick::new(m),
        sorted: vec![0; n],
        zsorted: vec![0; n],
        zle: vec![[0; 4]; n],
        tmp: vec![0; n],
    };
    cdq.rec(0, n);
    let acc = cdq.acc;
    let mut pairs = DdSum::new();
    for (pos, &i) in order.iter().enumerate() {
        let p = points.point(i);
        let a = &acc[pos];
        let uy = Dd::ONE - Dd::from(p[1]);
        let uz = Dd::ONE - Dd::from(p[2]);
        let inner = (uy * uz).scale(a[0] as f64)
            + uy * from_fix(a[1])
            + uz * from_fix(a[2])
            + from_fix(a[3]);
        pairs.add_dd(((Dd::ONE - Dd::from(p[0])) * inner).scale(2.0));
        pairs.add_dd(spec.diag(p));
    }
    (single_sum(points, &spec), pairs.value())
}
