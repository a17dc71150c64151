//! The Newton systems of the collocation problem (docs/MATH.md section 7.2):
//! dense LU with faer for up to a few thousand unknowns, otherwise GMRES
//! preconditioned by the constant-coefficient operator, which is diagonal
//! in Fourier space.
//!
//! Unknowns `x = (df, dq)`; the system is
//! `Pi (L df - mu J dq - df) + df = -(Pi (R - f) + f)`, `mean(df) = -mean(f)`,
//! with `L = P + c (a . grad) - q mu d_k` and `Pi` the projection that
//! removes Nyquist modes (identity on odd grids; on even grids the Nyquist
//! part of `f` is set to zero instead, see `grid`).

use super::grid::Grid;
use super::problem::Eval;
use faer::linalg::solvers::Solve;
use faer::Mat;
use ldc_fft::Complex64;
use std::f64::consts::PI;

/// The right-hand side `-(Pi (R - f) + f, mean f)`.
pub(crate) fn rhs(g: &Grid, e: &Eval, f: &[f64]) -> Vec<f64> {
    let mut t: Vec<f64> = e.r.iter().zip(f).map(|(r, f)| r - f).collect();
    g.remove_nyquist(&mut t);
    let mut b: Vec<f64> = t.iter().zip(f).map(|(t, f)| -(t + f)).collect();
    b.push(-f.iter().sum::<f64>() / g.len as f64);
    b
}

