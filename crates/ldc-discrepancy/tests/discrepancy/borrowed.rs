//! A borrowed point set gives bitwise the same results as an owned one
//! (`PointSet::borrowed` against `PointSet::new` on the same buffer), for
//! every measure that takes a point set.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ldc_core::Par;
use ldc_discrepancy::sequences::halton;
use ldc_discrepancy::star::{star_bounds, star_exact, star_heuristic};
use ldc_discrepancy::{
    ergodic_points, l2_discrepancy, ErgodicParams, L2Kind, PointSet, StarOptions,
};

#[test]
fn borrowed_and_owned_agree_bitwise() {
    for (n, d) in [(257, 1), (300, 2), (120, 3), (60, 5)] {
        let buf = halton(n, d).unwrap().into_data();
        let owned = PointSet::new(buf.clone(), d).unwrap();
        let borrowed = PointSet::borrowed(&buf, d).unwrap();
        assert_eq!(owned, borrowed);
        for kind in [
            L2Kind::L2Star,
            L2Kind::Centered,
            L2Kind::WrapAround,
            L2Kind::Mixture,
        ] {
            let a = l2_discrepancy(&owned, kind, Par::Seq).unwrap();
            let b = l2_discrepancy(&borrowed, kind, Par::Seq).unwrap();
            assert_eq!(a, b, "{kind:?} n={n} d={d}");
        }
        let opts = StarOptions::default();
        if d <= 3 {
            let a = star_exact(&owned, &opts).unwrap();
            let b = star_exact(&borrowed, &opts).unwrap();
            assert_eq!(a, b, "star exact n={n} d={d}");
        }
        let a = star_bounds(&owned, &opts).unwrap();
        let b = star_bounds(&borrowed, &opts).unwrap();
        assert_eq!(a, b, "star bounds n={n} d={d}");
        let a = star_heuristic(&owned, &opts).unwrap();
        let b = star_heuristic(&borrowed, &opts).unwrap();
        assert_eq!(a, b, "star heuristic n={n} d={d}");
        let e = ErgodicParams::default();
        let a = ergodic_points(&owned, e, Par::Seq).unwrap();
        let b = ergodic_points(&borrowed, e, Par::Seq).unwrap();
        assert_eq!(a.to_bits(), b.to_bits(), "ergodic n={n} d={d}");
    }
}
