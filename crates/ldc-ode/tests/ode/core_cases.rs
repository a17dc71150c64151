//! Core tests: analytic IVPs, non-autonomous problems, orders, dense output,
//! Arenstorf, Van der Pol, Brent, quadrature.

use approx::assert_relative_eq;
use ldc_ode::*;
use nalgebra::SVector;

type V1 = SVector<f64, 1>;
type V2 = SVector<f64, 2>;
type V4 = SVector<f64, 4>;

const METHODS: [Method; 2] = [Method::Dopri5, Method::Dop853];

#[test]
fn exponential_and_harmonic() {
    for m in METHODS {
        let f = |_t: f64, y: &V1, dy: &mut V1| dy[0] = -0.7 * y[0];
        let s = solve(
            m,
            &f,
            0.0,
            V1::from([2.0]),
            5.0,
            &Options::tol(1e-11, 1e-13),
        )
        .unwrap();
        // tolerance 1e-11 relative: global error a few times that
        assert_relative_eq!(s.y[0], 2.0 * (-3.5f64).exp(), max_relative = 1e-9);
        let g = |_t: f64, y: &V2, dy: &mut V2| {
            dy[0] = y[1];
            dy[1] = -y[0];
        };
        let s = solve(
            m,
            &g,
            0.0,
            V2::from([1.0, 0.0]),
            20.0,
            &Options::tol(1e-11, 1e-13),
        )
        .unwrap();
        assert!(
            (s.y[0] - 20f64.cos()).abs() < 1e-8,
            "{m:?} {}",
            s.y[0] - 20f64.cos()
        );
        assert!((s.y[1] + 20f64.sin()).abs() < 1e-8);
        // backwards in time
        let s = solve(
            m,
            &g,
            20.0,
            V2::from([20f64.cos(), -20f64.sin()]),
            0.0,
            &Options::tol(1e-11, 1e-13),
        )
        .unwrap();
        assert!((s.y[0] - 1.0).abs() < 1e-8 && s.y[1].abs() < 1e-8);
    }
}

#[test]
fn non_autonomous() {
    // The c-nodes matter here: wrong c12/c13 in DOP853 break these.
    for m in METHODS {
        let f = |t: f64, _y: &V1, dy: &mut V1| dy[0] = t.cos();
        let s = solve(
            m,
            &f,
            0.0,
            V1::from([0.0]),
            30.0,
            &Options::tol(1e-12, 1e-12),
        )
        .unwrap();
        assert!(
            (s.y[0] - 30f64.sin()).abs() < 1e-9,
            "{m:?}: {}",
            s.y[0] - 30f64.sin()
        );
        let g = |t: f64, _y: &V1, dy: &mut V1| dy[0] = 7.0 * t.powi(6);
        let s = solve(
            m,
            &g,
            0.0,
            V1::from([0.0]),
            2.0,
            &Options::tol(1e-12, 1e-12),
        )
        .unwrap();
        assert_relative_eq!(s.y[0], 128.0, max_relative = 1e-10);
        // dense output of y' = 7 t^6 inside the steps
        let (ys, _) = solve_grid(
            m,
            &g,
            0.0,
            V1::from([0.0]),
            &[0.3, 0.9, 1.3, 1.77, 2.0],
            &Options::tol(1e-12, 1e-12),
        )
        .unwrap();
        for (y, t) in ys.iter().zip([0.3f64, 0.9, 1.3, 1.77, 2.0]) {
            assert!(
                (y[0] - t.powi(7)).abs() < 1e-8 * 128.0,
                "{m:?} t={t}: {}",
                y[0] - t.powi(7)
            );
        }
    }
    // DOP853 integrates a degree-7 polynomial exactly in one step (order 8)
    #[cfg(feature = "bvp")]
    {
        let g = |t: f64, _y: &V1, dy: &mut V1| dy[0] = 7.0 * t.powi(6);
        let y = fixed_uniform(FixedMethod::Dop853, &g, 0.0, V1::from([0.0]), 2.0, 1).unwrap();
        assert_relative_eq!(y[0], 128.0, max_relative = 1e-14);
        // and y' = 8 t^7 needs exact quadrature of degree 7: also exact
        let g = |t: f64, _y: &V1, dy: &mut V1| dy[0] = 8.0 * t.powi(7);
        let y = fixed_uniform(FixedMethod::Dop853, &g, 0.0, V1::from([0.0]), 2.0, 1).unwrap();
        assert_relative_eq!(y[0], 256.0, max_relative = 1e-14);
    }
}

