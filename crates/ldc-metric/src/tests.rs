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
    let c = Euclidean::<3>::new([Boundary::Wrap; 3]);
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
        fn boundaries(&self) -> [Boundary; 2] {
            [Boundary::Wrap; 2]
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
        // `urdf:FILE` names a file (its specs are tested with real files
        // in ldc-robot's and the CLI's tests)
        if info.name == "urdf" {
            continue;
        }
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
        "cube:d=17",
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
    // Names and keys in any case; the cube's one dimension limit.
    assert_eq!(
        "Torus".parse::<Space>().unwrap(),
        Space::Torus(Torus::default())
    );
    assert_eq!("CUBE:D=3".parse::<Space>().unwrap(), Space::Cube { d: 3 });
    assert_eq!(
        " Sphere-Zone : V0=0.1 "
            .parse::<Space>()
            .unwrap()
            .to_string(),
        "sphere-zone:v0=0.1,v1=0.8"
    );
    assert_eq!(
        format!("cube:d={MAX_CUBE_DIM}").parse::<Space>().unwrap(),
        Space::Cube { d: 16 }
    );
    let msg = "cube:d=17".parse::<Space>().unwrap_err().to_string();
    assert!(msg.contains("1..=16"), "{msg}");
    let msg = "torus:A=3,a=4".parse::<Space>().unwrap_err().to_string();
    assert!(msg.contains("twice"), "{msg}");
    let msg = "torus:c=1".parse::<Space>().unwrap_err().to_string();
    assert!(msg.contains("valid parameters are a, b"), "{msg}");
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

// A declared dependence is checked: the built-in spaces pass, a metric that
// claims more than it does fails naming the axis, `Several` is not checked.
#[test]
fn declared_dependence_is_checked() {
    assert!(check_dependence(&Torus::default()).is_ok());
    assert!(check_dependence(&Annulus::default()).is_ok());
    assert!(check_dependence(&SphereZone::default()).is_ok());
    assert!(check_dependence(&So3Zone::default()).is_ok());
    assert!(check_dependence(&Arm2::default()).is_ok());
    assert!(check_dependence(&Euclidean::<5>::new([Boundary::Wrap; 5])).is_ok());
    struct Claims(Dependence);
    impl Metric<3> for Claims {
        fn tensor(&self, u: &SVector<f64, 3>) -> SMatrix<f64, 3, 3> {
            // depends on p1 strongly and on p3 slightly (1e-6 relative)
            let mut g = SMatrix::<f64, 3, 3>::identity() * (2.0 + u[0]);
            g[(1, 1)] += 1e-6 * u[2];
            g
        }
        fn boundaries(&self) -> [Boundary; 3] {
            [Boundary::Wrap; 3]
        }
        fn dependence(&self) -> Dependence {
            self.0
        }
        fn describe(&self) -> String {
            "claims".into()
        }
    }
    let e = check_dependence(&Claims(Dependence::One(0))).unwrap_err();
    assert!(
        matches!(e, MetricError::Dependence { axis: 2, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("axis p3"), "{e}");
    let e = check_dependence(&Claims(Dependence::Constant)).unwrap_err();
    assert!(
        matches!(e, MetricError::Dependence { axis: 0, .. }),
        "{e:?}"
    );
    let e = check_dependence(&Claims(Dependence::One(1))).unwrap_err();
    assert!(
        matches!(e, MetricError::Dependence { axis: 0, .. }),
        "{e:?}"
    );
    assert!(check_dependence(&Claims(Dependence::Several)).is_ok());
    assert!(matches!(
        check_dependence(&Claims(Dependence::One(3))),
        Err(MetricError::DependenceAxis {
            axis: 3,
            dim: 3,
            ..
        })
    ));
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

// Equidistribution on the cube surface (docs/MATH.md section 5.4): each face 1/6, and the
// region x > 0.8 (x > 0.3 on the centred cube) gets 0.3 of the length.
// Tolerance 0.004: docs/MATH.md section 5.4 reports 0.1656..0.1676 at length 3000.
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

fn grid3() -> Vec<SVector<f64, 3>> {
    let mut v = Vec::new();
    for i in 0..5 {
        for j in 0..5 {
            for k in 0..5 {
                v.push(SVector::from([
                    i as f64 / 5.0 + 0.03,
                    j as f64 / 5.0 + 0.07,
                    k as f64 / 5.0 + 0.11,
                ]));
            }
        }
    }
    v
}

// The three-link arm: the closed-form kinetic metric against J^T J of the
// mass-weighted link ends by AD, positive definite everywhere, and its
// volume density against the Cauchy-Binet formula
// det(A^T W A) = sum over 3-row subsets S of w_S det(A_S)^2 (A the 6 x 3
// Jacobian of the link ends, W the masses): independent of both.
#[test]
fn arm3_closed_form_definiteness_and_volume() {
    let other = Arm3::new([0.5, 1.3, 0.9], [0.2, 2.0, 0.05]).unwrap();
    for arm in [Arm3::default(), other] {
        let links = arm.links();
        let m = arm.masses();
        let w = [m[0], m[0], m[1], m[1], m[2], m[2]];
        for u in grid3() {
            let g = arm.tensor(&u);
            close(&g, &links.induced_tensor(&u), 1e-13);
            assert!(arm.checked_tensor(&u).is_ok(), "{u}");
            let a = links.jacobian(&u); // rows scaled by sqrt(m)
            let mut cb = 0.0;
            for r0 in 0..6 {
                for r1 in r0 + 1..6 {
                    for r2 in r1 + 1..6 {
                        let s = SMatrix::<f64, 3, 3>::from_rows(&[
                            a.row(r0).into_owned(),
                            a.row(r1).into_owned(),
                            a.row(r2).into_owned(),
                        ]);
                        cb += s.determinant().powi(2);
                    }
                }
            }
            assert_relative_eq!(arm.volume_density(&u), cb.sqrt(), max_relative = 1e-11);
            // the weighted Jacobian carries sqrt(m): the end-effector rows
            // are the last two divided by sqrt(m3)
            let e = arm.jacobian(&u);
            for c in 0..3 {
                assert_relative_eq!(e[(0, c)] * w[4].sqrt(), a[(4, c)], epsilon = 1e-13);
            }
        }
    }
    assert!(Arm3::new([1.0, 0.0, 1.0], [1.0; 3]).is_err());
    assert!(Arm3::new([1.0; 3], [1.0, 1.0, 0.0]).is_err());
    assert!(Arm3::new([1.0; 3], [1.0, f64::NAN, 1.0]).is_err());
}

// For two links the same kinetic metric depends on the elbow angle only
// and is the textbook formula; with the whole mass at the end effector it
// is the end-effector metric of Arm2 (an independent closed form); the
// three-link metric with m3 = 0 restricts to the two-link one; and the
// three-link metric never depends on the base angle q1.
#[test]
fn arm_kinetic_metric_cross_checks() {
    let (l, m) = ([1.0, 0.7], [0.8, 1.3]);
    for q2 in [0.1, 1.0, 2.5, 4.0] {
        let want = |q1: f64| {
            let mk = planar_arm_kinetic_metric(&l, &m, &[q1, q2]);
            let c = q2.cos();
            let m11 =
                m[0] * l[0] * l[0] + m[1] * (l[0] * l[0] + l[1] * l[1] + 2.0 * l[0] * l[1] * c);
            let m12 = m[1] * (l[1] * l[1] + l[0] * l[1] * c);
            let m22 = m[1] * l[1] * l[1];
            close(&mk, &SMatrix::<f64, 2, 2>::new(m11, m12, m12, m22), 1e-14);
            // det = l1^2 l2^2 m2 (m1 + m2 sin^2 q2)
            let det = (l[0] * l[1]).powi(2) * m[1] * (m[0] + m[1] * q2.sin().powi(2));
            assert_relative_eq!(metric::determinant(&mk), det, max_relative = 1e-12);
            mk
        };
        close(&want(0.3), &want(2.9), 1e-14);
    }
    let arm2 = Arm2::default();
    let (l1, l2) = arm2.links();
    let (t0, t1) = arm2.zone();
    let tau = 2.0 * std::f64::consts::PI;
    for u in grid2() {
        let q = [tau * u[0], arm2.elbow(u[1])];
        let mk = planar_arm_kinetic_metric(&[l1, l2], &[0.0, 1.0], &q);
        let s = SMatrix::<f64, 2, 2>::new(tau, 0.0, 0.0, t1 - t0);
        close(&(s * mk * s), &arm2.tensor(&u), 1e-13);
    }
    let (l3, m3) = ([1.0, 0.8, 0.6], [1.0, 0.7, 0.0]);
    for q in [[0.2, 1.1, 2.0], [3.0, -0.5, 0.7]] {
        let big = planar_arm_kinetic_metric(&l3, &m3, &q);
        let small = planar_arm_kinetic_metric(&[1.0, 0.8], &[1.0, 0.7], &[q[0], q[1]]);
        close(&big.fixed_view::<2, 2>(0, 0).into_owned(), &small, 1e-14);
    }
    let arm = Arm3::default();
    for u in grid3() {
        let mut v = u;
        v[0] = (u[0] + 0.37).fract();
        close(&arm.tensor(&u), &arm.tensor(&v), 1e-14);
    }
}

// Terrain: closed-form tensor against J^T J of (x, y, h) by AD, its
// gradient against the AD Jacobian, the volume density against
// sqrt(1 + |grad h|^2) (matrix determinant lemma), positive definite.
#[test]
fn terrain_closed_form_and_volume() {
    for t in [Terrain::default(), Terrain::new(0.3).unwrap()] {
        for u in grid2() {
            close(&t.tensor(&u), &t.induced_tensor(&u), 1e-13);
            let j = t.jacobian(&u);
            let [hx, hy] = t.gradient(&u);
            assert_relative_eq!(j[(2, 0)], hx, epsilon = 1e-13);
            assert_relative_eq!(j[(2, 1)], hy, epsilon = 1e-13);
            assert_relative_eq!(
                t.volume_density(&u),
                (1.0 + hx * hx + hy * hy).sqrt(),
                max_relative = 1e-13
            );
            assert!(t.checked_tensor(&u).is_ok());
            assert_relative_eq!(t.embed(&u)[2], t.height(&u), epsilon = 1e-15);
        }
    }
    // the documented largest slope 12.95 A
    let t = Terrain::default();
    let mut best: f64 = 0.0;
    for i in 0..200 {
        for j in 0..200 {
            let [hx, hy] = t.gradient(&SVector::from([i as f64 / 200.0, j as f64 / 200.0]));
            best = best.max(hx.hypot(hy));
        }
    }
    assert!((best / t.amp() - 12.95).abs() < 0.01, "{best}");
    assert!(Terrain::new(-0.1).is_err() && Terrain::new(f64::INFINITY).is_err());
    assert_eq!(
        Terrain::new(0.0).unwrap().dependence(),
        Dependence::Constant
    );
    assert!(check_dependence(&Terrain::new(0.0).unwrap()).is_ok());
}

/// Whether the tensor changes along `axis` (sampled like check_dependence).
fn varies<M: Metric<D>, const D: usize>(m: &M, axis: usize) -> bool {
    let base = SVector::<f64, D>::from_fn(|i, _| (0.137 + 0.293 * i as f64).fract());
    let g0 = m.tensor(&base);
    [0.0, 0.231, 0.618, 0.905].iter().any(|&t| {
        let mut u = base;
        u[axis] = t;
        (m.tensor(&u) - g0).amax() > 1e-9 * g0.amax()
    })
}

fn varying_axes<M: Metric<D>, const D: usize>(m: &M) -> Vec<usize> {
    (0..D).filter(|&a| varies(m, a)).collect()
}

/// The visitor of the test below: the axes the typed metric varies along
/// (none for the rolled cube surface), and the default direction is
/// usable (finite, every component non-zero, as a direction must be).
struct VaryingAxes;

impl crate::SpaceVisitor for VaryingAxes {
    type Output = Vec<usize>;
    fn metric<M, const D: usize, const E: usize>(self, m: M) -> Vec<usize>
    where
        M: Metric<D> + crate::Embedding<D, E> + Clone + Send + Sync + 'static,
    {
        let a = m.default_direction();
        assert!(a.iter().all(|x| x.is_finite() && *x != 0.0), "{a:?}");
        varying_axes(&m)
    }
    fn rolled(self) -> Vec<usize> {
        vec![]
    }
}

// The catalogue's `depends` field is what the metrics do, for every space.
#[test]
fn catalogue_depends_matches_the_metrics() {
    for info in CATALOGUE {
        // `urdf:FILE` names a file (its specs are tested with real files
        // in ldc-robot's and the CLI's tests)
        if info.name == "urdf" {
            continue;
        }
        let s: Space = info.name.parse().unwrap();
        let axes = s.visit(VaryingAxes).unwrap();
        assert_eq!(axes, info.depends, "{}", info.name);
        assert_eq!(
            s.dim().to_string(),
            info.dim.replace('d', "2"),
            "{}",
            info.name
        );
    }
    assert_eq!(
        "arm3:L3=0.5,m1=2".parse::<Space>().unwrap().to_string(),
        "arm3:l1=1,l2=0.8,l3=0.5,m1=2,m2=0.7,m3=0.4"
    );
    assert!("arm3:m2=0".parse::<Space>().is_err());
    assert!("terrain:amp=-1".parse::<Space>().is_err());
    assert_eq!(
        "Terrain:AMP=0.2".parse::<Space>().unwrap(),
        Space::Terrain(Terrain::new(0.2).unwrap())
    );
    let info = "arm3".parse::<Space>().unwrap().info();
    assert_eq!(info.depends_text(), "p2, p3");
}
