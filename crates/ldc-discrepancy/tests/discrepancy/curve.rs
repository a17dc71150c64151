//! Curve discrepancy: analytic cases, brute force, certified bounds, properties.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_discrepancy::curve::{curve_bounds, curve_exact_2d_cells};
use ldc_discrepancy::{
    curve_discrepancy, curve_extreme_exact_2d, curve_star_exact_2d, Bounds, Budget, CurveMeasure,
    CurveOptions, PointSet, Polyline, Stop,
};
use proptest::prelude::*;

fn poly(v: &[f64], d: usize) -> Polyline {
    Polyline::from_vertices(&PointSet::new(v.to_vec(), d).unwrap()).unwrap()
}

/// The class-A curve with the golden direction from the origin, length
/// `length`, as a polyline (one segment per wall-to-wall piece).
fn golden<const D: usize>(length: f64) -> Polyline {
    let cc = CubeCurve::<D>::class_a(Direction::golden()).unwrap();
    let mut p = Polyline::new(D).unwrap();
    for (i, s) in cc.polyline(length).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    p
}

fn opts(gap: f64, par: Par) -> CurveOptions {
    CurveOptions {
        gap,
        budget: Budget::work(20_000_000),
        par,
    }
}

/// The exact 2D star discrepancy by the sweeps.
fn star2d(c: &Polyline, par: Par) -> f64 {
    let b = curve_star_exact_2d(c, &opts(1e-4, par)).unwrap();
    assert!(b.exact && b.stopped.is_none(), "{b:?}");
    b.lower
}

/// Brute-force lower bound: |F| on a uniform grid of corners (closed boxes),
/// an independent (and slow) algorithm.
fn grid_lower_2d(c: &Polyline, m: usize) -> f64 {
    let mut best = 0.0f64;
    for i in 0..=m {
        for j in 0..=m {
            let (a, b) = (i as f64 / m as f64, j as f64 / m as f64);
            let mut l = 0.0;
            for s in 0..c.segments() {
                l += ldc_core::geom::segment_box_length(c.start(s), c.end(s), &[0.0, 0.0], &[a, b]);
            }
            best = best.max((l / c.length() - a * b).abs());
        }
    }
    best
}

#[test]
fn diagonal_is_one_quarter() {
    let c = poly(&[0.0, 0.0, 1.0, 1.0], 2);
    let e = star2d(&c, Par::Seq);
    assert!((e - 0.25).abs() < 1e-15);
    let b = curve_bounds(&c, CurveMeasure::Star, &opts(1e-4, Par::Seq)).unwrap();
    assert!(b.lower <= 0.25 + 1e-15 && 0.25 <= b.upper + 1e-15 && b.upper - b.lower <= 1e-4);
    // 3D diagonal: sup over r of |min(r) - r1 r2 r3| (attained at r = (t, t, t)): t - t^3,
    // maximal at t = 1/sqrt3: 2/(3 sqrt3).
    let c3 = poly(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3);
    let b = curve_bounds(&c3, CurveMeasure::Star, &opts(1e-4, Par::threads_n(2))).unwrap();
    let v = 2.0 / (3.0 * 3f64.sqrt());
    assert!(b.lower <= v + 1e-12 && v <= b.upper + 1e-12, "{b:?}");
}

#[test]
fn horizontal_segment_jumps() {
    for c in [0.3, 0.5, 0.8] {
        let h = poly(&[0.0, c, 1.0, c], 2);
        let e = star2d(&h, Par::Seq);
        let want = f64::max(c, 1.0 - c);
        assert!((e - want).abs() < 1e-14, "c = {c}: {e} vs {want}");
        let v = poly(&[c, 0.0, c, 1.0], 2);
        assert!((star2d(&v, Par::Seq) - want).abs() < 1e-14);
        let b = curve_bounds(&h, CurveMeasure::Star, &opts(1e-3, Par::Seq)).unwrap();
        assert!(b.lower <= want + 1e-14 && want <= b.upper + 1e-14);
    }
}

