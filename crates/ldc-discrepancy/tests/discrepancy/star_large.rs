#![allow(clippy::panic)]
//! Large star-discrepancy cases: `#[ignore]`d (minutes in debug builds,
//! kept out of `cargo test` and CI). Run them with
//! `cargo test --release -p ldc-discrepancy --test discrepancy -- --ignored --nocapture star_large`
//! (sizes by `STAR_EXACT=2:16384,3:4096`, `STAR_BOUNDS=4:1000`, `STAR_GAP`,
//! `STAR_BUDGET` seconds). Each asserts what it can check independently of
//! the algorithm: the witness box recounted by brute force equals the
//! value, no box of a seeded random sample beats it, one thread and two
//! give the same bits, and the bounds bracket the exact value.
#![allow(missing_docs)]

use ldc_core::Par;
use ldc_discrepancy::sequences::halton;
use ldc_discrepancy::star::{star_bounds, star_exact, StarOptions};
use ldc_discrepancy::Budget;
use ldc_discrepancy::{Bounds, BoxKind, PointSet};
use std::time::Instant;

/// The local discrepancy of the anchored box `[0, r)` (open) or `[0, r]`
/// (closed), by counting every point.
fn local(p: &PointSet, r: &[f64], kind: BoxKind) -> f64 {
    let inside = |x: &[f64]| match kind {
        BoxKind::Open => x.iter().zip(r).all(|(a, b)| a < b),
        BoxKind::Closed => x.iter().zip(r).all(|(a, b)| a <= b),
    };
    let count = p.iter().filter(|x| inside(x)).count() as f64 / p.n() as f64;
    let vol: f64 = r.iter().product();
    match kind {
        BoxKind::Open => vol - count,
        BoxKind::Closed => count - vol,
    }
}

/// The witness recounted gives `lower`; 2000 seeded random corners (both
/// kinds, and the corners snapped to point coordinates) give no more than
/// `upper`.
fn check_witness(p: &PointSet, b: &Bounds) {
    let Some(w) = b.witness.as_ref() else {
        panic!("no witness box: {b:?}");
    };
    let l = local(p, &w.corner, w.kind);
    assert!(
        (l - b.lower).abs() <= 1e-14,
        "witness recount {l} vs lower {}",
        b.lower
    );
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..2000 {
        let r: Vec<f64> = (0..p.d())
            .map(|k| {
                // half the corners on a point's coordinate (where the sup is attained)
                if next() < 0.5 {
                    p.point((next() * p.n() as f64) as usize % p.n())[k]
                } else {
                    next()
                }
            })
            .collect();
        for kind in [BoxKind::Open, BoxKind::Closed] {
            let l = local(p, &r, kind);
            assert!(
                l <= b.upper + 1e-14,
                "a random box has {l} > upper {}",
                b.upper
            );
        }
    }
}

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
        let mut values = Vec::new();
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
            assert!(
                r.exact && r.lower.to_bits() == r.upper.to_bits(),
                "no budget: exact"
            );
            check_witness(&p, &r);
            values.push(r.lower.to_bits());
        }
        assert_eq!(values[0], values[1], "thread count changed the value");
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
        assert!(b.lower <= b.upper && b.lower.is_finite() && b.upper.is_finite());
        if b.stopped.is_none() {
            assert!(
                b.upper - b.lower <= gap * (1.0 + 1e-12),
                "reached, but the gap is {}",
                b.upper - b.lower
            );
        }
        check_witness(&p, &b);
        // small enough for the exact algorithm: the bounds bracket it
        if d <= 4 && n <= 1000 {
            let o = StarOptions {
                budget: Budget::unlimited(),
                par: Par::threads_n(2),
                ..StarOptions::default()
            };
            let e = star_exact(&p, &o).unwrap();
            assert!(
                b.lower <= e.lower + 1e-15 && e.lower <= b.upper + 1e-15,
                "exact {} outside [{}, {}]",
                e.lower,
                b.lower,
                b.upper
            );
        }
    }
}
