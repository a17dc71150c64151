//! Every prefix at once (docs/qmc.md section 4): `D^2(x_1..x_k)` for every
//! `k`, in one `O(n^2 d)` pass for any point set, and in `O(n d)` for a
//! Kronecker sequence or a rank-1 lattice under a shift-invariant kernel,
//! whose pair terms depend on `|a - b|` only (the Toeplitz structure
//! `x_a - x_b = {(a - b) alpha}`).
//!
//! Both sum exactly ([`ExactSum`]): the value of each prefix is the value
//! [`l2_evaluate`] with [`L2Method::Exact`] gives for the first `k` points.

use super::partial::{pair_value, Prepped};
use super::*;
use ldc_core::exact::ExactSum;
use ldc_core::two_prod;

/// Rows per batch of the general prefix pass (computed in parallel, then
/// added to the running sums in order).
const BATCH: usize = 256;

/// `D^2` of the first `k` points for `k = 1..=n` (`O(n^2 d)`, rows in
/// parallel on `par`).
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{l2_evaluate, l2_prefix, L2Kind, L2Method, PointSet, Weights};
/// let p = PointSet::new(vec![0.1, 0.7, 0.4, 0.2, 0.9, 0.5], 2).unwrap();
/// let all = l2_prefix(&p, L2Kind::Centered, &Weights::Classical, Par::Seq).unwrap();
/// let first2 = PointSet::new(vec![0.1, 0.7, 0.4, 0.2], 2).unwrap();
/// let want = l2_evaluate(&first2, L2Kind::Centered, &Weights::Classical, L2Method::Exact, Par::Seq).unwrap();
/// assert_eq!(all[1], want.squared_dd);
/// ```
pub fn l2_prefix(
    points: &PointSet,
    kind: L2Kind,
    weights: &Weights,
    par: Par,
) -> Result<Vec<Dd>, DiscrepancyError> {
    let spec = Spec::new(kind, weights, points.d())?;
    par.install(|| {
        let p = par.is_parallel();
        by_kind!(kind, prefix_with(points, &spec, p))
    })
    .map_err(DiscrepancyError::from)
}

fn prefix_with<P: PairFactor>(points: &PointSet, spec: &Spec, parallel: bool) -> Vec<Dd> {
    let pr = Prepped::new::<P>(points, spec);
    let n = points.n();
    // row i: 2 sum_{j < i} Q(x_i, x_j) + Q(x_i, x_i), exactly
    let row = |i: usize| -> ExactSum {
        let mut s = ExactSum::new();
        let mut buf = vec![0.0; 2 * spec.d + 1];
        let a = pr.point(i);
        for j in 0..i {
            s.add(2.0 * pair_value::<P>(&pr, a, pr.point(j), &mut buf));
        }
        s.add_dd(spec.diag(points.point(i)));
        s
    };
    let (mut single, mut pairs) = (ExactSum::new(), ExactSum::new());
    let mut out = Vec::with_capacity(n);
    let mut start = 0;
    while start < n {
        let end = (start + BATCH).min(n);
        let rows: Vec<ExactSum> =
            ldc_core::par::map_range(parallel, end - start, |i| row(start + i));
        for (i, r) in (start..end).zip(rows) {
            single.add_dd(spec.single(points.point(i)));
            pairs.merge(&r);
            out.push(spec.finish(i + 1, single.value(), pairs.value()));
        }
        start = end;
    }
    out
}

/// `{m a}` for an integer `m >= 0`, with `m a` formed exactly (a double and
/// its rounding error) before the fractional part is taken.
fn frac_mul(m: usize, a: f64) -> f64 {
    let (p, e) = two_prod(m as f64, a);
    let f = (p - p.floor()) + e;
    f - f.floor()
}

/// `D^2` of the first `k` points of the Kronecker sequence
/// `x_a = {s + a alpha}`, `a = 0, 1, ...` (`alpha` one value per coordinate;
/// `alpha = z / N` gives the rank-1 lattice of generating vector `z`), for
/// `k = 1..=n`, in `O(n d)`. Only for the shift-invariant kernels
/// (wrap-around and periodic, [`L2Kind::shift_invariant`]): then the value
/// does not depend on the shift `s` at all, and none is taken.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{kronecker_prefix, l2_prefix, L2Kind, PointSet, Weights};
/// let alpha = [0.6180339887498949, 0.41421356237309503];
/// let k = kronecker_prefix(&alpha, 50, L2Kind::Periodic(2), &Weights::Classical).unwrap();
/// let pts: Vec<f64> = (0..50).flat_map(|a| alpha.map(|g| (0.25 + a as f64 * g).fract())).collect();
/// let p = PointSet::new(pts, 2).unwrap();
/// let direct = l2_prefix(&p, L2Kind::Periodic(2), &Weights::Classical, Par::Seq).unwrap();
/// assert!((k[49].to_f64() - direct[49].to_f64()).abs() < 1e-13);
/// ```
pub fn kronecker_prefix(
    alpha: &[f64],
    n: usize,
    kind: L2Kind,
    weights: &Weights,
) -> Result<Vec<Dd>, DiscrepancyError> {
    if !kind.shift_invariant() {
        return Err(DiscrepancyError::InvalidParameter {
            name: "method",
            value: kind.scipy_name().to_string(),
            valid: "the O(n d) Kronecker/lattice prefix needs a shift-invariant kernel: \"WD\" or \"periodic\" (other kernels: l2_prefix of the points, O(n^2 d))",
        });
    }
    if n == 0 {
        return Err(DiscrepancyError::Empty);
    }
    if alpha.is_empty() {
        return Err(DiscrepancyError::ZeroDimension);
    }
    if let Some((coord, &value)) = alpha.iter().enumerate().find(|(_, a)| !a.is_finite()) {
        return Err(DiscrepancyError::NonFinite {
            point: 0,
            coord,
            value,
        });
    }
    let spec = Spec::new(kind, weights, alpha.len())?;
    Ok(by_kind!(kind, kronecker_with(alpha, n, &spec)))
}

fn kronecker_with<P: PairFactor>(alpha: &[f64], n: usize, spec: &Spec) -> Vec<Dd> {
    let d = alpha.len();
    let coef: Vec<[f64; 2]> = spec.beta.iter().map(|&b| P::coef(spec.one, b)).collect();
    let origin: Vec<[f64; 2]> = spec
        .beta
        .iter()
        .map(|&b| P::prep(0.0, spec.one, b))
        .collect();
    let pr = Prepped {
        d,
        v: origin.clone(),
        coef,
        order: spec.order.as_deref(),
    };
    // P and Q(x, x) do not depend on x for these kernels
    let zero = vec![0.0; d];
    let (p1, diag) = (spec.single(&zero), spec.diag(&zero));
    let mut buf = vec![0.0; 2 * d + 1];
    let mut t = vec![[0.0; 2]; d];
    // ring = 2 sum_{m=1}^{k-1} K(t_m): what point k - 1 adds with the earlier ones
    let (mut single, mut pairs, mut ring) = (ExactSum::new(), ExactSum::new(), ExactSum::new());
    let mut out = Vec::with_capacity(n);
    for k in 1..=n {
        single.add_dd(p1);
        pairs.add_dd(diag);
        pairs.merge(&ring);
        out.push(spec.finish(k, single.value(), pairs.value()));
        for (tk, (&a, &b)) in t.iter_mut().zip(alpha.iter().zip(&spec.beta)) {
            *tk = P::prep(frac_mul(k, a), spec.one, b);
        }
        ring.add(2.0 * pair_value::<P>(&pr, &origin, &t, &mut buf));
    }
    out
}
