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
//!
//! (`c = 2` in the form of docs/qmc.md eq. (1).) Where `P` does not depend
//! on the point (wrap-around, periodic) the single sum `n P` is part of the
//! constant, as in scipy's WD: `D'^2 = (C - 2 P) + S2 / m^2`, and the update
//! has no single term.

use crate::l2::{
    by_kind, l2_evaluate, pair_value, CenteredF, L2Discrepancy, L2Kind, L2Method, MixtureF,
    PairFactor, PeriodicF, Prepped, Spec, StarF, SymmetricF, UnanchoredF, Weights, WrapF,
};
use crate::{DiscrepancyError, PointSet};
use ldc_core::sum::DdSum;
use ldc_core::{Dd, Par};

/// `P` of the kernels whose single term does not depend on the point
/// (wrap-around, periodic), `None` for the others.
fn constant_single(spec: &Spec) -> Option<Dd> {
    spec.kind
        .shift_invariant()
        .then(|| spec.single(&vec![0.0; spec.d]))
}

/// `S1 = sum_i P(x_i)` in double-double.
fn single_sum(spec: &Spec, points: &PointSet) -> Dd {
    let mut s1 = DdSum::new();
    for p in points.iter() {
        s1.add_dd(spec.single(p));
    }
    s1.value()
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
    l2_iterative_weighted(points, kind, &Weights::Classical, par)
}

/// [`l2_iterative`] with coordinate weights (docs/qmc.md eq. (1)).
pub fn l2_iterative_weighted(
    points: &PointSet,
    kind: L2Kind,
    weights: &Weights,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    let spec = Spec::new(kind, weights, points.d())?;
    let full = l2_evaluate(points, kind, weights, L2Method::Auto, par)?;
    let (c, s1) = match constant_single(&spec) {
        // scipy's convention for WD: the constant single term is folded
        // into C (then the iterative value is C' + S2 / m^2)
        Some(p) => (spec.constant() - p.scale(2.0), Dd::ZERO),
        None => (spec.constant(), single_sum(&spec, points).scale(2.0)),
    };
    let n = Dd::from(points.n() as f64);
    let m = n + Dd::ONE;
    // S2 / n^2 from D^2(n), then divided by m^2 instead.
    let pairs_n2 = full.squared_dd - c + s1 / n;
    let squared_dd = c - s1 / m + pairs_n2 * (n * n) / (m * m);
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
    l2_update_weighted(x_new, points, initial, &Weights::Classical)
}

/// [`l2_update`] with coordinate weights (the weights `initial` was
/// computed with).
pub fn l2_update_weighted(
    x_new: &[f64],
    points: &PointSet,
    initial: L2Discrepancy,
    weights: &Weights,
) -> Result<L2Discrepancy, DiscrepancyError> {
    check_new(x_new, points)?;
    let kind = initial.kind;
    let spec = Spec::new(kind, weights, points.d())?;
    let y = PointSet::from_slice(x_new, points.d())?;
    let cross = by_kind!(kind, cross_sum(&spec, points, &y));
    let m = Dd::from((points.n() + 1) as f64);
    let pairs = cross.scale(2.0) + spec.diag(x_new);
    let single = match constant_single(&spec) {
        Some(_) => Dd::ZERO, // folded into the constant ([`l2_iterative`])
        None => spec.single(x_new).scale(2.0) / m,
    };
    let squared_dd = initial.squared_dd - single + pairs / (m * m);
    Ok(L2Discrepancy { kind, squared_dd })
}

/// `sum_i Q(x_i, y)` for the one point `y`, compensated.
fn cross_sum<P: PairFactor>(spec: &Spec, points: &PointSet, y: &PointSet) -> Dd {
    let pr = Prepped::new::<P>(points, spec);
    let py = Prepped::new::<P>(y, spec);
    let mut buf = vec![0.0; 2 * spec.d + 1];
    let mut s = DdSum::new();
    for i in 0..pr.len() {
        s.add(pair_value::<P>(&pr, pr.point(i), py.point(0), &mut buf));
    }
    s.value()
}

