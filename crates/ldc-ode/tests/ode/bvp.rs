//! Boundary value problems: Bratu (both branches, fold), a shot ended by a
//! stop event, and with the feature `bvp` Troesch (multiple shooting),
//! vector Newton and Broyden.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use ldc_ode::*;
use nalgebra::SVector;

type V2 = SVector<f64, 2>;

fn bratu(lambda: f64) -> impl Fn(f64, &V2, &mut V2) {
    move |_t, y, dy| {
        dy[0] = y[1];
        dy[1] = -lambda * y[0].exp();
    }
}

fn bratu_shoot(lambda: f64, bracket: (f64, f64)) -> ScalarShot<2> {
    let problem = ScalarProblem {
        family: |_s| bratu(lambda),
        init: |s| V2::from([0.0, s]),
        residual: |_t, y1: &V2| y1[0],
        t0: 0.0,
        t1: 1.0,
        stop: None,
        bracket,
    };
    let opts = ShootOptions {
        root: RootOptions::xtol(1e-14),
        ..ShootOptions::tol(1e-13, 1e-13)
    };
    shoot_scalar(&problem, &opts).unwrap()
}

#[test]
fn bratu_both_branches() {
    // reference values (closed form: y'(0) = theta tanh(theta/4),
    // theta = sqrt(2 lambda) cosh(theta/4))
    for (lambda, lo, hi) in [
        (1.0, 0.549_352_728_775_270_8, 10.846_899_019_389_452),
        (3.5, 3.703_967_031_156_578, 4.306_550_837_417_965),
    ] {
        let (b_lo, b_hi) = if lambda < 2.0 {
            ((0.0, 4.0), (4.0, 20.0))
        } else {
            ((3.0, 4.0), (4.0, 5.0))
        };
        let a = bratu_shoot(lambda, b_lo);
        let b = bratu_shoot(lambda, b_hi);
        assert!((a.s - lo).abs() < 1e-9, "lambda {lambda}: {} vs {lo}", a.s);
        assert!(
            (b.s - hi).abs() < 1e-9 * hi,
            "lambda {lambda}: {} vs {hi}",
            b.s
        );
        assert!(a.y1[0].abs() < 1e-10 && b.y1[0].abs() < 1e-10);
        // independent check through the closed form
        let theta_c = brent(
            |th: f64| th * (th / 4.0).tanh() - 4.0,
            1.0,
            10.0,
            &RootOptions::xtol(1e-15),
        )
        .unwrap()
        .x;
        let theta = brent(
            |th: f64| th - (2.0 * lambda).sqrt() * (th / 4.0).cosh(),
            0.0,
            theta_c,
            &RootOptions::xtol(1e-15),
        )
        .unwrap()
        .x;
        assert!((theta * (theta / 4.0).tanh() - lo).abs() < 1e-9);
    }
    // same lower branch by vector Newton single shooting, both sensitivities
    #[cfg(feature = "bvp")]
    for sens in [Sensitivity::Ind, Sensitivity::Variational] {
        let problem = VectorProblem {
            system: &bratu(1.0),
            init: |s: &SVector<f64, 1>| V2::from([0.0, s[0]]),
            residual: |y1: &V2| SVector::<f64, 1>::from([y1[0]]),
            t0: 0.0,
            t1: 1.0,
            s0: SVector::<f64, 1>::from([1.0]),
        };
        let opts = ShootOptions {
            sensitivity: sens,
            ..ShootOptions::tol(1e-13, 1e-13)
        };
        let r = shoot_newton(&problem, &opts).unwrap();
        assert!((r.s[0] - 0.549_352_728_775_270_8).abs() < 1e-9, "{sens:?}");
        assert!(r.iterations <= 8);
    }
}

