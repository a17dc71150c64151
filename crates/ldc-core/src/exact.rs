//! An exact superaccumulator: the sum of any number of `f64` terms with no
//! rounding at all, so that the result is the same bits for every order of
//! the terms and every way of splitting them into partial sums that are
//! merged later (on other threads, processes or machines).
//!
//! The representation is Neal's "small superaccumulator" (R. M. Neal,
//! *Fast exact summation using small and large superaccumulators*,
//! arXiv:1505.05571, 2015): the integer `sum * 2^1074` (every finite double
//! is an integer multiple of `2^-1074`) held in 67 signed 64-bit chunks of
//! 32 bits each, with 32 bits of headroom per chunk for carries. Adding a
//! double adds its 53-bit significand, shifted into place, to three
//! consecutive chunks; carries are propagated every 2^30 additions (and
//! before merging or reading), after which the representation of the
//! integer is unique. The value is read as a double-double from that
//! unique representation, so it depends on the exact sum only.

use crate::dd::Dd;

/// Chunks: bits `[32 c, 32 c + 32)` of `sum * 2^1074` in chunk `c`. The
/// largest double has its top bit at position 2097, so chunk 65 holds it;
/// chunk 66 takes the carries of sums beyond `2^1024`.
const CHUNKS: usize = 67;
/// Additions between carry propagations: each adds below `2^32` to a
/// chunk, so `2^30` of them keep every chunk below `2^63` in magnitude.
const NORMALIZE_EVERY: u32 = 1 << 30;

/// The exact sum of `f64` terms (see the module documentation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExactSum {
    chunk: [i64; CHUNKS],
    adds: u32,
    /// A NaN or infinite term was added: the value is NaN.
    nonfinite: bool,
}

impl Default for ExactSum {
    fn default() -> Self {
        Self::new()
    }
}

/// Propagate the carries of `c` upwards (arithmetic shifts: floor division).
fn carry(c: &mut [i64; CHUNKS]) {
    for i in 0..CHUNKS - 1 {
        let up = c[i] >> 32;
        c[i] -= up << 32;
        c[i + 1] += up;
    }
}

