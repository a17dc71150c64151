//! Measures on maps against independent references: ldc-discrepancy's exact
//! 2D algorithms on a full rectangle, brute force over dense grids of boxes
//! on maps with obstacles, and dense sampling for the cell shares.
#![allow(clippy::unwrap_used, clippy::float_cmp, missing_docs)]

use ldc_core::geom::segment_box_length;
use ldc_core::{Budget, Par};
use ldc_discrepancy::{
    curve_extreme_exact_2d, curve_star_exact_2d, CurveOptions, PointSet, Polyline,
};
use ldc_floor::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Duration;

fn map(s: &str) -> FloorMap {
    FloorMap::from_text(s, &TextOptions::default()).unwrap()
}

fn billiard_path(m: &FloorMap, length: f64, dir: [f64; 2]) -> Vec<[f64; 2]> {
    let o = BilliardOptions {
        direction: dir,
        start: None,
    };
    Billiard::new(m, &o)
        .unwrap()
        .polyline(length)
        .unwrap()
        .map(|v| v.x)
        .collect()
}

fn disc(m: &FloorMap, v: &[[f64; 2]], measure: CurveMeasure) -> DomainDiscrepancy {
    domain_discrepancy(m, v, measure, &DiscrepancyOptions::default()).unwrap()
}

/// The unit-square polyline of `v` normalised to the map's box.
fn normalised(m: &FloorMap, v: &[[f64; 2]]) -> Polyline {
    let flat: Vec<f64> = v
        .iter()
        .flat_map(|&p| m.normalise(p))
        .map(|x| x.clamp(0.0, 1.0))
        .collect();
    Polyline::from_vertices(&PointSet::new(flat, 2).unwrap()).unwrap()
}

#[test]
fn full_rectangle_agrees_with_ldc_discrepancy() {
    // a full rectangle: the domain's area share is the volume, and for a
    // billiard (every segment of slope +-s/c) l/L is the same in normalised
    // coordinates, so both exact algorithms must give the same values
    let m = FloorMap::from_text(
        &"........\n".repeat(5),
        &TextOptions {
            cell: 0.5,
            origin: [-1.0, 3.0],
        },
    )
    .unwrap();
    for (len, dir) in [
        (7.0, [1.0, GOLDEN_SLOPE]),
        (31.0, [-0.3, 1.0]),
        (60.0, [1.0, -2f64.sqrt()]),
    ] {
        let v = billiard_path(&m, len, dir);
        let p = normalised(&m, &v);
        let star = disc(&m, &v, CurveMeasure::Star);
        let want = curve_star_exact_2d(
            &p,
            &CurveOptions {
                par: Par::Seq,
                ..CurveOptions::default()
            },
        )
        .unwrap()
        .upper;
        assert!(star.bounds.exact);
        assert!(
            (star.bounds.upper - want).abs() < 1e-12,
            "L = {len}: star {} vs {want}",
            star.bounds.upper
        );
        let ext = disc(&m, &v, CurveMeasure::Extreme);
        let want = curve_extreme_exact_2d(&p, &CurveOptions::default()).unwrap();
        assert!(ext.bounds.exact && want.exact);
        assert!(
            (ext.bounds.upper - want.upper).abs() < 1e-12,
            "L = {len}: extreme {} vs {}",
            ext.bounds.upper,
            want.upper
        );
        // the attaining boxes evaluate to the values
        for d in [star, ext] {
            let f = local_discrepancy(&m, &v, &d.attained).unwrap();
            assert!((f.abs() - d.bounds.lower).abs() < 1e-13);
            assert!((f - d.attained.value).abs() < 1e-13);
        }
    }
}

