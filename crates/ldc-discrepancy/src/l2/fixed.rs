//! Fixed-point integers (scale `2^100`), the Fenwick tree and the slots
//! the exact sweeps are built from.

use super::*;

/// Fixed-point scale for the exact sweeps: `2^100`.
pub(super) const FIX_BITS: i32 = 100;

/// `x * 2^100` truncated toward zero (exact for `|x| >= 2^-47`, error below
/// `2^-100` otherwise), for `|x| <= 1`, by integer operations on the bits
/// (a float-to-`i128` cast is a slow library call).
pub(super) fn to_fix(x: f64) -> i128 {
    let b = x.to_bits();
    let e = ((b >> 52) & 0x7ff) as i32;
    if e == 0 {
        return 0; // zero or subnormal (below 2^-1022)
    }
    let m = ((b & ((1u64 << 52) - 1)) | (1u64 << 52)) as i128;
    // |x| = m 2^(e - 1075), so |x| 2^100 = m 2^(e - 975).
    let s = e - (1075 - FIX_BITS);
    let q = if s >= 0 {
        m << s
    } else if s > -64 {
        m >> -s
    } else {
        0
    };
    if b >> 63 == 0 {
        q
    } else {
        -q
    }
}

/// A fixed-point integer (scale `2^100`, `|q| < 2^126`) as a double-double
/// (about 106 bits), from three exact pieces converted by hardware
/// instructions (an `i128`-to-float cast is a slow library call).
pub(super) fn from_fix(q: i128) -> Dd {
    const P32: f64 = 4294967296.0;
    let h = (q >> 64) as i64;
    let l = q as u64;
    let hf = h as f64;
    // `h - hf` exactly: `|h| < 2^62`, so `hf as i64` does not saturate, and
    // the rounding error is at most 2^9.
    let hr = h.wrapping_sub(hf as i64);
    // Exact: below 2^43.
    let mid = hr as f64 * P32 + ((l >> 32) as i64) as f64;
    let low = ((l & 0xffff_ffff) as i64) as f64;
    // Scaling by 2^-100 is exact, so it is folded into the pieces.
    const S64: f64 = 1.0 / (1u128 << (FIX_BITS - 64)) as f64;
    const S32: f64 = 1.0 / (1u128 << (FIX_BITS - 32)) as f64;
    const S0: f64 = S32 / P32;
    Dd::new(hf * S64, mid * S32).add_f64(low * S0)
}

/// Integer Fenwick tree over ranks, `k` values per node.
pub(super) struct Fenwick {
    t: Vec<i128>,
    k: usize,
}

impl Fenwick {
    pub(super) fn new(n: usize, k: usize) -> Self {
        Fenwick {
            t: vec![0; (n + 1) * k],
            k,
        }
    }
    fn nodes(&self) -> usize {
        self.t.len() / self.k
    }
    pub(super) fn add(&mut self, rank: usize, v: &[i128]) {
        let (mut i, k) = (rank + 1, self.k);
        while i < self.nodes() {
            for (a, b) in self.t[i * k..(i + 1) * k].iter_mut().zip(v) {
                *a += b;
            }
            i += i & i.wrapping_neg();
        }
    }
    /// Back to all zeros.
    pub(super) fn clear(&mut self) {
        self.t.fill(0);
    }
    /// Adds the sum over ranks `0..=rank` to `out`.
    pub(super) fn prefix_into(&self, rank: usize, out: &mut [i128]) {
        let (mut i, k) = (rank + 1, self.k);
        while i > 0 {
            for (a, b) in out.iter_mut().zip(&self.t[i * k..(i + 1) * k]) {
                *a += b;
            }
            i -= i & i.wrapping_neg();
        }
    }
}

/// Order key of a coordinate in `[0, 1]`: the bits of a non-negative double
/// order like its value (`-0` is mapped to `+0`).
pub(super) fn key(x: f64) -> u64 {
    (x + 0.0).to_bits()
}

/// Sorts `v` (in parallel if asked; unstable is fine: the keys are distinct
/// or identical).
pub(super) fn sort_keys(v: &mut [u128], parallel: bool) {
    if parallel {
        use rayon::prelude::*;
        v.par_sort_unstable();
    } else {
        v.sort_unstable();
    }
}

/// For the values `v`: each one's slot in sorted order (distinct slots,
/// ties in index order) and the last slot of its tie group. (Slots are
/// `u32`: fine below 2^32 points, i.e. 64 GiB of 2D coordinates.)
pub(super) fn slots(v: &[f64], parallel: bool) -> (Vec<u32>, Vec<u32>) {
    let mut kv: Vec<u128> = v
        .iter()
        .enumerate()
        .map(|(i, &x)| (u128::from(key(x)) << 64) | i as u128)
        .collect();
    sort_keys(&mut kv, parallel);
    let n = v.len();
    let (mut slot, mut last) = (vec![0u32; n], vec![0u32; n]);
    let mut a = 0;
    while a < n {
        let k = kv[a] >> 64;
        let mut b = a + 1;
        while b < n && kv[b] >> 64 == k {
            b += 1;
        }
        for (t, &e) in kv.iter().enumerate().take(b).skip(a) {
            let i = (e as u64) as usize;
            slot[i] = t as u32;
            last[i] = (b - 1) as u32;
        }
        a = b;
    }
    (slot, last)
}
