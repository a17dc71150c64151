//! Curve discrepancy: analytic cases, brute force, certified bounds, properties.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_discrepancy::curve::curve_bounds;
use ldc_discrepancy::{
    curve_discrepancy, curve_star_exact_2d, CurveMeasure, CurveOptions, PointSet, Polyline,
};
use proptest::prelude::*;

fn poly(v: &[f64], d: usize) -> Polyline {
    Polyline::from_vertices(&PointSet::new(v.to_vec(), d).unwrap()).unwrap()
}

fn opts(gap: f64, par: Par) -> CurveOptions {
    CurveOptions {
        gap,
        budget: 20_000_000,
        par,
    }
}

/// Brute-force lower bound: |F| on a uniform grid of corners (closed boxes),
/// an independent (and slow) algorithm.
fn grid_lower_2d(c: &Polyline, m: usize) -> f64 {
    let mut best = 0.0f64;
    for i in 0..=m {
        for j in 0..=m {
            let (a, b) = (i as f64 / m as f64, j as f64 / m as f64);
            let mut l = 0.0;
            for s in 0..c.segments() {
                l += ldc_core::geom::segment_box_length(c.start(s), c.end(s), &[0.0, 0.0], &[a, b]);
            }
            best = best.max((l / c.length() - a * b).abs());
        }
    }
    best
}

#[test]
fn diagonal_is_one_quarter() {
    let c = poly(&[0.0, 0.0, 1.0, 1.0], 2);
    let e = curve_star_exact_2d(&c, Par::Seq).unwrap();
    assert!((e - 0.25).abs() < 1e-15);
    let b = curve_bounds(&c, CurveMeasure::Star, opts(1e-4, Par::Seq)).unwrap();
    assert!(b.lower <= 0.25 + 1e-15 && 0.25 <= b.upper + 1e-15 && b.upper - b.lower <= 1e-4);
    // 3D diagonal: sup over r of |min(r) - r1 r2 r3| (attained at r = (1, 1, t)): t - t^3,
    // maximal at t = 1/sqrt3: 2/(3 sqrt3).
    let c3 = poly(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3);
    let b = curve_bounds(&c3, CurveMeasure::Star, opts(1e-4, Par::threads_n(2))).unwrap();
    let v = 2.0 / (3.0 * 3f64.sqrt());
    assert!(b.lower <= v + 1e-12 && v <= b.upper + 1e-12, "{b:?}");
}

#[test]
fn horizontal_segment_jumps() {
    for c in [0.3, 0.5, 0.8] {
        let h = poly(&[0.0, c, 1.0, c], 2);
        let e = curve_star_exact_2d(&h, Par::Seq).unwrap();
        let want = f64::max(c, 1.0 - c);
        assert!((e - want).abs() < 1e-14, "c = {c}: {e} vs {want}");
        let v = poly(&[c, 0.0, c, 1.0], 2);
        assert!((curve_star_exact_2d(&v, Par::Seq).unwrap() - want).abs() < 1e-14);
        let b = curve_bounds(&h, CurveMeasure::Star, opts(1e-3, Par::Seq)).unwrap();
        assert!(b.lower <= want + 1e-14 && want <= b.upper + 1e-14);
    }
}

#[test]
fn golden_curve_reference_magnitude() {
    // MATH.md: class A, a = (1, (sqrt5-1)/2), from the origin, L = 10: 0.0460
    // (a lower bound from a 201 x 201 grid; the exact sup is at least that).
    let cc = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let mut p = Polyline::new(2).unwrap();
    for (i, s) in cc.polyline(10.0).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    let e = curve_star_exact_2d(&p, Par::threads_n(2)).unwrap();
    let g = grid_lower_2d(&p, 200);
    assert!((g - 0.0460).abs() < 5e-5, "grid {g}");
    assert!(e >= g - 1e-15 && e < g + 0.01, "exact {e} grid {g}");
    let b = curve_bounds(&p, CurveMeasure::Star, opts(1e-4, Par::threads_n(2))).unwrap();
    assert!(b.lower <= e + 1e-13 && e <= b.upper + 1e-13, "{b:?} {e}");
}

fn arb_vertices(d: usize) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(0.0f64..=1.0, (3 * d)..(7 * d)).prop_map(move |mut v| {
        let n = v.len() / d * d;
        v.truncate(n);
        // snap some coordinates to a coarse grid to create axis-parallel pieces and ties
        for x in v.iter_mut().step_by(3) {
            *x = (*x * 4.0).round() / 4.0;
        }
        v
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn exact_2d_inside_certified_and_above_grid(v in arb_vertices(2)) {
        let c = Polyline::from_vertices(&PointSet::new(v.clone(), 2).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let e = curve_star_exact_2d(&c, Par::Seq).unwrap();
        let b = curve_bounds(&c, CurveMeasure::Star, opts(1e-3, Par::Seq)).unwrap();
        prop_assert!(b.lower <= b.upper);
        prop_assert!(b.upper - b.lower <= 1e-3);
        prop_assert!(b.lower <= e + 1e-12 && e <= b.upper + 1e-12, "{:?} exact {}", b, e);
        prop_assert!(e >= grid_lower_2d(&c, 64) - 1e-12);
        // reversing the polyline (order and direction of segments) changes nothing
        let rev: Vec<f64> = v.chunks(2).rev().flatten().copied().collect();
        let r = Polyline::from_vertices(&PointSet::new(rev, 2).unwrap()).unwrap();
        let er = curve_star_exact_2d(&r, Par::threads_n(2)).unwrap();
        prop_assert!((er - e).abs() < 1e-12);
    }

    #[test]
    fn certified_3d_properties(v in arb_vertices(3)) {
        let c = Polyline::from_vertices(&PointSet::new(v, 3).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let a = curve_bounds(&c, CurveMeasure::Star, opts(2e-3, Par::Seq)).unwrap();
        prop_assert!(a.lower <= a.upper && a.upper - a.lower <= 2e-3);
        let b = curve_bounds(&c, CurveMeasure::Star, opts(2e-3, Par::threads_n(2))).unwrap();
        prop_assert_eq!(a, b);
    }

    #[test]
    fn extreme_at_least_star(v in arb_vertices(2)) {
        let c = Polyline::from_vertices(&PointSet::new(v, 2).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let e = curve_star_exact_2d(&c, Par::Seq).unwrap();
        let x = curve_discrepancy(&c, CurveMeasure::Extreme, opts(1e-2, Par::threads_n(2))).unwrap();
        prop_assert!(x.lower <= x.upper && x.upper - x.lower <= 1e-2);
        // every anchored box is a box
        prop_assert!(x.upper >= e - 1e-12);
        prop_assert!(x.upper <= 1.0 + 1e-12);
    }
}
