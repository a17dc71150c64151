use crate::*;
use approx::assert_relative_eq;
use ldc_metric::{Annulus, Arm2, Boundary, Metric, So3Zone, SphereZone, Torus};
use nalgebra::SVector;
use std::f64::consts::PI;

fn golden() -> f64 {
    (5.0_f64.sqrt() - 1.0) / 2.0
}

fn solve<M: Metric<D> + Clone, const D: usize>(m: &M, a: [f64; D]) -> Reparam<M, D> {
    Reparam::solve(m, &SVector::from(a), &SolveOptions::default()).unwrap()
}

/// Shooting and quadrature agree on q and on h at a few points (1e-10),
/// and the table inverse is consistent.
fn cross_check<M: Metric<D> + Clone, const D: usize>(r: &Reparam<M, D>) {
    let ws = [0.1, 0.25, 0.5, 0.75, 0.9];
    let shot = r.shoot(&ws).unwrap();
    assert_relative_eq!(shot.q, r.q(), max_relative = 1e-10);
    for (w, h) in ws.iter().zip(&shot.h) {
        assert!((r.h(*w) - h).abs() < 1e-10, "w = {w}: {} vs {h}", r.h(*w));
    }
    assert!(shot.end_error.abs() < 1e-10);
    for i in 0..=100 {
        let w = i as f64 / 100.0;
        assert!((r.w(r.h(w)) - w).abs() < 1e-12);
        // h' from the formula against the reciprocal of dw/dh at h(w).
        let h = r.h(w);
        assert_relative_eq!(r.h_prime(w) * r.dw_dh(h), 1.0, max_relative = 1e-12);
    }
    assert!(r.residual() < 1e-9, "residual {}", r.residual());
}