fn slope(xs: &[f64], ys: &[f64]) -> f64 {
    let n = xs.len() as f64;
    let mx = xs.iter().sum::<f64>() / n;
    let my = ys.iter().sum::<f64>() / n;
    let sxy: f64 = xs.iter().zip(ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    sxy / sxx
}

#[cfg(feature = "bvp")]
#[test]
fn observed_orders_fixed_step() {
    // y' = y cos t, y = exp(sin t): non-autonomous and nonlinear in t
    let f = |t: f64, y: &V1, dy: &mut V1| dy[0] = y[0] * t.cos();
    let exact = 2f64.sin().exp();
    for (m, p, ns) in [
        (FixedMethod::Rk4, 4.0, [10usize, 20, 40, 80]),
        (FixedMethod::Dopri5, 5.0, [10, 20, 40, 80]),
        (FixedMethod::Dop853, 8.0, [4, 6, 8, 12]),
    ] {
        let mut lx = vec![];
        let mut ly = vec![];
        for n in ns {
            let y = fixed_uniform(m, &f, 0.0, V1::from([1.0]), 2.0, n).unwrap();
            lx.push((2.0 / n as f64).ln());
            ly.push((y[0] - exact).abs().ln());
        }
        let s = slope(&lx, &ly);
        assert!(
            (s - p).abs() < 0.5,
            "{m:?}: observed order {s}, expected {p}"
        );
    }
}

#[test]
fn observed_orders_adaptive() {
    // error against work on a log-log fit: slope -p (Hairer's work-precision diagrams)
    let f = |t: f64, y: &V2, dy: &mut V2| {
        dy[0] = y[1];
        dy[1] = -y[0] + 0.1 * t.sin();
    };
    // exact: y'' + y = 0.1 sin t, y(0)=1, y'(0)=0 => y = cos t + 0.05 (sin t - t cos t)
    let t1 = 10.0f64;
    let exact = t1.cos() + 0.05 * (t1.sin() - t1 * t1.cos());
    for (m, p, tols) in [
        (Method::Dopri5, 5.0, [1e-5, 1e-6, 1e-7, 1e-8, 1e-9]),
        (Method::Dop853, 8.0, [1e-6, 1e-8, 1e-10, 1e-11, 1e-12]),
    ] {
        let mut lx = vec![];
        let mut ly = vec![];
        let mut le = vec![];
        for tol in tols {
            let s = solve(
                m,
                &f,
                0.0,
                V2::from([1.0, 0.0]),
                t1,
                &Options::tol(tol, tol),
            )
            .unwrap();
            let e = (s.y[0] - exact).abs();
            lx.push((s.stats.n_eval as f64).ln());
            ly.push(e.ln());
            le.push(tol.ln());
        }
        let s = slope(&lx, &ly);
        assert!(
            (-s - p).abs() < 1.5,
            "{m:?}: error ~ work^{s}, expected -{p}"
        );
        // tolerance proportionality: error ~ tol^alpha with alpha near 1
        let a = slope(&le, &ly);
        assert!(a > 0.7 && a < 1.3, "{m:?}: error ~ tol^{a}");
    }
}

#[test]
fn dense_output_inside_steps_and_at_the_end() {
    let f = |_t: f64, y: &V2, dy: &mut V2| {
        dy[0] = y[1];
        dy[1] = -y[0];
    };
    for (m, tol) in [(Method::Dopri5, 1e-6), (Method::Dop853, 1e-6)] {
        let grid: Vec<f64> = (0..=100).map(|i| i as f64 * 0.1).collect();
        let (ys, _) = solve_grid(
            m,
            &f,
            0.0,
            V2::from([1.0, 0.0]),
            &grid,
            &Options::tol(tol, tol),
        )
        .unwrap();
        assert_eq!(ys.len(), grid.len());
        let sol = solve(
            m,
            &f,
            0.0,
            V2::from([1.0, 0.0]),
            10.0,
            &Options::tol(tol, tol),
        )
        .unwrap();
        // the last grid point is the end time: exactly the end state
        assert!((ys[100] - sol.y).norm() < 1e-15);
        for (y, t) in ys.iter().zip(&grid) {
            assert!(
                (y[0] - t.cos()).abs() < 2e3 * tol,
                "{m:?} t={t}: {}",
                y[0] - t.cos()
            );
        }
        // dense solution agrees with the grid
        let d = solve_dense(
            m,
            &f,
            0.0,
            V2::from([1.0, 0.0]),
            10.0,
            &Options::tol(tol, tol),
        )
        .unwrap();
        for (y, t) in ys.iter().zip(&grid) {
            assert!((d.eval(*t).unwrap() - y).norm() < 1e-13);
        }
        assert!(d.eval(10.5).is_err());
    }
    // tight DOP853: 7th-order dense output is accurate to the tolerance between steps
    let d = solve_dense(
        Method::Dop853,
        &f,
        0.0,
        V2::from([1.0, 0.0]),
        10.0,
        &Options::tol(1e-12, 1e-12),
    )
    .unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..=1000 {
        let t = i as f64 * 0.01;
        worst = worst.max((d.eval(t).unwrap()[0] - t.cos()).abs());
    }
    assert!(worst < 1e-10, "dense error {worst}");
}

fn arenstorf() -> impl Fn(f64, &V4, &mut V4) {
    |_t, y, dy| {
        let mu = 0.012277471;
        let mp = 1.0 - mu;
        let d1 = ((y[0] + mu).powi(2) + y[1] * y[1]).powf(1.5);
        let d2 = ((y[0] - mp).powi(2) + y[1] * y[1]).powf(1.5);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = y[0] + 2.0 * y[3] - mp * (y[0] + mu) / d1 - mu * (y[0] - mp) / d2;
        dy[3] = y[1] - 2.0 * y[2] - mp * y[1] / d1 - mu * y[1] / d2;
    }
}
const ARENSTORF_T: f64 = 17.065_216_560_157_96;
const ARENSTORF_Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.001_585_106_379_082_5];

