//! The `O(n log n)` 2D sweeps: L2-star by dominance counts, and the
//! centered, wrap-around and mixture discrepancies by polynomial moments
//! (docs/MATH.md section 2.2).

use super::*;

/// L2-star in 2D: single sum and full double sum `sum_ij (1 - max x)(1 - max y)`
/// by a sweep in `x` with a Fenwick tree over `y` slots (`O(n log n)`).
///
/// For `j` before `i` in `x` order, `1 - max(x_i, x_j) = 1 - x_i` and
/// `sum_j (1 - max(y_i, y_j)) = (1 - y_i) #{y_j <= y_i} + sum_{y_j > y_i} (1 - y_j)`;
/// the counts and the sums of `y_j` are exact fixed-point integers, and so is
/// the whole inner sum (plus the diagonal term's `1 - y_i`).
pub(super) fn l2star_sweep_2d(points: &PointSet, parallel: bool) -> (Dd, Dd) {
    // Lexicographic (x, y) order: the keys carry both coordinates.
    let mut xy: Vec<u128> = points
        .iter()
        .map(|p| (u128::from(key(p[0])) << 64) | u128::from(key(p[1])))
        .collect();
    sort_keys(&mut xy, parallel);
    let ys: Vec<f64> = xy.iter().map(|&k| f64::from_bits(k as u64)).collect();
    let (slot, last) = slots(&ys, parallel);
    let fy: Vec<i128> = ys.iter().map(|&y| to_fix(y)).collect();
    let vals: Vec<i128> = fy.iter().flat_map(|&f| [1, f]).collect();
    let mut acc = vec![0; vals.len()];
    dominance_sums(&slot, &last, (&vals, 2), SLOT_BLOCK, None, &mut acc);
    let one = 1i128 << FIX_BITS;
    let (mut tot_c, mut tot_y) = (0i128, 0i128);
    let mut pairs = DdSum::new();
    for (pos, &k) in xy.iter().enumerate() {
        let x = f64::from_bits((k >> 64) as u64);
        let (c_le, y_le) = (acc[2 * pos], acc[2 * pos + 1]);
        let (c_gt, y_gt) = (tot_c - c_le, tot_y - y_le);
        // 2 sum_{j before i} (1 - max(y_i, y_j)) + (1 - y_i), times 2^100.
        let inner = 2 * ((one - fy[pos]) * c_le + c_gt * one - y_gt) + (one - fy[pos]);
        pairs.add_dd((Dd::ONE - Dd::from(x)) * from_fix(inner));
        tot_c += 1;
        tot_y += fy[pos];
    }
    (
        single_sum(points, &Spec::classical(L2Kind::L2Star, 2)),
        pairs.value(),
    )
}

/// Slots per cache block of [`dominance_sums`] (its Fenwick tree, 256 KiB, stays in L2).
pub(super) const SLOT_BLOCK: usize = 8192;

/// `side` flags of [`dominance_sums`]: the position is summed (`INS`),
/// asked (`QRY`) or both.
pub(super) const INS: u8 = 1;
pub(super) const QRY: u8 = 2;

/// For every position `i`: adds to `acc[i k..(i + 1) k]` the sum of the
/// `k` values `vals[j k..]` over the earlier positions `j < i` with
/// `slot[j] <= last[i]` (exact integers). With `side`, only the summed
/// positions are summed and only the asked ones get their sums.
///
/// The same as one Fenwick sweep over all slots, but cache-blocked: a coarse
/// tree over blocks of `block` slots handles whole blocks, and each
/// block's partial prefix is a second sweep over just the positions that
/// touch it (events bucketed by a stable counting sort).
pub(super) fn dominance_sums(
    slot: &[u32],
    last: &[u32],
    (vals, k): (&[i128], usize),
    block: usize,
    side: Option<&[u8]>,
    acc: &mut [i128],
) {
    let n = slot.len();
    let blocks = n.div_ceil(block).max(1);
    let blk = |s: u32| s as usize / block;
    let val = |i: usize| &vals[i * k..(i + 1) * k];
    let is = |i: usize, flag: u8| side.is_none_or(|s| s[i] & flag != 0);
    // Whole blocks below the query's block, in position order.
    let mut coarse = Fenwick::new(blocks, k);
    for i in 0..n {
        let b = blk(last[i]);
        if b > 0 && is(i, QRY) {
            coarse.prefix_into(b - 1, &mut acc[i * k..(i + 1) * k]);
        }
        if is(i, INS) {
            coarse.add(blk(slot[i]), val(i));
        }
    }
    // Bucket queries (by the block of `last`) and insertions (by the block
    // of `slot`); a stable counting sort keeps positions ascending.
    let bucket = |key: &dyn Fn(usize) -> usize, flag: u8| -> (Vec<usize>, Vec<u32>) {
        let mut start = vec![0usize; blocks + 1];
        for i in (0..n).filter(|&i| is(i, flag)) {
            start[key(i) + 1] += 1;
        }
        for b in 0..blocks {
            start[b + 1] += start[b];
        }
        let mut fill = start.clone();
        let mut out = vec![0u32; start[blocks]];
        for i in (0..n).filter(|&i| is(i, flag)) {
            let b = key(i);
            out[fill[b]] = i as u32;
            fill[b] += 1;
        }
        (start, out)
    };
    let (qs, qv) = bucket(&|i| blk(last[i]), QRY);
    let (ins_start, iv) = bucket(&|i| blk(slot[i]), INS);
    let mut fine = Fenwick::new(block.min(n), k);
    for b in 0..blocks {
        let base = b * block;
        let (queries, inserts) = (&qv[qs[b]..qs[b + 1]], &iv[ins_start[b]..ins_start[b + 1]]);
        let mut t = 0;
        for &q in queries {
            // Insert everything strictly before the query's position.
            while t < inserts.len() && inserts[t] < q {
                let j = inserts[t] as usize;
                fine.add(slot[j] as usize - base, val(j));
                t += 1;
            }
            let q = q as usize;
            fine.prefix_into(last[q] as usize - base, &mut acc[q * k..(q + 1) * k]);
        }
        if t > 0 {
            fine.clear();
        }
    }
}

