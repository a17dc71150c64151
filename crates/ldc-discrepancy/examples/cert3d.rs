//! Certified 3D curve star discrepancy: bounds and evaluation counts.
#![allow(clippy::unwrap_used)]
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_discrepancy::{curve_bounds, CurveMeasure, CurveOptions, Polyline};

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let (length, gap) = (args[0], args[1]);
    // optional third argument: threads (1: sequential; default 2)
    let threads = args.get(2).map_or(2, |&t| t as usize);
    let par = if threads <= 1 {
        Par::Seq
    } else {
        Par::threads_n(threads)
    };
    let c3 = CubeCurve::<3>::class_a(Direction::golden()).unwrap();
    let mut p = Polyline::new(3).unwrap();
    for (i, s) in c3.polyline(length).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    let t = std::time::Instant::now();
    let r = curve_bounds(
        &p,
        CurveMeasure::Star,
        &CurveOptions {
            gap,
            budget: ldc_discrepancy::Budget::work(500_000_000),
            par,
        },
    );
    println!(
        "L={length} segs={} gap={gap}: {:?} in {:?}",
        p.segments(),
        r,
        t.elapsed()
    );
}
