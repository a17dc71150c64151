//! Coverage measures against a brute-force Monte-Carlo over random targets
//! with exact point-to-segment distances (docs/coverage.md, section Tests).
//!
//! The brute force rebuilds the segments from the rows itself and finds a
//! target's first detection by bisection on the distance to the path's
//! prefix; it shares no code with the raster. Its statistical error is
//! `sqrt(p (1 - p) / n)`; the comparisons allow 5 of those plus the raster's
//! own error bound (seeded: the test is deterministic).
#![allow(clippy::unwrap_used)]

use ldc_core::Par;
use ldc_coverage::*;
use ldc_cube::{CubeCurve, Direction};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Pieces `(start, end, s0)` of the rows: consecutive rows joined unless
/// `s` repeats; rows with no length between jumps are points.
fn pieces(p: &Path) -> Vec<([f64; 2], [f64; 2], f64)> {
    let (s, x) = (p.s(), p.points());
    let mut out = vec![];
    let mut len = 0.0;
    let mut run_len = 0.0;
    let mut run_start = 0;
    for i in 1..=x.len() {
        let jump = i == x.len() || s[i] <= s[i - 1];
        if jump {
            if run_len <= 0.0 {
                out.push((x[run_start], x[run_start], len));
            }
            run_start = i;
            run_len = 0.0;
            continue;
        }
        let l = (x[i][0] - x[i - 1][0]).hypot(x[i][1] - x[i - 1][1]);
        if l > 0.0 {
            out.push((x[i - 1], x[i], len));
            len += l;
            run_len += l;
        }
    }
    out
}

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

/// First arc length at which the path (up to `l_end`) comes within `r` of
/// `q`, or infinity.
fn first_detection(q: [f64; 2], segs: &[([f64; 2], [f64; 2], f64)], r: f64, l_end: f64) -> f64 {
    for &(a, b, s0) in segs {
        if s0 > l_end {
            break;
        }
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let len = len.min(l_end - s0);
        let at = |t: f64| {
            let f = if len > 0.0 {
                t / (b[0] - a[0]).hypot(b[1] - a[1])
            } else {
                0.0
            };
            [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
        };
        if dist(q, a, at(len)) > r {
            continue;
        }
        let (mut lo, mut hi) = (0.0, len);
        if dist(q, a, a) <= r {
            return s0;
        }
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            if dist(q, a, at(m)) <= r {
                hi = m;
            } else {
                lo = m;
            }
        }
        return s0 + hi;
    }
    f64::INFINITY
}

/// Compare the report with `n` random targets drawn by `target`.
fn compare(
    what: &str,
    path: &Path,
    domain: &Domain,
    o: &CoverageOptions,
    n: usize,
    mut target: impl FnMut(&mut ChaCha8Rng) -> [f64; 2],
) {
    let rep = coverage(path, domain, o).unwrap();
    let segs = pieces(path);
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let l_end = rep.length;
    let t: Vec<f64> = (0..n)
        .map(|_| first_detection(target(&mut rng), &segs, o.radius, l_end))
        .collect();
    let nf = n as f64;
    for (c, b) in rep.coverage.iter().zip(&rep.accuracy.coverage) {
        let p = t.iter().filter(|&&x| x <= c.length).count() as f64 / nf;
        let tol = 5.0 * (p * (1.0 - p) / nf).sqrt().max(1.0 / nf) + b.error;
        assert!(
            (c.fraction - p).abs() <= tol,
            "{what}: P({}) raster {} brute force {p} (tol {tol})",
            c.length,
            c.fraction
        );
    }
    let e: Vec<f64> = t.iter().map(|x| x.min(l_end)).collect();
    let mean = e.iter().sum::<f64>() / nf;
    let var = e.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (nf - 1.0);
    let tol = 5.0 * (var / nf).sqrt() + rep.accuracy.expected_detection_length.error;
    assert!(
        (rep.expected_detection_length - mean).abs() <= tol,
        "{what}: E[T] raster {} brute force {mean} (tol {tol})",
        rep.expected_detection_length
    );
    let unc = t.iter().filter(|x| x.is_infinite()).count() as f64 / nf;
    let tol = 5.0 * (unc * (1.0 - unc) / nf).sqrt().max(1.0 / nf) + rep.accuracy.uncovered.error;
    assert!(
        (rep.uncovered - unc).abs() <= tol,
        "{what}: uncovered {} vs {unc}",
        rep.uncovered
    );
}

fn opts(r: f64, taus: Vec<f64>) -> CoverageOptions {
    CoverageOptions {
        radius: r,
        taus,
        par: Par::threads_n(2),
        ..Default::default()
    }
}

#[test]
fn random_walk_in_a_rectangle() {
    let rect = Rect::new([0.0, 0.0], [2.0, 1.0]).unwrap();
    let d = Domain::Rect(rect);
    let b = BaselineOptions {
        radius: 0.04,
        length: 25.0,
        seed: 5,
        ..Default::default()
    };
    let path = baseline(Pattern::RandomWalk, &b, &d).unwrap();
    let o = opts(0.04, vec![0.1, 0.3, 0.5, 0.8, 1.0]);
    compare("walk", &path, &d, &o, 40_000, |g| {
        [2.0 * g.r#gen::<f64>(), g.r#gen::<f64>()]
    });
}

#[test]
fn wrapping_curve_with_jumps() {
    // class A (both axes wrap): the polyline jumps at every wall
    let c = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let mut s = vec![];
    let mut pts = vec![];
    for g in c.polyline(12.0).unwrap() {
        s.push(g.s0);
        pts.push([g.a[0], g.a[1]]);
        s.push(g.s1);
        pts.push([g.b[0], g.b[1]]);
    }
    // every wall event is a wrap: the exit row and the re-entry row share s
    let path = Path::from_rows(&s, &pts).unwrap();
    assert!((path.length() - 12.0).abs() < 1e-9);
    let o = opts(0.02, vec![0.1, 0.25, 0.4, 0.48]);
    let rep = coverage(&path, &Domain::UnitSquare, &o).unwrap();
    assert_eq!(rep.turns, 0);
    compare("class A", &path, &Domain::UnitSquare, &o, 40_000, |g| {
        [g.r#gen::<f64>(), g.r#gen::<f64>()]
    });
}

#[test]
fn floor_plan_with_an_obstacle() {
    // a U-shaped room: the middle of the top row is occupied
    let o = ldc_floor::TextOptions {
        cell: 0.25,
        origin: [0.0, 0.0],
    };
    let d = Domain::Floor(FloorMap::from_text("#.##.\n.....\n.....\n", &o).unwrap());
    let path = Path::from_rows(
        &[0.0, 1.0, 1.375, 2.125, 2.375],
        &[
            [0.125, 0.125],
            [1.125, 0.125],
            [1.125, 0.5],
            [0.375, 0.5],
            [0.375, 0.75],
        ],
    )
    .unwrap();
    // the last segment runs up into the free cell (1, 2)
    let o = opts(0.06, vec![0.1, 0.2, 0.3]);
    compare("floor plan", &path, &d, &o, 40_000, |rng| loop {
        let q = [1.25 * rng.r#gen::<f64>(), 0.75 * rng.r#gen::<f64>()];
        if d.contains(q) {
            break q;
        }
    });
}
