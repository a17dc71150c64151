use super::*;
use crate::star::rng::Rng;

fn opts(gap: f64, par: Par) -> DispersionOptions {
    DispersionOptions {
        gap,
        budget: Budget::unlimited(),
        par,
    }
}

fn random(n: usize, d: usize, seed: u64) -> PointSet<'static> {
    let mut r = Rng::new(seed, 3);
    PointSet::new((0..n * d).map(|_| r.uniform()).collect(), d).unwrap()
}

/// The largest distance to the set over a grid of `m^d` points (a lower
/// bound) and `h sqrt(d) / 2` (`h = 1 / (m - 1)`): every point of the cube
/// is that close to a grid point, and the distance to a set is
/// 1-Lipschitz, so the dispersion is at most the sum.
fn grid_bounds(p: &PointSet, m: usize) -> (f64, f64) {
    let d = p.d();
    let h = 1.0 / (m - 1) as f64;
    let mut idx = vec![0usize; d];
    let mut u = vec![0.0; d];
    let mut best: f64 = 0.0;
    'outer: loop {
        for k in 0..d {
            u[k] = idx[k] as f64 * h;
        }
        best = best.max(nearest(p, &u));
        for i in idx.iter_mut() {
            *i += 1;
            if *i < m {
                continue 'outer;
            }
            *i = 0;
        }
        break;
    }
    (best, best + h * (d as f64).sqrt() / 2.0)
}

#[test]
fn closed_forms_in_two_dimensions() {
    // one point at the centre: half the diagonal
    let c = PointSet::new(vec![0.5, 0.5], 2).unwrap();
    let r = dispersion(&c, &opts(1e-3, Par::Seq)).unwrap();
    assert!(r.bounds.exact && r.bounds.method == "voronoi-2d");
    assert!((r.bounds.lower - 0.5f64.sqrt()).abs() < 1e-15);
    // a k x k grid of cell centres: half a cell's diagonal, sqrt(2) / (2k)
    for k in 1..=7 {
        let mut v = Vec::new();
        for a in 0..k {
            for b in 0..k {
                v.extend([(a as f64 + 0.5) / k as f64, (b as f64 + 0.5) / k as f64]);
            }
        }
        let p = PointSet::new(v, 2).unwrap();
        for par in [Par::Seq, Par::threads_n(2)] {
            let r = dispersion(&p, &opts(1e-3, par)).unwrap();
            let want = 2f64.sqrt() / (2.0 * k as f64);
            assert!((r.bounds.lower - want).abs() < 1e-15, "k={k}: {r:?}");
            assert!((nearest(&p, &r.point) - r.bounds.lower).abs() == 0.0);
        }
    }
}

/// Random sets (with duplicates and points on the boundary) against the
/// dense-grid bracket.
#[test]
fn two_dimensions_within_the_grid_bracket() {
    let m = 201;
    for seed in 0..12 {
        let n = 1 + (seed as usize * 5) % 23;
        let p = random(n, 2, seed);
        let mut v = p.data().to_vec();
        if seed % 3 == 0 {
            v.extend([0.0, 0.3, 1.0, 1.0, v[0], v[1]]);
        }
        let p = PointSet::new(v, 2).unwrap();
        let r = dispersion(&p, &opts(1e-3, Par::Seq)).unwrap();
        let (lo, hi) = grid_bounds(&p, m);
        assert!(r.bounds.exact);
        assert!(
            lo <= r.bounds.lower + 1e-15 && r.bounds.lower <= hi,
            "{lo} {r:?} {hi}"
        );
    }
}

#[test]
fn one_dimension_closed_form() {
    let p = PointSet::new(vec![0.2, 0.9, 0.3], 1).unwrap();
    let r = dispersion(&p, &opts(1e-3, Par::Seq)).unwrap();
    // the gap (0.3, 0.9) has half-width 0.3, more than 0.2 and 0.1
    assert!(r.bounds.exact && (r.bounds.lower - 0.3).abs() < 1e-15);
    assert!((r.point[0] - 0.6).abs() < 1e-15);
}

/// Bounds in 3D and 4D bracket the closed forms and the grid bracket, to the gap.
#[test]
fn bounds_bracket_in_higher_dimensions() {
    let centre = PointSet::new(vec![0.5; 3], 3).unwrap();
    let r = dispersion(&centre, &opts(1e-4, Par::Seq)).unwrap();
    let want = 3f64.sqrt() / 2.0;
    assert!(r.bounds.lower <= want + 1e-15 && want <= r.bounds.upper + 1e-15);
    assert!(r.bounds.gap() <= 1e-4 && r.bounds.method == "bounds");
    // a 2 x 2 x 2 grid of cell centres: sqrt(3) / 4
    let mut v = Vec::new();
    for a in 0..8 {
        v.extend((0..3).map(|k| if (a >> k) & 1 == 1 { 0.75 } else { 0.25 }));
    }
    let g = PointSet::new(v, 3).unwrap();
    let r = dispersion(&g, &opts(1e-4, Par::threads_n(2))).unwrap();
    let want = 3f64.sqrt() / 4.0;
    assert!(
        r.bounds.lower <= want + 1e-15 && want <= r.bounds.upper + 1e-15,
        "{r:?}"
    );
    for (d, m) in [(3, 21), (4, 9)] {
        let p = random(12, d, 40 + d as u64);
        let r = dispersion(&p, &opts(2e-3, Par::Seq)).unwrap();
        let (lo, hi) = grid_bounds(&p, m);
        assert!(lo <= r.bounds.upper + 1e-15, "{lo} {r:?}");
        assert!(r.bounds.lower <= hi, "{r:?} {hi}");
        assert!(r.bounds.gap() <= 2e-3 && r.bounds.stopped.is_none());
        assert!((nearest(&p, &r.point) - r.bounds.lower).abs() == 0.0);
    }
    // in 2D the bounds search brackets the exact value
    let p = random(15, 2, 77);
    let e = dispersion(&p, &opts(1e-3, Par::Seq)).unwrap().bounds.lower;
    let b = search::run(&p, &opts(1e-4, Par::Seq), &Budget::unlimited().start()).unwrap();
    assert!(
        b.bounds.lower <= e + 1e-15 && e <= b.bounds.upper + 1e-15,
        "{e} {b:?}"
    );
}

#[test]
fn a_bad_gap_is_refused_and_a_budget_stops() {
    let p = random(5, 3, 1);
    for gap in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = dispersion(&p, &opts(gap, Par::Seq)).unwrap_err();
        assert!(matches!(
            e,
            DiscrepancyError::InvalidParameter { name: "gap", .. }
        ));
    }
    let o = DispersionOptions {
        gap: 1e-9,
        budget: Budget::work(10),
        par: Par::Seq,
    };
    let r = dispersion(&random(50, 4, 2), &o).unwrap();
    assert!(r.bounds.stopped.is_some() && r.bounds.lower <= r.bounds.upper);
}
