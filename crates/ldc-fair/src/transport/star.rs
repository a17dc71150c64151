//! The star-convex annulus and its time-fair map in closed form
//! (docs/MATH.md section 7.1; the paper's section 6 example).
//!
//! The region between two star-convex curves `r = R1(th) < R2(th)` around
//! the origin (`R1 >= 0`; `R1 = 0` is a star-shaped disc), in normalised
//! coordinates `p = (p1, p2)`: radius fraction `p1` (reflecting) and angle
//! `th = 2 pi p2` (wrapping), `x(p) = r (cos th, sin th)` with
//! `r = R1(th) + p1 (R2(th) - R1(th))`. Its volume density is
//! `mu(p) = 2 pi r (R2 - R1)`.
//!
//! With `A = (1/2) int_0^{2 pi} (R2^2 - R1^2) dth` (the area),
//! `Theta(v)` defined by `v = (1/(2A)) int_0^Theta (R2^2 - R1^2) dth` and
//! `rho^2 = R1(Theta)^2 + y1 (R2(Theta)^2 - R1(Theta)^2)`, the map
//! `y -> rho (cos Theta, sin Theta)` has Jacobian determinant exactly `A`
//! (polar area `rho drho dTheta = (dR^2 / 2) dy1 (2A / dR^2) dy2`). It is
//! triangular with the angle first, so it is the Knothe-Rosenblatt map of
//! `mu` in the order (angle, radius): [`StarAnnulus::fair_map`] gives it in
//! the normalised coordinates. `int_0^Theta R^2` is a trigonometric
//! polynomial in closed form; `Theta(v)` is its inverse by safeguarded
//! Newton.

use super::error::TransportError;
use crate::FairError;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// A real Fourier series `R(th) = c0 + sum_k (a_k cos k th + b_k sin k th)`,
/// `k = 1, 2, ..`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fourier {
    /// The mean `c0`.
    pub c0: f64,
    /// `a_1, a_2, ..` (cosine coefficients).
    pub cos: Vec<f64>,
    /// `b_1, b_2, ..` (sine coefficients).
    pub sin: Vec<f64>,
}

impl Fourier {
    /// The constant `c0`.
    pub fn constant(c0: f64) -> Self {
        Fourier {
            c0,
            cos: vec![],
            sin: vec![],
        }
    }

    /// `R(th)`.
    pub fn eval(&self, th: f64) -> f64 {
        let mut r = self.c0;
        for (k, (a, b)) in self.pairs().enumerate() {
            let (s, c) = ((k + 1) as f64 * th).sin_cos();
            r += a * c + b * s;
        }
        r
    }

    /// `R'(th)`.
    pub fn deriv(&self, th: f64) -> f64 {
        let mut r = 0.0;
        for (k, (a, b)) in self.pairs().enumerate() {
            let kk = (k + 1) as f64;
            let (s, c) = (kk * th).sin_cos();
            r += kk * (b * c - a * s);
        }
        r
    }

    fn degree(&self) -> usize {
        self.cos.len().max(self.sin.len())
    }

    fn pairs(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        (0..self.degree()).map(|k| {
            (
                self.cos.get(k).copied().unwrap_or(0.0),
                self.sin.get(k).copied().unwrap_or(0.0),
            )
        })
    }

    /// Complex coefficients `r_k`, `k = -K..=K` (index `k + K`).
    fn complex(&self) -> Vec<(f64, f64)> {
        let kk = self.degree();
        let mut out = vec![(0.0, 0.0); 2 * kk + 1];
        out[kk] = (self.c0, 0.0);
        for (k, (a, b)) in self.pairs().enumerate() {
            out[kk + k + 1] = (0.5 * a, -0.5 * b);
            out[kk - k - 1] = (0.5 * a, 0.5 * b);
        }
        out
    }

    /// A bound on `|R'|`: `sum k (|a_k| + |b_k|)`.
    fn lipschitz(&self) -> f64 {
        self.pairs()
            .enumerate()
            .map(|(k, (a, b))| (k + 1) as f64 * (a.abs() + b.abs()))
            .sum()
    }

    fn finite(&self) -> bool {
        self.c0.is_finite() && self.pairs().all(|(a, b)| a.is_finite() && b.is_finite())
    }
}