#[test]
fn square_map_agrees_with_ldc_discrepancy_for_any_polyline() {
    // on a square map l/L is invariant for every polyline (uniform scaling):
    // random polylines with axis-parallel pieces on grid lines and on vertex
    // lines exercise the open and closed boxes
    let m = map(&"....\n".repeat(4));
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for case in 0..12 {
        let n = rng.gen_range(2..7);
        let mut v: Vec<[f64; 2]> = Vec::new();
        for _ in 0..n {
            let mut p = [rng.gen_range(0.0..4.0), rng.gen_range(0.0..4.0)];
            if rng.gen_bool(0.3) {
                p[0] = rng.gen_range(0..=4) as f64;
            }
            if let Some(q) = v.last().copied()
                && rng.gen_bool(0.4)
            {
                // axis-parallel piece
                let k = rng.gen_range(0..2);
                p[k] = q[k];
            }
            v.push(p);
        }
        let p = normalised(&m, &v);
        let star = disc(&m, &v, CurveMeasure::Star);
        let want = curve_star_exact_2d(
            &p,
            &CurveOptions {
                par: Par::Seq,
                ..CurveOptions::default()
            },
        )
        .unwrap()
        .upper;
        assert!(
            (star.bounds.upper - want).abs() < 1e-12,
            "case {case} {v:?}: star {} vs {want}",
            star.bounds.upper
        );
        let ext = disc(&m, &v, CurveMeasure::Extreme);
        let want = curve_extreme_exact_2d(&p, &CurveOptions::default()).unwrap();
        assert!(
            (ext.bounds.upper - want.upper).abs() < 1e-12,
            "case {case} {v:?}: extreme {} vs {}",
            ext.bounds.upper,
            want.upper
        );
        let f = local_discrepancy(&m, &v, &ext.attained).unwrap();
        assert!((f.abs() - ext.bounds.lower).abs() < 1e-13);
    }
}

/// Independent brute force: `l(B)/L - |Omega ∩ B|/|Omega|` of a closed box,
/// the length by Liang-Barsky clipping, the area by summing the overlap
/// with every free cell.
fn brute(m: &FloorMap, v: &[[f64; 2]], lo: [f64; 2], hi: [f64; 2]) -> f64 {
    let total: f64 = v
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    let l: f64 = v
        .windows(2)
        .map(|w| segment_box_length(&w[0], &w[1], &lo, &hi))
        .sum();
    let (nx, ny) = m.size();
    let h = m.cell();
    let mut area = 0.0;
    for j in 0..ny {
        for i in 0..nx {
            if m.is_free(i, j) {
                let c = m.grid_point(i as f64, j as f64);
                let ox = (hi[0].min(c[0] + h) - lo[0].max(c[0])).max(0.0);
                let oy = (hi[1].min(c[1] + h) - lo[1].max(c[1])).max(0.0);
                area += ox * oy;
            }
        }
    }
    l / total - area / m.area()
}

/// Brute-force maxima over a lattice of box corners, `steps` per cell.
fn brute_star(m: &FloorMap, v: &[[f64; 2]], steps: usize) -> f64 {
    let (lo, hi) = m.bbox();
    let (nx, ny) = m.size();
    let mut best = 0.0f64;
    for i in 0..=nx * steps {
        for j in 0..=ny * steps {
            let a = lo[0] + (hi[0] - lo[0]) * i as f64 / (nx * steps) as f64;
            let b = lo[1] + (hi[1] - lo[1]) * j as f64 / (ny * steps) as f64;
            best = best.max(brute(m, v, lo, [a, b]).abs());
        }
    }
    best
}

fn brute_extreme(m: &FloorMap, v: &[[f64; 2]], steps: usize) -> f64 {
    let (lo, hi) = m.bbox();
    let (nx, ny) = m.size();
    let xs: Vec<f64> = (0..=nx * steps)
        .map(|i| lo[0] + (hi[0] - lo[0]) * i as f64 / (nx * steps) as f64)
        .collect();
    let ys: Vec<f64> = (0..=ny * steps)
        .map(|j| lo[1] + (hi[1] - lo[1]) * j as f64 / (ny * steps) as f64)
        .collect();
    let mut best = 0.0f64;
    for (a, &x0) in xs.iter().enumerate() {
        for &x1 in &xs[a..] {
            for (b, &y0) in ys.iter().enumerate() {
                for &y1 in &ys[b..] {
                    best = best.max(brute(m, v, [x0, y0], [x1, y1]).abs());
                }
            }
        }
    }
    best
}

/// Refine around a box: the corners moved on a fine local lattice (the
/// lower one only if not `anchored`).
fn refine(m: &FloorMap, v: &[[f64; 2]], b: &LocalBox, r: f64, k: i32, anchored: bool) -> f64 {
    let mut best = 0.0f64;
    let d = |t: i32| r * t as f64 / k as f64;
    let kl = if anchored { 0 } else { k };
    for i in -kl..=kl {
        for j in -kl..=kl {
            for p in -k..=k {
                for q in -k..=k {
                    let lo = [b.lo[0] + d(i), b.lo[1] + d(j)];
                    let hi = [b.hi[0] + d(p), b.hi[1] + d(q)];
                    if lo[0] <= hi[0] && lo[1] <= hi[1] {
                        best = best.max(brute(m, v, lo, hi).abs());
                    }
                }
            }
        }
    }
    best
}

