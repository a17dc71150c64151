//! Coverage measures against closed forms (docs/coverage.md, section Tests).
#![allow(clippy::unwrap_used)]

use ldc_core::Par;
use ldc_coverage::*;
use std::f64::consts::PI;

fn opts(r: f64, taus: Vec<f64>) -> CoverageOptions {
    CoverageOptions {
        radius: r,
        taus,
        par: Par::threads_n(2),
        ..Default::default()
    }
}

/// The estimate is within its error bound of the exact value, the bound
/// is within the target, and the exact value lies in the certified bounds.
fn check(what: &str, est: f64, b: &Bound, exact: f64) {
    assert!(
        b.lower - 1e-12 <= exact && exact <= b.upper + 1e-12,
        "{what}: exact {exact} outside [{}, {}]",
        b.lower,
        b.upper
    );
    assert!(
        (est - exact).abs() <= b.error,
        "{what}: estimate {est} vs exact {exact}, bound {}",
        b.error
    );
}

#[test]
fn single_segment_capsule_and_detection_length() {
    // A segment of length l from (0.2, 0.5) along x, well inside the square:
    // P(L) = (2 r L + pi r^2) / |Omega| for every L <= l, and
    // E[min(T, l)] = l - (r l^2 + pi r^2 l) / |Omega|.
    let (r, l) = (0.03, 0.6);
    let path = Path::from_rows(&[0.0, l], &[[0.2, 0.5], [0.2 + l, 0.5]]).unwrap();
    let taus = vec![0.0, 0.01, 0.02, 0.036];
    let rep = coverage(&path, &Domain::UnitSquare, &opts(r, taus)).unwrap();
    assert!(rep.accuracy.met);
    for (c, b) in rep.coverage.iter().zip(&rep.accuracy.coverage) {
        let exact = 2.0 * r * c.length + PI * r * r;
        check(&format!("P({})", c.length), c.fraction, b, exact);
        assert!(b.error <= 1e-3);
    }
    let e = l - (r * l * l + PI * r * r * l);
    check(
        "E[T]",
        rep.expected_detection_length,
        &rep.accuracy.expected_detection_length,
        e,
    );
    assert!((rep.expected_detection_length - e).abs() < 1e-4 * e);
    check(
        "uncovered",
        rep.uncovered,
        &rep.accuracy.uncovered,
        1.0 - 2.0 * r * l - PI * r * r,
    );
    assert_eq!(rep.cover_length, None);
    assert!(rep.accuracy.cover_length.lower.is_infinite());
    // the same segment clipped by the walls: a pass across the square at
    // height 0.02 with r = 0.03 covers [0, 0.05] x [0, 1]
    let wall = Path::from_rows(&[0.0, 1.0], &[[0.0, 0.02], [1.0, 0.02]]).unwrap();
    let rep = coverage(&wall, &Domain::UnitSquare, &opts(r, vec![0.06])).unwrap();
    check(
        "clipped",
        rep.coverage[0].fraction,
        &rep.accuracy.coverage[0],
        0.05,
    );
}

/// A boustrophedon with passes exactly `2R` apart (`1 / (2R)` whole).
fn boustrophedon(r: f64) -> Path {
    let o = BaselineOptions {
        radius: r,
        ..Default::default()
    };
    baseline(Pattern::Boustrophedon, &o, &Domain::UnitSquare).unwrap()
}

#[test]
fn boustrophedon_mid_pass_fractions_and_cover_length() {
    // On pass i (after i passes and i steps of 2R along the walls), a
    // distance X into it, R <= X <= 1 - R: everything below the pass's band
    // plus the band up to X and the leading half disc is covered,
    // P = 2R i + 2R X + pi R^2 / 2.
    let r = 0.05;
    let path = boustrophedon(r);
    let n = 10;
    assert!((path.length() - (n as f64 + (n - 1) as f64 * 2.0 * r)).abs() < 1e-12);
    let cases = [(0usize, 0.3), (3, 0.5), (6, 0.07), (9, 0.9)];
    let lengths: Vec<f64> = cases
        .iter()
        .map(|&(i, x)| i as f64 * (1.0 + 2.0 * r) + x)
        .collect();
    let taus = lengths.iter().map(|l| 2.0 * r * l).collect();
    let rep = coverage(&path, &Domain::UnitSquare, &opts(r, taus)).unwrap();
    for ((c, b), &(i, x)) in rep.coverage.iter().zip(&rep.accuracy.coverage).zip(&cases) {
        let exact = 2.0 * r * i as f64 + 2.0 * r * x + PI * r * r / 2.0;
        check(&format!("pass {i} at {x}"), c.fraction, b, exact);
        assert!(b.error <= 1e-3);
    }
    // it covers everything at its end, and not before its last pass
    assert!(rep.uncovered <= 0.0);
    let t_cov = rep.cover_length.unwrap();
    let last_pass = 9.0 * (1.0 + 2.0 * r);
    assert!(t_cov > last_pass && t_cov <= path.length(), "{t_cov}");
}

