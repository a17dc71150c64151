//! Exact, mergeable partial sums of the L2 family (docs/qmc.md section 3):
//! the sums `S1 = sum_i P(x_i)` and `S2 = sum_ij Q(x_i, x_j)` of blocks of
//! points and of pairs of blocks, each an exact superaccumulator
//! ([`ExactSum`]), so that merging any partition of the points in any
//! order gives the same bits as the whole set in one block.
//!
//! Every pair term is one double computed by the symmetric factors of
//! [`PairFactor`] (the same bits whichever point is the row) with plain
//! IEEE operations (no fused multiply-add: the bits are the same on every
//! machine), and the single and diagonal terms are double-doubles added
//! exactly (both parts).

use super::*;
use ldc_core::exact::ExactSum;

/// Rows per work unit of the pair loops (units are merged exactly, so the
/// split does not change the result).
const ROWS: usize = 64;

/// Where the terms of a pair loop go: an exact sum, or a compensated one.
pub(crate) trait Sink: Default + Send {
    fn put(&mut self, x: f64);
    fn put_dd(&mut self, x: Dd);
}
impl Sink for ExactSum {
    #[inline(always)]
    fn put(&mut self, x: f64) {
        self.add(x);
    }
    fn put_dd(&mut self, x: Dd) {
        self.add_dd(x);
    }
}
impl Sink for DdSum {
    #[inline(always)]
    fn put(&mut self, x: f64) {
        self.add(x);
    }
    fn put_dd(&mut self, x: Dd) {
        self.add_dd(x);
    }
}

/// The points' operands for the plain pair loop: `(a0, a1)` per
/// coordinate, row-major, and each coordinate's constants.
pub(crate) struct Prepped<'s> {
    pub(crate) d: usize,
    pub(crate) v: Vec<[f64; 2]>,
    pub(crate) coef: Vec<[f64; 2]>,
    pub(crate) order: Option<&'s [f64]>,
}

impl<'s> Prepped<'s> {
    pub(crate) fn new<P: PairFactor>(points: &PointSet, spec: &'s Spec) -> Self {
        let d = points.d();
        let v = points
            .iter()
            .flat_map(|p| {
                p.iter()
                    .zip(&spec.beta)
                    .map(|(&x, &b)| P::prep(x, spec.one, b))
            })
            .collect();
        Prepped {
            d,
            v,
            coef: spec.beta.iter().map(|&b| P::coef(spec.one, b)).collect(),
            order: spec.order.as_deref(),
        }
    }

    /// [`Prepped::new`] with the pair factor of `spec.kind`.
    pub(crate) fn new_dispatch(points: &PointSet, spec: &'s Spec) -> Self {
        by_kind!(spec.kind, prepped_of(points, spec))
    }

    pub(crate) fn point(&self, i: usize) -> &[[f64; 2]] {
        &self.v[i * self.d..(i + 1) * self.d]
    }

    pub(crate) fn len(&self) -> usize {
        self.v.len() / self.d.max(1)
    }
}

fn prepped_of<'s, P: PairFactor>(points: &PointSet, spec: &'s Spec) -> Prepped<'s> {
    Prepped::new::<P>(points, spec)
}

/// `Q(a, b)`: the product of the coordinate factors in coordinate order, or
/// with POD weights [`pod_pair`] of them (`buf`: `d + 1` scratch values).
#[inline(always)]
pub(crate) fn pair_value<P: PairFactor>(
    pr: &Prepped,
    a: &[[f64; 2]],
    b: &[[f64; 2]],
    buf: &mut [f64],
) -> f64 {
    match pr.order {
        None => {
            let mut q = 1.0;
            for ((w, x), y) in pr.coef.iter().zip(a).zip(b) {
                q *= P::f::<false>(*w, x[0], x[1], y[0], y[1]);
            }
            q
        }
        Some(order) => {
            let (fac, e) = buf.split_at_mut(pr.d);
            for (k, ((w, x), y)) in pr.coef.iter().zip(a).zip(b).enumerate() {
                fac[k] = P::f::<false>(*w, x[0], x[1], y[0], y[1]);
            }
            pod_pair(order, fac, e)
        }
    }
}

/// `2 sum_{j in cols} Q(row, x_j)` into `sink`.
#[inline(always)]
fn row_into<P: PairFactor, S: Sink>(
    pr: &Prepped,
    row: &[[f64; 2]],
    cols: &Prepped,
    range: std::ops::Range<usize>,
    sink: &mut S,
    buf: &mut [f64],
) {
    for j in range {
        sink.put(2.0 * pair_value::<P>(pr, row, cols.point(j), buf));
    }
}