#[test]
fn obstacles_agree_with_brute_force() {
    let rooms = [
        (
            "#.....\n......\n..##..\n......\n",
            [1.0, GOLDEN_SLOPE],
            25.0,
        ),
        ("......\n.#..#.\n......\n#....#\n", [-1.0, 0.37], 18.0),
        ("...#..\n...#..\n......\n.#....\n", [1.0, -1.7], 30.0),
    ];
    for (room, dir, len) in rooms {
        let m = map(room);
        let v = billiard_path(&m, len, dir);
        let star = disc(&m, &v, CurveMeasure::Star);
        let ext = disc(&m, &v, CurveMeasure::Extreme);
        assert!(star.bounds.exact && ext.bounds.exact);
        assert!(ext.bounds.upper >= star.bounds.upper - 1e-15);
        // attained
        for d in [&star, &ext] {
            let b = &d.attained;
            let direct = brute(&m, &v, b.lo, b.hi);
            assert!(
                (direct.abs() - d.bounds.lower).abs() < 1e-12,
                "{room}: box {b:?} gives {direct}"
            );
        }
        // nothing on the lattices beats the exact values
        let bs = brute_star(&m, &v, 16);
        assert!(
            bs <= star.bounds.upper + 1e-12,
            "{room}: brute star {bs} > {}",
            star.bounds.upper
        );
        let be = brute_extreme(&m, &v, 3);
        assert!(
            be <= ext.bounds.upper + 1e-12,
            "{room}: brute extreme {be} > {}",
            ext.bounds.upper
        );
        // and refining around the best lattice box comes close (the exact
        // maximiser is a limit of lattice boxes)
        let rs = refine(&m, &v, &star.attained, 0.01, 2, true);
        assert!(
            rs <= star.bounds.upper + 1e-12 && rs > star.bounds.upper - 1e-3,
            "{room}: {rs} vs {}",
            star.bounds.upper
        );
        let re = refine(&m, &v, &ext.attained, 0.01, 2, false);
        assert!(
            re <= ext.bounds.upper + 1e-12 && re > ext.bounds.upper - 1e-3,
            "{room}: {re} vs {}",
            ext.bounds.upper
        );
    }
}

/// Climb the brute-force `|F|` from a box by random moves of all four
/// sides (so that ridges, where two sides must move together, are
/// followed), the step shrinking from `step` to `1e-8`.
fn climb(m: &FloorMap, v: &[[f64; 2]], lo: [f64; 2], hi: [f64; 2], mut step: f64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let f = |p: &[f64; 4]| {
        if p[0] <= p[2] && p[1] <= p[3] {
            brute(m, v, [p[0], p[1]], [p[2], p[3]]).abs()
        } else {
            0.0
        }
    };
    let mut p = [lo[0], lo[1], hi[0], hi[1]];
    let mut best = f(&p);
    while step > 1e-8 {
        for _ in 0..400 {
            let d: [f64; 4] = std::array::from_fn(|_| rng.gen_range(-1.0..1.0));
            let q: [f64; 4] = std::array::from_fn(|i| p[i] + step * d[i]);
            let val = f(&q);
            if val > best {
                (p, best) = (q, val);
            }
        }
        step *= 0.7;
    }
    best
}

