//! The double sum of a classical L2-star, centered, wrap-around or mixture
//! discrepancy in `d <= 4` by the orthant expansion (docs/qmc.md section
//! 8): `O(n log^(d-1) n)` instead of `O(n^2 d)`.
//!
//! Each coordinate's pair factor is `q(x, x') = P(x, x') + [x' < x] R(x, x')`
//! with `P` the polynomial of the side `x' >= x` and
//! `R = -2 c (x - x')`, which vanishes at `x' = x`. The product over the
//! coordinates is the sum over the subsets `S` of coordinates of
//! `prod_{k not in S} P_k prod_{k in S} [x'_k < x_k] R_k`, and summed over
//! the partners `x'` each subset's term is a dominance sum over `S` of the
//! monomials of `x'` times coefficients of `x`.

use super::dominance::{add_to, dominance, Orders};
use super::*;
use ldc_core::exact::ExactSum;

/// Whether a point's tables hold partner monomials or coefficients.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    Value,
    Coef,
}

/// One point's Kronecker product over its coordinates (coordinate 0
/// varies slowest) for the subset `mask`: per coordinate outside `mask`
/// the basis `e_p(x)` (`Value`) or the coefficients `A_p(x, -1)` (`Coef`),
/// inside `1, x` or `-2 c x, 2 c`, into `out` (room for all entries).
/// Returns the number of entries.
fn kron<F: SweepFactor<M>, const M: usize>(
    x: &[f64],
    mask: usize,
    side: Side,
    out: &mut [Dd],
) -> usize {
    out[0] = Dd::ONE;
    let mut len = 1;
    for (k, &xk) in x.iter().enumerate() {
        let mut t = [Dd::ZERO; 4];
        let m = match (mask >> k & 1 == 1, side) {
            (true, Side::Value) => {
                t[..2].copy_from_slice(&[Dd::ONE, Dd::from(xk)]);
                2
            }
            (true, Side::Coef) => {
                let c = 2.0 * F::SLOPE;
                t[..2].copy_from_slice(&[Dd::mul_f64(-c, xk), Dd::from(c)]);
                2
            }
            (false, Side::Value) => {
                t[..M].copy_from_slice(&F::basis(xk));
                M
            }
            (false, Side::Coef) => {
                t[..M].copy_from_slice(&F::coeffs(xk, -1.0));
                M
            }
        };
        // in place, from the end: entry a*m + b = old a times t[b]
        for a in (0..len).rev() {
            let v = out[a];
            for b in (0..m).rev() {
                out[a * m + b] = v * t[b];
            }
        }
        len *= m;
    }
    len
}

/// `sum_ij q(x_i, x_j)` over all ordered pairs (the diagonal included).
pub(super) fn orthant_sum<F: SweepFactor<M>, const M: usize>(
    points: &PointSet,
    parallel: bool,
) -> Dd {
    let orders = Orders::new(points, parallel);
    // One job per subset, the largest (the most work) first.
    let mut masks: Vec<usize> = (0..1usize << points.d()).collect();
    masks.sort_by_key(|&m| (std::cmp::Reverse(m.count_ones()), m));
    let job = |&mask: &usize| orthant_job::<F, M>(&orders, mask, parallel);
    let parts: Vec<ExactSum> = ldc_core::par::map_range(parallel, masks.len(), |i| job(&masks[i]));
    let mut total = ExactSum::new();
    for p in &parts {
        total.merge(p);
    }
    total.value()
}

/// `C . A` in double-double for fixed-point `A`.
fn dot(c: &[Dd], a: &[i128]) -> Dd {
    let mut s = DdSum::new();
    for (&c, &a) in c.iter().zip(a) {
        s.add_dd(c * from_fix(a));
    }
    s.value()
}

/// Positions per chunk of the parallel passes.
const CHUNK: usize = 1 << 14;

/// Memory for the values and sums of one dominance pass (in the unit
/// tests little, so that small sets take several passes).
#[cfg(not(test))]
const PASS_BYTES: usize = 4 << 30;
#[cfg(test)]
const PASS_BYTES: usize = 1 << 16;

/// `f` over the chunks of `0..n`, in parallel if asked, in chunk order.
fn chunked<T: Send>(
    n: usize,
    parallel: bool,
    f: impl Fn(std::ops::Range<usize>) -> T + Sync,
) -> Vec<T> {
    let range = |c: usize| c * CHUNK..((c + 1) * CHUNK).min(n);
    ldc_core::par::map_range(parallel, n.div_ceil(CHUNK), |c| f(range(c)))
}