/// One coordinate's pair factor of the centered, wrap-around or mixture
/// discrepancy (docs/MATH.md section 2.2, scipy's definitions) as a polynomial in
/// a basis `e_p` of the partner's coordinate `x'`:
/// `q(x, x') = sum_p A_p(x, s) e_p(x')` wherever `|x - x'| = s (x - x')`,
/// `s = +1` or `-1`. (At `x = x'` both signs give the same polynomial value.)
pub(super) trait SweepFactor<const M: usize> {
    /// The basis `e_p(x)`, each in `[0, 1]` and exact in double-double.
    fn basis(x: f64) -> [Dd; M];
    /// The coefficients `A_p(x, s)`.
    fn coeffs(x: f64, s: f64) -> [Dd; M];
    /// `c` of the only sign-dependent term, `-c s (x - x')`.
    const SLOPE: f64;
}

/// L2-star: `1 - max(x, x')`, that is `1 - x` for `s = +1` and `1 - x'` for
/// `s = -1`, in the basis `1, x'` (the sign-dependent part is
/// `x' - x = -2 (1/2) (x - x')`).
pub(super) struct StarS;
impl SweepFactor<2> for StarS {
    const SLOPE: f64 = 0.5;
    fn basis(x: f64) -> [Dd; 2] {
        [Dd::ONE, Dd::from(x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 2] {
        if s > 0.0 {
            [Dd::ONE - Dd::from(x), Dd::ZERO]
        } else {
            [Dd::ONE, Dd::from(-1.0)]
        }
    }
}

/// Wrap-around: `3/2 - s (x - x') + (x - x')^2` in the basis `1, x', x'^2`.
pub(super) struct WrapS;
impl SweepFactor<3> for WrapS {
    const SLOPE: f64 = 1.0;
    fn basis(x: f64) -> [Dd; 3] {
        [Dd::ONE, Dd::from(x), Dd::mul_f64(x, x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 3] {
        [
            Dd::from(1.5) - Dd::from(s * x) + Dd::mul_f64(x, x),
            Dd::from(s) - Dd::from(2.0 * x),
            Dd::ONE,
        ]
    }
}

/// Centered: `1 + a/2 + a'/2 - s (x - x')/2` in the basis `1, a', x'`
/// (`a = |x - 1/2|`).
pub(super) struct CenteredS;
impl SweepFactor<3> for CenteredS {
    const SLOPE: f64 = 0.5;
    fn basis(x: f64) -> [Dd; 3] {
        [Dd::ONE, dist_half(x), Dd::from(x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 3] {
        [
            Dd::ONE + dist_half(x).scale(0.5) - Dd::from(0.5 * s * x),
            Dd::from(0.5),
            Dd::from(0.5 * s),
        ]
    }
}

/// Mixture: `15/8 - a/4 - a'/4 - 3 s (x - x')/4 + (x - x')^2/2` in the
/// basis `1, a', x', x'^2`.
pub(super) struct MixtureS;
impl SweepFactor<4> for MixtureS {
    const SLOPE: f64 = 0.75;
    fn basis(x: f64) -> [Dd; 4] {
        [Dd::ONE, dist_half(x), Dd::from(x), Dd::mul_f64(x, x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 4] {
        [
            Dd::from(15.0 / 8.0) - dist_half(x).scale(0.25) - Dd::mul_f64(0.75 * s, x)
                + Dd::mul_f64(x, x).scale(0.5),
            Dd::from(-0.25),
            Dd::from(0.75 * s) - Dd::from(x),
            Dd::from(0.5),
        ]
    }
}

/// A double-double in `[-1, 1]` as a fixed-point integer (scale `2^100`;
/// error below `2^-99`).
pub(super) fn dd_fix(v: Dd) -> i128 {
    to_fix(v.hi) + to_fix(v.lo)
}

/// The full double sum `sum_ij q(x_i, x_j)` of the centered, wrap-around or
/// mixture discrepancy in 2D by a sweep in `x` with a Fenwick tree over `y`
/// slots (`O(n M log n)`; `K = M^2`, `L = 2 M`).
///
/// For `j` before `i` in `x` order `|x_i - x_j| = x_i - x_j`; the `y` factor
/// with `s = -1` is right for `y_j >= y_i`, and for `y_j <= y_i` (ties
/// either way) the `s = +1` factor is that minus `2 c (y_i - y_j)`. So
///
/// ```text
/// sum_{j before i} q = sum_pq A_p(x_i, +1) B_q(y_i, -1) T_pq
///                      - 2 c sum_p A_p(x_i, +1) (y_i P_p - Q_p)
/// ```
///
/// with `T_pq = sum e_p(x_j) e_q(y_j)` over all `j` before `i` (a running
/// total) and `P_p = sum e_p(x_j)`, `Q_p = sum e_p(x_j) y_j` over those with
/// `y_j <= y_i` (from the tree). The moments are fixed-point integers (exact
/// sums of values rounded to `2^-100`), the coefficients double-double; the
/// cancellation between the expanded terms costs a few bits of the ~100.
pub(super) fn poly_sweep_2d<F: SweepFactor<M>, const M: usize, const K: usize, const L: usize>(
    points: &PointSet,
    kind: L2Kind,
    parallel: bool,
) -> Dd {
    debug_assert!(K == M * M && L == 2 * M);
    let spec = Spec::classical(kind, 2);
    let mut xy: Vec<u128> = points
        .iter()
        .map(|p| (u128::from(key(p[0])) << 64) | u128::from(key(p[1])))
        .collect();
    sort_keys(&mut xy, parallel);
    let xs: Vec<f64> = xy
        .iter()
        .map(|&k| f64::from_bits((k >> 64) as u64))
        .collect();
    let ys: Vec<f64> = xy.iter().map(|&k| f64::from_bits(k as u64)).collect();
    let (slot, last) = slots(&ys, parallel);
    let bases: Vec<[Dd; M]> = xs.iter().map(|&x| F::basis(x)).collect();
    let tree_vals: Vec<i128> = bases
        .iter()
        .zip(&ys)
        .map(|(bx, &y)| {
            let mut v = [0i128; L];
            for (p, &e) in bx.iter().enumerate() {
                v[p] = dd_fix(e);
                v[M + p] = dd_fix(e * Dd::from(y));
            }
            v
        })
        .collect::<Vec<[i128; L]>>()
        .concat();
    // Same tree footprint as the L2-star sweep's.
    let mut acc = vec![0; tree_vals.len()];
    let block = (SLOT_BLOCK * 2 / L).max(64);
    dominance_sums(&slot, &last, (&tree_vals, L), block, None, &mut acc);
    let mut tot = [0i128; K];
    let mut pairs = DdSum::new();
    for (pos, (&x, &y)) in xs.iter().zip(&ys).enumerate() {
        let a = F::coeffs(x, 1.0);
        let b = F::coeffs(y, -1.0);
        let mut inner = Dd::ZERO;
        for (p, &ap) in a.iter().enumerate() {
            let mut u = Dd::ZERO;
            for (q, &bq) in b.iter().enumerate() {
                u += bq * from_fix(tot[p * M + q]);
            }
            let (pp, qp) = (from_fix(acc[pos * L + p]), from_fix(acc[pos * L + M + p]));
            u -= (pp * Dd::from(y) - qp).scale(2.0 * F::SLOPE);
            inner += ap * u;
        }
        pairs.add_dd(inner.scale(2.0) + spec.diag(&[x, y]));
        let by = F::basis(y);
        for (p, &ex) in bases[pos].iter().enumerate() {
            for (q, &ey) in by.iter().enumerate() {
                tot[p * M + q] += dd_fix(ex * ey);
            }
        }
    }
    pairs.value()
}
