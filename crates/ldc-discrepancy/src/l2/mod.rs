//! The L2 family of point-set discrepancies: Warnock's L2-star and
//! Hickernell's centered, wrap-around and mixture discrepancies, with the
//! definitions of `scipy.stats.qmc.discrepancy` (docs/MATH.md section 2.2),
//! and the unanchored (Morokoff-Caflisch), symmetric and periodic `P_alpha`
//! kernels, all with product or POD coordinate weights (docs/qmc.md), exact
//! mergeable block partials ([`L2Partial`]) and every prefix at once
//! ([`l2_prefix`], [`kronecker_prefix`]).
//!
//! Every member is `C - (a/n) sum_i p(x_i) + (1/n^2) sum_ij q(x_i, x_j)`,
//! a small number left after the three terms cancel. We therefore
//! * evaluate the constant `C`, the single sum and the diagonal of the
//!   double sum in double-double (`5/3`, `13/12`, ... are not doubles);
//! * sum the `n(n-1)/2` off-diagonal terms once (i-j symmetry), each product
//!   in `f64` (all factors are positive, so there is no cancellation inside
//!   the double sum) with compensated lanes per row and double-double row
//!   totals, reduced in a fixed order: bitwise identical for every thread
//!   count;
//! * for L2-star, centered, wrap-around and mixture in `d = 2` use an
//!   `O(n log n)` sweep over polynomial moments (the pair factors are
//!   polynomials in `|x_i - x_j|` and `|x - 1/2|`): fixed-point moments
//!   summed inside a merge sort of the rows, double-double coefficients
//!   (docs/qmc.md section 9);
//! * for all four in `d = 3, 4` the orthant expansion (docs/qmc.md section
//!   8): dominance sums of fixed-point monomials by divide and conquer,
//!   `O(n log^(d-1) n)`, where the cost model finds it cheaper.

mod dominance;
mod fixed;
mod kernels;
mod orthant;
mod partial;
mod prefix;
mod spec;
mod sweep2d;
mod sweeps;

use crate::{DiscrepancyError, PointSet};
use fixed::*;
use kernels::*;
use ldc_core::sum::DdSum;
use ldc_core::{Dd, Par};
use orthant::orthant_sum;
pub use partial::L2Partial;
pub(crate) use partial::{pair_value, Prepped};
pub use prefix::{kronecker_prefix, l2_prefix};
pub(crate) use spec::Spec;
use spec::*;
pub use spec::{L2Kind, Weights, METHOD_NAMES};
use sweep2d::sweep_2d_of;
use sweeps::*;

/// Call `$f::<P>(...)` with the pair factor of a kind (for the update code).
pub(crate) use kernels::by_kind;
pub(crate) use kernels::{
    CenteredF, MixtureF, PairFactor, PeriodicF, StarF, SymmetricF, UnanchoredF, WrapF,
};

/// Algorithm choice for [`l2_evaluate`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum L2Method {
    /// The fast sweep where one exists (the classical L2-star, centered,
    /// wrap-around and mixture kernels in `d = 2`, and in `d = 3, 4` where
    /// the cost model finds the orthant expansion cheaper), else the
    /// double sum.
    #[default]
    Auto,
    /// Always the `O(n^2 d)` double sum (compensated row sums).
    DoubleSum,
    /// The `O(n^2 d)` double sum summed exactly ([`L2Partial`] of one
    /// block): the same bits as any partition into block partials, on any
    /// machine.
    Exact,
}

/// A value of the L2 family. The discrepancy `D` is the square root of the
/// closed form; both forms are available.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct L2Discrepancy {
    /// Which discrepancy.
    pub kind: L2Kind,
    /// `D^2` in double-double (before rounding).
    pub squared_dd: Dd,
}

impl L2Discrepancy {
    /// `D^2`.
    pub fn squared(&self) -> f64 {
        self.squared_dd.to_f64()
    }

    /// `D` (the square root; 0 if rounding made `D^2` slightly negative).
    pub fn root(&self) -> f64 {
        self.squared_dd.sqrt().to_f64()
    }

