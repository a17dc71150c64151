//! The system trait: `y' = f(t, y)` with the derivative written into a buffer.

use crate::Real;
use nalgebra::{SMatrix, SVector};

/// A first-order system `y' = f(t, y)` of constant dimension `N`.
///
/// Closures `Fn(T, &SVector<T, N>, &mut SVector<T, N>)` implement it, so
/// `&|t, y, dy| { ... }` can be passed wherever a system is expected.
pub trait System<T: Real, const N: usize> {
    /// Writes `f(t, y)` into `dy`.
    fn rhs(&self, t: T, y: &SVector<T, N>, dy: &mut SVector<T, N>);

    /// Writes the Jacobian `df/dy` into `jac` and returns `true`, or returns
    /// `false` (the default) when no analytic Jacobian is available; callers
    /// then use numerical differentiation.
    fn jacobian(&self, _t: T, _y: &SVector<T, N>, _jac: &mut SMatrix<T, N, N>) -> bool {
        false
    }
}

impl<T: Real, const N: usize, F> System<T, N> for F
where
    F: Fn(T, &SVector<T, N>, &mut SVector<T, N>),
{
    #[inline(always)]
    fn rhs(&self, t: T, y: &SVector<T, N>, dy: &mut SVector<T, N>) {
        self(t, y, dy)
    }
}
