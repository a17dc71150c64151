//! A mission of 10^6 vertices filleted, timed and exported as GeoJSON.
//!
//! Goal (issue: robot-ready missions): under 2 s on one core. The input is
//! a deterministic polyline of 10^6 vertices with turns of up to 120
//! degrees and segments of 2 to 4 m (every fillet of R = 0.4 fits); the
//! pipeline is `drive` (circular fillets), `speed_profile` (vmax 1, amax
//! 0.5, alat 0.5), one row per span, and the GeoJSON text.
#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly
use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use ldc_mission::export::{geojson, Origin, Track};
use ldc_mission::{drive, speed_profile, Limits, TurnShape};
use std::time::Duration;

const N: usize = 1_000_000;

/// Vertices of a walk with turns in [-120, 120] degrees and steps in [2, 4]
/// (a Weyl sequence of the golden ratio picks both).
fn walk() -> Vec<[f64; 2]> {
    let g = 0.618_033_988_749_895_f64;
    let (mut x, mut h) = ([0.0, 0.0], 0.0f64);
    (0..N)
        .map(|k| {
            let u = (k as f64 * g).fract();
            let w = (k as f64 * g * g).fract();
            h += (u - 0.5) * 2.0 * 120f64.to_radians();
            let l = 2.0 + 2.0 * w;
            let p = x;
            x = [x[0] + l * h.cos(), x[1] + l * h.sin()];
            p
        })
        .collect()
}

fn pipeline(v: &[[f64; 2]]) -> usize {
    let shape = TurnShape {
        radius: 0.4,
        sigma: None,
    };
    let path = drive(v, &shape).unwrap();
    let lim = Limits {
        vmax: 1.0,
        amax: 0.5,
        alat: 0.5,
    };
    let prof = speed_profile(&path, &lim).unwrap();
    let rows = prof.rows_by_length(&path, None, f64::INFINITY);
    let track = Track {
        x: rows.iter().map(|r| r.x).collect(),
        heading: rows.iter().map(|r| r.heading).collect(),
        t: Some(rows.iter().map(|r| r.t).collect()),
        v: Some(rows.iter().map(|r| r.v).collect()),
    };
    let o = Origin::parse("47.3977,8.5456,488").unwrap();
    let fc = geojson::geojson(&track, &o, "map").unwrap();
    serde_json::to_string(&fc).unwrap().len()
}

fn mission(c: &mut Criterion) {
    let v = walk();
    let mut g = c.benchmark_group("mission_1e6_vertices");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("fillet_time_geojson", |b| {
        b.iter(|| black_box(pipeline(&v)))
    });
    g.finish();
}

criterion_group!(benches, mission);
criterion_main!(benches);
