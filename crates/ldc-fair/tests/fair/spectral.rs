//! Length-fair for several coordinates (docs/MATH.md section 7.2) against
//! known answers: the one-coordinate reparametrisation of the torus, the
//! pulled-back torus with its known deformation, a second-order
//! perturbation expansion for small terrain, and the planar 3R arm, whose
//! discrete "solution" at N = 12 must be refused.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use ldc_fair::spectral::{discrete, Spectral, SpectralError, SpectralOptions};
use ldc_fair::{FairError, Reparam, SolveOptions};
use ldc_metric::{Arm3, Terrain};
use ldc_metric::{Boundary, Dependence, Metric, Torus};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

fn golden() -> f64 {
    (5.0_f64.sqrt() - 1.0) / 2.0
}

/// A metric posed as depending on several coordinates (the solver must not
/// use the one-coordinate structure).
#[derive(Debug, Clone)]
struct Several<M>(M);
impl<M: Metric<2>> Metric<2> for Several<M> {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        self.0.tensor(u)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        self.0.boundaries()
    }
    fn dependence(&self) -> Dependence {
        Dependence::Several
    }
    fn describe(&self) -> String {
        format!("several({})", self.0.describe())
    }
}

/// The torus pulled back by `Psi(u) = (u1, u2 + eps sin 2 pi u1)`.
#[derive(Debug, Clone)]
struct Pulled {
    torus: Torus,
    eps: f64,
}
impl Metric<2> for Pulled {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let x = 2.0 * PI * u[0];
        let mut p = SVector::from([u[0], u[1] + self.eps * x.sin()]);
        p[1] -= p[1].floor();
        let dpsi = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 2.0 * PI * self.eps * x.cos(), 1.0);
        dpsi.transpose() * self.torus.tensor(&p) * dpsi
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap; 2]
    }
    fn dependence(&self) -> Dependence {
        Dependence::Several
    }
    fn describe(&self) -> String {
        format!("pulled-back torus(eps={})", self.eps)
    }
}

/// `h` of the torus extended by `h(x + 1) = h(x) + 1`.
fn h_ext(r: &Reparam<Torus, 2>, x: f64) -> f64 {
    let fl = x.floor();
    fl + r.h(x - fl)
}

