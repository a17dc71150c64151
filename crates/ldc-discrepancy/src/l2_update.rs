//! Adding one point to a value of the L2 family in `O(n d)`: scipy's
//! `discrepancy(..., iterative=True)` and `update_discrepancy`, for every
//! kind (scipy has the centered discrepancy only).
//!
//! With the closed form of docs/MATH.md section 2.2,
//! `D^2(n) = C - (c/n) S1 + S2 / n^2` (`S1 = sum_i P(x_i)`,
//! `S2 = sum_ij Q(x_i, x_j)`, `P`, `Q` the products over the coordinates of
//! `p`, `q`), the *iterative* value of `n` points is the same sums divided
//! as if there were `m = n + 1` points,
//!
//! ```text
//! D'^2 = C - (c/m) S1 + S2 / m^2,
//! ```
//!
//! and adding the point `y` gives the value of the `m` points exactly:
//!
//! ```text
//! D^2(m) = D'^2 - (c/m) P(y) + (2 sum_i Q(x_i, y) + Q(y, y)) / m^2.
//! ```

use crate::l2::{l2_discrepancy, L2Discrepancy, L2Kind};
use crate::{DiscrepancyError, PointSet};
use ldc_core::sum::DdSum;
use ldc_core::{two_sum, Dd, Par};

/// `C` and `c` of docs/MATH.md section 2.2, in double-double.
fn constants(kind: L2Kind, d: usize) -> (Dd, Dd) {
    let pow = |x: Dd| (0..d).fold(Dd::ONE, |r, _| r * x);
    let ratio = |a: f64, b: f64| Dd::from(a) / Dd::from(b);
    match kind {
        L2Kind::L2Star => (pow(ratio(1.0, 3.0)), Dd::from(2.0f64.powi(1 - d as i32))),
        L2Kind::Centered => (pow(ratio(13.0, 12.0)), Dd::from(2.0)),
        L2Kind::WrapAround => (-pow(ratio(4.0, 3.0)), Dd::ZERO),
        L2Kind::Mixture => (pow(ratio(19.0, 12.0)), Dd::from(2.0)),
    }
}

/// `|x - 1/2|` exactly.
fn dist_half(x: f64) -> Dd {
    let (s, e) = two_sum(x, -0.5);
    Dd::new(s, e).abs()
}

/// `P(x) = prod_k p(x_k)` in double-double (docs/MATH.md section 2.2).
fn single(kind: L2Kind, x: &[f64]) -> Dd {
    x.iter().fold(Dd::ONE, |prod, &v| {
        prod * match kind {
            L2Kind::L2Star => Dd::ONE - Dd::mul_f64(v, v),
            L2Kind::Centered => {
                let z = dist_half(v);
                Dd::ONE + (z - z * z).scale(0.5)
            }
            L2Kind::WrapAround => Dd::ZERO,
            L2Kind::Mixture => {
                let z = dist_half(v);
                Dd::from(5.0) / Dd::from(3.0) - (z + z * z).scale(0.25)
            }
        }
    })
}

/// `Q(x, y) = prod_k q(x_k, y_k)` in `f64` (every factor is positive: no
/// cancellation inside the product).
fn pair(kind: L2Kind, x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).fold(1.0, |prod, (&a, &b)| {
        let u = (a - b).abs();
        let (za, zb) = ((a - 0.5).abs(), (b - 0.5).abs());
        prod * match kind {
            L2Kind::L2Star => 1.0 - a.max(b),
            L2Kind::Centered => 1.0 + 0.5 * za + 0.5 * zb - 0.5 * u,
            L2Kind::WrapAround => 1.5 - u * (1.0 - u),
            L2Kind::Mixture => 15.0 / 8.0 - 0.25 * za - 0.25 * zb - 0.75 * u + 0.5 * u * u,
        }
    })
}

/// `Q(y, y)` in double-double (the diagonal is of the same order as the
/// result's cancellation).
fn diagonal(kind: L2Kind, y: &[f64]) -> Dd {
    y.iter().fold(Dd::ONE, |prod, &v| {
        prod * match kind {
            L2Kind::L2Star => Dd::ONE - Dd::from(v),
            L2Kind::Centered => Dd::ONE + dist_half(v),
            L2Kind::WrapAround => Dd::from(1.5),
            L2Kind::Mixture => Dd::from(15.0 / 8.0) - dist_half(v).scale(0.5),
        }
    })
}

/// The value of `points` computed as if there were `n + 1` of them
/// (scipy's `discrepancy(..., iterative=True)`): the starting value of
/// [`l2_update`]. Not a discrepancy itself (it may even be negative).
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::l2_update::{l2_iterative, l2_update};
/// use ldc_discrepancy::{l2_discrepancy, L2Kind, PointSet};
/// let p = PointSet::new(vec![0.1, 0.7, 0.4, 0.2], 2).unwrap();
/// let start = l2_iterative(&p, L2Kind::Mixture, Par::Seq).unwrap();
/// let added = l2_update(&[0.9, 0.5], &p, start).unwrap();
/// let all = PointSet::new(vec![0.1, 0.7, 0.4, 0.2, 0.9, 0.5], 2).unwrap();
/// let want = l2_discrepancy(&all, L2Kind::Mixture, Par::Seq).unwrap();
/// assert!((added.squared() - want.squared()).abs() < 1e-15);
/// ```
pub fn l2_iterative(
    points: &PointSet,
    kind: L2Kind,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    let full = l2_discrepancy(points, kind, par)?;
    let (c, a) = constants(kind, points.d());
    let mut s1 = DdSum::new();
    for p in points.iter() {
        s1.add_dd(single(kind, p));
    }
    let s1 = s1.value();
    let n = Dd::from(points.n() as f64);
    let m = n + Dd::ONE;
    // S2 / n^2 from D^2(n), then divided by m^2 instead.
    let pairs_n2 = full.squared_dd - c + a * s1 / n;
    let squared_dd = c - a * s1 / m + pairs_n2 * (n * n) / (m * m);
    Ok(L2Discrepancy { kind, squared_dd })
}

