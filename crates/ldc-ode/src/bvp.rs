//! Vector single shooting and multiple shooting for two-point boundary
//! value problems, with their Newton (feature `bvp`, off by default: no
//! part of ldcurves outside this crate uses them).
//!
//! Jacobians come from internal numerical differentiation (perturbed
//! trajectories re-integrated along the nominal run's step sequence, Bock
//! 1981) or from the variational equations of the discrete scheme; never
//! from finite differences through independently adapted steps.

use crate::fixed::{fixed_steps, fixed_steps_variational};
use crate::newton::newton;
use crate::shoot::check_span;
use crate::{Error, FixedMethod, Method, Options, Result, ShootOptions, Solver, System};
use faer::Mat;
use nalgebra::{SMatrix, SVector};
use std::cell::Cell;

/// How shooting Jacobians are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Sensitivity {
    /// Internal numerical differentiation: perturbed initial values are
    /// integrated along the nominal step sequence (no step-size adaptation).
    #[default]
    Ind,
    /// Variational equations of the discrete scheme along the nominal step
    /// sequence, with [`System::jacobian`] or a central-difference Jacobian.
    Variational,
}

/// A single-shooting problem with `M` unknowns for [`shoot_newton`]:
/// `y(t0) = init(s)`, `residual(y(t1)) = 0`, Newton from `s0`.
#[derive(Debug, Clone, Copy)]
pub struct VectorProblem<'a, S, I, R, const M: usize> {
    /// The system.
    pub system: &'a S,
    /// The initial state for the unknowns.
    pub init: I,
    /// The residual of the end state (`M` components).
    pub residual: R,
    /// Start of the interval.
    pub t0: f64,
    /// End of the interval.
    pub t1: f64,
    /// Starting guess of the unknowns.
    pub s0: SVector<f64, M>,
}

/// A multiple-shooting problem for [`multiple_shooting`]: `y' = f(t, y)`,
/// `bc(y(a), y(b)) = 0` on the nodes `a = t_0 < ... < t_m = b` (or
/// decreasing), starting from the node profile `guess(t_k)`.
#[derive(Debug, Clone, Copy)]
pub struct MultiProblem<'a, S, G, B> {
    /// The system.
    pub system: &'a S,
    /// The nodes, strictly monotone, at least two.
    pub nodes: &'a [f64],
    /// The user's idea of the solution at the nodes.
    pub guess: G,
    /// The `N` boundary conditions `bc(y(a), y(b)) = 0`.
    pub bc: B,
}

/// Integrates adaptively and returns the end state and the step sequence.
fn shot<const N: usize, S: System<f64, N>>(
    method: Method,
    sys: &S,
    t0: f64,
    y0: SVector<f64, N>,
    t1: f64,
    opts: &Options<f64>,
    evals: &Cell<usize>,
) -> Result<(SVector<f64, N>, Vec<f64>)> {
    let mut s = Solver::new(method, sys, t0, y0, t1, opts)?
        .without_dense()
        .record_steps();
    let sol = s.run()?;
    evals.set(evals.get() + sol.stats.n_eval);
    Ok((sol.y, s.steps().to_vec()))
}

/// Sensitivity `d y(t1) / d y0` along the step sequence `steps`.
fn flow_jacobian<const N: usize, S: System<f64, N>>(
    method: Method,
    sys: &S,
    t0: f64,
    y0: &SVector<f64, N>,
    steps: &[f64],
    sens: Sensitivity,
    evals: &Cell<usize>,
) -> Result<SMatrix<f64, N, N>> {
    let fm = FixedMethod::from(method);
    let stages = match method {
        Method::Dopri5 => 6,
        Method::Dop853 => 12,
    };
    match sens {
        Sensitivity::Variational => {
            let (_, phi) = fixed_steps_variational(fm, sys, t0, *y0, steps)?;
            evals.set(evals.get() + steps.len() * stages * (1 + 2 * N));
            Ok(phi)
        }
        Sensitivity::Ind => {
            let base = fixed_steps(fm, sys, t0, *y0, steps)?;
            let mut phi = SMatrix::<f64, N, N>::zeros();
            for j in 0..N {
                let d = f64::EPSILON.sqrt() * y0[j].abs().max(1.0);
                let mut yp = *y0;
                yp[j] += d;
                let d = yp[j] - y0[j];
                let y1 = fixed_steps(fm, sys, t0, yp, steps)?;
                phi.set_column(j, &((y1 - base) / d));
            }
            evals.set(evals.get() + steps.len() * stages * (N + 1));
            Ok(phi)
        }
    }
}

