//! The metric trait and the checks every metric gets.

use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::sync::Arc;

/// Which coordinates the metric tensor depends on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dependence {
    /// The tensor is the same everywhere (flat in these coordinates).
    Constant,
    /// The tensor depends on this one (0-based) coordinate only: the case
    /// the one-coordinate reparametrisation solves exactly (docs/MATH.md section 4).
    One(usize),
    /// The tensor depends on several coordinates.
    Several,
}

impl std::fmt::Display for Dependence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Dependence::Constant => f.write_str("no coordinate (constant)"),
            Dependence::One(k) => write!(f, "coordinate p{} only", k + 1),
            Dependence::Several => f.write_str("several coordinates"),
        }
    }
}

/// A Riemannian metric on the normalised parameter box `[0,1]^D`.
///
/// Implementors give the tensor `g(u)`; everything else has a default.
pub trait Metric<const D: usize> {
    /// The metric tensor `g(u)` (symmetric positive definite) at a point of
    /// `[0,1]^D`. Not checked: see [`Metric::checked_tensor`].
    fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D>;

    /// How each normalised axis closes up: [`Boundary::Wrap`] for an angle
    /// (periodic), [`Boundary::Reflect`] for an interval with walls. A curve
    /// on the space uses the same rule on that axis.
    fn boundaries(&self) -> [Boundary; D];

    /// Which coordinates the tensor depends on. Checked where it matters
    /// (the fairness solve, the volume quadrature) by [`check_dependence`].
    fn dependence(&self) -> Dependence;

    /// A short name with parameters, e.g. `torus(a=2, b=1)`, for messages.
    fn describe(&self) -> String;

    /// The direction (normalised coordinates) of a curve drawn without a
    /// choice: feasible for the space's default parameters. The default is
    /// Roberts' generalised golden direction `(1, phi^-1, ..., phi^-(D-1))`
    /// with `phi` the root of `x^D = x + 1` (docs/MATH.md section 1.7), the
    /// same numbers as `ldc_cube::Direction::<D>::golden()`.
    fn default_direction(&self) -> SVector<f64, D> {
        let inv = 1.0 / ldc_core::geom::generalised_golden(D.saturating_sub(1));
        SVector::from_fn(|i, _| inv.powi(i as i32))
    }

    /// Volume density `sqrt(det g(u))` (the Riemannian volume element
    /// relative to `du_1 ... du_D`, paper eq. 26).
    fn volume_density(&self, u: &SVector<f64, D>) -> f64 {
        determinant(&self.tensor(u)).max(0.0).sqrt()
    }

    /// Speed `sqrt(a^T g(u) a)` of the parameter line `u + t a` (eq. 24).
    fn speed(&self, u: &SVector<f64, D>, a: &SVector<f64, D>) -> f64 {
        (a.transpose() * self.tensor(u) * a)[(0, 0)].max(0.0).sqrt()
    }

