//! Run-time instruction-set dispatch.
//!
//! The default `x86_64` target has SSE2 only: no fused multiply-add, no
//! 256-bit vectors. [`dispatch`] runs a [`Kernel`] compiled a second time for
//! x86-64-v3 (AVX2 + FMA) when the CPU has it, and as plain code otherwise,
//! without any `unsafe` in this workspace (the check and the
//! `target_feature` call live in the `pulp` crate, which faer also uses).
//!
//! Only code *inlined* into [`Kernel::run`] benefits: mark hot helpers
//! `#[inline(always)]`. Inside it, use [`two_prod_fused`] instead of
//! [`two_prod`](crate::two_prod) to get a one-instruction exact product.
//!
//! Results may differ in the last bits between the two code paths (the
//! compiler may vectorise a reduction differently); they never differ
//! between runs or thread counts on one machine.
//!
//! ```
//! use ldc_core::simd::{dispatch, Kernel};
//! struct Dot<'a>(&'a [f64], &'a [f64]);
//! impl Kernel for Dot<'_> {
//!     type Output = f64;
//!     #[inline(always)]
//!     fn run(self) -> f64 {
//!         self.0.iter().zip(self.1).map(|(a, b)| a * b).sum()
//!     }
//! }
//! assert_eq!(dispatch(Dot(&[1.0, 2.0], &[3.0, 4.0])), 11.0);
//! ```

/// A piece of work to run under [`dispatch`].
///
/// Implement it on a small struct holding the inputs and mark `run`
/// `#[inline(always)]`: that is what makes the compiler generate the body
/// again for the wider instruction set (a closure would stay a separate,
/// baseline-compiled function).
pub trait Kernel {
    /// What the work returns.
    type Output;
    /// Does the work. Mark the implementation `#[inline(always)]`.
    fn run(self) -> Self::Output;
    /// Does the work where fused multiply-add is fast (the x86-64-v3 path):
    /// override it to call a variant that uses [`two_prod_fused`]. The
    /// default calls [`Kernel::run`].
    #[inline(always)]
    fn run_fma(self) -> Self::Output
    where
        Self: Sized,
    {
        self.run()
    }
}

/// Runs `k` compiled for the best instruction set this CPU offers
/// (x86-64-v3 if present; baseline otherwise; the native set on other
/// architectures).
#[inline(always)]
pub fn dispatch<K: Kernel>(k: K) -> K::Output {
    struct Op<K>(K);
    impl<K: Kernel> pulp::WithSimd for Op<K> {
        type Output = K::Output;
        #[inline(always)]
        fn with_simd<S: pulp::Simd>(self, _simd: S) -> K::Output {
            if is_fma::<S>() {
                self.0.run_fma()
            } else {
                self.0.run()
            }
        }
    }
    pulp::Arch::new().dispatch(Op(k))
}

/// Whether the instruction set `S` has fused multiply-add (known at
/// compile time: the comparison folds away).
#[inline(always)]
fn is_fma<S: pulp::Simd>() -> bool {
    use std::any::TypeId;
    #[cfg(target_arch = "x86_64")]
    {
        TypeId::of::<S>() == TypeId::of::<pulp::x86::V3>()
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = TypeId::of::<S>;
        cfg!(any(target_feature = "fma", target_arch = "aarch64"))
    }
}

/// Whether [`dispatch`] runs the x86-64-v3 (AVX2 + FMA) path on this CPU.
pub fn has_fma() -> bool {
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    {
        std::is_x86_feature_detected!("fma") && std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
    {
        cfg!(target_feature = "fma")
    }
}

/// Error-free product `a * b = p + e` by one fused multiply-add.
///
/// Always exact (`f64::mul_add` is fused by definition), but fast only where
/// the code is compiled with FMA: inside [`dispatch`] on a v3 CPU. Elsewhere
/// `mul_add` becomes a slow library call; use [`two_prod`](crate::two_prod).
#[inline(always)]
pub fn two_prod_fused(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp)] // exact results are the point of these tests
    use super::*;

    #[test]
    fn fused_product_is_exact_and_matches_dekker() {
        // (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60: the last term is the error.
        let a = 1.0 + 2f64.powi(-30);
        let (p, e) = dispatch(Prod(a, a));
        assert_eq!(p, 1.0 + 2f64.powi(-29));
        assert_eq!(e, 2f64.powi(-60));
        let mut x = 0.1f64;
        for _ in 0..1000 {
            x = (x * 3.7 + 0.123).fract() + 1e-3;
            let y = 1.0 / (x + 0.37);
            let f = dispatch(Prod(x, y));
            assert_eq!(f, crate::two_prod(x, y));
        }
    }

    struct Which;
    impl Kernel for Which {
        type Output = bool;
        #[inline(always)]
        fn run(self) -> bool {
            false
        }
        #[inline(always)]
        fn run_fma(self) -> bool {
            true
        }
    }

    #[test]
    fn the_fma_variant_runs_exactly_where_the_cpu_has_fma() {
        assert_eq!(dispatch(Which), has_fma());
    }

    struct Prod(f64, f64);
    impl Kernel for Prod {
        type Output = (f64, f64);
        #[inline(always)]
        fn run(self) -> (f64, f64) {
            two_prod_fused(self.0, self.1)
        }
    }
}
