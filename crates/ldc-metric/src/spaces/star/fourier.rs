//! Real trigonometric polynomials
//! `R(th) = a0 + sum_k (a_k cos k th + b_k sin k th)`: the radius functions
//! of the star-convex annulus (docs/MATH.md section 7.1).

use crate::embed::Real;
use crate::MetricError;
use std::f64::consts::{PI, TAU};

/// Highest frequency a radius function may have (`r1cK`, `r1sK`, ... in a
/// space specification, `K = 1..=MAX_HARMONIC`).
pub const MAX_HARMONIC: usize = 16;

/// A real trigonometric polynomial (a Fourier series with finitely many
/// terms). `a[k-1]`, `b[k-1]` are the coefficients of frequency `k`.
#[derive(Clone, Debug)]
pub struct Fourier {
    /// The mean `a0`.
    pub a0: f64,
    /// `a_1, a_2, ...` (cosine coefficients).
    pub a: Vec<f64>,
    /// `b_1, b_2, ...` (sine coefficients).
    pub b: Vec<f64>,
}

/// Equal as functions: trailing zero coefficients do not count.
impl PartialEq for Fourier {
    fn eq(&self, o: &Fourier) -> bool {
        self.a0 == o.a0 && (1..=self.degree().max(o.degree())).all(|k| self.ab(k) == o.ab(k))
    }
}

impl Fourier {
    /// The constant `a0`.
    pub fn constant(a0: f64) -> Self {
        Fourier {
            a0,
            a: Vec::new(),
            b: Vec::new(),
        }
    }

    /// From cosine and sine coefficients (`a[k-1]`, `b[k-1]` for frequency `k`).
    pub fn new(a0: f64, a: Vec<f64>, b: Vec<f64>) -> Self {
        Fourier { a0, a, b }
    }

    /// Highest frequency with a stored coefficient.
    pub fn degree(&self) -> usize {
        self.a.len().max(self.b.len())
    }

    /// Whether every harmonic coefficient is zero (the function is constant).
    pub fn is_constant(&self) -> bool {
        self.a.iter().chain(&self.b).all(|&c| c == 0.0)
    }

    /// `(a_k, b_k)` for `k >= 1` (zero beyond the stored ones).
    pub fn ab(&self, k: usize) -> (f64, f64) {
        (
            self.a.get(k - 1).copied().unwrap_or(0.0),
            self.b.get(k - 1).copied().unwrap_or(0.0),
        )
    }

    /// `R(th)`.
    pub fn eval(&self, th: f64) -> f64 {
        self.eval_generic(th)
    }

    /// `R(th)` over any [`Real`] scalar (for exact derivatives by automatic
    /// differentiation).
    pub fn eval_generic<T: Real>(&self, th: T) -> T {
        let mut r = T::from(self.a0);
        for k in 1..=self.degree() {
            let (a, b) = self.ab(k);
            let (s, c) = (th * k as f64).sin_cos();
            r += c * a + s * b;
        }
        r
    }

    /// `R'(th)`.
    pub fn deriv(&self, th: f64) -> f64 {
        let mut r = 0.0;
        for k in 1..=self.degree() {
            let (a, b) = self.ab(k);
            let (s, c) = (k as f64 * th).sin_cos();
            r += k as f64 * (b * c - a * s);
        }
        r
    }

    /// `int_0^th R`, in closed form.
    pub fn integral(&self, th: f64) -> f64 {
        let mut r = self.a0 * th;
        for k in 1..=self.degree() {
            let (a, b) = self.ab(k);
            let (s, c) = (k as f64 * th).sin_cos();
            r += (a * s + b * (1.0 - c)) / k as f64;
        }
        r
    }

    /// A bound on `|R'|`: `sum k (|a_k| + |b_k|)`.
    pub fn lipschitz(&self) -> f64 {
        (1..=self.degree())
            .map(|k| {
                let (a, b) = self.ab(k);
                k as f64 * (a.abs() + b.abs())
            })
            .sum()
    }