    /// A time-fair map in closed form, when the space has one (default
    /// `None`): a time-fair curve uses it instead of tabulating the
    /// Knothe-Rosenblatt transport (docs/MATH.md section 7.1).
    fn closed_transport(&self) -> Option<Arc<dyn ClosedTransport<D>>> {
        None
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

/// A measure-preserving map `u = T(y)` of the unit box onto itself in closed
/// form: it pushes the uniform measure to the normalised volume density
/// `mu / V` of its space (`(mu / V)(T(y)) det DT(y) = 1`) and fixes every
/// face, so a unit-speed cube curve `y(t)` mapped by it is time-fair
/// (docs/MATH.md section 7.1). Arguments outside the box are clamped to it.
pub trait ClosedTransport<const D: usize>: std::fmt::Debug + Send + Sync {
    /// `u = T(y)`.
    fn map(&self, y: &SVector<f64, D>) -> SVector<f64, D>;
    /// `y = T^-1(u)`.
    fn inverse(&self, u: &SVector<f64, D>) -> SVector<f64, D>;
    /// `du/dy` at `y`.
    fn jacobian(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D>;
    /// `T(y)` and `du/dy` together (a curve's speed needs both at every
    /// step; an implementation can share their work).
    fn map_and_jacobian(&self, y: &SVector<f64, D>) -> (SVector<f64, D>, SMatrix<f64, D, D>) {
        (self.map(y), self.jacobian(y))
    }
}

/// Relative tolerance of [`check_dependence`]: a tensor is taken to vary
/// along an axis when an entry changes by more than this times the largest
/// entry at the base point (well above rounding of closed forms and of
/// `J^T J` by automatic differentiation, about `1e-15`; far below any real
/// dependence).
pub const DEPENDENCE_TOL: f64 = 1e-9;

/// Check that the tensor depends on no coordinate other than the ones
/// [`Metric::dependence`] declares (nothing to check for
/// [`Dependence::Several`]).
///
/// From each of three deterministic base points (coordinates spread over
/// `(0, 1)`, no two equal), every undeclared axis is moved to
/// `0, 0.231, 0.618, 0.905, 1`; the tensor must stay within
/// [`DEPENDENCE_TOL`] (relative). Every tensor is also checked (finite,
/// symmetric, positive definite). A dependence this sampling misses would
/// have to vanish at all fifteen points of each axis; the cost is
/// `3 (1 + 5 (D - 1))` tensor evaluations.
pub fn check_dependence<M: Metric<D> + ?Sized, const D: usize>(
    metric: &M,
) -> Result<(), MetricError> {
    let declared = metric.dependence();
    let free = |axis: usize| match declared {
        Dependence::Constant => true,
        Dependence::One(k) => axis != k,
        Dependence::Several => false,
    };
    if let Dependence::One(k) = declared
        && k >= D
    {
        return Err(MetricError::DependenceAxis {
            space: metric.describe(),
            axis: k,
            dim: D,
        });
    }
    if matches!(declared, Dependence::Several) {
        return Ok(());
    }
    const BASES: [f64; 3] = [0.137, 0.512, 0.871];
    const ALONG: [f64; 5] = [0.0, 0.231, 0.618, 0.905, 1.0];
    for b in BASES {
        let base = SVector::<f64, D>::from_fn(|i, _| (b + 0.293 * i as f64).fract());
        let g0 = metric.checked_tensor(&base)?;
        let scale = g0.amax();
        for axis in (0..D).filter(|&a| free(a)) {
            for t in ALONG {
                let mut u = base;
                u[axis] = t;
                let g = metric.checked_tensor(&u)?;
                let change = (g - g0).amax() / scale;
                if change > DEPENDENCE_TOL {
                    return Err(MetricError::Dependence {
                        space: metric.describe(),
                        declared: declared.to_string(),
                        axis,
                        from: base.iter().copied().collect(),
                        to: u.iter().copied().collect(),
                        change,
                    });
                }
            }
        }
    }
    Ok(())
}

/// Relative variation below which [`detect_dependence`] takes a function
/// not to depend on an axis (rounding of closed forms is about 1e-15).
pub const DETECT_TOL: f64 = 1e-12;

/// The axes a function of the point depends on, by sampling: at 8 base
/// points of the Kronecker sequence `frac(1/2 + k alpha)`,
/// `alpha_i = frac(sqrt(prime_i))`, each coordinate is set to 7 values
/// (including 0 and 1); an axis counts when a value changes by more than
/// [`DETECT_TOL`] times the largest value seen. A sampling test, not a
/// proof: the accuracy checks of the transport (at points that vary every
/// coordinate) catch a dependence the sampling missed.
pub fn detect_dependence<const D: usize>(f: impl Fn(&SVector<f64, D>) -> Vec<f64>) -> [bool; D] {
    const PRIMES: [f64; 8] = [2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0];
    let kronecker = |k: usize| {
        SVector::<f64, D>::from_fn(|i, _| {
            let a = PRIMES[i % 8].sqrt().fract() + (i / 8) as f64 * 0.1234;
            (0.5 + k as f64 * a).fract()
        })
    };
    let mut dep = [false; D];
    let mut scale = 0.0_f64;
    let mut spread = [0.0_f64; D];
    for b in 0..8 {
        let base = kronecker(b + 1);
        let f0 = f(&base);
        scale = f0.iter().fold(scale, |m, v| m.max(v.abs()));
        for (axis, sp) in spread.iter_mut().enumerate() {
            for j in 0..7 {
                let mut x = base;
                x[axis] = j as f64 / 6.0;
                let fx = f(&x);
                for (a, b) in fx.iter().zip(&f0) {
                    scale = scale.max(a.abs());
                    *sp = sp.max((a - b).abs());
                }
            }
        }
    }
    for (d, sp) in dep.iter_mut().zip(spread) {
        *d = sp > DETECT_TOL * scale || !sp.is_finite();
    }
    dep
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
