#![allow(clippy::float_cmp)] // exact corners and fractions of exactly representable values
use super::*;
use approx::assert_relative_eq;
use ldc_metric::{Annulus, Boundary, Euclidean, So3Zone, Torus};
use nalgebra::SMatrix;
use std::f64::consts::PI;

// Volume shares of bands against closed forms of the area (torus, annulus)
// and the Haar measure (SO(3) zone): the quadrature is independent of them.
#[test]
fn band_shares_match_closed_forms() {
    let o = ShareOptions::default();
    let t = Torus::default();
    let (a, b) = (t.a(), t.b());
    let torus_cdf = |p: f64| p + b / (2.0 * PI * a) * (2.0 * PI * p).sin();
    let an = Annulus::default();
    let (r0, r1) = (an.r0(), an.r1());
    let ann_cdf = |p: f64| {
        let r = an.radius(p);
        (r * r - r0 * r0) / (r1 * r1 - r0 * r0)
    };
    let so3 = So3Zone::default();
    let so3_cdf = |p: f64| (so3.b0().cos() - so3.tilt(p).cos()) / (so3.b0().cos() - so3.b1().cos());
    for (lo, hi) in [(0.0, 0.3), (0.25, 0.75), (0.6, 1.0), (0.1, 0.1001)] {
        let s = volume_share(&t, &Region::band(1, lo, hi).unwrap(), &o).unwrap();
        assert!(s.converged && s.error < 1e-9);
        assert!(
            (s.value - (torus_cdf(hi) - torus_cdf(lo))).abs() < 1e-12,
            "{lo} {hi}"
        );
        let s = volume_share(&an, &Region::band(0, lo, hi).unwrap(), &o).unwrap();
        assert!((s.value - (ann_cdf(hi) - ann_cdf(lo))).abs() < 1e-12);
        let s = volume_share(&so3, &Region::band(1, lo, hi).unwrap(), &o).unwrap();
        assert!((s.value - (so3_cdf(hi) - so3_cdf(lo))).abs() < 1e-12);
    }
    // A box that also cuts the axes the density does not depend on.
    let r = Region::new([0.2, 0.0, 0.5], [0.7, 0.4, 0.75]).unwrap();
    let s = volume_share(&so3, &r, &o).unwrap();
    assert!((s.value - 0.5 * 0.25 * so3_cdf(0.4)).abs() < 1e-12);
    // The whole box; a flat cube gives the Lebesgue volume exactly.
    assert_relative_eq!(
        volume_share(&t, &Region::whole(), &o).unwrap().value,
        1.0,
        epsilon = 1e-15
    );
    let cube = Euclidean::<4>::new([Boundary::Reflect; 4]);
    let r = Region::new([0.1, 0.2, 0.0, 0.5], [0.6, 0.3, 1.0, 0.75]).unwrap();
    let s = volume_share(&cube, &r, &o).unwrap();
    assert!((s.value - r.lebesgue()).abs() < 1e-15 && s.error == 0.0);
}

/// `g = diag((1 + x)^2, (2 + y)^2)`, declared `Several`:
/// `sqrt(det g) = (1 + x)(2 + y)`, whose box integrals are closed forms.
struct Product;
impl Metric<2> for Product {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        SMatrix::<f64, 2, 2>::new((1.0 + u[0]).powi(2), 0.0, 0.0, (2.0 + u[1]).powi(2))
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap; 2]
    }
    fn dependence(&self) -> ldc_metric::Dependence {
        ldc_metric::Dependence::Several
    }
    fn describe(&self) -> String {
        "product".into()
    }
}

#[test]
fn several_coordinates_and_budget() {
    let prim = |x: f64, y: f64| (x + 0.5 * x * x) * (2.0 * y + 0.5 * y * y);
    let boxed = |lo: [f64; 2], hi: [f64; 2]| {
        prim(hi[0], hi[1]) - prim(lo[0], hi[1]) - prim(hi[0], lo[1]) + prim(lo[0], lo[1])
    };
    let r = Region::new([0.1, 0.35], [0.8, 0.9]).unwrap();
    let o = ShareOptions::default();
    let v = volume(&Product, &r, &o).unwrap();
    assert!(v.converged && v.stop.is_none());
    assert!((v.value - boxed([0.1, 0.35], [0.8, 0.9])).abs() < 1e-13);
    let s = volume_share(&Product, &r, &o).unwrap();
    let want = boxed([0.1, 0.35], [0.8, 0.9]) / boxed([0.0, 0.0], [1.0, 1.0]);
    assert!((s.value - want).abs() < 1e-13);
    // 8 x 8 nodes per level: a work limit below one level is a typed
    // error, one between levels a result marked as not converged.
    let tight = ShareOptions {
        budget: Budget::work(10),
        ..ShareOptions::default()
    };
    assert!(matches!(
        volume(&Product, &r, &tight),
        Err(FairError::ShareBudget {
            axes: 2,
            evals: 64,
            stop: "work"
        })
    ));
    let short = ShareOptions {
        budget: Budget::work(100),
        ..ShareOptions::default()
    };
    let v = volume(&Product, &r, &short).unwrap();
    assert!(!v.converged && v.stop == Some(Stop::Work) && v.evals == 64);
    // Both volumes of a share come out of one budget: 64 + 64 fit in 150.
    let e = compare(&Product, &[SVector::from([0.5, 0.5])], &[r], &short).unwrap_err();
    assert!(matches!(e, FairError::ShareBudget { .. }), "{e}");
    let two = ShareOptions {
        budget: Budget::work(150),
        ..ShareOptions::default()
    };
    let e = compare(&Product, &[SVector::from([0.5, 0.5])], &[r], &two).unwrap_err();
    assert!(
        matches!(e, FairError::ShareNotConverged { index: 0, .. }),
        "{e}"
    );
    for bad in [0.0, 1.0, f64::NAN] {
        let o = ShareOptions {
            rel_tol: bad,
            ..ShareOptions::default()
        };
        assert!(volume(&Product, &r, &o).is_err());
    }
}

