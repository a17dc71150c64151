//! Side-by-side benchmarks of `ldc-ode` against peer crates: Arenstorf with
//! DOP853 (`ode_solvers`), Bratu lambda = 1 by shooting
//! (`differential-equations`). Evaluation counts and errors are printed once
//! before timing. Run with `cargo bench -p ldc-ode-peers`.
#![allow(missing_docs)] // criterion_group! generates an undocumented fn

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

use ldc_ode::{
    shoot_newton, shoot_scalar, solve, Method, NewtonOptions, Options, RootOptions, ScalarProblem,
    ShootOptions, VectorProblem,
};
use nalgebra::SVector;

const MU: f64 = 0.012277471;
const T_END: f64 = 17.065_216_560_157_96;
const Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.001_585_106_379_082_5];

#[inline(always)]
fn arenstorf_rhs(y: &[f64], dy: &mut [f64]) {
    let mp = 1.0 - MU;
    let d1 = ((y[0] + MU).powi(2) + y[1] * y[1]).powf(1.5);
    let d2 = ((y[0] - mp).powi(2) + y[1] * y[1]).powf(1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = y[0] + 2.0 * y[3] - mp * (y[0] + MU) / d1 - MU * (y[0] - mp) / d2;
    dy[3] = y[1] - 2.0 * y[2] - mp * y[1] / d1 - MU * y[1] / d2;
}

fn ours_arenstorf() -> (SVector<f64, 4>, usize) {
    let f = |_t: f64, y: &SVector<f64, 4>, dy: &mut SVector<f64, 4>| {
        arenstorf_rhs(y.as_slice(), dy.as_mut_slice())
    };
    let s = solve(
        Method::Dop853,
        &f,
        0.0,
        SVector::from(Y0),
        T_END,
        &Options::tol(1e-10, 1e-12),
    )
    .unwrap_or_else(|e| unreachable!("{e}"));
    (s.y, s.stats.n_eval)
}

struct PeerArenstorf;
impl ode_solvers::System<f64, ode_solvers::Vector4<f64>> for PeerArenstorf {
    fn system(&self, _t: f64, y: &ode_solvers::Vector4<f64>, dy: &mut ode_solvers::Vector4<f64>) {
        arenstorf_rhs(y.as_slice(), dy.as_mut_slice());
    }
}

fn peer_arenstorf() -> (ode_solvers::Vector4<f64>, u32) {
    let y0 = ode_solvers::Vector4::new(Y0[0], Y0[1], Y0[2], Y0[3]);
    let mut st = ode_solvers::Dop853::new(PeerArenstorf, 0.0, T_END, T_END, y0, 1e-10, 1e-12);
    let stats = st.integrate().unwrap_or_else(|e| unreachable!("{e:?}"));
    let y = *st.y_out().last().unwrap_or_else(|| unreachable!());
    (y, stats.num_eval)
}

fn bratu_rhs(lambda: f64) -> impl Fn(f64, &SVector<f64, 2>, &mut SVector<f64, 2>) {
    move |_t, y, dy| {
        dy[0] = y[1];
        dy[1] = -lambda * y[0].exp();
    }
}

fn ours_bratu_brent() -> (f64, usize) {
    let problem = ScalarProblem {
        family: |_s| bratu_rhs(1.0),
        init: |s| SVector::<f64, 2>::from([0.0, s]),
        residual: |_t, y1: &SVector<f64, 2>| y1[0],
        t0: 0.0,
        t1: 1.0,
        stop: None,
        bracket: (0.0, 2.0),
    };
    let opts = ShootOptions {
        root: RootOptions::xtol(1e-12),
        ..ShootOptions::tol(1e-12, 1e-12)
    };
    let r = shoot_scalar(&problem, &opts).unwrap_or_else(|e| unreachable!("{e}"));
    (r.s, r.rhs_evals)
}

fn ours_bratu_newton() -> (f64, usize) {
    let problem = VectorProblem {
        system: &bratu_rhs(1.0),
        init: |s: &SVector<f64, 1>| SVector::<f64, 2>::from([0.0, s[0]]),
        residual: |y1: &SVector<f64, 2>| SVector::<f64, 1>::from([y1[0]]),
        t0: 0.0,
        t1: 1.0,
        s0: SVector::<f64, 1>::from([1.0]),
    };
    let opts = ShootOptions {
        newton: NewtonOptions {
            ftol: 1e-12,
            ..NewtonOptions::default()
        },
        ..ShootOptions::tol(1e-12, 1e-12)
    };
    let r = shoot_newton(&problem, &opts).unwrap_or_else(|e| unreachable!("{e}"));
    (r.s[0], r.rhs_evals)
}

struct PeerBratu;
impl differential_equations::ode::ODE<f64, [f64; 2]> for PeerBratu {
    fn diff(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = -y[0].exp();
    }
}
impl differential_equations::bvp::Boundary<f64, [f64; 2]> for PeerBratu {
    fn boundary(&self, ya: &[f64; 2], yb: &[f64; 2], res: &mut [f64; 2]) {
        res[0] = ya[0];
        res[1] = yb[0];
    }
}

fn peer_bratu() -> (f64, usize) {
    use differential_equations::prelude::*;
    let ode = ExplicitRungeKutta::dop853().rtol(1e-12).atol(1e-12);
    let solver = Shooting::single(ode).tolerance(1e-12).max_iterations(50);
    let r = BVP::ode(&PeerBratu, 0.0, 1.0, [0.0, 1.0])
        .method(solver)
        .solve()
        .unwrap_or_else(|e| unreachable!("{e:?}"));
    let s = r.iter().next().map(|(_, y)| y[1]).unwrap_or(f64::NAN);
    (s, r.evals.function)
}

fn report() {
    let y0 = SVector::<f64, 4>::from(Y0);
    let (y, n) = ours_arenstorf();
    eprintln!(
        "arenstorf ldc-ode DOP853:     evals {n:5}  |y(T)-y0| = {:.3e}  (Hairer: ~3227, ~6.7e-7)",
        (y - y0).norm()
    );
    let (yp, np) = peer_arenstorf();
    let e = ((yp[0] - Y0[0]).powi(2)
        + (yp[1] - Y0[1]).powi(2)
        + (yp[2] - Y0[2]).powi(2)
        + (yp[3] - Y0[3]).powi(2))
    .sqrt();
    eprintln!("arenstorf ode_solvers Dop853: evals {np:5}  |y(T)-y0| = {e:.3e}");
    let exact = 0.549_352_728_775_270_8;
    let (s, n) = ours_bratu_brent();
    eprintln!(
        "bratu ldc-ode scalar (Brent): evals {n:5}  y'(0) err = {:.2e}",
        (s - exact).abs()
    );
    let (s, n) = ours_bratu_newton();
    eprintln!(
        "bratu ldc-ode Newton (IND):   evals {n:5}  y'(0) err = {:.2e}",
        (s - exact).abs()
    );
    let (s, n) = peer_bratu();
    eprintln!(
        "bratu differential-equations: evals {n:5}  y'(0) err = {:.2e}",
        (s - exact).abs()
    );
}

fn benches(c: &mut Criterion) {
    report();
    let mut g = c.benchmark_group("arenstorf_dop853");
    g.sample_size(30)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    g.bench_function("ldc_ode", |b| b.iter(|| black_box(ours_arenstorf())));
    g.bench_function("ode_solvers", |b| b.iter(|| black_box(peer_arenstorf())));
    g.finish();
    let mut g = c.benchmark_group("bratu_shooting");
    g.sample_size(30)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    g.bench_function("ldc_ode_brent", |b| {
        b.iter(|| black_box(ours_bratu_brent()))
    });
    g.bench_function("ldc_ode_newton", |b| {
        b.iter(|| black_box(ours_bratu_newton()))
    });
    g.bench_function("differential_equations", |b| {
        b.iter(|| black_box(peer_bratu()))
    });
    g.finish();
}

criterion_group!(ode, benches);
criterion_main!(ode);
