//! Time-fair transport (docs/MATH.md section 7.1): building the tables for
//! the planar 3R arm, and sampling the transported curve `T(y(t))` in 3D
//! with warm starts (the walker) against cold starts.

#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_fair::transport::{Transport, TransportOptions};
use ldc_metric::Arm3;
use nalgebra::SVector;
use std::f64::consts::PI;
use std::hint::black_box;

fn smooth3(u: &[f64]) -> f64 {
    (0.5 * (2.0 * PI * u[0]).sin() * (2.0 * PI * u[1]).cos() + 0.3 * u[2] + 0.2 * u[0] * u[2]).exp()
}

fn build(c: &mut Criterion) {
    let mut g = c.benchmark_group("transport_build");
    g.sample_size(10);
    let arm = Arm3::default();
    g.bench_function("arm3", |b| {
        b.iter(|| Transport::from_metric(black_box(&arm), &TransportOptions::default()).unwrap())
    });
    g.bench_function("smooth3 (3 dependent axes)", |b| {
        b.iter(|| Transport::<3>::build(&smooth3, &TransportOptions::default()).unwrap())
    });
    g.finish();
}

fn sample(c: &mut Criterion) {
    let arm = Arm3::default();
    let arm_t = Transport::from_metric(&arm, &TransportOptions::default()).unwrap();
    let s3 = Transport::<3>::build(&smooth3, &TransportOptions::default()).unwrap();
    let curve = CubeCurve::<3>::class_a(Direction::golden()).unwrap();
    let n = 1 << 18;
    let mut g = c.benchmark_group("transport_samples");
    g.throughput(Throughput::Elements(n as u64));
    g.sample_size(20);
    let mut out = vec![SVector::<f64, 3>::zeros(); n];
    for (name, t) in [("arm3", &arm_t), ("smooth3", &s3)] {
        for ds in [1e-3, 1e-2] {
            g.bench_with_input(
                BenchmarkId::new(format!("{name} warm"), ds),
                &ds,
                |b, &ds| b.iter(|| t.map_curve(&curve, ds, 0, &mut out, Par::Seq).unwrap()),
            );
        }
        let mut ys = vec![SVector::<f64, 3>::zeros(); n];
        curve.fill_samples(1e-3, 0, &mut ys).unwrap();
        g.bench_function(BenchmarkId::new(format!("{name} cold"), 1e-3), |b| {
            b.iter(|| {
                for (o, y) in out.iter_mut().zip(&ys) {
                    *o = t.map(y).unwrap();
                }
            })
        });
    }
    g.bench_function("cube curve alone (fill_samples)", |b| {
        b.iter(|| curve.fill_samples(1e-3, 0, &mut out).unwrap())
    });
    g.finish();
}

criterion_group!(benches, build, sample);
criterion_main!(benches);
