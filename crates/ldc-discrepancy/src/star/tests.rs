use super::*;
use crate::sequences::halton;
use approx::assert_abs_diff_eq;
use proptest::prelude::*;

fn lcg_points(n: usize, d: usize, seed: u64, levels: u64) -> Vec<Vec<f64>> {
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

#[test]
fn one_point_golden() {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for par in [Par::Seq, Par::threads_n(2)] {
        let r = star_exact(&[[g, g]], par, None).unwrap();
        assert_abs_diff_eq!(r.value, g, epsilon = 1e-15);
        let b = star_brute_force(&[[g, g]]).unwrap();
        assert_abs_diff_eq!(b.value, g, epsilon = 1e-15);
    }
}

#[test]
fn halton_10_with_origin() {
    let p = halton(10, 2);
    let r = star_exact(&p, Par::Seq, None).unwrap();
    assert_abs_diff_eq!(r.value, 0.26666666666666666, epsilon = 1e-15);
    let b = star_brute_force(&p).unwrap();
    assert_abs_diff_eq!(b.value, r.value, epsilon = 1e-15);
}

#[test]
fn halton_1000_published_value_and_box() {
    let p = halton(1000, 2);
    let r = star_exact(&p, Par::threads_n(2), None).unwrap();
    assert_abs_diff_eq!(r.value, 0.006848379629629808, epsilon = 1e-16);
    assert_eq!(r.attained.kind, BoxKind::Closed);
    assert_abs_diff_eq!(r.attained.corner[0], 0.6591796875, epsilon = 1e-15);
    assert_abs_diff_eq!(r.attained.corner[1], 0.8285322359396432, epsilon = 1e-15);
    assert_abs_diff_eq!(r.attained.local, r.value, epsilon = 0.0);
}

#[test]
fn one_dimensional_formula() {
    for (n, seed) in [(1, 1), (7, 2), (50, 3), (200, 4)] {
        let p = lcg_points(n, 1, seed, 0);
        let r = star_exact(&p, Par::Seq, None).unwrap();
        let mut xs: Vec<f64> = p.iter().map(|v| v[0]).collect();
        xs.sort_by(f64::total_cmp);
        let nf = n as f64;
        let formula = 1.0 / (2.0 * nf)
            + xs.iter()
                .enumerate()
                .map(|(i, &x)| (x - (2.0 * i as f64 + 1.0) / (2.0 * nf)).abs())
                .fold(0.0, f64::max);
        assert_abs_diff_eq!(r.value, formula, epsilon = 1e-14);
        assert_abs_diff_eq!(r.attained.local, r.value, epsilon = 0.0);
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
                let e = star_exact(&p, Par::Seq, None).unwrap();
                let b = star_brute_force(&p).unwrap();
                assert_abs_diff_eq!(e.value, b.value, epsilon = 1e-15);
                assert_abs_diff_eq!(e.attained.local, e.value, epsilon = 1e-15);
            }
        }
    }
    let p = halton(30, 3);
    assert_abs_diff_eq!(
        star_exact(&p, Par::Seq, None).unwrap().value,
        star_brute_force(&p).unwrap().value,
        epsilon = 1e-15
    );
}

#[test]
fn bad_input_is_reported() {
    let empty: Vec<Vec<f64>> = vec![];
    assert!(matches!(
        star_exact(&empty, Par::Seq, None),
        Err(DiscrepancyError::Empty)
    ));
    assert!(matches!(
        star_exact(&[vec![0.5, 0.5], vec![0.5]], Par::Seq, None),
        Err(DiscrepancyError::DimensionMismatch { point: 1, .. })
    ));
    assert!(matches!(
        star_exact(&[[0.5, f64::NAN]], Par::Seq, None),
        Err(DiscrepancyError::NonFinite { coord: 1, .. })
    ));
    assert!(matches!(
        star_exact(&[[1.5]], Par::Seq, None),
        Err(DiscrepancyError::OutsideCube { coord: 0, .. })
    ));
    let b = BoundsOptions {
        gap: 0.0,
        ..BoundsOptions::default()
    };
    assert!(matches!(
        star_bounds(&[[0.5]], &b),
        Err(DiscrepancyError::InvalidParameter { name: "gap", .. })
    ));
}

