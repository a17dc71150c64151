//! Coverage on floor plans (docs/floorplans.md): every tool reads every
//! path another wrote at any cell size and origin (the one tolerance rule
//! for points on walls), the random bounce stays in free space and
//! bounces off walls, and `--direction auto` removes the L-room's plateau.
#![allow(clippy::unwrap_used, missing_docs)]

use ldc_coverage::{baseline, coverage, BaselineOptions, CoverageOptions, Domain, Path, Pattern};
use ldc_floor::rooms::{rooms_path, RoomsOptions};
use ldc_floor::{Billiard, BilliardOptions, FloorMap, TextOptions, GOLDEN_SLOPE};
use std::path::PathBuf;

fn shipped(name: &str, cell: f64, origin: [f64; 2]) -> FloorMap {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/maps")
        .join(name);
    let text = std::fs::read_to_string(p).unwrap();
    FloorMap::from_text(&text, &TextOptions { cell, origin }).unwrap()
}

fn chord(v: &[[f64; 2]]) -> Path {
    let mut s = vec![0.0];
    for w in v.windows(2) {
        s.push(s[s.len() - 1] + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    Path::from_rows(&s, v).unwrap()
}

#[test]
fn paths_of_every_tool_are_read_at_any_cell_size_and_origin() {
    // the contradiction: reflection vertices on walls one rounding
    // outside at cell 0.05; and a negative origin that rounds again
    for (cell, origin) in [
        (0.05, [0.0, 0.0]),
        (0.1, [0.0, 0.0]),
        (0.05, [-12.35, -7.1]),
        (0.1, [-3.3, -0.7]),
    ] {
        let map = shipped("office.txt", cell, origin);
        let dom = Domain::Floor(map.clone());
        let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
        let v: Vec<[f64; 2]> = b.polyline(400.0 * cell).unwrap().map(|p| p.x).collect();
        // an independent count of what the test relies on: vertices off the
        // exact grid line in floating point (x != ox + k h)
        let off = v.iter().filter(|p| {
            let u = map.to_cell_units(**p);
            u.iter()
                .any(|c| c.fract() != 0.0 && (c - c.round()).abs() < 1e-9)
        });
        assert!(
            off.count() > 0,
            "cell {cell}: no rounded vertex, the test tests nothing"
        );
        chord(&v).check_inside(&dom).unwrap();
        let rp = rooms_path(&map, 400.0 * cell, &RoomsOptions::default()).unwrap();
        let rv: Vec<[f64; 2]> = rp.vertices.iter().map(|p| p.x).collect();
        chord(&rv).check_inside(&dom).unwrap();
        ldc_floor::cell_shares(&map, &rv).unwrap();
        let o = BaselineOptions {
            radius: cell,
            length: 300.0 * cell,
            seed: 1,
            ..Default::default()
        };
        let rb = baseline(Pattern::RandomBounce, &o, &dom).unwrap();
        ldc_floor::cell_shares(&map, rb.points()).unwrap();
    }
}

#[test]
fn random_bounce_runs_straight_to_walls_and_is_seeded() {
    let map = shipped("office.txt", 1.0, [0.0, 0.0]);
    let dom = Domain::Floor(map.clone());
    let o = BaselineOptions {
        radius: 1.0,
        length: 3000.0,
        seed: 7,
        ..Default::default()
    };
    let a = baseline(Pattern::RandomBounce, &o, &dom).unwrap();
    let b = baseline(Pattern::RandomBounce, &o, &dom).unwrap();
    let c = baseline(
        Pattern::RandomBounce,
        &BaselineOptions {
            seed: 8,
            ..o.clone()
        },
        &dom,
    )
    .unwrap();
    assert_eq!(a, b);
    assert_ne!(a.points(), c.points());
    assert!((a.length() - 3000.0).abs() < 1e-9, "{}", a.length());
    a.check_inside(&dom).unwrap();
    // every vertex but the ends is on a wall: a grid line with an occupied
    // cell (or the map's edge) just beyond it
    let pts = a.points();
    for (k, w) in pts.windows(3).enumerate() {
        let (p, q) = (w[0], w[1]);
        let d = [q[0] - p[0], q[1] - p[1]];
        let l = d[0].hypot(d[1]);
        let ahead = [q[0] + 1e-6 * d[0] / l, q[1] + 1e-6 * d[1] / l];
        assert!(
            !map.contains(ahead) || {
                // at a vertex the run stops unless the three cells beyond are free
                let u = map.to_cell_units(q);
                u.iter().all(|c| (c - c.round()).abs() < 1e-9)
            },
            "vertex {} at {q:?} is not on a wall",
            k + 1
        );
    }
    // headings after a bounce off a straight wall are uniform into the
    // half-plane: the mean cosine to the wall normal is 2/pi (0.637);
    // with n >= 300 bounces, 5 standard errors (sd of cos is 0.31) < 0.1
    let mut cosines = vec![];
    for w in pts.windows(3) {
        let q = map.to_cell_units(w[1]);
        let on_x = (q[0] - q[0].round()).abs() < 1e-9;
        let on_y = (q[1] - q[1].round()).abs() < 1e-9;
        if on_x == on_y {
            continue; // corners
        }
        let d = [w[2][0] - w[1][0], w[2][1] - w[1][1]];
        let l = d[0].hypot(d[1]);
        cosines.push(if on_x { d[0].abs() } else { d[1].abs() } / l);
    }
    assert!(cosines.len() >= 300, "{}", cosines.len());
    let mean = cosines.iter().sum::<f64>() / cosines.len() as f64;
    assert!((mean - 2.0 / std::f64::consts::PI).abs() < 0.1, "{mean}");
}

fn p_at(path: &Path, dom: &Domain, r: f64, taus: &[f64]) -> Vec<f64> {
    let o = CoverageOptions {
        radius: r,
        taus: taus.to_vec(),
        ..Default::default()
    };
    coverage(path, dom, &o)
        .unwrap()
        .coverage
        .iter()
        .map(|c| c.fraction)
        .collect()
}

#[test]
fn direction_auto_removes_the_l_room_plateau() {
    // the golden billiard on the L-room gains almost nothing from tau 1.1
    // to 2.9; random search would gain 1 - e^-2.9 - (1 - e^-1.1) = 0.28:
    // the matched slope must gain at least a third of that
    let map = shipped("l-room.txt", 1.0, [0.0, 0.0]);
    let dom = Domain::Floor(map.clone());
    let l = 2.95 * map.area() / 2.0;
    let taus = [1.1, 2.9];
    // the plain billiard of the golden slope from its default start
    let o = BilliardOptions {
        direction: [1.0, GOLDEN_SLOPE],
        start: None,
    };
    let b = Billiard::new(&map, &o).unwrap();
    let g: Vec<[f64; 2]> = b.polyline(l).unwrap().map(|v| v.x).collect();
    let a: Vec<[f64; 2]> = rooms_path(&map, l, &RoomsOptions::default())
        .unwrap()
        .vertices
        .iter()
        .map(|v| v.x)
        .collect();
    let pg = p_at(&chord(&g), &dom, 1.0, &taus);
    let pa = p_at(&chord(&a), &dom, 1.0, &taus);
    let random = (-1.1f64).exp() - (-2.9f64).exp();
    assert!(
        pg[1] - pg[0] < random / 3.0,
        "golden: {pg:?} (the plateau the test is about)"
    );
    assert!(pa[1] - pa[0] >= random / 3.0, "auto: {pa:?}");
}