/// Result of [`shoot_newton`].
#[derive(Debug, Clone, PartialEq)]
pub struct VectorShot<const N: usize, const M: usize> {
    /// The unknowns.
    pub s: SVector<f64, M>,
    /// Initial state.
    pub y0: SVector<f64, N>,
    /// End state.
    pub y1: SVector<f64, N>,
    /// Residual norm.
    pub residual: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// Right-hand side evaluations (IVPs and sensitivities).
    pub rhs_evals: usize,
}

/// Single shooting with `M` unknowns by damped Newton (see
/// [`VectorProblem`]). The Jacobian is `dR/dy1 * Phi * dinit/ds`, with
/// `Phi` from `opts.sensitivity` and the two algebraic factors by forward
/// differences.
pub fn shoot_newton<const N: usize, const M: usize, S, I, R>(
    problem: &VectorProblem<'_, S, I, R, M>,
    opts: &ShootOptions,
) -> Result<VectorShot<N, M>>
where
    S: System<f64, N>,
    I: Fn(&SVector<f64, M>) -> SVector<f64, N>,
    R: Fn(&SVector<f64, N>) -> SVector<f64, M>,
{
    opts.check()?;
    let VectorProblem {
        system: sys,
        init,
        residual,
        t0,
        t1,
        s0,
    } = problem;
    let (sys, t0, t1, s0) = (*sys, *t0, *t1, *s0);
    check_span(t0, t1)?;
    let (method, ode_opts, newton_opts, sens) =
        (opts.method, &opts.ode, &opts.newton, opts.sensitivity);
    Solver::new(method, sys, t0, init(&s0), t1, ode_opts)?;
    let evals = Cell::new(0usize);
    let f = |x: &[f64], r: &mut [f64]| -> Result<()> {
        let s = SVector::<f64, M>::from_column_slice(x);
        let y1 = crate::solve(method, sys, t0, init(&s), t1, ode_opts)
            .inspect(|sol| evals.set(evals.get() + sol.stats.n_eval))?
            .y;
        r.copy_from_slice(residual(&y1).as_slice());
        Ok(())
    };
    let jac = |x: &[f64], jm: &mut Mat<f64>| -> Result<()> {
        let s = SVector::<f64, M>::from_column_slice(x);
        let y0 = init(&s);
        let (y1, steps) = shot(method, sys, t0, y0, t1, ode_opts, &evals)?;
        let phi = flow_jacobian(method, sys, t0, &y0, &steps, sens, &evals)?;
        // dinit/ds and dR/dy1 by forward differences of the algebraic maps
        let mut di = SMatrix::<f64, N, M>::zeros();
        for j in 0..M {
            let d = f64::EPSILON.sqrt() * s[j].abs().max(1.0);
            let mut sp = s;
            sp[j] += d;
            di.set_column(j, &((init(&sp) - y0) / (sp[j] - s[j])));
        }
        let r0 = residual(&y1);
        let mut dr = SMatrix::<f64, M, N>::zeros();
        for j in 0..N {
            let d = f64::EPSILON.sqrt() * y1[j].abs().max(1.0);
            let mut yp = y1;
            yp[j] += d;
            dr.set_column(j, &((residual(&yp) - r0) / (yp[j] - y1[j])));
        }
        let jj = dr * phi * di;
        for i in 0..M {
            for j in 0..M {
                jm[(i, j)] = jj[(i, j)];
            }
        }
        Ok(())
    };
    let res = newton(f, Some(jac), s0.as_slice(), newton_opts)?;
    let s = SVector::<f64, M>::from_column_slice(&res.x);
    let y0 = init(&s);
    let y1 = crate::solve(method, sys, t0, y0, t1, ode_opts)?.y;
    Ok(VectorShot {
        s,
        y0,
        y1,
        residual: res.residual,
        iterations: res.iterations,
        rhs_evals: evals.get(),
    })
}

/// Result of [`multiple_shooting`].
#[derive(Debug, Clone, PartialEq)]
pub struct MultiShot<const N: usize> {
    /// The nodes.
    pub nodes: Vec<f64>,
    /// The solution's state at every node (including the last).
    pub states: Vec<SVector<f64, N>>,
    /// Norm of the final residual (continuity and boundary conditions).
    pub residual: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// Right-hand side evaluations.
    pub rhs_evals: usize,
}

