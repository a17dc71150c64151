//! Exact block partials (bitwise the same for every partition and merge
//! order, and equal to the in-memory exact sum), never-negative values,
//! every prefix at once (against per-prefix evaluation), the Kronecker
//! Toeplitz prefix (the case of QMCPy report QMCSoftware/qmcpy#612), updates and swaps (against
//! recomputation). docs/qmc.md sections 3-5.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use crate::qmc_kernels::{grid_points, KINDS};
use ldc_core::Par;
use ldc_discrepancy::l2_update::{l2_iterative_weighted, l2_swap_update, l2_update_weighted};
use ldc_discrepancy::{
    kronecker_prefix, l2_evaluate, l2_prefix, L2Kind, L2Method, L2Partial, PointSet, Weights,
};
use proptest::prelude::*;

fn lcg_points(n: usize, d: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n * d)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

/// Split `n` rows into blocks at random cuts, shuffle the blocks' merge
/// order, merge every single block and every pair of blocks.
fn merged(x: &[f64], d: usize, kind: L2Kind, w: &Weights, seed: u64) -> L2Partial {
    let n = x.len() / d;
    let mut s = seed | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    let mut cuts: Vec<usize> = (0..(next() % 7 + 1))
        .map(|_| (next() as usize) % n)
        .collect();
    cuts.extend([0, n]);
    cuts.sort_unstable();
    cuts.dedup();
    let blocks: Vec<PointSet> = cuts
        .windows(2)
        .map(|c| PointSet::from_slice(&x[c[0] * d..c[1] * d], d).unwrap())
        .collect();
    let mut parts = Vec::new();
    for a in 0..blocks.len() {
        parts.push(L2Partial::single_block(&blocks[a], kind, w, Par::Seq).unwrap());
        for b in a + 1..blocks.len() {
            // either order of the pair: the same terms
            let (p, q) = if next() % 2 == 0 { (a, b) } else { (b, a) };
            parts.push(L2Partial::pair_block(&blocks[p], &blocks[q], kind, w, Par::Seq).unwrap());
        }
    }
    for i in (1..parts.len()).rev() {
        parts.swap(i, (next() as usize) % (i + 1));
    }
    let mut total = parts.pop().unwrap();
    for p in &parts {
        total.merge(p).unwrap();
    }
    total
}

#[test]
fn partials_of_any_partition_give_the_same_bits() {
    let weights = [
        Weights::Classical,
        Weights::Product(vec![0.3, 1.7, 0.9]),
        Weights::Pod {
            product: vec![1.0, 0.5, 2.0],
            order: vec![1.0, 0.5, 0.25],
        },
    ];
    let d = 3;
    let x = lcg_points(200, d, 3);
    let all = PointSet::from_slice(&x, d).unwrap();
    for kind in KINDS {
        for w in &weights {
            let want = l2_evaluate(&all, kind, w, L2Method::Exact, Par::Seq).unwrap();
            let two = l2_evaluate(&all, kind, w, L2Method::Exact, Par::threads_n(2)).unwrap();
            assert_eq!(two.squared_dd, want.squared_dd, "{kind:?} threads");
            for seed in [1, 2, 3] {
                let got = merged(&x, d, kind, w, seed).finish(200).unwrap();
                assert_eq!(
                    got.squared_dd, want.squared_dd,
                    "{kind:?} {w:?} seed {seed}"
                );
            }
            // the compensated default agrees to the rounding of the terms
            // (fused or not, a factor at a time): d 2^-52 max|Q|, max|Q| <= 5^d
            let fast = l2_evaluate(&all, kind, w, L2Method::Auto, Par::Seq).unwrap();
            let scale = d as f64 * 2.3e-16 * 5f64.powi(d as i32);
            assert!(
                (fast.squared() - want.squared()).abs() < scale,
                "{kind:?} {w:?}"
            );
        }
    }
}

#[test]
fn partials_of_2000_points_match_the_in_memory_exact_sum() {
    // the CI size (10^4 points: the ignored test below)
    partition_check(2000, 4);
}

#[test]
#[ignore = "10^4 points, about 10 s at the test profile's optimisation"]
fn partials_of_10000_points_match_the_in_memory_exact_sum() {
    partition_check(10_000, 5);
}

fn partition_check(n: usize, d: usize) {
    let x = lcg_points(n, d, 11);
    let all = PointSet::from_slice(&x, d).unwrap();
    for kind in [L2Kind::Centered, L2Kind::Periodic(2)] {
        let w = Weights::Classical;
        let want = l2_evaluate(&all, kind, &w, L2Method::Exact, Par::threads_n(2)).unwrap();
        let got = merged(&x, d, kind, &w, n as u64).finish(n).unwrap();
        assert_eq!(got.squared_dd, want.squared_dd, "{kind:?}");
    }
}

