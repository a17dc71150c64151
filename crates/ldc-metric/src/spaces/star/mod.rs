//! The star-convex annulus of the paper's section 6 and its closed-form
//! time-fair map (docs/MATH.md section 7.1).
//!
//! The region between two star-convex curves around the origin,
//! `R1(th) < r < R2(th)`, with `R1`, `R2` trigonometric polynomials
//! ([`Fourier`]) and `0 < R1 < R2` at every angle (certified on
//! construction). Normalised coordinates `p = (p1, p2)`: radius fraction
//! `p1` (reflects) and angle `th = 2 pi p2` (wraps), the point
//! `x(p) = r (cos th, sin th)` with `r = R1(th) + p1 (R2(th) - R1(th))`, the
//! volume density `mu(p) = 2 pi r (R2 - R1)`.
//!
//! With `D = R2^2 - R1^2` (itself a trigonometric polynomial, computed
//! exactly), the area `A = (1/2) int_0^{2 pi} D = pi d0`, `Theta(v)`
//! defined by `v = (1/(2A)) int_0^Theta D` and
//! `rho^2 = R1(Theta)^2 + y1 D(Theta)`, the map
//! `y -> rho (cos Theta, sin Theta)` has Jacobian determinant exactly `A`
//! (polar area `rho drho dTheta = (D / 2) dy1 (2A / D) dy2`): it sends the
//! uniform measure of the unit square to the uniform area measure of the
//! region. It is triangular with the angle first, so it is the
//! Knothe-Rosenblatt map of `mu` in the order (angle, radius); in the
//! normalised coordinates it is [`StarAnnulus::fair_map`], and the
//! [`ClosedTransport`] a time-fair curve uses instead of tabulating the
//! transport. `int_0^Theta D` is in closed form; `Theta(v)` is its inverse
//! by Newton's method safeguarded by bisection.

mod fourier;
mod spec;

pub use fourier::{Fourier, MAX_HARMONIC};

use super::{golden2, TAU};
use crate::embed::{Embedding, Real};
use crate::metric::{ClosedTransport, Dependence, Metric};
use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;
use std::sync::Arc;

/// The region `R1(th) < r < R2(th)` (see the module docs).
///
/// ```
/// use ldc_metric::{Fourier, Metric, StarAnnulus};
/// use nalgebra::SVector;
/// // R1 = 1 + 0.2 cos 3th, R2 = 2 + 0.3 sin 2th
/// let a = StarAnnulus::new(
///     Fourier::new(1.0, vec![0.0, 0.0, 0.2], vec![]),
///     Fourier::new(2.0, vec![], vec![0.0, 0.3]),
/// )
/// .unwrap();
/// // area pi (d0) with d0 = 4 + 0.3^2/2 - 1 - 0.2^2/2
/// assert!((a.area() - std::f64::consts::PI * (3.0 + 0.045 - 0.02)).abs() < 1e-13);
/// // the time-fair map pushes the unit square's measure to mu / A
/// let y = SVector::from([0.3, 0.7]);
/// let u = a.fair_map(&y);
/// let det = a.fair_jacobian(&y).determinant();
/// assert!((a.volume_density(&u) / a.area() * det - 1.0).abs() < 1e-12);
/// assert!((a.fair_inverse(&u) - y).norm() < 1e-12);
/// // R1 must stay below R2
/// assert!(StarAnnulus::new(Fourier::constant(2.0), Fourier::constant(1.0)).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct StarAnnulus {
    inner: Fourier,
    outer: Fourier,
    /// `R2^2 - R1^2`.
    d: Fourier,
    area: f64,
}

impl StarAnnulus {
    /// Validate the radii: finite coefficients, at most [`MAX_HARMONIC`]
    /// harmonics, `R1 > 0` and `R2 - R1 > 0` for every angle (certified by
    /// [`Fourier::certify_positive`]).
    pub fn new(inner: Fourier, outer: Fourier) -> Result<Self, MetricError> {
        inner.check("inner radius R1")?;
        outer.check("outer radius R2")?;
        inner.certify_positive("R1(th) > 0")?;
        outer.sub(&inner).certify_positive("R2(th) - R1(th) > 0")?;
        let d = outer.square().sub(&inner.square());
        let area = PI * d.a0;
        Ok(StarAnnulus {
            inner,
            outer,
            d,
            area,
        })
    }

    /// The inner radius function `R1`.
    pub fn inner(&self) -> &Fourier {
        &self.inner
    }

