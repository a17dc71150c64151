//! Riemannian arc length along a curve whose speed depends on several
//! coordinates: the time-fair curve `u(t) = T(y(t))` and the spectral
//! length-fair curve `Phi(y(t))` (docs/MATH.md section 7) have no folded
//! arc-length table (section 4), so the length is accumulated.
//!
//! The cube arc length (the time `t`) is cut into steps `h` on a fixed grid
//! `t_k = k h`, each integrated by 8-point Gauss-Legendre quadrature (exact
//! for polynomials of degree 15, so about 1e-12 relative per step for the
//! smooth speeds of smooth metrics; a kink of the speed inside a step, at a
//! reflection or a cell face of a piecewise density, costs `O(h^2)` there).
//! The knots do not depend on where the queries fall, so the same `t`
//! gives the same length whatever was asked before.

use ldc_core::{Meter, Stop};
use thiserror::Error;

/// Steps of the quadrature grid per unit cube arc length.
pub const STEPS_PER_UNIT: f64 = 64.0;

/// Steps between two looks at the budget (about 4 100 speed evaluations,
/// well under a millisecond).
const STEPS_PER_CHECK: u64 = 512;

/// Why an [`Odometer`] query has no answer.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum OdometerError {
    /// The speed is zero over a whole unit of cube arc length before the
    /// length asked for (no progress).
    #[error("the speed vanishes along the curve before length {r}")]
    Stalled {
        /// The length asked for.
        r: f64,
    },
    /// The budget ran out (or was cancelled) while the length was being
    /// accumulated: the cost is proportional to the cube arc length.
    #[error("the budget ran out ({}) accumulating the length at cube arc length {t} (the cost grows with the length)", stop.name())]
    Stopped {
        /// The cube arc length reached.
        t: f64,
        /// Why.
        stop: Stop,
    },
}

/// Gauss-Legendre nodes and weights on `[-1, 1]`, 8 points.
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// `int_a^b v(t) dt` by 8-point Gauss-Legendre.
fn gauss<F: Fn(f64) -> f64>(v: &F, a: f64, b: f64) -> f64 {
    let (m, r) = (0.5 * (a + b), 0.5 * (b - a));
    r * GL8.iter().map(|&(x, w)| w * v(m + r * x)).sum::<f64>()
}

/// Accumulated length `s(t) = int_0^t v` of a speed `v >= 0`, queried at
/// non-decreasing times or lengths (a query behind the current knot starts
/// again from 0). With a [`Meter`] ([`Odometer::with_meter`]) a long
/// accumulation stops when the budget runs out.
#[derive(Debug, Clone)]
pub struct Odometer<F> {
    speed: F,
    meter: Option<Meter>,
    h: f64,
    /// Index of the current knot `t_k = k h`.
    k: u64,
    /// `s(t_k)`.
    s_k: f64,
}

impl<F: Fn(f64) -> f64> Odometer<F> {
    /// Start at `t = 0`.
    pub fn new(speed: F) -> Self {
        Odometer {
            speed,
            meter: None,
            h: 1.0 / STEPS_PER_UNIT,
            k: 0,
            s_k: 0.0,
        }
    }

    /// The same odometer, stopping when `meter`'s budget runs out.
    pub fn with_meter(mut self, meter: Option<Meter>) -> Self {
        self.meter = meter;
        self
    }

    /// Err when the budget has run out (looked at every
    /// [`STEPS_PER_CHECK`] steps).
    fn check(&self) -> Result<(), OdometerError> {
        if !self.k.is_multiple_of(STEPS_PER_CHECK) {
            return Ok(());
        }
        match self.meter.as_ref().and_then(Meter::interrupted) {
            Some(stop) => Err(OdometerError::Stopped {
                t: self.knot(),
                stop,
            }),
            None => Ok(()),
        }
    }

    fn knot(&self) -> f64 {
        self.k as f64 * self.h
    }

    fn step_length(&self) -> f64 {
        let a = self.knot();
        gauss(&self.speed, a, a + self.h)
    }

    /// The speed at `t`.
    pub fn speed(&self, t: f64) -> f64 {
        (self.speed)(t)
    }

    /// `s(t)` for `t >= 0`.
    pub fn length_at(&mut self, t: f64) -> Result<f64, OdometerError> {
        if t < self.knot() {
            self.k = 0;
            self.s_k = 0.0;
        }
        while self.knot() + self.h <= t {
            self.check()?;
            self.s_k += self.step_length();
            self.k += 1;
        }
        Ok(self.s_k + gauss(&self.speed, self.knot(), t))
    }

    /// The time `t` with `s(t) = r` (the first, if the speed vanishes on an
    /// interval), for `r >= 0`; [`OdometerError::Stalled`] if the speed is
    /// zero over a whole unit of time (no progress).
    pub fn time_at(&mut self, r: f64) -> Result<f64, OdometerError> {
        if r < self.s_k {
            self.k = 0;
            self.s_k = 0.0;
        }
        let mut idle = 0.0;
        loop {
            self.check()?;
            let ds = self.step_length();
            if self.s_k + ds >= r {
                break;
            }
            idle = if ds > 0.0 { 0.0 } else { idle + self.h };
            if idle > 1.0 {
                return Err(OdometerError::Stalled { r });
            }
            self.s_k += ds;
            self.k += 1;
        }
        // Inside [t_k, t_k + h]: Newton on s(t) = r, safeguarded by bisection.
        let (a, target) = (self.knot(), r - self.s_k);
        let (mut lo, mut hi) = (a, a + self.h);
        let mut t = a + self.h * (target / self.step_length().max(f64::MIN_POSITIVE)).min(1.0);
        for _ in 0..100 {
            let e = gauss(&self.speed, a, t) - target;
            if e > 0.0 {
                hi = t;
            } else {
                lo = t;
            }
            let v = self.speed(t);
            let next = if v > 0.0 { t - e / v } else { f64::NAN };
            let next = if next > lo && next < hi {
                next
            } else {
                0.5 * (lo + hi)
            };
            if (next - t).abs() <= 1e-15 * (1.0 + t.abs()) || hi - lo <= 1e-15 * (1.0 + t) {
                return Ok(next);
            }
            t = next;
        }
        Ok(t)
    }
}