#[test]
fn opposite_corner_faces_matter() {
    // Free cells on a diagonal band; the best box has its lower-left and
    // upper-right corners on rising segments in free cells and its other two
    // corners in the obstacles. There F restricted to the face of the two
    // sliding corners is concave, and its maximum is inside the face: a
    // vertex and edge enumeration alone misses it by about 1.7e-3.
    let m = map("#..\n...\n..#\n");
    let v = [
        [0.8514945642682574, 1.4736552103840854],
        [0.16793397294744206, 0.3938832262191243],
        [2.848810760353882, 2.7752336260983403],
        [1.2892587953281687, 0.7726635042282894],
    ];
    let ext = disc(&m, &v, CurveMeasure::Extreme);
    let f = local_discrepancy(&m, &v, &ext.attained).unwrap();
    assert!((f.abs() - ext.bounds.upper).abs() < 1e-12);
    // brute force: the best box of a lattice, then hill-climbed
    let steps = 8;
    let pts: Vec<f64> = (0..=3 * steps).map(|i| i as f64 / steps as f64).collect();
    let mut best = (0.0, [0.0; 2], [0.0; 2]);
    for (a, &x0) in pts.iter().enumerate() {
        for &x1 in &pts[a..] {
            for (b, &y0) in pts.iter().enumerate() {
                for &y1 in &pts[b..] {
                    let val = brute(&m, &v, [x0, y0], [x1, y1]).abs();
                    if val > best.0 {
                        best = (val, [x0, y0], [x1, y1]);
                    }
                }
            }
        }
    }
    let climbed = climb(&m, &v, best.1, best.2, 1.0 / 16.0);
    assert!(
        climbed <= ext.bounds.upper + 1e-12,
        "brute {climbed} > exact {}",
        ext.bounds.upper
    );
    // (the random climb stalls on the ridge a little below the top)
    assert!(
        climbed > ext.bounds.upper - 1e-4,
        "brute {climbed} vs exact {}",
        ext.bounds.upper
    );
}

