//! Piecewise Chebyshev interpolants on adaptively split panels: the cheap
//! callable form of `h`, its inverse and the shear (evaluation is a binary
//! search plus a Clenshaw recurrence of degree [`DEGREE`]).

use crate::FairError;

/// Polynomial degree per panel.
pub const DEGREE: usize = 24;
const MAX_PANELS: usize = 4096;

#[derive(Debug, Clone)]
struct Panel {
    a: f64,
    b: f64,
    c: Vec<f64>,
    dc: Vec<f64>,
}

/// A piecewise Chebyshev interpolant on `[lo, hi]`.
#[derive(Debug, Clone)]
pub struct ChebTable {
    panels: Vec<Panel>,
}

/// Chebyshev-Lobatto nodes of `[a, b]` in increasing order.
pub fn nodes(a: f64, b: f64) -> Vec<f64> {
    let n = DEGREE;
    (0..=n)
        .map(|j| {
            let t = -(std::f64::consts::PI * j as f64 / n as f64).cos();
            if j == 0 {
                a
            } else if j == n {
                b
            } else {
                0.5 * (a + b) + 0.5 * (b - a) * t
            }
        })
        .collect()
}

fn coefficients(f: &[f64]) -> Vec<f64> {
    // DCT-I on Lobatto values (nodes increasing: t_j = -cos(j pi / n), so
    // T_k(t_j) = (-1)^k cos(k j pi / n)).
    let n = DEGREE;
    (0..=n)
        .map(|k| {
            let mut s = 0.0;
            for (j, &fj) in f.iter().enumerate() {
                let w = if j == 0 || j == n { 0.5 } else { 1.0 };
                s += w * fj * (std::f64::consts::PI * (k * j) as f64 / n as f64).cos();
            }
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            let ck = 2.0 / n as f64 * s * sign;
            if k == 0 || k == n {
                0.5 * ck
            } else {
                ck
            }
        })
        .collect()
}

fn derivative(c: &[f64]) -> Vec<f64> {
    let n = c.len() - 1;
    let mut d = vec![0.0; n + 1];
    if n == 0 {
        return d;
    }
    d[n - 1] = 2.0 * n as f64 * c[n];
    for k in (1..n.saturating_sub(1) + 1).rev() {
        let next = if k < n { d[k + 1] } else { 0.0 };
        d[k - 1] = next + 2.0 * k as f64 * c[k];
    }
    d[0] *= 0.5;
    d
}

fn clenshaw(c: &[f64], t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = 2.0 * t * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    t * b1 - b2 + c[0]
}

/// The values of a function at the Lobatto nodes of a panel `[a, b]`.
type PanelValues<'a> = dyn FnMut(f64, f64, &[f64]) -> Result<Vec<f64>, FairError> + 'a;

impl ChebTable {
    /// Build on `[lo, hi]`: `values(a, b, nodes)` returns the function at
    /// the Lobatto nodes of the panel `[a, b]`; panels are visited left to
    /// right (so running sums can be carried) and split until the last two
    /// coefficients are below `tol * max(1, |f|)`.
    pub fn build<F>(lo: f64, hi: f64, tol: f64, mut values: F) -> Result<Self, FairError>
    where
        F: FnMut(f64, f64, &[f64]) -> Result<Vec<f64>, FairError>,
    {
        Self::build_dyn(lo, hi, tol, &mut values)
    }

    /// [`ChebTable::build`] with the values behind a pointer (compiled
    /// once, not once per closure).
    fn build_dyn(
        lo: f64,
        hi: f64,
        tol: f64,
        values: &mut PanelValues<'_>,
    ) -> Result<Self, FairError> {
        let mut panels = Vec::new();
        let mut stack = vec![(lo, hi)];
        while let Some((a, b)) = stack.pop() {
            let x = nodes(a, b);
            let f = values(a, b, &x)?;
            if f.iter().any(|v| !v.is_finite()) {
                return Err(FairError::Numerical(format!(
                    "non-finite value while tabulating on [{a}, {b}]"
                )));
            }
            let c = coefficients(&f);
            let scale = f.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            let tail = c[DEGREE].abs().max(c[DEGREE - 1].abs());
            if tail <= tol * scale || b - a < 1e-9 * (hi - lo) {
                let dc = derivative(&c);
                panels.push(Panel { a, b, c, dc });
                if panels.len() > MAX_PANELS {
                    return Err(FairError::Numerical(format!(
                        "tabulation needs more than {MAX_PANELS} panels"
                    )));
                }
            } else {
                let m = 0.5 * (a + b);
                stack.push((m, b));
                stack.push((a, m));
            }
        }
        Ok(ChebTable { panels })
    }

    fn panel(&self, x: f64) -> &Panel {
        let i = self
            .panels
            .partition_point(|p| p.b < x)
            .min(self.panels.len() - 1);
        &self.panels[i]
    }

    /// The interpolant at `x` (clamped to the table's interval).
    pub fn eval(&self, x: f64) -> f64 {
        let p = self.panel(x);
        let t = ((2.0 * x - p.a - p.b) / (p.b - p.a)).clamp(-1.0, 1.0);
        clenshaw(&p.c, t)
    }

    /// Derivative of the interpolant at `x`.
    pub fn deriv(&self, x: f64) -> f64 {
        let p = self.panel(x);
        let t = ((2.0 * x - p.a - p.b) / (p.b - p.a)).clamp(-1.0, 1.0);
        clenshaw(&p.dc, t) * 2.0 / (p.b - p.a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn interpolates_and_differentiates() {
        let t = ChebTable::build(0.0, 2.0, 1e-15, |_, _, x| {
            Ok(x.iter().map(|x| (3.0 * x).sin()).collect())
        })
        .unwrap();
        for i in 0..=200 {
            let x = i as f64 / 100.0;
            assert!((t.eval(x) - (3.0 * x).sin()).abs() < 1e-14);
            assert!((t.deriv(x) - 3.0 * (3.0 * x).cos()).abs() < 1e-11);
        }
    }
}
