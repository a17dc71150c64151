//! The metric trait, axis topologies and the checks every metric gets.

use crate::MetricError;
use nalgebra::{SMatrix, SVector};

/// How a normalised parameter axis closes up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Topology {
    /// The axis is an angle: `0` and `1` are the same point (a curve wraps).
    Periodic,
    /// The axis is an interval with walls at `0` and `1` (a curve reflects).
    Bounded,
}

impl Topology {
    /// `"wrap"` or `"reflect"`: the boundary rule a curve uses on this axis.
    pub fn rule_name(self) -> &'static str {
        match self {
            Topology::Periodic => "wrap",
            Topology::Bounded => "reflect",
        }
    }
}

/// Which coordinates the metric tensor depends on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dependence {
    /// The tensor is the same everywhere (flat in these coordinates).
    Constant,
    /// The tensor depends on this one (0-based) coordinate only: the case
    /// the one-coordinate reparametrisation solves exactly (MATH.md section 4).
    One(usize),
    /// The tensor depends on several coordinates.
    Several,
}

/// A Riemannian metric on the normalised parameter box `[0,1]^D`.
///
/// Implementors give the tensor `g(u)`; everything else has a default.
pub trait Metric<const D: usize> {
    /// The metric tensor `g(u)` (symmetric positive definite) at a point of
    /// `[0,1]^D`. Not checked: see [`Metric::checked_tensor`].
    fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D>;

    /// The topology of each normalised axis.
    fn topology(&self) -> [Topology; D];

    /// Which coordinates the tensor depends on.
    fn dependence(&self) -> Dependence;

    /// A short name with parameters, e.g. `torus(a=2, b=1)`, for messages.
    fn describe(&self) -> String;

    /// Volume density `sqrt(det g(u))` (the Riemannian volume element
    /// relative to `du_1 ... du_D`, paper eq. 26).
    fn volume_density(&self, u: &SVector<f64, D>) -> f64 {
        determinant(&self.tensor(u)).max(0.0).sqrt()
    }

    /// Speed `sqrt(a^T g(u) a)` of the parameter line `u + t a` (eq. 24).
    fn speed(&self, u: &SVector<f64, D>, a: &SVector<f64, D>) -> f64 {
        (a.transpose() * self.tensor(u) * a)[(0, 0)].max(0.0).sqrt()
    }

    /// The tensor after checking the point is in `[0,1]^D` and the tensor is
    /// finite, symmetric and positive definite there.
    fn checked_tensor(&self, u: &SVector<f64, D>) -> Result<SMatrix<f64, D, D>, MetricError> {
        check_point(u)?;
        let g = self.tensor(u);
        check_tensor(u, &g)?;
        Ok(g)
    }
}

/// Check that `u` lies in `[0,1]^D` and is finite.
pub fn check_point<const D: usize>(u: &SVector<f64, D>) -> Result<(), MetricError> {
    for (axis, &x) in u.iter().enumerate() {
        if !x.is_finite() {
            return Err(MetricError::NonFinitePoint { axis, value: x });
        }
        if !(0.0..=1.0).contains(&x) {
            return Err(MetricError::OutOfRange { axis, value: x });
        }
    }
    Ok(())
}

/// Check that `g` is finite, symmetric (to 1e-12 relative) and positive
/// definite (Cholesky succeeds), naming the point `u` otherwise.
pub fn check_tensor<const D: usize>(
    u: &SVector<f64, D>,
    g: &SMatrix<f64, D, D>,
) -> Result<(), MetricError> {
    let point = || u.iter().copied().collect::<Vec<f64>>();
    if g.iter().any(|x| !x.is_finite()) {
        return Err(MetricError::NonFiniteTensor { point: point() });
    }
    let scale = g.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    for i in 0..D {
        for j in 0..i {
            if (g[(i, j)] - g[(j, i)]).abs() > 1e-12 * scale {
                return Err(MetricError::NotSymmetric {
                    point: point(),
                    i,
                    j,
                });
            }
        }
    }
    if g.cholesky().is_none() {
        return Err(MetricError::NotPositiveDefinite { point: point() });
    }
    Ok(())
}

/// Determinant of a small matrix by Gaussian elimination with partial
/// pivoting (nalgebra's `determinant` needs `DimMin` bounds that generic
/// const `D` code cannot name).
pub fn determinant<const D: usize>(m: &SMatrix<f64, D, D>) -> f64 {
    let mut a = *m;
    let mut det = 1.0;
    for c in 0..D {
        let mut p = c;
        for r in c + 1..D {
            if a[(r, c)].abs() > a[(p, c)].abs() {
                p = r;
            }
        }
        let piv = a[(p, c)];
        if piv == 0.0 {
            return 0.0;
        }
        if p != c {
            a.swap_rows(p, c);
            det = -det;
        }
        det *= piv;
        for r in c + 1..D {
            let f = a[(r, c)] / piv;
            for k in c..D {
                let v = a[(c, k)];
                a[(r, k)] -= f * v;
            }
        }
    }
    det
}
