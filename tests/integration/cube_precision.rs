//! Cube-curve positions against the exact fixed-point fold of
//! [`ldc_tests::reference::fold_reference`] (2^-256 resolution), computed
//! with big integers from the very `f64` inputs the curve gets.
#![allow(clippy::float_cmp)] // exact comparisons check bitwise reproducibility

use ldc_tests::reference::fold_reference;
use ldcurves::cube::{Boundary, CubeCurve, Direction};
use nalgebra::SVector;

/// The reference position at `s = n * ds` of the curve from `x0` along `a`.
fn reference<const D: usize>(
    a: &SVector<f64, D>,
    x0: &SVector<f64, D>,
    rules: &[Boundary; D],
    n: u64,
    ds: f64,
) -> [f64; D] {
    let reflect = rules.map(|r| r == Boundary::Reflect);
    let p = fold_reference(a.as_slice(), x0.as_slice(), &reflect, n, ds);
    std::array::from_fn(|i| p[i])
}

fn wrap_dist(x: f64, y: f64, rule: Boundary) -> f64 {
    let d = (x - y).abs();
    match rule {
        Boundary::Wrap => d.min(1.0 - d),
        Boundary::Reflect => d,
    }
}

fn check_dim<const D: usize>(dir: Direction<D>, rules: [Boundary; D], x0: SVector<f64, D>) -> f64 {
    let c = CubeCurve::new(dir, rules).unwrap().with_start(x0).unwrap();
    let mut worst: f64 = 0.0;
    // s = n * ds for several magnitudes; include s = 1e6 and 1e9 (+ fractions).
    let cases: [(u64, f64); 8] = [
        (1, 0.37),
        (1000, 0.01),
        (1_000_000, 1.0),
        (1_000_000_003, 0.001),
        (123_456_789, 1.0),
        (1_000_000_000, 1.0),
        (7, 1.234_567_891_234e8),
        (999_999_937, 1.000_000_1),
    ];
    // A run of samples from n on crosses block boundaries and every table
    // offset of the sample loop.
    const RUN: usize = 150;
    for &(n, ds) in &cases {
        let s = n as f64 * ds;
        let mut buf = [SVector::<f64, D>::zeros(); RUN];
        c.fill_samples(ds, n, &mut buf).unwrap();
        for (j, x) in buf.iter().enumerate() {
            let m = n + j as u64;
            let sj = m as f64 * ds;
            let want = reference(c.direction().vector(), &x0, &rules, m, ds);
            let tol = 1e-15 + 1e-24 * sj; // the tolerance the design promises, far below 1e-9 @ 1e6, 1e-6 @ 1e9
            for i in 0..D {
                let e_fill = wrap_dist(x[i], want[i], rules[i]);
                assert!(
                    e_fill <= tol,
                    "fill_samples axis {i} at s = {m} * {ds}: error {e_fill:e} > {tol:e}"
                );
                worst = worst.max(e_fill);
            }
        }
        // position(s) is evaluated at the rounded s; compare with the
        // reference at that s when n*ds is not exact in f64.
        let exact_s = (n as f64 * ds) as u128 as f64 == s && (s / ds) as u64 == n;
        if exact_s {
            let want = reference(c.direction().vector(), &x0, &rules, n, ds);
            let p = c.position(s);
            let tol = 1e-15 + 1e-24 * s;
            for i in 0..D {
                let e_pos = wrap_dist(p[i], want[i], rules[i]);
                assert!(
                    e_pos <= tol,
                    "position axis {i} at s = {s}: error {e_pos:e}"
                );
            }
        }
    }
    worst
}

#[test]
fn positions_match_exact_reference() {
    use Boundary::*;
    let w2 = check_dim(
        Direction::<2>::golden(),
        [Wrap, Wrap],
        SVector::from([0.0, 0.0]),
    );
    let r2 = check_dim(
        Direction::<2>::golden(),
        [Wrap, Reflect],
        SVector::from([0.3, 0.7]),
    );
    let c3 = check_dim(
        Direction::<3>::golden(),
        [Reflect; 3],
        SVector::from([0.1, 0.9, 0.5]),
    );
    let s8 = check_dim(
        Direction::<8>::sqrt_primes(),
        [Wrap, Reflect, Wrap, Reflect, Wrap, Reflect, Wrap, Reflect],
        SVector::from([0.5; 8]),
    );
    let neg = check_dim(
        Direction::<3>::from_slice(&[-0.3, 0.77, -1.9]).unwrap(),
        [Reflect, Wrap, Reflect],
        SVector::from([1.0, 0.0, 0.25]),
    );
    for w in [w2, r2, c3, s8, neg] {
        assert!(w < 1e-14, "worst error {w:e}");
    }
}

/// A plain f64 evaluation (`frac(x0 + s*u)`) does drift: this shows the
/// reference is sharp enough to tell the difference, so the test above can fail.
#[test]
fn naive_evaluation_is_visibly_worse() {
    let dir = Direction::<2>::golden();
    let u = dir.unit();
    let n = 1_000_000_003u64;
    let ds = 0.001;
    let want = reference(dir.vector(), &SVector::zeros(), &[Boundary::Wrap; 2], n, ds);
    let s = n as f64 * ds;
    let naive = (s * u[1]).rem_euclid(1.0);
    assert!(
        (naive - want[1]).abs() > 1e-12,
        "naive error {:e}",
        (naive - want[1]).abs()
    );
}

#[test]
fn pythagorean_direction_is_exact_rational() {
    // Direction (3, 4): unit vector (3/5, 4/5) exactly; s = 5e8 gives y = (3e8, 4e8) + x0.
    let c = CubeCurve::new(
        Direction::<2>::from_slice(&[3.0, 4.0]).unwrap(),
        [Boundary::Wrap; 2],
    )
    .unwrap()
    .with_start(SVector::from([0.125, 0.375]))
    .unwrap();
    let p = c.position(5e8 + 0.5); // + (0.3, 0.4)
    assert!(
        (p[0] - 0.425).abs() < 1e-15 && (p[1] - 0.775).abs() < 1e-15,
        "{p:?}"
    );
}
