//! The random-bounce baseline on a floor plan (docs/coverage.md, section
//! Baselines): the strategy of the cheapest vacuum robots. Straight ahead
//! until an obstacle, then a new heading drawn uniformly at random among
//! the headings that lead into free space (rejection from the uniform
//! circle), and so on; seeded (`ChaCha8Rng`), from the centre of the free
//! cell nearest the map's lower-left corner.
//!
//! The straight runs are cast through the cells (in cell units, where the
//! grid lines are integers) to the first occupied cell; through a grid
//! vertex the run stops unless the three cells beyond it are free, so a
//! run never slips between two obstacles that touch at a corner (the rule
//! of `ldc_floor::segment_in_free`).

use super::builder::Builder;
use ldc_core::{Meter, Stop};
use ldc_floor::FloorMap;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// Ties of crossing times closer than this (cell units) are a vertex.
const TIE: f64 = 1e-12;

/// The cell index along one axis that a run from `u` in direction `v`
/// enters first.
fn start_index(u: f64, v: f64) -> i64 {
    let r = u.round();
    let on = (u - r).abs() <= ldc_floor::SNAP;
    match (on, v > 0.0) {
        (true, true) => r as i64,
        (true, false) if v < 0.0 => r as i64 - 1,
        _ => u.floor() as i64,
    }
}

/// Distance (cell units) from `u` along the unit direction `v` to the
/// first wall, at most `max`.
fn cast(map: &FloorMap, u: [f64; 2], v: [f64; 2], max: f64) -> f64 {
    let (mut i, mut j) = (start_index(u[0], v[0]), start_index(u[1], v[1]));
    if !map.is_free_at(i, j) {
        return 0.0;
    }
    let next = |c: i64, uu: f64, vv: f64| -> f64 {
        if vv > 0.0 {
            (c as f64 + 1.0 - uu) / vv
        } else if vv < 0.0 {
            (c as f64 - uu) / vv
        } else {
            f64::INFINITY
        }
    };
    let (si, sj) = (v[0].signum() as i64, v[1].signum() as i64);
    loop {
        let (tx, ty) = (next(i, u[0], v[0]), next(j, u[1], v[1]));
        let t = tx.min(ty);
        if t >= max {
            return max;
        }
        if (tx - ty).abs() <= TIE {
            // a vertex: the three cells beyond must be free
            let ok = map.is_free_at(i + si, j)
                && map.is_free_at(i, j + sj)
                && map.is_free_at(i + si, j + sj);
            if !ok {
                return t;
            }
            i += si;
            j += sj;
        } else if tx < ty {
            if !map.is_free_at(i + si, j) {
                return t;
            }
            i += si;
        } else {
            if !map.is_free_at(i, j + sj) {
                return t;
            }
            j += sj;
        }
    }
}

/// A heading from `u` that leads into free space, uniform among those.
fn heading(map: &FloorMap, u: [f64; 2], rng: &mut ChaCha8Rng) -> Option<[f64; 2]> {
    for _ in 0..256 {
        let th = TAU * rng.r#gen::<f64>();
        let v = [th.cos(), th.sin()];
        if cast(map, u, v, 1.0) > 1e-9 {
            return Some(v);
        }
    }
    None
}

/// Run the random bounce until the builder is full (one unit of work is
/// one run).
pub(crate) fn random_bounce(
    b: &mut Builder,
    map: &FloorMap,
    seed: u64,
    meter: &Meter,
) -> Result<(), Stop> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let h = map.cell();
    let mut u = map.to_cell_units(b.at());
    let mut runs = 0u64;
    while !b.full() {
        let Some(v) = heading(map, u, &mut rng) else {
            break;
        };
        let max = b.remaining() / h + 1.0;
        let t = cast(map, u, v, max);
        let mut q = [u[0] + t * v[0], u[1] + t * v[1]];
        for x in &mut q {
            if (*x - x.round()).abs() <= 1e-9 {
                *x = x.round();
            }
        }
        if !b.line_to(map.grid_point(q[0], q[1])) {
            break;
        }
        u = q;
        runs += 1;
        if runs.is_multiple_of(1024)
            && let Some(s) = meter.check(runs)
        {
            return Err(s);
        }
    }
    Ok(())
}
