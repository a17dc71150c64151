//! Directions of the straight-line flow: validated user directions and the
//! built-in badly approximable families (docs/MATH.md section 1.7).

use crate::CubeError;
pub use ldc_core::geom::generalised_golden;
use nalgebra::SVector;

/// The `n`-th prime (0-based: `nth_prime(0) = 2`), by trial division.
fn nth_prime(n: usize) -> u64 {
    let mut count = 0;
    let mut p = 1u64;
    loop {
        p += 1;
        if (2..)
            .take_while(|q| q * q <= p)
            .all(|q| !p.is_multiple_of(q))
        {
            if count == n {
                return p;
            }
            count += 1;
        }
    }
}

/// A direction `a` of the unfolded line `y(t) = x0 + t a`: finite, every
/// component non-zero. Its length is irrelevant for the curve (arc length is
/// `|a| t`), only its ratios matter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Direction<const D: usize> {
    a: SVector<f64, D>,
}

/// Named built-in direction families (for the command line and reports).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DirectionFamily {
    /// Roberts' generalised golden direction `(1, phi^-1, ..., phi^-(d-1))`
    /// with `phi = phi_(d-1)` the root of `x^d = x + 1`.
    Golden,
    /// `(sqrt 2, sqrt 3, sqrt 5, ...)`: square roots of the first `d` primes.
    SqrtPrimes,
}

impl<const D: usize> Direction<D> {
    /// Validate a user direction: finite and non-zero components.
    pub fn new(a: SVector<f64, D>) -> Result<Self, CubeError> {
        if D == 0 {
            return Err(CubeError::Dimension {
                d: 0,
                max: usize::MAX,
            });
        }
        for (axis, &v) in a.iter().enumerate() {
            if !v.is_finite() {
                return Err(CubeError::NonFinite {
                    what: "direction",
                    axis,
                    value: v,
                });
            }
            if v == 0.0 {
                return Err(CubeError::ZeroComponent { axis });
            }
        }
        // Guard against overflow in |a|^2 and, for the smallest component,
        // against reciprocals (times to a wall) that overflow.
        let m = a.amax();
        let lo = a.iter().fold(f64::INFINITY, |l, v| l.min(v.abs()));
        if !(m * m * D as f64).is_finite() || m < 1e-150 || lo < 1e-150 {
            return Err(CubeError::Argument {
                what: "direction magnitude",
                value: if lo < 1e-150 { lo } else { m },
                valid: "components must lie between 1e-150 and 1e150 in absolute value",
            });
        }
        Ok(Direction { a })
    }

    /// Validate a direction given as a slice (length must be `D`).
    pub fn from_slice(a: &[f64]) -> Result<Self, CubeError> {
        if a.len() != D {
            return Err(CubeError::Length {
                what: "direction",
                got: a.len(),
                d: D,
            });
        }
        Self::new(SVector::from_column_slice(a))
    }

    /// A built-in family (any `D >= 1`).
    pub fn family(f: DirectionFamily) -> Self {
        let a = match f {
            DirectionFamily::Golden => {
                let inv = 1.0 / generalised_golden(D.saturating_sub(1));
                SVector::from_fn(|i, _| inv.powi(i as i32))
            }
            DirectionFamily::SqrtPrimes => SVector::from_fn(|i, _| (nth_prime(i) as f64).sqrt()),
        };
        Direction { a }
    }

    /// The generalised golden direction `(1, phi^-1, ..., phi^-(D-1))`,
    /// `phi = phi_(D-1)`, the positive root of `x^D = x + 1` (the default).
    /// In 2D the slope is `(sqrt5 - 1)/2`.
    pub fn golden() -> Self {
        Self::family(DirectionFamily::Golden)
    }

    /// `(sqrt 2, sqrt 3, sqrt 5, ...)`.
    pub fn sqrt_primes() -> Self {
        Self::family(DirectionFamily::SqrtPrimes)
    }

    /// The direction as given.
    pub fn vector(&self) -> &SVector<f64, D> {
        &self.a
    }

    /// The unit vector `a / |a|` (the velocity in arc-length parametrisation).
    pub fn unit(&self) -> SVector<f64, D> {
        self.a / self.a.norm()
    }
}

impl<const D: usize> Default for Direction<D> {
    /// The golden direction.
    fn default() -> Self {
        Self::golden()
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A subnormal component (found by the fuzzer: `--alpha
    /// 4.9e-324,14.2` made a polyline of NaN) is refused like a huge one;
    /// the documented range is 1e-150 to 1e150 for every component.
    #[test]
    fn every_component_is_in_range() {
        for a in [[4.9e-324, 14.2], [1e-151, 1.0], [2.2e-308, 5.6]] {
            assert!(
                matches!(
                    Direction::<2>::from_slice(&a),
                    Err(CubeError::Argument { .. })
                ),
                "{a:?}"
            );
        }
        assert!(Direction::<2>::from_slice(&[1e-150, 1.0]).is_ok());
    }

    #[test]
    fn golden_values_match_math_md() {
        assert_relative_eq!(
            generalised_golden(1),
            1.618_033_988_749_895,
            epsilon = 1e-15
        );
        assert_relative_eq!(
            generalised_golden(2),
            1.324_717_957_244_746,
            epsilon = 1e-15
        );
        assert_relative_eq!(
            generalised_golden(3),
            1.220_744_084_605_759_5,
            epsilon = 1e-15
        );
        let d3 = Direction::<3>::golden();
        assert_relative_eq!(d3.vector()[1], 0.754_877_666_2, epsilon = 1e-10);
        assert_relative_eq!(d3.vector()[2], 0.569_840_291_0, epsilon = 1e-10);
        let d2 = Direction::<2>::golden();
        assert_relative_eq!(d2.vector()[1], (5f64.sqrt() - 1.0) / 2.0, epsilon = 1e-15);
        for k in 1..40 {
            let x = generalised_golden(k);
            assert_relative_eq!(x.powi(k as i32 + 1), x + 1.0, epsilon = 1e-13);
        }
    }

    #[test]
    fn validation() {
        assert_eq!(
            Direction::<2>::from_slice(&[1.0, 0.0]),
            Err(CubeError::ZeroComponent { axis: 1 })
        );
        assert!(matches!(
            Direction::<2>::from_slice(&[f64::NAN, 1.0]),
            Err(CubeError::NonFinite { axis: 0, .. })
        ));
        assert!(matches!(
            Direction::<3>::from_slice(&[1.0, 1.0]),
            Err(CubeError::Length { got: 2, d: 3, .. })
        ));
        assert_eq!(nth_prime(11), 37);
        assert_relative_eq!(Direction::<4>::sqrt_primes().vector()[3], 7f64.sqrt());
    }
}