/// Check that `x_new` can join `points`: `d` finite coordinates in `[0, 1]`
/// (reported as point `n`, its index in the extended set).
fn check_new(x_new: &[f64], points: &PointSet) -> Result<(), DiscrepancyError> {
    let (n, d) = (points.n(), points.d());
    if x_new.len() != d {
        return Err(DiscrepancyError::DimensionMismatch {
            point: n,
            expected: d,
            found: x_new.len(),
        });
    }
    for (coord, &value) in x_new.iter().enumerate() {
        if !value.is_finite() {
            return Err(DiscrepancyError::NonFinite {
                point: n,
                coord,
                value,
            });
        }
        if !(0.0..=1.0).contains(&value) {
            return Err(DiscrepancyError::OutsideCube {
                point: n,
                coord,
                value,
            });
        }
    }
    Ok(())
}

/// The value of `points` plus `x_new` from the iterative value `initial` of
/// `points` ([`l2_iterative`], or a previous update's result turned
/// iterative by the caller): scipy's `update_discrepancy` for every kind, in
/// `O(n d)`. `initial.kind` selects the kind.
pub fn l2_update(
    x_new: &[f64],
    points: &PointSet,
    initial: L2Discrepancy,
) -> Result<L2Discrepancy, DiscrepancyError> {
    check_new(x_new, points)?;
    let kind = initial.kind;
    let (_, a) = constants(kind, points.d());
    let m = Dd::from((points.n() + 1) as f64);
    let mut cross = DdSum::new();
    for p in points.iter() {
        cross.add(pair(kind, p, x_new));
    }
    let pairs = cross.value().scale(2.0) + diagonal(kind, x_new);
    let squared_dd = initial.squared_dd - a * single(kind, x_new) / m + pairs / (m * m);
    Ok(L2Discrepancy { kind, squared_dd })
}

#[cfg(test)]
mod tests {
    use super::*;

    const KINDS: [L2Kind; 4] = [
        L2Kind::L2Star,
        L2Kind::Centered,
        L2Kind::WrapAround,
        L2Kind::Mixture,
    ];

    /// A deterministic pseudo-random sample (a Weyl sequence per coordinate).
    fn sample(n: usize, d: usize, seed: f64) -> Vec<f64> {
        (0..n * d)
            .map(|i| {
                ((i as f64 + seed) * 0.618_033_988_749_894_9 * (1.0 + 0.1 * (i % d) as f64)).fract()
            })
            .collect()
    }

    #[test]
    fn update_equals_the_value_of_the_extended_set() {
        for kind in KINDS {
            for d in [1, 2, 3, 5] {
                let n = 40;
                let all = sample(n + 1, d, 0.3);
                let p = PointSet::from_slice(&all[..n * d], d).unwrap();
                let start = l2_iterative(&p, kind, Par::Seq).unwrap();
                let got = l2_update(&all[n * d..], &p, start).unwrap().squared();
                let q = PointSet::from_slice(&all, d).unwrap();
                let want = l2_discrepancy(&q, kind, Par::Seq).unwrap().squared();
                assert!(
                    (got - want).abs() <= 1e-13 * want.abs(),
                    "{kind:?} d={d}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn iterative_of_one_point_by_hand() {
        // One point at the centre of the square, divided as if n = 2:
        // L2-star 1/9 - (1/2)(3/4)^2 / 2 + (1/4) / 4.
        let p = PointSet::new(vec![0.5, 0.5], 2).unwrap();
        let t = l2_iterative(&p, L2Kind::L2Star, Par::Seq).unwrap();
        let want = 1.0 / 9.0 - 0.5 * 0.5625 / 2.0 + 0.25 / 4.0;
        assert!((t.squared() - want).abs() < 1e-16);
    }

    #[test]
    fn a_bad_new_point_is_a_typed_error() {
        let p = PointSet::new(vec![0.1, 0.2, 0.3, 0.4], 2).unwrap();
        let start = l2_iterative(&p, L2Kind::Centered, Par::Seq).unwrap();
        let e = l2_update(&[0.5], &p, start).unwrap_err();
        assert!(matches!(
            e,
            DiscrepancyError::DimensionMismatch {
                point: 2,
                expected: 2,
                found: 1
            }
        ));
        let e = l2_update(&[0.5, 1.5], &p, start).unwrap_err();
        assert!(matches!(
            e,
            DiscrepancyError::OutsideCube {
                point: 2,
                coord: 1,
                ..
            }
        ));
        let e = l2_update(&[f64::NAN, 0.5], &p, start).unwrap_err();
        assert!(matches!(
            e,
            DiscrepancyError::NonFinite {
                point: 2,
                coord: 0,
                ..
            }
        ));
    }
}
