//! Benchmarks of the discrepancy crate (run side by side with
//! `benches/scipy_timing.py` for the ratios against scipy).
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use ldc_core::Par;
use ldc_discrepancy::{
    kronecker_prefix, l2_discrepancy, l2_discrepancy_with, l2_evaluate, L2Kind, L2Method, PointSet,
    Weights,
};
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
    // the orthant expansion beside the double sum it replaces (docs/qmc.md
    // section 8), one thread
    for (n, d, kind) in [(30_000, 3, L2Kind::Centered), (20_000, 4, L2Kind::Mixture)] {
        let p = halton(n, d);
        for method in [L2Method::Auto, L2Method::DoubleSum] {
            let name = format!("{}d_n{n}_{}_{method:?}", d, kind.scipy_name());
            g.bench_function(name, |b| {
                b.iter(|| {
                    l2_discrepancy_with(&p, kind, Par::Seq, method)
                        .unwrap()
                        .squared()
                })
            });
        }
    }
    g.finish();
}

/// The QMC kernels beside CD at n = 16384, d = 5, one thread (issue: each
/// within 1.5x of CD's time), with product weights, POD weights and the
/// exact sum.
fn qmc_kernels(c: &mut Criterion) {
    let mut g = c.benchmark_group("qmc_n16384_d5");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    let p = halton(16384, 5);
    let prod = Weights::Product(vec![1.0, 0.5, 0.25, 0.125, 0.0625]);
    let pod = Weights::Pod {
        product: vec![1.0, 0.5, 0.25, 0.125, 0.0625],
        order: vec![1.0, 0.5, 0.25, 0.125, 0.0625],
    };
    for kind in [
        L2Kind::Centered,
        L2Kind::Unanchored,
        L2Kind::Symmetric,
        L2Kind::Periodic(2),
        L2Kind::Periodic(4),
        L2Kind::Periodic(6),
    ] {
        let runs = [
            ("classical", &Weights::Classical, L2Method::Auto),
            ("product", &prod, L2Method::Auto),
            ("pod", &pod, L2Method::Auto),
            ("exact", &Weights::Classical, L2Method::Exact),
        ];
        for (name, w, m) in runs {
            g.bench_function(format!("{}_{name}", kind.scipy_name()), |b| {
                b.iter(|| l2_evaluate(&p, kind, w, m, Par::Seq).unwrap().squared())
            });
        }
    }
    g.finish();
}

/// Every prefix of 2^20 Kronecker points in d = 10, periodic kernel (the
/// O(n d) Toeplitz pass; issue: under 1 s).
fn kronecker_prefixes(c: &mut Criterion) {
    let mut g = c.benchmark_group("kronecker_prefix");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let alpha: Vec<f64> = [2.0f64, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0, 29.0]
        .iter()
        .map(|p| p.sqrt().fract())
        .collect();
    g.bench_function("n2p20_d10_P2", |b| {
        b.iter(|| {
            kronecker_prefix(&alpha, 1 << 20, L2Kind::Periodic(2), &Weights::Classical)
                .unwrap()
                .len()
        })
    });
    g.finish();
}

criterion_group!(
    benches,
    l2_family,
    l2star_2d_million,
    qmc_kernels,
    kronecker_prefixes
);
criterion_main!(benches);
