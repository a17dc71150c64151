//! A mission of 10^6 vertices filleted, timed and exported as GeoJSON.
//!
//! Goal (issue: robot-ready missions): under 2 s on one core. The input is
//! a deterministic polyline of 10^6 vertices with turns of up to 120
//! degrees and segments of 2 to 4 m (every fillet of R = 0.4 fits); the
//! pipeline is `drive` (circular fillets), `speed_profile` (vmax 1, amax
//! 0.5, alat 0.5), one row per span, and the GeoJSON text (streamed into a
//! counting sink); each stage is timed alone too (the WGS 84 conversion
//! on one thread, the text with the conversion on all).
#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly
use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use ldc_mission::export::{geojson, Origin, Track};
use ldc_mission::{drive, speed_profile, DrivePath, Limits, Profile, TurnShape};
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

fn shape() -> TurnShape {
    TurnShape {
        radius: 0.4,
        sigma: None,
    }
}

fn limits() -> Limits {
    Limits {
        vmax: 1.0,
        amax: 0.5,
        alat: 0.5,
    }
}

fn track_of(prof: &Profile, path: &DrivePath) -> Track {
    let rows = prof.rows_by_length(path, None, f64::INFINITY);
    Track {
        x: rows.iter().map(|r| r.x).collect(),
        heading: rows.iter().map(|r| r.heading).collect(),
        t: Some(rows.iter().map(|r| r.t).collect()),
        v: Some(rows.iter().map(|r| r.v).collect()),
    }
}

/// The GeoJSON text streamed into a buffered sink (the file system left
/// out); its length.
fn export(track: &Track) -> u64 {
    let o = Origin::parse("47.3977,8.5456,488").unwrap();
    let mut w = std::io::BufWriter::with_capacity(1 << 16, Counter(0));
    geojson::write(track, &o, "map", &mut w).unwrap();
    w.into_inner().ok().unwrap().0
}

/// A writer that counts the bytes.
struct Counter(u64);
impl std::io::Write for Counter {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0 += b.len() as u64;
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

fn pipeline(v: &[[f64; 2]]) -> u64 {
    let path = drive(v, &shape()).unwrap();
    let prof = speed_profile(&path, &limits()).unwrap();
    export(&track_of(&prof, &path))
}

fn mission(c: &mut Criterion) {
    let v = walk();
    let path = drive(&v, &shape()).unwrap();
    let prof = speed_profile(&path, &limits()).unwrap();
    let track = track_of(&prof, &path);
    let o = Origin::parse("47.3977,8.5456,488").unwrap();
    let frame = o.frame();
    let mut g = c.benchmark_group("mission_1e6_vertices");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("1 fillets", |b| {
        b.iter(|| drive(black_box(&v), &shape()).unwrap())
    });
    g.bench_function("2 profile", |b| {
        b.iter(|| speed_profile(black_box(&path), &limits()).unwrap())
    });
    g.bench_function("3 rows", |b| b.iter(|| track_of(black_box(&prof), &path)));
    g.bench_function("4 wgs84 (one thread)", |b| {
        b.iter(|| {
            track
                .x
                .iter()
                .map(|p| frame.to_wgs84(p[0], p[1]).0)
                .sum::<f64>()
        })
    });
    g.bench_function("5 geojson text", |b| b.iter(|| export(black_box(&track))));
    g.bench_function("all: fillet, time, export", |b| {
        b.iter(|| black_box(pipeline(&v)))
    });
    g.finish();
}

criterion_group!(benches, mission);
criterion_main!(benches);
