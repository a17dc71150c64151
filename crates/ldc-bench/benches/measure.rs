//! Exact discrepancy relative to the domain and cell shares of billiard
//! paths on the shipped pillars room (64 x 48 cells), against the path
//! length (number of wall-to-wall segments).
#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use ldc_core::Par;
use ldc_floor::*;
use std::path::PathBuf;
use std::time::Duration;

fn measures(c: &mut Criterion) {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/maps/pillars.txt");
    let map = FloorMap::load(&p).unwrap();
    let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
    let mut g = c.benchmark_group("measure_pillars");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    let o = DiscrepancyOptions {
        par: Par::Seq,
        ..Default::default()
    };
    for length in [300.0, 1000.0, 3000.0] {
        let v: Vec<[f64; 2]> = b.polyline(length).unwrap().map(|q| q.x).collect();
        let d = domain_discrepancy(&map, &v, CurveMeasure::Extreme, &o).unwrap();
        let s = domain_discrepancy(&map, &v, CurveMeasure::Star, &o).unwrap();
        eprintln!(
            "L = {length}: {} segments, star {:.5}, extreme {:.5} ({} evaluations)",
            v.len() - 1,
            s.bounds.upper,
            d.bounds.upper,
            d.bounds.work
        );
        g.bench_with_input(BenchmarkId::new("star", length), &v, |bch, v| {
            bch.iter(|| black_box(domain_discrepancy(&map, v, CurveMeasure::Star, &o).unwrap()))
        });
        g.bench_with_input(BenchmarkId::new("extreme", length), &v, |bch, v| {
            bch.iter(|| black_box(domain_discrepancy(&map, v, CurveMeasure::Extreme, &o).unwrap()))
        });
        g.bench_with_input(BenchmarkId::new("cell_shares", length), &v, |bch, v| {
            bch.iter(|| black_box(cell_shares(&map, v).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(benches, measures);
criterion_main!(benches);