/// The star-convex annulus between `R1 < R2` (see the module docs).
#[derive(Debug, Clone)]
pub struct StarAnnulus {
    inner: Fourier,
    outer: Fourier,
    /// Non-negative-frequency coefficients `delta_j` of `R2^2 - R1^2`.
    delta: Vec<(f64, f64)>,
}

fn radii_error(what: String) -> FairError {
    TransportError::Option {
        what: "star annulus radii",
        value: what,
        valid: "finite Fourier coefficients with 0 <= R1(th) < R2(th) for every angle".into(),
    }
    .into()
}

/// Whether `f > 0` (`strict`) or `f >= 0` everywhere: the minimum on a grid
/// of spacing `h` less `h/2` times the Lipschitz bound of `f` proves it;
/// the grid is refined a few times when the margin is too thin. A
/// non-strict check that cannot be proved (a radius touching 0) is accepted
/// when the finest grid has no negative value.
fn positive(f: &Fourier, strict: bool) -> Result<(), String> {
    let lip = f.lipschitz();
    let mut m = 64 * (f.degree() + 1);
    for _ in 0..10 {
        let h = 2.0 * PI / m as f64;
        let (lowest, at) = (0..m)
            .map(|i| (f.eval(i as f64 * h), i as f64 * h))
            .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a });
        if lowest < 0.0 || (strict && lowest <= 0.0) {
            return Err(format!("value {lowest:e} at th = {at:.6}"));
        }
        let bound = lowest - 0.5 * h * lip;
        if bound > 0.0 || (!strict && bound >= 0.0) {
            return Ok(());
        }
        m *= 2;
    }
    if strict {
        Err("positivity could not be proved (values too close to 0)".into())
    } else {
        Ok(())
    }
}

impl StarAnnulus {
    /// The annulus between `inner` and `outer`; checked: finite
    /// coefficients, `R1 >= 0` and `R2 - R1 > 0` at every angle (proved on a
    /// grid with the Lipschitz bound of the series).
    pub fn new(inner: Fourier, outer: Fourier) -> Result<Self, FairError> {
        if !(inner.finite() && outer.finite()) {
            return Err(radii_error("a coefficient is not finite".into()));
        }
        positive(&inner, false).map_err(|e| radii_error(format!("R1: {e}")))?;
        let kk = inner.degree().max(outer.degree());
        let pad = |f: &Fourier| Fourier {
            c0: f.c0,
            cos: (0..kk)
                .map(|k| f.cos.get(k).copied().unwrap_or(0.0))
                .collect(),
            sin: (0..kk)
                .map(|k| f.sin.get(k).copied().unwrap_or(0.0))
                .collect(),
        };
        let (i2, o2) = (pad(&inner), pad(&outer));
        let gap = Fourier {
            c0: o2.c0 - i2.c0,
            cos: o2.cos.iter().zip(&i2.cos).map(|(a, b)| a - b).collect(),
            sin: o2.sin.iter().zip(&i2.sin).map(|(a, b)| a - b).collect(),
        };
        positive(&gap, true).map_err(|e| radii_error(format!("R2 - R1: {e}")))?;
        let sq = |f: &Fourier| {
            let r = f.complex();
            let kk = f.degree() as isize;
            let mut s = vec![(0.0, 0.0); (2 * kk + 1) as usize];
            // s_j = sum_k r_k r_{j-k}, j = 0..=2K.
            for (j, sj) in s.iter_mut().enumerate() {
                let j = j as isize;
                for k in -kk..=kk {
                    let l = j - k;
                    if l < -kk || l > kk {
                        continue;
                    }
                    let (a, b) = r[(k + kk) as usize];
                    let (c, d) = r[(l + kk) as usize];
                    sj.0 += a * c - b * d;
                    sj.1 += a * d + b * c;
                }
            }
            s
        };
        let (si, so) = (sq(&i2), sq(&o2));
        let delta = so
            .iter()
            .zip(&si)
            .map(|(a, b)| (a.0 - b.0, a.1 - b.1))
            .collect();
        Ok(StarAnnulus {
            inner,
            outer,
            delta,
        })
    }

    /// `R1`.
    pub fn inner(&self) -> &Fourier {
        &self.inner
    }

