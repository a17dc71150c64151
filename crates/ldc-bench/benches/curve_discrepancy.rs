//! Benchmarks of the curve discrepancy (goals: exact 2D star and
//! certified 3D star to a gap of 1e-4 in under a second; exact 2D extreme).
//! The large 3D case (L = 830, 1402 segments, 70k cells, about 1.5 s of CPU
//! time: 0.8 s on 2 threads) runs only with `LDC_BENCH_LARGE=1`.
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, Criterion};
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_discrepancy::curve::{curve_bounds, curve_exact_2d_cells, curve_extreme_exact_2d};
use ldc_discrepancy::{curve_star_exact_2d, CurveMeasure, CurveOptions, Polyline};
use std::time::Duration;

fn polyline<const D: usize>(c: &CubeCurve<D>, length: f64) -> Polyline {
    let mut p = Polyline::new(D).unwrap();
    for (i, s) in c.polyline(length).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    p
}

fn pars() -> [(&'static str, Par); 2] {
    [("seq", Par::Seq), ("2threads", Par::threads_n(2))]
}

fn opts(gap: f64, par: Par) -> CurveOptions {
    CurveOptions {
        gap,
        budget: ldc_discrepancy::Budget::work(200_000_000),
        par,
    }
}

fn star_2d(c: &mut Criterion) {
    let mut g = c.benchmark_group("curve_star_2d");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let c2 = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let p2 = polyline(&c2, 1000.0);
    eprintln!("2D curve L = 1000: {} segments", p2.segments());
    for (tn, par) in pars() {
        g.bench_function(format!("exact_2d_L1000_{tn}"), |b| {
            b.iter(|| curve_star_exact_2d(&p2, &opts(1e-4, par)).unwrap())
        });
    }
    g.finish();
}

fn star_3d(c: &mut Criterion) {
    let mut g = c.benchmark_group("curve_star_3d");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let c3 = CubeCurve::<3>::class_a(Direction::golden()).unwrap();
    let mut cases = vec![(100.0, 1e-3), (100.0, 1e-4)];
    if std::env::var_os("LDC_BENCH_LARGE").is_some() {
        cases.push((830.0, 1e-4));
    }
    for (length, gap) in cases {
        let p3 = polyline(&c3, length);
        let r = curve_bounds(&p3, CurveMeasure::Star, &opts(gap, Par::threads_n(2))).unwrap();
        eprintln!(
            "3D curve L = {length}: {} segments, bounds [{}, {}], {} cells",
            p3.segments(),
            r.lower,
            r.upper,
            r.work
        );
        for (tn, par) in pars() {
            g.bench_function(format!("certified_3d_L{length}_gap{gap:e}_{tn}"), |b| {
                b.iter(|| curve_bounds(&p3, CurveMeasure::Star, &opts(gap, par)).unwrap())
            });
        }
    }
    g.finish();
}

fn extreme_2d(c: &mut Criterion) {
    // the direct algorithm (extreme2d) side by side with the cell engine
    // (41 segments); larger curves (96 and 201 segments, direct only) with
    // LDC_BENCH_LARGE=1 (392 segments, L = 285, take about 30 s: not benched)
    let mut g = c.benchmark_group("curve_extreme_2d");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let c2 = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let mut lengths = vec![30.0];
    if std::env::var_os("LDC_BENCH_LARGE").is_some() {
        lengths.extend([70.0, 146.0]);
    }
    for length in lengths {
        let p = polyline(&c2, length);
        let r = curve_extreme_exact_2d(&p, &opts(1e-4, Par::threads_n(2))).unwrap();
        eprintln!(
            "2D extreme L = {length}: {} segments, exact {} (work {})",
            p.segments(),
            r.upper,
            r.work
        );
        for (tn, par) in pars() {
            g.bench_function(format!("direct_extreme_2d_L{length}_{tn}"), |b| {
                b.iter(|| curve_extreme_exact_2d(&p, &opts(1e-4, par)).unwrap())
            });
            if length <= 30.0 {
                g.bench_function(format!("cells_extreme_2d_L{length}_{tn}"), |b| {
                    b.iter(|| {
                        curve_exact_2d_cells(&p, CurveMeasure::Extreme, &opts(1e-4, par)).unwrap()
                    })
                });
            }
        }
    }
    g.finish();
}

criterion_group!(benches, star_2d, star_3d, extreme_2d);
criterion_main!(benches);