#[test]
fn boustrophedon_expected_detection_length_up_to_the_turn_caps() {
    // Ignoring the steps along the walls, a target on pass i (start a_i =
    // i (1 + 2R)) at distance x along it and v from its line is first seen
    // at a_i + max(0, x - sqrt(R^2 - v^2)); integrated over the band:
    // 2R a_i + R - pi R^2 / 2 + 2 R^3 / 3. The steps along the walls only
    // see targets within R of the wall earlier, by at most 3R: over the n-1
    // turns that moves E[T] by at most (n - 1) 2R^2 3R <= 3 R^2.
    let r = 0.025;
    let n = 20;
    let path = boustrophedon(r);
    let ideal: f64 = (0..n)
        .map(|i| {
            let a = i as f64 * (1.0 + 2.0 * r);
            2.0 * r * a + r - PI * r * r / 2.0 + 2.0 * r * r * r / 3.0
        })
        .sum();
    let rep = coverage(&path, &Domain::UnitSquare, &opts(r, vec![])).unwrap();
    let e = rep.expected_detection_length;
    let caps = 3.0 * r * r;
    let err = rep.accuracy.expected_detection_length.error;
    assert!(
        (e - ideal).abs() <= caps + err,
        "{e} vs {ideal} (caps {caps}, raster {err})"
    );
    // and the turns do move it: the bound is not vacuous
    assert!((e - ideal).abs() > 0.01 * caps, "{e} vs {ideal}");
    assert_eq!(rep.turns, 2 * (n - 1));
    assert!((rep.turning_angle - (2 * (n - 1)) as f64 * PI / 2.0).abs() < 1e-12);
}

#[test]
fn known_gaps_are_found() {
    // Passes planned for R measured with 0.9 R leave strips 0.2 R high
    // between the passes (less the 0.9 R the steps along the walls see) and
    // 0.1 R at the bottom and top walls.
    let r = 0.05;
    let path = boustrophedon(r);
    let rm = 0.9 * r;
    let rep = coverage(&path, &Domain::UnitSquare, &opts(rm, vec![])).unwrap();
    assert_eq!(rep.cover_length, None);
    let exact = 0.2 * r + 9.0 * 0.2 * r * (1.0 - rm);
    check("gaps", rep.uncovered, &rep.accuracy.uncovered, exact);
    // the Hilbert curve through swath-wide cells (2R) leaves the outer
    // corner of every turn uncovered; cells sqrt(2) R wide do not
    let h = |f: f64| {
        let o = BaselineOptions {
            radius: r,
            hilbert_cell: f,
            ..Default::default()
        };
        let p = baseline(Pattern::Hilbert, &o, &Domain::UnitSquare).unwrap();
        coverage(&p, &Domain::UnitSquare, &opts(r, vec![])).unwrap()
    };
    let wide = h(2.0);
    assert_eq!(wide.cover_length, None);
    assert!(wide.uncovered > 1e-3, "{}", wide.uncovered);
    let narrow = h(std::f64::consts::SQRT_2);
    assert!(narrow.cover_length.is_some() && narrow.uncovered <= 0.0);
}

#[test]
fn grid_domain_counts_free_cells_only() {
    // An L-shaped room of three cells of side 0.5; a pass along the bottom
    // row at height 0.25 with r = 0.1 covers [0, 1] x [0.15, 0.35] of free
    // space (0.2 of the area 0.75).
    let o = ldc_floor::TextOptions {
        cell: 0.5,
        origin: [0.0, 0.0],
    };
    let d = Domain::Floor(FloorMap::from_text("#.\n..\n", &o).unwrap());
    let path = Path::from_rows(&[0.0, 1.0], &[[0.0, 0.25], [1.0, 0.25]]).unwrap();
    let rep = coverage(&path, &d, &opts(0.1, vec![])).unwrap();
    check(
        "L room",
        rep.uncovered,
        &rep.accuracy.uncovered,
        1.0 - 0.2 / 0.75,
    );
    assert!((rep.area - 0.75).abs() < 1e-15);
    assert_eq!(rep.ergodic, None);
    // a path through the occupied cell is rejected, with its rows
    let bad = Path::from_rows(&[0.0, 1.0], &[[0.25, 0.25], [0.75, 0.9]]).unwrap();
    match coverage(&bad, &d, &opts(0.1, vec![])) {
        Err(CoverageError::Path(PathError::SegmentOutside { row: 0, .. })) => {}
        other => panic!("{other:?}"),
    }
    let out = Path::from_rows(&[0.0, 1.0], &[[0.25, 0.25], [0.25, 0.9]]).unwrap();
    match coverage(&out, &d, &opts(0.1, vec![])) {
        Err(CoverageError::Path(PathError::Outside {
            row: 1, column: 1, ..
        })) => {}
        other => panic!("{other:?}"),
    }
}
