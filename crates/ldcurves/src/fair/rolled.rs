//! The rolled geodesic on the surface of the unit cube (paper section 5.1).

use super::FairCurveError;
use ldc_cube::Direction;
use ldc_metric::{RolledPoint, Roller};

/// A geodesic on the surface of the unit cube by rolling (paper 5.1):
/// surface arc length equals plane arc length.
///
/// ```
/// use ldcurves::fair::RolledCurve;
/// let mut c = RolledCurve::builder().direction([1.0, 0.5]).start([0.2, 0.1]).build().unwrap();
/// // Before the first edge the cube stands on face 4 (z = 0) and the
/// // contact point is the plane point.
/// let p = c.next_point(0.5).unwrap();
/// let u = 0.5 / 1.25_f64.sqrt();
/// assert!((p.point[0] - (0.2 + u)).abs() < 1e-12 && (p.point[1] - (0.1 + 0.5 * u)).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct RolledCurve {
    roller: Roller,
}

/// Builder of a [`RolledCurve`]: named direction and start, so the two
/// `[f64; 2]` values cannot be swapped.
#[derive(Debug, Clone, Copy)]
pub struct RolledCurveBuilder {
    direction: Option<[f64; 2]>,
    start: [f64; 2],
}

impl RolledCurveBuilder {
    /// The direction of the line in the plane (default: golden, `(1, (sqrt5 - 1)/2)`).
    pub fn direction(mut self, a: [f64; 2]) -> Self {
        self.direction = Some(a);
        self
    }

    /// The start point in `[0,1]^2` of face 4 (`z = 0`; default the origin).
    pub fn start(mut self, x: [f64; 2]) -> Self {
        self.start = x;
        self
    }

    /// Check and build.
    pub fn build(self) -> Result<RolledCurve, FairCurveError> {
        let a = self
            .direction
            .unwrap_or_else(|| [1.0, Direction::<2>::golden().vector()[1]]);
        Ok(RolledCurve {
            roller: Roller::new(self.start, a)?,
        })
    }
}

impl RolledCurve {
    /// Start building (golden direction from the origin).
    pub fn builder() -> RolledCurveBuilder {
        RolledCurveBuilder {
            direction: None,
            start: [0.0, 0.0],
        }
    }

    /// The point at arc length `s` (non-decreasing between calls).
    pub fn next_point(&mut self, s: f64) -> Result<RolledPoint, FairCurveError> {
        Ok(self.roller.at(s)?)
    }
}