/// The value after exchanging coordinate `k` of points `i` and `j`
/// (the move of a Latin-hypercube optimiser: the design stays a Latin
/// hypercube), from the value `current` of `points`, in `O(n d)`: only the
/// rows `i` and `j` of the double sum and their single terms change.
/// `points` is the set before the exchange.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::l2_update::l2_swap_update;
/// use ldc_discrepancy::{l2_discrepancy, L2Kind, PointSet, Weights};
/// let p = PointSet::new(vec![0.1, 0.7, 0.4, 0.2, 0.9, 0.5], 2).unwrap();
/// let now = l2_discrepancy(&p, L2Kind::Centered, Par::Seq).unwrap();
/// let after = l2_swap_update(&p, 0, 2, 1, now, &Weights::Classical).unwrap();
/// let q = PointSet::new(vec![0.1, 0.5, 0.4, 0.2, 0.9, 0.7], 2).unwrap();
/// let want = l2_discrepancy(&q, L2Kind::Centered, Par::Seq).unwrap();
/// assert!((after.squared() - want.squared()).abs() < 1e-15);
/// ```
pub fn l2_swap_update(
    points: &PointSet,
    i: usize,
    j: usize,
    k: usize,
    current: L2Discrepancy,
    weights: &Weights,
) -> Result<L2Discrepancy, DiscrepancyError> {
    let (n, d) = (points.n(), points.d());
    for (name, v, bound) in [("i", i, n), ("j", j, n), ("k", k, d)] {
        if v >= bound {
            return Err(DiscrepancyError::InvalidParameter {
                name,
                value: v.to_string(),
                valid: "i and j below the number of points, k below the dimension",
            });
        }
    }
    if i == j {
        return Ok(current);
    }
    let kind = current.kind;
    let spec = Spec::new(kind, weights, d)?;
    let delta = by_kind!(kind, swap_delta(&spec, points, i, j, k));
    let nn = Dd::from(n as f64);
    let squared_dd = current.squared_dd - delta.0.scale(2.0) / nn + delta.1 / (nn * nn);
    Ok(L2Discrepancy { kind, squared_dd })
}

/// The changes `(dS1, dS2)` of exchanging coordinate `k` of points `i`, `j`.
fn swap_delta<P: PairFactor>(
    spec: &Spec,
    points: &PointSet,
    i: usize,
    j: usize,
    k: usize,
) -> (Dd, Dd) {
    let pr = Prepped::new::<P>(points, spec);
    let mut buf = vec![0.0; 2 * spec.d + 1];
    swap_delta_prepped::<P>(spec, &pr, points.data(), (i, j, k), &mut buf)
}

/// Options of [`l2_optimize_swaps`] (scipy's `random-cd` defaults).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SwapSearch {
    /// Stop after this many exchanges in a row that did not lower the value.
    pub n_nochange: usize,
    /// Stop after this many exchanges tried.
    pub n_iters: usize,
    /// Seed of the exchanges drawn.
    pub seed: u64,
}

impl Default for SwapSearch {
    fn default() -> Self {
        SwapSearch {
            n_nochange: 100,
            n_iters: 10_000,
            seed: 0,
        }
    }
}

/// scipy's `optimization="random-cd"` for every kernel and weights: draw
/// a coordinate `k` and two points `i`, `j`, keep the exchange of their
/// coordinate `k` when it lowers the value (scored as [`l2_swap_update`],
/// `O(n d)`, the operands prepared once), until `n_nochange` exchanges in a
/// row did not help or `n_iters` were tried. `data` (row-major, `d`
/// columns) is optimised in place; returns its final value.
pub fn l2_optimize_swaps(
    data: &mut [f64],
    d: usize,
    kind: L2Kind,
    weights: &Weights,
    search: SwapSearch,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    let points = PointSet::from_slice(data, d)?;
    let spec = Spec::new(kind, weights, d)?;
    let start = l2_evaluate(&points, kind, weights, L2Method::Auto, par)?;
    if points.n() < 2 {
        return Ok(start);
    }
    let pr = Prepped::new_dispatch(&points, &spec);
    drop(points);
    Ok(by_kind!(
        kind,
        optimize_with(data, &spec, pr, start, search)
    ))
}

