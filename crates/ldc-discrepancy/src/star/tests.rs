use super::*;
use crate::sequences;
use crate::{BoxKind, BoxWitness};
use approx::assert_abs_diff_eq;
use proptest::prelude::*;

fn lcg_rows(n: usize, d: usize, seed: u64, levels: u64) -> Vec<Vec<f64>> {
    let mut r = rng::Rng::new(seed, 99);
    (0..n)
        .map(|_| {
            (0..d)
                .map(|_| {
                    if levels > 0 {
                        // coarse grid: many ties, coordinates 0 and 1 included
                        r.below(levels as usize + 1) as f64 / levels as f64
                    } else {
                        r.uniform()
                    }
                })
                .collect()
        })
        .collect()
}

fn lcg_points(n: usize, d: usize, seed: u64, levels: u64) -> PointSet<'static> {
    PointSet::from_rows(&lcg_rows(n, d, seed, levels)).unwrap()
}

fn halton(n: usize, d: usize) -> PointSet<'static> {
    sequences::halton(n, d).unwrap()
}

fn opts(par: Par) -> StarOptions {
    StarOptions {
        par,
        ..StarOptions::default()
    }
}

fn exact(p: &PointSet, par: Par) -> Bounds {
    let b = star_exact(p, &opts(par)).unwrap();
    assert!(b.exact && b.stopped.is_none());
    b
}

fn witness(b: &Bounds) -> &BoxWitness {
    b.witness.as_ref().unwrap()
}

