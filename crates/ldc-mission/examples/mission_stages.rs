//! Time each stage of the 10^6-vertex mission of `crates/ldc-bench/benches/mission.rs`
//! (the same input) in CPU seconds of this process and in wall seconds:
//! `cargo run --release -p ldc-mission --example mission_stages [THREADS]`
//! (default 1 thread: the goal is per core). CPU time is reported because
//! the development machine is shared; it sums over threads.

#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)] // an example: failures abort loudly

use ldc_mission::export::{geojson, Origin, Track};
use ldc_mission::{drive, speed_profile, Limits, TurnShape};
use std::time::Instant;

const N: usize = 1_000_000;

/// CPU seconds of this process so far (user + system, /proc/self/stat).
fn cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = s.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    let tick = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok());
    tick(11)
        .zip(tick(12))
        .map_or(f64::NAN, |(u, s)| (u + s) / 100.0)
}

/// The benchmark's walk: turns in [-120, 120] degrees, steps in [2, 4].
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

/// Laps of CPU and wall time; `extra` laps are left out of the total.
struct Clock {
    cpu: f64,
    wall: Instant,
    total: (f64, f64),
}

impl Clock {
    fn start() -> Self {
        Clock {
            cpu: cpu(),
            wall: Instant::now(),
            total: (0.0, 0.0),
        }
    }
    fn lap(&mut self, what: &str, extra: bool) {
        let (c, w) = (cpu() - self.cpu, self.wall.elapsed().as_secs_f64());
        println!("{what:<32} {c:6.2} s CPU {w:6.2} s wall");
        if !extra {
            self.total.0 += c;
            self.total.1 += w;
        }
        self.cpu = cpu();
        self.wall = Instant::now();
    }
}

fn main() {
    let threads = std::env::args()
        .nth(1)
        .and_then(|t| t.parse().ok())
        .unwrap_or(1);
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build_global()
        .unwrap();
    let v = walk();
    let mut clock = Clock::start();
    let path = drive(
        &v,
        &TurnShape {
            radius: 0.4,
            sigma: None,
        },
    )
    .unwrap();
    clock.lap("fillets", false);
    let lim = Limits {
        vmax: 1.0,
        amax: 0.5,
        alat: 0.5,
    };
    let prof = speed_profile(&path, &lim).unwrap();
    clock.lap("profile", false);
    let rows = prof.rows_by_length(&path, None, f64::INFINITY);
    let track = Track {
        x: rows.iter().map(|r| r.x).collect(),
        heading: rows.iter().map(|r| r.heading).collect(),
        t: Some(rows.iter().map(|r| r.t).collect()),
        v: Some(rows.iter().map(|r| r.v).collect()),
    };
    drop(rows);
    clock.lap(&format!("rows ({})", track.len()), false);
    let o = Origin::parse("47.3977,8.5456,488").unwrap();
    let f = o.frame();
    let sum: f64 = track.x.iter().map(|p| f.to_wgs84(p[0], p[1]).0).sum();
    std::hint::black_box(sum);
    clock.lap("WGS 84 alone (one thread)", true);
    let file = std::env::temp_dir().join("ldc_mission_stages.geojson");
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::fs::File::create(&file).unwrap());
    geojson::write(&track, &o, "map", &mut out).unwrap();
    drop(out);
    let bytes = std::fs::metadata(&file).map_or(0, |m| m.len());
    std::fs::remove_file(&file).ok();
    clock.lap(
        &format!("GeoJSON text ({} MB, a file)", bytes / 1_000_000),
        false,
    );
    let text = serde_json::to_string(&geojson::geojson(&track, &o, "map").unwrap()).unwrap();
    std::hint::black_box(text.len());
    drop(text);
    clock.lap("(typed document + to_string)", true);
    println!(
        "{:<32} {:6.2} s CPU {:6.2} s wall ({threads} threads)",
        "total (fillets to text)", clock.total.0, clock.total.1
    );
}