    /// The value in the form scipy returns (squared for CD, WD, MD and the
    /// kernels scipy lacks; root for L2-star).
    pub fn scipy(&self) -> f64 {
        if self.kind.scipy_squared() {
            self.squared()
        } else {
            self.root()
        }
    }
}

/// The L2 discrepancy `kind` of `points`, with the default algorithm.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{l2_discrepancy, L2Kind, PointSet};
/// // One point at the centre of the square: T^2 = 1/9 - 2^(-1) (3/4)^2 + 1/4.
/// let p = PointSet::new(vec![0.5, 0.5], 2).unwrap();
/// let t = l2_discrepancy(&p, L2Kind::L2Star, Par::Seq).unwrap();
/// assert!((t.squared() - (1.0 / 9.0 - 0.5 * 0.5625 + 0.25)).abs() < 1e-15);
/// ```
pub fn l2_discrepancy(
    points: &PointSet,
    kind: L2Kind,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    l2_evaluate(points, kind, &Weights::Classical, L2Method::Auto, par)
}

/// The algorithm [`l2_evaluate`] runs (also what
/// [`crate::l2_cost_estimate`] prices).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Algorithm {
    /// L2-star in 2D: `O(n log n)` sweep.
    StarSweep2d,
    /// Centered, wrap-around, mixture in 2D: `O(n log n)` moment sweep.
    PolySweep2d,
    /// L2-star, centered, wrap-around, mixture in 3D and 4D: the orthant
    /// expansion, `O(n log^(d-1) n)`, for a kernel of this many basis
    /// functions.
    Orthant(usize),
    /// `O(n^2 d)` double sum, register-blocked, compensated.
    DoubleSum,
    /// `O(n^2 d)` plain pair loop (exact summation, or POD weights).
    PairLoop,
}

impl Algorithm {
    /// `classical`: the kernel without weights (the sweeps are written for
    /// those). The orthant expansion runs where the cost model
    /// (`cost.rs`) finds it cheaper than the double sum on `n` points.
    pub(crate) fn of(
        kind: L2Kind,
        n: usize,
        d: usize,
        method: L2Method,
        classical: bool,
        pod: bool,
    ) -> Self {
        match (method, kind, d) {
            (L2Method::Exact, _, _) => Algorithm::PairLoop,
            _ if pod => Algorithm::PairLoop,
            (L2Method::DoubleSum, _, _) => Algorithm::DoubleSum,
            _ if !classical => Algorithm::DoubleSum,
            (_, L2Kind::L2Star, 2) => Algorithm::StarSweep2d,
            (_, L2Kind::Centered | L2Kind::WrapAround | L2Kind::Mixture, 2) => {
                Algorithm::PolySweep2d
            }
            (_, _, 3 | 4) => match orthant_basis(kind) {
                Some(m)
                    if crate::cost::L2_ORTHANT_RATE * crate::cost::orthant_ops(n, d, m)
                        < crate::cost::double_sum_seconds(n, d) =>
                {
                    Algorithm::Orthant(m)
                }
                _ => Algorithm::DoubleSum,
            },
            _ => Algorithm::DoubleSum,
        }
    }

    /// The name reported as the output's `method`.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Algorithm::StarSweep2d => "sweep-2d",
            Algorithm::PolySweep2d => "moment-sweep-2d",
            Algorithm::Orthant(_) => "orthant-expansion",
            Algorithm::DoubleSum => "double-sum",
            Algorithm::PairLoop => "exact-pairs",
        }
    }
}

/// The algorithm [`l2_evaluate`] runs for these arguments, by the name the
/// command line reports (`sweep-2d`, `moment-sweep-2d`,
/// `orthant-expansion`, `double-sum`, `exact-pairs`) for `n` points in `d`
/// coordinates.
pub fn l2_algorithm(
    kind: L2Kind,
    weights: &Weights,
    n: usize,
    d: usize,
    method: L2Method,
) -> &'static str {
    let classical = matches!(weights, Weights::Classical);
    let pod = matches!(weights, Weights::Pod { .. });
    Algorithm::of(kind, n, d, method, classical, pod).name()
}

