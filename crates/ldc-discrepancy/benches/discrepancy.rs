//! Benchmarks of the discrepancy crate (run side by side with
//! `benches/scipy_timing.py` for the ratios against scipy).
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_discrepancy::curve::curve_bounds;
use ldc_discrepancy::{
    curve_star_exact_2d, l2_discrepancy, CurveMeasure, CurveOptions, L2Kind, PointSet, Polyline,
};
use std::time::Duration;

/// The first `n` unscrambled Halton points (scipy's `Halton(d, scramble=False)`).
fn halton(n: usize, d: usize) -> PointSet {
    PointSet::from_rows(&ldc_discrepancy::sequences::halton(n, d)).unwrap()
}

fn polyline<const D: usize>(c: &CubeCurve<D>, length: f64) -> Polyline {
    let mut p = Polyline::new(D).unwrap();
    for (i, s) in c.polyline(length).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    p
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

fn curves(c: &mut Criterion) {
    let mut g = c.benchmark_group("curve_star");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let c2 = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let p2 = polyline(&c2, 1000.0);
    eprintln!("2D curve L = 1000: {} segments", p2.segments());
    for (tn, par) in [("seq", Par::Seq), ("2threads", Par::threads_n(2))] {
        g.bench_function(format!("exact_2d_L1000_{tn}"), |b| {
            b.iter(|| curve_star_exact_2d(&p2, par).unwrap())
        });
    }
    let c3 = CubeCurve::<3>::class_a(Direction::golden()).unwrap();
    for (length, gap) in [(100.0, 1e-3)] {
        let p3 = polyline(&c3, length);
        let opts = |par| CurveOptions {
            gap,
            budget: 200_000_000,
            par,
        };
        let r = curve_bounds(&p3, CurveMeasure::Star, opts(Par::threads_n(2))).unwrap();
        eprintln!(
            "3D curve L = {length}: {} segments, bounds [{}, {}], {} evaluations",
            p3.segments(),
            r.lower,
            r.upper,
            r.evaluations
        );
        for (tn, par) in [("seq", Par::Seq), ("2threads", Par::threads_n(2))] {
            g.bench_function(format!("certified_3d_L{length}_gap{gap:e}_{tn}"), |b| {
                b.iter(|| curve_bounds(&p3, CurveMeasure::Star, opts(par)).unwrap())
            });
        }
    }
    g.finish();
}

criterion_group!(benches, l2_family, l2star_2d_million, curves);
criterion_main!(benches);
