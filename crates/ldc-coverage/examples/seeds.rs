//! The spread of the coverage estimate over the seeds of its sample points,
//! against closed forms (docs/coverage.md, section Measured accuracy):
//!
//! ```text
//! cargo run --release -p ldc-coverage --example seeds
//! ```
//!
//! A segment inside the square (`P(l) = 2 r l + pi r^2`) and a boustrophedon
//! in the middle of a pass (`P = 2R i + 2R X + pi R^2 / 2`), 40 seeds each:
//! the mean error (the estimate is unbiased), its standard deviation, the
//! largest error and the largest reported bound.
#![allow(missing_docs, clippy::unwrap_used)]
use ldc_coverage::*;
use std::f64::consts::PI;

/// A path, its radius, and `(tau, exact P)` pairs.
type Case<'a> = (&'a str, &'a Path, f64, Vec<(f64, f64)>);

fn main() {
    let r = 0.01;
    let seg = Path::from_rows(
        &[0.0, 0.7],
        &[[0.1, 0.3], [0.1 + 0.7 * 0.6, 0.3 + 0.7 * 0.8]],
    )
    .unwrap();
    let b = baseline(
        Pattern::Boustrophedon,
        &BaselineOptions {
            radius: 0.05,
            ..Default::default()
        },
        &Domain::UnitSquare,
    )
    .unwrap();
    let cases: Vec<Case> = vec![
        (
            "segment",
            &seg,
            r,
            [0.2, 0.45, 0.7]
                .iter()
                .map(|&l| (2.0 * r * l, 2.0 * r * l + PI * r * r))
                .collect(),
        ),
        (
            "boustrophedon",
            &b,
            0.05,
            [(3usize, 0.5f64), (6, 0.07)]
                .iter()
                .map(|&(i, x)| {
                    let l = i as f64 * 1.1 + x;
                    (0.1 * l, 0.1 * i as f64 + 0.1 * x + PI * 0.0025 / 2.0)
                })
                .collect(),
        ),
    ];
    for (name, path, r, pts) in cases {
        let taus: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let mut acc = vec![vec![]; pts.len()];
        let mut bound = vec![0.0f64; pts.len()];
        for seed in 0..40 {
            let opts = CoverageOptions {
                radius: r,
                taus: taus.clone(),
                seed,
                ..Default::default()
            };
            let rep = coverage(path, &Domain::UnitSquare, &opts).unwrap();
            for (i, c) in rep.coverage.iter().enumerate() {
                acc[i].push(c.fraction - pts[i].1);
                bound[i] = bound[i].max(rep.accuracy.coverage[i].error);
            }
        }
        for (i, v) in acc.iter().enumerate() {
            let n = v.len() as f64;
            let m = v.iter().sum::<f64>() / n;
            let sd = (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0)).sqrt();
            let mx = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            println!(
                "{name} tau {:.3}: mean error {:+.1e} (se {:.1e}), sd {:.1e}, largest |error| {:.1e}, reported bound {:.1e}",
                taus[i],
                m,
                sd / n.sqrt(),
                sd,
                mx,
                bound[i]
            );
        }
    }
}