/// Multiple shooting (see [`MultiProblem`]).
///
/// Unknowns are the states at `t_0..t_{m-1}`; equations are the continuity
/// conditions `y(t_{k+1}; t_k, x_k) = x_{k+1}` and the boundary conditions.
/// Solved by damped Newton with the block Jacobian from `opts.sensitivity`
/// (assembled densely; faer LU). Unstable problems whose single-shooting IVP
/// has a pole (Troesch) converge, because each segment is short.
pub fn multiple_shooting<const N: usize, S, G, B>(
    problem: &MultiProblem<'_, S, G, B>,
    opts: &ShootOptions,
) -> Result<MultiShot<N>>
where
    S: System<f64, N>,
    G: Fn(f64) -> SVector<f64, N>,
    B: Fn(&SVector<f64, N>, &SVector<f64, N>) -> SVector<f64, N>,
{
    opts.check()?;
    let MultiProblem {
        system: sys,
        nodes,
        guess,
        bc,
    } = problem;
    let (sys, nodes) = (*sys, *nodes);
    let (method, ode_opts, newton_opts, sens) =
        (opts.method, &opts.ode, &opts.newton, opts.sensitivity);
    if nodes.len() < 2 {
        return Err(Error::InvalidInput(format!(
            "multiple shooting needs at least 2 nodes, got {}",
            nodes.len()
        )));
    }
    let inc = nodes[1] > nodes[0];
    for w in nodes.windows(2) {
        let monotone = if inc { w[1] > w[0] } else { w[1] < w[0] };
        if !w[0].is_finite() || !w[1].is_finite() || !monotone {
            return Err(Error::InvalidInput(
                "nodes must be finite and strictly monotone".into(),
            ));
        }
    }
    let m = nodes.len() - 1;
    let dim = m * N;
    Solver::new(method, sys, nodes[0], guess(nodes[0]), nodes[1], ode_opts)?;
    let evals = Cell::new(0usize);
    let state = |x: &[f64], k: usize| SVector::<f64, N>::from_column_slice(&x[k * N..(k + 1) * N]);
    let f = |x: &[f64], r: &mut [f64]| -> Result<()> {
        for k in 0..m {
            let xk = state(x, k);
            let sol = crate::solve(method, sys, nodes[k], xk, nodes[k + 1], ode_opts)?;
            evals.set(evals.get() + sol.stats.n_eval);
            let row = if k + 1 < m {
                sol.y - state(x, k + 1)
            } else {
                bc(&state(x, 0), &sol.y)
            };
            r[k * N..(k + 1) * N].copy_from_slice(row.as_slice());
        }
        Ok(())
    };
    let jac = |x: &[f64], jm: &mut Mat<f64>| -> Result<()> {
        for i in 0..dim {
            for j in 0..dim {
                jm[(i, j)] = 0.0;
            }
        }
        let x0 = state(x, 0);
        for k in 0..m {
            let xk = state(x, k);
            let (yk, steps) = shot(method, sys, nodes[k], xk, nodes[k + 1], ode_opts, &evals)?;
            let g = flow_jacobian(method, sys, nodes[k], &xk, &steps, sens, &evals)?;
            let r0 = k * N;
            if k + 1 < m {
                for i in 0..N {
                    for j in 0..N {
                        jm[(r0 + i, k * N + j)] = g[(i, j)];
                    }
                    jm[(r0 + i, (k + 1) * N + i)] = -1.0;
                }
            } else {
                // boundary rows: dbc/dya (block 0) and dbc/dyb * G_{m-1} (block m-1)
                let b0 = bc(&x0, &yk);
                let mut da = SMatrix::<f64, N, N>::zeros();
                let mut db = SMatrix::<f64, N, N>::zeros();
                for j in 0..N {
                    let d = f64::EPSILON.sqrt() * x0[j].abs().max(1.0);
                    let mut p = x0;
                    p[j] += d;
                    da.set_column(j, &((bc(&p, &yk) - b0) / (p[j] - x0[j])));
                    let d = f64::EPSILON.sqrt() * yk[j].abs().max(1.0);
                    let mut p = yk;
                    p[j] += d;
                    db.set_column(j, &((bc(&x0, &p) - b0) / (p[j] - yk[j])));
                }
                let dbg = db * g;
                for i in 0..N {
                    for j in 0..N {
                        jm[(r0 + i, j)] += da[(i, j)];
                        jm[(r0 + i, k * N + j)] += dbg[(i, j)];
                    }
                }
            }
        }
        Ok(())
    };
    let mut x0 = vec![0.0; dim];
    for k in 0..m {
        x0[k * N..(k + 1) * N].copy_from_slice(guess(nodes[k]).as_slice());
    }
    let res = newton(f, Some(jac), &x0, newton_opts)?;
    let mut states: Vec<SVector<f64, N>> = (0..m).map(|k| state(&res.x, k)).collect();
    let last = crate::solve(method, sys, nodes[m - 1], states[m - 1], nodes[m], ode_opts)?;
    states.push(last.y);
    Ok(MultiShot {
        nodes: nodes.to_vec(),
        states,
        residual: res.residual,
        iterations: res.iterations,
        rhs_evals: evals.get(),
    })
}
