//! The exact polyline and the sample streams, checked against the closed form
//! and against counts derived independently from the unfolded line.
#![allow(clippy::unwrap_used, clippy::float_cmp, clippy::needless_range_loop)] // exact comparisons check bitwise reproducibility

use ldc_core::Par;
use ldc_cube::{Boundary, Class, CubeCurve, Direction};
use nalgebra::SVector;
use proptest::prelude::*;

fn dist_mod<const D: usize>(
    a: &SVector<f64, D>,
    b: &SVector<f64, D>,
    rules: &[Boundary; D],
) -> f64 {
    (0..D)
        .map(|i| {
            let d = (a[i] - b[i]).abs();
            match rules[i] {
                Boundary::Wrap => d.min(1.0 - d),
                Boundary::Reflect => d,
            }
        })
        .fold(0.0, f64::max)
}

fn check_polyline<const D: usize>(c: &CubeCurve<D>, length: f64) {
    let segs: Vec<_> = c.polyline(length).unwrap().collect();
    let rules = c.rules();
    // Lengths add up and the s values are contiguous and increasing.
    let total: f64 = segs.iter().map(|s| s.length()).sum();
    assert!(
        (total - length).abs() < 1e-9 * length.max(1.0),
        "total {total}"
    );
    assert_eq!(segs[0].s0, 0.0);
    assert_eq!(segs.last().unwrap().s1, length);
    for w in segs.windows(2) {
        assert_eq!(w[0].s1, w[1].s0);
        assert!(w[0].s1 >= w[0].s0);
    }
    let u = c.unit_direction();
    for (k, seg) in segs.iter().enumerate() {
        for p in [seg.a, seg.b] {
            assert!(
                p.iter().all(|v| (0.0..=1.0).contains(v)),
                "segment {k} leaves the cube: {p:?}"
            );
        }
        // Straight: chord length equals arc length, and the midpoint is the closed form.
        let chord = (seg.b - seg.a).norm();
        assert!(
            (chord - seg.length()).abs() < 1e-9,
            "segment {k}: chord {chord} vs {}",
            seg.length()
        );
        let mid = 0.5 * (seg.s0 + seg.s1);
        let pm = c.position(mid);
        assert!(
            dist_mod(&pm, &(0.5 * (seg.a + seg.b)), rules) < 1e-9,
            "segment {k} is not straight"
        );
        // Endpoints agree with the closed form (modulo the wrap identification).
        assert!(dist_mod(&c.position(seg.s0), &seg.a, rules) < 1e-9);
        assert!(dist_mod(&c.position(seg.s1), &seg.b, rules) < 1e-9);
        // Direction of travel: |component| equals |u_i| per unit length.
        if seg.length() > 1e-6 {
            let v = (seg.b - seg.a) / seg.length();
            for i in 0..D {
                assert!(
                    (v[i].abs() - u[i].abs()).abs() < 1e-6,
                    "segment {k} axis {i}"
                );
            }
        }
    }
    // Continuity: reflecting axes never jump; wrapping axes jump only from one wall to the other.
    for w in segs.windows(2) {
        for i in 0..D {
            let (b, a) = (w[0].b[i], w[1].a[i]);
            match rules[i] {
                Boundary::Reflect => assert_eq!(a, b),
                Boundary::Wrap => {
                    assert!(a == b || (a == 0.0 && b == 1.0) || (a == 1.0 && b == 0.0))
                }
            }
        }
    }
    // Number of wall events per axis: integers crossed by the unfolded line.
    let x0 = c.start();
    let mut expected = 0usize;
    for i in 0..D {
        let y1 = x0[i] + length * u[i];
        let (lo, hi) = if y1 > x0[i] { (x0[i], y1) } else { (y1, x0[i]) };
        // integers k with lo < k < hi (strictly inside the run), by counting.
        let count = (hi.ceil() - lo.floor() - 1.0).max(0.0) as usize;
        expected += count;
    }
    // Events can coincide (corners); for these irrational directions they don't.
    assert_eq!(segs.len(), expected + 1, "segment count");
}

#[test]
fn polylines_of_all_classes() {
    for class in [Class::A, Class::B, Class::C] {
        check_polyline(
            &CubeCurve::<2>::with_class(Direction::golden(), class).unwrap(),
            50.0,
        );
        check_polyline(
            &CubeCurve::<3>::with_class(Direction::golden(), class).unwrap(),
            40.0,
        );
        check_polyline(
            &CubeCurve::<5>::with_class(Direction::sqrt_primes(), class)
                .unwrap()
                .with_start(SVector::from([0.2, 0.4, 0.6, 0.8, 1.0]))
                .unwrap(),
            30.0,
        );
    }
    // Negative components and a start on the wall the flow leaves.
    let d = Direction::<2>::from_slice(&[-1.0, 0.618_033_988_7]).unwrap();
    check_polyline(&CubeCurve::class_a(d).unwrap(), 20.0);
    check_polyline(
        &CubeCurve::class_c(d)
            .unwrap()
            .with_start(SVector::from([0.0, 1.0]))
            .unwrap(),
        20.0,
    );
    check_polyline(&CubeCurve::<1>::class_c(Direction::golden()).unwrap(), 10.5);
}

