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

/// Steps of the quadrature grid per unit cube arc length.
pub const STEPS_PER_UNIT: f64 = 64.0;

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
/// again from 0).
#[derive(Debug, Clone)]
pub struct Odometer<F> {
    speed: F,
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
            h: 1.0 / STEPS_PER_UNIT,
            k: 0,
            s_k: 0.0,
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
    pub fn length_at(&mut self, t: f64) -> f64 {
        if t < self.knot() {
            self.k = 0;
            self.s_k = 0.0;
        }
        while self.knot() + self.h <= t {
            self.s_k += self.step_length();
            self.k += 1;
        }
        self.s_k + gauss(&self.speed, self.knot(), t)
    }

    /// The time `t` with `s(t) = r` (the first, if the speed vanishes on an
    /// interval), for `r >= 0`; `None` if the speed is zero over a whole
    /// unit of time (no progress).
    pub fn time_at(&mut self, r: f64) -> Option<f64> {
        if r < self.s_k {
            self.k = 0;
            self.s_k = 0.0;
        }
        let mut idle = 0.0;
        loop {
            let ds = self.step_length();
            if self.s_k + ds >= r {
                break;
            }
            idle = if ds > 0.0 { 0.0 } else { idle + self.h };
            if idle > 1.0 {
                return None;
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
                return Some(next);
            }
            t = next;
        }
        Some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Against closed forms: v = 2 + sin(3t) integrates to
    // 2t + (1 - cos 3t) / 3; the inverse is checked by the forward map.
    #[test]
    fn length_and_time_against_the_closed_form() {
        let exact = |t: f64| 2.0 * t + (1.0 - (3.0 * t).cos()) / 3.0;
        let mut o = Odometer::new(|t: f64| 2.0 + (3.0 * t).sin());
        for t in [0.0, 0.01, 0.4, 3.7, 50.123] {
            let s = o.length_at(t);
            assert!((s - exact(t)).abs() < 1e-11 * (1.0 + s), "{t}: {s}");
        }
        // backwards restarts from 0
        assert!((o.length_at(1.0) - exact(1.0)).abs() < 1e-12);
        for r in [0.0, 0.5, 7.25, 99.0] {
            let t = o.time_at(r).unwrap();
            assert!((exact(t) - r).abs() < 1e-11 * (1.0 + r), "{r}: {t}");
        }
        let mut still = Odometer::new(|_t: f64| 0.0);
        assert!(still.time_at(1.0).is_none());
    }
}