#[test]
fn regions_validate_and_combine() {
    assert!(Region::<2>::new([0.5, 0.0], [0.4, 1.0]).is_err());
    assert!(Region::<2>::new([-0.1, 0.0], [0.4, 1.0]).is_err());
    assert!(Region::<2>::new([0.0, 0.0], [0.4, f64::NAN]).is_err());
    let e = Region::<2>::band(1, 0.2, 1.5).unwrap_err();
    assert!(matches!(e, FairError::Region { axis: 1, .. }), "{e}");
    assert!(e.to_string().contains("axis p2"));
    assert!(Region::<2>::band(2, 0.0, 0.5).is_err());
    assert!(Region::<2>::bands(0, 0).is_err());
    let bands = Region::<3>::bands(1, 4).unwrap();
    assert_eq!(bands.len(), 4);
    let sum: f64 = bands.iter().map(Region::lebesgue).sum();
    assert_relative_eq!(sum, 1.0, epsilon = 1e-15);
    let half = Region::<3>::band(0, 0.0, 0.5).unwrap();
    let q = bands[2].intersect(&half).unwrap();
    assert_eq!(q.lo(), &[0.0, 0.5, 0.0]);
    assert_eq!(q.hi(), &[0.5, 0.75, 1.0]);
    assert!(bands[0].intersect(&bands[2]).is_none());
    assert!(q.contains(&SVector::from([0.5, 0.6, 1.0])));
    assert!(!q.contains(&SVector::from([0.51, 0.6, 1.0])));
}

// Length fractions: counting samples, and the Riemannian length of a
// polyline in a box against closed forms on the annulus (a radial segment
// has speed r1 - r0, an angular one 2 pi r).
#[test]
fn fractions_of_samples_and_polylines() {
    let samples: Vec<SVector<f64, 2>> = (0..10)
        .map(|i| SVector::from([(i as f64 + 0.5) / 10.0, 0.5]))
        .collect();
    let regions = [
        Region::band(0, 0.0, 0.3).unwrap(),
        Region::band(1, 0.0, 0.4).unwrap(),
    ];
    assert_eq!(
        sample_fractions(&samples, &regions).unwrap(),
        vec![0.3, 0.0]
    );
    assert!(sample_fraction(Vec::<f64>::new(), |_| true).is_err());
    let an = Annulus::default();
    let (r0, r1) = (an.r0(), an.r1());
    let v = |a: f64, b: f64| SVector::from([a, b]);
    // radial at angle 0.1 over the whole radius, then the circle p1 = 0.75
    // from angle 0.2 to 0.7
    let segs = [[v(0.0, 0.1), v(1.0, 0.1)], [v(0.75, 0.2), v(0.75, 0.7)]];
    let radial = r1 - r0;
    let arc = 2.0 * PI * an.radius(0.75) * 0.5;
    let total = radial + arc;
    let boxes = [
        Region::band(0, 0.0, 0.5).unwrap(),
        Region::new([0.5, 0.0], [1.0, 0.45]).unwrap(),
        Region::whole(),
    ];
    let f = polyline_fractions(&an, &segs, &boxes).unwrap();
    assert_relative_eq!(f[0], 0.5 * radial / total, max_relative = 1e-12);
    let want = (0.5 * radial + 2.0 * PI * an.radius(0.75) * 0.25) / total;
    assert_relative_eq!(f[1], want, max_relative = 1e-12);
    assert_relative_eq!(f[2], 1.0, max_relative = 1e-14);
    assert!(polyline_fractions(&an, &[[v(0.0, 0.1), v(1.2, 0.1)]], &boxes).is_err());
    assert!(polyline_fractions(&an, &[[v(0.3, 0.1), v(0.3, 0.1)]], &boxes).is_err());
}

#[test]
fn comparison_finds_the_worst_region() {
    let c = Comparison::new(vec![0.2, 0.3, 0.5], vec![0.21, 0.25, 0.54]).unwrap();
    let w = c.worst();
    assert_eq!(w.index, 1);
    assert_relative_eq!(w.error, 0.05, epsilon = 1e-15);
    assert_relative_eq!(c.errors()[2], 0.04, epsilon = 1e-15);
    assert!(Comparison::new(vec![0.2], vec![]).is_err());
    assert!(Comparison::new(vec![], vec![]).is_err());
    assert!(Comparison::new(vec![0.2], vec![f64::NAN]).is_err());
    // compare(): shares by quadrature, fractions of samples.
    let t = Torus::default();
    let samples: Vec<SVector<f64, 2>> = (0..1000)
        .map(|i| SVector::from([0.3, (i as f64 + 0.5) / 1000.0]))
        .collect();
    let c = compare(
        &t,
        &samples,
        &Region::bands(1, 4).unwrap(),
        &ShareOptions::default(),
    )
    .unwrap();
    // uniform samples in the tube angle against the area shares of its
    // quarters: the outer quarters get more area than 1/4
    let cdf = |p: f64| p + 1.0 / (4.0 * PI) * (2.0 * PI * p).sin();
    for k in 0..4 {
        let (a, b) = (k as f64 / 4.0, (k + 1) as f64 / 4.0);
        assert_relative_eq!(c.shares()[k], cdf(b) - cdf(a), epsilon = 1e-12);
        assert_relative_eq!(c.fractions()[k], 0.25, epsilon = 1e-15);
    }
    assert_relative_eq!(c.worst().error, 1.0 / (4.0 * PI), epsilon = 1e-12);
}