    /// The outer radius function `R2`.
    pub fn outer(&self) -> &Fourier {
        &self.outer
    }

    /// The area `A`.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// `v(Theta) = (1/(2A)) int_0^Theta (R2^2 - R1^2)`: the area share of the
    /// angles below `Theta`.
    pub fn v_of(&self, theta: f64) -> f64 {
        self.d.integral(theta) / (2.0 * self.area)
    }

    /// The angle `Theta(v)` below which a share `v` of the area lies (`v`
    /// clamped to `[0, 1]`).
    pub fn theta(&self, v: f64) -> f64 {
        let v = v.clamp(0.0, 1.0);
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
        th
    }

    /// The point `x(p) = r (cos th, sin th)` of normalised coordinates.
    pub fn point(&self, p: &SVector<f64, 2>) -> [f64; 2] {
        let x = self.embed(p);
        [x[0], x[1]]
    }

    /// The normalised coordinates of a point of the region, `None` outside
    /// (a radius fraction within `1e-12` of `[0, 1]` counts as on the
    /// boundary: rounding of [`StarAnnulus::point`]).
    pub fn params(&self, x: [f64; 2]) -> Option<SVector<f64, 2>> {
        let th = x[1].atan2(x[0]).rem_euclid(TAU);
        let r = x[0].hypot(x[1]);
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let p1 = (r - r1) / (r2 - r1);
        (-1e-12..=1.0 + 1e-12)
            .contains(&p1)
            .then(|| SVector::from([p1.clamp(0.0, 1.0), (th / TAU).min(1.0)]))
    }

    /// The closed-form time-fair map `p = T(y)` (module docs), `y` clamped
    /// to the unit square: `p2 = Theta(y2) / (2 pi)`,
    /// `p1 = (rho - R1) / (R2 - R1)` at `Theta(y2)`, computed without
    /// cancellation as `p1 = y1 (R1 + R2) / (rho + R1)`.
    pub fn fair_map(&self, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        self.fair_map_at(y, self.theta(y[1]))
    }

    /// [`StarAnnulus::fair_map`] with `Theta(y2)` given.
    fn fair_map_at(&self, y: &SVector<f64, 2>, th: f64) -> SVector<f64, 2> {
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let y1 = y[0].clamp(0.0, 1.0);
        let rho = (r1 * r1 + y1 * self.d.eval(th)).sqrt();
        let p1 = y1 * (r1 + r2) / (rho + r1);
        SVector::from([p1.clamp(0.0, 1.0), (th / TAU).clamp(0.0, 1.0)])
    }

    /// The inverse `y = T^-1(p)` (`p` clamped to the unit square):
    /// `y1 = (r^2 - R1^2) / (R2^2 - R1^2)`, `y2 = v(2 pi p2)`.
    pub fn fair_inverse(&self, p: &SVector<f64, 2>) -> SVector<f64, 2> {
        let th = TAU * p[1].clamp(0.0, 1.0);
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let p1 = p[0].clamp(0.0, 1.0);
        // r^2 - R1^2 = p1 (R2 - R1) (2 R1 + p1 (R2 - R1)), without cancellation
        let w = r2 - r1;
        let y1 = p1 * w * (2.0 * r1 + p1 * w) / self.d.eval(th);
        SVector::from([y1.clamp(0.0, 1.0), self.v_of(th).clamp(0.0, 1.0)])
    }

    /// `dp/dy` of [`StarAnnulus::fair_map`]; its determinant is
    /// `A / (2 pi rho (R2 - R1)) = A / mu(T(y))`.
    pub fn fair_jacobian(&self, y: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        self.fair_jacobian_at(y, self.theta(y[1]))
    }

    /// [`StarAnnulus::fair_jacobian`] with `Theta(y2)` given.
    fn fair_jacobian_at(&self, y: &SVector<f64, 2>, th: f64) -> SMatrix<f64, 2, 2> {
        let y1 = y[0].clamp(0.0, 1.0);
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let (d1, d2) = (self.inner.deriv(th), self.outer.deriv(th));
        let dd = self.d.eval(th);
        let rho = (r1 * r1 + y1 * dd).sqrt();
        let (w, dw) = (r2 - r1, d2 - d1);
        let dth_dy2 = 2.0 * self.area / dd;
        // d rho / d Theta with y1 fixed: (2 R1 R1' + y1 D') / (2 rho)
        let drho = ((1.0 - y1) * r1 * d1 + y1 * r2 * d2) / rho;
        let dp1_dth = ((drho - d1) * w - (rho - r1) * dw) / (w * w);
        SMatrix::<f64, 2, 2>::new(dd / (2.0 * rho * w), dp1_dth * dth_dy2, 0.0, dth_dy2 / TAU)
    }