/// The full double sum of one block (diagonal and both triangles) and its
/// single sum, into two sinks; rows in units of [`ROWS`] on the current
/// pool when `parallel`, the units' sums merged in index order.
pub(crate) fn block_sums<P: PairFactor, S: Sink>(
    points: &PointSet,
    spec: &Spec,
    parallel: bool,
    merge: impl Fn(&mut S, S) + Sync,
) -> (S, S) {
    let pr = Prepped::new::<P>(points, spec);
    let n = points.n();
    let unit = |u: usize| -> (S, S) {
        let (mut single, mut pairs) = (S::default(), S::default());
        let mut buf = vec![0.0; 2 * spec.d + 1];
        for i in u * ROWS..((u + 1) * ROWS).min(n) {
            let x = points.point(i);
            single.put_dd(spec.single(x));
            pairs.put_dd(spec.diag(x));
            row_into::<P, S>(&pr, pr.point(i), &pr, i + 1..n, &mut pairs, &mut buf);
        }
        (single, pairs)
    };
    reduce(n.div_ceil(ROWS), parallel, unit, merge)
}

/// `2 sum_{i in x, j in y} Q(x_i, y_j)`.
pub(crate) fn cross_sums<P: PairFactor, S: Sink>(
    x: &PointSet,
    y: &PointSet,
    spec: &Spec,
    parallel: bool,
    merge: impl Fn(&mut S, S) + Sync,
) -> S {
    let (px, py) = (Prepped::new::<P>(x, spec), Prepped::new::<P>(y, spec));
    let n = x.n();
    let unit = |u: usize| -> (S, S) {
        let mut pairs = S::default();
        let mut buf = vec![0.0; 2 * spec.d + 1];
        for i in u * ROWS..((u + 1) * ROWS).min(n) {
            row_into::<P, S>(&px, px.point(i), &py, 0..y.n(), &mut pairs, &mut buf);
        }
        (S::default(), pairs)
    };
    reduce(n.div_ceil(ROWS), parallel, unit, merge).1
}

/// Run `unit(0..units)` (in parallel if asked) and merge the results in
/// index order.
fn reduce<S: Sink>(
    units: usize,
    parallel: bool,
    unit: impl Fn(usize) -> (S, S) + Sync,
    merge: impl Fn(&mut S, S) + Sync,
) -> (S, S) {
    let parts: Vec<(S, S)> = ldc_core::par::map_range(parallel, units, &unit);
    let (mut a, mut b) = (S::default(), S::default());
    for (x, y) in parts {
        merge(&mut a, x);
        merge(&mut b, y);
    }
    (a, b)
}

pub(crate) fn merge_exact(a: &mut ExactSum, b: ExactSum) {
    a.merge(&b);
}

fn block_exact<P: PairFactor>(x: &PointSet, spec: &Spec, p: bool) -> (ExactSum, ExactSum) {
    block_sums::<P, ExactSum>(x, spec, p, merge_exact)
}

fn cross_exact<P: PairFactor>(x: &PointSet, y: &PointSet, spec: &Spec, p: bool) -> ExactSum {
    cross_sums::<P, ExactSum>(x, y, spec, p, merge_exact)
}

pub(crate) fn merge_dd(a: &mut DdSum, b: DdSum) {
    a.add_dd(b.value());
}

/// The exact partial sums of an L2 kernel over a block of points or a pair
/// of blocks (docs/qmc.md section 3). For points split into blocks
/// `B_1..B_m`, merging `single_block(B_a)` for every `a` and
/// `pair_block(B_a, B_b)` for every `a < b`, in any order, and then
/// [`L2Partial::finish`] gives the same bits as `single_block` of all the
/// points, which is [`l2_evaluate`] with [`L2Method::Exact`].
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{L2Kind, L2Partial, PointSet, Weights};
/// let all = PointSet::new(vec![0.1, 0.7, 0.4, 0.2, 0.9, 0.5], 2).unwrap();
/// let (a, b) = (
///     PointSet::new(vec![0.1, 0.7], 2).unwrap(),
///     PointSet::new(vec![0.4, 0.2, 0.9, 0.5], 2).unwrap(),
/// );
/// let w = Weights::Classical;
/// let whole = L2Partial::single_block(&all, L2Kind::Symmetric, &w, Par::Seq).unwrap();
/// let mut parts = L2Partial::pair_block(&a, &b, L2Kind::Symmetric, &w, Par::Seq).unwrap();
/// parts.merge(&L2Partial::single_block(&b, L2Kind::Symmetric, &w, Par::Seq).unwrap()).unwrap();
/// parts.merge(&L2Partial::single_block(&a, L2Kind::Symmetric, &w, Par::Seq).unwrap()).unwrap();
/// assert_eq!(parts.finish(3).unwrap().squared_dd, whole.finish(3).unwrap().squared_dd);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct L2Partial {
    kind: L2Kind,
    weights: Weights,
    d: usize,
    points: usize,
    single: ExactSum,
    pairs: ExactSum,
}

