//! The periodic collocation grid `N^m` on `[0,1)^m` and its Fourier tools
//! (docs/MATH.md section 7.2): FFTs (rustfft, planned by ldc-fft), spectral derivatives,
//! interpolation to finer grids by zero padding, and the projection that
//! removes the Nyquist modes of an even grid.
//!
//! On an even grid the first-derivative collocation operator annihilates
//! the Nyquist mode `cos(pi N y)`, so the linearisation of a first-order
//! equation is singular on it; the solver therefore solves for the
//! non-Nyquist part of the residual and sets the Nyquist part of `f` to 0.

use ldc_fft::{Complex64, Fft};
use std::f64::consts::PI;
use std::sync::Arc;

/// A tensor grid of `n` points per axis on `m` axes (last axis fastest).
#[derive(Clone)]
pub(crate) struct Grid {
    pub n: usize,
    pub m: usize,
    pub len: usize,
    fwd: Arc<dyn Fft<f64>>,
    inv: Arc<dyn Fft<f64>>,
}

impl std::fmt::Debug for Grid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Grid({}^{})", self.n, self.m)
    }
}

impl Grid {
    pub fn new(n: usize, m: usize) -> Self {
        let (fwd, inv) = ldc_fft::plans(n);
        Grid {
            n,
            m,
            len: n.pow(m as u32),
            fwd,
            inv,
        }
    }

    /// Digit `j` (axis `j`) of the flat index `i`.
    #[inline]
    pub fn digit(&self, i: usize, j: usize) -> usize {
        (i / self.stride(j)) % self.n
    }

    #[inline]
    pub fn stride(&self, j: usize) -> usize {
        self.n.pow((self.m - 1 - j) as u32)
    }

    /// The grid point `y` of flat index `i` (axis `j` coordinate `digit / n`).
    #[cfg(test)]
    pub fn point(&self, i: usize, out: &mut [f64]) {
        for (j, o) in out.iter_mut().enumerate().take(self.m) {
            *o = self.digit(i, j) as f64 / self.n as f64;
        }
    }

    /// Signed frequency of FFT index `t` and whether it is the Nyquist mode.
    #[inline]
    pub fn freq(&self, t: usize) -> (f64, bool) {
        let n = self.n;
        if 2 * t == n {
            (0.0, true)
        } else if 2 * t < n {
            (t as f64, false)
        } else {
            (t as f64 - n as f64, false)
        }
    }

    fn transform(&self, data: &mut [Complex64], plan: &Arc<dyn Fft<f64>>) {
        let n = self.n;
        let mut line = vec![Complex64::new(0.0, 0.0); n];
        for j in 0..self.m {
            let st = self.stride(j);
            for base in 0..self.len {
                if !(base / st).is_multiple_of(n) {
                    continue;
                }
                for (t, v) in line.iter_mut().enumerate() {
                    *v = data[base + t * st];
                }
                plan.process(&mut line);
                for (t, v) in line.iter().enumerate() {
                    data[base + t * st] = *v;
                }
            }
        }
    }

    /// Fourier coefficients `f^(xi)` (normalised: `f = sum f^ e^{2 pi i xi y}`).
    pub fn forward(&self, f: &[f64]) -> Vec<Complex64> {
        let mut c: Vec<Complex64> = f.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        self.transform(&mut c, &self.fwd);
        let s = 1.0 / self.len as f64;
        for v in &mut c {
            *v *= s;
        }
        c
    }

    /// Values from normalised Fourier coefficients (real part).
    pub fn inverse(&self, c: &[Complex64]) -> Vec<f64> {
        let mut d = c.to_vec();
        self.transform(&mut d, &self.inv);
        d.iter().map(|v| v.re).collect()
    }

    /// `sum_j w_j d f / d y_j` from the coefficients. A Nyquist frequency
    /// along axis `j` contributes 0 to `d/dy_j` (the Kronecker product of
    /// the 1D collocation derivatives, [`Grid::diff_matrix`]).
    pub fn derivative(&self, c: &[Complex64], w: &[f64]) -> Vec<f64> {
        let mut d = vec![Complex64::new(0.0, 0.0); self.len];
        for (i, (di, ci)) in d.iter_mut().zip(c).enumerate() {
            let mut s = 0.0;
            for (j, &wj) in w.iter().enumerate() {
                s += wj * self.freq(self.digit(i, j)).0;
            }
            *di = ci * Complex64::new(0.0, 2.0 * PI * s);
        }
        self.inverse(&d)
    }

    /// Whether flat Fourier index `i` has a Nyquist component.
    pub fn is_nyquist(&self, i: usize) -> bool {
        self.n.is_multiple_of(2) && (0..self.m).any(|j| 2 * self.digit(i, j) == self.n)
    }

