//! A 2000 x 2000 SLAM-sized map (an office of rooms 40 x 40 cells off
//! corridors 6 wide, doors 2 cells, as a PGM file): read it (image decode,
//! components), cut it into rooms (clearance transform, watershed, doors)
//! and start the room-aware path (every region's billiard set up, the first
//! visits walked).
//!
//! Goal: under 2 s from the file to the first steps (docs/floorplans.md,
//! "Rooms").
#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ldc_floor::{office_map, rooms_path, FloorMap, LoadOptions, OfficeOptions, RoomsOptions};
use std::time::Duration;

fn load_decompose_walk(c: &mut Criterion) {
    let o = OfficeOptions {
        room: 40,
        corridor: 6,
        door: 2,
        rooms_per_block: 4,
    };
    let map = office_map(2000, 2000, &o).unwrap();
    let (nx, ny) = map.size();
    let mut pgm = format!("P5\n{nx} {ny}\n255\n").into_bytes();
    for j in (0..ny).rev() {
        for i in 0..nx {
            pgm.push(if map.is_free(i, j) { 254 } else { 0 });
        }
    }
    let dir = std::env::temp_dir().join(format!("ldc-floor-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("office-2000.pgm");
    std::fs::write(&path, &pgm).unwrap();
    let mut g = c.benchmark_group("rooms_2000");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("load_decompose_start", |b| {
        b.iter(|| {
            let m = FloorMap::load_with(&path, &LoadOptions::default())
                .unwrap()
                .map;
            let p = rooms_path(&m, 2000.0, &RoomsOptions::default()).unwrap();
            black_box(p.vertices.len())
        })
    });
    g.finish();
    std::fs::remove_dir_all(&dir).unwrap();
}

criterion_group!(benches, load_decompose_walk);
criterion_main!(benches);
