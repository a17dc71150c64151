//! Offline dominance sums in two to four coordinates (docs/qmc.md section
//! 8, the orthant expansion): for every point `i`, the exact integer sum of
//! the vectors `v_j` over the points `j` that lie below `i` in each chosen
//! coordinate.
//!
//! Pairs tied in a chosen coordinate may or may not be counted: the callers
//! sum terms that vanish at such ties. That freedom makes every coordinate
//! a permutation (ranks in a stable sort), so the algorithm is the plain
//! multidimensional divide and conquer (Bentley; CDQ): split the points in
//! half by the first coordinate, solve both halves, and add the pairs from
//! the lower half to the upper half as a problem in one coordinate fewer.
//! Two coordinates are a sweep with a Fenwick tree (cache-blocked,
//! [`dominance_sums`], when large), one a running sum, so `m` coordinates
//! cost `O(n log^(m-1) n)` additions of `k`-vectors.

use super::*;

/// Below this many points a node of the divide and conquer is summed pair
/// by pair.
const BRUTE: usize = 64;

/// Above this many points the two halves of a node run in parallel (in
/// the unit tests fewer, so that small sets take the parallel paths).
#[cfg(not(test))]
const PAR_MIN: usize = 1 << 15;
#[cfg(test)]
const PAR_MIN: usize = 300;

/// For every coordinate: the points in increasing order (ties in index
/// order), each point's position in that order, and the points' rows in
/// that order.
pub(super) struct Orders {
    order: Vec<Vec<u32>>,
    rank: Vec<Vec<u32>>,
    rows: Vec<Vec<f64>>,
    d: usize,
}

impl Orders {
    /// The orders of the `d` coordinates of `points`.
    pub(super) fn new(points: &PointSet, parallel: bool) -> Self {
        let d = points.d();
        let (mut order, mut rank, mut rows) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..d {
            let col: Vec<f64> = points.iter().map(|p| p[k]).collect();
            let (r, _) = slots(&col, parallel);
            let mut o = vec![0u32; r.len()];
            for (i, &s) in r.iter().enumerate() {
                o[s as usize] = i as u32;
            }
            let mut row = Vec::with_capacity(o.len() * d);
            for &i in &o {
                row.extend_from_slice(points.point(i as usize));
            }
            rows.push(row);
            order.push(o);
            rank.push(r);
        }
        Orders {
            order,
            rank,
            rows,
            d,
        }
    }

    /// The point at `pos` in the order of coordinate `k`.
    pub(super) fn row(&self, k: usize, pos: usize) -> &[f64] {
        &self.rows[k][pos * self.d..(pos + 1) * self.d]
    }

    /// The number of points.
    pub(super) fn n(&self) -> usize {
        self.order.first().map_or(0, Vec::len)
    }

    /// The number of coordinates.
    pub(super) fn d(&self) -> usize {
        self.d
    }
}

/// For every position `pos` in the order of coordinate `dims[0]`, the
/// `k` integers `acc[pos * k..]`: the sum of `val(p, out)` over the points
/// `p` below the point at `pos` in every coordinate of `dims` (`dims`
/// distinct, two to four of them; `val` is called with ranges of positions
/// in the order of `dims[0]` and adds their `k` integers each to a zeroed
/// slice).
pub(super) fn dominance(
    orders: &Orders,
    dims: &[usize],
    k: usize,
    val: &(dyn Fn(std::ops::Range<usize>, &mut [i128]) + Sync),
    parallel: bool,
) -> Vec<i128> {
    let o0 = &orders.order[dims[0]];
    let n = o0.len();
    let keys: Vec<Vec<u32>> = dims[1..]
        .iter()
        .map(|&c| o0.iter().map(|&j| orders.rank[c][j as usize]).collect())
        .collect();
    let mut vals = vec![0i128; n * k];
    const CHUNK: usize = 1 << 12;
    let range = |c: usize| c * CHUNK..((c + 1) * CHUNK).min(n);
    if parallel {
        ldc_core::par::for_each_chunk_mut(&mut vals, k * CHUNK, |c, v| val(range(c), v));
    } else {
        vals.chunks_mut(k * CHUNK)
            .enumerate()
            .for_each(|(c, v)| val(range(c), v));
    }
    let side = vec![BOTH; n];
    let problem = Problem {
        keys,
        vals: &vals,
        src: None,
        side,
        k,
        out: None,
    };
    let mut acc = vec![0; n * k];
    problem.solve(&mut acc, parallel);
    acc
}

