//! The random walk baseline (docs/coverage.md, section Baselines): straight
//! runs of exponential length with mean `m` and uniform headings, reflecting
//! at the walls, from the centre of the rectangle. Deterministic for a seed
//! (`ChaCha8Rng`).

use super::builder::Builder;
use super::reflect::reflect_run;
use crate::domain::Rect;
use ldc_core::{Meter, Stop};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// Run the walk until the builder is full. One unit of work is one run.
pub(crate) fn random_walk(
    b: &mut Builder,
    rect: &Rect,
    mean: f64,
    seed: u64,
    meter: &Meter,
) -> Result<(), Stop> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut runs = 0u64;
    while !b.full() {
        // inverse CDF of Exp(1 / mean); 1 - u is in (0, 1]
        let len = -mean * (1.0 - rng.r#gen::<f64>()).ln();
        let theta = TAU * rng.r#gen::<f64>();
        reflect_run(b, rect, [theta.cos(), theta.sin()], len);
        runs += 1;
        if runs.is_multiple_of(1024)
            && let Some(s) = meter.check(runs)
        {
            return Err(s);
        }
    }
    Ok(())
}