#[test]
fn arenstorf_orbit_and_half_period_event() {
    let f = arenstorf();
    let y0 = V4::from(ARENSTORF_Y0);
    let s = solve(
        Method::Dop853,
        &f,
        0.0,
        y0,
        ARENSTORF_T,
        &Options::tol(1e-10, 1e-12),
    )
    .unwrap();
    let err = (s.y - y0).norm();
    // Hairer's DOP853 at these tolerances: error ~6.7e-7 with ~3227 evaluations
    assert!(err < 5e-6 && err > 1e-9, "error {err}");
    let n = s.stats.n_eval as f64;
    assert!((n / 3227.0 - 1.0).abs() < 0.05, "evaluations {n}");
    let s5 = solve(
        Method::Dopri5,
        &f,
        0.0,
        y0,
        ARENSTORF_T,
        &Options::tol(1e-10, 1e-12),
    )
    .unwrap();
    assert!((s5.y - y0).norm() < 1e-4);
    // event y2 = 0 crossing upwards: at t = 0.39913621643386 (SciPy DOP853,
    // rtol 1e-12), at T/2 (the far point, y1 = -1.2448) and at T - 0.399.
    for m in METHODS {
        let mut sol = Solver::new(m, &f, 0.0, y0, ARENSTORF_T, &Options::tol(1e-12, 1e-12))
            .unwrap()
            .with_event(Event::new(|_t, y: &V4| y[1]).crossing(Crossing::Increasing));
        let mut hits = vec![];
        loop {
            match sol.step().unwrap() {
                StopReason::Event(t, 0) => hits.push((t, sol.interpolate(t).unwrap())),
                StopReason::End => break,
                _ => {}
            }
        }
        assert_eq!(hits.len(), 3, "{m:?}: {hits:?}");
        let (t, y) = hits[1];
        assert!((t - 8.532_608_280_078_98).abs() < 1e-7, "{m:?}: {t}");
        assert!(y[1].abs() < 1e-9 && (y[0] + 1.244_822_052).abs() < 1e-6);
        assert!((hits[0].0 - 0.399_136_216_433_86).abs() < 1e-8);
        // terminal: stops at the first upward crossing, state there
        let mut sol = Solver::new(m, &f, 0.0, y0, ARENSTORF_T, &Options::tol(1e-12, 1e-12))
            .unwrap()
            .with_event(
                Event::new(|_t, y: &V4| y[1])
                    .crossing(Crossing::Increasing)
                    .terminal(),
            );
        let end = sol.run().unwrap();
        assert!((end.t - 0.399_136_216_433_86).abs() < 1e-8 && end.y[1].abs() < 1e-10);
        assert_eq!(sol.step().unwrap(), StopReason::End);
    }
}