#[test]
fn merging_refuses_other_kernels_and_finish_counts_the_points() {
    let a = PointSet::new(vec![0.1, 0.2, 0.3, 0.4], 2).unwrap();
    let w = Weights::Classical;
    let mut cd = L2Partial::single_block(&a, L2Kind::Centered, &w, Par::Seq).unwrap();
    let wd = L2Partial::single_block(&a, L2Kind::WrapAround, &w, Par::Seq).unwrap();
    assert!(cd.merge(&wd).is_err());
    let e = cd.finish(3).unwrap_err().to_string();
    assert!(e.contains("n = 3") && e.contains("hold 2"), "{e}");
    assert!(cd.finish(2).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// D^2 is a squared norm; the sums are exact or compensated, so no
    /// value comes out negative (the 10^5-set version: the ignored test).
    #[test]
    fn no_value_is_negative(d in 1usize..6, n in 1usize..24, seed in any::<u64>(), g in 0.0f64..3.0) {
        let x = lcg_points(n, d, seed);
        let set = PointSet::new(x, d).unwrap();
        for kind in KINDS {
            for w in [Weights::Classical, Weights::Product(vec![g; d])] {
                for m in [L2Method::Auto, L2Method::Exact] {
                    let v = l2_evaluate(&set, kind, &w, m, Par::Seq).unwrap();
                    prop_assert!(v.squared() >= 0.0, "{:?} {:?} {:?}: {}", kind, w, m, v.squared());
                    prop_assert!(!v.root().is_nan());
                }
            }
        }
    }
}

#[test]
#[ignore = "10^5 random sets, about a minute"]
fn no_value_is_negative_over_100000_sets() {
    for seed in 0..100_000u64 {
        let d = 1 + (seed % 5) as usize;
        let n = 1 + (seed / 5 % 40) as usize;
        let set = PointSet::new(lcg_points(n, d, seed), d).unwrap();
        for kind in KINDS {
            let v = l2_evaluate(&set, kind, &Weights::Classical, L2Method::Auto, Par::Seq).unwrap();
            assert!(v.squared() >= 0.0, "seed {seed} {kind:?}");
        }
    }
}

#[test]
fn every_prefix_equals_the_value_of_that_prefix() {
    let d = 3;
    let x = lcg_points(120, d, 21);
    let all = PointSet::from_slice(&x, d).unwrap();
    for kind in KINDS {
        let w = Weights::Product(vec![0.8, 1.0, 1.3]);
        let pre = l2_prefix(&all, kind, &w, Par::threads_n(2)).unwrap();
        assert_eq!(pre.len(), 120);
        for k in [1, 2, 17, 64, 120] {
            let p = PointSet::from_slice(&x[..k * d], d).unwrap();
            let exact = l2_evaluate(&p, kind, &w, L2Method::Exact, Par::Seq).unwrap();
            assert_eq!(pre[k - 1], exact.squared_dd, "{kind:?} k = {k}");
            let fast = l2_evaluate(&p, kind, &w, L2Method::Auto, Par::Seq).unwrap();
            assert!(
                (pre[k - 1].to_f64() - fast.squared()).abs() < 1e-13,
                "{kind:?} k = {k}"
            );
        }
    }
}

/// `x_a = {s + a alpha}`.
fn kronecker(alpha: &[f64], shift: &[f64], n: usize) -> Vec<f64> {
    (0..n)
        .flat_map(|a| {
            alpha
                .iter()
                .zip(shift)
                .map(move |(&g, &s)| (s + a as f64 * g).fract())
        })
        .collect()
}

#[test]
fn kronecker_prefix_equals_the_pairwise_values_and_ignores_the_shift() {
    // QMCSoftware/qmcpy#612: a randomly shifted Kronecker set, d = 3, n = 32,
    // periodic kernel. The pairwise values of shifted copies agree with the
    // unshifted ones and with the O(n d) prefix, and none is negative.
    let alpha = [0.7548776662466927, 0.5698402909980532, 0.4301597090019468];
    for kind in [L2Kind::Periodic(2), L2Kind::Periodic(4), L2Kind::WrapAround] {
        let w = Weights::Classical;
        let toeplitz = kronecker_prefix(&alpha, 32, kind, &w).unwrap();
        let zero = PointSet::new(kronecker(&alpha, &[0.0; 3], 32), 3).unwrap();
        let direct = l2_prefix(&zero, kind, &w, Par::Seq).unwrap();
        for (k, (a, b)) in toeplitz.iter().zip(&direct).enumerate() {
            assert!(a.to_f64() >= 0.0, "{kind:?} k = {k}");
            assert!((a.to_f64() - b.to_f64()).abs() < 1e-13, "{kind:?} k = {k}");
        }
        let mut s = 7u64;
        for _ in 0..25 {
            let shift: Vec<f64> = (0..3)
                .map(|_| {
                    s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
                    (s >> 11) as f64 / (1u64 << 53) as f64
                })
                .collect();
            let p = PointSet::new(kronecker(&alpha, &shift, 32), 3).unwrap();
            let v = l2_evaluate(&p, kind, &w, L2Method::Auto, Par::Seq).unwrap();
            assert!(v.squared() >= 0.0);
            assert!(
                (v.squared() - toeplitz[31].to_f64()).abs() < 1e-13,
                "{kind:?}"
            );
        }
    }
    // a rank-1 lattice: alpha = z / N; other kernels are refused
    let lat = kronecker_prefix(
        &[1.0 / 89.0, 55.0 / 89.0],
        89,
        L2Kind::Periodic(2),
        &Weights::Classical,
    )
    .unwrap();
    let pts = PointSet::new(kronecker(&[1.0 / 89.0, 55.0 / 89.0], &[0.0, 0.0], 89), 2).unwrap();
    let want = l2_evaluate(
        &pts,
        L2Kind::Periodic(2),
        &Weights::Classical,
        L2Method::Exact,
        Par::Seq,
    )
    .unwrap();
    assert!((lat[88].to_f64() - want.squared()).abs() < 1e-13);
    let e = kronecker_prefix(&alpha, 32, L2Kind::Centered, &Weights::Classical).unwrap_err();
    assert!(e.to_string().contains("shift-invariant"));
    assert!(kronecker_prefix(&alpha, 0, L2Kind::Periodic(2), &Weights::Classical).is_err());
}

#[test]
fn updates_and_swaps_equal_recomputation_for_every_kernel() {
    let d = 3;
    let x = grid_points(41, d, 4);
    let w = Weights::Product(vec![0.5, 1.5, 1.0]);
    let p = PointSet::from_slice(&x[..40 * d], d).unwrap();
    let q = PointSet::from_slice(&x, d).unwrap();
    for kind in KINDS {
        let start = l2_iterative_weighted(&p, kind, &w, Par::Seq).unwrap();
        let got = l2_update_weighted(&x[40 * d..], &p, start, &w).unwrap();
        let want = l2_evaluate(&q, kind, &w, L2Method::Auto, Par::Seq).unwrap();
        // terms up to ~65 (P6, weight 1.5): rounding 3 x 2^-52 x 65 per term
        assert!(
            (got.squared() - want.squared()).abs() < 1e-13,
            "{kind:?} update"
        );
        let now = l2_evaluate(&p, kind, &w, L2Method::Auto, Par::Seq).unwrap();
        let after = l2_swap_update(&p, 3, 17, 2, now, &w).unwrap();
        let mut y = x[..40 * d].to_vec();
        y.swap(3 * d + 2, 17 * d + 2);
        let r = PointSet::new(y, d).unwrap();
        let want = l2_evaluate(&r, kind, &w, L2Method::Auto, Par::Seq).unwrap();
        assert!(
            (after.squared() - want.squared()).abs() < 1e-13,
            "{kind:?} swap"
        );
    }
    assert!(l2_swap_update(
        &p,
        40,
        1,
        0,
        l2_evaluate(&p, L2Kind::Centered, &w, L2Method::Auto, Par::Seq).unwrap(),
        &w
    )
    .is_err());
}

#[test]
fn the_swap_search_lowers_the_value_and_keeps_the_columns() {
    use ldc_discrepancy::l2_update::{l2_optimize_swaps, SwapSearch};
    let d = 3;
    // a Latin hypercube: column k is a permutation of (i + 1/2) / n
    let n = 50;
    let mut x = vec![0.0; n * d];
    for k in 0..d {
        for i in 0..n {
            x[i * d + k] = (((i * (2 * k + 3)) % n) as f64 + 0.5) / n as f64;
        }
    }
    for kind in [L2Kind::Centered, L2Kind::Periodic(2), L2Kind::Symmetric] {
        let w = Weights::Classical;
        let start = l2_evaluate(
            &PointSet::from_slice(&x, d).unwrap(),
            kind,
            &w,
            L2Method::Auto,
            Par::Seq,
        )
        .unwrap();
        let mut y = x.clone();
        let search = SwapSearch {
            seed: 5,
            ..SwapSearch::default()
        };
        let v = l2_optimize_swaps(&mut y, d, kind, &w, search, Par::Seq).unwrap();
        assert!(v.squared() < start.squared(), "{kind:?}");
        let again = l2_evaluate(
            &PointSet::from_slice(&y, d).unwrap(),
            kind,
            &w,
            L2Method::Auto,
            Par::Seq,
        )
        .unwrap();
        // the running value is the sum of the accepted updates (each ~1e-16)
        assert!((v.squared() - again.squared()).abs() < 1e-13, "{kind:?}");
        for k in 0..d {
            let col = |z: &[f64]| {
                let mut c: Vec<u64> = (0..n).map(|i| z[i * d + k].to_bits()).collect();
                c.sort_unstable();
                c
            };
            assert_eq!(col(&x), col(&y));
        }
    }
}
