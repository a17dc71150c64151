//! A space the library does not know: the caller implements a metric
//! (tensor, per-axis boundaries, the coordinate it depends on, optionally an
//! embedding) and gets, with no copy of library code, the fairness solve, a
//! fair curve sampled at equal Riemannian arc length, the fairness measure
//! and discrepancy.

use ldc_tests::random_boxes;
use ldcurves::boxes::to_polyline;
use ldcurves::discrepancy::{curve_discrepancy, CurveMeasure, CurveOptions};
use ldcurves::fair::measure::{compare, volume_share, Region, ShareOptions};
use ldcurves::fair::{FairCurve, FairCurveError};
use ldcurves::metric::{Boundary, Dependence, Embedding, Metric, MetricError, Real};
use ldcurves::prelude::Par;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// A zone of the oblate spheroid `(a sin t cos f, a sin t sin f, c cos t)`,
/// `a > c`, polar angle `t = pi (v0 + (v1 - v0) p2)`, azimuth `f = 2 pi p1`.
#[derive(Debug, Clone, Copy)]
struct Spheroid {
    a: f64,
    c: f64,
    v0: f64,
    v1: f64,
}

impl Spheroid {
    fn polar(&self, p2: f64) -> f64 {
        PI * (self.v0 + (self.v1 - self.v0) * p2)
    }
    /// Area share of `{p2 < p}` in closed form: with `t = cos(polar)`, the
    /// area element is `2 pi a sqrt(c^2 + k^2 t^2) dt`, `k^2 = a^2 - c^2`.
    fn cdf(&self, p: f64) -> f64 {
        let k = (self.a * self.a - self.c * self.c).sqrt();
        let c = self.c;
        let prim = |t: f64| {
            0.5 * t * (c * c + k * k * t * t).sqrt() + c * c / (2.0 * k) * (k * t / c).asinh()
        };
        let (t0, t) = (self.polar(0.0).cos(), self.polar(p).cos());
        let t1 = self.polar(1.0).cos();
        (prim(t0) - prim(t)) / (prim(t0) - prim(t1))
    }
}

impl Metric<2> for Spheroid {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let t = self.polar(u[1]);
        let dv = PI * (self.v1 - self.v0);
        let (s, co) = (t.sin(), t.cos());
        SMatrix::<f64, 2, 2>::new(
            4.0 * PI * PI * self.a * self.a * s * s,
            0.0,
            0.0,
            dv * dv * (self.a * self.a * co * co + self.c * self.c * s * s),
        )
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap, Boundary::Reflect]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("spheroid zone (a={}, c={})", self.a, self.c)
    }
}

impl Embedding<2, 3> for Spheroid {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        let f = u[0] * (2.0 * PI);
        let t = u[1] * (PI * (self.v1 - self.v0)) + <T as From<f64>>::from(PI * self.v0);
        SVector::from([
            t.sin() * f.cos() * self.a,
            t.sin() * f.sin() * self.a,
            t.cos() * self.c,
        ])
    }
}

const TOL: f64 = 3e-3;

