#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests

use super::*;
use std::f64::consts::PI;

/// A lumpy annulus: R1 = 1 + 0.3 cos th + 0.1 sin 2 th, R2 = 2.5 + 0.4 sin th - 0.2 cos 3 th.
fn lumpy() -> StarAnnulus {
    StarAnnulus::new(
        Fourier::new(1.0, vec![0.3, 0.0], vec![0.0, 0.1]),
        Fourier::new(2.5, vec![0.0, 0.0, -0.2], vec![0.4]),
    )
    .unwrap()
}

#[test]
fn fourier_square_and_integral_are_exact() {
    let f = Fourier::new(0.7, vec![0.3, -0.2], vec![0.1, 0.4]);
    let sq = f.square();
    for k in 0..50 {
        let th = k as f64 * 0.13;
        assert!((sq.eval(th) - f.eval(th).powi(2)).abs() < 1e-14);
        // the integral against Simpson's rule
        let n = 2000;
        let h = th / n as f64;
        let simpson: f64 = (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f.eval(i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        assert!((f.integral(th) - simpson).abs() < 1e-10); // Simpson: h^4 ~ 1e-10
                                                           // the derivative against a central difference
        let e = 1e-6;
        let fd = (f.eval(th + e) - f.eval(th - e)) / (2.0 * e);
        assert!((f.deriv(th) - fd).abs() < 1e-8);
    }
}

#[test]
fn area_matches_quadrature() {
    let a = lumpy();
    // trapezoid on a periodic trigonometric polynomial is exact for enough points
    let n = 64;
    let q: f64 = (0..n)
        .map(|i| {
            let th = TAU * i as f64 / n as f64;
            0.5 * (a.outer().eval(th).powi(2) - a.inner().eval(th).powi(2))
        })
        .sum::<f64>()
        * TAU
        / n as f64;
    assert!((a.area() - q).abs() < 1e-13, "{} vs {q}", a.area());
    assert!((a.v_of(TAU) - 1.0).abs() < 1e-15);
}

#[test]
fn theta_inverts_v() {
    let a = lumpy();
    assert_eq!(a.theta(0.0).unwrap(), 0.0);
    assert!((a.theta(1.0).unwrap() - TAU).abs() < 1e-14);
    for k in 0..=100 {
        let v = k as f64 / 100.0;
        let th = a.theta(v).unwrap();
        assert!((a.v_of(th) - v).abs() < 1e-15, "v = {v}");
    }
    assert!(a.theta(1.5).is_err() && a.map(-0.1, 0.5).is_err());
}

#[test]
fn jacobian_determinant_is_the_area() {
    let a = lumpy();
    let e = 1e-6;
    for i in 1..10 {
        for j in 1..10 {
            let (u, v) = (i as f64 / 10.0, j as f64 / 10.0);
            let jac = a.jacobian(u, v).unwrap();
            assert!(
                (jac.determinant() - a.area()).abs() < 1e-12 * a.area(),
                "({u}, {v})"
            );
            // finite differences of the map
            let du = |s: f64| a.map(u + s, v).unwrap();
            let dv = |s: f64| a.map(u, v + s).unwrap();
            let cu = [
                (du(e)[0] - du(-e)[0]) / (2.0 * e),
                (du(e)[1] - du(-e)[1]) / (2.0 * e),
            ];
            let cv = [
                (dv(e)[0] - dv(-e)[0]) / (2.0 * e),
                (dv(e)[1] - dv(-e)[1]) / (2.0 * e),
            ];
            let fd = Matrix2::new(cu[0], cv[0], cu[1], cv[1]);
            assert!((fd - jac).abs().max() < 1e-6, "({u}, {v}): {fd} vs {jac}");
            assert!((fd.determinant() - a.area()).abs() < 1e-6 * a.area());
            // and the inverse map
            let back = a.inverse(a.map(u, v).unwrap()).unwrap();
            assert!((back[0] - u).abs() < 1e-12 && (back[1] - v).abs() < 1e-12);
        }
    }
}

/// Area share of `{x : x_0 > c}` by polar quadrature: for each angle the
/// radial integral of r dr over `R1 < r < R2`, `r cos th > c`.
fn half_plane_share(a: &StarAnnulus, c: f64) -> f64 {
    let n = 200_000;
    let mut s = 0.0;
    for i in 0..n {
        let th = TAU * (i as f64 + 0.5) / n as f64;
        let (r1, r2) = (a.inner().eval(th), a.outer().eval(th));
        let cs = th.cos();
        let lo = if cs > 0.0 {
            r1.max(c / cs)
        } else if c < 0.0 {
            r1
        } else {
            r2
        };
        let hi = if cs < 0.0 && c < 0.0 {
            r2.min(c / cs)
        } else {
            r2
        };
        if hi > lo {
            s += 0.5 * (hi * hi - lo * lo);
        }
    }
    s * TAU / n as f64 / a.area()
}

#[test]
fn time_shares_are_area_shares() {
    let a = lumpy();
    let curve = AnnulusCurve::new(&a, &AnnulusCurveOptions::default()).unwrap();
    let pts: Vec<CurvePoint> = curve
        .samples(0.005, 2000.0)
        .unwrap()
        .map(|p| p.unwrap())
        .collect();
    for c in [-1.5, 0.0, 0.8, 2.0] {
        let time = pts.iter().filter(|p| p.x[0] > c).count() as f64 / pts.len() as f64;
        let area = half_plane_share(&a, c);
        assert!(
            (time - area).abs() < 3e-3,
            "x > {c}: time {time} vs area {area}"
        );
    }
    // a disc off the centre: area share by the inverse map on a fine grid of (u, v)
    let inside = |x: [f64; 2]| (x[0] - 1.2).hypot(x[1] + 0.5) < 0.9;
    let time = pts.iter().filter(|p| inside(p.x)).count() as f64 / pts.len() as f64;
    let n = 600;
    let mut hit = 0usize;
    for i in 0..n {
        for j in 0..n {
            let x = a
                .map((i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64)
                .unwrap();
            hit += usize::from(inside(x));
        }
    }
    let by_map = hit as f64 / (n * n) as f64;
    // the same share by polar quadrature of the region's indicator
    let m = 2000;
    let mut s = 0.0;
    for i in 0..m {
        let th = TAU * (i as f64 + 0.5) / m as f64;
        let (r1, r2) = (a.inner().eval(th), a.outer().eval(th));
        let k = 400;
        for q in 0..k {
            let r = r1 + (r2 - r1) * (q as f64 + 0.5) / k as f64;
            if inside([r * th.cos(), r * th.sin()]) {
                s += r * (r2 - r1) / k as f64;
            }
        }
    }
    let by_area = s * TAU / m as f64 / a.area();
    assert!((by_map - by_area).abs() < 2e-3, "{by_map} vs {by_area}");
    assert!(
        (time - by_area).abs() < 3e-3,
        "time {time} vs area {by_area}"
    );
    assert!(by_area > 0.05);
}

#[test]
fn circular_annulus_in_closed_form() {
    // 1 < r < 2: Theta = 2 pi v, rho = sqrt(1 + 3 u)
    let a = StarAnnulus::new(Fourier::constant(1.0), Fourier::constant(2.0)).unwrap();
    for (u, v) in [(0.0, 0.0), (0.5, 0.125), (1.0, 0.6), (0.25, 1.0)] {
        let x = a.map(u, v).unwrap();
        let (rho, th) = ((1.0 + 3.0 * u).sqrt(), TAU * v);
        assert!((x[0] - rho * th.cos()).abs() < 1e-14 && (x[1] - rho * th.sin()).abs() < 1e-14);
    }
    assert!((a.area() - 3.0 * PI).abs() < 1e-14);
}

#[test]
fn radii_are_validated() {
    let e =
        StarAnnulus::new(Fourier::new(0.5, vec![0.6], vec![]), Fourier::constant(3.0)).unwrap_err();
    assert!(
        matches!(
            e,
            AnnulusError::Radii {
                what: "R1(th) > 0",
                ..
            }
        ),
        "{e}"
    );
    let e = StarAnnulus::new(
        Fourier::constant(1.0),
        Fourier::new(1.5, vec![0.0], vec![0.6]),
    )
    .unwrap_err();
    let AnnulusError::Radii { what, theta, .. } = e else {
        panic!("{e}");
    };
    // R2 - R1 = 0.5 + 0.6 sin th is smallest at 3 pi / 2
    assert_eq!(what, "R2(th) - R1(th) > 0");
    assert!((theta - 1.5 * PI).abs() < 0.1);
    // positive but too close to zero to certify: 1e-13 + (1 + cos th)
    let e = StarAnnulus::new(
        Fourier::constant(1.0),
        Fourier::new(2.0 + 1e-13, vec![1.0], vec![]),
    )
    .unwrap_err();
    assert!(matches!(e, AnnulusError::Uncertified { .. }), "{e}");
    let e = StarAnnulus::new(
        Fourier::new(1.0, vec![f64::NAN], vec![]),
        Fourier::constant(2.0),
    )
    .unwrap_err();
    assert!(matches!(
        e,
        AnnulusError::NotFinite {
            which: "inner",
            index: 1,
            ..
        }
    ));
    // a bad curve direction is the cube crate's error
    let a = lumpy();
    let o = AnnulusCurveOptions {
        direction: [0.0, 1.0],
        ..Default::default()
    };
    assert!(matches!(
        AnnulusCurve::new(&a, &o),
        Err(AnnulusError::Cube(_))
    ));
}
