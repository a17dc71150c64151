//! The `O(n log n)` 2D sweeps of the L2-star, centered, wrap-around and
//! mixture discrepancies: one merge sort of the rows, in place
//! (docs/qmc.md section 9).
//!
//! Sort the rows by `x`. For `j` before `i`, `|x_i - x_j| = x_i - x_j`,
//! and the `y` factor with `s = -1` ([`SweepFactor`]) is right for
//! `y_j >= y_i`; for `y_j <= y_i` (ties either way) the `s = +1` factor is
//! that minus `2 c (y_i - y_j)`. So the double sum is
//!
//! ```text
//! sum_i diag_i + 2 sum_i sum_pq A_p(x_i, +1) B_q(y_i, -1) T_pq(i)
//!              - 4 c sum_i sum_p A_p(x_i, +1) (y_i P_p(i) - Q_p(i))
//! ```
//!
//! with `T_pq(i) = sum e_p(x_j) e_q(y_j)` over all `j` before `i` (one pass
//! in `x` order) and `P_p(i) = sum e_p(x_j)`, `Q_p(i) = sum e_p(x_j) y_j`
//! over those with `y_j <= y_i`. The last term is the merge sort's: sorting
//! the `x`-ordered rows by `y`, each pair meets once, in the merge where
//! `j` is in the left run and `i` in the right one, and the left rows that
//! pass before `i` are its partners with `y_j <= y_i`. Their moments
//! accumulate as exact fixed-point integers (scale `2^100`) while the merge
//! runs and every right row adds its term to a double-double sum, so
//! nothing per point is kept: the memory is the rows plus a buffer of half
//! of them (a merge copies out only its left run). Runs of up to [`LEAF`]
//! rows sum their pairs by a Fenwick sweep in cache instead, one term per
//! row rather than one per row and level.

use super::dominance::add_to;
use super::*;
use ldc_core::sum::DdSum;

/// Runs of at most this many rows are leaves: their pairs are summed by a
/// Fenwick sweep over their `y` ranks (its tree in cache), integer moments
/// per row and one term per row, instead of a term per row and merge level.
#[cfg(not(test))]
const LEAF: usize = 1 << 14;
#[cfg(test)]
const LEAF: usize = 40;

/// Above this many rows the two halves of a merge sort node run in
/// parallel (in the unit tests fewer, so that small sets take those paths).
#[cfg(not(test))]
const PAR_MIN: usize = 1 << 15;
#[cfg(test)]
const PAR_MIN: usize = 100;

/// Levels of the merge sort whose halves may run in parallel.
const PAR_DEPTH: u32 = 4;

/// `sum_ij q(x_i, x_j)` over all ordered pairs (the diagonal included) of
/// the row-major 2D points `rows`, which it sorts in place (by `y`, in the
/// end). Bitwise the same for every thread count.
pub(super) fn sweep_2d<F: SweepFactor<M>, const M: usize>(rows: &mut [f64], parallel: bool) -> Dd {
    let (rows, rest) = rows.as_chunks_mut::<2>();
    debug_assert!(rest.is_empty());
    let order = |p: &[f64; 2]| (key(p[0]), key(p[1]));
    if parallel {
        use rayon::prelude::*;
        rows.par_sort_unstable_by_key(order);
    } else {
        rows.sort_unstable_by_key(order);
    }
    let ordered = ordered_pass::<F, M>(rows, parallel);
    let depth = if parallel { PAR_DEPTH } else { 0 };
    let mut buf = vec![[0.0; 2]; need(rows.len(), depth)];
    let corrections = node::<F, M>(rows, &mut buf, depth);
    ordered + corrections.scale(-4.0 * F::SLOPE)
}

/// [`sweep_2d`] with the pair factor of `kind` (a kernel with a sweep:
/// L2-star, centered, wrap-around, mixture).
pub(super) fn sweep_2d_of(kind: L2Kind, rows: &mut [f64], parallel: bool) -> Dd {
    match kind {
        L2Kind::L2Star => sweep_2d::<StarS, 2>(rows, parallel),
        L2Kind::Centered => sweep_2d::<CenteredS, 3>(rows, parallel),
        L2Kind::Mixture => sweep_2d::<MixtureS, 4>(rows, parallel),
        _ => sweep_2d::<WrapS, 3>(rows, parallel),
    }
}

