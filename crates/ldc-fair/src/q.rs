//! The fairness quantity Q (paper eqs. 23, 27) and its statistics.

use crate::FairError;
use ldc_metric::metric::{check_dependence, determinant};
use ldc_metric::{Dependence, Metric};
use nalgebra::{SMatrix, SVector};

/// Check a direction: finite, every component non-zero.
pub fn check_direction<const D: usize>(a: &SVector<f64, D>) -> Result<(), FairError> {
    let dir = || a.iter().copied().collect::<Vec<_>>();
    if a.iter().any(|x| !x.is_finite()) {
        return Err(FairError::Direction {
            direction: dir(),
            reason: "every component must be a finite number".into(),
        });
    }
    if let Some(i) = a.iter().position(|x| *x == 0.0) {
        return Err(FairError::Direction {
            direction: dir(),
            reason: format!(
                "component {} is zero: every component must be non-zero",
                i + 1
            ),
        });
    }
    Ok(())
}

/// Q of a tensor `g` for direction `a`, the general cross-term form of
/// eq. 27: `Q = sqrt(a^T g a) / (sqrt(det g) |a_1 ... a_D|)`.
pub fn q_of_tensor<const D: usize>(g: &SMatrix<f64, D, D>, a: &SVector<f64, D>) -> f64 {
    let speed2 = (a.transpose() * g * a)[(0, 0)];
    let prod: f64 = a.iter().map(|x| x.abs()).product();
    speed2.max(0.0).sqrt() / (determinant(g).max(0.0).sqrt() * prod)
}

/// Q at `u` for direction `a` (eqs. 23, 27), with the point and tensor checked.
pub fn q_at<M: Metric<D>, const D: usize>(
    metric: &M,
    u: &SVector<f64, D>,
    a: &SVector<f64, D>,
) -> Result<f64, FairError> {
    check_direction(a)?;
    let g = metric.checked_tensor(u)?;
    Ok(q_of_tensor(&g, a))
}

/// Statistics of Q over a grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QStats {
    /// Smallest Q on the grid.
    pub min: f64,
    /// Largest Q on the grid.
    pub max: f64,
    /// `max / min`: 1 for a fair parametrisation; how unfair the naive curve is.
    pub ratio: f64,
    /// Number of grid points.
    pub points: usize,
}

/// Q over the grid `{0, 1/n, ..., 1}^D` of the original parametrisation.
///
/// A metric declared [`Dependence::Constant`] (and passing
/// [`check_dependence`]) has the same tensor at every grid point (to
/// [`ldc_metric::metric::DEPENDENCE_TOL`] relative), so Q (eq. 27, a
/// function of the tensor and `a` only) is the same everywhere: its
/// statistics are those of one point, the origin, `ratio = 1`, without
/// the `(n + 1)^D` evaluations (a flat cube in 16 dimensions took a minute).
pub fn q_stats<M: Metric<D>, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    n: usize,
) -> Result<QStats, FairError> {
    check_direction(a)?;
    if n == 0 || n > 4096 {
        return Err(FairError::Argument {
            what: "grid",
            value: n as f64,
            valid: "the grid must have 1..=4096 intervals per axis",
        });
    }
    let total = (n + 1)
        .checked_pow(D as u32)
        .filter(|t| *t <= 50_000_000)
        .ok_or(FairError::Argument {
            what: "grid",
            value: n as f64,
            valid: "(grid + 1)^d must be at most 5e7 points",
        })?;
    if metric.dependence() == Dependence::Constant {
        check_dependence(metric)?;
        let q = q_at(metric, &SVector::zeros(), a)?;
        return Ok(QStats {
            min: q,
            max: q,
            ratio: 1.0,
            points: total,
        });
    }
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for idx in 0..total {
        let mut r = idx;
        let mut u = SVector::<f64, D>::zeros();
        for c in u.iter_mut() {
            *c = (r % (n + 1)) as f64 / n as f64;
            r /= n + 1;
        }
        let g = metric.checked_tensor(&u)?;
        let q = q_of_tensor(&g, a);
        lo = lo.min(q);
        hi = hi.max(q);
    }
    Ok(QStats {
        min: lo,
        max: hi,
        ratio: hi / lo,
        points: total,
    })
}
