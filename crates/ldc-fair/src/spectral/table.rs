//! A table of the accepted deformation `f` and its gradient on a fine
//! periodic grid, read between the nodes by local Lagrange interpolation
//! (docs/MATH.md section 7.2, "Evaluation").
//!
//! The trigonometric interpolant costs one complex term per Fourier mode
//! (`(2N)^m` of them: 4096 for `N = 32`, `m = 2`) at every evaluation, and a
//! sampled curve evaluates `f` and `grad f` dozens of times per sample
//! (the odometer's Gauss nodes). The table holds `f` and `grad f` at the
//! nodes of an `M^m` grid (`M` = 4, 8 or 16 times the solution's grid, by
//! zero-padded FFTs: the interpolant's exact values there), and reads them
//! by tensor Lagrange interpolation through `P = 6` nodes per axis, whose
//! error is `O(M^-6)` times the sixth derivative. A table is kept only if
//! it agrees with the exact interpolant within [`TABLE_TOL`] at check
//! points between the nodes (otherwise the next finer one is tried, and
//! with none left the exact interpolant is used).

use super::grid::Grid;
use ldc_fft::Complex64;

/// Largest deviation of the table from the exact interpolant accepted, in
/// `f` and in every gradient component. The solution itself is accepted at
/// a residual of `1e-9 |a|_g` (`SpectralOptions::accept_residual`), so the
/// table adds at most a hundredth of that.
pub const TABLE_TOL: f64 = 1e-11;

/// Nodes per axis of the interpolation stencil (offsets `-2 ..= 3`).
const P: usize = 6;

/// Largest table, in nodes.
const MAX_NODES: usize = 1 << 20;

/// Most grid axes a table serves (the stencil arrays' size).
const MAX_AXES: usize = 8;

/// Check points per table (a Kronecker sequence, between the nodes).
const CHECKS: usize = 64;

/// The exact interpolant: `f` and its gradient over the grid axes at a
/// point of `[0,1)^m`.
pub(crate) type Exact<'a> = &'a dyn Fn(&[f64]) -> (f64, Vec<f64>);

/// `f` and `grad f` on the `M^m` grid, interleaved per node.
#[derive(Debug, Clone)]
pub(crate) struct Table {
    m: usize,
    n: usize,
    /// `[f, d_0 f, ..., d_{m-1} f]` per node (row-major, last axis fastest).
    data: Vec<f64>,
}

impl Table {
    /// The table of the interpolant with coefficients `coef` on `grid`, or
    /// `None` if no table within the size limit meets [`TABLE_TOL`] against
    /// `exact` (`f` and the gradient over the grid axes at a point of
    /// `[0,1)^m`).
    pub fn build(grid: &Grid, coef: &[Complex64], exact: Exact<'_>) -> Option<Table> {
        let m = grid.m;
        if m > MAX_AXES {
            return None;
        }
        for factor in [4, 8, 16] {
            let n = factor * grid.n;
            if n.checked_pow(m as u32).is_none_or(|len| len > MAX_NODES) {
                break;
            }
            let t = Table::sample(grid, coef, n);
            if t.deviation(exact) <= TABLE_TOL {
                return Some(t);
            }
        }
        None
    }

    /// Values and derivatives at the nodes of the `n^m` grid.
    fn sample(grid: &Grid, coef: &[Complex64], n: usize) -> Table {
        let m = grid.m;
        let fine = Grid::new(n, m);
        let c = grid.resample(coef, n);
        let mut fields = vec![fine.inverse(&c)];
        for j in 0..m {
            let mut w = vec![0.0; m];
            w[j] = 1.0;
            fields.push(fine.derivative(&c, &w));
        }
        let mut data = vec![0.0; fine.len * (m + 1)];
        for (k, field) in fields.iter().enumerate() {
            for (i, v) in field.iter().enumerate() {
                data[i * (m + 1) + k] = *v;
            }
        }
        Table { m, n, data }
    }

    /// Largest deviation from `exact` at the check points.
    fn deviation(&self, exact: Exact<'_>) -> f64 {
        let mut worst = 0.0_f64;
        let mut y = vec![0.0; self.m];
        let mut out = vec![0.0; self.m + 1];
        for i in 0..CHECKS {
            for (j, v) in y.iter_mut().enumerate() {
                // additive recurrence with the square roots of primes
                let alpha = [2f64, 3.0, 5.0, 7.0, 11.0, 13.0][j % 6].sqrt();
                *v = ((i as f64 + 0.5) * alpha).fract();
            }
            self.eval(&y, &mut out);
            let (f, g) = exact(&y);
            worst = worst.max((out[0] - f).abs());
            for (a, b) in out[1..].iter().zip(&g) {
                worst = worst.max((a - b).abs());
            }
        }
        worst
    }

    /// `[f, d_0 f, ..., d_{m-1} f]` at `y` (grid-axis coordinates; any real
    /// numbers, read periodically) into `out` (length `m + 1`).
    pub fn eval(&self, y: &[f64], out: &mut [f64]) {
        let (m, n) = (self.m, self.n);
        // per axis: the first stencil node and the Lagrange weights
        let mut base = [0usize; MAX_AXES];
        let mut w = [[0.0; P]; MAX_AXES];
        for j in 0..m {
            let x = y[j].rem_euclid(1.0) * n as f64;
            let i0 = x.floor();
            let t = x - i0;
            base[j] = (i0 as usize + n - 2) % n;
            for (k, wk) in w[j].iter_mut().enumerate() {
                let xk = k as f64 - 2.0;
                let mut num = 1.0;
                let mut den = 1.0;
                for l in 0..P {
                    if l != k {
                        let xl = l as f64 - 2.0;
                        num *= t - xl;
                        den *= xk - xl;
                    }
                }
                *wk = num / den;
            }
        }
        out.iter_mut().for_each(|v| *v = 0.0);
        let stride = m + 1;
        let combos = P.pow(m as u32);
        for c in 0..combos {
            let (mut rest, mut flat, mut weight) = (c, 0usize, 1.0);
            for j in 0..m {
                let k = rest % P;
                rest /= P;
                flat = flat * n + (base[j] + k) % n;
                weight *= w[j][k];
            }
            let node = &self.data[flat * stride..flat * stride + stride];
            for (o, v) in out.iter_mut().zip(node) {
                *o += weight * v;
            }
        }
    }

    /// Nodes per axis.
    pub fn nodes(&self) -> usize {
        self.n
    }
}
