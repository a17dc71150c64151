//! The mass matrix and the arm metric against independent references.

#![allow(clippy::unwrap_used)]

use crate::support::{arm2_urdf, arm3_urdf, robot};
use ldc_metric::RobotArm as Arm;
use ldc_metric::{Arm2, Arm3, Boundary, Dependence, Embedding, Metric};
use ldc_robot::{load, parse, Chain, UrdfOptions};
use nalgebra::{Matrix4, SVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

fn chain(name: &str) -> Chain {
    load(&robot(name), &UrdfOptions::default()).unwrap()
}

// CRBA against the sum over bodies of m Jv^T Jv + Jw^T R I R^T Jw
// (docs/MATH.md section 7.5) on both shipped arms at random joint values,
// to 1e-12 of the largest entry (both are sums of a few dozen products of
// O(1) numbers: rounding is about 1e-15).
#[test]
fn crba_against_the_jacobian_sum() {
    let mut r = ChaCha8Rng::seed_from_u64(11);
    for name in ["panda", "ur5e"] {
        let c = chain(name);
        let n = c.dof();
        let mut m = vec![0.0; n * n];
        for _ in 0..50 {
            let p: Vec<f64> = (0..n).map(|_| r.r#gen::<f64>()).collect();
            let q = c.joint_values(&p);
            c.mass_matrix(&q[..n], &mut m);
            let reference = c.mass_matrix_by_jacobians(&q[..n]);
            let scale = reference.amax();
            for i in 0..n {
                for j in 0..n {
                    assert!(
                        (m[i * n + j] - reference[(i, j)]).abs() < 1e-12 * scale,
                        "{name} {i} {j}: {} vs {}",
                        m[i * n + j],
                        reference[(i, j)]
                    );
                }
            }
        }
    }
}

// arm3 written as URDF gives the built-in metric (closed form of
// docs/MATH.md section 7.3) to 1e-12; so does arm2 (its end-effector
// metric is the kinetic metric of a unit mass at the end).
#[test]
fn built_in_arms_as_urdf() {
    let (l, m) = ([1.0, 0.8, 0.6], [1.0, 0.7, 0.4]);
    let c = parse(&arm3_urdf(l, m), "arm3.urdf", &UrdfOptions::default()).unwrap();
    let urdf = Arm::<3>::new(Arc::new(c), "arm3.urdf").unwrap();
    let builtin = Arm3::new(l, m).unwrap();
    assert_eq!(urdf.boundaries(), [Boundary::Wrap; 3]);
    assert_eq!(urdf.depends(), &[1, 2]);
    let mut r = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..100 {
        let u = SVector::<f64, 3>::from_fn(|_, _| r.r#gen::<f64>());
        let (a, b) = (urdf.tensor(&u), builtin.tensor(&u));
        assert!((a - b).amax() < 1e-12 * b.amax(), "{u:?}: {a} {b}");
        // the tip is the end effector
        let x: SVector<f64, 3> = urdf.embed(&u);
        let e: SVector<f64, 2> = builtin.embed(&u);
        assert!((x[0] - e[0]).abs() < 1e-12 && (x[1] - e[1]).abs() < 1e-12 && x[2].abs() < 1e-15);
    }
    let (l1, l2, t0, t1) = (1.0, 0.7, 0.3, 2.8);
    let c = parse(
        &arm2_urdf(l1, l2, t0, t1),
        "arm2.urdf",
        &UrdfOptions::default(),
    )
    .unwrap();
    let urdf = Arm::<2>::new(Arc::new(c), "arm2.urdf").unwrap();
    let builtin = Arm2::new(l1, l2, t0, t1).unwrap();
    assert_eq!(urdf.boundaries(), builtin.boundaries());
    assert_eq!(urdf.dependence(), Dependence::One(1));
    for _ in 0..100 {
        let u = SVector::<f64, 2>::from_fn(|_, _| r.r#gen::<f64>());
        let (a, b) = (urdf.tensor(&u), builtin.tensor(&u));
        assert!((a - b).amax() < 1e-12 * b.amax(), "{u:?}: {a} {b}");
    }
    assert!(ldc_metric::check_dependence(&urdf).is_ok());
}

/// Standard DH transform `Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
fn dh(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct,
        st,
        ct * ca,
        -ct * sa,
        a * st,
        0.0,
        sa,
        ca,
        d,
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

// The UR5e's tip (the flange) against forward kinematics by Universal
// Robots' published DH table, and the Panda's against Franka's modified
// DH table: two independent descriptions of the same kinematics.
#[test]
fn tips_against_the_published_dh_tables() {
    use std::f64::consts::FRAC_PI_2 as H;
    let ur = Arm::<6>::new(Arc::new(chain("ur5e")), "ur5e").unwrap();
    let d = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996];
    let a = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0];
    let alpha = [H, 0.0, 0.0, H, -H, 0.0];
    let pa = Arm::<7>::new(Arc::new(chain("panda")), "panda").unwrap();
    // modified DH: Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
    let mdh =
        |alpha: f64, a: f64, theta: f64, d: f64| dh(0.0, 0.0, a, alpha) * dh(theta, d, 0.0, 0.0);
    let pd = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0];
    let palpha = [0.0, -H, H, H, -H, H, H];
    let pa_a = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088];
    let mut r = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..20 {
        let u = SVector::<f64, 6>::from_fn(|_, _| r.r#gen::<f64>());
        let q = ur.joint_values(&u);
        let t = (0..6).fold(Matrix4::<f64>::identity(), |t, i| {
            t * dh(q[i], d[i], a[i], alpha[i])
        });
        let x: SVector<f64, 3> = ur.embed(&u);
        for k in 0..3 {
            assert!((x[k] - t[(k, 3)]).abs() < 1e-12, "ur5e {k}: {x} {t}");
        }
        let u = SVector::<f64, 7>::from_fn(|_, _| r.r#gen::<f64>());
        let q = pa.joint_values(&u);
        let t = (0..7).fold(Matrix4::<f64>::identity(), |t, i| {
            t * mdh(palpha[i], pa_a[i], q[i], pd[i])
        }) * dh(0.0, 0.107, 0.0, 0.0);
        let x: SVector<f64, 3> = pa.embed(&u);
        for k in 0..3 {
            assert!((x[k] - t[(k, 3)]).abs() < 1e-12, "panda {k}: {x} {t}");
        }
    }
}

// The metric never depends on the first joint (a rotation of the whole arm
// about it changes no kinetic energy); the Panda's and the UR5e's depend on
// every other joint (their last links are not symmetric about the last
// axis). The declared dependence passes the workspace's check, and every
// axis reflects at its limits.
#[test]
fn dependence_and_boundaries() {
    let pa = Arm::<7>::new(Arc::new(chain("panda")), "panda").unwrap();
    assert_eq!(pa.depends(), &[1, 2, 3, 4, 5, 6]);
    assert_eq!(pa.boundaries(), [Boundary::Reflect; 7]);
    assert!(ldc_metric::check_dependence(&pa).is_ok());
    let ur = Arm::<6>::new(Arc::new(chain("ur5e")), "ur5e").unwrap();
    assert_eq!(ur.depends(), &[1, 2, 3, 4, 5]);
    assert!(
        pa.describe().contains("panda_link0 -> panda_link8"),
        "{}",
        pa.describe()
    );
    assert!(
        ur.describe().contains("world -> tool0"),
        "{}",
        ur.describe()
    );
    // g = D M D
    let u = SVector::<f64, 6>::repeat(0.3);
    let q = ur.joint_values(&u);
    let m = ur.mass_matrix(&q);
    let g = ur.tensor(&u);
    let w: Vec<f64> = ur
        .chain()
        .joints
        .iter()
        .map(|j| j.upper - j.lower)
        .collect();
    for i in 0..6 {
        for j in 0..6 {
            assert!((g[(i, j)] - w[i] * w[j] * m[(i, j)]).abs() < 1e-13 * g.amax());
        }
    }
}

// Armature adds A to every diagonal entry of M.
#[test]
fn armature_is_added_to_the_diagonal() {
    let plain = chain("ur5e");
    let with = load(
        &robot("ur5e"),
        &UrdfOptions {
            armature: 0.25,
            ..UrdfOptions::default()
        },
    )
    .unwrap();
    let q = [0.1, -0.7, 1.2, 0.4, -0.3, 2.0];
    let (mut a, mut b) = (vec![0.0; 36], vec![0.0; 36]);
    plain.mass_matrix(&q, &mut a);
    with.mass_matrix(&q, &mut b);
    for i in 0..6 {
        for j in 0..6 {
            let add = if i == j { 0.25 } else { 0.0 };
            assert!((b[i * 6 + j] - a[i * 6 + j] - add).abs() < 1e-14);
        }
    }
}
