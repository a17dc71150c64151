//! How a curve's cube coordinates `y` map to the space's parameters `u`:
//! the identity (naive), the one-coordinate reparametrisation
//! (docs/MATH.md sections 4, 5), the spectral length-fair deformation
//! `u = y + e_k f(y)` (section 7.2) and the time-fair transport `u = T(y)`
//! (section 7.1), tabulated or in closed form, each with its map, inverse
//! and Jacobian.

use ldc_fair::{Reparam, Spectral, Transport};
use ldc_metric::{ClosedTransport, Metric};
use nalgebra::{SMatrix, SVector};
use std::sync::Arc;

/// The maps a [`super::FairCurve`] can use.
#[derive(Debug, Clone)]
pub(crate) enum CubeMap<M, const D: usize> {
    /// `u = y`: the naive curve.
    Identity,
    /// `u_k = h(y_k)` and the shear (docs/MATH.md sections 4, 5).
    OneCoordinate(Reparam<M, D>),
    /// `u = y + e_k f(y)` (docs/MATH.md section 7.2).
    Spectral(Spectral<D>),
    /// `u = T(y)`, the Knothe-Rosenblatt map (docs/MATH.md section 7.1).
    Transport(Transport<D>),
    /// `u = T(y)`, a time-fair map the space gives in closed form
    /// ([`Metric::closed_transport`]).
    Closed(Arc<dyn ClosedTransport<D>>),
}

impl<M: Metric<D> + Clone, const D: usize> CubeMap<M, D> {
    /// `u(y)`.
    pub fn to_original(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        match self {
            CubeMap::Identity => *y,
            CubeMap::OneCoordinate(r) => r.to_original(y),
            CubeMap::Spectral(s) => s.phi(y),
            CubeMap::Transport(t) => t.walker().map(y),
            CubeMap::Closed(t) => t.map(y),
        }
    }

    /// `y(u)`, the inverse (`u` in the box).
    pub fn to_cube(&self, u: &SVector<f64, D>) -> SVector<f64, D> {
        match self {
            CubeMap::Identity => *u,
            CubeMap::OneCoordinate(r) => r.from_original(u),
            CubeMap::Spectral(s) => s.inverse(u),
            // `u` was checked to lie in the box
            CubeMap::Transport(t) => t.inverse(u).unwrap_or(*u),
            CubeMap::Closed(t) => t.inverse(u),
        }
    }

    /// `du/dy` at `y`.
    pub fn jacobian(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        match self {
            CubeMap::Identity => SMatrix::identity(),
            CubeMap::OneCoordinate(r) => r.jacobian(y),
            CubeMap::Spectral(s) => s.jacobian(y),
            CubeMap::Transport(t) => t
                .jacobian(&y.map(|v| v.clamp(0.0, 1.0)))
                .unwrap_or_else(|_| SMatrix::identity()),
            CubeMap::Closed(t) => t.jacobian(y),
        }
    }

    /// Riemannian speed `|J(y) v|_g(u(y))` of a cube velocity `v` at `y`.
    pub fn speed(&self, space: &M, y: &SVector<f64, D>, v: &SVector<f64, D>) -> f64 {
        match self {
            // one evaluation of f and its gradient for both
            CubeMap::Spectral(s) => {
                let (f, grad) = s.f_grad(y);
                let k = s.axis();
                let (mut u, mut w) = (*y, *v);
                let x = y[k] + f;
                u[k] = x - x.floor();
                w[k] += grad.dot(v);
                space.speed(&u, &w)
            }
            CubeMap::Closed(t) => {
                let (u, j) = t.map_and_jacobian(y);
                space.speed(&u, &(j * v))
            }
            _ => space.speed(&self.to_original(y), &(self.jacobian(y) * v)),
        }
    }

    /// The solver's name, as the fairness report gives it.
    pub fn name(&self) -> &'static str {
        match self {
            CubeMap::Identity => "none",
            CubeMap::OneCoordinate(_) => "one-coordinate",
            CubeMap::Spectral(_) => "spectral",
            CubeMap::Transport(_) => "transport",
            CubeMap::Closed(_) => "closed-form",
        }
    }
}

/// Points per axis of [`closed_residual`]'s check grid (`D <= 2`; fewer in
/// higher dimensions, at least 3).
const CHECK_POINTS_2D: usize = 33;

/// How far a closed-form map is from time-fair: on a grid of check points
/// `y` in the open box, `r(y) = mu(T(y)) det DT(y)` must be the constant
/// volume `V` (docs/MATH.md section 7.1); the residual is
/// `(max r - min r) / mean r`.
pub(crate) fn closed_residual<M: Metric<D>, const D: usize>(
    space: &M,
    t: &dyn ClosedTransport<D>,
) -> f64 {
    let n = match D {
        1 | 2 => CHECK_POINTS_2D,
        3 => 9,
        _ => 3,
    };
    let total = n.pow(D as u32);
    let (mut lo, mut hi, mut sum) = (f64::INFINITY, 0.0_f64, 0.0);
    for flat in 0..total {
        let mut rest = flat;
        let y = SVector::<f64, D>::from_fn(|_, _| {
            let i = rest % n;
            rest /= n;
            (i as f64 + 0.5) / n as f64
        });
        let r = space.volume_density(&t.map(&y)) * ldc_metric::metric::determinant(&t.jacobian(&y));
        lo = lo.min(r);
        hi = hi.max(r);
        sum += r;
    }
    let mean = sum / total as f64;
    if mean > 0.0 && lo.is_finite() {
        (hi - lo) / mean
    } else {
        f64::INFINITY
    }
}