    /// `self - o`.
    pub fn sub(&self, o: &Fourier) -> Fourier {
        let n = self.degree().max(o.degree());
        let (a, b) = (1..=n)
            .map(|k| {
                let (p, q) = (self.ab(k), o.ab(k));
                (p.0 - q.0, p.1 - q.1)
            })
            .unzip();
        Fourier::new(self.a0 - o.a0, a, b)
    }

    /// `R^2`, exactly: the product of two trigonometric polynomials, by
    /// convolution of the complex coefficients `c_k = (a_k - i b_k)/2`.
    pub fn square(&self) -> Fourier {
        let n = self.degree();
        // c_k for k = -n..=n at index k + n
        let mut c = vec![(0.0f64, 0.0f64); 2 * n + 1];
        c[n] = (self.a0, 0.0);
        for k in 1..=n {
            let (a, b) = self.ab(k);
            c[n + k] = (0.5 * a, -0.5 * b);
            c[n - k] = (0.5 * a, 0.5 * b);
        }
        let m = 2 * n;
        let mut p = vec![(0.0f64, 0.0f64); 2 * m + 1];
        for (i, x) in c.iter().enumerate() {
            for (j, y) in c.iter().enumerate() {
                let e = &mut p[i + j];
                e.0 += x.0 * y.0 - x.1 * y.1;
                e.1 += x.0 * y.1 + x.1 * y.0;
            }
        }
        let a = (1..=m).map(|k| 2.0 * p[m + k].0).collect();
        let b = (1..=m).map(|k| -2.0 * p[m + k].1).collect();
        Fourier::new(p[m].0, a, b)
    }

    /// Every coefficient finite and the degree at most [`MAX_HARMONIC`]
    /// (`which` names the radius in the error).
    pub fn check(&self, which: &'static str) -> Result<(), MetricError> {
        if self.degree() > MAX_HARMONIC {
            return Err(MetricError::Radius {
                which,
                reason: format!(
                    "{} harmonics given; at most {MAX_HARMONIC} are supported",
                    self.degree()
                ),
            });
        }
        let all = std::iter::once(self.a0).chain((1..=self.degree()).flat_map(|k| {
            let (a, b) = self.ab(k);
            [a, b]
        }));
        for (index, value) in all.enumerate() {
            if !value.is_finite() {
                return Err(MetricError::Radius {
                    which,
                    reason: format!(
                        "coefficient {index} (order a0, a1, b1, a2, b2, ...) is {value}: coefficients must be finite"
                    ),
                });
            }
        }
        Ok(())
    }

    /// Certify `R(th) > 0` for every `th`: the values on a grid of `n`
    /// angles minus the largest variation between grid points
    /// (`lipschitz * pi / n`) must stay positive; `n` doubles up to `2^20`.
    /// `what` names the condition in the error.
    pub fn certify_positive(&self, what: &'static str) -> Result<(), MetricError> {
        let lip = self.lipschitz();
        let mut n = (16 * self.degree()).max(64);
        loop {
            let step = TAU / n as f64;
            let (min, at) = (0..n)
                .map(|i| (self.eval(i as f64 * step), i as f64 * step))
                .fold((f64::INFINITY, 0.0), |m, v| if v.0 < m.0 { v } else { m });
            if min <= 0.0 {
                return Err(MetricError::Radius {
                    which: what,
                    reason: format!(
                        "fails at th = {at:.6} (value {min:.3e}); the annulus needs 0 < R1(th) < R2(th) for every th"
                    ),
                });
            }
            let bound = lip * PI / n as f64;
            if min > bound {
                return Ok(());
            }
            if n >= 1 << 20 {
                return Err(MetricError::Radius {
                    which: what,
                    reason: format!(
                        "holds on a grid of {n} angles, but its smallest value {min:e} is below the bound {bound:e} of the variation between grid points, so it cannot be certified (the radii come too close to the limit)"
                    ),
                });
            }
            n *= 2;
        }
    }
}