    /// The specification `star-annulus:r1=..,r2=..,r1c3=..,r2s2=..,...`:
    /// the catalogue's four keys always (their defaults are not zero),
    /// then the other harmonics that are not zero.
    pub fn spec(&self) -> String {
        let (i, o) = (&self.inner, &self.outer);
        let mut s = format!(
            "star-annulus:r1={},r2={},r1c3={},r2s2={}",
            i.a0,
            o.a0,
            i.ab(3).0,
            o.ab(2).1
        );
        for (name, f) in [("r1", i), ("r2", o)] {
            for k in 1..=f.degree() {
                let (a, b) = f.ab(k);
                let listed = (name, k) == ("r1", 3);
                if a != 0.0 && !listed {
                    s += &format!(",{name}c{k}={a}");
                }
                let listed = (name, k) == ("r2", 2);
                if b != 0.0 && !listed {
                    s += &format!(",{name}s{k}={b}");
                }
            }
        }
        s
    }
}

impl Default for StarAnnulus {
    /// `R1 = 1 + 0.2 cos 3th`, `R2 = 2 + 0.3 sin 2th` (the catalogue's
    /// defaults).
    fn default() -> Self {
        StarAnnulus::new(
            Fourier::new(1.0, vec![0.0, 0.0, 0.2], vec![]),
            Fourier::new(2.0, vec![], vec![0.0, 0.3]),
        )
        .unwrap_or_else(|_| unreachable!("the default radii are certified"))
    }
}

impl Metric<2> for StarAnnulus {
    /// `g = J^T J` of `x(p)`: `dx/dp1 = (R2 - R1) e_r`,
    /// `dx/dp2 = 2 pi (r_th e_r + r e_th)` with `r_th = R1' + p1 (R2' - R1')`.
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let th = TAU * u[1];
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        let (d1, d2) = (self.inner.deriv(th), self.outer.deriv(th));
        let w = r2 - r1;
        let r = r1 + u[0] * w;
        let rth = d1 + u[0] * (d2 - d1);
        let g11 = w * w;
        let g12 = TAU * w * rth;
        let g22 = TAU * TAU * (rth * rth + r * r);
        SMatrix::<f64, 2, 2>::new(g11, g12, g12, g22)
    }

    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Reflect, Boundary::Wrap]
    }

    fn dependence(&self) -> Dependence {
        if self.inner.is_constant() && self.outer.is_constant() {
            Dependence::One(0)
        } else {
            Dependence::Several
        }
    }

    fn describe(&self) -> String {
        self.spec()
    }

    /// `mu = 2 pi r (R2 - R1)` in closed form.
    fn volume_density(&self, u: &SVector<f64, 2>) -> f64 {
        let th = TAU * u[1];
        let (r1, r2) = (self.inner.eval(th), self.outer.eval(th));
        TAU * (r1 + u[0] * (r2 - r1)) * (r2 - r1)
    }

    fn closed_transport(&self) -> Option<Arc<dyn ClosedTransport<2>>> {
        Some(Arc::new(self.clone()))
    }
    /// A direction (normalised coordinates) for a curve without a choice:
    /// the golden direction `(1, (sqrt5 - 1)/2)`.
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

impl ClosedTransport<2> for StarAnnulus {
    fn map(&self, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        self.fair_map(y)
    }

    fn inverse(&self, u: &SVector<f64, 2>) -> SVector<f64, 2> {
        self.fair_inverse(u)
    }

    fn jacobian(&self, y: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        self.fair_jacobian(y)
    }

    /// One inversion `Theta(y2)` for both.
    fn map_and_jacobian(&self, y: &SVector<f64, 2>) -> (SVector<f64, 2>, SMatrix<f64, 2, 2>) {
        let th = self.theta(y[1]);
        (self.fair_map_at(y, th), self.fair_jacobian_at(y, th))
    }
}

impl Embedding<2, 2> for StarAnnulus {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 2> {
        let th = u[1] * TAU;
        let (r1, r2) = (self.inner.eval_generic(th), self.outer.eval_generic(th));
        let r = r1 + u[0] * (r2 - r1);
        SVector::from([r * th.cos(), r * th.sin()])
    }
}

#[cfg(test)]
mod tests;
