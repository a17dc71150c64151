//! Newton's method for systems: damped (backtracking on the residual norm),
//! optional Broyden rank-one updates, linear algebra through faer.

use crate::{Error, Result};
use faer::linalg::solvers::Solve;
use faer::Mat;

/// Options of [`newton`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Converged when the residual's Euclidean norm is at most this.
    pub ftol: f64,
    /// Also converged when the step is below `xtol (1 + |x|)` and the
    /// residual decreased.
    pub xtol: f64,
    /// Largest number of iterations.
    pub max_iter: usize,
    /// Use Broyden's rank-one update instead of a fresh Jacobian after each
    /// step (a fresh Jacobian is still taken when a step fails).
    pub broyden: bool,
    /// Smallest damping factor before giving up.
    pub min_damping: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            ftol: 1e-12,
            xtol: 1e-14,
            max_iter: 50,
            broyden: false,
            min_damping: 1e-6,
        }
    }
}

impl NewtonOptions {
    /// Validate: `ftol >= 0`, `xtol >= 0`, `max_iter >= 1`,
    /// `min_damping` in `(0, 1]`.
    pub fn check(&self) -> Result<()> {
        let valid = self.ftol >= 0.0
            && self.xtol >= 0.0
            && self.max_iter > 0
            && self.min_damping > 0.0
            && self.min_damping <= 1.0;
        if !valid {
            return Err(Error::InvalidOption {
                name: "NewtonOptions",
                value: format!("{self:?}"),
                valid: "ftol >= 0, xtol >= 0, max_iter >= 1, min_damping in (0, 1]",
            });
        }
        Ok(())
    }
}

