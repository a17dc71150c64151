//! Every L2 kernel, with and without weights, against exact rational
//! arithmetic (docs/qmc.md): the classical values against the published
//! closed forms (Warnock; Hickernell 1998; Zhou, Fang and Ning 2013;
//! Morokoff and Caflisch 1994; the periodic `P_alpha` of lattice rules),
//! and the weighted ones against the definition as a sum over all
//! projections `u` (`2^d` terms), whose one-dimensional ingredients are
//! checked against the closed forms by the unit-weight case.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ldc_core::Par;
use ldc_discrepancy::{l2_evaluate, DiscrepancyError, L2Kind, L2Method, PointSet, Weights};
use num_bigint::BigInt;
use num_rational::BigRational as Q;
use num_traits::{One, Signed, ToPrimitive, Zero};

pub const KINDS: [L2Kind; 9] = [
    L2Kind::L2Star,
    L2Kind::Centered,
    L2Kind::WrapAround,
    L2Kind::Mixture,
    L2Kind::Unanchored,
    L2Kind::Symmetric,
    L2Kind::Periodic(2),
    L2Kind::Periodic(4),
    L2Kind::Periodic(6),
];

fn q(a: i64, b: i64) -> Q {
    Q::new(BigInt::from(a), BigInt::from(b))
}

fn f(x: f64) -> Q {
    Q::from_float(x).unwrap()
}

fn pow(x: &Q, k: usize) -> Q {
    (0..k).fold(Q::one(), |p, _| p * x)
}

/// The Bernoulli polynomials `B_2`, `B_4`, `B_6` (their standard monomial forms).
fn bernoulli(alpha: u8, t: &Q) -> Q {
    let p = |k| pow(t, k);
    match alpha {
        2 => p(2) - p(1) + q(1, 6),
        4 => p(4) - p(3) * q(2, 1) + p(2) - q(1, 30),
        6 => p(6) - p(5) * q(3, 1) + p(4) * q(5, 2) - p(2) * q(1, 2) + q(1, 42),
        _ => unreachable!(),
    }
}

/// `(-1)^(alpha/2+1) (2 pi)^alpha / alpha!`, rounded to a double and then
/// taken exactly (a dyadic rational keeps the reference fast; the rounding,
/// 1e-16 relative, is far below the tolerance).
fn periodic_scale(alpha: u8) -> Q {
    let a = i32::from(alpha);
    let fact: f64 = (1..=a).map(f64::from).product();
    let v = (2.0 * std::f64::consts::PI).powi(a) / fact;
    f(if (alpha / 2).is_multiple_of(2) { -v } else { v })
}

/// The fractional part of a rational.
fn frac(x: &Q) -> Q {
    x - x.floor()
}

fn max(a: &Q, b: &Q) -> Q {
    if a > b {
        a.clone()
    } else {
        b.clone()
    }
}

fn min(a: &Q, b: &Q) -> Q {
    if a < b {
        a.clone()
    } else {
        b.clone()
    }
}

/// The published closed form of the classical kernel.
fn classical(kind: L2Kind, pts: &[Vec<Q>]) -> Q {
    let (n, d) = (pts.len(), pts[0].len());
    let nn = q(n as i64, 1);
    let h = q(1, 2);
    let z = |x: &Q| (x - &h).abs();
    let sum1 = |g: &dyn Fn(&Q) -> Q| -> Q {
        pts.iter()
            .map(|p| p.iter().map(g).fold(Q::one(), |a, b| a * b))
            .fold(Q::zero(), |a, b| a + b)
    };
    let sum2 = |g: &dyn Fn(&Q, &Q) -> Q| -> Q {
        let mut s = Q::zero();
        for a in pts {
            for b in pts {
                s += a
                    .iter()
                    .zip(b)
                    .map(|(x, y)| g(x, y))
                    .fold(Q::one(), |p, v| p * v);
            }
        }
        s
    };
    let n2 = &nn * &nn;
    match kind {
        L2Kind::L2Star => {
            pow(&q(1, 3), d) - pow(&h, d) * q(2, 1) / &nn * sum1(&|x| Q::one() - x * x)
                + sum2(&|x, y| Q::one() - max(x, y)) / n2
        }
        L2Kind::Centered => {
            pow(&q(13, 12), d) - q(2, 1) / &nn * sum1(&|x| Q::one() + &h * z(x) - &h * z(x) * z(x))
                + sum2(&|x, y| Q::one() + &h * z(x) + &h * z(y) - &h * (x - y).abs()) / n2
        }
        L2Kind::WrapAround => {
            -pow(&q(4, 3), d)
                + sum2(&|x, y| {
                    let u = (x - y).abs();
                    q(3, 2) - &u * (Q::one() - &u)
                }) / n2
        }
        L2Kind::Mixture => {
            let qq = q(1, 4);
            pow(&q(19, 12), d) - q(2, 1) / &nn * sum1(&|x| q(5, 3) - &qq * z(x) - &qq * z(x) * z(x))
                + sum2(&|x, y| {
                    let u = (x - y).abs();
                    q(15, 8) - &qq * z(x) - &qq * z(y) - q(3, 4) * &u + &h * &u * &u
                }) / n2
        }
        // Morokoff and Caflisch (1994), the unanchored L2 discrepancy T_N
        L2Kind::Unanchored => {
            pow(&q(1, 12), d) - pow(&h, d) * q(2, 1) / &nn * sum1(&|x| x * (Q::one() - x))
                + sum2(&|x, y| min(x, y) * (Q::one() - max(x, y))) / n2
        }
        // Hickernell (1998), the symmetric L2 discrepancy (as DiceDesign writes it)
        L2Kind::Symmetric => {
            pow(&q(4, 3), d) - q(2, 1) / &nn * sum1(&|x| Q::one() + q(2, 1) * x - q(2, 1) * x * x)
                + pow(&q(2, 1), d) * sum2(&|x, y| Q::one() - (x - y).abs()) / n2
        }
        L2Kind::Periodic(a) => {
            let c = periodic_scale(a);
            -Q::one() + sum2(&|x, y| Q::one() + &c * bernoulli(a, &frac(&(x - y)))) / n2
        }
    }
}

