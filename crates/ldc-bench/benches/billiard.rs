//! Wall events per second of the billiard on a 1000 x 1000 office floor
//! (rooms of 20 x 20 cells, corridors 3 wide, one-cell walls with doors).
//!
//! Goal: 10^6 wall events (reflections) per second per core. The cost is
//! the number of cells crossed between reflections (about 30 in these
//! rooms), so the inner loop must cross a cell in a few nanoseconds.
#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly
use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use ldc_core::Budget;
use ldc_floor::{office_map, Billiard, BilliardOptions, OfficeOptions};
use std::time::Duration;

fn wall_events(c: &mut Criterion) {
    let map = office_map(1000, 1000, &OfficeOptions::default()).unwrap();
    let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
    let length = 2e6;
    // events and crossings of one run, for the throughput and the report
    let t = b.trace(length, &Budget::default()).unwrap();
    let events = t.reflections + t.corners;
    eprintln!(
        "office 1000 x 1000, length {length}: {events} wall events, {} cell crossings ({:.1} per event)",
        t.crossings,
        t.crossings as f64 / events as f64
    );
    let mut g = c.benchmark_group("billiard_office_1000");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.throughput(Throughput::Elements(events));
    g.bench_function("polyline_wall_events", |bch| {
        bch.iter(|| {
            let n = b.polyline(length).unwrap().count();
            black_box(n)
        })
    });
    g.finish();
}

criterion_group!(benches, wall_events);
criterion_main!(benches);
