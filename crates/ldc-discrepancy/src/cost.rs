//! Cost estimates of the measures that have no bounds to return when a
//! budget runs out (the L2 family and the ergodic metric): a caller (the
//! command line) compares the estimate with its budget and refuses up
//! front instead of running past it.
//!
//! Each estimate is `operations(n, d, ...) * seconds per operation /
//! threads`, with the operation count of the algorithm that would run and
//! a rate measured by `cargo run --release --example calibrate -p
//! ldc-discrepancy` (which prints each measured time beside its
//! estimate). The rates are upper-side: 1.5 times what that example
//! measured on the development machine (2 cores, idle, release build, one
//! thread, 2026-12-15); a machine under load is slower, and the estimate is
//! meant for refusing runs of minutes, not for timing runs of
//! milliseconds.

use crate::ergodic::ErgodicParams;
use crate::l2::{Algorithm, L2Kind, L2Method, Weights};
use ldc_core::Par;
use std::time::Duration;

/// Seconds per pair and coordinate of the `O(n^2 d)` double sum (one
/// product factor of `q(x_i, x_j)` and its share of the compensated sum;
/// measured 2.1e-10 for centered, 1.0e-10 for L2-star at n = 4000, d = 6).
pub const L2_PAIR_RATE: f64 = 3.0e-10;
/// Seconds per pair of the exact pair loop beyond its coordinates' factors
/// (the superaccumulator's addition): the exact loop measured 4.2 times the
/// compensated double sum at n = 16384, d = 5 (the `qmc_n16384_d5` bench),
/// about 4.4e-9 s per pair at the measured 2.1e-10 per pair and coordinate,
/// of which the factors are 1.5e-9 at [`L2_PAIR_RATE`].
pub const L2_EXACT_PAIR_RATE: f64 = 3.0e-9;
/// Seconds per `n log2 n` of the 2D L2-star sweep (the merge sort of
/// docs/qmc.md section 9; measured on one thread 4.4e-8 at n = 400000,
/// 2026-12-25).
pub const L2_STAR_SWEEP_RATE: f64 = 5.0e-8;
/// Seconds per `n log2 n` of the 2D sweep of centered, wrap-around and
/// mixture (measured on one thread for mixture, the slowest: 1.03e-7 at
/// n = 400000 and 1.05e-7 at n = 10^7, 2026-12-25; centered 5.8e-8).
pub const L2_SWEEP_RATE: f64 = 1.2e-7;
/// Seconds per lane and level of the orthant expansion of `d = 3, 4`
/// ([`orthant_ops`]), upper-side: measured on one thread 3.9e-9 for
/// L2-star and 4.5e-9 for centered at n = 200000, d = 3, and 8.4e-9 for
/// mixture at n = 50000, d = 4 (2026-12-24, when the double sum measured
/// 2.2 times its rate above), and at n = 10^7, d = 3, L2-star 112 s on two
/// threads, which is 4.6e-9 of this model's operations per thread.
pub const L2_ORTHANT_RATE: f64 = 5.0e-9;

/// Operations of the orthant expansion (docs/qmc.md section 8) on `n`
/// points in `d` coordinates of a kernel of `m` basis functions: per point
/// and subset `S` of the coordinates its `m^(d-|S|) 2^|S|` lanes, times
/// `log2(n)^(|S|-1)` levels of the divide and conquer where `|S| >= 2`.
pub(crate) fn orthant_ops(n: usize, d: usize, m: usize) -> f64 {
    let (nf, lg) = (n as f64, (n as f64).max(2.0).log2());
    (0..=d)
        .map(|s| {
            let subsets = (1..=s).fold(1.0, |c, i| c * (d + 1 - i) as f64 / i as f64);
            let lanes = (m as f64).powi((d - s) as i32) * 2f64.powi(s as i32);
            subsets * lanes * lg.powi(s.max(1) as i32 - 1)
        })
        .sum::<f64>()
        * nf
}

/// Seconds of the `O(n^2 d)` double sum on one thread.
pub(crate) fn double_sum_seconds(n: usize, d: usize) -> f64 {
    L2_PAIR_RATE * 0.5 * (n as f64).powi(2) * d as f64
}
/// Seconds per coefficient and point of the ergodic metric of a point set
/// (the product of the point's cosine tables; measured 4.6e-9 at d = 4).
pub const ERGODIC_POINT_RATE: f64 = 7.0e-9;
/// Seconds per point, coordinate and mode of the ergodic metric's cosine
/// tables (measured 1.4e-8 from the d = 2 case, where they are a third of
/// the time).
pub const ERGODIC_TABLE_RATE: f64 = 2.0e-8;
/// Seconds per coefficient, segment and sign pattern of the ergodic metric
/// of a polyline (a cosine and a sine each; measured 2.7e-8 at d = 2,
/// 3.7e-8 at d = 4).
pub const ERGODIC_SEGMENT_RATE: f64 = 5.5e-8;

fn seconds(s: f64, par: Par) -> Duration {
    let s = s / par.threads().max(1) as f64;
    Duration::try_from_secs_f64(s).unwrap_or(Duration::MAX)
}