/// A point that is summed and asked.
const BOTH: u8 = INS | QRY;

thread_local! {
    /// The Fenwick tree of the small sweeps, all zeros between uses.
    static TREE: std::cell::RefCell<Vec<i128>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Points in the order of their first coordinate (position = rank there):
/// their ranks `0..n` in the other coordinates, `k` values each, sides
/// (`INS`, `QRY` flags), and where their sums go.
struct Problem<'a> {
    keys: Vec<Vec<u32>>,
    /// The values: point `i`'s are at `src[i]` (or `i`) in `vals`.
    vals: &'a [i128],
    src: Option<Vec<u32>>,
    side: Vec<u8>,
    k: usize,
    /// Where point `i`'s sums go in `acc` (else at `i`); only for problems
    /// of at most one key.
    out: Option<Vec<u32>>,
}

/// `a += b`, lane by lane.
pub(super) fn add_to(a: &mut [i128], b: &[i128]) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += y;
    }
}

impl Problem<'_> {
    fn is(&self, i: usize, flag: u8) -> bool {
        self.side[i] & flag != 0
    }

    fn val(&self, i: usize) -> &[i128] {
        let s = self.src.as_ref().map_or(i, |src| src[i] as usize);
        &self.vals[s * self.k..(s + 1) * self.k]
    }

    /// Point `i`'s sums in `acc`.
    fn out<'b>(&self, acc: &'b mut [i128], i: usize) -> &'b mut [i128] {
        let o = self.out.as_ref().map_or(i, |out| out[i] as usize);
        &mut acc[o * self.k..(o + 1) * self.k]
    }

    /// `acc[i] += sum of vals[j]` over summed `j` before asked `i` in
    /// position and below it in every key.
    fn solve(&self, acc: &mut [i128], parallel: bool) {
        let (n, k) = (self.side.len(), self.k);
        match self.keys.len() {
            0 => {
                let mut run = vec![0; k];
                for i in 0..n {
                    if self.is(i, QRY) {
                        add_to(self.out(acc, i), &run);
                    }
                    if self.is(i, INS) {
                        add_to(&mut run, self.val(i));
                    }
                }
            }
            1 => self.sweep(acc),
            m => {
                debug_assert!(self.out.is_none());
                let mut ords: Vec<Vec<u32>> = vec![vec![0; n]; m];
                let mut tmp = vec![0u32; n];
                let mut slices: Vec<&mut [u32]> = ords.iter_mut().map(|o| &mut o[..]).collect();
                let depth = if parallel { 3 } else { 0 };
                self.node(0, n, acc, &mut slices, &mut tmp, depth);
            }
        }
    }

    /// One key: a sweep over the positions with a Fenwick tree over the
    /// key.
    fn sweep(&self, acc: &mut [i128]) {
        let (n, k) = (self.side.len(), self.k);
        let key = &self.keys[0];
        // A tree of one block stays in cache; larger ones are blocked.
        let block = (SLOT_BLOCK * 8 / k.max(1)).max(64);
        if n > block {
            let mut vals = Vec::with_capacity(n * k);
            (0..n).for_each(|i| vals.extend_from_slice(self.val(i)));
            let mut sums = vec![0; n * k];
            dominance_sums(key, key, (&vals, k), block, Some(&self.side), &mut sums);
            for (i, s) in sums.chunks(k).enumerate().filter(|&(i, _)| self.is(i, QRY)) {
                add_to(self.out(acc, i), s);
            }
            return;
        }
        TREE.with_borrow_mut(|tree| {
            if tree.len() < (n + 1) * k {
                tree.resize((n + 1) * k, 0);
            }
            for (i, &ki) in key.iter().enumerate() {
                let mut r = ki as usize;
                while r > 0 && self.is(i, QRY) {
                    add_to(self.out(acc, i), &tree[r * k..(r + 1) * k]);
                    r &= r - 1;
                }
                if self.is(i, INS) {
                    let mut r = ki as usize + 1;
                    while r <= n {
                        add_to(&mut tree[r * k..(r + 1) * k], self.val(i));
                        r += r & r.wrapping_neg();
                    }
                }
            }
            // back to zeros, along the paths that were written
            for i in (0..n).filter(|&i| self.is(i, INS)) {
                let mut r = key[i] as usize + 1;
                while r <= n {
                    tree[r * k..(r + 1) * k].fill(0);
                    r += r & r.wrapping_neg();
                }
            }
        });
    }

    /// Solves the positions `lo..hi` (`acc` and the slices cover them) and
    /// leaves `ords[c]` holding them in the order of key `c`.
    fn node(
        &self,
        lo: usize,
        hi: usize,
        acc: &mut [i128],
        ords: &mut [&mut [u32]],
        tmp: &mut [u32],
        depth: u32,
    ) {
        let h = hi - lo;
        if h <= BRUTE {
            self.brute(lo, hi, acc, ords);
            return;
        }
        let mid = lo + h / 2;
        {
            let (al, ar) = acc.split_at_mut((mid - lo) * self.k);
            let (tl, tr) = tmp.split_at_mut(mid - lo);
            let (mut ol, mut or): (Vec<&mut [u32]>, Vec<&mut [u32]>) =
                ords.iter_mut().map(|o| o.split_at_mut(mid - lo)).unzip();
            if depth > 0 && h >= PAR_MIN {
                ldc_core::par::join(
                    || self.node(lo, mid, al, &mut ol, tl, depth - 1),
                    || self.node(mid, hi, ar, &mut or, tr, depth - 1),
                );
            } else {
                self.node(lo, mid, al, &mut ol, tl, 0);
                self.node(mid, hi, ar, &mut or, tr, 0);
            }
        }
        for (o, key) in ords.iter_mut().zip(&self.keys) {
            merge_by(o, tmp, key, mid - lo);
        }
        self.cross(lo, mid, acc, ords);
    }

    /// Small nodes: pair by pair, then the orders by sorting.
    fn brute(&self, lo: usize, hi: usize, acc: &mut [i128], ords: &mut [&mut [u32]]) {
        let k = self.k;
        for i in (lo..hi).filter(|&i| self.is(i, QRY)) {
            for j in (lo..i).filter(|&j| self.is(j, INS)) {
                if self.keys.iter().all(|key| key[j] < key[i]) {
                    add_to(&mut acc[(i - lo) * k..(i - lo + 1) * k], self.val(j));
                }
            }
        }
        for (o, key) in ords.iter_mut().zip(&self.keys) {
            for (t, slot) in o.iter_mut().enumerate() {
                *slot = (lo + t) as u32;
            }
            o.sort_unstable_by_key(|&i| key[i as usize]);
        }
    }

    /// The pairs from the summed points of `lo..mid` to the asked points of
    /// `mid..hi`: a problem in the keys after the first, in the order of
    /// the first (`ords[0]`).
    fn cross(&self, lo: usize, mid: usize, acc: &mut [i128], ords: &[&mut [u32]]) {
        let k = self.k;
        let keep = |i: u32| {
            let i = i as usize;
            if i < mid {
                self.is(i, INS)
            } else {
                self.is(i, QRY)
            }
        };
        let h = ords[0].len();
        // local index of each kept point, in the order of the first key
        let mut local = vec![u32::MAX; h];
        let mut at = Vec::with_capacity(h);
        for &i in ords[0].iter().filter(|&&i| keep(i)) {
            local[i as usize - lo] = at.len() as u32;
            at.push(i as usize);
        }
        let left = at.iter().filter(|&&i| i < mid).count();
        if left == 0 || left == at.len() {
            return;
        }
        let keys: Vec<Vec<u32>> = ords[1..]
            .iter()
            .map(|o| {
                let mut key = vec![0u32; at.len()];
                for (r, &i) in o.iter().filter(|&&i| keep(i)).enumerate() {
                    key[local[i as usize - lo] as usize] = r as u32;
                }
                key
            })
            .collect();
        let src = at
            .iter()
            .map(|&i| self.src.as_ref().map_or(i as u32, |s| s[i]))
            .collect();
        let side = at
            .iter()
            .map(|&i| if i < mid { INS } else { QRY })
            .collect();
        let mut sub = Problem {
            keys,
            vals: self.vals,
            src: Some(src),
            side,
            k,
            out: None,
        };
        if sub.keys.len() <= 1 {
            // sums straight into this node's (the `i - lo` of each point)
            sub.out = Some(at.iter().map(|&i| (i - lo) as u32).collect());
            sub.solve(acc, false);
            return;
        }
        let mut sums = vec![0i128; at.len() * k];
        sub.solve(&mut sums, false);
        for (t, &i) in at.iter().enumerate().filter(|&(_, &i)| i >= mid) {
            add_to(
                &mut acc[(i - lo) * k..(i - lo + 1) * k],
                &sums[t * k..(t + 1) * k],
            );
        }
    }
}

