//! The star-convex annulus and its time-fair curve (the paper's section 6;
//! docs/MATH.md section 7.1).
//!
//! The region between two star-convex curves around the origin,
//! `R1(th) < r < R2(th)`, with `R1`, `R2` trigonometric polynomials
//! ([`Fourier`]) and `0 < R1 < R2` everywhere (certified on construction).
//! Its area is `A = (1/2) int_0^{2 pi} (R2^2 - R1^2) dth = pi d0`, `d0` the
//! mean of `D = R2^2 - R1^2` (a trigonometric polynomial too, computed
//! exactly). The map of the unit square
//!
//! ```text
//! (u, v) -> rho (cos Theta, sin Theta),
//! v = (1/(2A)) int_0^Theta D,     rho^2 = R1(Theta)^2 + u D(Theta),
//! ```
//!
//! has Jacobian determinant `d rho/du * rho * dTheta/dv = (D/(2 rho)) rho
//! (2A/D) = A` everywhere: it sends uniform measure on the square to uniform
//! area on the annulus. `int_0^Theta D` is in closed form; `Theta(v)` is its
//! inverse by Newton's method safeguarded by bisection. A unit-square curve
//! `(u(t), v(t))` (u reflecting, v wrapping: the angle is periodic and the
//! radius is not) mapped by it is *time-fair*: the time it spends in a
//! region tends to the region's area share.

mod fourier;

pub use fourier::Fourier;

use crate::billiard::CurvePoint;
use crate::error::AnnulusError;
use ldc_cube::{Boundary, CubeCurve, Direction};
use nalgebra::{Matrix2, SVector};
use std::f64::consts::TAU;

/// The region `R1(th) < r < R2(th)` and its area-preserving map.
#[derive(Clone, Debug)]
pub struct StarAnnulus {
    inner: Fourier,
    outer: Fourier,
    /// `R2^2 - R1^2`.
    d: Fourier,
    area: f64,
}

impl StarAnnulus {
    /// Validate the radii: finite coefficients, `R1 > 0` and `R1 < R2` for
    /// every angle (certified by [`Fourier::certify_positive`]).
    ///
    /// ```
    /// use ldc_floor::{Fourier, StarAnnulus};
    /// // a circular annulus 1 < r < 2: area 3 pi
    /// let a = StarAnnulus::new(Fourier::constant(1.0), Fourier::constant(2.0)).unwrap();
    /// assert!((a.area() - 3.0 * std::f64::consts::PI).abs() < 1e-14);
    /// let x = a.map(0.0, 0.25).unwrap(); // the inner circle at 90 degrees
    /// assert!(x[0].abs() < 1e-15 && (x[1] - 1.0).abs() < 1e-15);
    /// // R1 must stay positive
    /// let bad = Fourier::new(0.5, vec![0.7], vec![]);
    /// assert!(StarAnnulus::new(bad, Fourier::constant(3.0)).is_err());
    /// ```
    pub fn new(inner: Fourier, outer: Fourier) -> Result<Self, AnnulusError> {
        inner.check("inner")?;
        outer.check("outer")?;
        inner.certify_positive("R1(th) > 0")?;
        outer.sub(&inner).certify_positive("R2(th) - R1(th) > 0")?;
        let d = outer.square().sub(&inner.square());
        let area = std::f64::consts::PI * d.a0;
        Ok(StarAnnulus {
            inner,
            outer,
            d,
            area,
        })
    }

    /// The inner radius function.
    pub fn inner(&self) -> &Fourier {
        &self.inner
    }

    /// The outer radius function.
    pub fn outer(&self) -> &Fourier {
        &self.outer
    }

    /// The area `A`.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// `v(Theta) = (1/(2A)) int_0^Theta (R2^2 - R1^2)`.
    pub fn v_of(&self, theta: f64) -> f64 {
        self.d.integral(theta) / (2.0 * self.area)
    }

