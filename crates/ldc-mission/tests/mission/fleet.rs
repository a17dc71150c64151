//! Robots along one curve and battery sorties.

use super::golden_billiard;
use ldc_mission::fleet::*;

#[test]
fn closest_approach_is_exact_against_sampling() {
    let p = Polyline::new(golden_billiard(20.0, 1.0)).unwrap();
    let n = 3;
    let starts = offsets(p.length(), n);
    let dur = p.length() / n as f64;
    let sep = min_separation(&p, &starts, dur).unwrap();
    // brute force: 20000 moments; the exact minimum is below every sample
    // and within the distance two robots cover in half a step (2 * dt / 2)
    let m = 20_000;
    let dt = dur / m as f64;
    let mut brute = f64::INFINITY;
    for k in 0..=m {
        let t = k as f64 * dt;
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = (p.point_at(starts[i] + t), p.point_at(starts[j] + t));
                brute = brute.min((a[0] - b[0]).hypot(a[1] - b[1]));
            }
        }
    }
    assert!(sep.distance <= brute + 1e-12, "{} {brute}", sep.distance);
    assert!(
        brute - sep.distance <= dt + 1e-12,
        "{} {brute}",
        sep.distance
    );
    // at the reported moment the two robots are that far apart
    let (a, b) = (
        p.point_at(starts[sep.robots[0]] + sep.time),
        p.point_at(starts[sep.robots[1]] + sep.time),
    );
    assert!(((a[0] - b[0]).hypot(a[1] - b[1]) - sep.distance).abs() < 1e-12);
}

#[test]
fn sorties_continue_each_other() {
    let p = Polyline::new(golden_billiard(10.0, 1.0)).unwrap();
    let s = sorties(p.length(), 3.0).unwrap();
    assert_eq!(s.len(), 4);
    for w in s.windows(2) {
        assert_eq!(w[0].1, w[1].0);
    }
    assert_eq!(s[3].1, p.length());
    // each cut starts where the previous ended, and their lengths add up
    let mut total = 0.0;
    for &(a, b) in &s {
        let c = Polyline::new(p.cut(a, b)).unwrap();
        assert!((c.length() - (b - a)).abs() < 1e-12);
        total += c.length();
    }
    assert!((total - p.length()).abs() < 1e-12);
    assert!(sorties(1.0, 0.0).is_err());
}