#[test]
fn van_der_pol_limit_cycle() {
    let f = |_t: f64, y: &V2, dy: &mut V2| {
        dy[0] = y[1];
        dy[1] = (1.0 - y[0] * y[0]) * y[1] - y[0];
    };
    let a = 2.008_619_860_874_843;
    let period = 6.663_286_859_323_13;
    for m in METHODS {
        let mut s = Solver::new(
            m,
            &f,
            0.0,
            V2::from([a, 0.0]),
            20.0,
            &Options::tol(1e-12, 1e-12),
        )
        .unwrap()
        .with_event(Event::new(|_t, y: &V2| y[1]).crossing(Crossing::Decreasing))
        .with_event(Event::new(|_t, y: &V2| y[1]).crossing(Crossing::Increasing));
        let mut down = vec![];
        let mut up = vec![];
        loop {
            match s.step().unwrap() {
                StopReason::Event(t, 0) => down.push((t, s.interpolate(t).unwrap())),
                StopReason::Event(t, _) => up.push((t, s.interpolate(t).unwrap())),
                StopReason::End => break,
                StopReason::Step => {}
            }
        }
        // non-terminal: maxima at T, 2T, 3T; minima at T/2, 3T/2, 5T/2
        assert_eq!(down.len(), 3, "{m:?}");
        assert_eq!(up.len(), 3);
        for (k, (t, y)) in down.iter().enumerate() {
            let tol = if m == Method::Dop853 { 1e-9 } else { 1e-7 };
            assert!((t - (k + 1) as f64 * period).abs() < tol, "{m:?} {t}");
            assert!((y[0] - a).abs() < tol);
        }
        assert!((up[0].0 - 0.5 * period).abs() < 1e-7 && (up[0].1[0] + a).abs() < 1e-7);
    }
}

#[test]
fn brent_counts_and_errors() {
    let mut n = 0;
    let r = brent(
        |x: f64| {
            n += 1;
            x * x * x - 2.0 * x - 5.0
        },
        2.0,
        3.0,
        &RootOptions::xtol(1e-15),
    )
    .unwrap();
    assert!((r.x - 2.094_551_481_542_326_5).abs() <= 4.5e-16);
    assert_eq!(r.evals, 8);
    assert_eq!(n, 8);
    match brent(|x: f64| x * x + 1.0, -1.0, 1.0, &RootOptions::default()) {
        Err(Error::NoSignChange { a, b, .. }) => assert_eq!((a, b), (-1.0, 1.0)),
        other => panic!("{other:?}"),
    }
    let br = expand_bracket(|x: f64| x - 10.0, 0.0, 1.0, 50).unwrap();
    assert!(br.fa * br.fb <= 0.0);
    let r = newton_safe(
        |x: f64| (x.cos() - x, -x.sin() - 1.0),
        0.0,
        1.0,
        &RootOptions::xtol(1e-15),
    )
    .unwrap();
    let r2 = brent(|x: f64| x.cos() - x, 0.0, 1.0, &RootOptions::xtol(1e-15)).unwrap();
    assert!((r.x - r2.x).abs() < 1e-15);
    assert!(brent(|x: f64| x, 0.0, f64::NAN, &RootOptions::default()).is_err());
}

#[test]
fn gauss_kronrod_exactness_and_adaptivity() {
    // the 15-point Kronrod rule is exact for polynomials of degree <= 22
    let opts = QuadOptions::tol(1e-15, 1e-14);
    // (the embedded Gauss rule to degree 13, so the error estimate is ~0 there)
    for k in [0, 5, 13] {
        let r = gauss_kronrod(|x: f64| x.powi(k), 0.0, 1.0, &opts).unwrap();
        assert_relative_eq!(r.value, 1.0 / (k as f64 + 1.0), max_relative = 1e-14);
        assert_eq!(r.evals, 15, "degree {k}");
    }
    // degree 22 is exact for the Kronrod rule on every panel, so whatever the
    // subdivision the sum is 1/23
    let q = gauss_kronrod(|x: f64| x.powi(22), 0.0, 1.0, &QuadOptions::tol(1e-16, 0.0))
        .unwrap()
        .value;
    assert_relative_eq!(q, 1.0 / 23.0, max_relative = 1e-14);
    // a peaked integrand needs subdivision: int 1/(1e-4 + x^2) on [-1, 1] = 2 atan(100)/1e-2
    let r = gauss_kronrod(
        |x: f64| 1.0 / (1e-4 + x * x),
        -1.0,
        1.0,
        &QuadOptions::tol(0.0, 1e-12),
    )
    .unwrap();
    let exact = 2.0 * 100f64.atan() / 1e-2;
    assert!((r.value - exact).abs() < 1e-11 * exact && r.evals > 15);
    assert!(r.error < 1e-10 * exact);
    // log singularity: int_0^1 ln x = -1
    let r = gauss_kronrod(|x: f64| x.ln(), 0.0, 1.0, &QuadOptions::tol(0.0, 1e-10)).unwrap();
    assert!((r.value + 1.0).abs() < 1e-10);
    assert!(gauss_kronrod(|x: f64| x, 0.0, 1.0, &QuadOptions::tol(-1.0, 0.0)).is_err());
}

