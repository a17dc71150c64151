//! The coverage fractions of three paths against a large brute-force
//! Monte-Carlo (docs/coverage.md, section Measured accuracy):
//!
//! ```text
//! cargo run --release -p ldc-coverage --example accuracy -- [targets] [radius]
//! ```
//!
//! (10^6 targets take some minutes: the brute force scans the path for
//! every target.)
//!
//! For each path, `targets` uniform random points (seeded) get their first
//! detection from exact point-to-segment distances, segment by segment
//! (bisection inside the first segment that comes within `r`); the table
//! gives the raster's fraction, the brute force's, their difference, the
//! brute force's standard error and the raster's own error bound.
#![allow(missing_docs, clippy::unwrap_used)]

use ldc_core::Par;
use ldc_coverage::*;
use ldc_cube::{CubeCurve, Direction};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

fn dist(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (q[0] - a[0] - t * dx).hypot(q[1] - a[1] - t * dy)
}

/// First detection of `q` by the joined rows of `p` (no jumps in these
/// paths), or infinity.
fn first(q: [f64; 2], p: &Path, r: f64) -> f64 {
    let x = p.points();
    let mut s0 = 0.0;
    for w in x.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        if dist(q, a, b) <= r {
            let (mut lo, mut hi) = (0.0, len);
            for _ in 0..60 {
                let m = 0.5 * (lo + hi);
                let f = m / len;
                let c = [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
                if dist(q, a, c) <= r {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            return s0 + if dist(q, a, a) <= r { 0.0 } else { hi };
        }
        s0 += len;
    }
    f64::INFINITY
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(1_000_000);
    let r: f64 = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(0.01);
    let l = 3.0 / (2.0 * r);
    let walk = BaselineOptions {
        radius: r,
        length: l,
        ..Default::default()
    };
    let billiard = {
        let c = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
        let segs: Vec<_> = c.polyline(l).unwrap().collect();
        let mut s = vec![segs[0].s0];
        let mut x = vec![[segs[0].a[0], segs[0].a[1]]];
        for g in &segs {
            s.push(g.s1);
            x.push([g.b[0], g.b[1]]);
        }
        Path::from_rows(&s, &x).unwrap()
    };
    let paths = [
        (
            "random walk",
            baseline(Pattern::RandomWalk, &walk, &Domain::UnitSquare).unwrap(),
        ),
        ("golden billiard", billiard),
        (
            "SMC",
            baseline(Pattern::Smc, &walk, &Domain::UnitSquare).unwrap(),
        ),
    ];
    let taus = vec![0.25, 0.5, 1.0, 2.0, 3.0];
    println!(
        "r = {r}, {n} targets; columns: tau, raster, brute force, difference, brute-force sigma, raster bound"
    );
    for (name, path) in &paths {
        let o = CoverageOptions {
            radius: r,
            taus: taus.clone(),
            par: Par::Auto,
            ..Default::default()
        };
        let rep = coverage(path, &Domain::UnitSquare, &o).unwrap();
        let t: Vec<f64> = (0..n)
            .into_par_iter()
            .map(|i| {
                let mut g = ChaCha8Rng::seed_from_u64(17);
                g.set_stream(i as u64);
                first([g.r#gen::<f64>(), g.r#gen::<f64>()], path, r)
            })
            .collect();
        println!(
            "{name} ({} rows, pixel {:.2e})",
            path.rows(),
            rep.accuracy.pixel[0]
        );
        let mut worst: f64 = 0.0;
        for (c, b) in rep.coverage.iter().zip(&rep.accuracy.coverage) {
            let p = t.iter().filter(|&&x| x <= c.length).count() as f64 / n as f64;
            let sigma = (p * (1.0 - p) / n as f64).sqrt();
            worst = worst.max((c.fraction - p).abs() / sigma.max(1e-12));
            println!(
                "  {:4}  {:.6}  {:.6}  {:+.2e}  {:.1e}  {:.1e}",
                c.tau,
                c.fraction,
                p,
                c.fraction - p,
                sigma,
                b.error
            );
        }
        let e: f64 = t.iter().map(|x| x.min(rep.length)).sum::<f64>() / n as f64;
        println!(
            "  E[min(T, L)]  {:.4}  {:.4}  (raster bound {:.1e}); largest |difference| / sigma {:.2}",
            rep.expected_detection_length, e, rep.accuracy.expected_detection_length.error, worst
        );
    }
}