/// The one-dimensional kernel `eta`, `p = int eta dy` and `c0 = int p`.
fn eta(kind: L2Kind, x: &Q, y: &Q) -> Q {
    let h = q(1, 2);
    let (zx, zy, u) = ((x - &h).abs(), (y - &h).abs(), (x - y).abs());
    match kind {
        L2Kind::L2Star => Q::one() - max(x, y),
        L2Kind::Centered => (zx + zy - u) * &h,
        L2Kind::WrapAround => &h - &u + &u * &u,
        L2Kind::Mixture => q(7, 8) - (zx + zy) * q(1, 4) - q(3, 4) * &u + &h * &u * &u,
        L2Kind::Unanchored => min(x, y) * (Q::one() - max(x, y)),
        L2Kind::Symmetric => Q::one() - q(2, 1) * u,
        L2Kind::Periodic(a) => periodic_scale(a) * bernoulli(a, &frac(&(x - y))),
    }
}

fn p(kind: L2Kind, x: &Q) -> Q {
    let h = q(1, 2);
    let z = (x - &h).abs();
    match kind {
        L2Kind::L2Star => (Q::one() - x * x) * &h,
        L2Kind::Centered => (&z - &z * &z) * &h,
        L2Kind::WrapAround => q(1, 3),
        L2Kind::Mixture => q(2, 3) - (&z + &z * &z) * q(1, 4),
        L2Kind::Unanchored => x * (Q::one() - x) * &h,
        L2Kind::Symmetric => q(2, 1) * x * (Q::one() - x),
        L2Kind::Periodic(_) => Q::zero(),
    }
}

fn c0(kind: L2Kind) -> Q {
    match kind {
        L2Kind::L2Star | L2Kind::WrapAround | L2Kind::Symmetric => q(1, 3),
        L2Kind::Centered | L2Kind::Unanchored => q(1, 12),
        L2Kind::Mixture => q(7, 12),
        L2Kind::Periodic(_) => Q::zero(),
    }
}

/// `sum_{u != {}} gamma_u D_u^2` over all `2^d - 1` projections, with
/// `gamma_u = Gamma_|u| prod_{k in u} gamma_k`.
fn by_projections(kind: L2Kind, pts: &[Vec<Q>], gamma: &[Q], order: &[Q]) -> Q {
    let (n, d) = (pts.len(), pts[0].len());
    let nn = q(n as i64, 1);
    let mut total = Q::zero();
    for mask in 1u32..(1 << d) {
        let u: Vec<usize> = (0..d).filter(|k| mask >> k & 1 == 1).collect();
        let w = u
            .iter()
            .fold(order[u.len() - 1].clone(), |a, &k| a * &gamma[k]);
        let c = pow(&c0(kind), u.len());
        let s1 = pts
            .iter()
            .map(|x| {
                u.iter()
                    .map(|&k| p(kind, &x[k]))
                    .fold(Q::one(), |a, b| a * b)
            })
            .fold(Q::zero(), |a, b| a + b);
        let mut s2 = Q::zero();
        for a in pts {
            for b in pts {
                s2 += u
                    .iter()
                    .map(|&k| eta(kind, &a[k], &b[k]))
                    .fold(Q::one(), |x, y| x * y);
            }
        }
        total += w * (c - q(2, 1) * s1 / &nn + s2 / (&nn * &nn));
    }
    total
}

/// `n` points on the grid `k / 1024` (exact doubles), with ties and 0, 1.
pub fn grid_points(n: usize, d: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    let mut v: Vec<f64> = (0..n * d)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) % 1025) as f64 / 1024.0
        })
        .collect();
    v[0] = 0.0;
    v[d] = 1.0;
    v[2 * d] = v[3 * d];
    v
}

fn rel(a: f64, b: &Q) -> f64 {
    let b = b.to_f64().unwrap();
    (a - b).abs() / b.abs()
}