fn bounds(p: &PointSet, gap: f64, par: Par, warm_start: usize) -> Bounds {
    star_bounds(
        p,
        &StarOptions {
            gap,
            par,
            warm_start,
            ..StarOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn one_point_golden() {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for par in [Par::Seq, Par::threads_n(2)] {
        let one = PointSet::new(vec![g, g], 2).unwrap();
        let r = exact(&one, par);
        assert_abs_diff_eq!(r.lower, g, epsilon = 1e-15);
        let b = star_brute_force(&one).unwrap();
        assert_abs_diff_eq!(b.lower, g, epsilon = 1e-15);
    }
}

#[test]
fn halton_10_with_origin() {
    let p = halton(10, 2);
    let r = exact(&p, Par::Seq);
    assert_abs_diff_eq!(r.lower, 0.26666666666666666, epsilon = 1e-15);
    let b = star_brute_force(&p).unwrap();
    assert_abs_diff_eq!(b.lower, r.lower, epsilon = 1e-15);
}

#[test]
fn halton_1000_published_value_and_box() {
    let p = halton(1000, 2);
    let r = exact(&p, Par::threads_n(2));
    assert_abs_diff_eq!(r.lower, 0.006848379629629808, epsilon = 1e-16);
    assert_eq!(witness(&r).kind, BoxKind::Closed);
    assert_abs_diff_eq!(witness(&r).corner[0], 0.6591796875, epsilon = 1e-15);
    assert_abs_diff_eq!(witness(&r).corner[1], 0.8285322359396432, epsilon = 1e-15);
    assert_abs_diff_eq!(witness(&r).local, r.lower, epsilon = 0.0);
}

#[test]
fn one_dimensional_formula() {
    for (n, seed) in [(1, 1), (7, 2), (50, 3), (200, 4)] {
        let p = lcg_points(n, 1, seed, 0);
        let r = exact(&p, Par::Seq);
        let mut xs: Vec<f64> = p.iter().map(|v| v[0]).collect();
        xs.sort_by(f64::total_cmp);
        let nf = n as f64;
        let formula = 1.0 / (2.0 * nf)
            + xs.iter()
                .enumerate()
                .map(|(i, &x)| (x - (2.0 * i as f64 + 1.0) / (2.0 * nf)).abs())
                .fold(0.0, f64::max);
        assert_abs_diff_eq!(r.lower, formula, epsilon = 1e-14);
        assert_abs_diff_eq!(witness(&r).local, r.lower, epsilon = 0.0);
    }
}

#[test]
fn dem_matches_brute_force_small_sets() {
    // random sets, tie-heavy grid sets (with 0 and 1 coordinates), Halton
    for d in 2..=4 {
        for seed in 0..6 {
            let n = [3, 8, 13][seed as usize % 3] - if d == 4 { 2 } else { 0 };
            for levels in [0, 4] {
                let p = lcg_points(n, d, seed + 10 * d as u64, levels);
                let e = exact(&p, Par::Seq);
                let b = star_brute_force(&p).unwrap();
                assert_abs_diff_eq!(e.lower, b.lower, epsilon = 1e-15);
                assert_abs_diff_eq!(witness(&e).local, e.lower, epsilon = 1e-15);
            }
        }
    }
    let p = halton(30, 3);
    assert_abs_diff_eq!(
        exact(&p, Par::Seq).lower,
        star_brute_force(&p).unwrap().lower,
        epsilon = 1e-15
    );
}

#[test]
fn bad_input_is_reported() {
    let b = StarOptions {
        gap: 0.0,
        ..StarOptions::default()
    };
    let p = PointSet::new(vec![0.5], 1).unwrap();
    assert!(matches!(
        star_bounds(&p, &b),
        Err(DiscrepancyError::InvalidParameter { name: "gap", .. })
    ));
    assert!(matches!(
        star_discrepancy(&p, &b),
        Err(DiscrepancyError::InvalidParameter { name: "gap", .. })
    ));
}

/// Whether the bounds reached the gap (finished, not stopped).
fn reached(b: &Bounds, gap: f64) -> bool {
    b.stopped.is_none() && b.upper - b.lower <= gap
}

#[test]
fn bounds_bracket_exact() {
    for (n, d, gaps) in [
        (60, 2, [0.05, 0.005]),
        (40, 3, [0.05, 0.01]),
        (25, 5, [0.1, 0.05]),
    ] {
        let p = halton(n, d);
        let e = exact(&p, Par::Seq).lower;
        for gap in gaps {
            let b = bounds(&p, gap, Par::Seq, 2000);
            assert!(reached(&b, gap));
            assert!(
                b.lower <= e && e <= b.upper,
                "{} <= {e} <= {}",
                b.lower,
                b.upper
            );
            assert_abs_diff_eq!(witness(&b).local, b.lower, epsilon = 0.0);
        }
    }
}

/// Where most boundary points leave a cell's lower corner on several axes
/// (d = 7, 8), so the relaxed multi-point terms carry the bound: tight
/// gaps, two threads, against the exact value.
#[test]
fn bounds_bracket_exact_in_high_dimensions() {
    for (n, d, gap) in [(36, 7, 0.002), (30, 8, 0.003)] {
        let p = halton(n, d);
        let e = exact(&p, Par::threads_n(2)).lower;
        let b = bounds(&p, gap, Par::threads_n(2), 50);
        assert!(reached(&b, gap));
        assert!(
            b.lower <= e && e <= b.upper,
            "d={d}: {} <= {e} <= {}",
            b.lower,
            b.upper
        );
    }
}

fn heuristic(p: &PointSet, seed: u64, iterations: usize, par: Par) -> Bounds {
    let o = StarOptions {
        seed,
        iterations,
        par,
        ..StarOptions::default()
    };
    star_heuristic(p, &o).unwrap()
}

#[test]
fn heuristic_is_reproducible_and_thread_invariant() {
    let p = halton(200, 4);
    let a = heuristic(&p, 7, 500, Par::Seq);
    let b = heuristic(&p, 7, 500, Par::threads_n(2));
    assert_eq!(a, b);
    assert!(!a.exact && a.upper.to_bits() == 1f64.to_bits());
    let e = exact(&p, Par::Seq).lower;
    assert!(a.lower <= e);
    // a decent search gets close on this easy case
    assert!(a.lower >= 0.7 * e, "{} vs {e}", a.lower);
}

#[test]
fn auto_picks_exact_for_small_sets() {
    let p = halton(100, 3);
    let r = star_discrepancy(&p, &StarOptions::default()).unwrap();
    assert_eq!(r.method, "exact");
    assert!(r.exact);
    let e = exact(&p, Par::Seq);
    assert_abs_diff_eq!(r.lower, e.lower, epsilon = 0.0);
    let o = StarOptions {
        method: StarMethod::Auto,
        budget: Budget::time(Duration::from_nanos(1)),
        gap: 0.05,
        ..StarOptions::default()
    };
    let r = star_discrepancy(&p, &o).unwrap();
    assert_eq!(r.method, "bounds");
    assert!(!r.exact);
    assert!(r.lower <= e.lower && e.lower <= r.upper);
}

#[test]
fn bounds_meet_small_gaps_in_five_and_six_dimensions() {
    // d = 5: exact is cheap enough to check against; d = 6: the gap only
    for (n, d, gap) in [(120, 5, 0.005), (100, 6, 0.01)] {
        let p = halton(n, d);
        let b = bounds(&p, gap, Par::threads_n(2), 2000);
        assert!(reached(&b, gap));
        if d == 5 {
            let e = exact(&p, Par::threads_n(2)).lower;
            assert!(
                b.lower <= e && e <= b.upper,
                "{} <= {e} <= {}",
                b.lower,
                b.upper
            );
        }
    }
}

#[test]
fn errors_name_what_is_valid() {
    let o = StarOptions {
        gap: f64::NAN,
        ..StarOptions::default()
    };
    let p = PointSet::new(vec![0.5, 0.5], 2).unwrap();
    let e = star_bounds(&p, &o).unwrap_err().to_string();
    assert!(e.contains("gap") && e.contains("> 0"), "{e}");
}

/// An expired budget is a result, not an error, for every method: the
/// bounds reached (they bracket the exact value), `exact` false, `stopped`
/// set. A zero time budget stops every method at once, a zero work budget
/// (cells) the bounds.
#[test]
fn expired_budget_returns_the_bounds_reached() {
    let p = halton(500, 5);
    // a reference the stopped runs must bracket: certified bounds
    let e = bounds(&p, 0.05, Par::Seq, 2000);
    let zero_time = Budget::time(Duration::ZERO);
    for (budget, method) in [
        (zero_time.clone(), StarMethod::Exact),
        (zero_time.clone(), StarMethod::Bounds),
        (zero_time, StarMethod::Heuristic),
        (Budget::work(0), StarMethod::Bounds),
    ] {
        {
            let o = StarOptions {
                method,
                budget: budget.clone(),
                par: Par::Seq,
                ..StarOptions::default()
            };
            let r = star_discrepancy(&p, &o).unwrap();
            assert!(!r.exact, "{method:?}");
            assert_eq!(r.method, method.name());
            assert!(r.stopped.is_some(), "{method:?} {budget:?}");
            assert!(0.0 <= r.lower && r.lower <= r.upper && r.upper <= 1.0);
            assert!(r.lower <= e.upper && e.lower <= r.upper, "{method:?}");
            assert_abs_diff_eq!(witness(&r).local, r.lower, epsilon = 0.0);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn prop_heuristic_exact_bounds_ordered(
        d in 2usize..=4,
        n in 1usize..25,
        seed in 0u64..1000,
        levels in prop_oneof![Just(0u64), Just(3u64), Just(8u64)],
    ) {
        let p = lcg_points(n, d, seed, levels);
        let e = exact(&p, Par::Seq);
        let bf = star_brute_force(&p).unwrap();
        prop_assert!((e.lower - bf.lower).abs() <= 1e-15);
        let h = heuristic(&p, seed, 200, Par::Seq);
        prop_assert!(h.lower <= e.lower + 1e-15);
        let b = bounds(&p, 0.02, Par::Seq, 100);
        prop_assert!(b.lower <= e.lower + 1e-15 && e.lower <= b.upper);
        prop_assert!(b.upper - b.lower <= 0.02);
        // a tiny gap: the cells end exact, so the lower bound is the value
        let t = bounds(&p, 1e-12, Par::Seq, 0);
        prop_assert!(reached(&t, 1e-12));
        prop_assert!((t.lower - e.lower).abs() <= 1e-15, "{} vs {}", t.lower, e.lower);
        prop_assert!(t.upper >= e.lower && t.upper - t.lower <= 1e-12);
    }

    #[test]
    fn prop_permutation_and_threads_invariant(
        d in 2usize..=4,
        n in 2usize..60,
        seed in 0u64..1000,
        levels in prop_oneof![Just(0u64), Just(5u64)],
    ) {
        let rows = lcg_rows(n, d, seed, levels);
        let p = PointSet::from_rows(&rows).unwrap();
        let e1 = exact(&p, Par::Seq);
        let e2 = exact(&p, Par::threads_n(2));
        prop_assert_eq!(&e1, &e2);
        let mut q = rows.clone();
        q.reverse();
        let k = (seed as usize) % n;
        q.rotate_left(k);
        let e3 = exact(&PointSet::from_rows(&q).unwrap(), Par::Seq);
        prop_assert!(e3.lower.to_bits() == e1.lower.to_bits());
        let b1 = bounds(&p, 0.03, Par::Seq, 100);
        let b2 = bounds(&p, 0.03, Par::threads_n(2), 100);
        prop_assert_eq!(&b1, &b2);
    }
}

/// The 2D sweep against the DEM decomposition and brute force: random
/// sets, tie-heavy grid sets (coordinates 0 and 1 included), Halton, a
/// point at the origin; the same double (bits), and its box recounted.
/// The heuristic's seed only prunes: seeded or not (0 iterations), and
/// seeded with the answer itself (the hardest pruning), the decomposition
/// gives the same value and the same box, on one thread and two; tie-heavy
/// grid sets included.
#[test]
fn seeded_decomposition_keeps_value_and_box() {
    let meter = Budget::unlimited().start();
    let sets = [
        lcg_points(300, 3, 5, 0),
        lcg_points(200, 3, 6, 8),
        lcg_points(120, 4, 7, 0),
        lcg_points(90, 5, 8, 6),
        halton(150, 4),
    ];
    for p in &sets {
        let pts = Pts::from_set(p).unwrap();
        let (plain, _) = exact::exact_dem(&pts, Par::Seq, &meter, 0.0).unwrap();
        let (top, _) = exact::exact_dem(&pts, Par::threads_n(2), &meter, plain.value).unwrap();
        for (iterations, par) in [(0, Par::Seq), (2000, Par::Seq), (2000, Par::threads_n(2))] {
            let (r, stop) = exact_seeded(&pts, &opts(par), &meter, iterations).unwrap();
            assert!(stop.is_none());
            assert_eq!(r.value.to_bits(), plain.value.to_bits());
            assert_eq!(r.attained.corner, plain.attained.corner);
            assert_eq!(r.attained.kind, plain.attained.kind);
        }
        // and through the public entry point
        let b = star_exact(p, &opts(Par::Seq)).unwrap();
        assert_eq!(b.lower.to_bits(), plain.value.to_bits());
        assert_eq!(witness(&b).corner, plain.attained.corner);
        assert_eq!(top.attained.corner, plain.attained.corner);
    }
}

#[test]
fn sweep_2d_equals_dem_and_brute_force() {
    let meter = Budget::unlimited().start();
    let mut sets: Vec<PointSet> = Vec::new();
    for seed in 0..40 {
        let n = 1 + (seed as usize * 7) % 37;
        let levels = [0, 3, 5, 16][seed as usize % 4];
        sets.push(lcg_points(n, 2, 1000 + seed, levels));
    }
    for n in [1, 2, 10, 64, 100] {
        sets.push(halton(n, 2));
    }
    sets.push(PointSet::new(vec![0.0, 0.0, 1.0, 1.0, 0.5, 1.0], 2).unwrap());
    for p in &sets {
        let pts = Pts::from_set(p).unwrap();
        let (s, stop) = sweep2d::exact_sweep_2d(&pts, Par::Seq, &meter).unwrap();
        assert!(stop.is_none());
        let (dem, _) = exact::exact_dem(&pts, Par::Seq, &meter, 0.0).unwrap();
        let brute = exact::brute_force(&pts);
        assert_eq!(s.value.to_bits(), dem.value.to_bits(), "{p:?}");
        assert_eq!(s.value.to_bits(), brute.value.to_bits(), "{p:?}");
        assert_eq!(s.attained.local.to_bits(), s.value.to_bits());
    }
}

/// Larger sets (DEM only, brute force is too slow): 2000 random points,
/// 1500 on a 40 x 40 grid (many equal values), Halton 3000; one thread and two.
#[test]
fn sweep_2d_equals_dem_on_larger_sets() {
    let meter = Budget::unlimited().start();
    for p in [
        lcg_points(2000, 2, 7, 0),
        lcg_points(1500, 2, 8, 40),
        halton(3000, 2),
    ] {
        let pts = Pts::from_set(&p).unwrap();
        let (dem, _) = exact::exact_dem(&pts, Par::threads_n(2), &meter, 0.0).unwrap();
        for par in [Par::Seq, Par::threads_n(2)] {
            let (s, _) = sweep2d::exact_sweep_2d(&pts, par, &meter).unwrap();
            assert_eq!(s.value.to_bits(), dem.value.to_bits());
        }
    }
    // and through the public entry point, which reports the sweep
    let r = star_exact(&halton(500, 2), &opts(Par::Seq)).unwrap();
    assert!(r.exact && r.method == "exact-sweep-2d");
}

/// The slabs of `star_bounds_part` tile the corners: merged, their bounds
/// bracket the exact value within the gap, whatever the number of parts,
/// with no known box, a heuristic's, or the exact value itself as `known`
/// (the hardest pruning); sets with ties on a coarse grid included (empty
/// slabs). The witness of the merged lower bound is an actual box.
#[test]
fn parts_tile_the_corners_and_merge_to_certified_bounds() {
    for (seed, levels) in [(3, 0), (8, 0), (5, 6)] {
        let p = lcg_points(60, 3, seed, levels);
        let e = exact(&p, Par::Seq).lower;
        let o = StarOptions {
            gap: 0.02,
            par: Par::Seq,
            budget: Budget::unlimited(),
            ..StarOptions::default()
        };
        let h = star_heuristic(&p, &o).unwrap();
        for parts in [1, 2, 5, 9] {
            for known in [None, Some(h.clone()), Some(Bounds::exact(e, "exact"))] {
                let k = known.as_ref().map_or(f64::NEG_INFINITY, |b| b.lower);
                let all: Vec<Bounds> = (0..parts)
                    .map(|i| star_bounds_part(&p, &o, i, parts, k).unwrap())
                    .collect();
                let m = merge_star_parts(&all, known.as_ref()).unwrap();
                assert!(
                    m.lower <= e + 1e-15 && e <= m.upper + 1e-15,
                    "{seed} {parts}: {m:?} vs {e}"
                );
                assert!(
                    m.upper - m.lower <= o.gap + 1e-12,
                    "{seed} {parts}: gap {}",
                    m.gap()
                );
                if let Some(w) = &m.witness {
                    assert_abs_diff_eq!(w.local, m.lower, epsilon = 1e-15);
                }
            }
        }
    }
    let p = lcg_points(10, 2, 1, 0);
    let o = StarOptions::default();
    assert!(star_bounds_part(&p, &o, 3, 3, 0.0).is_err());
    assert!(star_bounds_part(&p, &o, 0, 0, 0.0).is_err());
    assert!(star_bounds_part(&p, &o, 0, 2, f64::NAN).is_err());
    assert!(merge_star_parts(&[], None).is_err());
}

/// The rolling rows of the cell programme (four coordinates a pass, and
/// the rest one by one) against the tables with their choices kept
/// (`Choices`, one coordinate at a time, an independent loop): the same
/// minima and maxima of the same products, so the same bits, for every
/// count of coordinates per axis from 0 to 9, each side alone and both.
#[test]
fn programme_rows_equal_the_choices_tables() {
    use exact::{programme_sides, Choices, Rows};
    let mut r = rng::Rng::new(5, 17);
    for case in 0..300 {
        let d = 2 + case % 4;
        let lower: Vec<f64> = (0..d).map(|_| 0.3 * r.uniform()).collect();
        let upper: Vec<f64> = lower.iter().map(|&l| l + 0.1 + 0.5 * r.uniform()).collect();
        let coords: Vec<Vec<f64>> = (0..d)
            .map(|k| {
                let mut v: Vec<f64> = (0..r.below(10))
                    .map(|_| lower[k] + (upper[k] - lower[k]) * (0.01 + 0.98 * r.uniform()))
                    .collect();
                v.sort_unstable_by(f64::total_cmp);
                v
            })
            .collect();
        let t = Choices::new(&coords, &lower, &upper);
        let mut rows = Rows::default();
        let total = programme_sides::<true, true>(&coords, &lower, &upper, &mut rows, &|| false);
        assert_eq!(total, Some(t.total()));
        for j in 0..=t.total() {
            assert_eq!(
                rows.small[j].to_bits(),
                t.small(j).to_bits(),
                "case {case} small {j}"
            );
            assert_eq!(
                rows.big[j].to_bits(),
                t.big(j).to_bits(),
                "case {case} big {j}"
            );
        }
        let mut one = Rows::default();
        programme_sides::<true, false>(&coords, &lower, &upper, &mut one, &|| false).unwrap();
        assert_eq!(one.small[..=t.total()], rows.small[..=t.total()]);
        programme_sides::<false, true>(&coords, &lower, &upper, &mut one, &|| false).unwrap();
        assert_eq!(one.big[..=t.total()], rows.big[..=t.total()]);
    }
}
