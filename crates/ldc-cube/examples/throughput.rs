//! Quick throughput probe:
//! `cargo run --release -p ldc-cube --example throughput -- [N] [DS] [a|c] [samples|polyline|both]`
//! (N samples at step DS, and about N/36 polyline segments (length N/50), of
//! a 2D class A or C curve; defaults 50e6, 0.001, c, both). Run one part
//! under `perf stat -e task-clock` for a rate that depends less on the
//! machine's load (CPU time, not wall time). The benchmark of record is
//! `cargo bench -p ldc-bench --bench cube_curve`.
#![allow(clippy::expect_used)]
use ldc_cube::{CubeCurve, Direction};
use nalgebra::SVector;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n_total: u64 = args
        .get(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(50_000_000);
    let ds: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(0.001);
    let curve = match args.get(3).map(String::as_str) {
        Some("a") => CubeCurve::<2>::class_a(Direction::golden()),
        _ => CubeCurve::<2>::class_c(Direction::golden()),
    }
    .expect("valid");
    let part = args.get(4).map_or("both", String::as_str);
    let mut acc = 0.0;
    if part != "polyline" {
        acc += samples(&curve, n_total, ds);
    }
    if part != "samples" {
        polyline(&curve, n_total, acc);
    }
}

fn samples(curve: &CubeCurve<2>, n_total: u64, ds: f64) -> f64 {
    let mut buf = vec![SVector::<f64, 2>::zeros(); 8192];
    let t = Instant::now();
    let mut first = 0;
    let mut acc = 0.0;
    while first < n_total {
        curve.fill_samples(ds, first, &mut buf).expect("valid");
        acc += buf[17][0];
        first += buf.len() as u64;
    }
    let dt = t.elapsed().as_secs_f64();
    println!(
        "samples: {:.1} M/s (checksum {acc})",
        n_total as f64 / dt / 1e6
    );
    acc
}

fn polyline(curve: &CubeCurve<2>, n_total: u64, mut acc: f64) {
    let t = Instant::now();
    let mut count = 0u64;
    for s in curve.polyline(n_total as f64 / 50.0).expect("valid") {
        acc += s.b[1];
        count += 1;
    }
    let dt = t.elapsed().as_secs_f64();
    println!(
        "segments: {:.1} M/s ({count} segments, checksum {acc})",
        count as f64 / dt / 1e6
    );
}
