//! Measures the rates behind `l2_cost_estimate` and `ergodic_cost_estimate`
//! (seconds per operation, one thread) and prints them next to the
//! constants in the code. Run on an idle machine, in release:
//! `cargo run --release --example calibrate -p ldc-discrepancy`.
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use ldc_core::Par;
use ldc_discrepancy::sequences::halton;
use ldc_discrepancy::{
    ergodic_cost_estimate, ergodic_points, ergodic_polyline, l2_cost_estimate,
    l2_cost_estimate_with, l2_discrepancy, l2_evaluate, ErgodicInput, ErgodicParams, L2Kind,
    L2Method, Polyline, Weights,
};
use std::time::Instant;

/// Best of three wall-clock times, in seconds.
fn time(mut f: impl FnMut()) -> f64 {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Prints the measured time, the estimate, and their ratio (the factor by
/// which the constant would change).
fn report(what: &str, measured: f64, estimate: f64) {
    println!(
        "{what:40} measured {measured:9.4} s  estimate {estimate:9.4} s  measured/estimate {:.2}",
        measured / estimate
    );
}

fn main() {
    let par = Par::Seq;
    for (n, d, kind) in [
        (4000, 6, L2Kind::Centered),
        (4000, 6, L2Kind::L2Star),
        (400_000, 2, L2Kind::L2Star),
        (400_000, 2, L2Kind::Mixture),
        (200_000, 3, L2Kind::L2Star),
        (200_000, 3, L2Kind::Centered),
        (50_000, 4, L2Kind::Mixture),
    ] {
        let p = halton(n, d).expect("valid");
        let t = time(|| {
            l2_discrepancy(&p, kind, par).expect("valid");
        });
        let e = l2_cost_estimate(n, d, kind, par).as_secs_f64();
        report(&format!("l2 {kind:?} n={n} d={d}"), t, e);
    }
    // the exact pair loop (partials, --exact) and POD weights
    let pod = Weights::Pod {
        product: vec![1.0; 6],
        order: vec![1.0; 6],
    };
    for (w, m, name) in [
        (&Weights::Classical, L2Method::Exact, "exact"),
        (&pod, L2Method::Auto, "pod"),
    ] {
        let (n, d, kind) = (4000, 6, L2Kind::Centered);
        let p = halton(n, d).expect("valid");
        let t = time(|| {
            l2_evaluate(&p, kind, w, m, par).expect("valid");
        });
        let e = l2_cost_estimate_with(n, d, kind, w, m, par).as_secs_f64();
        report(&format!("l2 {kind:?} {name} n={n} d={d}"), t, e);
    }
    let params = ErgodicParams::default();
    for (n, d) in [(20_000, 2), (2000, 4)] {
        let p = halton(n, d).expect("valid");
        let t = time(|| {
            ergodic_points(&p, params, par).expect("valid");
        });
        let e = ergodic_cost_estimate(n, d, params, ErgodicInput::Points, par).as_secs_f64();
        report(&format!("ergodic points n={n} d={d}"), t, e);
        let c = Polyline::from_vertices(&p).expect("distinct vertices");
        let s = c.segments();
        let t = time(|| {
            ergodic_polyline(&c, params, par).expect("valid");
        });
        let e = ergodic_cost_estimate(s, d, params, ErgodicInput::Polyline, par).as_secs_f64();
        report(&format!("ergodic polyline segments={s} d={d}"), t, e);
    }
}