#[test]
fn threads_and_budgets() {
    let m = map("......\n.#..#.\n......\n#....#\n");
    let v = billiard_path(&m, 40.0, [1.0, GOLDEN_SLOPE]);
    for measure in [CurveMeasure::Star, CurveMeasure::Extreme] {
        let seq = domain_discrepancy(
            &m,
            &v,
            measure,
            &DiscrepancyOptions {
                par: Par::Seq,
                ..Default::default()
            },
        )
        .unwrap();
        let par = domain_discrepancy(
            &m,
            &v,
            measure,
            &DiscrepancyOptions {
                par: Par::threads_n(3),
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(seq, par);
        let cut = domain_discrepancy(
            &m,
            &v,
            measure,
            &DiscrepancyOptions {
                budget: Budget::time(Duration::ZERO),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(!cut.bounds.exact);
        assert!(cut.bounds.lower <= seq.bounds.upper && cut.bounds.upper >= seq.bounds.upper);
        // a work limit stops at the same place whatever the threads
        let work = |par| {
            domain_discrepancy(
                &m,
                &v,
                measure,
                &DiscrepancyOptions {
                    budget: Budget::work(300),
                    par,
                },
            )
            .unwrap()
        };
        let (a, b) = (work(Par::Seq), work(Par::threads_n(2)));
        assert_eq!(a, b);
        assert!(!a.bounds.exact && a.bounds.lower <= seq.bounds.upper + 1e-15);
    }
}

#[test]
fn cell_shares_against_dense_sampling() {
    let m = FloorMap::from_text(
        "......\n.##...\n......\n",
        &TextOptions {
            cell: 2.0,
            origin: [0.0, 0.0],
        },
    )
    .unwrap();
    let v = billiard_path(&m, 300.0, [1.0, GOLDEN_SLOPE]);
    let s = cell_shares(&m, &v).unwrap();
    assert_eq!(s.cells.len(), m.free_cells());
    assert!((s.length - 300.0).abs() < 1e-9);
    let sum: f64 = s.cells.iter().map(|c| c.share).sum();
    assert!((sum - 1.0).abs() < 1e-13);
    // midpoint sampling with step ds: each cell's length to about 2 ds
    let ds = 1e-3;
    let (nx, _) = m.size();
    let mut counts = vec![0.0; nx * 3];
    for w in v.windows(2) {
        let len = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
        let k = (len / ds).ceil() as usize;
        for i in 0..k {
            let t = (i as f64 + 0.5) / k as f64;
            let p = [
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            ];
            let (ci, cj) = ((p[0] / 2.0) as usize, (p[1] / 2.0) as usize);
            counts[cj * nx + ci] += len / k as f64;
        }
    }
    let reflections = v.len() as f64;
    for c in &s.cells {
        let want = counts[c.row * nx + c.column];
        assert!(
            (c.length - want).abs() < 2.0 * ds * reflections / 4.0,
            "cell ({}, {})",
            c.column,
            c.row
        );
    }
    assert!(
        s.worst_relative_error() < 0.2,
        "{}",
        s.worst_relative_error()
    );
    // a piece on a grid line between two free cells is split evenly
    let s = cell_shares(&m, &[[2.0, 1.0], [2.0, 4.0]]).unwrap();
    let get = |i: usize, j: usize| {
        s.cells
            .iter()
            .find(|c| c.column == i && c.row == j)
            .map(|c| c.length)
    };
    assert_eq!(get(0, 0), Some(0.5));
    assert_eq!(get(1, 0), Some(0.5));
    assert_eq!(get(0, 1), Some(2.0)); // beside the obstacle (1, 1): all of it
}

#[test]
fn equidistribution_improves_with_length() {
    // unique ergodicity: the worst cell share error shrinks as L grows (here
    // roughly like L^-0.45: on a square-tiled surface of genus > 1 the
    // deviations of ergodic averages grow polynomially, docs/floorplans.md)
    let m = map("..........\n..##......\n..##...#..\n.......#..\n#.........\n");
    let errs: Vec<f64> = [100.0, 1000.0, 10000.0, 100000.0]
        .iter()
        .map(|&l| {
            cell_shares(&m, &billiard_path(&m, l, [1.0, GOLDEN_SLOPE]))
                .unwrap()
                .worst_relative_error()
        })
        .collect();
    assert!(
        errs.windows(2).all(|w| w[0] > w[1]) && errs[3] < 0.1,
        "{errs:?}"
    );
    // a rational slope (1) is periodic and does not equidistribute
    let e = cell_shares(&m, &billiard_path(&m, 10000.0, [1.0, 1.0]))
        .unwrap()
        .worst_relative_error();
    assert!(e > 0.5, "{e}");
}

#[test]
fn bad_paths_are_typed_errors() {
    let m = map("..#\n...\n");
    let o = DiscrepancyOptions::default();
    let e = domain_discrepancy(&m, &[[0.5, 0.5], [2.5, 1.5]], CurveMeasure::Star, &o).unwrap_err();
    assert!(matches!(e, MeasureError::Outside { index: 0, .. }), "{e}");
    assert!(e.to_string().contains("leaves free space"));
    assert_eq!(
        cell_shares(&m, &[[0.5, 0.5], [0.5, 0.5]]).unwrap_err(),
        MeasureError::ZeroLength
    );
    assert!(matches!(
        cell_shares(&m, &[[0.5, 0.5], [f64::NAN, 0.5]]).unwrap_err(),
        MeasureError::NotFinite { index: 1, .. }
    ));
    // along a wall is inside the closed free region
    assert!(cell_shares(&m, &[[2.0, 1.0], [2.0, 2.0]]).is_ok());
    assert!(cell_shares(&m, &[[2.0, 1.0], [2.5, 1.0]]).is_ok());
    assert!(cell_shares(&m, &[[2.0, 1.5], [2.5, 1.5]]).is_err());
}

/// A segment through a grid vertex whose diagonal cell is occupied (found by
/// the billiard property test): the x- and y-crossing parameters differ by
/// rounding there, and the sliver between them must not count as entering
/// the occupied cell. Its length is shared between the cells it crosses.
#[test]
fn a_segment_through_a_reflex_vertex_stays_in_free_space() {
    let text = "#.....\n#.#...\n....#.\n....#.\n......\n";
    let m = FloorMap::from_text(text, &TextOptions::default()).unwrap();
    // (0, 2) -> (1, 3) -> (1.284.., 3.284..): passes the corner of the
    // occupied cell (0, 3) at the vertex (1, 3)
    let end = 1.0 + 0.284_271_247_461_901;
    let v = [[0.0, 2.0], [end, 2.0 + end]];
    let shares = cell_shares(&m, &v).unwrap();
    let total = end * 2f64.sqrt();
    let len = |i: usize, j: usize| {
        shares
            .cells
            .iter()
            .find(|c| (c.column, c.row) == (i, j))
            .map_or(0.0, |c| c.length)
    };
    assert!((len(0, 2) - 2f64.sqrt()).abs() < 1e-12);
    assert!((len(1, 3) - (end - 1.0) * 2f64.sqrt()).abs() < 1e-12);
    assert!((len(0, 2) + len(1, 3) - total).abs() < 1e-12);
    // a segment that really crosses the occupied cell is still refused
    assert!(cell_shares(&m, &[[0.5, 2.5], [0.5, 3.5]]).is_err());
}
