//! Rational directions and best rational approximations (paper Theorem 4).
//!
//! A direction proportional to an integer vector `n` gives a periodic flow:
//! the curve closes and its length is finite and exactly computable. Good
//! rational approximations of an irrational direction behave like it up to
//! lengths of the order of their denominator.

use crate::{Boundary, CubeError, Direction};
use nalgebra::SVector;

/// A direction proportional to the integer vector `n` (all components
/// non-zero), stored reduced by the gcd of its components.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RationalDirection<const D: usize> {
    n: [i64; D],
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

impl<const D: usize> RationalDirection<D> {
    /// Validate: non-zero components with `|n_i| < 2^53` (so they are exact
    /// as `f64`). The vector is divided by the gcd of its components.
    pub fn new(n: [i64; D]) -> Result<Self, CubeError> {
        let mut g = 0u64;
        for (axis, &v) in n.iter().enumerate() {
            if v == 0 || v.unsigned_abs() >= 1 << 53 {
                return Err(CubeError::Rational { axis, value: v });
            }
            g = gcd(g, v.unsigned_abs());
        }
        if D == 0 {
            return Err(CubeError::Dimension {
                d: 0,
                max: usize::MAX,
            });
        }
        let g = g as i64;
        Ok(RationalDirection {
            n: std::array::from_fn(|i| n[i] / g),
        })
    }

    /// The reduced integer vector.
    pub fn integers(&self) -> &[i64; D] {
        &self.n
    }

    /// As a (floating-point) [`Direction`]; exact since `|n_i| < 2^53`.
    pub fn direction(&self) -> Direction<D> {
        Direction::new(SVector::from_fn(|i, _| self.n[i] as f64))
            .unwrap_or_else(|_| unreachable_direction())
    }

    /// Period of the flow in the parameter `t` of `y(t) = x0 + t n`:
    /// the smallest `T > 0` with `T n_i` a multiple of the unfolded period
    /// (1 for wrap, 2 for reflect) on every axis. Since `n` is reduced this
    /// is 1, or 2 when some reflecting axis has an odd component.
    pub fn period_t(&self, rules: &[Boundary; D]) -> u64 {
        let needs_two = (0..D).any(|i| rules[i] == Boundary::Reflect && self.n[i] % 2 != 0);
        if needs_two {
            2
        } else {
            1
        }
    }

    /// Length of the closed curve: `T |n|` (Theorem 4: the flow is periodic
    /// and its length finite).
    pub fn closed_length(&self, rules: &[Boundary; D]) -> f64 {
        let n2: f64 = self.n.iter().map(|&v| (v as f64) * (v as f64)).sum();
        self.period_t(rules) as f64 * n2.sqrt()
    }

    /// Number of wall events on each axis in one period: `T |n_i|`.
    pub fn wall_events(&self, rules: &[Boundary; D]) -> [u64; D] {
        let t = self.period_t(rules);
        std::array::from_fn(|i| t * self.n[i].unsigned_abs())
    }
}

#[cold]
fn unreachable_direction<const D: usize>() -> Direction<D> {
    // `new` guarantees non-zero finite components, so `Direction::new` cannot fail.
    Direction::golden()
}

/// A rational approximation of a direction and its quality.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RationalApprox<const D: usize> {
    /// The approximating direction.
    pub direction: RationalDirection<D>,
    /// The common denominator `q = |n_1|` of the ratios `n_i / n_1`.
    pub q: u64,
    /// `max_i |q a_i / a_1 - n_i|`: the simultaneous approximation error
    /// scaled by `q` (Hurwitz: below `1/q` for 2D convergents).
    pub error: f64,
}

