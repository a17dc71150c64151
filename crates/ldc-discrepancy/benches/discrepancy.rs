//! Benchmarks of the discrepancy crate (run side by side with
//! `benches/scipy_timing.py` for the ratios against scipy).
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use ldc_core::Par;
use ldc_discrepancy::{l2_discrepancy, L2Kind, PointSet};
use std::time::Duration;

/// The first `n` unscrambled Halton points (scipy's `Halton(d, scramble=False)`).
fn halton(n: usize, d: usize) -> PointSet<'static> {
    ldc_discrepancy::sequences::halton(n, d).unwrap()
}

fn l2_family(c: &mut Criterion) {
    let mut g = c.benchmark_group("l2_n16384");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for d in [2, 5, 10] {
        let p = halton(16384, d);
        for kind in [
            L2Kind::L2Star,
            L2Kind::Centered,
            L2Kind::WrapAround,
            L2Kind::Mixture,
        ] {
            for (tn, par) in [("seq", Par::Seq), ("2threads", Par::threads_n(2))] {
                g.bench_with_input(
                    BenchmarkId::new(format!("{}_{tn}", kind.scipy_name()), d),
                    &p,
                    |b, p| b.iter(|| l2_discrepancy(p, kind, par).unwrap().squared()),
                );
            }
        }
    }
    g.finish();
}

fn l2star_2d_million(c: &mut Criterion) {
    let mut g = c.benchmark_group("l2star_2d");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let p = halton(1_000_000, 2);
    g.bench_function("n1e6_seq", |b| {
        b.iter(|| {
            l2_discrepancy(&p, L2Kind::L2Star, Par::Seq)
                .unwrap()
                .squared()
        })
    });
    let p3 = halton(100_000, 3);
    g.bench_function("3d_n1e5_seq", |b| {
        b.iter(|| {
            l2_discrepancy(&p3, L2Kind::L2Star, Par::Seq)
                .unwrap()
                .squared()
        })
    });
    g.finish();
}

criterion_group!(benches, l2_family, l2star_2d_million);
criterion_main!(benches);