#[test]
fn bratu_fold() {
    // For fixed y'(0) = s the shooting residual is monotone in lambda; solve
    // for lambda(s). The fold is the maximum of lambda(s), at s = 4.
    let lambda_of = |s: f64| {
        brent(
            |l: f64| {
                solve(
                    Method::Dop853,
                    &bratu(l),
                    0.0,
                    V2::from([0.0, s]),
                    1.0,
                    &Options::tol(1e-13, 1e-13),
                )
                .map(|r| r.y[0])
                .unwrap_or(f64::NAN)
            },
            0.5,
            6.0,
            &RootOptions::xtol(1e-14),
        )
        .unwrap()
        .x
    };
    let lc = lambda_of(4.0);
    assert!((lc - 3.513_830_719_125_161).abs() < 1e-9, "{lc}");
    // closed form: theta_c tanh(theta_c / 4) = 4, lambda_c = theta_c^2 / (2 cosh^2(theta_c / 4))
    let tc = brent(
        |th: f64| th * (th / 4.0).tanh() - 4.0,
        1.0,
        10.0,
        &RootOptions::xtol(1e-15),
    )
    .unwrap()
    .x;
    assert!((lc - tc * tc / (2.0 * (tc / 4.0).cosh().powi(2))).abs() < 1e-9);
    for ds in [-0.05, 0.05, -0.3, 0.3] {
        assert!(lambda_of(4.0 + ds) < lc, "lambda({}) >= lambda_c", 4.0 + ds);
    }
    // beyond the fold there is no solution: no sign change on the bracket of y'(0)
    let problem = ScalarProblem {
        family: |_s| bratu(3.6),
        init: |s| V2::from([0.0, s]),
        residual: |_t, y1: &V2| y1[0],
        t0: 0.0,
        t1: 1.0,
        stop: None,
        bracket: (0.0, 4.0),
    };
    let r = shoot_scalar(&problem, &ShootOptions::tol(1e-12, 1e-12));
    assert!(matches!(r, Err(Error::NoSignChange { .. })), "{r:?}");
    // bad options and intervals are typed errors, reported before any shot
    let bad_root = ShootOptions {
        root: RootOptions {
            max_iter: 0,
            ..RootOptions::default()
        },
        ..ShootOptions::default()
    };
    assert!(matches!(
        shoot_scalar(&problem, &bad_root),
        Err(Error::InvalidOption {
            name: "max_iter",
            ..
        })
    ));
    #[cfg(feature = "bvp")]
    let bad_newton = ShootOptions {
        newton: NewtonOptions {
            min_damping: 0.0,
            ..NewtonOptions::default()
        },
        ..ShootOptions::default()
    };
    #[cfg(feature = "bvp")]
    assert!(matches!(
        shoot_scalar(&problem, &bad_newton),
        Err(Error::InvalidOption {
            name: "NewtonOptions",
            ..
        })
    ));
    let bad_ode = ShootOptions::tol(-1.0, 1e-12);
    assert!(matches!(
        shoot_scalar(&problem, &bad_ode),
        Err(Error::InvalidOption { .. })
    ));
    let empty = ScalarProblem { t1: 0.0, ..problem };
    assert!(matches!(
        shoot_scalar(&empty, &ShootOptions::default()),
        Err(Error::InvalidInput(_))
    ));
}

#[cfg(feature = "bvp")]
fn troesch(mu: f64) -> impl Fn(f64, &V2, &mut V2) {
    move |_t, y, dy| {
        dy[0] = y[1];
        dy[1] = mu * (mu * y[0]).sinh();
    }
}

#[cfg(feature = "bvp")]
#[test]
fn troesch_multiple_shooting() {
    let mu = 5.0;
    let opts = ShootOptions::tol(1e-12, 1e-12);
    // single shooting from y'(0) = 0.5 runs into the pole of the IVP
    let single = shoot_newton(
        &VectorProblem {
            system: &troesch(mu),
            init: |s: &SVector<f64, 1>| V2::from([0.0, s[0]]),
            residual: |y1: &V2| SVector::<f64, 1>::from([y1[0] - 1.0]),
            t0: 0.0,
            t1: 1.0,
            s0: SVector::<f64, 1>::from([0.5]),
        },
        &opts,
    );
    assert!(single.is_err(), "{single:?}");
    // multiple shooting with a node profile converges from the same guesses:
    // nodes cluster towards t = 1 where the solution turns steep (spacing
    // ~0.003 there, below the IVP's distance to its pole), states start on the
    // straight line between the boundary values with slope s0
    let m = 20;
    let nodes: Vec<f64> = (0..=m)
        .map(|i| (std::f64::consts::FRAC_PI_2 * i as f64 / m as f64).sin())
        .collect();
    for s0 in [0.1, 0.5] {
        for sens in [Sensitivity::Ind, Sensitivity::Variational] {
            let problem = MultiProblem {
                system: &troesch(mu),
                nodes: &nodes,
                guess: |t| V2::from([t, s0]),
                bc: |ya: &V2, yb: &V2| V2::from([ya[0], yb[0] - 1.0]),
            };
            let o = ShootOptions {
                newton: NewtonOptions {
                    max_iter: 100,
                    ..NewtonOptions::default()
                },
                sensitivity: sens,
                ..opts.clone()
            };
            let r = multiple_shooting(&problem, &o).unwrap();
            assert!(
                (r.states[0][1] - 0.045_750_461_406_3).abs() < 1e-9,
                "s0 {s0} {sens:?}: {}",
                r.states[0][1]
            );
            assert!((r.states[m][0] - 1.0).abs() < 1e-10);
        }
    }
}