/// `2^k` for `-1074 <= k <= 1023`, exactly.
fn pow2(k: i32) -> f64 {
    if k >= -1022 {
        f64::from_bits(((k + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (k + 1074))
    }
}

impl ExactSum {
    /// An empty sum (zero).
    pub fn new() -> Self {
        ExactSum {
            chunk: [0; CHUNKS],
            adds: 0,
            nonfinite: false,
        }
    }

    /// Add one term exactly.
    #[inline]
    pub fn add(&mut self, x: f64) {
        let b = x.to_bits();
        let e = ((b >> 52) & 0x7ff) as usize;
        if e == 0x7ff {
            self.nonfinite = true;
            return;
        }
        let mut m = b & ((1u64 << 52) - 1);
        // x = m 2^(p - 1074) with p = e - 1 for normal numbers, 0 for subnormal ones
        let p = if e == 0 {
            0
        } else {
            m |= 1u64 << 52;
            e - 1
        };
        if m == 0 {
            return;
        }
        let (c, s) = (p >> 5, p & 31);
        let v = u128::from(m) << s; // below 2^85
        let parts = [
            (v as u64 & 0xffff_ffff) as i64,
            ((v >> 32) as u64 & 0xffff_ffff) as i64,
            (v >> 64) as i64,
        ];
        // c <= 2046 / 32 = 63, so c + 2 < CHUNKS
        if let Some(dst) = self.chunk.get_mut(c..c + 3) {
            if b >> 63 == 0 {
                for (d, v) in dst.iter_mut().zip(parts) {
                    *d += v;
                }
            } else {
                for (d, v) in dst.iter_mut().zip(parts) {
                    *d -= v;
                }
            }
        }
        self.adds += 1;
        if self.adds >= NORMALIZE_EVERY {
            self.normalize();
        }
    }

    /// Add a double-double exactly (both of its parts).
    #[inline]
    pub fn add_dd(&mut self, x: Dd) {
        self.add(x.hi);
        self.add(x.lo);
    }

    /// Add another exact sum (exact: the result does not depend on the
    /// order in which partial sums are merged).
    pub fn merge(&mut self, other: &ExactSum) {
        // every chunk is below (adds + 1) 2^32 in magnitude: so is the sum's
        // with the counts added
        for (a, b) in self.chunk.iter_mut().zip(other.chunk) {
            *a += b;
        }
        self.nonfinite |= other.nonfinite;
        self.adds += other.adds + 1;
        if self.adds >= NORMALIZE_EVERY {
            self.normalize();
        }
    }

    /// Propagate the carries: afterwards every chunk but the last is in
    /// `[0, 2^32)`, a unique representation of the integer.
    fn normalize(&mut self) {
        carry(&mut self.chunk);
        self.adds = 0;
    }

    /// The sum rounded to a double-double (about 106 bits; the five
    /// leading chunks of its magnitude), a function of the exact sum
    /// alone. NaN if a non-finite term was added.
    pub fn value(&self) -> Dd {
        if self.nonfinite {
            return Dd::new(f64::NAN, 0.0);
        }
        let mut c = self.chunk;
        carry(&mut c);
        let neg = c[CHUNKS - 1] < 0;
        if neg {
            for v in c.iter_mut() {
                *v = -*v;
            }
            carry(&mut c);
        }
        let Some(top) = c.iter().rposition(|&v| v != 0) else {
            return Dd::ZERO;
        };
        let mut total = Dd::ZERO;
        for (i, &v) in c
            .iter()
            .enumerate()
            .take(top + 1)
            .skip(top.saturating_sub(4))
        {
            let k = 32 * i as i32 - 1074;
            // the chunk has at most 32 bits: (v as f64) is exact, and so is
            // the scaling while the power of two is a double
            let term = if k <= 1023 {
                v as f64 * pow2(k)
            } else {
                v as f64 * pow2(1023) * pow2(k - 1023)
            };
            total += Dd::from(term);
        }
        if neg {
            -total
        } else {
            total
        }
    }

    /// The normalised chunks that are not zero, `(index, value)`: a
    /// portable form of the exact sum (see [`ExactSum::from_chunks`]).
    pub fn chunks(&self) -> Vec<(usize, i64)> {
        let mut s = self.clone();
        s.normalize();
        s.chunk
            .iter()
            .enumerate()
            .filter(|&(_, &v)| v != 0)
            .map(|(c, &v)| (c, v))
            .collect()
    }

    /// Whether a non-finite term was added.
    pub fn is_nonfinite(&self) -> bool {
        self.nonfinite
    }

    /// The exact sum written by [`ExactSum::chunks`]; `None` if an index is
    /// out of range or a value could not come from a normalised sum.
    pub fn from_chunks(chunks: &[(usize, i64)]) -> Option<Self> {
        let mut s = ExactSum::new();
        for &(c, v) in chunks {
            let ok = c < CHUNKS && (c == CHUNKS - 1 || (0..1i64 << 32).contains(&v));
            if !ok {
                return None;
            }
            s.chunk[c] = v;
        }
        Some(s)
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use num_traits::ToPrimitive;

    fn lcg(s: &mut u64) -> u64 {
        *s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *s
    }

    /// Terms of every sign and of magnitudes from 2^-1074 to 2^1000.
    fn terms(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                let r = lcg(&mut s);
                let e = (r % 2070) as i32 - 1074;
                let m = 1.0 + (lcg(&mut s) >> 11) as f64 / (1u64 << 53) as f64;
                let v = if e < -1022 {
                    f64::from_bits(lcg(&mut s) & ((1u64 << 52) - 1))
                } else {
                    m * pow2(e.min(1000))
                };
                if r & (1 << 40) == 0 {
                    v
                } else {
                    -v
                }
            })
            .collect()
    }

    fn exact_rational(t: &[f64]) -> BigRational {
        t.iter()
            .map(|&x| {
                BigRational::from_float(x)
                    .unwrap_or_else(|| BigRational::from_integer(BigInt::from(0)))
            })
            .fold(BigRational::from_integer(BigInt::from(0)), |a, b| a + b)
    }

    #[test]
    fn the_sum_is_exact_and_order_free() {
        for seed in 1..6 {
            let t = terms(400, seed);
            let mut a = ExactSum::new();
            t.iter().for_each(|&x| a.add(x));
            let mut b = ExactSum::new();
            t.iter().rev().for_each(|&x| b.add(x));
            assert_eq!(a.chunks(), b.chunks());
            // against exact rational arithmetic: the double-double is the
            // exact sum to about 2^-104 relative
            let want = exact_rational(&t);
            let got = a.value();
            let back = BigRational::from_float(got.hi).unwrap_or_default()
                + BigRational::from_float(got.lo).unwrap_or_default();
            let err = ((back - want.clone()) / want).to_f64().unwrap_or(1.0).abs();
            assert!(err < 1e-30, "seed {seed}: {err:e}");
        }
    }

    #[test]
    fn merging_any_split_gives_the_same_bits() {
        let t = terms(1000, 9);
        let mut whole = ExactSum::new();
        t.iter().for_each(|&x| whole.add(x));
        for cut in [0, 1, 17, 500, 999, 1000] {
            let (mut a, mut b) = (ExactSum::new(), ExactSum::new());
            t[..cut].iter().for_each(|&x| a.add(x));
            t[cut..].iter().for_each(|&x| b.add(x));
            let mut ab = a.clone();
            ab.merge(&b);
            b.merge(&a);
            assert_eq!(ab.chunks(), whole.chunks());
            assert_eq!(b.value(), whole.value());
        }
    }

    #[test]
    fn cancellation_to_zero_and_tiny_values() {
        let mut s = ExactSum::new();
        for x in [1e300, 1.0, -1e300, 5e-324, -1.0] {
            s.add(x);
        }
        assert_eq!(s.value().to_f64(), 5e-324);
        s.add(-5e-324);
        assert_eq!(s.value(), Dd::ZERO);
        assert!(s.chunks().is_empty());
        // 0.1 ten times and -1: the exact residual of the rounded terms
        let mut s = ExactSum::new();
        (0..10).for_each(|_| s.add(0.1));
        s.add(-1.0);
        let want = BigRational::from_float(0.1).unwrap_or_default()
            * BigRational::from_integer(BigInt::from(10))
            - BigRational::from_integer(BigInt::from(1));
        assert_eq!(s.value().to_f64(), want.to_f64().unwrap_or(0.0));
        assert!(s.value().to_f64() > 0.0);
    }

    #[test]
    fn chunks_round_trip_and_bad_chunks() {
        let t = terms(50, 3);
        let mut a = ExactSum::new();
        t.iter().for_each(|&x| a.add(x));
        let b = ExactSum::from_chunks(&a.chunks()).unwrap_or_default();
        assert_eq!(a.value(), b.value());
        assert!(ExactSum::from_chunks(&[(CHUNKS, 1)]).is_none());
        assert!(ExactSum::from_chunks(&[(3, -1)]).is_none());
        let mut n = ExactSum::new();
        n.add(f64::NAN);
        assert!(n.value().hi.is_nan() && n.is_nonfinite());
    }
}