/// The results have about 1e-15 relative error (double-double constants
/// and single terms, pair terms rounded once per factor, values ~1e-2 from
/// terms ~1): 1e-11 leaves room and still catches any wrong term (one
/// wrong pair among the 144 moves the value by more than 1e-4 relative).
const TOL: f64 = 1e-11;

#[test]
fn classical_kernels_match_the_published_formulas_in_rationals() {
    let d = 3;
    let x = grid_points(8, d, 5);
    let pts: Vec<Vec<Q>> = x
        .chunks(d)
        .map(|r| r.iter().map(|&v| f(v)).collect())
        .collect();
    let set = PointSet::new(x.clone(), d).unwrap();
    let ones = vec![Q::one(); d];
    for kind in KINDS {
        let want = classical(kind, &pts);
        // the table of eta, p, c0 reproduces the closed form: all projections
        // with unit weights, or (L2-star, L2) the full projection alone
        let mut top = vec![Q::zero(); d];
        top[d - 1] = Q::one();
        let order = if matches!(kind, L2Kind::L2Star | L2Kind::Unanchored) {
            top
        } else {
            ones.clone()
        };
        assert_eq!(by_projections(kind, &pts, &ones, &order), want, "{kind:?}");
        for method in [L2Method::Auto, L2Method::DoubleSum, L2Method::Exact] {
            let got = l2_evaluate(&set, kind, &Weights::Classical, method, Par::Seq).unwrap();
            assert!(
                rel(got.squared(), &want) < TOL,
                "{kind:?} {method:?}: {} vs {}",
                got.squared(),
                want.to_f64().unwrap()
            );
            assert!(got.squared() > 0.0);
        }
    }
}

#[test]
fn weighted_kernels_match_the_sum_over_projections_in_rationals() {
    let d = 3;
    let x = grid_points(6, d, 8);
    let pts: Vec<Vec<Q>> = x
        .chunks(d)
        .map(|r| r.iter().map(|&v| f(v)).collect())
        .collect();
    let set = PointSet::new(x.clone(), d).unwrap();
    let gamma = [0.5, 2.0, 0.75];
    let order = [1.0, 0.25, 1.5];
    let gq: Vec<Q> = gamma.iter().map(|&g| f(g)).collect();
    let oq: Vec<Q> = order.iter().map(|&g| f(g)).collect();
    for kind in KINDS {
        let product = by_projections(kind, &pts, &gq, &[Q::one(), Q::one(), Q::one()]);
        let pod = by_projections(kind, &pts, &gq, &oq);
        for method in [L2Method::Auto, L2Method::Exact] {
            let w = Weights::Product(gamma.to_vec());
            let got = l2_evaluate(&set, kind, &w, method, Par::Seq)
                .unwrap()
                .squared();
            assert!(
                rel(got, &product) < TOL,
                "{kind:?} product {method:?}: {got}"
            );
            let w = Weights::Pod {
                product: gamma.to_vec(),
                order: order.to_vec(),
            };
            let got = l2_evaluate(&set, kind, &w, method, Par::threads_n(2))
                .unwrap()
                .squared();
            assert!(rel(got, &pod) < TOL, "{kind:?} POD {method:?}: {got}");
        }
    }
}

#[test]
fn bad_weights_and_alpha_are_named() {
    let set = PointSet::new(grid_points(5, 2, 1), 2).unwrap();
    let msg = |w: Weights| {
        l2_evaluate(&set, L2Kind::Symmetric, &w, L2Method::Auto, Par::Seq)
            .unwrap_err()
            .to_string()
    };
    let m = msg(Weights::Product(vec![1.0, -0.5]));
    assert!(
        m.contains("weights") && m.contains("entry 1") && m.contains(">= 0"),
        "{m}"
    );
    let m = msg(Weights::Product(vec![f64::NAN, 1.0]));
    assert!(m.contains("entry 0") && m.contains("NaN"), "{m}");
    let m = msg(Weights::Product(vec![1.0]));
    assert!(m.contains("1 values") && m.contains("d = 2"), "{m}");
    let m = msg(Weights::Pod {
        product: vec![1.0, 1.0],
        order: vec![1.0, f64::INFINITY],
    });
    assert!(m.contains("order weights") && m.contains("entry 1"), "{m}");
    let e = L2Kind::periodic(3).unwrap_err();
    assert!(matches!(
        e,
        DiscrepancyError::InvalidParameter { name: "alpha", .. }
    ));
    assert!(e.to_string().contains("2, 4 or 6"));
    let e = l2_evaluate(
        &set,
        L2Kind::Periodic(5),
        &Weights::Classical,
        L2Method::Auto,
        Par::Seq,
    )
    .unwrap_err();
    assert!(e.to_string().contains("alpha"));
    let e = L2Kind::from_name("P3", None).unwrap_err().to_string();
    assert!(e.contains("method") && e.contains("\"S2\""), "{e}");
    assert_eq!(
        L2Kind::from_name("periodic", Some(4)).unwrap(),
        L2Kind::Periodic(4)
    );
    assert!(L2Kind::from_name("CD", Some(4)).is_err());
}
