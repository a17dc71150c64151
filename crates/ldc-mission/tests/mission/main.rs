//! The integration tests of ldc-mission, one test binary with one module
//! per subject.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    missing_docs,
    clippy::float_cmp
)]

mod export;
mod fleet;
mod profile;
mod turns;

use ldc_cube::{CubeCurve, Direction};

/// The golden class C billiard of the unit square (ldc-cube's exact
/// polyline), scaled by `side`: its vertices.
pub fn golden_billiard(length: f64, side: f64) -> Vec<[f64; 2]> {
    let c = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
    let segs: Vec<_> = c.polyline(length / side).unwrap().collect();
    let mut v = vec![[side * segs[0].a[0], side * segs[0].a[1]]];
    v.extend(segs.iter().map(|s| [side * s.b[0], side * s.b[1]]));
    v
}
