//! The star-convex annulus (the paper's section 6, docs/MATH.md section
//! 7.1) end to end: the time-fair curve uses the closed-form map, its time
//! shares match area shares computed by polar quadrature, and it agrees
//! with the curve of the tabulated Knothe-Rosenblatt transport.
#![allow(clippy::unwrap_used)]

use ldcurves::fair::TransportOptions;
use ldcurves::fair::{FairCurve, Fairness};
use ldcurves::metric::{Fourier, StarAnnulus};
use std::f64::consts::TAU;

/// R1 = 1 + 0.3 cos th + 0.1 sin 2 th, R2 = 2.5 + 0.4 sin th - 0.2 cos 3 th.
fn lumpy() -> StarAnnulus {
    StarAnnulus::new(
        Fourier::new(1.0, vec![0.3, 0.0], vec![0.0, 0.1]),
        Fourier::new(2.5, vec![0.0, 0.0, -0.2], vec![0.4]),
    )
    .unwrap()
}

/// The time-fair curve by the closed form, or by the tabulated transport
/// in the closed form's axis order (angle first: the Knothe-Rosenblatt map
/// depends on the order).
fn time_fair(a: &StarAnnulus, closed: bool) -> FairCurve<StarAnnulus, 2> {
    let order = TransportOptions {
        order: Some(vec![1, 0]),
        ..TransportOptions::default()
    };
    FairCurve::builder(a.clone())
        .fairness(Fairness::Time)
        .closed_form(closed)
        .transport_options(order)
        .build()
        .unwrap()
}

/// Area share of `{x : inside(x)}` by polar quadrature of the indicator
/// (midpoints in angle and radius, `r dr dth`), independent of the map.
fn area_share(a: &StarAnnulus, inside: impl Fn([f64; 2]) -> bool) -> f64 {
    let (m, k) = (2000, 400);
    let mut s = 0.0;
    for i in 0..m {
        let th = TAU * (i as f64 + 0.5) / m as f64;
        let (r1, r2) = (a.inner().eval(th), a.outer().eval(th));
        for q in 0..k {
            let r = r1 + (r2 - r1) * (q as f64 + 0.5) / k as f64;
            if inside([r * th.cos(), r * th.sin()]) {
                s += r * (r2 - r1) / k as f64;
            }
        }
    }
    s * TAU / m as f64 / a.area()
}

#[test]
fn time_shares_are_area_shares() {
    // samples every 0.02 of the length 1000 (the closed form's inverse is
    // a root-finding per sample: 0.005 took 4 s for the same errors)
    let a = lumpy();
    let c = time_fair(&a, true);
    assert_eq!(c.solver_name(), "closed-form");
    let pts: Vec<[f64; 2]> = c
        .samples(0.02, 1000.0)
        .unwrap()
        .map(|s| a.point(&s.unwrap().p))
        .collect();
    let naive = FairCurve::builder(a.clone())
        .naive(true)
        .fairness(Fairness::Time)
        .build()
        .unwrap();
    let naive_pts: Vec<[f64; 2]> = naive
        .samples(0.02, 1000.0)
        .unwrap()
        .map(|s| a.point(&s.unwrap().p))
        .collect();
    let share = |pts: &[[f64; 2]], f: &dyn Fn([f64; 2]) -> bool| {
        pts.iter().filter(|&&x| f(x)).count() as f64 / pts.len() as f64
    };
    let regions: Vec<Box<dyn Fn([f64; 2]) -> bool>> = vec![
        Box::new(|x: [f64; 2]| x[0] > -1.5),
        Box::new(|x: [f64; 2]| x[0] > 0.0),
        Box::new(|x: [f64; 2]| x[0] > 0.8),
        Box::new(|x: [f64; 2]| x[0] > 2.0),
        Box::new(|x: [f64; 2]| (x[0] - 1.2).hypot(x[1] + 0.5) < 0.9),
        Box::new(|x: [f64; 2]| x[0].hypot(x[1]) < 1.6),
    ];
    let mut worst_naive = 0.0_f64;
    for (i, f) in regions.iter().enumerate() {
        let area = area_share(&a, f);
        let time = share(&pts, f);
        assert!(
            (time - area).abs() < 3e-3,
            "region {i}: time {time} vs area {area}"
        );
        worst_naive = worst_naive.max((share(&naive_pts, f) - area).abs());
    }
    // the same check fails for the curve drawn straight in (p1, p2)
    assert!(
        worst_naive > 0.03,
        "the test must be able to fail: {worst_naive}"
    );
}

#[test]
fn closed_form_agrees_with_the_tabulated_transport() {
    let a = lumpy();
    let (closed, table) = (time_fair(&a, true), time_fair(&a, false));
    assert_eq!(table.solver_name(), "transport");
    let mut worst = 0.0_f64;
    for k in 0..400 {
        let t = 0.37 * k as f64;
        let (p, q) = (closed.params(t).unwrap(), table.params(t).unwrap());
        // the angle wraps: compare on the circle
        let d2 = (p[1] - q[1]).abs();
        worst = worst.max((p[0] - q[0]).abs()).max(d2.min(1.0 - d2));
    }
    assert!(worst < 1e-7, "{worst:e}");
    // both reports: the closed form's residual is rounding, the table's its interpolation error
    let rc = closed.fairness_report(50.0, 500).unwrap();
    let rt = table.fairness_report(50.0, 500).unwrap();
    assert_eq!(rc.solver, "closed-form");
    assert!(rc.residual.unwrap() < 1e-12, "{:?}", rc.residual);
    assert!(rt.residual.unwrap() < 1e-8, "{:?}", rt.residual);
    assert!((rc.speed.mean - rt.speed.mean).abs() < 1e-6 * rt.speed.mean);
    // the odometer's length is the Riemannian length of the mapped path
    let s_end = closed
        .samples(50.0, 50.0)
        .unwrap()
        .last()
        .unwrap()
        .unwrap()
        .s;
    let n = 50_000;
    let mut len = 0.0;
    let mut prev = a.point(&closed.params(0.0).unwrap());
    for i in 1..=n {
        let x = a.point(&closed.params(50.0 * i as f64 / n as f64).unwrap());
        len += (x[0] - prev[0]).hypot(x[1] - prev[1]);
        prev = x;
    }
    assert!((s_end - len).abs() < 1e-4 * len, "{s_end} vs {len}");
}