    /// `x <- x - (Nyquist part of x)`, in place (identity on odd grids):
    /// along every axis `x <- x - w (w . x)`, `w_t = (-1)^t / sqrt(n)`.
    pub fn remove_nyquist(&self, x: &mut [f64]) {
        let n = self.n;
        if n % 2 == 1 {
            return;
        }
        for j in 0..self.m {
            let st = self.stride(j);
            for base in 0..self.len {
                if !(base / st).is_multiple_of(n) {
                    continue;
                }
                let mut dot = 0.0;
                for t in 0..n {
                    let v = x[base + t * st];
                    dot += if t % 2 == 0 { v } else { -v };
                }
                let c = dot / n as f64;
                for t in 0..n {
                    x[base + t * st] -= if t % 2 == 0 { c } else { -c };
                }
            }
        }
    }

    /// Coefficients of this grid zero-padded (or truncated) to a grid of `n2`
    /// points per axis; Nyquist modes are dropped.
    pub fn resample(&self, c: &[Complex64], n2: usize) -> Vec<Complex64> {
        let g2 = Grid::new(n2, self.m);
        let mut out = vec![Complex64::new(0.0, 0.0); g2.len];
        'modes: for (i, &ci) in c.iter().enumerate() {
            let mut flat = 0;
            for j in 0..self.m {
                let (xi, ny) = self.freq(self.digit(i, j));
                if ny {
                    continue 'modes;
                }
                let xi = xi as i64;
                if 2 * xi.unsigned_abs() as usize >= n2 {
                    continue 'modes;
                }
                let t = if xi >= 0 {
                    xi as usize
                } else {
                    (n2 as i64 + xi) as usize
                };
                flat = flat * n2 + t;
            }
            out[flat] = ci;
        }
        out
    }

    /// The dense `n x n` periodic differentiation matrix on `[0, 1)`:
    /// `D_il = pi (-1)^(i-l) cot(pi (i-l)/n)` (even `n`) or
    /// `pi (-1)^(i-l) / sin(pi (i-l)/n)` (odd `n`), 0 on the diagonal
    /// (Trefethen's `S_N'` scaled by `2 pi`).
    pub fn diff_matrix(&self) -> Vec<f64> {
        let n = self.n;
        let mut d = vec![0.0; n * n];
        for i in 0..n {
            for l in 0..n {
                if i == l {
                    continue;
                }
                let k = i as i64 - l as i64;
                let sign = if k.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
                let x = PI * k as f64 / n as f64;
                d[i * n + l] = if n.is_multiple_of(2) {
                    PI * sign / x.tan()
                } else {
                    PI * sign / x.sin()
                };
            }
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::needless_range_loop)] // grid index drives point, value and derivative
    fn derivatives_interpolation_nyquist() {
        for n in [12, 13] {
            let g = Grid::new(n, 2);
            let f = |y: &[f64]| {
                (2.0 * PI * y[0]).sin() * (4.0 * PI * y[1]).cos() + (2.0 * PI * (y[0] + y[1])).cos()
            };
            let df0 = |y: &[f64]| {
                2.0 * PI * (2.0 * PI * y[0]).cos() * (4.0 * PI * y[1]).cos()
                    - 2.0 * PI * (2.0 * PI * (y[0] + y[1])).sin()
            };
            let mut y = [0.0; 2];
            let vals: Vec<f64> = (0..g.len)
                .map(|i| {
                    g.point(i, &mut y);
                    f(&y)
                })
                .collect();
            let c = g.forward(&vals);
            let d = g.derivative(&c, &[1.0, 0.0]);
            let dm = g.diff_matrix();
            for i in 0..g.len {
                g.point(i, &mut y);
                assert!((d[i] - df0(&y)).abs() < 1e-11);
                // The matrix along axis 0 agrees.
                let (r, col) = (g.digit(i, 0), g.digit(i, 1));
                let v: f64 = (0..n).map(|t| dm[r * n + t] * vals[t * n + col]).sum();
                assert!((v - d[i]).abs() < 1e-10);
            }
            // Interpolation to a finer grid reproduces the function.
            let g2 = Grid::new(2 * n, 2);
            let v2 = g2.inverse(&g.resample(&c, 2 * n));
            for i in 0..g2.len {
                g2.point(i, &mut y);
                assert!((v2[i] - f(&y)).abs() < 1e-12);
            }
            // The Nyquist projection removes (-1)^(i+j) and keeps smooth data.
            let mut x: Vec<f64> = (0..g.len)
                .map(|i| {
                    vals[i]
                        + if (g.digit(i, 0) + g.digit(i, 1)).is_multiple_of(2) {
                            1.0
                        } else {
                            -1.0
                        }
                })
                .collect();
            g.remove_nyquist(&mut x);
            let expect_removed = n % 2 == 0;
            for i in 0..g.len {
                let dev = (x[i] - vals[i]).abs();
                assert!(if expect_removed {
                    dev < 1e-12
                } else {
                    dev > 0.5
                });
            }
        }
    }
}