fn optimize_with<P: PairFactor>(
    data: &mut [f64],
    spec: &Spec,
    mut pr: Prepped,
    mut best: L2Discrepancy,
    search: SwapSearch,
) -> L2Discrepancy {
    let d = spec.d;
    let n = data.len() / d;
    let nn = Dd::from(n as f64);
    let mut s = search.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut draw = |m: usize| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        ((s >> 11) % m as u64) as usize
    };
    let mut buf = vec![0.0; 2 * d + 1];
    let (mut nochange, mut iters) = (0, 0);
    while nochange < search.n_nochange && iters < search.n_iters {
        iters += 1;
        let (k, i, j) = (draw(d), draw(n), draw(n));
        if i == j {
            nochange += 1;
            continue;
        }
        let (d1, d2) = swap_delta_prepped::<P>(spec, &pr, data, (i, j, k), &mut buf);
        let value = best.squared_dd - d1.scale(2.0) / nn + d2 / (nn * nn);
        if value.to_f64() < best.squared_dd.to_f64() {
            data.swap(i * d + k, j * d + k);
            pr.v.swap(i * d + k, j * d + k);
            best.squared_dd = value;
            nochange = 0;
        } else {
            nochange += 1;
        }
    }
    best
}

/// [`swap_delta`] on prepared operands: exchanging coordinate `k` swaps
/// the prepared entries of that coordinate (the preparation is per
/// coordinate).
fn swap_delta_prepped<P: PairFactor>(
    spec: &Spec,
    pr: &Prepped,
    data: &[f64],
    (i, j, k): (usize, usize, usize),
    buf: &mut [f64],
) -> (Dd, Dd) {
    let d = spec.d;
    let (xi, xj) = (&data[i * d..(i + 1) * d], &data[j * d..(j + 1) * d]);
    let (mut yi, mut yj) = (xi.to_vec(), xj.to_vec());
    yi[k] = xj[k];
    yj[k] = xi[k];
    let (pi, pj) = (pr.point(i), pr.point(j));
    let (mut qi, mut qj) = (pi.to_vec(), pj.to_vec());
    qi[k] = pj[k];
    qj[k] = pi[k];
    let mut rows = DdSum::new();
    if pr.order.is_none() {
        // product form: Q = A f_k with A the factors of the other
        // coordinates, shared by the old and the new point
        let w = pr.coef[k];
        let fk = |a: &[f64; 2], b: &[f64; 2]| P::f::<false>(w, a[0], a[1], b[0], b[1]);
        let rest = |a: &[[f64; 2]], b: &[[f64; 2]]| {
            let mut q = 1.0;
            for (m, ((w, x), y)) in pr.coef.iter().zip(a).zip(b).enumerate() {
                if m != k {
                    q *= P::f::<false>(*w, x[0], x[1], y[0], y[1]);
                }
            }
            q
        };
        for l in (0..pr.len()).filter(|&l| l != i && l != j) {
            let x = pr.point(l);
            rows.add(rest(pi, x) * (fk(&qi[k], &x[k]) - fk(&pi[k], &x[k])));
            rows.add(rest(pj, x) * (fk(&qj[k], &x[k]) - fk(&pj[k], &x[k])));
        }
    } else {
        for l in (0..pr.len()).filter(|&l| l != i && l != j) {
            let x = pr.point(l);
            let a = pair_value::<P>(pr, &qi, x, buf) - pair_value::<P>(pr, pi, x, buf);
            let b = pair_value::<P>(pr, &qj, x, buf) - pair_value::<P>(pr, pj, x, buf);
            rows.add(a);
            rows.add(b);
        }
    }
    let cross = pair_value::<P>(pr, &qi, &qj, buf) - pair_value::<P>(pr, pi, pj, buf);
    let diag = spec.diag(&yi) + spec.diag(&yj) - spec.diag(xi) - spec.diag(xj);
    let d2 = (rows.value() + Dd::from(cross)).scale(2.0) + diag;
    let d1 = spec.single(&yi) + spec.single(&yj) - spec.single(xi) - spec.single(xj);
    (d1, d2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::l2::l2_discrepancy;

    const KINDS: [L2Kind; 9] = [
        L2Kind::L2Star,
        L2Kind::Centered,
        L2Kind::WrapAround,
        L2Kind::Mixture,
        L2Kind::Unanchored,
        L2Kind::Symmetric,
        L2Kind::Periodic(2),
        L2Kind::Periodic(4),
        L2Kind::Periodic(6),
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
