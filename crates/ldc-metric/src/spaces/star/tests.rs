#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests

use super::*;
use crate::spec::Space;

/// R1 = 1 + 0.3 cos th + 0.1 sin 2 th, R2 = 2.5 + 0.4 sin th - 0.2 cos 3 th.
fn lumpy() -> StarAnnulus {
    StarAnnulus::new(
        Fourier::new(1.0, vec![0.3, 0.0], vec![0.0, 0.1]),
        Fourier::new(2.5, vec![0.0, 0.0, -0.2], vec![0.4]),
    )
    .unwrap()
}

#[test]
fn fourier_square_integral_and_derivative_are_exact() {
    let f = Fourier::new(0.7, vec![0.3, -0.2], vec![0.1, 0.4]);
    let sq = f.square();
    for k in 0..50 {
        let th = k as f64 * 0.13;
        assert!((sq.eval(th) - f.eval(th).powi(2)).abs() < 1e-14);
        // the integral against composite Simpson (error ~ h^4 ~ 1e-10)
        let n = 2000;
        let h = th / n as f64;
        let weight = |i: usize| match i {
            0 => 1.0,
            i if i == n => 1.0,
            i if i % 2 == 1 => 4.0,
            _ => 2.0,
        };
        let simpson: f64 = (0..=n)
            .map(|i| weight(i) * f.eval(i as f64 * h))
            .sum::<f64>()
            * h
            / 3.0;
        assert!((f.integral(th) - simpson).abs() < 1e-10);
        let e = 1e-6;
        let fd = (f.eval(th + e) - f.eval(th - e)) / (2.0 * e);
        assert!((f.deriv(th) - fd).abs() < 1e-8);
    }
}

#[test]
fn area_matches_quadrature() {
    let a = lumpy();
    // the trapezoid rule is exact for a trigonometric polynomial of degree < n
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
    // and the volume density integrates to it (Gauss-free: midpoint, smooth periodic in p2)
    let m = 400;
    let mut v = 0.0;
    for i in 0..m {
        for j in 0..m {
            let p = SVector::from([(i as f64 + 0.5) / m as f64, (j as f64 + 0.5) / m as f64]);
            v += a.volume_density(&p);
        }
    }
    let v = v / (m * m) as f64;
    assert!(
        (v - a.area()).abs() < 1e-9 * a.area(),
        "{v} vs {}",
        a.area()
    );
}

#[test]
fn theta_inverts_v() {
    let a = lumpy();
    assert_eq!(a.theta(0.0), 0.0);
    assert!((a.theta(1.0) - TAU).abs() < 1e-14);
    for k in 0..=100 {
        let v = k as f64 / 100.0;
        assert!((a.v_of(a.theta(v)) - v).abs() < 1e-15, "v = {v}");
    }
}

#[test]
fn closed_tensor_and_density_match_the_embedding() {
    let a = lumpy();
    for i in 0..=6 {
        for j in 0..=6 {
            let p = SVector::from([i as f64 / 6.0, j as f64 / 6.0]);
            let g = a.tensor(&p);
            let ind = a.induced_tensor(&p);
            assert!((g - ind).norm() < 1e-11 * ind.norm(), "{p}: {g} vs {ind}");
            let mu = crate::metric::determinant(&ind).sqrt();
            assert!((a.volume_density(&p) - mu).abs() < 1e-11 * mu);
        }
    }
    assert_eq!(a.dependence(), Dependence::Several);
    let circ = StarAnnulus::new(Fourier::constant(1.0), Fourier::constant(2.0)).unwrap();
    assert_eq!(circ.dependence(), Dependence::One(0));
    crate::check_dependence(&circ).unwrap();
}

#[test]
fn fair_map_pushes_the_square_to_the_area() {
    let a = lumpy();
    let e = 1e-6;
    for i in 0..=10 {
        for j in 0..=10 {
            let y = SVector::from([i as f64 / 10.0, j as f64 / 10.0]);
            let u = a.fair_map(&y);
            let jac = a.fair_jacobian(&y);
            // (mu / A)(T(y)) det DT(y) = 1
            let ratio = a.volume_density(&u) / a.area() * jac.determinant();
            assert!((ratio - 1.0).abs() < 1e-12, "{y}: {ratio}");
            assert!((a.fair_inverse(&u) - y).norm() < 1e-12, "{y}");
            // the Jacobian against central differences (inside the square)
            if (1..10).contains(&i) && (1..10).contains(&j) {
                let col = |k: usize| {
                    let mut hi = y;
                    let mut lo = y;
                    hi[k] += e;
                    lo[k] -= e;
                    (a.fair_map(&hi) - a.fair_map(&lo)) / (2.0 * e)
                };
                let fd = SMatrix::<f64, 2, 2>::from_columns(&[col(0), col(1)]);
                assert!((fd - jac).amax() < 1e-7, "{y}: {fd} vs {jac}");
            }
            // the map in the plane has determinant A in (y1, y2)
            let x = a.point(&u);
            let back = a.params(x).unwrap();
            assert!((back - u).norm() < 1e-12 || (u[1] == 1.0 && back[1] < 1e-12));
        }
    }
    // faces are fixed: walls stay walls, the seam stays the seam
    for t in [0.0, 0.3, 1.0] {
        assert_eq!(a.fair_map(&SVector::from([0.0, t]))[0], 0.0);
        assert!((a.fair_map(&SVector::from([1.0, t]))[0] - 1.0).abs() < 1e-15);
        assert_eq!(a.fair_map(&SVector::from([t, 0.0]))[1], 0.0);
        assert!((a.fair_map(&SVector::from([t, 1.0]))[1] - 1.0).abs() < 1e-15);
    }
}