#[test]
fn golden_curve_reference_magnitude() {
    // docs/MATH.md section 2.7: class A, a = (1, (sqrt5-1)/2), from the origin, L = 10: 0.0460
    // (a lower bound from a 201 x 201 grid; the exact sup is at least that).
    let p = golden::<2>(10.0);
    let e = star2d(&p, Par::threads_n(2));
    let g = grid_lower_2d(&p, 200);
    assert!((g - 0.0460).abs() < 5e-5, "grid {g}");
    assert!(e >= g - 1e-15 && e < g + 0.01, "exact {e} grid {g}");
    let b = curve_bounds(&p, CurveMeasure::Star, &opts(1e-4, Par::threads_n(2))).unwrap();
    assert!(b.lower <= e + 1e-13 && e <= b.upper + 1e-13, "{b:?} {e}");
}

/// Brute-force lower bound of the extreme discrepancy: |F| over closed boxes
/// with corners on a uniform grid (independent of the cell engine).
fn grid_lower_extreme_2d(c: &Polyline, m: usize) -> f64 {
    let g = |i: usize| i as f64 / m as f64;
    let mut best = 0.0f64;
    for c1 in 0..=m {
        for r1 in c1..=m {
            for c2 in 0..=m {
                for r2 in c2..=m {
                    let (lo, hi) = ([g(c1), g(c2)], [g(r1), g(r2)]);
                    let l: f64 = (0..c.segments())
                        .map(|s| ldc_core::geom::segment_box_length(c.start(s), c.end(s), &lo, &hi))
                        .sum();
                    let v = (hi[0] - lo[0]) * (hi[1] - lo[1]);
                    best = best.max((l / c.length() - v).abs());
                }
            }
        }
    }
    best
}

/// Brute-force lower bound of the 3D star discrepancy on a grid of closed boxes.
fn grid_lower_star_3d(c: &Polyline, m: usize) -> f64 {
    let mut best = 0.0f64;
    for i in 0..=m {
        for j in 0..=m {
            for k in 0..=m {
                let r = [
                    i as f64 / m as f64,
                    j as f64 / m as f64,
                    k as f64 / m as f64,
                ];
                let l: f64 = (0..c.segments())
                    .map(|s| {
                        ldc_core::geom::segment_box_length(c.start(s), c.end(s), &[0.0; 3], &r)
                    })
                    .sum();
                best = best.max((l / c.length() - r[0] * r[1] * r[2]).abs());
            }
        }
    }
    best
}

/// The polyline with axis `k` reflected (`x_k -> 1 - x_k`).
fn reflect(v: &[f64], d: usize, k: usize) -> Vec<f64> {
    v.iter()
        .enumerate()
        .map(|(i, &x)| if i % d == k { 1.0 - x } else { x })
        .collect()
}