#[test]
fn bounds_bracket_exact() {
    for (n, d, gaps) in [
        (60, 2, [0.05, 0.005]),
        (40, 3, [0.05, 0.01]),
        (25, 5, [0.1, 0.05]),
    ] {
        let p = halton(n, d);
        let e = star_exact(&p, Par::Seq, None).unwrap().value;
        for gap in gaps {
            let b = star_bounds(
                &p,
                &BoundsOptions {
                    gap,
                    par: Par::Seq,
                    ..BoundsOptions::default()
                },
            )
            .unwrap();
            assert!(b.gap_reached);
            assert!(
                b.lower <= e && e <= b.upper,
                "{} <= {e} <= {}",
                b.lower,
                b.upper
            );
            assert!(b.upper - b.lower <= gap);
            assert_abs_diff_eq!(b.attained.local, b.lower, epsilon = 0.0);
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
        let e = star_exact(&p, Par::threads_n(2), None).unwrap().value;
        let b = star_bounds(
            &p,
            &BoundsOptions {
                gap,
                par: Par::threads_n(2),
                heuristic_iterations: 50,
                ..BoundsOptions::default()
            },
        )
        .unwrap();
        assert!(b.gap_reached && b.upper - b.lower <= gap);
        assert!(
            b.lower <= e && e <= b.upper,
            "d={d}: {} <= {e} <= {}",
            b.lower,
            b.upper
        );
    }
}

#[test]
fn heuristic_is_reproducible_and_thread_invariant() {
    let p = halton(200, 4);
    let o = |par| HeuristicOptions {
        seed: 7,
        iterations: 500,
        par,
        ..HeuristicOptions::default()
    };
    let a = star_heuristic(&p, &o(Par::Seq)).unwrap();
    let b = star_heuristic(&p, &o(Par::threads_n(2))).unwrap();
    assert_eq!(a, b);
    let e = star_exact(&p, Par::Seq, None).unwrap().value;
    assert!(a.value <= e);
    // a decent search gets close on this easy case
    assert!(a.value >= 0.7 * e, "{} vs {e}", a.value);
}

#[test]
fn auto_picks_exact_for_small_sets() {
    let p = halton(100, 3);
    let r = star_discrepancy(&p, &StarOptions::default()).unwrap();
    assert_eq!(r.method, StarMethod::Exact);
    assert!(r.exact);
    let e = star_exact(&p, Par::Seq, None).unwrap();
    assert_abs_diff_eq!(r.value, e.value, epsilon = 0.0);
    let o = StarOptions {
        method: StarMethod::Auto,
        budget: Duration::from_nanos(1),
        gap: 0.05,
        ..StarOptions::default()
    };
    let r = star_discrepancy(&p, &o).unwrap();
    assert_eq!(r.method, StarMethod::Bounds);
    assert!(!r.exact);
    assert!(r.lower <= e.value && e.value <= r.upper.unwrap_or(f64::INFINITY));
}

#[test]
fn bounds_meet_small_gaps_in_five_and_six_dimensions() {
    // d = 5: exact is cheap enough to check against; d = 6: the gap only
    for (n, d, gap) in [(120, 5, 0.005), (100, 6, 0.01)] {
        let p = halton(n, d);
        let b = star_bounds(
            &p,
            &BoundsOptions {
                gap,
                par: Par::threads_n(2),
                ..BoundsOptions::default()
            },
        )
        .unwrap();
        assert!(b.gap_reached && b.upper - b.lower <= gap);
        if d == 5 {
            let e = star_exact(&p, Par::threads_n(2), None).unwrap().value;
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
    let e = star_bounds(
        &[[0.5, 0.5]],
        &BoundsOptions {
            gap: f64::NAN,
            ..BoundsOptions::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("gap") && e.contains("> 0"), "{e}");
    let e = star_exact(&halton(3000, 5), Par::Seq, Some(Duration::from_millis(20)))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("time budget") && e.contains("lower bound"),
        "{e}"
    );
}

#[test]
fn exact_budget_stops() {
    let p = halton(3000, 5);
    let t0 = std::time::Instant::now();
    let r = star_exact(&p, Par::Seq, Some(Duration::from_millis(50)));
    assert!(matches!(
        r,
        Err(DiscrepancyError::TimeBudgetExceeded { .. })
    ));
    // The budget is honoured promptly (the whole run takes minutes): once
    // the clock runs out every level of the recursion unwinds.
    let took = t0.elapsed();
    assert!(took < Duration::from_secs(5), "50 ms budget took {took:?}");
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
        let e = star_exact(&p, Par::Seq, None).unwrap();
        let bf = star_brute_force(&p).unwrap();
        prop_assert!((e.value - bf.value).abs() <= 1e-15);
        let h = star_heuristic(&p, &HeuristicOptions { seed, iterations: 200, par: Par::Seq, ..HeuristicOptions::default() }).unwrap();
        prop_assert!(h.value <= e.value + 1e-15);
        let b = star_bounds(&p, &BoundsOptions { gap: 0.02, par: Par::Seq, heuristic_iterations: 100, ..BoundsOptions::default() }).unwrap();
        prop_assert!(b.lower <= e.value + 1e-15 && e.value <= b.upper);
        prop_assert!(b.upper - b.lower <= 0.02);
        // a tiny gap: the cells end exact, so the lower bound is the value
        let t = star_bounds(&p, &BoundsOptions { gap: 1e-12, par: Par::Seq, heuristic_iterations: 0, ..BoundsOptions::default() }).unwrap();
        prop_assert!(t.gap_reached);
        prop_assert!((t.lower - e.value).abs() <= 1e-15, "{} vs {}", t.lower, e.value);
        prop_assert!(t.upper >= e.value && t.upper - t.lower <= 1e-12);
    }

    #[test]
    fn prop_permutation_and_threads_invariant(
        d in 2usize..=4,
        n in 2usize..60,
        seed in 0u64..1000,
        levels in prop_oneof![Just(0u64), Just(5u64)],
    ) {
        let p = lcg_points(n, d, seed, levels);
        let e1 = star_exact(&p, Par::Seq, None).unwrap();
        let e2 = star_exact(&p, Par::threads_n(2), None).unwrap();
        prop_assert_eq!(&e1, &e2);
        let mut q = p.clone();
        q.reverse();
        let k = (seed as usize) % n;
        q.rotate_left(k);
        let e3 = star_exact(&q, Par::Seq, None).unwrap();
        prop_assert!(e3.value.to_bits() == e1.value.to_bits());
        let bo = |par| BoundsOptions { gap: 0.03, par, heuristic_iterations: 100, ..BoundsOptions::default() };
        let b1 = star_bounds(&p, &bo(Par::Seq)).unwrap();
        let b2 = star_bounds(&p, &bo(Par::threads_n(2))).unwrap();
        prop_assert!(b1.lower.to_bits() == b2.lower.to_bits() && b1.upper.to_bits() == b2.upper.to_bits());
    }
}
