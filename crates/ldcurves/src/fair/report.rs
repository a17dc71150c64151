//! What a fair curve is and how well a robot can drive it: the fairness,
//! the solver and its accuracy, and the Riemannian speed profile along the
//! curve (docs/MATH.md section 7.1: `efficiency = mean speed / max speed`,
//! 1 exactly when the curve is also length-fair).

use super::map::CubeMap;
use super::{FairCurve, FairCurveError, Fairness};
use ldc_fair::FairError;
use ldc_metric::{Boundary, Dependence, Metric};
use nalgebra::SVector;

/// The speed of the curve per unit time (cube arc length), sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedSummary {
    /// Mean over the samples.
    pub mean: f64,
    /// Largest sampled speed (a lower bound of the true maximum).
    pub max: f64,
    /// Smallest sampled speed.
    pub min: f64,
    /// `mean / max`.
    pub efficiency: f64,
    /// Samples taken (equally spaced in time, both ends included).
    pub samples: usize,
}

/// [`FairCurve::fairness_report`].
#[derive(Debug, Clone, PartialEq)]
pub struct FairnessReport {
    /// Length- or time-fair.
    pub fairness: Fairness,
    /// `one-coordinate`, `spectral`, `transport`, `closed-form` or `none`
    /// (naive).
    pub solver: &'static str,
    /// The axis a length-fair map deforms (`None` for transport and naive).
    pub axis: Option<usize>,
    /// The constant `Q` of docs/MATH.md section 4 (one-coordinate and
    /// spectral, the spectral one in section 4's normalisation).
    pub q: Option<f64>,
    /// Residual of the solve: the one-coordinate residual of `h`, the
    /// spectral residual on the check grid (relative to `|a|_g`), the
    /// transport's interpolation error `max |rho~ - rho| / mean rho`, for a
    /// closed-form map the spread `(max - min) / mean` of
    /// `mu(T(y)) det DT(y)` on check points (0 up to rounding).
    pub residual: Option<f64>,
    /// Points per axis of the accepted spectral grid, or cells per axis of
    /// the transport tables (in transport order).
    pub grid: Vec<usize>,
    /// The speed profile over the time `[0, length]`.
    pub speed: SpeedSummary,
}

impl<M: Metric<D> + Clone, const D: usize> FairCurve<M, D> {
    /// Whether the curve's speed is the same at every time, so its profile
    /// is one sample: the map is the identity (naive, or a transport that
    /// acts on no axis: the volume density is constant), the tensor is
    /// constant (declared, and checked when the curve was built), and the
    /// velocity's speed does not change when a reflection flips a
    /// component's sign (every axis wraps, or the tensor is diagonal).
    fn constant_speed(&self) -> bool {
        let identity = match &self.map {
            CubeMap::Identity => true,
            CubeMap::Transport(t) => t.axes().is_empty(),
            _ => false,
        };
        if !identity || self.space.dependence() != Dependence::Constant {
            return false;
        }
        let g = self.space.tensor(&SVector::zeros());
        let diagonal = (0..D).all(|i| (0..D).all(|j| i == j || g[(i, j)] == 0.0));
        diagonal || self.curve.rules().iter().all(|r| *r == Boundary::Wrap)
    }

    /// The fairness report, the speed sampled at `samples` equally spaced
    /// times in `[0, length]`.
    pub fn fairness_report(
        &self,
        length: f64,
        samples: usize,
    ) -> Result<FairnessReport, FairCurveError> {
        if !(length.is_finite() && length > 0.0) || samples < 2 {
            return Err(FairError::Argument {
                what: "speed profile length / samples",
                value: length,
                valid: "a finite length > 0 and at least 2 samples",
            }
            .into());
        }
        let (mean, max, min) = if self.constant_speed() {
            // every sample is this one (a flat space, an identity map)
            let v = self.speed_at_cube_arc(0.0);
            (v, v, v)
        } else {
            let (mut sum, mut max, mut min) = (0.0, 0.0_f64, f64::INFINITY);
            for i in 0..samples {
                let v = self.speed_at_cube_arc(length * i as f64 / (samples - 1) as f64);
                sum += v;
                max = max.max(v);
                min = min.min(v);
            }
            (sum / samples as f64, max, min)
        };
        let speed = SpeedSummary {
            mean,
            max,
            min,
            efficiency: if max > 0.0 { mean / max } else { 0.0 },
            samples,
        };
        let (axis, q, residual, grid) = match &self.map {
            CubeMap::Identity => (None, None, None, vec![]),
            CubeMap::OneCoordinate(r) => (Some(r.axis()), Some(r.q()), Some(r.residual()), vec![]),
            CubeMap::Spectral(s) => (
                Some(s.axis()),
                Some(s.q_section4()),
                Some(s.acceptance().residual),
                vec![s.solution().grid()],
            ),
            CubeMap::Transport(t) => (None, None, Some(t.accuracy()), t.cells()),
            CubeMap::Closed(t) => (
                None,
                None,
                Some(super::map::closed_residual(&self.space, t.as_ref())),
                vec![],
            ),
        };
        Ok(FairnessReport {
            fairness: self.fairness,
            solver: self.map.name(),
            axis,
            q,
            residual,
            grid,
            speed,
        })
    }
}
