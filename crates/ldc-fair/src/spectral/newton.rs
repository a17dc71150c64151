//! Newton's method on the collocation equations and continuation from the
//! averaged metric, `g_s = (1 - s) gbar + s g` with adaptive steps
//! (docs/MATH.md section 7.2).

use super::error::SpectralError;
use super::grid::Grid;
use super::linear::{apply, dense, gmres, rhs, Precond};
use super::problem::Problem;
use super::SpectralOptions;
use crate::FairError;
use ldc_core::Meter;
use ldc_metric::Metric;

/// Residual (relative to `|a|_gbar`) below which a Newton iteration that
/// stops improving is taken as converged: two orders above the usual
/// tolerance, far below the 1e-9 the refinement checks demand.
const STALL_TOL: f64 = 1e-10;

/// A state of the discrete problem.
#[derive(Debug, Clone)]
pub(crate) struct State {
    pub f: Vec<f64>,
    pub q: f64,
}

/// How a Newton solve ended.
#[derive(Debug, Clone)]
pub(crate) struct Outcome {
    pub converged: bool,
    /// Residual `max |R~| / |a|_gbar` at the end.
    pub residual: f64,
    pub iterations: usize,
    pub min_j: f64,
}

fn budget(meter: &Meter, during: &'static str) -> Result<(), FairError> {
    match meter.interrupted() {
        Some(s) => Err(FairError::Spectral(SpectralError::Budget {
            stop: s.name(),
            during,
        })),
        None => Ok(()),
    }
}

/// Newton at continuation parameter `s` from `st` (updated in place).
pub(crate) fn newton<M: Metric<D> + ?Sized, const D: usize>(
    pb: &Problem<'_, M, D>,
    g: &Grid,
    st: &mut State,
    s: f64,
    opts: &SpectralOptions,
    meter: &Meter,
) -> Result<Outcome, FairError> {
    let scale = pb.scale();
    let aw = pb.a_weights();
    let kw = pb.k_weights();
    let mut prev = f64::INFINITY;
    let mut slow = 0;
    for it in 0..=opts.max_newton {
        budget(meter, "solving the collocation equations")?;
        let e = match pb.eval(g, &st.f, st.q, s, true) {
            Ok(e) => e,
            Err(FairError::Numerical(_)) => {
                return Ok(Outcome {
                    converged: false,
                    residual: f64::INFINITY,
                    iterations: it,
                    min_j: f64::NAN,
                });
            }
            Err(e) => return Err(e),
        };
        let b = rhs(g, &e, &st.f);
        let res = b.iter().fold(0.0_f64, |m, v| m.max(v.abs())) / scale;
        if res <= opts.newton_tol {
            return Ok(Outcome {
                converged: true,
                residual: res,
                iterations: it,
                min_j: e.min_j,
            });
        }
        if !res.is_finite() || it == opts.max_newton {
            return Ok(Outcome {
                converged: false,
                residual: res,
                iterations: it,
                min_j: e.min_j,
            });
        }
        // Quadratic convergence shrinks the residual fast; two steps in a
        // row that do not halve it mean Newton is not converging.
        if res > 0.5 * prev {
            slow += 1;
            if slow >= 2 {
                // Stagnation at the floor set by the differenced metric
                // derivative and the linear solver's accuracy counts as
                // converged below STALL_TOL.
                return Ok(Outcome {
                    converged: res <= STALL_TOL.max(opts.newton_tol),
                    residual: res,
                    iterations: it,
                    min_j: e.min_j,
                });
            }
        }
        prev = res;
        let x = if g.len < opts.dense_limit {
            dense(g, &e, &aw, pb.kd, &b)
        } else {
            let pre = Precond::new(g, &e, &aw, pb.kd);
            let tol = (0.1 * res).clamp(1e-13, 1e-3);
            let (x, rel) = gmres(
                |v| apply(g, &e, &aw, &kw, v),
                |v| pre.solve(v),
                &b,
                tol,
                (opts.gmres_restart, opts.gmres_max),
                &|| meter.interrupted().is_some(),
            );
            budget(meter, "solving the collocation equations")?;
            (rel.is_finite() && rel < 0.5).then_some(x)
        };
        let Some(x) = x else {
            return Ok(Outcome {
                converged: res <= STALL_TOL.max(opts.newton_tol),
                residual: res,
                iterations: it,
                min_j: e.min_j,
            });
        };
        for (fi, dx) in st.f.iter_mut().zip(&x) {
            *fi += dx;
        }
        st.q += x[g.len];
    }
    unreachable_outcome()
}

fn unreachable_outcome() -> Result<Outcome, FairError> {
    Err(FairError::Numerical(
        "Newton loop ended without an outcome".into(),
    ))
}

/// Continuation from `s = 0` (`f = 0`, `q = |a|_gbar / sqrt(det gbar)`) to
/// `s = 1` with adaptive steps; `Err(Continuation)` when a step falls below
/// `opts.min_step`. Returns the state at `s = 1`, the Newton residual there
/// and the number of continuation steps.
pub(crate) fn continuation<M: Metric<D> + ?Sized, const D: usize>(
    pb: &Problem<'_, M, D>,
    g: &Grid,
    opts: &SpectralOptions,
    meter: &Meter,
) -> Result<(State, Outcome, usize), FairError> {
    let mut st = State {
        f: vec![0.0; g.len],
        q: pb.q0(),
    };
    let mut s = 0.0;
    let mut prev: Option<(f64, State)> = None;
    let mut ds = opts.first_step;
    let mut steps = 0;
    let mut last = Outcome {
        converged: true,
        residual: 0.0,
        iterations: 0,
        min_j: 1.0,
    };
    while s < 1.0 {
        let s_try = (s + ds).min(1.0);
        // Secant predictor from the last two accepted states.
        let mut trial = st.clone();
        if let Some((sp, ref sprev)) = prev {
            let t = (s_try - s) / (s - sp);
            for (x, (a, b)) in trial.f.iter_mut().zip(st.f.iter().zip(&sprev.f)) {
                *x = a + t * (a - b);
            }
            trial.q = st.q + t * (st.q - sprev.q);
        }
        let out = newton(pb, g, &mut trial, s_try, opts, meter)?;
        if out.converged && out.min_j > 0.0 {
            prev = Some((s, std::mem::replace(&mut st, trial)));
            s = s_try;
            steps += 1;
            if out.iterations <= 4 {
                ds = (2.0 * ds).min(1.0);
            }
            last = out;
        } else {
            ds *= 0.5;
            if ds < opts.min_step {
                return Err(FairError::Spectral(SpectralError::Continuation {
                    grid: g.n,
                    dims: g.m,
                    s,
                    residual: out.residual,
                }));
            }
        }
    }
    Ok((st, last, steps))
}
