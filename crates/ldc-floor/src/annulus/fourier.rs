//! Real trigonometric polynomials `R(th) = a0 + sum_k (a_k cos k th + b_k sin k th)`.

use crate::error::AnnulusError;

/// A real trigonometric polynomial (a Fourier series with finitely many terms).
#[derive(Clone, Debug, PartialEq)]
pub struct Fourier {
    /// The mean `a0`.
    pub a0: f64,
    /// `a_1, a_2, ...` (cosine coefficients).
    pub a: Vec<f64>,
    /// `b_1, b_2, ...` (sine coefficients).
    pub b: Vec<f64>,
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

    /// Highest frequency.
    pub fn degree(&self) -> usize {
        self.a.len().max(self.b.len())
    }

    fn ab(&self, k: usize) -> (f64, f64) {
        (
            self.a.get(k - 1).copied().unwrap_or(0.0),
            self.b.get(k - 1).copied().unwrap_or(0.0),
        )
    }

    /// `R(th)`.
    pub fn eval(&self, th: f64) -> f64 {
        let mut r = self.a0;
        for k in 1..=self.degree() {
            let (a, b) = self.ab(k);
            let (s, c) = (k as f64 * th).sin_cos();
            r += a * c + b * s;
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

    /// `int_0^th R`.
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
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        for k in 1..=n {
            let (p, q) = (self.ab(k), o.ab(k));
            a[k - 1] = p.0 - q.0;
            b[k - 1] = p.1 - q.1;
        }
        Fourier::new(self.a0 - o.a0, a, b)
    }

    /// `R^2`, exactly (the product of two trigonometric polynomials, by
    /// convolution of the complex coefficients `c_k = (a_k - i b_k)/2`).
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

    /// Every coefficient finite (`which` names the series in the error).
    pub fn check(&self, which: &'static str) -> Result<(), AnnulusError> {
        let all = std::iter::once(self.a0).chain((1..=self.degree()).flat_map(|k| {
            let (a, b) = self.ab(k);
            [a, b]
        }));
        for (index, value) in all.enumerate() {
            if !value.is_finite() {
                return Err(AnnulusError::NotFinite {
                    which,
                    index,
                    value,
                });
            }
        }
        Ok(())
    }

    /// Certify `R(th) > 0` for every `th`: the values on a grid of `n`
    /// angles minus the largest variation between grid points
    /// (`lipschitz * pi / n`) must stay positive; `n` doubles up to `2^20`.
    pub fn certify_positive(&self, what: &'static str) -> Result<(), AnnulusError> {
        let lip = self.lipschitz();
        let mut n = (16 * self.degree()).max(64);
        loop {
            let step = std::f64::consts::TAU / n as f64;
            let (mut min, mut at) = (f64::INFINITY, 0.0);
            for i in 0..n {
                let th = i as f64 * step;
                let v = self.eval(th);
                if v < min {
                    (min, at) = (v, th);
                }
            }
            if min <= 0.0 {
                return Err(AnnulusError::Radii {
                    what,
                    theta: at,
                    value: min,
                });
            }
            let bound = lip * std::f64::consts::PI / n as f64;
            if min > bound {
                return Ok(());
            }
            if n >= 1 << 20 {
                return Err(AnnulusError::Uncertified {
                    what,
                    points: n,
                    margin: min,
                    bound,
                });
            }
            n *= 2;
        }
    }
}
