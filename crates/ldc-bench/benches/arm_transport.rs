//! The time-fair transport of a 7-joint arm (docs/MATH.md sections 7.4,
//! 7.5): building the tensor train of the Panda's volume density with its
//! last link made symmetric (so it depends on 5 joints) and of the UR5e's,
//! and sampling the transported curve `T(y(t))` of those two and of the
//! shipped Panda (6 dependent joints) (target: 1 M samples/s per core).

#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly

use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_fair::transport::{Transport, TransportOptions};
use ldc_metric::Metric;
use ldc_metric::RobotArm as Arm;
use ldc_robot::{load, UrdfOptions};
use nalgebra::{Matrix3, SVector, Vector3};
use std::hint::black_box;
use std::sync::Arc;

fn robots() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../ldc-robot/robots")
}

fn panda5() -> Arm<7> {
    let mut c = load(&robots().join("panda.urdf"), &UrdfOptions::default()).unwrap();
    let b = &mut c.bodies[6];
    let a = 0.5 * (b.inertia[(0, 0)] + b.inertia[(1, 1)]);
    b.inertia = Matrix3::from_diagonal(&Vector3::new(a, a, b.inertia[(2, 2)]));
    b.com = Vector3::new(0.0, 0.0, b.com[2]);
    let arm = Arm::<7>::new(Arc::new(c), "panda5").unwrap();
    assert_eq!(arm.depends(), &[1, 2, 3, 4, 5]);
    arm
}

fn shipped<const N: usize>(name: &str) -> Arm<N> {
    let c = load(
        &robots().join(format!("{name}.urdf")),
        &UrdfOptions::default(),
    )
    .unwrap();
    Arm::<N>::new(Arc::new(c), name).unwrap()
}

fn build(c: &mut Criterion) {
    let mut g = c.benchmark_group("arm_transport_build");
    g.sample_size(10);
    let arm = panda5();
    g.bench_function("panda, 5 dependent joints", |b| {
        b.iter(|| Transport::from_metric(black_box(&arm), &TransportOptions::default()).unwrap())
    });
    let arm = shipped::<6>("ur5e");
    g.bench_function("ur5e, 5 dependent joints", |b| {
        b.iter(|| Transport::from_metric(black_box(&arm), &TransportOptions::default()).unwrap())
    });
    g.finish();
}

fn sample_arm<const N: usize>(g: &mut BenchmarkGroup<'_, WallTime>, name: &str, arm: &Arm<N>) {
    let t = Transport::from_metric(arm, &TransportOptions::default()).unwrap();
    let curve = CubeCurve::<N>::new(Direction::golden(), arm.boundaries()).unwrap();
    let mut out = vec![SVector::<f64, N>::zeros(); SAMPLES];
    g.bench_function(name, |b| {
        b.iter(|| t.map_curve(&curve, 1e-3, 0, &mut out, Par::Seq).unwrap())
    });
}

/// Samples per iteration (16 blocks of the walker).
const SAMPLES: usize = 1 << 16;

fn sample(c: &mut Criterion) {
    let mut g = c.benchmark_group("arm_transport_samples");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    g.sample_size(20);
    sample_arm(&mut g, "panda, 5 dependent joints, ds 1e-3", &panda5());
    sample_arm(
        &mut g,
        "panda (shipped), 6 dependent joints, ds 1e-3",
        &shipped::<7>("panda"),
    );
    sample_arm(
        &mut g,
        "ur5e, 5 dependent joints, ds 1e-3",
        &shipped::<6>("ur5e"),
    );
    g.finish();
}

criterion_group!(benches, build, sample);
criterion_main!(benches);
