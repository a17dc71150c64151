//! The tensor-train route of the transport (docs/MATH.md section 7.4)
//! against closed forms and against the full tables.

#![allow(clippy::unwrap_used)]

use ldc_fair::transport::*;
use ldc_metric::Arm3;
use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

const TAU: f64 = 2.0 * PI;

/// `rho = 1 + A cos(2 pi (u_1 + .. + u_5))`: every marginal over the last
/// axis is uniform (the cosine integrates to 0 over a period), so
/// `T_i(y) = y_i` for `i < 5` and the last conditional CDF is
/// `F(t | s) = t + A (sin 2 pi (s + t) - sin 2 pi s) / (2 pi)`,
/// `s = u_1 + .. + u_4`: the inverse map in closed form.
const A: f64 = 0.4;

fn wave5(u: &[f64]) -> f64 {
    1.0 + A * (TAU * u.iter().sum::<f64>()).cos()
}

fn wave_cdf(u: &SVector<f64, 5>) -> SVector<f64, 5> {
    let s: f64 = u.iter().take(4).sum();
    let t = u[4];
    let mut y = *u;
    y[4] = t + A * ((TAU * (s + t)).sin() - (TAU * s).sin()) / TAU;
    y
}

/// The tensor-train route at tolerance 1e-6.
fn tight() -> TransportOptions {
    TransportOptions {
        tt: TtOptions {
            tol: 1e-6,
            ..TtOptions::default()
        },
        ..TransportOptions::default()
    }
}

// Five axes go to the tensor train (more than the full tables take); the
// inverse map is the closed form to 1e-7 (the build's tolerance 1e-6 is
// on the density: the CDF's error is at most its integral over [0, t],
// divided by a total near 1), and the map inverts it to rounding.
#[test]
fn five_axes_against_the_closed_form() {
    let t = Transport::<5>::build(&wave5, &tight()).unwrap();
    assert_eq!(t.route_name(), "tensor-train");
    assert_eq!(t.axes(), vec![0, 1, 2, 3, 4]);
    let rep = t.tt_report().unwrap();
    assert!(rep.max_error <= 1e-6, "{rep:?}");
    assert!(rep.share_error <= rep.max_error, "{rep:?}");
    // cos of a sum of five angles has TT rank 2
    assert!(rep.ranks.iter().all(|&r| r <= 3), "{rep:?}");
    let mut r = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..200 {
        let u = SVector::<f64, 5>::from_fn(|_, _| r.r#gen::<f64>());
        let y = t.inverse(&u).unwrap();
        assert!((y - wave_cdf(&u)).amax() < 1e-7, "{u:?}");
        let back = t.map(&y).unwrap();
        assert!((back - u).amax() < 1e-9, "{u:?}: {back:?}");
        // the Jacobian's determinant is 1 / rho~ (to the tolerance)
        let rho = wave5(u.as_slice());
        let det = t.det_jacobian(&y).unwrap();
        assert!((det * rho - 1.0).abs() < 1e-5, "{det} {rho}");
    }
}

// The Jacobian against central differences of the map.
#[test]
fn jacobian_against_differences() {
    let t = Transport::<5>::build(&wave5, &tight()).unwrap();
    let y = SVector::from([0.21, 0.43, 0.65, 0.37, 0.58]);
    let j = t.jacobian(&y).unwrap();
    let h = 1e-6;
    for k in 0..5 {
        let mut a = y;
        let mut b = y;
        a[k] -= h;
        b[k] += h;
        let fd = (t.map(&b).unwrap() - t.map(&a).unwrap()) / (2.0 * h);
        for i in 0..5 {
            assert!(
                (j[(i, k)] - fd[i]).abs() < 1e-6,
                "{i} {k}: {} {}",
                j[(i, k)],
                fd[i]
            );
        }
    }
}

// On arm3 (two dependent axes) the tensor train and the full tables give
// the same map to 1e-6: the tables interpolate the density to 1e-9, the
// train to 1e-7, and a conditional CDF's error is at most the density's
// integrated over [0, t] (divided by a total of about 1).
#[test]
fn arm3_tensor_train_against_the_tables() {
    let arm = Arm3::default();
    let tables = Transport::<3>::from_metric(&arm, &TransportOptions::default()).unwrap();
    let opts = TransportOptions {
        route: TransportRoute::TensorTrain,
        tt: TtOptions {
            tol: 1e-7,
            ..TtOptions::default()
        },
        ..TransportOptions::default()
    };
    let tt = Transport::<3>::from_metric(&arm, &opts).unwrap();
    assert_eq!(
        (tables.route_name(), tt.route_name()),
        ("tables", "tensor-train")
    );
    assert_eq!(tables.axes(), tt.axes());
    let mut r = ChaCha8Rng::seed_from_u64(3);
    let mut worst = 0.0_f64;
    for _ in 0..300 {
        let y = SVector::<f64, 3>::from_fn(|_, _| r.r#gen::<f64>());
        worst = worst.max((tables.map(&y).unwrap() - tt.map(&y).unwrap()).amax());
    }
    assert!(worst < 1e-6, "{worst}");
    assert!((tables.mass() - tt.mass()).abs() < 1e-9 * tables.mass());
}

// Eight dependent axes are refused, naming the limit; bad options too.
#[test]
fn limits_are_typed_errors() {
    let f = |u: &[f64]| 1.0 + 0.1 * u.iter().sum::<f64>();
    let e = Transport::<8>::build(&f, &TransportOptions::default()).unwrap_err();
    assert!(e.to_string().contains("at most 7"), "{e}");
    let bad = TransportOptions {
        tt: TtOptions {
            tol: -1.0,
            ..TtOptions::default()
        },
        ..TransportOptions::default()
    };
    let e = Transport::<5>::build(&wave5, &bad).unwrap_err();
    assert!(e.to_string().contains("tt.tol"), "{e}");
}