/// Solve by dense LU; `None` if the factors produce non-finite values.
pub(crate) fn dense(g: &Grid, e: &Eval, aw: &[f64], kd: usize, b: &[f64]) -> Option<Vec<f64>> {
    let n = g.len;
    let nn = g.n;
    let d1 = g.diff_matrix();
    // Column-major n x (n + 1) block of the first n rows.
    let mut a = vec![0.0; n * (n + 1)];
    for i in 0..n {
        a[i + i * n] += e.p[i];
        for (j, &w) in aw.iter().enumerate() {
            let coef = e.c[i] * w - if j == kd { e.qmu[i] } else { 0.0 };
            if coef == 0.0 {
                continue;
            }
            let st = g.stride(j);
            let r = g.digit(i, j);
            let base = i - r * st;
            for t in 0..nn {
                a[i + (base + t * st) * n] += coef * d1[r * nn + t];
            }
        }
        a[i + n * n] = -e.muj[i];
    }
    if nn.is_multiple_of(2) {
        for col in 0..=n {
            let c = &mut a[col * n..(col + 1) * n];
            if col < n {
                c[col] -= 1.0;
            }
            g.remove_nyquist(c);
            if col < n {
                c[col] += 1.0;
            }
        }
    }
    let inv_n = 1.0 / n as f64;
    let m = Mat::<f64>::from_fn(n + 1, n + 1, |i, j| {
        if i < n {
            a[i + j * n]
        } else if j < n {
            inv_n
        } else {
            0.0
        }
    });
    let lu = m.partial_piv_lu();
    let mut x = Mat::<f64>::from_fn(n + 1, 1, |i, _| b[i]);
    lu.solve_in_place(x.as_mut());
    let out: Vec<f64> = (0..=n).map(|i| x[(i, 0)]).collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The operator `A x` of the system (matrix-free, FFT derivatives).
pub(crate) fn apply(g: &Grid, e: &Eval, aw: &[f64], kw: &[f64], x: &[f64]) -> Vec<f64> {
    let n = g.len;
    let (df, dq) = (&x[..n], x[n]);
    let hat = g.forward(df);
    let da = g.derivative(&hat, aw);
    let dk = g.derivative(&hat, kw);
    let mut t: Vec<f64> = (0..n)
        .map(|i| e.p[i] * df[i] + e.c[i] * da[i] - e.qmu[i] * dk[i] - e.muj[i] * dq - df[i])
        .collect();
    g.remove_nyquist(&mut t);
    let mut out: Vec<f64> = t.iter().zip(df).map(|(t, d)| t + d).collect();
    out.push(df.iter().sum::<f64>() / n as f64);
    out
}

/// The constant-coefficient preconditioner: the operator with every
/// coefficient replaced by its grid mean, inverted mode by mode.
pub(crate) struct Precond<'g> {
    g: &'g Grid,
    p: f64,
    c: f64,
    qmu: f64,
    muj: f64,
    aw: Vec<f64>,
    kd: usize,
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

impl<'g> Precond<'g> {
    pub fn new(g: &'g Grid, e: &Eval, aw: &[f64], kd: usize) -> Self {
        Precond {
            g,
            p: mean(&e.p),
            c: mean(&e.c),
            qmu: mean(&e.qmu),
            muj: mean(&e.muj),
            aw: aw.to_vec(),
            kd,
        }
    }

    /// `M^{-1} r`.
    pub fn solve(&self, r: &[f64]) -> Vec<f64> {
        let g = self.g;
        let n = g.len;
        let mut hat = g.forward(&r[..n]);
        let r0 = hat[0].re;
        let scale = self.p.abs() + self.c.abs() + self.qmu.abs() + 1e-300;
        for (i, h) in hat.iter_mut().enumerate() {
            if i == 0 || g.is_nyquist(i) {
                continue;
            }
            let mut t = 0.0;
            let mut tk = 0.0;
            for (j, &w) in self.aw.iter().enumerate() {
                let (xi, _) = g.freq(g.digit(i, j));
                t += w * xi;
                if j == self.kd {
                    tk = xi;
                }
            }
            let mut sigma = Complex64::new(self.p, 2.0 * PI * (self.c * t - self.qmu * tk));
            if sigma.norm() < 1e-8 * scale {
                sigma = Complex64::new(1e-8 * scale, 0.0);
            }
            *h /= sigma;
        }
        // Mode 0 with the mean row: f0 = r_n, P f0 - muJ dq = r0.
        let f0 = r[n];
        hat[0] = Complex64::new(f0, 0.0);
        let dq = if self.muj != 0.0 {
            (self.p * f0 - r0) / self.muj
        } else {
            0.0
        };
        let mut x = g.inverse(&hat);
        x.push(dq);
        x
    }
}

/// Restarted GMRES with right preconditioning: returns `x` and the relative
/// residual reached. `stop` is asked before every iteration (the budget: a
/// large system's solve takes seconds); when it says so, the residual
/// returned is NaN.
pub(crate) fn gmres(
    op: impl Fn(&[f64]) -> Vec<f64>,
    pre: impl Fn(&[f64]) -> Vec<f64>,
    b: &[f64],
    rel_tol: f64,
    (restart, max_iter): (usize, usize),
    stop: &dyn Fn() -> bool,
) -> (Vec<f64>, f64) {
    let n = b.len();
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let bn = norm(b);
    let mut x = vec![0.0; n];
    if bn == 0.0 {
        return (x, 0.0);
    }
    let mut iters = 0;
    let mut rel = 1.0;
    while iters < max_iter {
        let ax = op(&x);
        let r: Vec<f64> = b.iter().zip(&ax).map(|(b, a)| b - a).collect();
        let beta = norm(&r);
        rel = beta / bn;
        if rel <= rel_tol {
            break;
        }
        let mut v: Vec<Vec<f64>> = vec![r.iter().map(|x| x / beta).collect()];
        let mut z: Vec<Vec<f64>> = Vec::new();
        let mut h = vec![vec![0.0; restart + 1]; restart];
        let (mut cs, mut sn) = (vec![0.0; restart], vec![0.0; restart]);
        let mut gvec = vec![0.0; restart + 1];
        gvec[0] = beta;
        let mut k = 0;
        while k < restart && iters < max_iter {
            if stop() {
                return (x, f64::NAN);
            }
            let zk = pre(&v[k]);
            let mut w = op(&zk);
            z.push(zk);
            for (i, vi) in v.iter().enumerate() {
                let hik: f64 = w.iter().zip(vi).map(|(a, b)| a * b).sum();
                h[k][i] = hik;
                for (wj, vj) in w.iter_mut().zip(vi) {
                    *wj -= hik * vj;
                }
            }
            let wn = norm(&w);
            h[k][k + 1] = wn;
            for i in 0..k {
                let t = cs[i] * h[k][i] + sn[i] * h[k][i + 1];
                h[k][i + 1] = -sn[i] * h[k][i] + cs[i] * h[k][i + 1];
                h[k][i] = t;
            }
            let d = (h[k][k] * h[k][k] + h[k][k + 1] * h[k][k + 1]).sqrt();
            if d == 0.0 {
                break;
            }
            cs[k] = h[k][k] / d;
            sn[k] = h[k][k + 1] / d;
            h[k][k] = d;
            h[k][k + 1] = 0.0;
            gvec[k + 1] = -sn[k] * gvec[k];
            gvec[k] *= cs[k];
            iters += 1;
            k += 1;
            rel = gvec[k].abs() / bn;
            if rel <= rel_tol || wn == 0.0 {
                break;
            }
            v.push(w.iter().map(|x| x / wn).collect());
        }
        // Back substitution and update x += Z y.
        let mut y = vec![0.0; k];
        for i in (0..k).rev() {
            let mut s = gvec[i];
            for (j, yj) in y.iter().enumerate().skip(i + 1) {
                s -= h[j][i] * yj;
            }
            y[i] = s / h[i][i];
        }
        for (zi, yi) in z.iter().zip(&y) {
            for (xj, zj) in x.iter_mut().zip(zi) {
                *xj += yi * zj;
            }
        }
        if rel <= rel_tol {
            break;
        }
    }
    (x, rel)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state with varying coefficients on an even and an odd grid: the
    /// matrix-free operator against the dense one (columns), and GMRES
    /// with the Fourier preconditioner against dense LU.
    #[test]
    fn gmres_matches_dense() {
        for n in [8usize, 9] {
            let g = Grid::new(n, 2);
            let len = g.len;
            let wave = |i: usize, a: f64| (a * i as f64).sin();
            let e = Eval {
                r: (0..len).map(|i| wave(i, 0.7)).collect(),
                p: (0..len).map(|i| 0.3 + 0.1 * wave(i, 1.3)).collect(),
                c: (0..len).map(|i| 0.8 + 0.05 * wave(i, 0.4)).collect(),
                qmu: (0..len).map(|i| 1.1 + 0.05 * wave(i, 2.1)).collect(),
                muj: (0..len).map(|i| 1.0 + 0.1 * wave(i, 0.9)).collect(),
                min_j: 1.0,
            };
            let f: Vec<f64> = (0..len).map(|i| 0.01 * wave(i, 0.3)).collect();
            let (aw, kw) = (vec![1.0, 0.618], vec![0.0, 1.0]);
            let b = rhs(&g, &e, &f);
            let xd = dense(&g, &e, &aw, 1, &b).unwrap();
            // The dense solution satisfies the matrix-free operator.
            let ax = apply(&g, &e, &aw, &kw, &xd);
            for (u, v) in ax.iter().zip(&b) {
                assert!((u - v).abs() < 1e-10, "{u} vs {v}");
            }
            let pre = Precond::new(&g, &e, &aw, 1);
            let (xg, rel) = gmres(
                |v| apply(&g, &e, &aw, &kw, v),
                |v| pre.solve(v),
                &b,
                1e-13,
                (60, 500),
                &|| false,
            );
            assert!(rel < 1e-12);
            for (u, v) in xg.iter().zip(&xd) {
                assert!((u - v).abs() < 1e-9, "{u} vs {v}");
            }
        }
    }
}