/// Result of [`newton`].
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonResult {
    /// The solution.
    pub x: Vec<f64>,
    /// Euclidean norm of the residual there.
    pub residual: f64,
    /// Iterations.
    pub iterations: usize,
    /// Residual evaluations (excluding those inside Jacobian evaluations).
    pub evals: usize,
    /// Jacobian evaluations.
    pub jac_evals: usize,
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Forward-difference Jacobian of `f` at `x` (`fx = f(x)`).
pub fn fd_jacobian<F: FnMut(&[f64], &mut [f64]) -> Result<()>>(
    f: &mut F,
    x: &[f64],
    fx: &[f64],
    jac: &mut Mat<f64>,
) -> Result<()> {
    let n = x.len();
    let m = fx.len();
    let mut xp = x.to_vec();
    let mut fp = vec![0.0; m];
    for j in 0..n {
        let d = f64::EPSILON.sqrt() * x[j].abs().max(1.0);
        xp[j] = x[j] + d;
        let d = xp[j] - x[j];
        f(&xp, &mut fp)?;
        for i in 0..m {
            jac[(i, j)] = (fp[i] - fx[i]) / d;
        }
        xp[j] = x[j];
    }
    Ok(())
}

/// Damped Newton on `f(x) = 0` (square system) from `x0`.
///
/// `f` writes the residual into its second argument and may fail (for a
/// shooting residual: the IVP hit a pole); a failed trial point is treated
/// like one that does not decrease the residual, and the step is halved.
/// `jac`, when given, writes the Jacobian; otherwise forward differences are used.
///
/// ```
/// use ldc_ode::{newton, NewtonOptions};
/// // x^2 + y^2 = 4, x y = 1
/// let f = |x: &[f64], r: &mut [f64]| -> ldc_ode::Result<()> {
///     r[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
///     r[1] = x[0] * x[1] - 1.0;
///     Ok(())
/// };
/// let s = newton(f, None::<fn(&[f64], &mut faer::Mat<f64>) -> ldc_ode::Result<()>>, &[2.0, 0.3], &NewtonOptions::default()).unwrap();
/// assert!((s.x[0] * s.x[1] - 1.0).abs() < 1e-12);
/// ```
pub fn newton<F, J>(
    mut f: F,
    mut jac: Option<J>,
    x0: &[f64],
    opts: &NewtonOptions,
) -> Result<NewtonResult>
where
    F: FnMut(&[f64], &mut [f64]) -> Result<()>,
    J: FnMut(&[f64], &mut Mat<f64>) -> Result<()>,
{
    let n = x0.len();
    if n == 0 {
        return Err(Error::InvalidInput(
            "Newton needs at least one unknown".into(),
        ));
    }
    opts.check()?;
    let mut x = x0.to_vec();
    let mut fx = vec![0.0; n];
    f(&x, &mut fx)?;
    let mut evals = 1;
    let mut jac_evals = 0;
    let mut jm = Mat::<f64>::zeros(n, n);
    let mut fresh = false;
    let eval_jac =
        |x: &[f64], fx: &[f64], jm: &mut Mat<f64>, f: &mut F, jac: &mut Option<J>| -> Result<()> {
            match jac.as_mut() {
                Some(j) => j(x, jm),
                None => fd_jacobian(f, x, fx, jm),
            }
        };
    let mut fnorm = norm(&fx);
    if !fnorm.is_finite() {
        return Err(Error::NonFiniteValue { x: x[0] });
    }
    let mut have_jac = false;
    let mut xt = vec![0.0; n];
    let mut ft = vec![0.0; n];
    for it in 1..=opts.max_iter {
        if fnorm <= opts.ftol {
            return Ok(NewtonResult {
                x,
                residual: fnorm,
                iterations: it - 1,
                evals,
                jac_evals,
            });
        }
        if !have_jac || !opts.broyden {
            eval_jac(&x, &fx, &mut jm, &mut f, &mut jac)?;
            jac_evals += 1;
            have_jac = true;
            fresh = true;
        }
        let mut accepted = false;
        for _attempt in 0..2 {
            let lu = jm.partial_piv_lu();
            let mut dx = Mat::<f64>::from_fn(n, 1, |i, _| -fx[i]);
            lu.solve_in_place(dx.as_mut());
            let dxv: Vec<f64> = (0..n).map(|i| dx[(i, 0)]).collect();
            if dxv.iter().all(|v| v.is_finite()) {
                let mut lam = 1.0;
                while lam >= opts.min_damping {
                    for i in 0..n {
                        xt[i] = x[i] + lam * dxv[i];
                    }
                    let ok = f(&xt, &mut ft).is_ok();
                    evals += 1;
                    let ftn = if ok { norm(&ft) } else { f64::INFINITY };
                    if ftn.is_finite() && ftn <= (1.0 - 1e-4 * lam) * fnorm {
                        // Broyden update with s = xt - x, y = ft - fx
                        if opts.broyden {
                            let s: Vec<f64> = (0..n).map(|i| xt[i] - x[i]).collect();
                            let ss: f64 = s.iter().map(|v| v * v).sum();
                            if ss > 0.0 {
                                for i in 0..n {
                                    let mut js = 0.0;
                                    for j in 0..n {
                                        js += jm[(i, j)] * s[j];
                                    }
                                    let c = (ft[i] - fx[i] - js) / ss;
                                    for j in 0..n {
                                        jm[(i, j)] += c * s[j];
                                    }
                                }
                            }
                            fresh = false;
                        }
                        let step = lam * norm(&dxv);
                        let xn = norm(&x);
                        x.copy_from_slice(&xt);
                        fx.copy_from_slice(&ft);
                        fnorm = ftn;
                        accepted = true;
                        if step <= opts.xtol * (1.0 + xn) {
                            return Ok(NewtonResult {
                                x,
                                residual: fnorm,
                                iterations: it,
                                evals,
                                jac_evals,
                            });
                        }
                        break;
                    }
                    lam *= 0.5;
                }
            }
            if accepted || fresh {
                break;
            }
            // a Broyden matrix failed: take a fresh Jacobian and retry once
            eval_jac(&x, &fx, &mut jm, &mut f, &mut jac)?;
            jac_evals += 1;
            fresh = true;
        }
        if !accepted {
            if fnorm <= opts.ftol {
                break;
            }
            return Err(Error::NewtonNotConverged {
                iterations: it,
                residual: fnorm,
            });
        }
    }
    if fnorm <= opts.ftol {
        return Ok(NewtonResult {
            x,
            residual: fnorm,
            iterations: opts.max_iter,
            evals,
            jac_evals,
        });
    }
    Err(Error::NewtonNotConverged {
        iterations: opts.max_iter,
        residual: fnorm,
    })
}
