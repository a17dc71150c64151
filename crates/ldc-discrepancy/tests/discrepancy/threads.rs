//! Results do not depend on the thread count, for every measure: each
//! result on 2 and 3 threads is compared bitwise with the sequential one
//! (every reduction of the crate has a fixed order: L2 row totals, ergodic
//! coefficients, the branch and bounds' fixed batches, the exact star
//! maximum over slabs).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_discrepancy::curve::curve_bounds;
use ldc_discrepancy::sequences::halton;
use ldc_discrepancy::star::{star_bounds, star_exact, star_heuristic};
use ldc_discrepancy::{
    curve_extreme_exact_2d, curve_star_exact_2d, ergodic_points, ergodic_polyline,
    l2_discrepancy_with, Bounds, Budget, CurveMeasure, CurveOptions, ErgodicParams, L2Kind,
    L2Method, PointSet, Polyline, StarOptions,
};

/// The thread counts compared with `Par::Seq`.
fn pars() -> [Par; 2] {
    [Par::threads_n(2), Par::threads_n(3)]
}

/// A set with structure and ties: Halton, then a few repeated rows.
fn points(n: usize, d: usize) -> PointSet<'static> {
    let h = halton(n, d).unwrap();
    let mut data = h.data().to_vec();
    data.extend_from_slice(&h.data()[..3 * d]);
    PointSet::new(data, d).unwrap()
}

fn golden<const D: usize>(length: f64) -> Polyline {
    let cc = CubeCurve::<D>::class_a(Direction::golden()).unwrap();
    let mut p = Polyline::new(D).unwrap();
    for (i, s) in cc.polyline(length).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    p
}

/// Bitwise equality of two bounds (the whole result: bounds, witness, work).
fn same(a: &Bounds, b: &Bounds, what: &str) {
    assert_eq!(a.lower.to_bits(), b.lower.to_bits(), "{what}: {a:?} {b:?}");
    assert_eq!(a.upper.to_bits(), b.upper.to_bits(), "{what}: {a:?} {b:?}");
    assert_eq!(a, b, "{what}");
}

#[test]
fn l2_family_is_thread_invariant() {
    for (n, d) in [(700, 2), (300, 3), (150, 5)] {
        let p = points(n, d);
        for kind in [
            L2Kind::L2Star,
            L2Kind::Centered,
            L2Kind::WrapAround,
            L2Kind::Mixture,
        ] {
            for method in [L2Method::Auto, L2Method::DoubleSum] {
                let s = l2_discrepancy_with(&p, kind, Par::Seq, method).unwrap();
                for par in pars() {
                    let t = l2_discrepancy_with(&p, kind, par, method).unwrap();
                    assert_eq!(s, t, "{kind:?} {method:?} n={n} d={d} {par:?}");
                }
            }
        }
    }
}

#[test]
fn ergodic_is_thread_invariant() {
    let params = ErgodicParams { modes: 6 };
    for d in [1, 2, 3] {
        let p = points(200, d);
        let s = ergodic_points(&p, params, Par::Seq).unwrap();
        let c = Polyline::from_vertices(&halton(60, d).unwrap()).unwrap();
        let sc = ergodic_polyline(&c, params, Par::Seq).unwrap();
        for par in pars() {
            let t = ergodic_points(&p, params, par).unwrap();
            assert_eq!(s.to_bits(), t.to_bits(), "points d={d} {par:?}");
            let tc = ergodic_polyline(&c, params, par).unwrap();
            assert_eq!(sc.to_bits(), tc.to_bits(), "polyline d={d} {par:?}");
        }
    }
}

#[test]
fn star_of_points_is_thread_invariant() {
    let o = |par| StarOptions {
        par,
        gap: 0.02,
        iterations: 300,
        warm_start: 100,
        budget: Budget::unlimited(),
        ..StarOptions::default()
    };
    for (n, d) in [(300, 2), (120, 4)] {
        let p = points(n, d);
        let e = star_exact(&p, &o(Par::Seq)).unwrap();
        let b = star_bounds(&p, &o(Par::Seq)).unwrap();
        let h = star_heuristic(&p, &o(Par::Seq)).unwrap();
        for par in pars() {
            same(&e, &star_exact(&p, &o(par)).unwrap(), "exact");
            same(&b, &star_bounds(&p, &o(par)).unwrap(), "bounds");
            same(&h, &star_heuristic(&p, &o(par)).unwrap(), "heuristic");
        }
    }
}

fn curve_opts(gap: f64, par: Par) -> CurveOptions {
    CurveOptions {
        gap,
        par,
        ..CurveOptions::default()
    }
}

#[test]
fn curve_star_is_thread_invariant() {
    let c2 = golden::<2>(60.0);
    let c3 = golden::<3>(20.0);
    let s2 = curve_star_exact_2d(&c2, &curve_opts(1e-4, Par::Seq)).unwrap();
    let s3 = curve_bounds(&c3, CurveMeasure::Star, &curve_opts(1e-3, Par::Seq)).unwrap();
    for par in pars() {
        let t2 = curve_star_exact_2d(&c2, &curve_opts(1e-4, par)).unwrap();
        same(&s2, &t2, "star 2D");
        let t3 = curve_bounds(&c3, CurveMeasure::Star, &curve_opts(1e-3, par)).unwrap();
        same(&s3, &t3, "star 3D");
    }
}

#[test]
fn curve_extreme_is_thread_invariant() {
    let c2 = golden::<2>(25.0);
    // length 4: still ~1e5 cells in the branch and bound's batches (length 8
    // took 13 times longer and checks the same reductions)
    let c3 = golden::<3>(4.0);
    let s2 = curve_extreme_exact_2d(&c2, &curve_opts(1e-4, Par::Seq)).unwrap();
    let s3 = curve_bounds(&c3, CurveMeasure::Extreme, &curve_opts(2e-2, Par::Seq)).unwrap();
    for par in pars() {
        let t2 = curve_extreme_exact_2d(&c2, &curve_opts(1e-4, par)).unwrap();
        same(&s2, &t2, "extreme 2D");
        let t3 = curve_bounds(&c3, CurveMeasure::Extreme, &curve_opts(2e-2, par)).unwrap();
        same(&s3, &t3, "extreme 3D");
    }
}