/// Rows per chunk of the pass in `x` order (fixed, so that the sum's
/// rounding does not depend on the threads).
const CHUNK: usize = 1 << 16;

/// The diagonal and the `T_pq` terms, in one pass in `x` order: in chunks,
/// each starting from the exact totals of the chunks before it.
fn ordered_pass<F: SweepFactor<M>, const M: usize>(rows: &[[f64; 2]], parallel: bool) -> Dd {
    let chunk = |c: usize| &rows[c * CHUNK..((c + 1) * CHUNK).min(rows.len())];
    let chunks = rows.len().div_ceil(CHUNK);
    let totals = ldc_core::par::map_range(parallel, chunks, |c| {
        let mut tot = [[0i128; M]; M];
        chunk(c)
            .iter()
            .for_each(|&row| add_products::<F, M>(&mut tot, row));
        tot
    });
    let mut starts = vec![[[0i128; M]; M]; chunks];
    for c in 1..chunks {
        starts[c] = starts[c - 1];
        for (s, t) in starts[c].iter_mut().zip(&totals[c - 1]) {
            add_to(s, t);
        }
    }
    let parts = ldc_core::par::map_range(parallel, chunks, |c| {
        ordered_chunk::<F, M>(chunk(c), starts[c])
    });
    let mut sum = DdSum::new();
    parts.into_iter().for_each(|p| sum.add_dd(p));
    sum.value()
}

/// `tot[p][q] += e_p(x) e_q(y)` (fixed point) for the row `[x, y]`.
fn add_products<F: SweepFactor<M>, const M: usize>(tot: &mut [[i128; M]; M], [x, y]: [f64; 2]) {
    let (bx, by) = (F::basis(x), F::basis(y));
    for (t, &ex) in tot.iter_mut().zip(&bx) {
        for (tpq, &ey) in t.iter_mut().zip(&by) {
            *tpq += dd_fix(ex * ey);
        }
    }
}

/// [`ordered_pass`] over one chunk, `tot` the totals of the rows before it.
fn ordered_chunk<F: SweepFactor<M>, const M: usize>(
    rows: &[[f64; 2]],
    mut tot: [[i128; M]; M],
) -> Dd {
    let spec = Spec::classical(F::KIND, 2);
    let mut sum = DdSum::new();
    for &[x, y] in rows {
        let (a, b) = (F::coeffs(x, 1.0), F::coeffs(y, -1.0));
        let mut inner = Dd::ZERO;
        for (ap, t) in a.iter().zip(&tot) {
            let mut u = Dd::ZERO;
            for (&bq, &tpq) in b.iter().zip(t) {
                u += bq * from_fix(tpq);
            }
            inner += *ap * u;
        }
        sum.add_dd(inner.scale(2.0) + spec.diag(&[x, y]));
        add_products::<F, M>(&mut tot, [x, y]);
    }
    sum.value()
}

/// The moments `P_p`, `Q_p` of the left rows a merge has passed.
#[derive(Clone, Copy)]
struct Moments<const M: usize> {
    p: [i128; M],
    q: [i128; M],
}

impl<const M: usize> Moments<M> {
    const EMPTY: Self = Moments {
        p: [0; M],
        q: [0; M],
    };

    /// Adds the left row `[x, y]`.
    fn push<F: SweepFactor<M>>(&mut self, [x, y]: [f64; 2]) {
        for ((p, q), e) in self.p.iter_mut().zip(&mut self.q).zip(F::basis(x)) {
            *p += dd_fix(e);
            *q += dd_fix(e * Dd::from(y));
        }
    }

    /// `sum_p A_p(x, +1) (y P_p - Q_p)` of the right row `[x, y]`.
    fn term<F: SweepFactor<M>>(&self, [x, y]: [f64; 2]) -> Dd {
        let mut t = Dd::ZERO;
        for ((ap, &p), &q) in F::coeffs(x, 1.0).iter().zip(&self.p).zip(&self.q) {
            t += *ap * (from_fix(p) * Dd::from(y) - from_fix(q));
        }
        t
    }
}

