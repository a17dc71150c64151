#![allow(clippy::unwrap_used, clippy::float_cmp, clippy::panic)] // tests

use super::*;
use crate::TextOptions;
use ldc_core::Budget;
use ldc_cube::{Boundary, CubeCurve, Direction};
use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn map(s: &str) -> FloorMap {
    FloorMap::from_text(s, &TextOptions::default()).unwrap()
}

fn opts(direction: [f64; 2], start: [f64; 2]) -> BilliardOptions {
    BilliardOptions {
        direction,
        start: Some(start),
    }
}

fn vertices(b: &Billiard, length: f64) -> Vec<[f64; 2]> {
    b.polyline(length).unwrap().map(|v| v.x).collect()
}

/// Independent reference: the billiard by brute-force ray casting against
/// every wall edge of the map, in plain `f64` (no cells, no unfolding).
/// Returns the first `n` reflection points.
fn ray_cast(m: &FloorMap, start: [f64; 2], dir: [f64; 2], n: usize) -> Vec<[f64; 2]> {
    let (nx, ny) = m.size();
    let free = |i: i64, j: i64| m.is_free_at(i, j);
    // vertical wall edges (x, y0, +1 if free on the left), horizontal likewise
    let mut vert = Vec::new();
    let mut horiz = Vec::new();
    for j in 0..ny as i64 {
        for i in 0..=nx as i64 {
            if free(i - 1, j) != free(i, j) {
                vert.push((i as f64, j as f64, free(i - 1, j)));
            }
        }
    }
    for j in 0..=ny as i64 {
        for i in 0..nx as i64 {
            if free(i, j - 1) != free(i, j) {
                horiz.push((j as f64, i as f64, free(i, j - 1)));
            }
        }
    }
    let mut p = m.to_cell_units(start);
    let norm = dir[0].hypot(dir[1]);
    let mut v = [dir[0] / norm, dir[1] / norm];
    let mut out = Vec::new();
    while out.len() < n {
        let mut best = (f64::INFINITY, 0);
        for &(x, y0, free_left) in &vert {
            // approach from the free side only
            if (v[0] > 0.0) != free_left || v[0] == 0.0 {
                continue;
            }
            let t = (x - p[0]) / v[0];
            let y = p[1] + t * v[1];
            if t > 1e-9 && y >= y0 && y <= y0 + 1.0 && t < best.0 {
                best = (t, 0);
            }
        }
        for &(y, x0, free_below) in &horiz {
            if (v[1] > 0.0) != free_below || v[1] == 0.0 {
                continue;
            }
            let t = (y - p[1]) / v[1];
            let x = p[0] + t * v[0];
            if t > 1e-9 && x >= x0 && x <= x0 + 1.0 && t < best.0 {
                best = (t, 1);
            }
        }
        let t = best.0;
        p = [p[0] + t * v[0], p[1] + t * v[1]];
        v[best.1] = -v[best.1];
        out.push(m.grid_point(p[0], p[1]));
    }
    out
}

fn close(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
    (a[0] - b[0]).abs() <= tol && (a[1] - b[1]).abs() <= tol
}