#[cfg(feature = "bvp")]
#[test]
fn newton_and_broyden() {
    // Rosenbrock-type system with solution (1, 1)
    let f = |x: &[f64], r: &mut [f64]| -> Result<()> {
        r[0] = 10.0 * (x[1] - x[0] * x[0]);
        r[1] = 1.0 - x[0];
        Ok(())
    };
    let none = None::<fn(&[f64], &mut faer::Mat<f64>) -> Result<()>>;
    let a = newton(f, none, &[-1.2, 1.0], &NewtonOptions::default()).unwrap();
    assert!((a.x[0] - 1.0).abs() < 1e-12 && (a.x[1] - 1.0).abs() < 1e-12);
    let b = newton(
        f,
        none,
        &[-1.2, 1.0],
        &NewtonOptions {
            broyden: true,
            max_iter: 200,
            ..NewtonOptions::default()
        },
    )
    .unwrap();
    assert!((b.x[0] - 1.0).abs() < 1e-10 && (b.x[1] - 1.0).abs() < 1e-10);
    // Broyden saves Jacobians on a mildly nonlinear problem
    let g = |x: &[f64], r: &mut [f64]| -> Result<()> {
        r[0] = x[0] + 0.1 * x[1].sin() - 1.0;
        r[1] = x[1] + 0.1 * x[0].cos() - 2.0;
        Ok(())
    };
    let full = newton(g, none, &[0.0, 0.0], &NewtonOptions::default()).unwrap();
    let br = newton(
        g,
        none,
        &[0.0, 0.0],
        &NewtonOptions {
            broyden: true,
            ..NewtonOptions::default()
        },
    )
    .unwrap();
    assert!(
        br.jac_evals < full.jac_evals,
        "{} vs {}",
        br.jac_evals,
        full.jac_evals
    );
    for (x, y) in full.x.iter().zip(&br.x) {
        assert!((x - y).abs() < 1e-10);
    }
    // no solution: typed error, not a panic or a hang
    let h = |x: &[f64], r: &mut [f64]| -> Result<()> {
        r[0] = x[0] * x[0] + 1.0;
        Ok(())
    };
    assert!(matches!(
        newton(h, none, &[0.5], &NewtonOptions::default()),
        Err(Error::NewtonNotConverged { .. })
            | Err(Error::SingularJacobian { .. })
            | Err(Error::NonFiniteValue { .. })
    ));
}

#[test]
#[allow(clippy::float_cmp)] // the bracket keeps its lower end exactly: compared bitwise
fn stop_event_and_upper_bracket() {
    // h' = q (1 + h^2), h(0) = 0 reaches h = 1 at w = pi / (4 q): the shot
    // stops there when q > pi / 4, so the residual is 1 - t; otherwise
    // h(1) - 1. Its root is q = pi / 4 (closed form, as in the crate docs).
    type V1 = SVector<f64, 1>;
    let problem = ScalarProblem {
        family: |q: f64| move |_w: f64, h: &V1, dh: &mut V1| dh[0] = q * (1.0 + h[0] * h[0]),
        init: |_q| V1::from([0.0]),
        residual: |t: f64, h: &V1| if t < 1.0 { 1.0 - t } else { h[0] - 1.0 },
        t0: 0.0,
        t1: 1.0,
        stop: Some(Stop {
            component: 0,
            value: 1.0,
        }),
        bracket: (0.1, 0.2),
    };
    let opts = ShootOptions {
        root: RootOptions::xtol(1e-14),
        ..ShootOptions::tol(1e-13, 1e-15)
    };
    // a stopped shot ends where h = 1: q = 2 stops at pi / 8
    let sol = problem.shot(2.0, &opts).unwrap();
    assert!(
        (sol.t - std::f64::consts::PI / 8.0).abs() < 1e-10,
        "{}",
        sol.t
    );
    // from [0.1, 0.2] (both below pi / 4, residual negative) to the right only
    let f = |q: f64| problem.residual_at(q, &opts).unwrap_or(f64::NAN);
    let br = expand_upper(f, 0.1, f(0.1), 0.2, 2.0, 50).unwrap();
    assert!(br.a == 0.1 && br.fa < 0.0 && br.fb >= 0.0, "{br:?}");
    assert!(br.b > std::f64::consts::FRAC_PI_4);
    let r = shoot_scalar(
        &ScalarProblem {
            bracket: (br.a, br.b),
            ..problem
        },
        &opts,
    )
    .unwrap();
    assert!((r.s - std::f64::consts::FRAC_PI_4).abs() < 1e-11, "{}", r.s);
    assert!(r.t_end > 1.0 - 1e-9 && r.residual.abs() < 1e-9, "{r:?}");
    // a stop component outside the state and a bad factor are typed errors
    let bad = ScalarProblem {
        stop: Some(Stop {
            component: 1,
            value: 1.0,
        }),
        ..problem
    };
    assert!(matches!(bad.shot(1.0, &opts), Err(Error::InvalidInput(_))));
    assert!(matches!(
        expand_upper(f, 0.1, -1.0, 0.2, 0.0, 5),
        Err(Error::InvalidOption { name: "factor", .. })
    ));
}
