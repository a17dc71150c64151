//! Double-double arithmetic: an unevaluated sum `hi + lo` with `|lo| <= ulp(hi)/2`.
//!
//! The error-free transformations are Knuth's `two_sum` and the FMA-based
//! `two_prod`; the operations follow Dekker / Bailey's QD library (relative
//! error about `2^-104` for add, mul and div).

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// Error-free sum: returns `(s, e)` with `s = fl(a + b)` and `a + b = s + e` exactly.
#[inline(always)]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Error-free sum for `|a| >= |b|` (Dekker's fast two-sum).
#[inline(always)]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Error-free product: returns `(p, e)` with `p = fl(a b)` and `a b = p + e` exactly
/// (barring underflow and overflow, `|a|, |b| < 2^996`).
///
/// Uses one fused multiply-add where the target has it in hardware, and
/// Dekker's product with Veltkamp splitting otherwise (a software `fma` call
/// would be ten times slower than either).
#[inline(always)]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    #[cfg(target_feature = "fma")]
    {
        (p, a.mul_add(b, -p))
    }
    #[cfg(not(target_feature = "fma"))]
    {
        let (ah, al) = split(a);
        let (bh, bl) = split(b);
        let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
        (p, e)
    }
}

/// Veltkamp split: `a = hi + lo` with `hi` holding the leading 26 bits.
#[inline(always)]
pub fn split(a: f64) -> (f64, f64) {
    split_bits::<27>(a)
}

/// Veltkamp split with factor `2^S + 1`: `hi` keeps `53 - S` significant bits,
/// `lo = a - hi` exactly. Used to make `k * hi` exact for integers `k < 2^S`.
#[inline(always)]
pub fn split_bits<const S: u32>(a: f64) -> (f64, f64) {
    let factor = ((1u64 << S) + 1) as f64;
    let c = factor * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `floor(x)` for `|x| < 2^51`, branch-free so that loops over it vectorise
/// with plain SSE2 (where `f64::floor` may be a library call).
///
/// Outside that range the result is `x` rounded to an integer, which is
/// `floor(x)` anyway for `|x| >= 2^52`; callers keep their arguments far
/// inside the range.
#[inline(always)]
pub fn floor_small(x: f64) -> f64 {
    const MAGIC: f64 = 6755399441055744.0; // 1.5 * 2^52: adding it rounds to an integer
    let r = (x + MAGIC) - MAGIC;
    // r is x rounded to nearest; step down when it rounded up.
    r - if r > x { 1.0 } else { 0.0 }
}

/// An integer `n` with `x - 1 <= n <= x` for `|x| < 2^51`: `floor(x)`,
/// except that for an integer `x` it may return `x - 1` (round-half-even of
/// `x - 1/2`). Three flops and no comparison, so loops over it vectorise.
///
/// Good for period reductions where either representative is fine: for an
/// integer `x`, `x - round_down_half(x)` is `0` or `1`, both exact.
#[inline(always)]
pub fn round_down_half(x: f64) -> f64 {
    const MAGIC: f64 = 6755399441055744.0; // 1.5 * 2^52
    ((x - 0.5) + MAGIC) - MAGIC
}

/// `floor(x)` for any `x`: [`floor_small`] inside `|x| < 2^51` (no library
/// call on targets without SSE4.1), `f64::floor` outside.
#[inline(always)]
pub fn floor_fast(x: f64) -> f64 {
    if x.abs() < 2251799813685248.0 {
        floor_small(x)
    } else {
        x.floor()
    }
}

/// A double-double number `hi + lo`.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct Dd {
    /// Leading part (the value rounded to `f64`).
    pub hi: f64,
    /// Trailing part, `|lo| <= ulp(hi) / 2`.
    pub lo: f64,
}

impl Dd {
    /// Zero.
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    /// One.
    pub const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };

    /// Build from a pair, normalising it.
    #[inline]
    pub fn new(hi: f64, lo: f64) -> Self {
        let (hi, lo) = two_sum(hi, lo);
        Dd { hi, lo }
    }

    /// The nearest `f64`.
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// Exact product of two doubles.
    #[inline]
    pub fn mul_f64(a: f64, b: f64) -> Self {
        let (hi, lo) = two_prod(a, b);
        Dd { hi, lo }
    }

    /// Square root (one Newton step on the `f64` root; about 104 bits).
    pub fn sqrt(self) -> Self {
        if self.hi <= 0.0 {
            return Dd::new(self.hi.max(0.0).sqrt(), 0.0);
        }
        let x = self.hi.sqrt();
        let x2 = Dd::mul_f64(x, x);
        let r = (self - x2).hi / (2.0 * x);
        Dd::new(x, r)
    }

    /// Absolute value.
    #[inline]
    pub fn abs(self) -> Self {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }

    /// Largest integer not above `self`, as a double-double.
    #[allow(clippy::float_cmp)] // testing whether hi is an integer
    pub fn floor(self) -> Self {
        let f = floor_fast(self.hi);
        if f == self.hi {
            // hi is an integer: the fraction is in lo.
            Dd::new(f, floor_fast(self.lo))
        } else {
            Dd { hi: f, lo: 0.0 }
        }
    }

    /// `self` multiplied by an `f64`.
    #[inline]
    pub fn scale(self, b: f64) -> Self {
        let (p, e) = two_prod(self.hi, b);
        let (hi, lo) = quick_two_sum(p, e + self.lo * b);
        Dd { hi, lo }
    }

    /// `self` plus an `f64`.
    #[inline]
    pub fn add_f64(self, b: f64) -> Self {
        let (s, e) = two_sum(self.hi, b);
        let (hi, lo) = quick_two_sum(s, e + self.lo);
        Dd { hi, lo }
    }
}