/// Best rational approximations of `dir` with denominators `q <= max_q`, in
/// increasing `q`.
///
/// In 2D these are the convergents of the continued fraction of `a_2 / a_1`
/// (best approximations of the second kind). For `D > 2` they are the best
/// simultaneous approximations of `(a_2/a_1, ..., a_D/a_1)`: every `q` whose
/// error `max_i |q r_i - round(q r_i)|` is smaller than for every smaller `q`
/// (found by a scan, so `max_q` is limited to `10^7`). Approximations with a
/// zero component are skipped (they are not valid directions).
pub fn best_rational_approximations<const D: usize>(
    dir: &Direction<D>,
    max_q: u64,
) -> Result<Vec<RationalApprox<D>>, CubeError> {
    if max_q == 0 {
        return Err(CubeError::Argument {
            what: "maximum denominator",
            value: 0.0,
            valid: "must be at least 1",
        });
    }
    let a = dir.vector();
    let r: [f64; D] = std::array::from_fn(|i| a[i] / a[0]);
    let s0: i64 = if a[0] < 0.0 { -1 } else { 1 };
    let mut out = Vec::new();
    if D == 1 {
        out.push(RationalApprox {
            direction: RationalDirection::new(std::array::from_fn(|_| s0))?,
            q: 1,
            error: 0.0,
        });
        return Ok(out);
    }
    let build = |q: u64, p: [i64; D]| -> Option<RationalApprox<D>> {
        if p.iter().skip(1).any(|&v| v == 0) {
            return None;
        }
        let mut n = p;
        n[0] = q as i64;
        let error = (1..D)
            .map(|i| (q as f64 * r[i] - p[i] as f64).abs())
            .fold(0.0, f64::max);
        let n: [i64; D] = std::array::from_fn(|i| n[i] * s0);
        let direction = RationalDirection::new(n).ok()?;
        Some(RationalApprox {
            direction,
            q,
            error,
        })
    };
    if D == 2 {
        // Continued fraction of x = |r_1|, convergents h/k.
        let x = r[1].abs();
        let sign = r[1].signum() as i64;
        let (mut h0, mut h1) = (0i64, 1i64); // h_{-2}, h_{-1}
        let (mut k0, mut k1) = (1i64, 0i64);
        let mut y = x;
        for _ in 0..64 {
            let ai = y.floor();
            if ai > 1e15 {
                break;
            }
            let ai_i = ai as i64;
            let (h2, k2) = (ai_i * h1 + h0, ai_i * k1 + k0);
            if k2 as u64 > max_q || h2 >= 1 << 53 {
                break;
            }
            let mut p = [0i64; D];
            p[1] = sign * h2;
            if let Some(ap) = build(k2 as u64, p) {
                out.push(ap);
            }
            (h0, h1, k0, k1) = (h1, h2, k1, k2);
            let f = y - ai;
            if f < 1e-15 * y.max(1.0) {
                break;
            }
            y = 1.0 / f;
        }
        return Ok(out);
    }
    if max_q > 10_000_000 {
        return Err(CubeError::Argument {
            what: "maximum denominator",
            value: max_q as f64,
            valid: "for d > 2 the search scans every q, so q <= 1e7",
        });
    }
    let mut best = f64::INFINITY;
    for q in 1..=max_q {
        let qf = q as f64;
        let mut err = 0.0f64;
        let mut p = [0i64; D];
        for i in 1..D {
            let v = qf * r[i];
            let pi = v.round();
            err = err.max((v - pi).abs());
            p[i] = pi as i64;
        }
        if err < best
            && let Some(ap) = build(q, p)
        {
            best = err;
            out.push(ap);
        }
    }
    Ok(out)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;

    #[test]
    fn golden_convergents_are_fibonacci() {
        let d = Direction::<2>::golden();
        let ap = best_rational_approximations(&d, 1000).unwrap();
        let qs: Vec<u64> = ap.iter().map(|a| a.q).collect();
        // 1/phi = [0; 1, 1, 1, ...]: convergents F(n-1)/F(n).
        assert_eq!(
            qs,
            vec![1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233, 377, 610, 987]
        );
        for a in &ap {
            let n = a.direction.integers();
            assert!(a.error < 1.0 / a.q as f64, "Hurwitz bound");
            assert_eq!(n[0] as u64, a.q);
        }
        assert_eq!(ap.last().unwrap().direction.integers(), &[987, 610]);
    }

    #[test]
    fn periods() {
        let r = RationalDirection::new([2, 4]).unwrap();
        assert_eq!(r.integers(), &[1, 2]);
        use Boundary::*;
        assert_eq!(r.period_t(&[Wrap, Wrap]), 1);
        assert_eq!(r.period_t(&[Reflect, Wrap]), 2);
        assert_eq!(r.period_t(&[Wrap, Reflect]), 1);
        approx::assert_relative_eq!(r.closed_length(&[Reflect, Reflect]), 2.0 * 5f64.sqrt());
        assert!(RationalDirection::new([0, 1]).is_err());
    }

    #[test]
    fn simultaneous_3d_improves() {
        let d = Direction::<3>::golden();
        let ap = best_rational_approximations(&d, 5000).unwrap();
        assert!(ap.len() > 5);
        for w in ap.windows(2) {
            assert!(w[1].error < w[0].error && w[1].q > w[0].q);
        }
        // Dirichlet: some q <= Q has error <= Q^(-1/2).
        assert!(ap.last().unwrap().error <= (5000f64).powf(-0.5));
    }
}
