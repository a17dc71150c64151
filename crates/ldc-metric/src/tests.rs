use crate::*;
use approx::assert_relative_eq;
use nalgebra::{SMatrix, SVector};

fn grid2() -> Vec<SVector<f64, 2>> {
    let mut v = Vec::new();
    for i in 0..=6 {
        for j in 0..=6 {
            v.push(SVector::from([
                i as f64 / 6.0,
                j as f64 / 6.0 * 0.97 + 0.01,
            ]));
        }
    }
    v
}

fn close<const D: usize>(a: &SMatrix<f64, D, D>, b: &SMatrix<f64, D, D>, tol: f64) {
    let scale = b.norm().max(1.0);
    assert!((a - b).norm() <= tol * scale, "{a} vs {b}");
}

// The closed-form tensors against J^T J from AD of the embedding: two
// independent derivations of the same metric.
#[test]
fn closed_forms_match_induced_metrics() {
    let torus = Torus::default();
    let ann = Annulus::new(1.0, 2.5).unwrap();
    let sph = SphereZone::default();
    let arm = Arm2::default();
    for u in grid2() {
        close(&torus.tensor(&u), &torus.induced_tensor(&u), 1e-13);
        close(&ann.tensor(&u), &ann.induced_tensor(&u), 1e-13);
        close(&sph.tensor(&u), &sph.induced_tensor(&u), 1e-13);
        close(&arm.tensor(&u), &arm.induced_tensor(&u), 1e-13);
        assert!(torus.checked_tensor(&u).is_ok());
        assert!(arm.checked_tensor(&u).is_ok());
    }
    let so3 = So3Zone::default();
    for p in [[0.1, 0.2, 0.3], [0.7, 0.9, 0.05], [0.5, 0.5, 0.5]] {
        let u = SVector::from(p);
        // |dR|_F^2 = 2 |omega|^2: the induced metric is twice the bi-invariant one.
        close(&(so3.tensor(&u) * 2.0), &so3.induced_tensor(&u), 1e-13);
        let r = so3.embed(&u);
        let m = SMatrix::<f64, 3, 3>::from_row_slice(r.as_slice());
        close(&(m * m.transpose()), &SMatrix::identity(), 1e-14);
        assert_relative_eq!(metric::determinant(&m), 1.0, epsilon = 1e-14);
        // Haar density: sqrt(det g) = (2 pi)^2 (b1 - b0) sin(beta).
        let tau = 2.0 * std::f64::consts::PI;
        assert_relative_eq!(
            so3.volume_density(&u),
            tau * tau * 2.5 * so3.tilt(p[1]).sin(),
            max_relative = 1e-12
        );
    }
    // Euclidean cube: identity, embedding the identity map.
    let c = Euclidean::<3>::new([Topology::Periodic; 3]);
    let u = SVector::from([0.2, 0.4, 0.9]);
    close(&c.induced_tensor(&u), &SMatrix::identity(), 1e-15);
}

#[test]
fn arm_determinant_and_shear_identity() {
    let arm = Arm2::default();
    let (l1, l2) = arm.links();
    let tau = 2.0 * std::f64::consts::PI;
    for u in grid2() {
        let t2 = arm.elbow(u[1]);
        let det = (l1 * l2 * t2.sin()).powi(2) * (tau * 2.5).powi(2);
        assert_relative_eq!(
            metric::determinant(&arm.tensor(&u)),
            det,
            max_relative = 1e-12
        );
    }
}

#[test]
fn checks_name_the_point() {
    struct Bad;
    impl Metric<2> for Bad {
        fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
            SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, u[0])
        }
        fn topology(&self) -> [Topology; 2] {
            [Topology::Periodic; 2]
        }
        fn dependence(&self) -> Dependence {
            Dependence::One(0)
        }
        fn describe(&self) -> String {
            "bad".into()
        }
    }
    let e = Bad.checked_tensor(&SVector::from([0.5, 0.5])).unwrap_err();
    assert!(
        matches!(e, MetricError::NotPositiveDefinite { ref point } if point == &vec![0.5, 0.5])
    );
    assert!(e.to_string().contains("0.5"));
    assert!(matches!(
        Bad.checked_tensor(&SVector::from([1.5, 0.5])),
        Err(MetricError::OutOfRange { axis: 0, .. })
    ));
    assert!(matches!(
        Bad.checked_tensor(&SVector::from([f64::NAN, 0.5])),
        Err(MetricError::NonFinitePoint { axis: 0, .. })
    ));
    let u = SVector::from([0.5, 0.5]);
    let asym = SMatrix::<f64, 2, 2>::new(1.0, 0.1, 0.0, 1.0);
    assert!(matches!(
        check_tensor(&u, &asym),
        Err(MetricError::NotSymmetric { i: 1, j: 0, .. })
    ));
    let nan = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, f64::INFINITY);
    assert!(matches!(
        check_tensor(&u, &nan),
        Err(MetricError::NonFiniteTensor { .. })
    ));
}