#[test]
fn far_out_polyline_stays_exact() {
    // Start the polyline far along the curve by shifting the start point: the
    // segment arithmetic must not depend on where we are.
    let c = CubeCurve::<2>::class_b(Direction::golden()).unwrap();
    let segs: Vec<_> = c.polyline(2000.0).unwrap().collect();
    let last = segs.last().unwrap();
    assert!(dist_mod(&c.position(last.s0), &last.a, c.rules()) < 1e-12);
}

#[test]
fn rational_diagonal_hits_corners() {
    // Direction (1, 1) from the origin hits both walls at once: events merge.
    let c = CubeCurve::<2>::class_c(Direction::from_slice(&[1.0, 1.0]).unwrap()).unwrap();
    let segs: Vec<_> = c.polyline(3.0 * 2f64.sqrt()).unwrap().collect();
    assert_eq!(segs.len(), 3);
    assert_eq!(segs[0].b, SVector::from([1.0, 1.0]));
    assert_eq!(segs[1].b, SVector::from([0.0, 0.0]));
}

#[test]
fn samples_agree_with_position_and_threads() {
    let c = CubeCurve::<3>::class_b(Direction::golden())
        .unwrap()
        .with_start(SVector::from([0.3, 0.2, 0.9]))
        .unwrap();
    let ds = 0.013;
    let n = 300_000;
    let mut seq = vec![SVector::<f64, 3>::zeros(); n];
    c.fill_samples(ds, 17, &mut seq).unwrap();
    let mut par = vec![SVector::<f64, 3>::zeros(); n];
    c.fill_samples_par(ds, 17, &mut par, Par::threads_n(3))
        .unwrap();
    assert_eq!(seq, par, "thread count changed the samples");
    for k in (0..n).step_by(997) {
        let s = (17 + k) as f64 * ds;
        // position(s) sees n*ds rounded to f64 (half an ulp of s, ~2e-13 here).
        assert!(dist_mod(&seq[k], &c.position(s), c.rules()) < 1e-12);
    }
    // Any sub-range gives the same values (blocks are aligned to absolute indices).
    let mut part = vec![SVector::<f64, 3>::zeros(); 5000];
    c.fill_samples(ds, 17 + 12_345, &mut part).unwrap();
    assert_eq!(&part[..], &seq[12_345..17_345]);
    // The iterator yields the same rows.
    let it: Vec<_> = c.samples(ds, 100.0).unwrap().collect();
    assert_eq!(it.len(), (100.0f64 / ds).floor() as usize + 1);
    for (k, (s, x)) in it.iter().enumerate().step_by(101) {
        assert_eq!(*s, k as f64 * ds);
        assert!(dist_mod(x, &c.position(*s), c.rules()) < 1e-12);
    }
    let n_rows: Vec<_> = c.samples_n(10.0, 11).unwrap().collect();
    assert_eq!(n_rows.len(), 11);
    assert_eq!(n_rows[10].0, 10.0);
}

#[test]
fn bad_arguments_are_errors() {
    let c = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    assert!(c.samples(0.0, 1.0).is_err());
    assert!(c.samples(f64::NAN, 1.0).is_err());
    assert!(c.samples(0.1, -1.0).is_err());
    assert!(c.polyline(f64::INFINITY).is_err());
    assert!(c.samples_n(1.0, 1).is_err());
    assert!(CubeCurve::<1>::class_b(Direction::golden()).is_err());
    assert!(c.clone().with_start(SVector::from([0.5, 1.5])).is_err());
    let mut buf = [SVector::<f64, 2>::zeros(); 4];
    assert!(c.fill_samples(0.1, 1 << 51, &mut buf).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn random_polylines_are_consistent(
        a in proptest::collection::vec(0.05f64..2.0, 3),
        signs in proptest::collection::vec(any::<bool>(), 3),
        x0 in proptest::collection::vec(0.0f64..=1.0, 3),
        class in 0usize..3,
        length in 0.0f64..30.0,
    ) {
        let a: Vec<f64> = a.iter().zip(&signs).map(|(v, s)| if *s { *v } else { -*v }).collect();
        let class = [Class::A, Class::B, Class::C][class];
        let c = CubeCurve::<3>::with_class(Direction::from_slice(&a).unwrap(), class)
            .unwrap()
            .with_start(SVector::from_column_slice(&x0))
            .unwrap();
        let segs: Vec<_> = c.polyline(length).unwrap().collect();
        let total: f64 = segs.iter().map(|s| s.length()).sum();
        prop_assert!((total - length).abs() < 1e-9 * length.max(1.0));
        for seg in &segs {
            prop_assert!(seg.a.iter().chain(seg.b.iter()).all(|v| (0.0..=1.0).contains(v)));
            let chord = (seg.b - seg.a).norm();
            prop_assert!((chord - seg.length()).abs() < 1e-8);
        }
    }
}