#[test]
fn extreme_analytic_cases() {
    // the diagonal (t, t): F([c1,r1]x[c2,r2]) = |[c1,r1] cap [c2,r2]| - w1 w2 <=
    // min(w1, w2) - w1 w2 <= w - w^2 <= 1/4 (the square [c, c + 1/2]^2), and
    // -F <= w1 w2 - overlap <= x (1 - x) <= 1/4 (the box [0, 1/2) x (1/2, 1]):
    // the extreme discrepancy of the diagonal is 1/4, and so is the
    // anti-diagonal's (a reflection).
    for v in [[0.0, 0.0, 1.0, 1.0], [0.0, 1.0, 1.0, 0.0]] {
        let c = poly(&v, 2);
        let e = curve_extreme_exact_2d(&c, &opts(1e-4, Par::Seq)).unwrap();
        assert!(e.exact && (e.upper - 0.25).abs() < 1e-14, "{e:?}");
    }
    // a horizontal or vertical segment (full or partial): the thin box around
    // it has l = L and volume -> 0, so D = 1 (open and closed boxes matter)
    for v in [
        [0.0, 0.3, 1.0, 0.3],
        [0.2, 0.0, 0.2, 0.7],
        [0.1, 1.0, 0.6, 1.0],
        [0.0, 0.0, 0.0, 1.0],
    ] {
        let c = poly(&v, 2);
        let e = curve_extreme_exact_2d(&c, &opts(1e-4, Par::Seq)).unwrap();
        assert!(e.exact && (e.upper - 1.0).abs() < 1e-14, "{v:?}: {e:?}");
    }
    // the star cell engine reproduces the analytic star cases
    let h = poly(&[0.0, 0.3, 1.0, 0.3], 2);
    let s = curve_exact_2d_cells(&h, CurveMeasure::Star, &opts(1e-4, Par::Seq)).unwrap();
    assert!(s.exact && (s.upper - 0.7).abs() < 1e-14, "{s:?}");
    // 3D extreme of the diagonal is at least its star value 2/(3 sqrt 3)
    let c3 = poly(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3);
    let b = curve_bounds(&c3, CurveMeasure::Extreme, &opts(2e-2, Par::threads_n(2))).unwrap();
    assert!(
        b.upper >= 2.0 / (3.0 * 3f64.sqrt()) - 1e-12 && b.upper - b.lower <= 2e-2,
        "{b:?}"
    );
}

#[test]
fn golden_curve_extreme_exact() {
    let p = golden::<2>(6.0);
    let e = curve_extreme_exact_2d(&p, &opts(1e-4, Par::threads_n(2))).unwrap();
    assert!(e.exact);
    let b = curve_bounds(&p, CurveMeasure::Extreme, &opts(1e-3, Par::Seq)).unwrap();
    assert!(
        b.lower <= e.upper + 1e-13 && e.upper <= b.upper + 1e-13,
        "{b:?} {e:?}"
    );
    let g = grid_lower_extreme_2d(&p, 24);
    assert!(g <= e.upper + 1e-13, "grid {g} exact {e:?}");
    assert!(e.upper >= star2d(&p, Par::Seq) - 1e-13);
    let s = Par::Seq;
    assert_eq!(e, curve_extreme_exact_2d(&p, &opts(1e-4, s)).unwrap());
}

#[test]
fn certified_3d_above_brute_force() {
    let p = golden::<3>(10.0);
    let b = curve_bounds(&p, CurveMeasure::Star, &opts(1e-4, Par::threads_n(2))).unwrap();
    let g = grid_lower_star_3d(&p, 40);
    assert!(b.lower <= b.upper && b.upper - b.lower <= 1e-4);
    assert!(g <= b.upper + 1e-13, "grid {g} {b:?}");
    assert!(b.lower >= g - 2e-2, "grid {g} {b:?}");
}