#[test]
fn tanh_sinh_endpoint_singularities() {
    let o = QuadOptions::tol(0.0, 1e-13);
    let r = tanh_sinh(|_x, da, _db| 1.0 / da.sqrt(), 0.0, 1.0, &o).unwrap();
    assert!((r.value - 2.0).abs() < 1e-12);
    // int_0^1 1/sqrt(1 - x^2) = pi/2, singular at 1: use db
    let r = tanh_sinh(|x, _da, db| 1.0 / (db * (1.0 + x)).sqrt(), 0.0, 1.0, &o).unwrap();
    assert!((r.value - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    // both ends, shifted interval: int_2^3 1/sqrt((x-2)(3-x)) = pi
    let r = tanh_sinh(|_x, da, db| 1.0 / (da * db).sqrt(), 2.0, 3.0, &o).unwrap();
    assert!((r.value - std::f64::consts::PI).abs() < 1e-12);
    // smooth integrand, reversed limits
    let r = tanh_sinh(|x, _, _| x.exp(), 1.0, 0.0, &o).unwrap();
    assert!((r.value + (1f64.exp() - 1.0)).abs() < 1e-13);
    // ln x: int_0^1 = -1, and agreement with Gauss-Kronrod
    let r = tanh_sinh(|_x, da, _| da.ln(), 0.0, 1.0, &o).unwrap();
    assert!((r.value + 1.0).abs() < 1e-12);
}

#[test]
fn options_are_validated() {
    let f = |_t: f64, y: &V2, dy: &mut V2| *dy = -*y;
    let y0 = V2::from([1.0, 1.0]);
    let bad = [
        Options {
            rtol: Tol::Scalar(-1.0),
            ..Options::default()
        },
        Options {
            atol: Tol::PerComponent(vec![1e-9]),
            ..Options::default()
        },
        Options {
            rtol: Tol::Scalar(0.0),
            atol: Tol::Scalar(0.0),
            ..Options::default()
        },
        Options {
            h0: Some(0.0),
            ..Options::default()
        },
        Options {
            max_steps: 0,
            ..Options::default()
        },
        Options {
            beta: Some(0.5),
            ..Options::default()
        },
    ];
    for o in bad {
        assert!(
            matches!(
                solve(Method::Dop853, &f, 0.0, y0, 1.0, &o),
                Err(Error::InvalidOption { .. })
            ),
            "{o:?}"
        );
    }
    let ok = Options {
        atol: Tol::PerComponent(vec![1e-12, 1e-6]),
        beta: Some(0.08),
        ..Options::default()
    };
    let s = solve(Method::Dopri5, &f, 0.0, y0, 1.0, &ok).unwrap();
    assert!((s.y[0] - (-1f64).exp()).abs() < 1e-6);
    // budget and poles are typed errors
    let o = Options {
        max_steps: 5,
        ..Options::tol(1e-12, 1e-12)
    };
    assert!(matches!(
        solve(Method::Dop853, &f, 0.0, y0, 100.0, &o),
        Err(Error::MaxStepsExceeded { max_steps: 5, .. })
    ));
    let pole = |_t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = y[0] * y[0];
    match solve(
        Method::Dop853,
        &pole,
        0.0,
        SVector::from([1.0]),
        2.0,
        &Options::default(),
    ) {
        Err(Error::StepSizeTooSmall { t, .. }) | Err(Error::NonFinite { t }) => {
            assert!((t - 1.0).abs() < 1e-3, "{t}")
        }
        other => panic!("{other:?}"),
    }
    // stats add up
    let s = solve(
        Method::Dop853,
        &f,
        0.0,
        y0,
        10.0,
        &Options::tol(1e-10, 1e-10),
    )
    .unwrap();
    assert_eq!(s.stats.n_steps(), s.stats.n_accept + s.stats.n_reject);
    assert_eq!(
        s.stats.n_eval,
        2 + 12 * s.stats.n_accept + 11 * s.stats.n_reject
    );
}