/// Merges the sorted runs `idx[..mid]` and `idx[mid..]` by `key`.
fn merge_by(idx: &mut [u32], tmp: &mut [u32], key: &[u32], mid: usize) {
    let hi = idx.len();
    let (mut a, mut b) = (0, mid);
    for t in tmp.iter_mut() {
        if b >= hi || (a < mid && key[idx[a] as usize] < key[idx[b] as usize]) {
            *t = idx[a];
            a += 1;
        } else {
            *t = idx[b];
            b += 1;
        }
    }
    idx.copy_from_slice(tmp);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two to four coordinates against the pair-by-pair definition
    /// (distinct coordinates: the values here do not vanish at ties).
    #[test]
    fn dominance_matches_brute_force() {
        let mut s = 99u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for (n, d, k) in [(1, 2, 1), (5, 2, 3), (70, 3, 2), (300, 4, 1), (1500, 3, 2)] {
            let data: Vec<f64> = (0..n * d).map(|_| next()).collect();
            let p = PointSet::new(data, d).unwrap();
            let orders = Orders::new(&p, false);
            // the value of a point: from its first coordinate's bits
            let of = |x: &[f64]| (x[0].to_bits() % 1000) as i128 - 300;
            for mask in (1..(1usize << d)).filter(|m: &usize| m.count_ones() >= 2) {
                let dims: Vec<usize> = (0..d).filter(|c| mask >> c & 1 == 1).collect();
                let val = |r: std::ops::Range<usize>, out: &mut [i128]| {
                    for (pos, o) in r.zip(out.chunks_mut(k)) {
                        for (l, o) in o.iter_mut().enumerate() {
                            *o = of(orders.row(dims[0], pos)) * (l as i128 + 1);
                        }
                    }
                };
                for parallel in [false, true] {
                    let got = dominance(&orders, &dims, k, &val, parallel);
                    for pos in 0..n {
                        let x = orders.row(dims[0], pos);
                        let mut want = vec![0i128; k];
                        for y in p.iter() {
                            if dims.iter().all(|&c| y[c] < x[c]) {
                                for (l, w) in want.iter_mut().enumerate() {
                                    *w += of(y) * (l as i128 + 1);
                                }
                            }
                        }
                        assert_eq!(got[pos * k..(pos + 1) * k], want[..], "{n} {dims:?} {pos}");
                    }
                }
            }
        }
    }
}
