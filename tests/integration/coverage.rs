//! The cheap versions of `cargo xtask verify`'s unit-cube claims.

use ldc_tests::reference::{chord_integral_error, chord_integrals};
use ldc_tests::{eq15_average_length, random_boxes};
use ldcurves::boxes::worst_box_error;
use ldcurves::cube::{best_rational_approximations, Class, CubeCurve, Direction, Segment};
use ldcurves::prelude::Par;
use nalgebra::SVector;

fn segs<const D: usize>(c: &CubeCurve<D>, l: f64) -> Vec<Segment<D>> {
    c.polyline(l).unwrap().collect()
}

#[test]
fn box_fractions_match_volume_and_improve_with_length() {
    let boxes = random_boxes::<2>(300, 11);
    for class in [Class::A, Class::B, Class::C] {
        let c = CubeCurve::<2>::with_class(Direction::golden(), class).unwrap();
        let e100 = worst_box_error(&segs(&c, 100.0), &boxes, Par::Seq);
        let e1000 = worst_box_error(&segs(&c, 1000.0), &boxes, Par::threads_n(2));
        assert!(
            e1000 < 2e-3 && e1000 < 0.6 * e100,
            "{class:?}: {e100} -> {e1000}"
        );
    }
    // A badly chosen (rational) direction does not equidistribute: the test can fail.
    let bad = CubeCurve::<2>::class_a(Direction::from_slice(&[1.0, 0.5]).unwrap()).unwrap();
    assert!(worst_box_error(&segs(&bad, 1000.0), &boxes, Par::Seq) > 0.05);
}

#[test]
fn rational_approximation_closes_and_tracks_the_irrational_curve() {
    let dir = Direction::<2>::golden();
    let best = *best_rational_approximations(&dir, 150)
        .unwrap()
        .last()
        .unwrap();
    let rules = Class::A.rules::<2>().unwrap();
    let period = best.direction.closed_length(&rules);
    let x0 = SVector::from([0.3, 0.2]);
    let rc = CubeCurve::class_a(best.direction.direction())
        .unwrap()
        .with_start(x0)
        .unwrap();
    let ic = CubeCurve::class_a(dir).unwrap().with_start(x0).unwrap();
    let back = (rc.position(period) - x0)
        .abs()
        .map(|v| v.min(1.0 - v))
        .max();
    assert!(back < 1e-10);
    let boxes = random_boxes::<2>(300, 5);
    let er = worst_box_error(&segs(&rc, 0.5 * period), &boxes, Par::Seq);
    let ei = worst_box_error(&segs(&ic, 0.5 * period), &boxes, Par::Seq);
    assert!((er / ei - 1.0).abs() < 0.1, "{er} vs {ei}");
    let e1 = worst_box_error(&segs(&rc, period), &boxes, Par::Seq);
    let e5 = worst_box_error(&segs(&rc, 5.0 * period), &boxes, Par::Seq);
    assert!(((e5 - e1) / e1).abs() < 1e-6);
}

// Eq. 15: lines of slope tan(phi) through the unit square have average
// common length ab with [0,a] x [0,b] (midpoint rule over 2 x 20000 lines),
// and the paper's closed forms (eqs. 11-13) give ab in their case.
#[test]
fn eq15_measured_equals_area() {
    for &(a, b, phi) in &[
        (0.5, 0.2, 0.5f64),
        (0.3, 0.7, 1.1),
        (0.9, 0.9, 0.2),
        (0.2, 0.05, 0.4),
    ] {
        let m = eq15_average_length(a, b, phi, 20_000);
        assert!(
            (m - a * b).abs() < 1e-7,
            "a={a} b={b} phi={phi}: {m} vs {}",
            a * b
        );
    }
    // The paper's case, b/a <= tan phi and b < 1 - tan phi: eqs. 11 and 12
    // each against its chord integral (clipped without the library), within
    // the midpoint rule's bound h^2 / (sin phi cos phi).
    let (a, b, phi) = (0.6f64, 0.2, 0.5f64);
    assert!(b / a <= phi.tan() && b < 1.0 - phi.tan());
    let (s, c) = (phi.sin(), phi.cos());
    let (i1, i2) = chord_integrals(a, b, phi, 20_000);
    let tol = chord_integral_error(phi, 20_000) + 1e-14;
    assert!(
        (i1 - (a * b / s - b * b * c / (2.0 * s * s))).abs() < tol,
        "eq. 11: {i1}"
    );
    assert!((i2 - b * b / (2.0 * s)).abs() < tol, "eq. 12: {i2}");
    // a wrong closed form is caught: eq. 12 with cos for sin is off by far more
    assert!((i2 - b * b / (2.0 * c)).abs() > 1e3 * tol);
}

// The seeded boxes are reproducible, inside the unit square, and differ
// between seeds.
#[test]
fn random_boxes_are_seeded() {
    let a = random_boxes::<3>(50, 1);
    assert_eq!(a, random_boxes::<3>(50, 1));
    assert_ne!(a, random_boxes::<3>(50, 2));
    assert_eq!(a.len(), 50);
    let mean = a.iter().map(|b| b.lebesgue()).sum::<f64>() / 50.0;
    // E[|x - y|]^3 = (1/3)^3 for independent uniform corners
    assert!((mean - 1.0 / 27.0).abs() < 0.02, "{mean}");
}