/// The subset `mask`'s term: `sum_i C(x_i) . sum_{j below i in mask} V(x_j)`.
fn orthant_job<F: SweepFactor<M>, const M: usize>(
    orders: &Orders,
    mask: usize,
    parallel: bool,
) -> ExactSum {
    let (n, d) = (orders.n(), orders.d());
    let dims: Vec<usize> = (0..d).filter(|k| mask >> k & 1 == 1).collect();
    let first = dims.first().copied().unwrap_or(0);
    let size = M.pow((d - dims.len()) as u32) << dims.len();
    // the monomials of the point at `pos` (in the order of `first`), added
    // to `out` (`buf`: room for the Kronecker product)
    let add_value = |pos: usize, out: &mut [i128], buf: &mut [Dd]| {
        kron::<F, M>(orders.row(first, pos), mask, Side::Value, buf);
        for (o, x) in out.iter_mut().zip(buf.iter()) {
            *o += dd_fix(*x);
        }
    };
    // its coefficients `lanes` dotted with the sums `a` of those lanes
    let coef_dot = |pos: usize, lanes: std::ops::Range<usize>, a: &[i128], buf: &mut [Dd]| {
        kron::<F, M>(orders.row(first, pos), mask, Side::Coef, buf);
        dot(&buf[lanes], a)
    };
    let buf = || vec![Dd::ZERO; size];
    let sum_of = |terms: Vec<ExactSum>| {
        terms.iter().fold(ExactSum::new(), |mut s, t| {
            s.merge(t);
            s
        })
    };
    // the integer sums of the monomials over each chunk
    let chunk_totals = || {
        chunked(n, parallel, |r| {
            let (mut t, mut b) = (vec![0i128; size], buf());
            r.for_each(|pos| add_value(pos, &mut t, &mut b));
            t
        })
    };
    match dims.len() {
        0 => {
            let mut tot = vec![0i128; size];
            for t in chunk_totals() {
                add_to(&mut tot, &t);
            }
            sum_of(chunked(n, parallel, |r| {
                let (mut s, mut b) = (ExactSum::new(), buf());
                r.for_each(|pos| s.add_dd(coef_dot(pos, 0..size, &tot, &mut b)));
                s
            }))
        }
        1 => {
            // a running sum in sorted order, each chunk from its offset
            let mut offsets = vec![vec![0i128; size]];
            for t in chunk_totals() {
                let mut next = offsets[offsets.len() - 1].clone();
                add_to(&mut next, &t);
                offsets.push(next);
            }
            sum_of(chunked(n, parallel, |r| {
                let (mut s, mut run) = (ExactSum::new(), offsets[r.start / CHUNK].clone());
                let mut b = buf();
                for pos in r {
                    s.add_dd(coef_dot(pos, 0..size, &run, &mut b));
                    add_value(pos, &mut run, &mut b);
                }
                s
            }))
        }
        _ => {
            // The lanes in passes whose values and sums (`2 n w` integers)
            // fit in PASS_BYTES: one pass unless `n` is large.
            let w = (PASS_BYTES / (32 * n.max(1))).clamp(1, size);
            let pass = |lanes: std::ops::Range<usize>| {
                let kk = lanes.len();
                let set = |r: std::ops::Range<usize>, out: &mut [i128]| {
                    let (mut b, mut all) = (buf(), vec![0i128; size]);
                    for (pos, o) in r.zip(out.chunks_mut(kk)) {
                        all.fill(0);
                        add_value(pos, &mut all, &mut b);
                        o.copy_from_slice(&all[lanes.clone()]);
                    }
                };
                let acc = dominance(orders, &dims, kk, &set, parallel);
                sum_of(chunked(n, parallel, |r| {
                    let (mut s, mut b) = (ExactSum::new(), buf());
                    for pos in r {
                        let a = &acc[pos * kk..(pos + 1) * kk];
                        s.add_dd(coef_dot(pos, lanes.clone(), a, &mut b));
                    }
                    s
                }))
            };
            sum_of(
                (0..size.div_ceil(w))
                    .map(|p| pass(p * w..((p + 1) * w).min(size)))
                    .collect(),
            )
        }
    }
}