#[test]
fn circular_annulus_in_closed_form() {
    // 1 < r < 2: Theta = 2 pi v, rho = sqrt(1 + 3 y1)
    let a = StarAnnulus::new(Fourier::constant(1.0), Fourier::constant(2.0)).unwrap();
    assert!((a.area() - 3.0 * PI).abs() < 1e-14);
    for (y1, y2) in [(0.0, 0.0), (0.5, 0.125), (1.0, 0.6), (0.25, 1.0)] {
        let u = a.fair_map(&SVector::from([y1, y2]));
        let x = a.point(&u);
        let (rho, th) = ((1.0 + 3.0 * y1).sqrt(), TAU * y2);
        assert!((x[0] - rho * th.cos()).abs() < 1e-14 && (x[1] - rho * th.sin()).abs() < 1e-14);
    }
}

#[test]
fn radii_are_validated() {
    let err = |i: Fourier, o: Fourier| StarAnnulus::new(i, o).unwrap_err().to_string();
    let e = err(Fourier::new(0.5, vec![0.6], vec![]), Fourier::constant(3.0));
    assert!(e.contains("R1(th) > 0") && e.contains("fails at th"), "{e}");
    // R2 - R1 = 0.5 + 0.6 sin th is smallest at 3 pi / 2
    let e = err(
        Fourier::constant(1.0),
        Fourier::new(1.5, vec![0.0], vec![0.6]),
    );
    assert!(e.contains("R2(th) - R1(th) > 0"), "{e}");
    let MetricError::Radius { reason, .. } = StarAnnulus::new(
        Fourier::constant(1.0),
        Fourier::new(1.5, vec![0.0], vec![0.6]),
    )
    .unwrap_err() else {
        panic!("not a radius error");
    };
    let th: f64 = reason["fails at th = ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((th - 1.5 * PI).abs() < 0.1, "{reason}");
    // positive but too close to zero to certify: 1e-13 + (1 + cos th)
    let e = err(
        Fourier::constant(1.0),
        Fourier::new(2.0 + 1e-13, vec![1.0], vec![]),
    );
    assert!(e.contains("cannot be certified"), "{e}");
    let e = err(
        Fourier::new(1.0, vec![f64::NAN], vec![]),
        Fourier::constant(2.0),
    );
    assert!(
        e.contains("inner radius R1") && e.contains("coefficient 1"),
        "{e}"
    );
    let e = err(
        Fourier::constant(1.0),
        Fourier::new(9.0, vec![0.0; MAX_HARMONIC + 1], vec![]),
    );
    assert!(e.contains("at most 16"), "{e}");
}

#[test]
fn specifications_parse_and_print() {
    let s: Space = "star-annulus".parse().unwrap();
    let Space::StarAnnulus(d) = &s else {
        panic!("{s:?}")
    };
    assert_eq!(d, &StarAnnulus::default());
    assert_eq!(s.to_string(), "star-annulus:r1=1,r2=2,r1c3=0.2,r2s2=0.3");
    let s: Space = "Star-Annulus:r1=0.8,R1C1=0.1,r2=2.5,r2s4=-0.2,r1c3=0,r2s2=0"
        .parse()
        .unwrap();
    let Space::StarAnnulus(a) = &s else {
        panic!("{s:?}")
    };
    assert_eq!(
        a.inner(),
        &Fourier::new(0.8, vec![0.1, 0.0, 0.0], vec![0.0, 0.0, 0.0])
    );
    assert_eq!(a.outer().ab(4), (0.0, -0.2));
    assert_eq!(a.outer().ab(2), (0.0, 0.0));
    // the printed form parses back to the same space
    assert_eq!(s.to_string().parse::<Space>().unwrap(), s);
    for (bad, says) in [
        ("star-annulus:r1c17=0.1", "r1cK, r1sK"),
        ("star-annulus:r3c1=0.1", "no parameter `r3c1`"),
        ("star-annulus:r1c1=0.1,R1C01=0.2", "given twice"),
        ("star-annulus:r1=2", "R2(th) - R1(th) > 0"),
        ("star-annulus:r2s5=x", "not a number"),
        ("star-annulus:r1=1,r1c1=1.5", "R1(th) > 0"),
    ] {
        let e = bad.parse::<Space>().unwrap_err().to_string();
        assert!(e.contains(says), "{bad}: {e}");
    }
}
