//! Large star-discrepancy cases: `#[ignore]`d (minutes in debug builds).
//! Run with `cargo test --release -p ldc-discrepancy --test discrepancy -- --ignored --nocapture star_large`.
#![allow(missing_docs)]

use ldc_core::Par;
use ldc_discrepancy::sequences::halton;
use ldc_discrepancy::star::{star_bounds, star_exact, StarOptions};
use ldc_discrepancy::Budget;
use std::time::Instant;

fn env_list(name: &str, default: &str) -> Vec<(usize, usize)> {
    std::env::var(name)
        .unwrap_or_else(|_| default.to_string())
        .split(',')
        .filter_map(|s| {
            let (d, n) = s.split_once(':')?;
            Some((d.parse().ok()?, n.parse().ok()?))
        })
        .collect()
}

/// Exact on unscrambled Halton sets (the sizes of the reference timings).
#[test]
#[ignore]
fn star_exact_large() {
    for (d, n) in env_list("STAR_EXACT", "2:16384,3:4096,4:1000") {
        let p = halton(n, d).unwrap();
        for par in [Par::Seq, Par::threads_n(2)] {
            let t = Instant::now();
            let o = StarOptions {
                par,
                budget: Budget::unlimited(),
                ..StarOptions::default()
            };
            let r = star_exact(&p, &o).unwrap();
            println!(
                "exact d={d} n={n} threads={} value={:.17} kind={} corner={:?} time={:.3}s",
                par.threads(),
                r.lower,
                r.witness.as_ref().map_or("-", |w| w.kind.name()),
                r.witness.as_ref().map(|w| &w.corner),
                t.elapsed().as_secs_f64()
            );
        }
    }
}

/// Bounds on Halton sets.
#[test]
#[ignore]
fn star_bounds_large() {
    let gap: f64 = std::env::var("STAR_GAP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.01);
    for (d, n) in env_list("STAR_BOUNDS", "4:1000,5:1000,6:1000,8:1000") {
        let p = halton(n, d).unwrap();
        let t = Instant::now();
        let o = StarOptions {
            gap,
            budget: Budget::time(std::time::Duration::from_secs(
                std::env::var("STAR_BUDGET")
                    .ok()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(120),
            )),
            par: Par::threads_n(2),
            ..StarOptions::default()
        };
        let b = star_bounds(&p, &o).unwrap();
        println!(
            "bounds d={d} n={n} gap={gap} lower={:.6} upper={:.6} reached={} cells={} time={:.3}s",
            b.lower,
            b.upper,
            b.stopped.is_none(),
            b.work,
            t.elapsed().as_secs_f64()
        );
    }
}
