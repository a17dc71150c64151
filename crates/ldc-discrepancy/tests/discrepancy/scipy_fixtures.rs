//! Cross-check against scipy.stats.qmc.discrepancy values generated once by
//! `tests/discrepancy/fixtures/gen_scipy.py` (committed beside the CSV).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use crate::common;

use ldc_core::Par;
use ldc_discrepancy::{l2_discrepancy, L2Kind, PointSet};

#[test]
fn agrees_with_scipy_fixtures() {
    let text = include_str!("fixtures/scipy_l2.csv");
    let mut count = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (d, n): (usize, usize) = (f[0].parse().unwrap(), f[1].parse().unwrap());
        let kind = match f[2] {
            "L2-star" => L2Kind::L2Star,
            "CD" => L2Kind::Centered,
            "WD" => L2Kind::WrapAround,
            "MD" => L2Kind::Mixture,
            m => panic!("unknown method {m}"),
        };
        let want: f64 = f[3].parse().unwrap();
        let (_, _, flat) = common::halton(n, d);
        let p = PointSet::new(flat, d).unwrap();
        let got = l2_discrepancy(&p, kind, Par::Seq).unwrap().scipy();
        // scipy's naive n^2 summation: ~1e-9 relative at these sizes
        assert!(
            ((got - want) / want).abs() < 1e-7,
            "{line}: ours {got}, scipy {want}"
        );
        count += 1;
    }
    assert_eq!(count, 28);
}
