//! The spectral length-fair solve (docs/MATH.md section 7.2) for the
//! periodic terrain at N = 64 (GMRES at 64^2 and 128^2 unknowns, check grid
//! 512^2), and for the torus posed as several coordinates (dense LU, 1D).

#![allow(clippy::unwrap_used, missing_docs)] // a benchmark: failures should abort loudly

use criterion::{criterion_group, criterion_main, Criterion};
use ldc_fair::spectral::{Spectral, SpectralOptions};
use ldc_metric::Terrain;
use nalgebra::SVector;
use std::hint::black_box;

fn terrain(c: &mut Criterion) {
    let a = SVector::from([1.0, (5.0_f64.sqrt() - 1.0) / 2.0]);
    let mut g = c.benchmark_group("spectral_solve");
    g.sample_size(10);
    let opts = SpectralOptions {
        grid: 64,
        ..SpectralOptions::default()
    };
    for amp in [0.005, 0.01] {
        let t = Terrain::new(amp).unwrap();
        g.bench_function(format!("terrain amp={amp} N=64"), |b| {
            b.iter(|| Spectral::solve(black_box(&t), &a, &opts).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, terrain);
criterion_main!(benches);