/// The gauge `t` of the known deformation `f_t(y) = h(y2 + t) - y2 -
/// extra(y1)` with mean zero (`mean h(y2 + t) = 1/2`), by bisection.
fn gauge(r: &Reparam<Torus, 2>) -> f64 {
    let mean = |t: f64| {
        (0..4096)
            .map(|i| h_ext(r, (i as f64 + 0.5) / 4096.0 + t))
            .sum::<f64>()
            / 4096.0
    };
    let (mut lo, mut hi) = (-0.5, 0.5);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if mean(mid) < 0.5 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn torus_posed_as_several() {
    let torus = Torus::default();
    let a = SVector::from([1.0, golden()]);
    let r = Reparam::solve(&torus, &a, &SolveOptions::default()).unwrap();
    let opts = SpectralOptions {
        grid: 64,
        ..SpectralOptions::default()
    };
    let s = Spectral::solve(&Several(torus), &a, &opts).unwrap();
    assert_eq!(s.axis(), 1);
    assert_eq!(s.solution().axes(), &[1]);
    // docs/MATH.md section 7.2: this q is |v|_g / (mu J); section 4 divides by a_1 a_2.
    assert!(
        (s.q_section4() - r.q()).abs() < 1e-9 * r.q(),
        "{} vs {}",
        s.q_section4(),
        r.q()
    );
    assert!(s.acceptance().q_change < 1e-9);
    // f(y) = h(y2 + t) - y2 in the mean-zero gauge.
    let t = gauge(&r);
    for i in 0..50 {
        let y = SVector::from([0.3, i as f64 / 50.0]);
        let expect = h_ext(&r, y[1] + t) - y[1];
        assert!(
            (s.f(&y) - expect).abs() < 1e-9,
            "y2 = {}: {} vs {expect}",
            y[1],
            s.f(&y)
        );
    }
    // Spectral convergence: the discrete q at N = 16 is already close, and
    // further from the reference than at N = 64.
    let d16 = discrete(&Several(torus), &a, 16, &opts).unwrap();
    let e16 = (d16.q_section4() - r.q()).abs() / r.q();
    let e64 = (s.q_section4() - r.q()).abs() / r.q();
    assert!(e16 < 1e-6 && e16 > e64, "{e16:e} {e64:e}");
}

#[test]
fn pulled_back_torus_recovers_the_torus() {
    let torus = Torus::default();
    let a = SVector::from([1.0, golden()]);
    let eps = 0.1;
    let pulled = Pulled { torus, eps };
    // At N = 24 the discrete problem is the torus's discrete problem in
    // disguise: the same q to rounding.
    let opts = SpectralOptions::default();
    let dt = discrete(&Several(torus), &a, 24, &opts).unwrap();
    let dp = discrete(&pulled, &a, 24, &opts).unwrap();
    assert_eq!(dp.axes(), &[0, 1]);
    assert!(
        (dp.q() - dt.q()).abs() < 1e-12 * dt.q(),
        "{} vs {}",
        dp.q(),
        dt.q()
    );
    // At N = 32 (dense LU; the torus's discrete q is converged to 1e-9
    // there): the torus's q and the known deformation
    // f(y) = h(y2) - y2 - eps sin 2 pi y1 (in the mean-zero gauge). The
    // refinement checks (2N = 64 on 4096 unknowns by GMRES, where the
    // constant-coefficient preconditioner is poor for the peaked h') are
    // left to the torus and terrain tests: too slow for a test here.
    let r = Reparam::solve(&torus, &a, &SolveOptions::default()).unwrap();
    let s = discrete(&pulled, &a, 32, &opts).unwrap();
    assert!(s.residual() < 1e-12);
    assert!((s.q_section4() - r.q()).abs() < 1e-9 * r.q());
    let t = gauge(&r);
    for i in 0..40 {
        let y = SVector::from([(i as f64 * 0.618034).fract(), i as f64 / 40.0]);
        // f_t(y) = t + f(y + t e_2) with f = h(y2) - y2 - eps sin 2 pi y1.
        // At N = 32 the discrete f is converged to about 1e-8 (h' is sharply
        // peaked); q converges much faster.
        let expect = h_ext(&r, y[1] + t) - y[1] - eps * (2.0 * PI * y[0]).sin();
        assert!(
            (s.f(&y) - expect).abs() < 5e-8,
            "y = ({}, {}): {} vs {expect}",
            y[0],
            y[1],
            s.f(&y)
        );
    }
}

/// The planar 3R arm: deforming q2, Newton converges at N = 12 to a
/// discrete "solution" (residual at rounding level) that does not persist on
/// the finer grid: refused. Deforming q3 (the default), continuation stalls.
#[test]
fn arm3_discrete_solution_refused() {
    let arm = Arm3::default();
    let phi3 = ldc_cube::generalised_golden(2);
    let a = SVector::from([1.0, 1.0 / phi3, 1.0 / (phi3 * phi3)]);
    let opts = SpectralOptions {
        grid: 12,
        axis: Some(1),
        ..SpectralOptions::default()
    };
    let d = discrete(&arm, &a, 12, &opts).unwrap();
    assert_eq!(d.axes(), &[1, 2]);
    assert!(d.residual() < 1e-12, "residual {:e}", d.residual());
    assert!(d.q().is_finite() && d.q() > 0.0 && d.min_j() > 0.0);
    match Spectral::solve(&arm, &a, &opts).unwrap_err() {
        FairError::Spectral(SpectralError::Rejected {
            grid, q, q_fine, ..
        }) => {
            assert_eq!(grid, 12);
            assert!((q - d.q()).abs() < 1e-12 * q);
            // Refused because q moves by far more than 1e-9.
            assert!((q_fine - q).abs() > 1e-9 * q, "{q} {q_fine}");
        }
        e => panic!("expected a refusal, got {e}"),
    }
    let default_axis = SpectralOptions {
        grid: 12,
        ..SpectralOptions::default()
    };
    match discrete(&arm, &a, 12, &default_axis).unwrap_err() {
        FairError::Spectral(SpectralError::Continuation { s, residual, .. }) => {
            assert!(s < 1.0 && residual > 1e-12);
        }
        e => panic!("expected a stalled continuation, got {e}"),
    }
}

/// Small terrain against the second-order perturbation expansion
/// `q = |a| + A^2 q2 + O(A^4)`, `q2 = mean[(a.grad h1)^2] / (2|a|) - |a| mean|grad h1|^2 / 2`
/// (`h = A h1`): the difference must scale like `A^4`.
#[test]
fn terrain_against_perturbation() {
    let a = SVector::from([1.0, golden()]);
    let na = a.norm();
    let unit = Terrain::new(1.0).unwrap();
    let m = 64;
    let (mut s1, mut s2) = (0.0, 0.0);
    for i in 0..m * m {
        let u = SVector::from([(i / m) as f64 / m as f64, (i % m) as f64 / m as f64]);
        let g = unit.gradient(&u);
        s1 += (a[0] * g[0] + a[1] * g[1]).powi(2);
        s2 += g[0] * g[0] + g[1] * g[1];
    }
    let q2 = s1 / (m * m) as f64 / (2.0 * na) - na * s2 / (m * m) as f64 / 2.0;
    let opts = SpectralOptions {
        grid: 32,
        ..SpectralOptions::default()
    };
    let err = |amp: f64| {
        let s = Spectral::solve(&Terrain::new(amp).unwrap(), &a, &opts).unwrap();
        s.q() - (na + amp * amp * q2)
    };
    let (e1, e2) = (err(0.01), err(0.005));
    // O(A^4): halving A divides the error by about 16.
    let ratio = e1 / e2;
    assert!((ratio - 16.0).abs() < 2.0, "ratio {ratio}: {e1:e} {e2:e}");
    assert!(e1.abs() < 0.05 * (0.01 * 0.01 * q2).abs());
}

#[test]
fn spectral_typed_errors() {
    // A metric depending on a reflecting axis.
    #[derive(Debug, Clone)]
    struct Walls;
    impl Metric<2> for Walls {
        fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
            SMatrix::<f64, 2, 2>::new(1.0 + u[1], 0.0, 0.0, 1.0)
        }
        fn boundaries(&self) -> [Boundary; 2] {
            [Boundary::Wrap, Boundary::Reflect]
        }
        fn dependence(&self) -> Dependence {
            Dependence::Several
        }
        fn describe(&self) -> String {
            "walls".into()
        }
    }
    let a = SVector::from([1.0, golden()]);
    assert!(matches!(
        discrete(&Walls, &a, 8, &SpectralOptions::default()).unwrap_err(),
        FairError::Spectral(SpectralError::NotPeriodic { axis: 1 })
    ));
    assert!(matches!(
        discrete(
            &Terrain::new(0.01).unwrap(),
            &a,
            2,
            &SpectralOptions::default()
        )
        .unwrap_err(),
        FairError::Spectral(SpectralError::Option { .. })
    ));
    assert!(matches!(
        discrete(
            &Terrain::new(0.01).unwrap(),
            &SVector::from([1.0, 0.0]),
            8,
            &SpectralOptions::default()
        )
        .unwrap_err(),
        FairError::Direction { .. }
    ));
    let small = SpectralOptions {
        max_unknowns: 100,
        ..SpectralOptions::default()
    };
    assert!(matches!(
        discrete(&Terrain::new(0.01).unwrap(), &a, 16, &small).unwrap_err(),
        FairError::Spectral(SpectralError::TooLarge { unknowns: 256, .. })
    ));
}
