//! Property tests of the point-set measures: permutation and thread-count invariance.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ldc_core::Par;
use ldc_discrepancy::{
    ergodic_points, l2_discrepancy_with, ErgodicParams, L2Kind, L2Method, PointSet,
};
use proptest::prelude::*;

const KINDS: [L2Kind; 4] = [
    L2Kind::L2Star,
    L2Kind::Centered,
    L2Kind::WrapAround,
    L2Kind::Mixture,
];

fn arb_set() -> impl Strategy<Value = (usize, Vec<f64>, u64)> {
    (1usize..5).prop_flat_map(|d| {
        (
            Just(d),
            proptest::collection::vec(0.0f64..=1.0, d..(80 * d)).prop_map(move |mut v| {
                v.truncate(v.len() / d * d);
                v
            }),
            any::<u64>(),
        )
    })
}

fn permute(v: &[f64], d: usize, seed: u64) -> Vec<f64> {
    let n = v.len() / d;
    let mut idx: Vec<usize> = (0..n).collect();
    let mut s = seed | 1;
    for i in (1..n).rev() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        idx.swap(i, (s % (i as u64 + 1)) as usize);
    }
    idx.iter()
        .flat_map(|&i| v[i * d..(i + 1) * d].to_vec())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn permutation_and_threads((d, v, seed) in arb_set()) {
        let p = PointSet::new(v.clone(), d).unwrap();
        let q = PointSet::new(permute(&v, d, seed), d).unwrap();
        for kind in KINDS {
            for method in [L2Method::Auto, L2Method::DoubleSum] {
                let a = l2_discrepancy_with(&p, kind, Par::Seq, method).unwrap();
                let b = l2_discrepancy_with(&q, kind, Par::Seq, method).unwrap();
                let c = l2_discrepancy_with(&p, kind, Par::threads_n(2), method).unwrap();
                // the sum order changes with the permutation: agreement to rounding of
                // the terms, scaled by the size of the terms (not of the small result)
                let scale = 3f64.powi(d as i32);
                prop_assert!((a.squared() - b.squared()).abs() <= 1e-14 * scale, "{kind:?}");
                prop_assert_eq!(a.squared_dd, c.squared_dd);
                prop_assert!(a.squared() >= -1e-15);
            }
        }
        let params = ErgodicParams { modes: 4 };
        let e1 = ergodic_points(&p, params, Par::Seq).unwrap();
        let e2 = ergodic_points(&q, params, Par::threads_n(2)).unwrap();
        prop_assert!((e1 - e2).abs() <= 1e-14 * (1.0 + e1));
    }
}