/// The number of basis functions of the orthant expansion's pair factor
/// of `kind` (the `M` of its [`SweepFactor`]), if it has one.
fn orthant_basis(kind: L2Kind) -> Option<usize> {
    match kind {
        L2Kind::L2Star => Some(2),
        L2Kind::Centered | L2Kind::WrapAround => Some(3),
        L2Kind::Mixture => Some(4),
        _ => None,
    }
}

/// Largest point count (exclusive) of the exact fixed-point sweeps.
const MAX_SWEEP_POINTS: usize = 1 << 26;

/// [`l2_discrepancy`] with an explicit algorithm.
///
/// Errors with [`DiscrepancyError::InvalidParameter`] when a sweep
/// (`L2Method::Auto` in 2D, and the orthant expansion in 3D and 4D) would get `2^26` points
/// or more.
pub fn l2_discrepancy_with(
    points: &PointSet,
    kind: L2Kind,
    par: Par,
    method: L2Method,
) -> Result<L2Discrepancy, DiscrepancyError> {
    l2_evaluate(points, kind, &Weights::Classical, method, par)
}

/// The L2 discrepancy `kind` of `points` with coordinate `weights`
/// (docs/qmc.md eq. (1)) by `method`.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{l2_evaluate, L2Kind, L2Method, PointSet, Weights};
/// let p = PointSet::new(vec![0.1, 0.7, 0.4, 0.2, 0.9, 0.5], 2).unwrap();
/// // unit product weights are the classical centered discrepancy
/// let w = Weights::Product(vec![1.0, 1.0]);
/// let a = l2_evaluate(&p, L2Kind::Centered, &w, L2Method::Auto, Par::Seq).unwrap();
/// let b = l2_evaluate(&p, L2Kind::Centered, &Weights::Classical, L2Method::Auto, Par::Seq).unwrap();
/// assert!((a.squared() - b.squared()).abs() < 1e-15);
/// // a negative weight is refused
/// let bad = Weights::Product(vec![1.0, -1.0]);
/// assert!(l2_evaluate(&p, L2Kind::Centered, &bad, L2Method::Auto, Par::Seq).is_err());
/// ```
pub fn l2_evaluate(
    points: &PointSet,
    kind: L2Kind,
    weights: &Weights,
    method: L2Method,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    // only the 2D sweep writes to the rows: the borrowed view is copied then
    l2_evaluate_in_place(&mut points.view(), kind, weights, method, par)
}

/// [`l2_evaluate`], free to reorder the rows of `points` (the
/// discrepancy does not depend on their order; the value is the same bits).
/// In 2D the sweep then sorts the caller's rows instead of a copy of them:
/// its memory beyond the points is half of theirs, not one and a half
/// times. The command line's `ldc discrepancy` calls it.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{l2_evaluate, l2_evaluate_in_place, L2Kind, L2Method, PointSet, Weights};
/// let mut p = PointSet::new(vec![0.9, 0.1, 0.2, 0.7, 0.5, 0.4], 2).unwrap();
/// let w = Weights::Classical;
/// let a = l2_evaluate(&p, L2Kind::Centered, &w, L2Method::Auto, Par::Seq).unwrap();
/// let b = l2_evaluate_in_place(&mut p, L2Kind::Centered, &w, L2Method::Auto, Par::Seq).unwrap();
/// assert_eq!(a.squared(), b.squared());
/// // the same three rows, perhaps in another order
/// let mut rows: Vec<&[f64]> = p.iter().collect();
/// rows.sort_by(|a, b| a[0].total_cmp(&b[0]));
/// assert_eq!(rows, [&[0.2, 0.7][..], &[0.5, 0.4], &[0.9, 0.1]]);
/// ```
pub fn l2_evaluate_in_place(
    points: &mut PointSet,
    kind: L2Kind,
    weights: &Weights,
    method: L2Method,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    let d = points.d();
    let spec = Spec::new(kind, weights, d)?;
    let algo = Algorithm::of(
        kind,
        points.n(),
        d,
        method,
        spec.is_classical(),
        spec.order.is_some(),
    );
    if algo == Algorithm::PairLoop {
        return if method == L2Method::Exact {
            L2Partial::single_block(points, kind, weights, par)?.finish(points.n())
        } else {
            let (single, pairs) = par.install(|| {
                let p = par.is_parallel();
                by_kind!(kind, pair_loop_dd(points, &spec, p))
            })?;
            let squared_dd = spec.finish(points.n(), single, pairs);
            Ok(L2Discrepancy { kind, squared_dd })
        };
    }
    let sweep = matches!(
        algo,
        Algorithm::StarSweep2d | Algorithm::PolySweep2d | Algorithm::Orthant(_)
    );
    // The sweeps sum fixed-point integers (scale 2^100) in i128: exact up to
    // 2^26 points. (The O(n^2 d) double sum would need days there.)
    if sweep && points.n() >= MAX_SWEEP_POINTS {
        return Err(DiscrepancyError::InvalidParameter {
            name: "number of points",
            value: points.n().to_string(),
            valid: "below 2^26 (67108864) for the exact sweeps of d = 2, 3, 4",
        });
    }
    let squared_dd = par.install(|| {
        let parallel = par.is_parallel();
        let pairs = match algo {
            Algorithm::Orthant(_) => match kind {
                L2Kind::L2Star => orthant_sum::<StarS, 2>(points, parallel),
                L2Kind::Centered => orthant_sum::<CenteredS, 3>(points, parallel),
                L2Kind::Mixture => orthant_sum::<MixtureS, 4>(points, parallel),
                _ => orthant_sum::<WrapS, 3>(points, parallel),
            },
            Algorithm::StarSweep2d | Algorithm::PolySweep2d => {
                sweep_2d_of(kind, points.rows_mut(), parallel)
            }
            _ => double_sum(points, &spec, parallel),
        };
        // after the 2D sweep sorted the rows (the caller's or a copy): the
        // same bits for every order of the rows, in place or not
        let single = single_sum(points, &spec);
        spec.finish(points.n(), single, pairs)
    })?;
    Ok(L2Discrepancy { kind, squared_dd })
}