    /// `R2`.
    pub fn outer(&self) -> &Fourier {
        &self.outer
    }

    /// The area `A = (1/2) int (R2^2 - R1^2) dth`.
    pub fn area(&self) -> f64 {
        PI * self.delta[0].0
    }

    /// `int_0^th (R2^2 - R1^2)` in closed form.
    fn cumulative(&self, th: f64) -> f64 {
        let mut v = self.delta[0].0 * th;
        for (j, &(re, im)) in self.delta.iter().enumerate().skip(1) {
            // 2 Re[delta_j (e^{i j th} - 1) / (i j)].
            let jf = j as f64;
            let (s, c) = (jf * th).sin_cos();
            let (er, ei) = (c - 1.0, s);
            // (re + i im)(er + i ei) / (i j) = [(re er - im ei) + i (re ei + im er)] / (i j)
            v += 2.0 * (re * ei + im * er) / jf;
        }
        v
    }

    fn delta_at(&self, th: f64) -> f64 {
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        r2 * r2 - r1 * r1
    }

    /// `Theta(v)`: the angle below which a fraction `v` of the area lies.
    pub fn theta(&self, v: f64) -> f64 {
        let v = v.clamp(0.0, 1.0);
        let target = v * 2.0 * self.area();
        let (mut lo, mut hi) = (0.0, 2.0 * PI);
        let mut th = 2.0 * PI * v;
        for _ in 0..200 {
            let f = self.cumulative(th) - target;
            if f == 0.0 {
                break;
            }
            if f < 0.0 {
                lo = th;
            } else {
                hi = th;
            }
            let mut next = th - f / self.delta_at(th);
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            let step = (next - th).abs();
            th = next;
            if step < 1e-15 * (1.0 + th) || hi - lo < 1e-15 {
                break;
            }
        }
        th
    }

    /// The point `x(p) = r (cos th, sin th)`.
    pub fn point(&self, p: &SVector<f64, 2>) -> SVector<f64, 2> {
        let th = 2.0 * PI * p[1];
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let r = r1 + p[0] * (r2 - r1);
        SVector::from([r * th.cos(), r * th.sin()])
    }

    /// The volume density `mu(p) = 2 pi r (R2 - R1)` of the normalised
    /// coordinates.
    pub fn volume_density(&self, p: &SVector<f64, 2>) -> f64 {
        let th = 2.0 * PI * p[1];
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        2.0 * PI * (r1 + p[0] * (r2 - r1)) * (r2 - r1)
    }

    /// The induced metric `g = J^T J` of the normalised coordinates.
    pub fn tensor(&self, p: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let th = 2.0 * PI * p[1];
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let (d1, d2) = (self.inner.deriv(th), self.outer.deriv(th));
        let r = r1 + p[0] * (r2 - r1);
        let rth = d1 + p[0] * (d2 - d1);
        let (s, c) = th.sin_cos();
        // dx/dp1 = (R2 - R1) e_r, dx/dp2 = 2 pi (r_th e_r + r e_th).
        let j = SMatrix::<f64, 2, 2>::new(
            (r2 - r1) * c,
            2.0 * PI * (rth * c - r * s),
            (r2 - r1) * s,
            2.0 * PI * (rth * s + r * c),
        );
        j.transpose() * j
    }

    /// The closed-form time-fair map `p = T(y)` (angle first): `p2 =
    /// Theta(y2) / (2 pi)`, `p1 = (rho - R1) / (R2 - R1)` with
    /// `rho^2 = R1^2 + y1 (R2^2 - R1^2)` at `Theta(y2)`, computed without
    /// cancellation as `p1 = y1 (R1 + R2) / (rho + R1)`.
    pub fn fair_map(&self, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        let th = self.theta(y[1]);
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let y1 = y[0].clamp(0.0, 1.0);
        let rho = (r1 * r1 + y1 * (r2 * r2 - r1 * r1)).sqrt();
        let p1 = if rho + r1 > 0.0 {
            y1 * (r1 + r2) / (rho + r1)
        } else {
            0.0
        };
        SVector::from([p1.clamp(0.0, 1.0), (th / (2.0 * PI)).clamp(0.0, 1.0)])
    }
}