/// The buffer a node of `h` rows needs: its merge copies out its left half,
/// and in parallel its halves need theirs side by side.
fn need(h: usize, depth: u32) -> usize {
    if h <= LEAF {
        return 0;
    }
    let a = h / 2;
    if depth > 0 && h >= PAR_MIN {
        a.max(need(a, depth - 1) + need(h - a, depth - 1))
    } else {
        a
    }
}

/// Sorts `rows` by `y` and returns the sum of the pair terms
/// `A(x_i, +1) (y_i P(i) - Q(i))` among them.
fn node<F: SweepFactor<M>, const M: usize>(
    rows: &mut [[f64; 2]],
    buf: &mut [[f64; 2]],
    depth: u32,
) -> Dd {
    let h = rows.len();
    if h <= LEAF {
        return leaf::<F, M>(rows);
    }
    let a = h / 2;
    let (left, right) = rows.split_at_mut(a);
    let below = if depth > 0 && h >= PAR_MIN {
        let (bl, br) = buf.split_at_mut(need(a, depth - 1));
        let (l, r) = ldc_core::par::join(
            || node::<F, M>(left, bl, depth - 1),
            || node::<F, M>(right, br, depth - 1),
        );
        l + r
    } else {
        let l = node::<F, M>(left, buf, 0);
        l + node::<F, M>(right, buf, 0)
    };
    below + merge::<F, M>(rows, a, &mut buf[..a])
}

/// A leaf: sorts `rows` by `y` and sums their pair terms, each row's
/// moments over its partners from one Fenwick sweep in `x` order
/// ([`dominance_sums`] over the `y` ranks).
fn leaf<F: SweepFactor<M>, const M: usize>(rows: &mut [[f64; 2]]) -> Dd {
    let h = rows.len();
    let ys: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    // distinct ranks (ties by position): a tie counted or not adds nothing
    let (rank, _) = slots(&ys, false);
    let k = 2 * M;
    let mut vals = vec![0i128; h * k];
    for (v, &row) in vals.chunks_exact_mut(k).zip(rows.iter()) {
        let mut m = Moments::<M>::EMPTY;
        m.push::<F>(row);
        v[..M].copy_from_slice(&m.p);
        v[M..].copy_from_slice(&m.q);
    }
    let mut acc = vec![0i128; h * k];
    let block = (SLOT_BLOCK * 4 / k).max(64);
    dominance_sums(&rank, &rank, (&vals, k), block, None, &mut acc);
    let mut sum = DdSum::new();
    let mut sorted = vec![[0.0; 2]; h];
    for ((a, &row), &r) in acc.chunks_exact(k).zip(rows.iter()).zip(&rank) {
        let mut m = Moments::<M>::EMPTY;
        m.p.copy_from_slice(&a[..M]);
        m.q.copy_from_slice(&a[M..]);
        sum.add_dd(m.term::<F>(row));
        sorted[r as usize] = row;
    }
    rows.copy_from_slice(&sorted);
    sum.value()
}

/// Merges the `y`-sorted runs `rows[..a]` and `rows[a..]` through `buf`
/// (`a` rows), returning the terms of the pairs across them.
fn merge<F: SweepFactor<M>, const M: usize>(
    rows: &mut [[f64; 2]],
    a: usize,
    buf: &mut [[f64; 2]],
) -> Dd {
    let h = rows.len();
    buf.copy_from_slice(&rows[..a]);
    let mut sum = DdSum::new();
    let mut acc = Moments::<M>::EMPTY;
    let (mut i, mut j) = (0, a);
    // `i + j - a` rows are written; writing never overtakes the right run.
    while i < a && j < h {
        let out = i + j - a;
        if buf[i][1] <= rows[j][1] {
            acc.push::<F>(buf[i]);
            rows[out] = buf[i];
            i += 1;
        } else {
            if i > 0 {
                sum.add_dd(acc.term::<F>(rows[j]));
            }
            rows[out] = rows[j];
            j += 1;
        }
    }
    if i < a {
        rows[i + j - a..].copy_from_slice(&buf[i..]);
    } else {
        // every left row has passed; the right rows left are in place
        for &row in &rows[j..] {
            sum.add_dd(acc.term::<F>(row));
        }
    }
    sum.value()
}
