//! The collocation equations of docs/MATH.md section 7.2 and the
//! coefficients of their linearisation.
//!
//! With `Phi(y) = y + e_k f(y)`, `v = a + (a . grad f) e_k`,
//! `J = 1 + d_k f` and the continuation metric
//! `G_s(u) = (1 - s) gbar + s g(u)`:
//!
//! ```text
//! R(y) = |v|_{G_s(Phi(y))} - q mu_s(Phi(y)) J(y),     mean(f) = 0.
//! ```
//!
//! Its derivative in the direction `(df, dq)` is
//! `P df + c (a . grad df) - q mu d_k df - mu J dq` with the pointwise
//! coefficients `c = (G v)_k / |v|_G` and
//! `P = s [ v^T g_k v / (2 |v|_G) - q J mu tr(G^-1 g_k) / 2 ]`,
//! `g_k = d g / d u_k` at `Phi(y)` (the metric trait gives `g` only: a
//! fourth-order central difference, relative error about 1e-10, which only
//! slows Newton's final digits, not its fixed point).

use super::grid::Grid;
use super::SpectralError;
use crate::FairError;
use ldc_core::Meter;
use ldc_metric::metric::{check_tensor, determinant};
use ldc_metric::Metric;
use nalgebra::{DMatrix, SMatrix, SVector};

/// Step of the central difference for `d g / d u_k`.
const FD_STEP: f64 = 1e-3;

/// One collocation problem: metric, direction, grid axes, deformed axis.
#[derive(Debug, Clone)]
pub(crate) struct Problem<'a, M: ?Sized, const D: usize> {
    pub metric: &'a M,
    pub a: SVector<f64, D>,
    /// Original axes of the grid (the axes `f` depends on).
    pub axes: Vec<usize>,
    /// Position of the deformed axis in `axes`.
    pub kd: usize,
    /// The grid mean of `g` (the continuation's start).
    pub gbar: SMatrix<f64, D, D>,
    /// The solve's budget, asked every [`EVAL_CHECK`] points of an
    /// evaluation (a fine grid's evaluation takes seconds).
    pub meter: Meter,
}

/// Grid points between two budget checks of [`Problem::eval`].
const EVAL_CHECK: usize = 4096;

/// Residual and linearisation coefficients at one state.
#[derive(Debug, Clone)]
pub(crate) struct Eval {
    pub r: Vec<f64>,
    pub p: Vec<f64>,
    pub c: Vec<f64>,
    pub qmu: Vec<f64>,
    pub muj: Vec<f64>,
    pub min_j: f64,
}

fn wrap(x: f64) -> f64 {
    x - x.floor()
}