#[test]
fn reflections_match_brute_force_ray_casting() {
    let rooms = [
        "..........\n..##......\n..##...#..\n.......#..\n#.........\n",
        "......#...\n.####.#.#.\n......#.#.\n.####...#.\n..........\n",
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for room in rooms {
        let m = map(room);
        for _ in 0..10 {
            // a generic start in a free cell and a generic direction
            let (i, j) = loop {
                let (i, j) = (rng.gen_range(0..10), rng.gen_range(0..5));
                if m.is_free(i, j) {
                    break (i, j);
                }
            };
            let start = [i as f64 + rng.r#gen::<f64>(), j as f64 + rng.r#gen::<f64>()];
            let a: f64 = rng.gen_range(0.1..3.0);
            let dir = [
                if rng.r#gen() { 1.0 } else { -1.0 },
                if rng.r#gen() { a } else { -a },
            ];
            let b = Billiard::new(&m, &opts(dir, start)).unwrap();
            let got = vertices(&b, 200.0);
            let want = ray_cast(&m, start, dir, got.len() - 2);
            for (k, (g, w)) in got[1..got.len() - 1].iter().zip(&want).enumerate() {
                assert!(
                    close(*g, *w, 1e-9),
                    "{room}: reflection {k}: {g:?} vs {w:?}"
                );
            }
        }
    }
}

#[test]
fn rectangle_agrees_with_the_unit_cube_class_c_curve() {
    // a 7 x 4 room of cells of side 0.25: a class C curve in [0, 1.75] x [0, 1]
    let m = FloorMap::from_text(
        &".......\n".repeat(4),
        &TextOptions {
            cell: 0.25,
            origin: [1.0, -2.0],
        },
    )
    .unwrap();
    let (w, h) = (1.75, 1.0);
    let start = [1.3, -1.6];
    let dir = [-1.0, GOLDEN_SLOPE];
    let b = Billiard::new(&m, &opts(dir, start)).unwrap();
    let a = SVector::from([dir[0] / w, dir[1] / h]);
    let cube = CubeCurve::<2>::new(Direction::new(a).unwrap(), [Boundary::Reflect; 2])
        .unwrap()
        .with_start(SVector::from([(start[0] - 1.0) / w, (start[1] + 2.0) / h]))
        .unwrap();
    // cube arc length per map arc length
    let k = a.norm() / dir[0].hypot(dir[1]);
    for (len, tol) in [(50.0, 1e-12), (1e6, 1e-8)] {
        for pt in b.samples(len / 97.0, len).unwrap() {
            let c = cube.position(pt.s * k);
            let want = [1.0 + w * c[0], -2.0 + h * c[1]];
            assert!(
                close(pt.x, want, tol),
                "s = {}: {:?} vs {want:?}",
                pt.s,
                pt.x
            );
            assert!(close(pt.p, [c[0], c[1]], tol));
        }
    }
    // the polyline's vertices are the cube curve's wall events
    let poly: Vec<CurvePoint> = b.polyline(30.0).unwrap().collect();
    let events: Vec<_> = cube.polyline(30.0 * k).unwrap().collect();
    assert_eq!(poly.len(), events.len() + 1);
    for (p, e) in poly[1..].iter().zip(&events) {
        assert!((p.s * k - e.s1).abs() < 1e-12);
        assert!(close(p.p, [e.b[0], e.b[1]], 1e-12));
    }
}

#[test]
fn positions_do_not_drift_on_long_paths() {
    // slope 1 from a dyadic start in a 5 x 3 room: every reflection point is
    // exactly representable, and stays exact after ten million reflections
    let m = map(&".....\n".repeat(3));
    let b = Billiard::new(&m, &opts([1.0, 1.0], [0.25, 0.5])).unwrap();
    let mut count = 0usize;
    // the unfolded line: X = 0.25 + tau, Y = 0.5 + tau, folded with
    // periods 10 and 6 (reflect: tri)
    let tri = |y: f64, w: f64| {
        let r = y.rem_euclid(2.0 * w);
        if r <= w {
            r
        } else {
            2.0 * w - r
        }
    };
    for (k, v) in b.polyline(3e7).unwrap().enumerate() {
        count += 1;
        if k % 99_991 != 1 {
            continue;
        }
        let tau = v.s / 2f64.sqrt();
        // tau at a vertex is a quarter integer plus the offsets: round to 1/4
        let tau = (tau * 4.0).round() / 4.0;
        let want = [tri(0.25 + tau, 5.0), tri(0.5 + tau, 3.0)];
        assert_eq!(v.x, want, "s = {}", v.s);
    }
    assert!(count > 10_000_000, "{count} vertices");
}

#[test]
fn corner_rules() {
    let s2 = 2f64.sqrt();
    // all corners of the 4 x 2 room: straight walls flip one component,
    // convex corners both (the path retraces itself)
    let m = map("....\n....\n");
    let b = Billiard::new(&m, &opts([1.0, 1.0], [0.5, 0.5])).unwrap();
    let t = b.trace(8.0 * s2, &Budget::default()).unwrap();
    let xs: Vec<[f64; 2]> = t.vertices.iter().map(|v| v.x).collect();
    assert_eq!(
        xs[..5],
        [[0.5, 0.5], [2.0, 2.0], [4.0, 0.0], [2.0, 2.0], [0.0, 0.0]]
    );
    assert!(close(xs[5], [0.5, 0.5], 1e-14) && xs.len() == 6);
    assert_eq!((t.reflections, t.corners), (2, 2));
    assert!((t.vertices[1].s - 1.5 * s2).abs() < 1e-14);
    // reflex corners (an obstacle cell touching the path's vertex (1, 1)):
    // the path continues as if the vertical line x = 1 came first
    let first_wall = |room: &str| {
        let m = map(room);
        let b = Billiard::new(&m, &opts([1.0, 1.0], [0.5, 0.5])).unwrap();
        b.trace(10.0, &Budget::default()).unwrap().vertices[1].x
    };
    // obstacle above the start cell: passes the corner, next wall is the top
    assert_eq!(first_wall("#...\n....\n"), [2.0, 2.0]);
    // obstacle right of the start cell: x flips at the corner
    assert_eq!(first_wall("....\n.#..\n"), [1.0, 1.0]);
    // obstacle diagonal to the start cell: y flips at the corner
    assert_eq!(first_wall(".#..\n....\n"), [1.0, 1.0]);
}

#[test]
fn corner_rule_is_the_limit_of_shifted_starts() {
    // on random small maps, slope 1 paths hit vertices at every crossing;
    // the rule must agree with starts moved by +eps along the x motion
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut tested = 0;
    while tested < 40 {
        let cells: String = (0..5)
            .map(|_| {
                let mut row: String = (0..6)
                    .map(|_| if rng.gen_bool(0.2) { '#' } else { '.' })
                    .collect();
                row.push('\n');
                row
            })
            .collect();
        let Ok(m) = FloorMap::from_text(&cells, &TextOptions::default()) else {
            continue;
        };
        let (i, j) = m.first_free_cell();
        let sx = if rng.r#gen() { 1.0 } else { -1.0 };
        let sy = if rng.r#gen() { 1.0 } else { -1.0 };
        let start = [i as f64 + 0.5, j as f64 + 0.5];
        let exact = Billiard::new(&m, &opts([sx, sy], start)).unwrap();
        let eps = 1e-9;
        let moved = Billiard::new(&m, &opts([sx, sy], [start[0] + sx * eps, start[1]])).unwrap();
        let a = vertices(&exact, 30.0);
        let b = vertices(&moved, 30.0);
        // the shifted path has extra reflections near the corners it passes
        // closely; compare the exact path's vertices against the shifted one
        // as point sets along the way
        for (u, v) in [(&a, &b), (&b, &a)] {
            for p in &u[1..u.len() - 1] {
                assert!(
                    v.iter().any(|q| close(*p, *q, 1e-6)),
                    "{cells}: vertex {p:?} is not a vertex of the other path"
                );
            }
        }
        tested += 1;
    }
}

#[test]
fn axis_parallel_directions() {
    let m = map("...\n...\n");
    let b = Billiard::new(&m, &opts([1.0, 0.0], [0.5, 1.5])).unwrap();
    let xs = vertices(&b, 10.0);
    assert_eq!(
        xs,
        vec![[0.5, 1.5], [3.0, 1.5], [0.0, 1.5], [3.0, 1.5], [1.5, 1.5]]
    );
    let b = Billiard::new(&m, &opts([0.0, -2.0], [0.5, 1.5])).unwrap();
    let xs = vertices(&b, 4.0);
    assert_eq!(xs, vec![[0.5, 1.5], [0.5, 0.0], [0.5, 2.0], [0.5, 1.5]]);
}

#[test]
fn starts_and_options_are_validated() {
    let m = map("..#\n...\n");
    let ok = |p: [f64; 2]| Billiard::new(&m, &opts([1.0, GOLDEN_SLOPE], p));
    // interior of a cell, an edge between free cells, a vertex of four free cells
    assert!(ok([0.3, 0.3]).is_ok() && ok([1.0, 0.5]).is_ok() && ok([1.0, 1.0]).is_ok());
    let what = |p: [f64; 2]| match ok(p) {
        Err(BilliardError::StartOutside { what, .. }) => what,
        other => panic!("{p:?}: {other:?}"),
    };
    assert_eq!(what([2.5, 1.5]), "in an occupied cell");
    assert_eq!(what([2.0, 1.5]), "on a wall");
    assert_eq!(what([2.0, 1.0]), "on a wall");
    assert_eq!(what([0.0, 0.5]), "on a wall");
    assert_eq!(what([3.5, 0.5]), "outside the map");
    assert!(matches!(
        ok([f64::NAN, 0.5]),
        Err(BilliardError::StartNotFinite { .. })
    ));
    for d in [[0.0, 0.0], [f64::NAN, 1.0], [1.0, f64::INFINITY]] {
        assert!(matches!(
            Billiard::new(&m, &opts(d, [0.5, 0.5])),
            Err(BilliardError::Direction { .. })
        ));
    }
    let b = ok([0.5, 0.5]).unwrap();
    assert!(b.polyline(-1.0).is_err() && b.polyline(f64::NAN).is_err());
    assert!(b.samples(0.0, 1.0).is_err());
    assert!(matches!(
        b.polyline(1e300),
        Err(BilliardError::TooLong { .. })
    ));
    // default start: the centre of the free cell nearest the lower-left corner
    let m2 = map("#..\n#..\n");
    let d = Billiard::new(&m2, &BilliardOptions::default()).unwrap();
    assert_eq!(d.start(), [1.5, 0.5]);
    assert!((d.direction()[1] / d.direction()[0] - GOLDEN_SLOPE).abs() < 1e-15);
    // an exhausted work budget is a typed error with the progress made
    let e = b.trace(1e7, &Budget::work(10)).unwrap_err();
    assert!(
        matches!(e, BilliardError::Budget { stop: "work", .. }),
        "{e}"
    );
}

#[test]
fn samples_and_positions_agree() {
    let m = map("......\n.##...\n......\n");
    let b = Billiard::new(&m, &BilliardOptions::default()).unwrap();
    let s: Vec<CurvePoint> = b.samples(0.37, 100.0).unwrap().collect();
    assert_eq!(s.len(), (100.0f64 / 0.37).floor() as usize + 1);
    for pt in s.iter().step_by(17) {
        assert_eq!(b.position(pt.s).unwrap(), pt.x);
        assert_eq!(pt.p, m.normalise(pt.x));
    }
    // the samples lie on the polyline: within each wall-to-wall segment
    let poly: Vec<CurvePoint> = b.polyline(100.0).unwrap().collect();
    for pt in &s {
        let k = poly
            .partition_point(|v| v.s <= pt.s)
            .clamp(1, poly.len() - 1);
        let (a, c) = (poly[k - 1], poly[k]);
        let f = if c.s > a.s {
            (pt.s - a.s) / (c.s - a.s)
        } else {
            0.0
        };
        let want = [
            a.x[0] + f * (c.x[0] - a.x[0]),
            a.x[1] + f * (c.x[1] - a.x[1]),
        ];
        assert!(close(pt.x, want, 1e-12), "{:?} vs {want:?}", pt.x);
    }
}

mod invariants {
    use super::*;
    use crate::cell_shares;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        /// On random maps and directions (rational ones included, which hit
        /// grid vertices all the time): the path stays in free space, has the
        /// requested length, keeps |velocity components|, and turns only on
        /// walls.
        #[test]
        fn billiard_invariants(
            cells in proptest::collection::vec(proptest::bool::weighted(0.85), 30),
            c in prop_oneof![Just(1.0), Just(2.0), 0.1f64..3.0],
            s in prop_oneof![Just(1.0), Just(0.5), 0.1f64..3.0],
            neg in (any::<bool>(), any::<bool>()),
            shift in (prop_oneof![Just(0.0), Just(0.5), Just(-0.5), -0.49f64..0.49], prop_oneof![Just(0.0), Just(0.5), -0.49f64..0.49]),
        ) {
            let text: String = cells
                .chunks(6)
                .map(|r| r.iter().map(|&f| if f { '.' } else { '#' }).chain(['\n']).collect::<String>())
                .collect();
            let map = FloorMap::from_text(&text, &TextOptions::default());
            // disconnected or empty maps are not billiard tables
            prop_assume!(map.is_ok());
            let m = map.unwrap();
            let dir = [if neg.0 { -c } else { c }, if neg.1 { -s } else { s }];
            // starts inside cells, on edges between free cells and on vertices
            let (i, j) = m.first_free_cell();
            let start = [i as f64 + 0.5 + shift.0, j as f64 + 0.5 + shift.1];
            let b = Billiard::new(&m, &BilliardOptions { direction: dir, start: Some(start) });
            prop_assume!(b.is_ok());
            let b = b.unwrap();
            let v: Vec<[f64; 2]> = b.polyline(40.0).unwrap().map(|p| p.x).collect();
            prop_assert!(cell_shares(&m, &v).is_ok(), "left free space: {v:?}");
            let len: f64 = v.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
            prop_assert!((len - 40.0).abs() < 1e-9, "length {len}");
            let ratio = c / s;
            for w in v.windows(2) {
                let d = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
                if d[0].hypot(d[1]) > 1e-9 {
                    prop_assert!((d[0].abs() - ratio * d[1].abs()).abs() < 1e-9 * (1.0 + d[0].abs()));
                }
            }
            let on_line = |x: f64| (x - x.round()).abs() < 1e-9;
            for k in 1..v.len() - 1 {
                let (a, p, q) = (v[k - 1], v[k], v[k + 1]);
                let din = [p[0] - a[0], p[1] - a[1]];
                let dout = [q[0] - p[0], q[1] - p[1]];
                for ax in 0..2 {
                    if din[ax] * dout[ax] < 0.0 {
                        // a flip: on a grid line, with a wall ahead unless at a vertex
                        prop_assert!(on_line(p[ax]), "flip off the grid at {p:?}");
                        if !on_line(p[1 - ax]) {
                            let ahead = if din[ax] > 0.0 { p[ax].round() } else { p[ax].round() - 1.0 };
                            let other = p[1 - ax].floor();
                            let (i, j) = if ax == 0 { (ahead, other) } else { (other, ahead) };
                            prop_assert!(!m.is_free_at(i as i64, j as i64), "flip in open space at {p:?}");
                        }
                    }
                }
            }
        }
    }
}