fn arb_vertices(d: usize) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(0.0f64..=1.0, (3 * d)..(7 * d)).prop_map(move |mut v| {
        let n = v.len() / d * d;
        v.truncate(n);
        // snap some coordinates to a coarse grid to create axis-parallel pieces and ties
        for x in v.iter_mut().step_by(3) {
            *x = (*x * 4.0).round() / 4.0;
        }
        v
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn exact_2d_inside_certified_and_above_grid(v in arb_vertices(2)) {
        let c = Polyline::from_vertices(&PointSet::new(v.clone(), 2).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let e = star2d(&c, Par::Seq);
        let b = curve_bounds(&c, CurveMeasure::Star, &opts(1e-3, Par::Seq)).unwrap();
        prop_assert!(b.lower <= b.upper);
        prop_assert!(b.upper - b.lower <= 1e-3);
        prop_assert!(b.lower <= e + 1e-12 && e <= b.upper + 1e-12, "{:?} exact {}", b, e);
        prop_assert!(e >= grid_lower_2d(&c, 64) - 1e-12);
        // reversing the polyline (order and direction of segments) changes nothing
        let rev: Vec<f64> = v.chunks(2).rev().flatten().copied().collect();
        let r = Polyline::from_vertices(&PointSet::new(rev, 2).unwrap()).unwrap();
        let er = star2d(&r, Par::threads_n(2));
        prop_assert!((er - e).abs() < 1e-12);
    }

    #[test]
    fn certified_3d_properties(v in arb_vertices(3)) {
        let c = Polyline::from_vertices(&PointSet::new(v, 3).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let a = curve_bounds(&c, CurveMeasure::Star, &opts(2e-3, Par::Seq)).unwrap();
        prop_assert!(a.lower <= a.upper && a.upper - a.lower <= 2e-3);
        let b = curve_bounds(&c, CurveMeasure::Star, &opts(2e-3, Par::threads_n(2))).unwrap();
        prop_assert_eq!(a, b);
    }

    #[test]
    fn star_cells_match_sweep(v in arb_vertices(2)) {
        // two independent exact algorithms: the sweep and the exact cell engine
        let c = Polyline::from_vertices(&PointSet::new(v, 2).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let e = star2d(&c, Par::Seq);
        let x = curve_exact_2d_cells(&c, CurveMeasure::Star, &opts(1e-4, Par::Seq)).unwrap();
        prop_assert!(x.exact);
        prop_assert!((x.upper - e).abs() < 1e-12, "cells {:?} sweep {}", x, e);
    }

    #[test]
    fn certified_3d_above_grid(v in arb_vertices(3)) {
        let c = Polyline::from_vertices(&PointSet::new(v, 3).unwrap());
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        let b = curve_bounds(&c, CurveMeasure::Star, &opts(1e-3, Par::Seq)).unwrap();
        prop_assert!(grid_lower_star_3d(&c, 12) <= b.upper + 1e-12);
    }

}

/// Seeds of the exact extreme cases.
const EXTREME_SEEDS: [u64; 8] = [1, 2, 3, 4, 5, 6, 7, 8];

/// Vertices like [`arb_vertices`] from a fixed seed (the exact extreme
/// solve can take minutes on unlucky nearly axis-parallel inputs, so the
/// cases here are fixed rather than drawn anew on every run).
fn seeded_vertices(seed: u64, d: usize) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let n = (3 + (next() * 4.0) as usize) * d;
    let mut v: Vec<f64> = (0..n).map(|_| next()).collect();
    for x in v.iter_mut().step_by(3) {
        *x = (*x * 4.0).round() / 4.0;
    }
    v
}

#[test]
fn extreme_at_least_star() {
    for seed in EXTREME_SEEDS {
        let v = seeded_vertices(seed, 2);
        let Ok(c) = Polyline::from_vertices(&PointSet::new(v.clone(), 2).unwrap()) else {
            continue;
        };
        let e = star2d(&c, Par::Seq);
        let x =
            curve_discrepancy(&c, CurveMeasure::Extreme, &opts(1e-2, Par::threads_n(2))).unwrap();
        assert!(
            x.lower <= x.upper && x.upper - x.lower <= 1e-2,
            "seed {seed}"
        );
        // every anchored box is a box
        assert!(x.exact, "seed {seed}");
        assert!(x.upper >= e - 1e-12, "seed {seed}");
        assert!(x.upper <= 1.0 + 1e-12, "seed {seed}");
        // brute force never exceeds the exact value
        assert!(
            grid_lower_extreme_2d(&c, 8) <= x.upper + 1e-12,
            "seed {seed}"
        );
        // the certified bounds bracket it
        let b = curve_bounds(&c, CurveMeasure::Extreme, &opts(1e-2, Par::Seq)).unwrap();
        assert!(
            b.lower <= x.upper + 1e-12 && x.upper <= b.upper + 1e-12,
            "seed {seed}: {b:?} {x:?}"
        );
        // the extreme discrepancy does not change under reflections of an axis
        for k in 0..2 {
            let r = Polyline::from_vertices(&PointSet::new(reflect(&v, 2, k), 2).unwrap()).unwrap();
            let y = curve_extreme_exact_2d(&r, &opts(1e-2, Par::Seq)).unwrap();
            assert!(
                (y.upper - x.upper).abs() < 1e-12,
                "seed {seed} axis {k}: {y:?} vs {x:?}"
            );
        }
    }
}

/// Seeded polylines in the style of [`seeded_vertices`], with extra
/// degeneracies: segments in the faces `x = 0` / `y = 1`, a repeated vertex
/// and a jump (two segments not joined).
fn degenerate_polyline(seed: u64) -> Option<Polyline> {
    let v = seeded_vertices(seed, 2);
    let mut p = Polyline::new(2).unwrap();
    let n = v.len() / 2;
    for i in 1..n {
        p.push(&v[2 * i - 2..2 * i], &v[2 * i..2 * i + 2], i - 1)
            .unwrap();
    }
    match seed % 4 {
        0 => p.push(&[0.0, 0.2], &[0.0, 0.9], n).unwrap(),
        1 => p.push(&[0.1, 1.0], &[0.7, 1.0], n).unwrap(),
        2 => {
            // a repeated vertex (zero-length segment, dropped) and a jump
            p.push(&[0.5, 0.5], &[0.5, 0.5], n).unwrap();
            p.push(&[0.3, 0.6], &[0.9, 0.1], n + 1).unwrap();
        }
        _ => {}
    }
    p.check_nonempty().ok().map(|_| p)
}

#[test]
fn extreme_direct_matches_cells() {
    for seed in 1..=24u64 {
        let Some(c) = degenerate_polyline(seed) else {
            continue;
        };
        let t = std::time::Instant::now();
        let e = curve_extreme_exact_2d(&c, &opts(1e-4, Par::Seq)).unwrap();
        let te = t.elapsed();
        let t = std::time::Instant::now();
        let x = curve_exact_2d_cells(&c, CurveMeasure::Extreme, &opts(1e-4, Par::Seq)).unwrap();
        eprintln!(
            "seed {seed}: n {} direct {} ({:?}, {} work) cells {} ({:?})",
            c.segments(),
            e.upper,
            te,
            e.work,
            x.upper,
            t.elapsed()
        );
        assert!(e.exact && x.exact);
        assert!(
            (e.upper - x.upper).abs() < 1e-12,
            "seed {seed}: direct {e:?} cells {x:?}"
        );
    }
}

#[test]
fn extreme_direct_closed_forms() {
    // V from (0, 1) to (0.5, 0) to (1, 1): the box [1/2 - t/2, 1/2 + t/2] x [0, t]
    // (both top corners on the arms: an edge of the arrangement with two
    // sliding corners) has l/L = t and width t, so F = t - t^2: at least 1/4;
    // the cell engine is the reference.
    let v = poly(&[0.0, 1.0, 0.5, 0.0, 1.0, 1.0], 2);
    let e = curve_extreme_exact_2d(&v, &opts(1e-4, Par::Seq)).unwrap();
    let x = curve_exact_2d_cells(&v, CurveMeasure::Extreme, &opts(1e-4, Par::Seq)).unwrap();
    assert!(
        e.upper >= 0.25 - 1e-14 && (e.upper - x.upper).abs() < 1e-12,
        "{e:?} {x:?}"
    );
    // a closed diamond: the empty inscribed square [1/4, 3/4]^2 (four corners
    // on the four sides, a degenerate 4-cycle) has -F = 1/4
    let d = poly(&[0.5, 0.0, 1.0, 0.5, 0.5, 1.0, 0.0, 0.5, 0.5, 0.0], 2);
    let e = curve_extreme_exact_2d(&d, &opts(1e-4, Par::Seq)).unwrap();
    let x = curve_exact_2d_cells(&d, CurveMeasure::Extreme, &opts(1e-4, Par::Seq)).unwrap();
    assert!(
        e.upper >= 0.25 - 1e-14 && (e.upper - x.upper).abs() < 1e-12,
        "{e:?} {x:?}"
    );
    // star <= extreme <= 4 star (inclusion-exclusion over the four corners)
    for seed in [3u64, 9, 14] {
        let Some(c) = degenerate_polyline(seed) else {
            continue;
        };
        let s = star2d(&c, Par::Seq);
        let e = curve_extreme_exact_2d(&c, &opts(1e-4, Par::Seq)).unwrap();
        assert!(
            e.upper >= s - 1e-13 && e.upper <= 4.0 * s + 1e-13,
            "seed {seed}"
        );
        assert!(
            grid_lower_extreme_2d(&c, 10) <= e.upper + 1e-12,
            "seed {seed}"
        );
        // thread count does not change the result
        let p = curve_extreme_exact_2d(&c, &opts(1e-4, Par::threads_n(2))).unwrap();
        assert_eq!(e, p, "seed {seed}");
    }
}

/// The one rule of an expired budget: the bounds reached, `exact` false,
/// `stopped` set (never an error), for every curve algorithm.
fn assert_stopped(b: &Bounds, stop: Stop) {
    assert!(!b.exact && b.stopped == Some(stop), "{b:?}");
    assert!(
        0.0 <= b.lower && b.lower <= b.upper && b.upper <= 1.0,
        "{b:?}"
    );
}

#[test]
fn extreme_direct_work_budget_returns_bounds() {
    let c = degenerate_polyline(16).unwrap();
    let o = CurveOptions {
        budget: Budget::work(10),
        par: Par::Seq,
        ..CurveOptions::default()
    };
    let r = curve_extreme_exact_2d(&c, &o).unwrap();
    assert_stopped(&r, Stop::Work);
    let exact = curve_extreme_exact_2d(&c, &opts(1e-4, Par::Seq)).unwrap();
    assert!(r.lower <= exact.lower + 1e-14 && exact.upper <= r.upper + 1e-14);
}

#[test]
fn star_2d_time_budget_returns_bounds() {
    // an expired deadline skips the remaining sweeps; what was found is a
    // lower bound of the exact value, and no budget gives the exact value
    let c = golden::<2>(1000.0);
    let exact = curve_discrepancy(&c, CurveMeasure::Star, &CurveOptions::default()).unwrap();
    let o = CurveOptions {
        budget: Budget::time(std::time::Duration::ZERO),
        par: Par::Seq,
        ..CurveOptions::default()
    };
    let r = curve_discrepancy(&c, CurveMeasure::Star, &o).unwrap();
    assert_stopped(&r, Stop::Time);
    assert!(r.lower <= exact.lower && exact.upper <= r.upper, "{r:?}");
}

#[test]
fn extreme_direct_time_budget_returns_bounds() {
    // about 200 segments: seconds of work in the test profile; a zero time
    // budget stops at the first check between batches of work
    let c = golden::<2>(146.0);
    let o = CurveOptions {
        budget: Budget::time(std::time::Duration::ZERO),
        par: Par::Seq,
        ..CurveOptions::default()
    };
    let r = curve_extreme_exact_2d(&c, &o).unwrap();
    assert_stopped(&r, Stop::Time);
    let s = star2d(&c, Par::Seq);
    // the star value is a lower bound of the extreme one
    assert!(s <= r.upper + 1e-13, "{r:?} star {s}");
}

#[test]
fn time_budget_returns_bounds_in_3d() {
    // a long 3D curve (about 1400 segments) to a tiny gap, no time at all:
    // the root's bounds come back; the deadline is checked between batches
    let polyline = golden::<3>;
    let p = polyline(830.0);
    let o = CurveOptions {
        gap: 1e-9,
        budget: Budget::time(std::time::Duration::ZERO),
        par: Par::Seq,
    };
    let r = curve_bounds(&p, CurveMeasure::Star, &o).unwrap();
    assert_stopped(&r, Stop::Time);
    let w = curve_bounds(
        &p,
        CurveMeasure::Star,
        &CurveOptions {
            budget: Budget::work(2000),
            ..o.clone()
        },
    )
    .unwrap();
    assert_stopped(&w, Stop::Work);
    assert!(w.lower >= r.lower && w.upper <= r.upper, "{r:?} {w:?}");
    // a generous deadline is not an error, and gives the same bounds as an
    // unbounded run on a small case
    let small = polyline(20.0);
    let a = curve_bounds(&small, CurveMeasure::Star, &opts(1e-3, Par::Seq)).unwrap();
    let b = curve_bounds(
        &small,
        CurveMeasure::Star,
        &CurveOptions {
            budget: Budget::time(std::time::Duration::from_secs(3600)),
            ..opts(1e-3, Par::Seq)
        },
    )
    .unwrap();
    assert_eq!((a.lower, a.upper, a.stopped), (b.lower, b.upper, b.stopped));
    let u = curve_bounds(
        &small,
        CurveMeasure::Star,
        &CurveOptions {
            budget: Budget::time(std::time::Duration::MAX),
            ..opts(1e-3, Par::Seq)
        },
    )
    .unwrap();
    assert_eq!(a, u);
}

/// A fuzz find (seed 42): an 8-vertex polyline with two vertices 1e-181
/// and 7e-66 from the wall `x = 0`, making nearly vertical segments.
const NEAR_WALL: [f64; 16] = [
    0.0025968737051150284,
    0.0,
    0.6173820422135577,
    0.013068731356133132,
    0.40791563719951707,
    0.0,
    1.3479948356402652e-181,
    0.9197919797630955,
    0.8176388588136163,
    0.19902210366112327,
    0.4479742345682724,
    0.9694077939484197,
    6.777319866760399e-66,
    0.30818984190450216,
    0.0,
    0.14162907967719623,
];

/// [`NEAR_WALL`] with those two coordinates at 0.
fn at_wall() -> [f64; 16] {
    let mut z = NEAR_WALL;
    z[6] = 0.0;
    z[12] = 0.0;
    z
}

// The sweep's ramps of those segments have slopes near 1e64; in f64 the
// running slope lost the other ramps to them and the "exact" value was
// 1.18 (above the 1 no discrepancy exceeds). Moving a vertex by delta
// changes the length in any box, and the total, by at most 2 delta, so
// the value must equal the one with those coordinates at 0 to about
// 4 delta / L + rounding; the certified bracket of the cells algorithm
// (a second method, stopped early here: its exact run takes half a
// minute on these cells) must hold it, and a grid of corners stay below.
#[test]
fn nearly_vertical_segments_keep_the_sweep_exact() {
    let (a, b) = (poly(&NEAR_WALL, 2), poly(&at_wall(), 2));
    let (va, vb) = (star2d(&a, Par::Seq), star2d(&b, Par::Seq));
    assert!(va <= 1.0 && (va - vb).abs() < 1e-13, "{va} vs {vb}");
    let quick = CurveOptions {
        budget: Budget::work(200_000),
        ..opts(1e-4, Par::Seq)
    };
    let cells = curve_exact_2d_cells(&a, CurveMeasure::Star, &quick).unwrap();
    assert!(
        cells.lower <= va + 1e-12 && va <= cells.upper + 1e-12,
        "{cells:?} vs {va}"
    );
    assert!(grid_lower_2d(&a, 64) <= va + 1e-12);
}

// The same find for the extreme discrepancy (the strips' scans keep the
// same kind of running slope), on its last three vertices: equal to the
// value with the tiny coordinate at 0 (Lipschitz, as above), at most 1.
#[test]
fn nearly_vertical_segments_keep_the_strips_exact() {
    let ext = |v: &[f64]| {
        let b = curve_extreme_exact_2d(&poly(v, 2), &opts(1e-4, Par::Seq)).unwrap();
        assert!(b.exact, "{b:?}");
        b.lower
    };
    let (va, vb) = (ext(&NEAR_WALL[10..]), ext(&at_wall()[10..]));
    assert!(va <= 1.0 && (va - vb).abs() < 1e-13, "{va} vs {vb}");
}
