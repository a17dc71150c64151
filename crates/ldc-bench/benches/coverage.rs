//! Benchmarks of the coverage measures and of SMC (docs/coverage.md,
//! section Cost). Targets: every measure of a path of 10^5 segments at
//! r = 0.001 in under 1 s per core; 10^5 SMC steps (K = 10) in under 1 s.
//! Give the load average (`uptime`) beside the numbers.
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use ldc_core::Par;
use ldc_coverage::*;
use ldc_cube::{CubeCurve, Direction};
use std::time::Duration;

/// The golden billiard (class C) from the origin, sampled every `ds`
/// along its length `l`: `l / ds` segments.
fn billiard(l: f64, ds: f64) -> Path {
    let c = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
    let n = (l / ds).round() as usize;
    let s: Vec<f64> = (0..=n).map(|i| i as f64 * ds).collect();
    let pts: Vec<[f64; 2]> = s
        .iter()
        .map(|&v| {
            let p = c.position(v);
            [p[0], p[1]]
        })
        .collect();
    Path::from_rows(&s, &pts).unwrap()
}

fn walk(mean: f64, length: f64) -> Path {
    let o = BaselineOptions {
        radius: 0.001,
        length,
        run_mean: mean,
        seed: 1,
        ..Default::default()
    };
    baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).unwrap()
}

fn smc_path(steps: usize, r: f64) -> Path {
    let o = BaselineOptions {
        radius: r,
        length: steps as f64 * r / 4.0,
        ..Default::default()
    };
    baseline(Pattern::Smc, &o, &Domain::UnitSquare).unwrap()
}

fn measures(c: &mut Criterion) {
    let mut g = c.benchmark_group("coverage_1e5_segments_r0.001");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    let r = 0.001;
    let cases = [
        // tau = 2 r L: 2 for L = 1000
        ("billiard_L1000", billiard(1000.0, 0.01)),
        ("walk_L1000", walk(0.01, 1000.0)),
        ("smc_L25", smc_path(100_000, r)),
    ];
    for (name, path) in &cases {
        eprintln!("{name}: {} rows, length {}", path.rows(), path.length());
        for (tn, par) in [("seq", Par::Seq), ("2threads", Par::threads_n(2))] {
            let o = CoverageOptions {
                radius: r,
                par,
                ..Default::default()
            };
            let rep = coverage(path, &Domain::UnitSquare, &o).unwrap();
            eprintln!(
                "  {tn}: pixels {} passes {} work {} worst error {:.1e}",
                rep.accuracy.pixels,
                rep.accuracy.passes,
                rep.accuracy.work,
                rep.accuracy
                    .coverage
                    .iter()
                    .map(|b| b.error)
                    .fold(0.0, f64::max)
            );
            g.bench_with_input(BenchmarkId::new(*name, tn), path, |b, p| {
                b.iter(|| coverage(p, &Domain::UnitSquare, &o).unwrap())
            });
        }
        // the raster alone: the ergodic metric with one mode costs nothing
        let o = CoverageOptions {
            radius: r,
            par: Par::Seq,
            modes: 1,
            ..Default::default()
        };
        g.bench_with_input(BenchmarkId::new(*name, "seq_raster_only"), path, |b, p| {
            b.iter(|| coverage(p, &Domain::UnitSquare, &o).unwrap())
        });
    }
    g.finish();
}

fn smc(c: &mut Criterion) {
    let mut g = c.benchmark_group("smc");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    for r in [0.01, 0.001] {
        g.bench_function(BenchmarkId::new("1e5_steps_K10", r), |b| {
            b.iter(|| smc_path(100_000, r))
        });
    }
    g.finish();
}

criterion_group!(benches, measures, smc);
criterion_main!(benches);