/// Estimated wall-clock time of [`crate::l2_discrepancy`] (`kind`) on `n`
/// points in `d` dimensions with `par` threads.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{l2_cost_estimate, L2Kind};
/// // the 2D sweep is O(n log n); the double sum of d = 12 is O(n^2 d)
/// assert!(l2_cost_estimate(1_000_000, 2, L2Kind::L2Star, Par::Seq).as_secs_f64() < 10.0);
/// assert!(l2_cost_estimate(200_000, 12, L2Kind::Centered, Par::Seq).as_secs() > 60);
/// ```
pub fn l2_cost_estimate(n: usize, d: usize, kind: L2Kind, par: Par) -> Duration {
    l2_cost_estimate_with(n, d, kind, &Weights::Classical, L2Method::Auto, par)
}

/// [`l2_cost_estimate`] of [`crate::l2_evaluate`] with `weights` and `method`
/// (POD weights cost `O(d^2)` per pair, the exact sum a superaccumulator
/// addition per pair).
pub fn l2_cost_estimate_with(
    n: usize,
    d: usize,
    kind: L2Kind,
    weights: &Weights,
    method: L2Method,
    par: Par,
) -> Duration {
    let nf = n as f64;
    let lg = nf.max(2.0).log2();
    let classical = matches!(weights, Weights::Classical);
    let pod = matches!(weights, Weights::Pod { .. });
    let per_pair = if pod { (d * (d + 1)) as f64 } else { d as f64 };
    let s = match Algorithm::of(kind, n, d, method, classical, pod) {
        Algorithm::StarSweep2d => L2_STAR_SWEEP_RATE * nf * lg,
        Algorithm::PolySweep2d => L2_SWEEP_RATE * nf * lg,
        Algorithm::Orthant(m) => L2_ORTHANT_RATE * orthant_ops(n, d, m),
        Algorithm::DoubleSum => double_sum_seconds(n, d),
        Algorithm::PairLoop => 0.5 * nf * nf * (L2_PAIR_RATE * per_pair + L2_EXACT_PAIR_RATE),
    };
    seconds(s, par)
}

/// What the ergodic metric is computed of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErgodicInput {
    /// [`crate::ergodic_points`] of `n` points.
    Points,
    /// [`crate::ergodic_polyline`] of `n` segments.
    Polyline,
}

/// Estimated wall-clock time of the ergodic metric of `n` points or
/// segments in `d` dimensions: `modes^d` coefficients, each a sum over
/// the input (for a polyline, over `2^(d-1)` sign patterns per segment),
/// and for points the cosine tables, `modes` per coordinate and point.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{ergodic_cost_estimate, ErgodicInput, ErgodicParams};
/// let p = ErgodicParams::default(); // 10 modes per axis
/// assert!(ergodic_cost_estimate(1000, 2, p, ErgodicInput::Points, Par::Seq).as_secs_f64() < 1.0);
/// assert!(ergodic_cost_estimate(200_000, 6, p, ErgodicInput::Points, Par::Seq).as_secs() > 60);
/// ```
pub fn ergodic_cost_estimate(
    n: usize,
    d: usize,
    params: ErgodicParams,
    input: ErgodicInput,
    par: Par,
) -> Duration {
    let coeffs = (params.modes as f64).powi(d.min(i32::MAX as usize) as i32);
    let nf = n as f64;
    let s = match input {
        ErgodicInput::Points => {
            nf * (ERGODIC_POINT_RATE * coeffs + ERGODIC_TABLE_RATE * (d * params.modes) as f64)
        }
        ErgodicInput::Polyline => {
            let patterns = 2f64.powi(d.saturating_sub(1).min(1023) as i32);
            ERGODIC_SEGMENT_RATE * coeffs * nf * patterns
        }
    };
    seconds(s, par)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_grow_with_the_work_and_shrink_with_threads() {
        let one = l2_cost_estimate(10_000, 5, L2Kind::Centered, Par::Seq);
        let four = l2_cost_estimate(20_000, 5, L2Kind::Centered, Par::Seq);
        // the double sum is quadratic in n
        let r = four.as_secs_f64() / one.as_secs_f64();
        assert!((r - 4.0).abs() < 1e-9, "{r}");
        let two = l2_cost_estimate(10_000, 5, L2Kind::Centered, Par::threads_n(2));
        assert!((one.as_secs_f64() / two.as_secs_f64() - 2.0).abs() < 1e-9);
        // the sweeps are far cheaper than the double sum at the same n
        let sweep = l2_cost_estimate(100_000, 2, L2Kind::Mixture, Par::Seq);
        let dsum = l2_cost_estimate(100_000, 4, L2Kind::Mixture, Par::Seq);
        assert!(sweep * 20 < dsum);
        // huge inputs saturate instead of overflowing
        let p = ErgodicParams { modes: 1000 };
        let e = ergodic_cost_estimate(usize::MAX, 400, p, ErgodicInput::Polyline, Par::Seq);
        assert_eq!(e, Duration::MAX);
        let a = ergodic_cost_estimate(
            100,
            3,
            ErgodicParams::default(),
            ErgodicInput::Points,
            Par::Seq,
        );
        let b = ergodic_cost_estimate(
            100,
            3,
            ErgodicParams::default(),
            ErgodicInput::Polyline,
            Par::Seq,
        );
        assert!(a < b);
    }
}