/// The plain pair loop with compensated sums (POD weights).
fn pair_loop_dd<P: PairFactor>(points: &PointSet, spec: &Spec, parallel: bool) -> (Dd, Dd) {
    let (a, b) = partial::block_sums::<P, DdSum>(points, spec, parallel, partial::merge_dd);
    (a.value(), b.value())
}

/// `sum_i P(x_i)` in double-double.
fn single_sum(points: &PointSet, spec: &Spec) -> Dd {
    let mut s = DdSum::new();
    for p in points.iter() {
        s.add_dd(spec.single(p));
    }
    s.value()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn lcg_points(n: usize, d: usize, seed: u64) -> PointSet<'static> {
        let mut s = seed;
        let data = (0..n * d)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect();
        PointSet::new(data, d).unwrap()
    }

    /// Naive formula in plain f64, a second independent implementation.
    fn naive(p: &PointSet, kind: L2Kind) -> f64 {
        let (n, d) = (p.n() as f64, p.d() as i32);
        let mut s1 = 0.0;
        let mut s2 = 0.0;
        for x in p.iter() {
            s1 += x
                .iter()
                .map(|&x| {
                    let a = (x - 0.5).abs();
                    match kind {
                        L2Kind::L2Star => 1.0 - x * x,
                        L2Kind::Centered => 1.0 + 0.5 * a - 0.5 * a * a,
                        L2Kind::WrapAround => 0.0,
                        L2Kind::Mixture => 5.0 / 3.0 - 0.25 * a - 0.25 * a * a,
                        _ => unreachable!(),
                    }
                })
                .product::<f64>();
            for y in p.iter() {
                s2 += x
                    .iter()
                    .zip(y)
                    .map(|(&x, &y)| {
                        let (a, b, t) = ((x - 0.5).abs(), (y - 0.5).abs(), (x - y).abs());
                        match kind {
                            L2Kind::L2Star => 1.0 - x.max(y),
                            L2Kind::Centered => 1.0 + 0.5 * a + 0.5 * b - 0.5 * t,
                            L2Kind::WrapAround => 1.5 - t * (1.0 - t),
                            L2Kind::Mixture => {
                                15.0 / 8.0 - 0.25 * a - 0.25 * b - 0.75 * t + 0.5 * t * t
                            }
                            _ => unreachable!(),
                        }
                    })
                    .product::<f64>();
            }
        }
        match kind {
            L2Kind::L2Star => 3f64.powi(-d) - 2f64.powi(1 - d) / n * s1 + s2 / (n * n),
            L2Kind::Centered => (13.0f64 / 12.0).powi(d) - 2.0 / n * s1 + s2 / (n * n),
            L2Kind::WrapAround => -(4.0f64 / 3.0).powi(d) + s2 / (n * n),
            L2Kind::Mixture => (19.0f64 / 12.0).powi(d) - 2.0 / n * s1 + s2 / (n * n),
            _ => unreachable!(),
        }
    }

    const KINDS: [L2Kind; 4] = [
        L2Kind::L2Star,
        L2Kind::Centered,
        L2Kind::WrapAround,
        L2Kind::Mixture,
    ];

    #[test]
    fn agrees_with_naive() {
        for d in 1..5 {
            let p = lcg_points(37, d, d as u64);
            for kind in KINDS {
                let v = l2_discrepancy(&p, kind, Par::Seq).unwrap().squared();
                // naive f64 loses ~1e-13 relative at this size
                assert_relative_eq!(v, naive(&p, kind), max_relative = 1e-10);
            }
        }
    }

    #[test]
    fn fast_sweeps_match_double_sum() {
        for d in [2, 3] {
            let mut p = lcg_points(300, d, 7).into_data();
            // ties in every coordinate
            p[3 * d] = p[0];
            p[5 * d + 1] = p[1];
            let first = p[0..d].to_vec();
            p[8 * d..9 * d].copy_from_slice(&first);
            p[9 * d + d - 1] = 1.0;
            p[10 * d] = 0.0;
            let p = PointSet::new(p, d).unwrap();
            let f = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::Auto).unwrap();
            let s = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::DoubleSum).unwrap();
            assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-13);
        }
    }

    #[test]
    fn sweep_2d_with_tie_groups_matches_double_sum() {
        let mut p = lcg_points(SLOT_BLOCK + 900, 2, 5).into_data();
        for i in 0..400 {
            p[2 * i + 1] = (i % 5) as f64 / 4.0; // tie groups of y
        }
        let p = PointSet::new(p, 2).unwrap();
        let f = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::Auto).unwrap();
        let s = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::DoubleSum).unwrap();
        assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-12);
    }

    /// A 2D set with tie groups in `x` and in `y`, duplicate points and
    /// coordinates 0, 1/2 and 1.
    fn tied_2d(n: usize, seed: u64) -> PointSet<'static> {
        let mut p = lcg_points(n, 2, seed).into_data();
        for i in 0..n / 5 {
            p[2 * (3 * i % n) + 1] = (i % 9) as f64 / 8.0; // y on a grid
        }
        for i in 0..n / 7 {
            p[2 * (5 * i % n)] = (i % 5) as f64 / 4.0; // x on a grid
        }
        for i in 0..n / 11 {
            let (a, b) = (7 * i % n, (7 * i + 1) % n);
            let src = [p[2 * a], p[2 * a + 1]];
            p[2 * b..2 * b + 2].copy_from_slice(&src); // duplicates
        }
        p[0] = 0.0;
        p[1] = 1.0;
        p[2] = 1.0;
        p[3] = 0.5;
        PointSet::new(p, 2).unwrap()
    }

    #[test]
    fn sweeps_2d_match_double_sum() {
        // 3000 points: several levels of the merge sort above its leaves
        // (40 rows in the unit tests), in parallel above 100 rows.
        for (n, seed) in [(1, 1), (2, 2), (13, 3), (300, 4), (3000, 5)] {
            let p = if n < 5 {
                lcg_points(n, 2, seed)
            } else {
                tied_2d(n, seed)
            };
            for kind in KINDS {
                let mut fast = [Dd::ZERO; 2];
                for (f, parallel) in fast.iter_mut().zip([false, true]) {
                    *f = sweep_2d_of(kind, &mut p.data().to_vec(), parallel);
                }
                assert_eq!(fast[0], fast[1], "{kind:?} n {n}: threads changed the bits");
                let slow = double_sum(&p, &Spec::classical(kind, 2), false);
                let rel = ((fast[0] - slow) / slow).abs().to_f64();
                assert!(rel < 1e-15, "{kind:?} n {n}: double sum rel {rel:e}");
                let f = l2_discrepancy_with(&p, kind, Par::Seq, L2Method::Auto).unwrap();
                let s = l2_discrepancy_with(&p, kind, Par::Seq, L2Method::DoubleSum).unwrap();
                assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-12);
            }
        }
    }

    /// The 2D sweep sorts the rows itself: any order of the input rows,
    /// and sorting the caller's rows in place, give the same bits, on one
    /// thread and on two.
    #[test]
    fn sweep_2d_same_bits_for_any_row_order_in_place_or_not() {
        let p = tied_2d(2000, 8);
        let mut rows: Vec<[f64; 2]> = p.iter().map(|r| [r[0], r[1]]).collect();
        rows.reverse();
        rows.rotate_left(777);
        let shuffled = PointSet::new(rows.concat(), 2).unwrap();
        for kind in KINDS {
            let w = Weights::Classical;
            let want = l2_evaluate(&p, kind, &w, L2Method::Auto, Par::Seq).unwrap();
            for par in [Par::Seq, Par::threads_n(2)] {
                let got = l2_evaluate(&shuffled, kind, &w, L2Method::Auto, par).unwrap();
                assert_eq!(got.squared_dd, want.squared_dd, "{kind:?} {par:?}");
                let mut own = shuffled.clone();
                let got = l2_evaluate_in_place(&mut own, kind, &w, L2Method::Auto, par).unwrap();
                assert_eq!(got.squared_dd, want.squared_dd, "{kind:?} {par:?} in place");
                // the same rows, sorted by y, in place
                assert_ne!(own, shuffled);
                assert!(own
                    .iter()
                    .zip(own.iter().skip(1))
                    .all(|(a, b)| a[1] <= b[1]));
                let mut a: Vec<[u64; 2]> = own
                    .iter()
                    .map(|r| [r[0].to_bits(), r[1].to_bits()])
                    .collect();
                let mut b: Vec<[u64; 2]> =
                    p.iter().map(|r| [r[0].to_bits(), r[1].to_bits()]).collect();
                a.sort_unstable();
                b.sort_unstable();
                assert_eq!(a, b, "in place lost or changed a row");
            }
        }
    }

    /// A set in `d` coordinates with tie groups in every coordinate,
    /// duplicate points and the coordinates 0, 1/2 and 1.
    fn tied(n: usize, d: usize, seed: u64) -> PointSet<'static> {
        let mut p = lcg_points(n, d, seed).into_data();
        for k in 0..d {
            for i in 0..n / (3 + k) {
                p[d * ((5 + 2 * k) * i % n) + k] = (i % (4 + k)) as f64 / (3 + k) as f64;
            }
        }
        for i in 0..n / 9 {
            let (a, b) = (7 * i % n, (7 * i + 3) % n);
            let src = p[d * a..d * a + d].to_vec();
            p[d * b..d * b + d].copy_from_slice(&src);
        }
        if n > 2 {
            p[..d].fill(0.0);
            p[d..2 * d].fill(1.0);
            p[2 * d] = 0.5;
        }
        PointSet::new(p, d).unwrap()
    }

    #[test]
    fn orthant_expansion_matches_double_sum() {
        // 700 points: several levels of the divide and conquer below and
        // above its pair-by-pair nodes, in parallel, with the lanes in
        // several passes (the unit tests' small pass memory); 6000 in 3D:
        // one lane per pass.
        for (n, d) in [
            (1, 3),
            (2, 4),
            (13, 3),
            (200, 4),
            (700, 3),
            (700, 4),
            (6000, 3),
        ] {
            let p = tied(n, d, n as u64 + d as u64);
            for kind in KINDS {
                if n == 6000 && kind != L2Kind::Centered {
                    continue;
                }
                let fast = match kind {
                    L2Kind::L2Star => orthant_sum::<StarS, 2>(&p, true),
                    L2Kind::Centered => orthant_sum::<CenteredS, 3>(&p, false),
                    L2Kind::Mixture => orthant_sum::<MixtureS, 4>(&p, true),
                    _ => orthant_sum::<WrapS, 3>(&p, false),
                };
                let slow = double_sum(&p, &Spec::classical(kind, d), false);
                let rel = ((fast - slow) / slow).abs().to_f64();
                assert!(rel < 1e-15, "{kind:?} n {n} d {d}: double sum rel {rel:e}");
                let f = l2_discrepancy_with(&p, kind, Par::Seq, L2Method::Auto).unwrap();
                let s = l2_discrepancy_with(&p, kind, Par::Seq, L2Method::DoubleSum).unwrap();
                assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn orthant_expansion_ignores_the_input_order() {
        // distinct coordinates: the double sum is the same bits for a
        // permuted set and any thread count
        let p = lcg_points(500, 4, 21);
        let mut rows: Vec<&[f64]> = p.iter().collect();
        rows.reverse();
        rows.swap(3, 400);
        let q = PointSet::new(rows.concat(), 4).unwrap();
        let a = orthant_sum::<MixtureS, 4>(&p, false);
        let b = Par::threads_n(2).install(|| orthant_sum::<MixtureS, 4>(&q, true));
        assert_eq!(a, b.unwrap());
        let a = orthant_sum::<StarS, 2>(&p, true);
        assert_eq!(a, orthant_sum::<StarS, 2>(&q, false));
    }

    #[test]
    fn poly_sweep_factors_expand_the_pair_factors() {
        // sum_p A_p(x, s) e_p(x') against the closed forms, both signs.
        fn check<F: SweepFactor<M>, const M: usize>(q: impl Fn(f64, f64) -> f64) {
            for (x, y) in [(0.3, 0.1), (0.9, 0.2), (0.5, 0.5), (0.0, 1.0), (0.7, 0.7)] {
                for (a, b) in [(x, y), (y, x)] {
                    let s = if a >= b { 1.0 } else { -1.0 };
                    let v: Dd = F::coeffs(a, s)
                        .iter()
                        .zip(F::basis(b))
                        .fold(Dd::ZERO, |acc, (&c, e)| acc + c * e);
                    assert_relative_eq!(v.to_f64(), q(a, b), max_relative = 1e-15);
                    // The sign enters only through -c s (a - b).
                    let w: Dd = F::coeffs(a, 1.0)
                        .iter()
                        .zip(F::coeffs(a, -1.0))
                        .zip(F::basis(b))
                        .fold(Dd::ZERO, |acc, ((&c, d), e)| acc + (c - d) * e);
                    let want = -2.0 * F::SLOPE * (a - b);
                    assert!((w.to_f64() - want).abs() < 1e-15, "{a} {b}");
                }
            }
        }
        let h = |x: f64| (x - 0.5).abs();
        check::<StarS, 2>(|x, y| 1.0 - x.max(y));
        check::<WrapS, 3>(|x, y| 1.5 - (x - y).abs() + (x - y) * (x - y));
        check::<CenteredS, 3>(|x, y| 1.0 + 0.5 * h(x) + 0.5 * h(y) - 0.5 * (x - y).abs());
        check::<MixtureS, 4>(|x, y| {
            let t = (x - y).abs();
            15.0 / 8.0 - 0.25 * h(x) - 0.25 * h(y) - 0.75 * t + 0.5 * t * t
        });
    }

    fn both_paths<P: PairFactor>(p: &PointSet, kind: L2Kind) {
        let spec = Spec::classical(kind, p.d());
        let order: Vec<usize> = (0..p.n()).collect();
        let mut sorted = order.clone();
        sorted.sort_by(|&a, &b| p.point(a)[0].total_cmp(&p.point(b)[0]));
        let ops = Operands::new::<P>(p, &sorted, &spec);
        let n = p.n();
        let unit = || Unit::<P> {
            ops: &ops,
            ranges: [(0, n / 2), (n / 2, n)],
            _p: std::marker::PhantomData,
        };
        let (a, b) = (unit().sums::<false>(), unit().sums::<true>());
        for r in 0..2 {
            for (x, y) in a[r].iter().zip(&b[r]) {
                assert_relative_eq!(x.to_f64(), y.to_f64(), max_relative = 1e-13);
            }
        }
    }

    #[test]
    fn fused_and_plain_kernels_agree() {
        let p = lcg_points(150, 3, 9);
        both_paths::<StarF>(&p, L2Kind::L2Star);
        both_paths::<CenteredF>(&p, L2Kind::Centered);
        both_paths::<WrapF>(&p, L2Kind::WrapAround);
        both_paths::<MixtureF>(&p, L2Kind::Mixture);
        both_paths::<UnanchoredF>(&p, L2Kind::Unanchored);
        both_paths::<SymmetricF>(&p, L2Kind::Symmetric);
        both_paths::<PeriodicF<4>>(&p, L2Kind::Periodic(4));
    }

    #[test]
    fn blocked_dominance_sums_match_brute_force() {
        // Many ties (values on a grid of 7), so tie groups cross block ends.
        let ys: Vec<f64> = (0..200u64)
            .map(|i| ((i * 2654435761) % 7) as f64 / 7.0)
            .collect();
        let (slot, last) = slots(&ys, false);
        let fy: Vec<i128> = ys.iter().map(|&y| to_fix(y)).collect();
        // and with sides: summed only, asked only, both
        let side: Vec<u8> = (0..ys.len())
            .map(|i| [INS, QRY, INS | QRY][i % 3])
            .collect();
        for (block, sides) in [1, 3, 4, 64, 1000]
            .into_iter()
            .flat_map(|b| [(b, false), (b, true)])
        {
            let vals: Vec<i128> = fy.iter().flat_map(|&f| [1, f]).collect();
            let mut acc = vec![0; vals.len()];
            let flags = sides.then_some(&side[..]);
            dominance_sums(&slot, &last, (&vals, 2), block, flags, &mut acc);
            for i in 0..ys.len() {
                let (mut c, mut s) = (0i128, 0i128);
                for j in 0..i {
                    if ys[j] <= ys[i] && (!sides || side[j] & INS != 0) {
                        c += 1;
                        s += fy[j];
                    }
                }
                if sides && side[i] & QRY == 0 {
                    (c, s) = (0, 0); // not asked: nothing added
                }
                assert_eq!(acc[2 * i..2 * i + 2], [c, s], "block {block}, position {i}");
            }
        }
    }

    #[test]
    fn from_fix_matches_the_i128_cast() {
        let mut s = 12345u64;
        for k in 0..2000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // magnitudes from 2^0 to 2^125, both signs
            let q =
                ((u128::from(s) << 64 | u128::from(s.rotate_left(17))) >> (k % 125 + 3)) as i128;
            for q in [q, -q] {
                let hi = q as f64;
                let lo = (q - hi as i128) as f64;
                let want = Dd::new(hi, lo).scale(2f64.powi(-FIX_BITS));
                let got = from_fix(q);
                let err = (got - want).abs().to_f64();
                assert!(
                    err <= want.abs().to_f64() * 1e-31,
                    "{q}: {got:?} vs {want:?}"
                );
            }
        }
        assert_eq!(from_fix(0), Dd::ZERO);
        assert_eq!(from_fix(1i128 << 100), Dd::ONE);
        assert_eq!(from_fix(-(3i128 << 99)), Dd::from(-1.5));
    }

    #[test]
    fn fixed_point_matches_float_scaling() {
        for x in [
            0.0, -0.0, 1.0, 0.5, 0.1, 1e-10, 1e-20, 3e-31, 1e-300, 0.999999, -1.0, -0.3, -1e-17,
            -3e-31,
        ] {
            assert_eq!(to_fix(x), (x * 2f64.powi(FIX_BITS)) as i128, "{x}");
        }
    }

    #[test]
    fn thread_count_invariant() {
        for p in [lcg_points(3000, 3, 11), tied_2d(3000, 12)] {
            for kind in KINDS {
                for method in [L2Method::Auto, L2Method::DoubleSum] {
                    let a = l2_discrepancy_with(&p, kind, Par::Seq, method).unwrap();
                    let b = l2_discrepancy_with(&p, kind, Par::threads_n(2), method).unwrap();
                    let c = l2_discrepancy_with(&p, kind, Par::threads_n(3), method).unwrap();
                    assert_eq!(a.squared_dd, b.squared_dd);
                    assert_eq!(a.squared_dd, c.squared_dd);
                }
            }
        }
    }
}