#[test]
fn a_user_space_gets_the_whole_pipeline() {
    let s = Spheroid {
        a: 1.5,
        c: 1.0,
        v0: 0.2,
        v1: 0.8,
    };
    // The user's closed form agrees with J^T J of the user's embedding.
    for (x, y) in [(0.1, 0.2), (0.7, 0.55), (0.4, 0.95)] {
        let u = SVector::from([x, y]);
        assert!((s.tensor(&u) - s.induced_tensor(&u)).norm() < 1e-12);
    }
    // The fairness solve and a fair curve, steep in the polar angle so the
    // naive curve is visibly unfair.
    let alpha = SVector::from([1.0, 6f64.sqrt()]);
    let fair = FairCurve::builder(s).direction(alpha).build().unwrap();
    let r = fair.reparam().unwrap();
    assert!(r.residual() < 1e-9 && r.axis() == 1);
    // Samples at equal Riemannian steps: the embedded path between two
    // consecutive samples (a fine chord sum) has length ds.
    let ds = 0.02;
    for k in [0usize, 1000, 77_777] {
        let (a, b) = (k as f64 * ds, (k + 1) as f64 * ds);
        let mut len = 0.0;
        let mut prev = fair.point(a).unwrap().1;
        for i in 1..=200 {
            let x = fair.point(a + (b - a) * i as f64 / 200.0).unwrap().1;
            len += (x - prev).norm();
            prev = x;
        }
        assert!((len - ds).abs() < 1e-6 * ds, "{len}");
    }
    // The fairness measure: shares by quadrature (against the user's closed
    // form), fractions of the fair curve within TOL, the naive curve's not.
    let mut regions = Region::<2>::bands(1, 5).unwrap();
    let half = Region::band(0, 0.0, 0.5).unwrap();
    let halves: Vec<_> = regions.iter().filter_map(|r| r.intersect(&half)).collect();
    regions.extend(halves);
    let o = ShareOptions::default();
    for (k, band) in regions.iter().take(5).enumerate() {
        let want = s.cdf((k + 1) as f64 / 5.0) - s.cdf(k as f64 / 5.0);
        let got = volume_share(&s, band, &o).unwrap();
        assert!(
            got.converged && (got.value - want).abs() < 1e-10,
            "band {k}"
        );
    }
    let n = 150_000;
    let samples = fair.midpoint_samples(n, ds).unwrap();
    let cmp = compare(&s, &samples, &regions, &o).unwrap();
    assert!(cmp.worst().error < TOL, "{:?}", cmp.worst());
    let naive = FairCurve::builder(s)
        .direction(alpha)
        .naive(true)
        .build()
        .unwrap();
    let ncmp = compare(&s, &naive.midpoint_samples(n, ds).unwrap(), &regions, &o).unwrap();
    assert!(ncmp.worst().error > TOL, "{:?}", ncmp.worst());
    // Discrepancy on the space: the worst |fraction - share| over random
    // boxes of the parameter box (a lower bound of the extreme discrepancy
    // for the Riemannian volume).
    let boxes = random_boxes::<2>(200, 3);
    let w = compare(&s, &samples, &boxes, &o).unwrap().worst();
    assert!(w.error < 5e-3, "{w:?}");
    // ... and of the driving unit-cube curve, exactly (ldc-discrepancy).
    let segs: Vec<_> = fair.cube_curve().polyline(300.0).unwrap().collect();
    let d = curve_discrepancy(
        &to_polyline(&segs).unwrap(),
        CurveMeasure::Star,
        &CurveOptions {
            par: Par::Seq,
            ..CurveOptions::default()
        },
    )
    .unwrap();
    assert!(d.exact && d.upper > 0.0 && d.upper < 0.02, "{d:?}");
}

/// A metric with no embedding: a flat tube whose circumference varies with
/// the position along it, `g = diag(1, (1 + sin(2 pi u1) / 2)^2)`; volume
/// density `1 + sin(2 pi u1) / 2`.
#[derive(Debug, Clone, Copy)]
struct Tube(Dependence);

impl Metric<2> for Tube {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let r = 1.0 + 0.5 * (2.0 * PI * u[0]).sin();
        SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, r * r)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap; 2]
    }
    fn dependence(&self) -> Dependence {
        self.0
    }
    fn describe(&self) -> String {
        "tube".into()
    }
}

#[test]
fn a_metric_without_embedding() {
    let t = Tube(Dependence::One(0));
    let c = FairCurve::builder(t)
        .direction(SVector::from([0.4, 1.0]))
        .build()
        .unwrap();
    let regions = Region::<2>::bands(0, 4).unwrap();
    let cdf = |p: f64| p - ((2.0 * PI * p).cos() - 1.0) / (4.0 * PI);
    let samples = c.midpoint_samples(100_000, 0.02).unwrap();
    let cmp = compare(&t, &samples, &regions, &ShareOptions::default()).unwrap();
    for k in 0..4 {
        let want = cdf((k + 1) as f64 / 4.0) - cdf(k as f64 / 4.0);
        assert!((cmp.shares()[k] - want).abs() < 1e-12);
    }
    assert!(cmp.worst().error < TOL, "{:?}", cmp.worst());
    // The same tube declared as depending on the wrong axis is caught.
    let e = FairCurve::builder(Tube(Dependence::One(1)))
        .build()
        .unwrap_err();
    assert!(
        matches!(
            e,
            FairCurveError::Metric(MetricError::Dependence { axis: 0, .. })
        ),
        "{e}"
    );
}