impl L2Partial {
    /// The sums of the points `x` among themselves: `S1` of `x`, the
    /// diagonal and both triangles of `S2`.
    pub fn single_block(
        x: &PointSet,
        kind: L2Kind,
        weights: &Weights,
        par: Par,
    ) -> Result<Self, DiscrepancyError> {
        let spec = Spec::new(kind, weights, x.d())?;
        let (single, pairs) = par.install(|| {
            let p = par.is_parallel();
            by_kind!(kind, block_exact(x, &spec, p))
        })?;
        Ok(L2Partial {
            kind,
            weights: weights.clone(),
            d: x.d(),
            points: x.n(),
            single,
            pairs,
        })
    }

    /// The pair terms between two disjoint blocks `x` and `y` (both
    /// orders: `2 sum_{i in x, j in y} Q(x_i, y_j)`).
    pub fn pair_block(
        x: &PointSet,
        y: &PointSet,
        kind: L2Kind,
        weights: &Weights,
        par: Par,
    ) -> Result<Self, DiscrepancyError> {
        if x.d() != y.d() {
            return Err(DiscrepancyError::DimensionMismatch {
                point: 0,
                expected: x.d(),
                found: y.d(),
            });
        }
        let spec = Spec::new(kind, weights, x.d())?;
        let pairs = par.install(|| {
            let p = par.is_parallel();
            by_kind!(kind, cross_exact(x, y, &spec, p))
        })?;
        Ok(L2Partial {
            kind,
            weights: weights.clone(),
            d: x.d(),
            points: 0,
            single: ExactSum::new(),
            pairs,
        })
    }

    /// Add `other`'s sums (exact). Refused when the kernels, the weights or
    /// the dimensions differ.
    pub fn merge(&mut self, other: &L2Partial) -> Result<(), DiscrepancyError> {
        if self.kind != other.kind || self.weights != other.weights || self.d != other.d {
            return Err(DiscrepancyError::InvalidParameter {
                name: "partial",
                value: format!(
                    "{} d = {} {:?}",
                    other.kind.scipy_name(),
                    other.d,
                    other.weights
                ),
                valid: "partials of the same kernel, weights and dimension",
            });
        }
        self.points += other.points;
        self.single.merge(&other.single);
        self.pairs.merge(&other.pairs);
        Ok(())
    }

    /// The value of the `n` points the merged partials cover. Refused when
    /// the single blocks merged hold another number of points.
    pub fn finish(&self, n: usize) -> Result<L2Discrepancy, DiscrepancyError> {
        if n == 0 || n != self.points {
            return Err(DiscrepancyError::InvalidParameter {
                name: "n",
                value: format!("{n} (the single blocks merged hold {})", self.points),
                valid: "the number of points, each in exactly one single block",
            });
        }
        let spec = Spec::new(self.kind, &self.weights, self.d)?;
        let squared_dd = spec.finish(n, self.single.value(), self.pairs.value());
        Ok(L2Discrepancy {
            kind: self.kind,
            squared_dd,
        })
    }

    /// The kernel.
    pub fn kind(&self) -> L2Kind {
        self.kind
    }
    /// The weights.
    pub fn weights(&self) -> &Weights {
        &self.weights
    }
    /// The dimension.
    pub fn d(&self) -> usize {
        self.d
    }
    /// Points covered by the single blocks merged so far.
    pub fn points(&self) -> usize {
        self.points
    }
    /// The exact sums `(S1, S2)`, for writing a partial to a file.
    pub fn sums(&self) -> (&ExactSum, &ExactSum) {
        (&self.single, &self.pairs)
    }
    /// A partial read back from its parts ([`L2Partial::sums`] and the
    /// accessors); the kernel and weights are checked.
    pub fn from_parts(
        kind: L2Kind,
        weights: Weights,
        d: usize,
        points: usize,
        single: ExactSum,
        pairs: ExactSum,
    ) -> Result<Self, DiscrepancyError> {
        Spec::new(kind, &weights, d)?;
        Ok(L2Partial {
            kind,
            weights,
            d,
            points,
            single,
            pairs,
        })
    }
}