#[test]
fn specs_parse_validate_and_round_trip() {
    for info in CATALOGUE {
        let s: Space = info.name.parse().unwrap();
        assert_eq!(s.info().name, info.name);
        let again: Space = s.to_string().parse().unwrap();
        assert_eq!(s, again);
    }
    assert_eq!(
        "torus".parse::<Space>().unwrap(),
        Space::Torus(Torus::default())
    );
    assert_eq!("cube:d=3".parse::<Space>().unwrap(), Space::Cube { d: 3 });
    assert_eq!(
        "arm2:l2=0.5".parse::<Space>().unwrap().to_string(),
        "arm2:l1=1,l2=0.5,t0=0.3,t1=2.8"
    );
    for bad in [
        "torus:a=1,b=2",
        "torus:b=0",
        "annulus:r0=2,r1=1",
        "annulus:r0=0",
        "sphere-zone:v0=0",
        "sphere-zone:v1=1",
        "so3-zone:b1=3.2",
        "arm2:t0=0",
        "arm2:l1=-1",
        "cube:d=2.5",
        "cube:d=0",
        "cube:d=9",
        "torus:a=nan",
        "torus:c=1",
        "torus:a=3,a=4",
        "torus:a",
        "torus:a=x",
        "klein",
        "cube-surface:a=1",
    ] {
        let e = bad.parse::<Space>();
        assert!(e.is_err(), "{bad} should fail");
    }
    let msg = "klein".parse::<Space>().unwrap_err().to_string();
    assert!(
        msg.contains("torus") && msg.contains("cube-surface"),
        "{msg}"
    );
    let msg = "torus:a=1,b=2".parse::<Space>().unwrap_err().to_string();
    assert!(
        msg.contains("a = 1") || msg.contains("a=1") || msg.contains("= 1"),
        "{msg}"
    );
}

// Rolling: the contact point moves continuously on the surface with unit
// speed (a wrong roll would make it jump across the cube), always lies on
// the face it names.
#[test]
fn rolling_is_continuous_and_on_the_surface() {
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    for dir in [[1.0, g], [-0.3, 1.0], [-1.0, -std::f64::consts::SQRT_2]] {
        let mut r = Roller::new([0.3, 0.6], dir).unwrap();
        let ds = 1e-3;
        let mut prev = r.at(0.0).unwrap();
        assert_eq!(prev.face, 4);
        let mut faces = std::collections::BTreeSet::new();
        for n in 1..20_000 {
            let p = r.at(n as f64 * ds).unwrap();
            let d: f64 = (0..3)
                .map(|i| (p.point[i] - prev.point[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            // Straight on a face: distance = ds; across an edge: at most ds.
            assert!(d <= ds * (1.0 + 1e-9), "jump {d} at step {n}");
            let (axis, side) = (p.face / 2, p.face % 2);
            assert_relative_eq!(p.point[axis], side as f64);
            assert!(p.point.iter().all(|x| (0.0..=1.0).contains(x)));
            faces.insert(p.face);
            prev = p;
        }
        assert_eq!(faces.len(), 6);
    }
    assert!(Roller::new([1.2, 0.0], [1.0, 1.0]).is_err());
    assert!(Roller::new([0.2, 0.0], [0.0, 0.0]).is_err());
    let mut r = Roller::new([0.2, 0.0], [1.0, 1.0]).unwrap();
    r.at(2.0).unwrap();
    assert!(r.at(1.0).is_err());
    assert!(r.at(f64::NAN).is_err());
    // The one-shot map agrees with the sequential one.
    let mut r = Roller::new([0.3, 0.6], [1.0, g]).unwrap();
    assert_eq!(
        r.at(123.4).unwrap(),
        roll([0.3, 0.6], [1.0, g], 123.4).unwrap()
    );
}

// Equidistribution on the cube surface (MATH.md 5): each face 1/6, and the
// region x > 0.8 (x > 0.3 on the centred cube) gets 0.3 of the length.
// Tolerance 0.004: MATH.md observed 0.1656..0.1676 at length 3000.
#[test]
fn rolling_equidistributes() {
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    let mut r = Roller::new([0.1, 0.2], [1.0, g]).unwrap();
    let ds = 0.01;
    let n = 300_000;
    let mut per_face = [0usize; 6];
    let mut high_x = 0usize;
    for i in 0..n {
        let p = r.at((i as f64 + 0.5) * ds).unwrap();
        per_face[p.face] += 1;
        high_x += usize::from(p.point[0] > 0.8);
    }
    for c in per_face {
        let f = c as f64 / n as f64;
        assert!((f - 1.0 / 6.0).abs() < 0.004, "{per_face:?}");
    }
    assert!((high_x as f64 / n as f64 - 0.3).abs() < 0.004);
}
