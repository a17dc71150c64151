//! The pieces of the exact sweeps: the kernels' pair factors as
//! polynomials in a basis of the partner's coordinate (docs/MATH.md section
//! 2.2), and the cache-blocked dominance sums of the orthant expansion.

use super::*;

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
    /// The kernel (for its diagonal terms).
    const KIND: L2Kind;
}

/// L2-star: `1 - max(x, x')`, that is `1 - x` for `s = +1` and `1 - x'` for
/// `s = -1`, in the basis `1, x'` (the sign-dependent part is
/// `x' - x = -2 (1/2) (x - x')`).
pub(super) struct StarS;
impl SweepFactor<2> for StarS {
    const KIND: L2Kind = L2Kind::L2Star;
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
    const KIND: L2Kind = L2Kind::WrapAround;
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
    const KIND: L2Kind = L2Kind::Centered;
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
    const KIND: L2Kind = L2Kind::Mixture;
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
