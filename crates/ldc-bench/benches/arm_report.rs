//! Build the time-fair transport of a shipped arm and report what it
//! reached: `cargo bench -p ldc-bench --bench arm_report --
//! [panda|ur5e|panda5] [TT_TOL]` (`panda5`: the Panda with its last link made
//! symmetric about the last axis, so the density depends on 5 joints).
//! Prints the build time, the peak memory of the process, the TT ranks,
//! the error at the held-back points and the sampling rate of the curve
//! (four passes of 2^18 consecutive samples after a first one into the
//! fresh buffer, reported apart).
//! A benchmark target, not an example, so that `cargo test` does not
//! compile it (three arms' transports, a quarter of a minute of CI).

#![allow(clippy::unwrap_used, clippy::expect_used)] // a report: failures abort loudly

use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_fair::transport::{Transport, TransportOptions};
use ldc_metric::Metric;
use ldc_metric::RobotArm as Arm;
use ldc_robot::{load, UrdfOptions};
use nalgebra::SVector;
use std::sync::Arc;
use std::time::Instant;

fn peak_mb() -> f64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find(|l| l.starts_with("VmHWM"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse::<f64>().ok())
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

/// CPU seconds of this process so far (user + system, from
/// /proc/self/stat; the machine may be shared, so wall time is not used).
fn cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = s.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    // fields 14 and 15 of the file (utime, stime) in ticks of 1/100 s
    let tick = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok());
    tick(11)
        .zip(tick(12))
        .map_or(f64::NAN, |(u, s)| (u + s) / 100.0)
}

/// The command line without the program and without the flags cargo
/// passes to a benchmark (`--bench`).
fn args() -> Vec<String> {
    std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect()
}

fn run<const N: usize>(arm: Arm<N>) {
    println!("{}: depends on joints {:?}", arm.describe(), arm.depends());
    let (t0, c0) = (Instant::now(), cpu());
    let mut opts = TransportOptions::default();
    if let Some(tol) = args().get(1).and_then(|t| t.parse().ok()) {
        opts.tt.tol = tol;
    }
    // the erased metric: the transport code is the facade's (built once per
    // dimension), one indirect call per tensor beside the CRBA's work
    let erased = ldcurves::dynamic::AnyMetric::<N>::new(arm.clone());
    let t = Transport::<N>::from_metric(&erased, &opts).unwrap();
    let build = t0.elapsed().as_secs_f64();
    let build_cpu = cpu() - c0;
    let rep = t.tt_report();
    println!(
        "route {}, built in {build_cpu:.2} s CPU ({build:.2} s wall), peak memory {:.0} MB, entries {}",
        t.route_name(),
        peak_mb(),
        t.table_entries()
    );
    if let Some(r) = rep {
        println!(
            "ranks {:?}, cells {}, max error {:.2e}, mean error {:.2e}, share error {:.2e}, {} evaluations",
            r.ranks, r.cells, r.max_error, r.mean_error, r.share_error, r.evaluations
        );
    }
    let rules = arm.boundaries();
    let curve = CubeCurve::<N>::new(Direction::golden(), rules).unwrap();
    let (n, passes) = (1 << 18, 4);
    let mut out = vec![SVector::<f64, N>::zeros(); n];
    // one pass first, timed apart: it also touches the buffer's pages (the
    // kernel's page faults are the allocation's cost, not the sampling's)
    let c0 = cpu();
    t.map_curve(&curve, 1e-3, 0, &mut out, Par::Seq).unwrap();
    let first = n as f64 / (cpu() - c0) / 1e6;
    let (t0, c0) = (Instant::now(), cpu());
    for k in 1..=passes {
        t.map_curve(&curve, 1e-3, k * n as u64, &mut out, Par::Seq)
            .unwrap();
    }
    let (dt, dc) = (t0.elapsed().as_secs_f64(), cpu() - c0);
    let total = (passes * n as u64) as f64;
    println!(
        "curve samples: {:.2} M/s per CPU second ({:.2} M/s wall; {passes} x {n} samples; \
         the first pass into a fresh buffer {first:.2} M/s)",
        total / dc / 1e6,
        total / dt / 1e6
    );
}

fn main() {
    let which = args().first().cloned().unwrap_or_else(|| "panda".into());
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../ldc-robot/robots");
    match which.as_str() {
        "ur5e" => {
            let c = load(&dir.join("ur5e.urdf"), &UrdfOptions::default()).unwrap();
            run(Arm::<6>::new(Arc::new(c), "ur5e.urdf").unwrap());
        }
        "panda5" => {
            let mut c = load(&dir.join("panda.urdf"), &UrdfOptions::default()).unwrap();
            let b = &mut c.bodies[6];
            let a = 0.5 * (b.inertia[(0, 0)] + b.inertia[(1, 1)]);
            let zz = b.inertia[(2, 2)];
            b.inertia = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(a, a, zz));
            b.com = nalgebra::Vector3::new(0.0, 0.0, b.com[2]);
            run(Arm::<7>::new(Arc::new(c), "panda.urdf, symmetric link 7").unwrap());
        }
        _ => {
            let c = load(&dir.join("panda.urdf"), &UrdfOptions::default()).unwrap();
            run(Arm::<7>::new(Arc::new(c), "panda.urdf").unwrap());
        }
    }
}