impl From<f64> for Dd {
    #[inline]
    fn from(x: f64) -> Self {
        Dd { hi: x, lo: 0.0 }
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    /// Accurate (IEEE-style) double-double addition.
    #[inline]
    fn add(self, b: Dd) -> Dd {
        let (s1, s2) = two_sum(self.hi, b.hi);
        let (t1, t2) = two_sum(self.lo, b.lo);
        let (s1, s2) = quick_two_sum(s1, s2 + t1);
        let (hi, lo) = quick_two_sum(s1, s2 + t2);
        Dd { hi, lo }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, b: Dd) -> Dd {
        let q1 = self.hi / b.hi;
        let r = self - b.scale(q1);
        let q2 = r.hi / b.hi;
        let r = r - b.scale(q2);
        let q3 = r.hi / b.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo }.add_f64(q3)
    }
}

impl AddAssign for Dd {
    #[inline]
    fn add_assign(&mut self, b: Dd) {
        *self = *self + b;
    }
}

impl SubAssign for Dd {
    #[inline]
    fn sub_assign(&mut self, b: Dd) {
        *self = *self - b;
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use proptest::prelude::*;

    fn exact(x: f64) -> BigRational {
        BigRational::from_float(x).unwrap()
    }

    fn exact_dd(x: Dd) -> BigRational {
        exact(x.hi) + exact(x.lo)
    }

    fn rel_err(got: Dd, want: &BigRational) -> f64 {
        use num_traits::ToPrimitive;
        let diff = (exact_dd(got) - want).to_f64().unwrap().abs();
        diff / want.to_f64().unwrap().abs().max(1e-300)
    }

    #[test]
    fn floor_small_matches_floor() {
        for &x in &[
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            2.5,
            -2.5,
            1e15 + 0.5,
            -3.0000001,
            0.999999999,
        ] {
            assert_eq!(floor_small(x), x.floor(), "x = {x}");
        }
    }

    proptest! {
        #[test]
        fn round_down_half_prop(x in -1e14f64..1e14, k in -1000i32..1000) {
            let n = round_down_half(x);
            prop_assert!(n <= x && x - n <= 1.0 && n.fract() == 0.0);
            let xi = f64::from(k);
            let ni = round_down_half(xi);
            prop_assert!(ni == xi || ni == xi - 1.0);
        }

        #[test]
        fn floor_small_prop(x in -1e14f64..1e14) {
            prop_assert_eq!(floor_small(x), x.floor());
        }

        #[test]
        fn two_prod_is_exact(a in -1e10f64..1e10, b in -1e10f64..1e10) {
            let (p, e) = two_prod(a, b);
            prop_assert_eq!(exact(p) + exact(e), exact(a) * exact(b));
        }

        #[test]
        fn two_sum_is_exact(a in -1e10f64..1e10, b in -1e10f64..1e10) {
            let (s, e) = two_sum(a, b);
            prop_assert_eq!(exact(s) + exact(e), exact(a) + exact(b));
        }

        #[test]
        fn dd_ops_are_accurate(a in 0.1f64..1e6, b in 0.1f64..1e6, c in -1e-10f64..1e-10) {
            let x = Dd::new(a, a * c * 1e-7);
            let y = Dd::new(b, b * c * 3e-8);
            let (ex, ey) = (exact_dd(x), exact_dd(y));
            prop_assert!(rel_err(x + y, &(ex.clone() + ey.clone())) < 1e-31);
            prop_assert!(rel_err(x * y, &(ex.clone() * ey.clone())) < 1e-31);
            prop_assert!(rel_err(x / y, &(ex.clone() / ey.clone())) < 1e-31);
        }
    }

    #[test]
    fn sqrt_two() {
        let r = Dd::from(2.0).sqrt();
        let sq = exact_dd(r) * exact_dd(r);
        let two = BigRational::from_integer(BigInt::from(2));
        use num_traits::ToPrimitive;
        assert!((sq - two).to_f64().unwrap().abs() < 1e-31);
    }

    #[test]
    fn floor_dd() {
        assert_eq!(Dd::new(3.0, -1e-20).floor(), Dd::from(2.0));
        assert_eq!(Dd::new(3.0, 1e-20).floor(), Dd::from(3.0));
        assert_eq!(Dd::from(-2.5).floor(), Dd::from(-3.0));
    }
}