    /// The angle `Theta(v)` for `v` in `[0, 1]`.
    pub fn theta(&self, v: f64) -> Result<f64, AnnulusError> {
        check_unit("v", v)?;
        let target = 2.0 * self.area * v;
        let (mut lo, mut hi) = (0.0, TAU);
        let mut th = TAU * v;
        for _ in 0..200 {
            let f = self.d.integral(th) - target;
            if f.abs() <= 4.0 * f64::EPSILON * target.abs().max(self.area) {
                break;
            }
            if f > 0.0 {
                hi = th;
            } else {
                lo = th;
            }
            let next = th - f / self.d.eval(th);
            th = if next > lo && next < hi {
                next
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= 4.0 * f64::EPSILON {
                break;
            }
        }
        Ok(th)
    }

    /// The map `(u, v) -> x` (module docs).
    pub fn map(&self, u: f64, v: f64) -> Result<[f64; 2], AnnulusError> {
        check_unit("u", u)?;
        let th = self.theta(v)?;
        let r1 = self.inner.eval(th);
        let rho = (r1 * r1 + u * self.d.eval(th)).sqrt();
        let (s, c) = th.sin_cos();
        Ok([rho * c, rho * s])
    }

    /// The analytic Jacobian `d x / d(u, v)`; its determinant is `A`.
    pub fn jacobian(&self, u: f64, v: f64) -> Result<Matrix2<f64>, AnnulusError> {
        check_unit("u", u)?;
        let th = self.theta(v)?;
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let (d1, d2) = (self.inner.deriv(th), self.outer.deriv(th));
        let dd = self.d.eval(th);
        let rho = (r1 * r1 + u * dd).sqrt();
        let dth_dv = 2.0 * self.area / dd;
        let drho_du = dd / (2.0 * rho);
        // d(rho^2)/dTheta = 2 (1 - u) R1 R1' + 2 u R2 R2'
        let drho_dv = ((1.0 - u) * r1 * d1 + u * r2 * d2) / rho * dth_dv;
        let (s, c) = th.sin_cos();
        Ok(Matrix2::new(
            drho_du * c,
            drho_dv * c - rho * s * dth_dv,
            drho_du * s,
            drho_dv * s + rho * c * dth_dv,
        ))
    }

    /// The inverse map: `(u, v)` of a point of the annulus, `None` outside.
    pub fn inverse(&self, x: [f64; 2]) -> Option<[f64; 2]> {
        let th = x[1].atan2(x[0]).rem_euclid(TAU);
        let r2 = x[0] * x[0] + x[1] * x[1];
        let r1 = self.inner.eval(th);
        let u = (r2 - r1 * r1) / self.d.eval(th);
        (0.0..=1.0)
            .contains(&u)
            .then(|| [u, self.v_of(th).clamp(0.0, 1.0)])
    }
}

fn check_unit(name: &'static str, value: f64) -> Result<(), AnnulusError> {
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(AnnulusError::Parameter {
            name,
            value,
            valid: "a number in [0, 1] is needed",
        })
    }
}

/// Options of an [`AnnulusCurve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnnulusCurveOptions {
    /// Direction `(a_u, a_v)` of the unit-square curve (default the golden
    /// direction `(1, (sqrt5 - 1)/2)`: `a_u / 2` and `a_v` are rationally
    /// independent, so the folded flow is uniquely ergodic).
    pub direction: [f64; 2],
    /// Start `(u, v)` in the unit square (default `(0, 0)`).
    pub start: [f64; 2],
}

impl Default for AnnulusCurveOptions {
    fn default() -> Self {
        AnnulusCurveOptions {
            direction: [1.0, crate::billiard::GOLDEN_SLOPE],
            start: [0.0, 0.0],
        }
    }
}

/// The time-fair curve on a star-convex annulus: a unit-square curve with
/// `u` reflecting and `v` wrapping, mapped by [`StarAnnulus::map`].
#[derive(Clone, Debug)]
pub struct AnnulusCurve<'a> {
    annulus: &'a StarAnnulus,
    square: CubeCurve<2>,
}

impl<'a> AnnulusCurve<'a> {
    /// Build the curve.
    pub fn new(
        annulus: &'a StarAnnulus,
        options: &AnnulusCurveOptions,
    ) -> Result<Self, AnnulusError> {
        let dir = Direction::new(SVector::from(options.direction))?;
        let square = CubeCurve::new(dir, [Boundary::Reflect, Boundary::Wrap])?
            .with_start(SVector::from(options.start))?;
        Ok(AnnulusCurve { annulus, square })
    }

    /// The point at time `t`: `s` is the time, `p = (u, v)`, `x` the point of
    /// the annulus.
    pub fn at(&self, t: f64) -> Result<CurvePoint, AnnulusError> {
        let q = self.square.position(t);
        let (u, v) = (q[0].clamp(0.0, 1.0), q[1].clamp(0.0, 1.0));
        Ok(CurvePoint {
            s: t,
            p: [u, v],
            x: self.annulus.map(u, v)?,
        })
    }

    /// Points at times `0, dt, 2 dt, ... <= t_end`.
    pub fn samples(
        &self,
        dt: f64,
        t_end: f64,
    ) -> Result<impl Iterator<Item = Result<CurvePoint, AnnulusError>> + '_, AnnulusError> {
        for (name, v) in [("time step", dt), ("time", t_end)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(AnnulusError::Parameter {
                    name,
                    value: v,
                    valid: "a finite number >= 0 is needed",
                });
            }
        }
        if dt <= 0.0 {
            return Err(AnnulusError::Parameter {
                name: "time step",
                value: dt,
                valid: "a step > 0 is needed",
            });
        }
        let n = (t_end / dt).floor() as u64;
        Ok((0..=n).map(move |k| self.at(k as f64 * dt)))
    }
}

#[cfg(test)]
mod tests;