impl<M: Metric<D> + ?Sized, const D: usize> Problem<'_, M, D> {
    /// The deformed (original) axis.
    pub fn k(&self) -> usize {
        self.axes[self.kd]
    }

    /// Weights of `a . grad` on the grid axes.
    pub fn a_weights(&self) -> Vec<f64> {
        self.axes.iter().map(|&i| self.a[i]).collect()
    }

    /// Weights of `d_k` on the grid axes.
    pub fn k_weights(&self) -> Vec<f64> {
        (0..self.axes.len())
            .map(|j| if j == self.kd { 1.0 } else { 0.0 })
            .collect()
    }

    /// `|a|_gbar`: the scale of residuals.
    pub fn scale(&self) -> f64 {
        (self.a.transpose() * self.gbar * self.a)[(0, 0)].sqrt()
    }

    /// `q` of the averaged metric, `|a|_gbar / sqrt(det gbar)` (`f = 0`).
    pub fn q0(&self) -> f64 {
        self.scale() / determinant(&self.gbar).sqrt()
    }

    fn tensor_checked(&self, u: &SVector<f64, D>) -> Result<SMatrix<f64, D, D>, FairError> {
        let g = self.metric.tensor(u);
        if g.iter().all(|x| x.is_finite()) && determinant(&g) > 0.0 {
            Ok(g)
        } else {
            check_tensor(u, &g)?;
            Err(FairError::Numerical(format!(
                "metric tensor is singular at u = {:?}",
                u.as_slice()
            )))
        }
    }

    /// `d g / d u_k` at `u` (fourth-order central difference, wrapping).
    fn tensor_dk(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let k = self.k();
        let at = |d: f64| {
            let mut v = *u;
            v[k] = wrap(v[k] + d);
            self.metric.tensor(&v)
        };
        let h = FD_STEP;
        (at(-2.0 * h) - at(2.0 * h) + 8.0 * (at(h) - at(-h))) / (12.0 * h)
    }

    /// The point `Phi(y)` of grid point `i` with deformation value `fi`.
    pub fn phi(&self, g: &Grid, i: usize, fi: f64) -> SVector<f64, D> {
        let mut u = SVector::<f64, D>::zeros();
        for (j, &ax) in self.axes.iter().enumerate() {
            u[ax] = g.digit(i, j) as f64 / g.n as f64;
        }
        let k = self.k();
        u[k] = wrap(u[k] + fi);
        u
    }

    /// Residual (and with `jac` the linearisation coefficients) at `(f, q)`
    /// and continuation parameter `s`.
    pub fn eval(&self, g: &Grid, f: &[f64], q: f64, s: f64, jac: bool) -> Result<Eval, FairError> {
        let fhat = g.forward(f);
        let sg = g.derivative(&fhat, &self.a_weights());
        let dk = g.derivative(&fhat, &self.k_weights());
        let k = self.k();
        let n = g.len;
        let mut e = Eval {
            r: vec![0.0; n],
            p: vec![0.0; if jac { n } else { 0 }],
            c: vec![0.0; if jac { n } else { 0 }],
            qmu: vec![0.0; if jac { n } else { 0 }],
            muj: vec![0.0; if jac { n } else { 0 }],
            min_j: f64::INFINITY,
        };
        for i in 0..n {
            if i % EVAL_CHECK == 0
                && let Some(stop) = self.meter.interrupted()
            {
                return Err(FairError::Spectral(SpectralError::Budget {
                    stop: stop.name(),
                    during: "evaluating the collocation equations",
                }));
            }
            let u = self.phi(g, i, f[i]);
            let gs = self.gbar * (1.0 - s) + self.tensor_checked(&u)? * s;
            let mut v = self.a;
            v[k] += sg[i];
            let gv = gs * v;
            let speed = v.dot(&gv).max(0.0).sqrt();
            let mu = determinant(&gs).max(0.0).sqrt();
            let jj = 1.0 + dk[i];
            e.min_j = e.min_j.min(jj);
            e.r[i] = speed - q * mu * jj;
            if jac {
                let gk = self.tensor_dk(&u) * s;
                let gk_v = gk * v;
                let tr = trace_inverse_times(gs.as_slice(), gk.as_slice(), D);
                e.p[i] = v.dot(&gk_v) / (2.0 * speed) - q * jj * 0.5 * mu * tr;
                e.c[i] = gv[k] / speed;
                e.qmu[i] = q * mu;
                e.muj[i] = mu * jj;
            }
            if !e.r[i].is_finite() {
                return Err(FairError::Numerical(format!(
                    "collocation residual is not finite at u = {:?}",
                    u.as_slice()
                )));
            }
        }
        Ok(e)
    }
}

/// `tr(g^-1 g_k)` of `n x n` column-major `g` and `g_k`, NaN when `g` is
/// singular (the derivative of `log det g`, so of `mu`, along `g_k`).
///
/// Not generic in the dimension: nalgebra's inverse unrolls closed forms
/// up to 4 x 4 into every fixed size it is compiled for (a tenth of the
/// facade's code at 16 sizes); the dynamic matrix takes the same closed
/// form or LU branch by its run-time size, so the numbers are the same.
fn trace_inverse_times(g: &[f64], gk: &[f64], n: usize) -> f64 {
    match DMatrix::from_column_slice(n, n, g).try_inverse() {
        Some(inv) => (0..n)
            .map(|i| (0..n).map(|j| inv[(i, j)] * gk[j + n * i]).sum::<f64>())
            .sum(),
        None => f64::NAN,
    }
}
