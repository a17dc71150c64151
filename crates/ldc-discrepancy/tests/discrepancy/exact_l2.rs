//! The L2 family against exact rational arithmetic (integer numerators over
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]
//! per-axis common denominators, combined in `BigRational`), on Halton sets.

use crate::common;

use ldc_core::Par;
use ldc_discrepancy::{l2_discrepancy, l2_discrepancy_with, L2Kind, L2Method, PointSet};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};

fn big(x: i128) -> BigRational {
    BigRational::from_integer(BigInt::from(x))
}

/// Exact `D^2` for Halton points given by integer numerators over `den`.
fn exact(num: &[Vec<u64>], den: &[u64], kind: L2Kind) -> f64 {
    let n = num.len();
    let d = den.len();
    // Per-axis pair factor numerator and its denominator (as an integer).
    let pair = |k: usize, a: i128, b: i128| -> (i128, i128) {
        let bb = den[k] as i128;
        let t = (a - b).abs();
        let (ea, eb) = ((2 * a - bb).abs(), (2 * b - bb).abs());
        match kind {
            L2Kind::L2Star => (bb - a.max(b), bb),
            L2Kind::Centered => (4 * bb + ea + eb - 2 * t, 4 * bb),
            L2Kind::WrapAround => (3 * bb * bb - 2 * t * bb + 2 * t * t, 2 * bb * bb),
            L2Kind::Mixture => (
                15 * bb * bb - (ea + eb) * bb - 6 * t * bb + 4 * t * t,
                8 * bb * bb,
            ),
            _ => unreachable!("the new kernels: qmc_kernels.rs"),
        }
    };
    let single = |k: usize, a: i128| -> (i128, i128) {
        let bb = den[k] as i128;
        let e = (2 * a - bb).abs();
        match kind {
            L2Kind::L2Star => (bb * bb - a * a, bb * bb),
            L2Kind::Centered => (8 * bb * bb + 2 * e * bb - e * e, 8 * bb * bb),
            L2Kind::WrapAround => (0, 1),
            L2Kind::Mixture => (80 * bb * bb - 6 * e * bb - 3 * e * e, 48 * bb * bb),
            _ => unreachable!("the new kernels: qmc_kernels.rs"),
        }
    };
    let mut s2: i128 = 0;
    let mut den2: i128 = 1;
    for k in 0..d {
        den2 = den2.checked_mul(pair(k, 0, 0).1).unwrap();
    }
    for i in 0..n {
        for j in 0..n {
            let mut p: i128 = 1;
            for k in 0..d {
                p = p
                    .checked_mul(pair(k, num[i][k] as i128, num[j][k] as i128).0)
                    .unwrap();
            }
            s2 = s2.checked_add(p).unwrap();
        }
    }
    let mut s1: i128 = 0;
    let mut den1: i128 = 1;
    for k in 0..d {
        den1 = den1.checked_mul(single(k, 0).1).unwrap();
    }
    for row in num {
        let mut p: i128 = 1;
        for k in 0..d {
            p = p.checked_mul(single(k, row[k] as i128).0).unwrap();
        }
        s1 = s1.checked_add(p).unwrap();
    }
    let nn = big(n as i128);
    let pow = |a: i128, b: i128| {
        let mut r = BigRational::one();
        for _ in 0..d {
            r *= BigRational::new(BigInt::from(a), BigInt::from(b));
        }
        r
    };
    let s1 = big(s1) / big(den1);
    let s2 = big(s2) / big(den2);
    let (c, a) = match kind {
        L2Kind::L2Star => (
            pow(1, 3),
            BigRational::new(BigInt::from(2), BigInt::from(1)) * pow(1, 2),
        ),
        L2Kind::Centered => (pow(13, 12), big(2)),
        L2Kind::WrapAround => (-pow(4, 3), BigRational::zero()),
        L2Kind::Mixture => (pow(19, 12), big(2)),
        _ => unreachable!("the new kernels: qmc_kernels.rs"),
    };
    let v = c - a * s1 / nn.clone() + s2 / (nn.clone() * nn);
    v.to_f64().unwrap()
}

const KINDS: [L2Kind; 4] = [
    L2Kind::L2Star,
    L2Kind::Centered,
    L2Kind::WrapAround,
    L2Kind::Mixture,
];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn halton_2d_1000_exact_and_reference_values() {
    let (num, den, flat) = common::halton(1000, 2);
    let p = PointSet::new(flat, 2).unwrap();
    for kind in KINDS {
        let e = exact(&num, &den, kind);
        for par in [Par::Seq, Par::threads_n(2)] {
            for method in [L2Method::Auto, L2Method::DoubleSum] {
                let v = l2_discrepancy_with(&p, kind, par, method).unwrap();
                // The requirement: 1e-10 relative against exact arithmetic.
                // (Exactness is against the doubles actually stored; Halton
                // coordinates like 1/3 are rounded, but we compare exact
                // values of the *rational* points, which differ from the
                // doubles by ~1e-16 relative per coordinate, amplified at most
                // ~1e5 by the cancellation: far below 1e-10.)
                assert!(
                    rel(v.squared(), e) < 1e-10,
                    "{kind:?} {} vs {e}",
                    v.squared()
                );
            }
        }
    }
    // Reference values of docs/MATH.md section 2.2 (scipy's definitions, exact arithmetic).
    let v = |k| l2_discrepancy(&p, k, Par::Seq).unwrap().scipy();
    assert!(rel(v(L2Kind::L2Star), 0.0016798845829882761) < 1e-10);
    assert!(rel(v(L2Kind::Centered), 6.469671968759158e-06) < 1e-10);
    assert!(rel(v(L2Kind::WrapAround), 3.216455557154821e-06) < 1e-10);
    assert!(rel(v(L2Kind::Mixture), 6.200325027427763e-06) < 1e-10);
}

#[test]
fn halton_5d_1000_exact() {
    let (num, den, flat) = common::halton(1000, 5);
    let p = PointSet::new(flat, 5).unwrap();
    let e = exact(&num, &den, L2Kind::L2Star);
    let v = l2_discrepancy(&p, L2Kind::L2Star, Par::threads_n(2)).unwrap();
    assert!(rel(v.squared(), e) < 1e-10);
    assert!(rel(v.root(), 0.0023127408415878187) < 1e-10);
}

#[test]
fn halton_3d_exact_all_kinds() {
    let (num, den, flat) = common::halton(400, 3);
    let p = PointSet::new(flat, 3).unwrap();
    for kind in KINDS {
        let e = exact(&num, &den, kind);
        let v = l2_discrepancy(&p, kind, Par::Seq).unwrap();
        assert!(rel(v.squared(), e) < 1e-10, "{kind:?}");
    }
}
