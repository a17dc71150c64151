//! Throughput of the sample loop and the polyline iterator.
#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly
//!
//! Goals: >= 200 M samples/s per core in 2D written into a caller
//! buffer; >= 50 M polyline segments/s per core in 2D.
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use nalgebra::SVector;
use std::time::Duration;

fn samples<const D: usize>(c: &mut Criterion) {
    let curve = CubeCurve::<D>::class_c(Direction::golden()).unwrap();
    let mut g = c.benchmark_group(format!("samples_d{D}"));
    g.measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    let n = 8192;
    let mut buf = vec![SVector::<f64, D>::zeros(); n];
    g.throughput(Throughput::Elements(n as u64));
    let mut first = 1_000_000u64;
    // ds = 0.001: the small-step loop; ds = 0.37: the general loop (whole
    // periods of j c removed exactly in every sample).
    for ds in [0.001, 0.37] {
        g.bench_function(BenchmarkId::new(format!("fill_samples_ds{ds}"), n), |b| {
            b.iter(|| {
                curve.fill_samples(ds, first, &mut buf).unwrap();
                first += n as u64;
                black_box(&buf);
            })
        });
    }
    g.finish();
}

fn samples_parallel(c: &mut Criterion) {
    let curve = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
    let mut g = c.benchmark_group("samples_d2_parallel");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    let n = 1 << 22;
    let mut buf = vec![SVector::<f64, 2>::zeros(); n];
    g.throughput(Throughput::Elements(n as u64));
    for threads in [1, 2] {
        g.bench_function(BenchmarkId::new("fill_samples_par", threads), |b| {
            b.iter(|| {
                curve
                    .fill_samples_par(0.001, 0, &mut buf, Par::threads_n(threads))
                    .unwrap()
            })
        });
    }
    g.finish();
}

fn polyline(c: &mut Criterion) {
    let mut g = c.benchmark_group("polyline_d2");
    g.measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    for (name, curve) in [
        (
            "class_a",
            CubeCurve::<2>::class_a(Direction::golden()).unwrap(),
        ),
        (
            "class_c",
            CubeCurve::<2>::class_c(Direction::golden()).unwrap(),
        ),
    ] {
        let length = 100_000.0;
        let count = curve.polyline(length).unwrap().count();
        g.throughput(Throughput::Elements(count as u64));
        g.bench_function(BenchmarkId::new("segments", name), |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for s in curve.polyline(black_box(length)).unwrap() {
                    acc += s.b[0];
                }
                black_box(acc)
            })
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    samples::<2>,
    samples::<3>,
    samples::<8>,
    samples_parallel,
    polyline
);
criterion_main!(benches);
