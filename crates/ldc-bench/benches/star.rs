//! Star discrepancy benches on unscrambled Halton sets (from the origin).
//!
//! Default sizes are small so `cargo bench` stays quick; the reference sizes
//! (d=2 n=16384, d=3 n=4096, d=4 n=1000, d=5 n=1000, d=8 n=128) run with
//! `STAR_BENCH_FULL=1`. Compare with Wahlstrom's DEM C code run on the same
//! Halton files side by side.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, Criterion};
use ldc_core::Par;
use ldc_discrepancy::sequences::halton;
use ldc_discrepancy::star::{star_bounds, star_exact, StarOptions};
use std::hint::black_box;
use std::time::Duration;

fn exact(c: &mut Criterion) {
    let full = std::env::var_os("STAR_BENCH_FULL").is_some();
    let sizes: &[(usize, usize)] = if full {
        &[(2, 16384), (3, 4096), (4, 1000), (5, 1000), (8, 128)]
    } else {
        &[(2, 4096), (3, 1024), (4, 256)]
    };
    let mut g = c.benchmark_group("star_exact");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for &(d, n) in sizes {
        let p = halton(n, d).unwrap();
        for (name, par) in [("seq", Par::Seq), ("2threads", Par::threads_n(2))] {
            g.bench_function(format!("halton_d{d}_n{n}_{name}"), |b| {
                b.iter(|| {
                    black_box(
                        star_exact(
                            &p,
                            &StarOptions {
                                par,
                                budget: ldc_discrepancy::Budget::unlimited(),
                                ..StarOptions::default()
                            },
                        )
                        .unwrap()
                        .lower,
                    )
                })
            });
        }
    }
    g.finish();
}

/// Certified bounds on the first 1000 Halton points; with
/// `STAR_BENCH_FULL=1` also d = 6 and d = 8 (goal: gap 0.01 at
/// d = 8 within a minute on two threads).
fn bounds(c: &mut Criterion) {
    let full = std::env::var_os("STAR_BENCH_FULL").is_some();
    let cases: &[(usize, f64)] = if full {
        &[(4, 0.01), (5, 0.01), (6, 0.01), (8, 0.01)]
    } else {
        &[(4, 0.01), (5, 0.01)]
    };
    let mut g = c.benchmark_group("star_bounds");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for &(d, gap) in cases {
        let p = halton(1000, d).unwrap();
        g.bench_function(format!("halton_d{d}_n1000_gap{gap}_2threads"), |b| {
            b.iter(|| {
                let o = StarOptions {
                    gap,
                    par: Par::threads_n(2),
                    ..StarOptions::default()
                };
                let r = star_bounds(&p, &o).unwrap();
                assert!(r.stopped.is_none());
                black_box(r.upper)
            })
        });
    }
    g.finish();
}

/// The exact 2D sweep (`O(n log^2 n)`) on Halton and uniform random sets:
/// `10^5` points by default, `10^6` and `10^7` with `STAR_BENCH_FULL=1`.
fn sweep_2d(c: &mut Criterion) {
    let full = std::env::var_os("STAR_BENCH_FULL").is_some();
    let sizes: &[usize] = if full {
        &[1_000_000, 10_000_000]
    } else {
        &[100_000]
    };
    let mut g = c.benchmark_group("star_exact_2d");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for &n in sizes {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let random: Vec<f64> = (0..2 * n)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect();
        let sets = [
            ("halton", halton(n, 2).unwrap()),
            ("random", ldc_discrepancy::PointSet::new(random, 2).unwrap()),
        ];
        for (name, p) in &sets {
            for (tn, par) in [("seq", Par::Seq), ("2threads", Par::threads_n(2))] {
                g.bench_function(format!("{name}_n{n}_{tn}"), |b| {
                    b.iter(|| {
                        let o = StarOptions {
                            par,
                            budget: ldc_discrepancy::Budget::unlimited(),
                            ..StarOptions::default()
                        };
                        black_box(star_exact(p, &o).unwrap().lower)
                    })
                });
            }
        }
    }
    g.finish();
}

criterion_group!(benches, exact, bounds, sweep_2d);
criterion_main!(benches);