#[test]
fn torus_reference_values() {
    let t = Torus::default();
    let r = solve(&t, [1.0, golden()]);
    assert!((r.q() - 0.2762017631668548).abs() < 1e-12);
    assert!((r.h(0.25) - 0.23896911401312268).abs() < 1e-12);
    // Periodic reparametrised axis: h'(0) = h'(1) (smooth seam).
    assert!((r.h_prime(0.0) - 0.9500447723918934).abs() < 1e-12);
    assert!((r.h_prime(1.0) - 0.9500447723918934).abs() < 1e-12);
    assert!((r.max_feasible_ratio() - 1.3476623123626543).abs() < 1e-9);
    assert!(!r.sheared());
    cross_check(&r);
    let r = solve(&t, [1.0, 2.0_f64.sqrt() - 1.0]);
    assert!((r.q() - 0.3968402868055655).abs() < 1e-12);
    assert!((r.h(0.25) - 0.24500412591584408).abs() < 1e-12);
    assert!(feasibility(&t, &SVector::from([1.0, 1.0]))
        .unwrap()
        .feasible());
    let e = Reparam::solve(&t, &SVector::from([1.0, 1.5]), &SolveOptions::default()).unwrap_err();
    match &e {
        FairError::Infeasible {
            axis, max_ratio, ..
        } => {
            assert_eq!(*axis, 1);
            assert!((max_ratio - 1.3476623123626543).abs() < 1e-9);
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("1.347662"), "{e}");
}

// The largest feasible ratio is computed from the linearity of W(q_min) in
// |a_k|; check it against solving just inside and just outside.
#[test]
fn feasibility_limit_is_sharp() {
    let t = Torus::default();
    let m = feasibility(&t, &SVector::from([1.0, 0.3]))
        .unwrap()
        .max_ratio;
    assert!((m - 1.3476623123626543).abs() < 1e-9);
    assert!(feasibility(&t, &SVector::from([1.0, m * (1.0 - 1e-6)]))
        .unwrap()
        .feasible());
    assert!(!feasibility(&t, &SVector::from([1.0, m * (1.0 + 1e-6)]))
        .unwrap()
        .feasible());
    let ann = Annulus::default();
    let f = feasibility(&ann, &SVector::from([1.0, 0.1])).unwrap();
    assert!(!f.feasible());
    let g = feasibility(
        &ann,
        &SVector::from([f.max_ratio * 0.1 * (1.0 - 1e-6), 0.1]),
    )
    .unwrap();
    assert!(g.feasible() && g.w_qmin > 0.999);
    // ... and a solution exists just inside the limit.
    let r = Reparam::solve(
        &ann,
        &SVector::from([f.max_ratio * 0.1 * 0.99, 0.1]),
        &SolveOptions::default(),
    )
    .unwrap();
    assert!(r.residual() < 1e-9);
}

// Eq. 31 in normalised coordinates: with c = 2 pi q a2 and
// sigma(r) = sqrt(c^2 r^2 - 1), w(r) = a1/(2 pi a2) [sigma - atan sigma]_{r0}^{r}.
#[test]
fn annulus_reference_and_closed_form() {
    let ann = Annulus::default();
    let r = solve(&ann, [0.3, 0.1]);
    assert!((r.q() - 3.5190552962061807).abs() < 1e-11);
    assert!((r.h(0.5) - 0.5094706807609709).abs() < 1e-12);
    cross_check(&r);
    for (a1, a2, r0, r1) in [(0.3, 0.1, 1.0, 2.0), (0.5, 1.0, 0.5, 3.0)] {
        let ann = Annulus::new(r0, r1).unwrap();
        let rep = solve(&ann, [a1, a2]);
        let w_closed = |q: f64, rad: f64| {
            let c = 2.0 * PI * q * a2;
            let sig = |x: f64| (c * c * x * x - 1.0).sqrt();
            a1 / (2.0 * PI * a2) * ((sig(rad) - sig(rad).atan()) - (sig(r0) - sig(r0).atan()))
        };
        let qlo = 1.0 / (2.0 * PI * a2 * r0) * (1.0 + 1e-12);
        let q = ldc_ode::brent(
            |q: f64| w_closed(q, r1) - 1.0,
            qlo,
            1e3,
            &ldc_ode::RootOptions::xtol(1e-15),
        )
        .unwrap()
        .x;
        assert_relative_eq!(rep.q(), q, max_relative = 1e-10);
        for i in 0..=20 {
            let h = i as f64 / 20.0;
            assert!((rep.w(h) - w_closed(q, ann.radius(h))).abs() < 1e-12);
            assert!((rep.h(w_closed(q, ann.radius(h))) - h).abs() < 1e-12);
        }
    }
}

#[test]
fn sphere_zone_reference() {
    let s = SphereZone::default();
    let r = solve(&s, [1.0, 1.0]);
    assert!((r.q() - 0.5644342861310907).abs() < 1e-12);
    assert!((r.h(0.25) - 0.25425175534072914).abs() < 1e-12);
    cross_check(&r);
}

#[test]
fn arm2_shear_and_reference() {
    let arm = Arm2::default();
    let r = solve(&arm, [1.0, golden()]);
    assert!(r.sheared());
    assert!(
        (r.w_qmin() - 0.26).abs() < 0.005,
        "W(q_min) = {}",
        r.w_qmin()
    );
    cross_check(&r);
    // The shear turns the shoulder angle into the polar angle of the end
    // effector: s(h) = [atan2(l2 sin t2, l1 + l2 cos t2)]_{t0}^{t2} / (2 pi).
    let (l1, l2) = arm.links();
    let psi = |t2: f64| (l2 * t2.sin()).atan2(l1 + l2 * t2.cos());
    for i in 0..=20 {
        let h = i as f64 / 20.0;
        let want = (psi(arm.elbow(h)) - psi(arm.elbow(0.0))) / (2.0 * PI);
        assert!((r.shear(h)[0] - want).abs() < 1e-12);
        assert!(r.shear(h)[1].abs() < 1e-300);
        let y = SVector::from([0.37, h]);
        let back = r.from_original(&r.to_original(&y));
        assert!((back - y).norm() < 1e-12);
    }
}

#[test]
fn so3_zone_reference() {
    let s = So3Zone::default();
    let p = 1.324_717_957_244_746_f64;
    let r = solve(&s, [1.0, 1.0 / p, 1.0 / (p * p)]);
    assert!(
        !r.sheared(),
        "the cross term is between the periodic axes only"
    );
    assert!(
        (r.w_qmin() - 0.68).abs() < 0.005,
        "W(q_min) = {}",
        r.w_qmin()
    );
    cross_check(&r);
}

#[test]
fn q_statistics_of_the_naive_parametrisation() {
    let t = Torus::default();
    let a = SVector::from([1.0, golden()]);
    let st = q_stats(&t, &a, 64).unwrap();
    // Independent: Q = sqrt(g11 a1^2 + g22 a2^2) / (sqrt(g11 g22) a1 a2)
    // is monotone in R = a + b cos: extremes at R = 1 and R = 3.
    let qf = |rr: f64| {
        let (g11, g22) = (4.0 * PI * PI * rr * rr, 4.0 * PI * PI);
        (g11 + g22 * a[1] * a[1]).sqrt() / ((g11 * g22).sqrt() * a[1])
    };
    assert_relative_eq!(st.max, qf(1.0), max_relative = 1e-12);
    assert_relative_eq!(st.min, qf(3.0), max_relative = 1e-12);
    assert_eq!(st.points, 65 * 65);
    let e = ldc_metric::Euclidean::<2>::new([Boundary::Wrap; 2]);
    let st = q_stats(&e, &a, 8).unwrap();
    assert_relative_eq!(st.ratio, 1.0, max_relative = 1e-14);
    assert!(q_stats(&t, &SVector::from([1.0, 0.0]), 8).is_err());
    assert!(q_stats(&t, &SVector::from([1.0, f64::NAN]), 8).is_err());
    assert!(q_stats(&t, &a, 0).is_err());
    assert_relative_eq!(
        q_at(&t, &SVector::from([0.2, 0.5]), &a).unwrap(),
        qf(1.0),
        max_relative = 1e-12
    );
}

#[test]
fn folded_arc_length_is_exact() {
    // Smooth and periodic, so the brute-force Simpson sum has no jumps.
    let rho = |w: f64| 2.0 + (2.0 * PI * w).cos() + 0.3 * w * (1.0 - w);
    for rule in [Boundary::Wrap, Boundary::Reflect] {
        for (x0, ak) in [(0.2, 0.3), (0.7, -0.45)] {
            let arc = FoldedArc::new(rho, rule, x0, ak).unwrap();
            // Brute force: composite Simpson over many small steps.
            let fold = |t: f64| match rule {
                Boundary::Wrap => t - t.floor(),
                Boundary::Reflect => {
                    let m = t.rem_euclid(2.0);
                    1.0 - (1.0 - m).abs()
                }
            };
            let s_end = 7.3;
            let n = 200_000;
            let hs = s_end / n as f64;
            let mut acc = 0.0;
            for i in 0..n {
                let a = i as f64 * hs;
                let f = |s: f64| rho(fold(x0 + s * ak));
                acc += hs / 6.0 * (f(a) + 4.0 * f(a + hs / 2.0) + f(a + hs));
            }
            assert!(
                (arc.length(s_end) - acc).abs() < 1e-7,
                "{} vs {acc}",
                arc.length(s_end)
            );
            for s in [0.0, 0.5, 3.0, 7.3, 1234.5] {
                assert_relative_eq!(
                    arc.cube_arc(arc.length(s)).unwrap(),
                    s,
                    max_relative = 1e-12,
                    epsilon = 1e-13
                );
            }
        }
    }
    assert!(FoldedArc::new(rho, Boundary::Wrap, 0.2, 0.0).is_err());
}

// The solve checks the declared dependence: a torus whose tensor also
// varies along p1 (while declaring p2 only) is a typed error naming p1, and
// a metric declared `Several` is told which constructions apply.
#[test]
fn declared_dependence_is_checked_before_solving() {
    use ldc_metric::{Dependence, MetricError};
    use nalgebra::SMatrix;
    #[derive(Clone, Debug)]
    struct Tilted(Dependence);
    impl Metric<2> for Tilted {
        fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
            Torus::default().tensor(u) * (1.0 + 0.1 * (2.0 * PI * u[0]).sin())
        }
        fn boundaries(&self) -> [Boundary; 2] {
            [Boundary::Wrap; 2]
        }
        fn dependence(&self) -> Dependence {
            self.0
        }
        fn describe(&self) -> String {
            "tilted torus".into()
        }
    }
    let a = SVector::from([1.0, golden()]);
    let e = Reparam::solve(&Tilted(Dependence::One(1)), &a, &SolveOptions::default()).unwrap_err();
    assert!(
        matches!(
            e,
            FairError::Metric(MetricError::Dependence { axis: 0, .. })
        ),
        "{e}"
    );
    assert!(e.to_string().contains("axis p1"), "{e}");
    let e = Reparam::solve(&Tilted(Dependence::Several), &a, &SolveOptions::default()).unwrap_err();
    assert!(matches!(e, FairError::NotOneCoordinate { .. }), "{e}");
    assert!(e.to_string().contains("section 7"), "{e}");
}

/// Q of the pulled-back tensor without forming it (`solve::q_of_pullback`)
/// against forming it (`q_of_tensor` of `J^T g J`), for a tensor with
/// cross terms and a sheared Jacobian: the determinant identity
/// `det(J^T g J) = h'^2 det g` and `v = J a` leave only rounding.
#[test]
fn pullback_q_without_the_products() {
    let g = nalgebra::SMatrix::<f64, 3, 3>::new(2.0, 0.3, -0.2, 0.3, 1.5, 0.4, -0.2, 0.4, 3.0);
    let a = SVector::from([1.0, 0.7, -0.45]);
    for (k, hp) in [(2, 0.8), (0, 1.7), (1, 0.3)] {
        let mut jac = nalgebra::SMatrix::<f64, 3, 3>::identity();
        jac[(k, k)] = hp;
        for i in (0..3).filter(|&i| i != k) {
            jac[(i, k)] = -0.25 * (i as f64 + 1.0) * hp;
        }
        let full = q_of_tensor(&(jac.transpose() * g * jac), &a);
        let det = ldc_metric::metric::determinant(&g);
        let short = crate::solve::q_of_pullback(&g, det, &jac, hp, &a);
        assert_relative_eq!(short, full, max_relative = 1e-14);
    }
}
