//! Floor plans end to end: `ldc curve --space grid:FILE`, `ldc
//! discrepancy --domain grid:FILE`, `ldc floor-shares` and `ldc baseline`,
//! checked against the library (the CLI is its plumbing) and against
//! independent references: plain clipping, sampling and rasters of the
//! occupancy grid (`ldc_tests::floor`), closed forms, and the unit-square
//! discrepancy of ldc-discrepancy.

use crate::{json, ok, parse_csv, refused, run, temp};
use ldc_tests::floor::{clipped_cell_lengths, in_free, points_outside, uncovered};
use ldcurves::floor::{Billiard, BilliardOptions, FloorMap, TextOptions};
use ldcurves::segment_box_length;
use serde_json::Value;

/// The shipped plans.
const MAPS: [&str; 3] = ["l-room", "pillars", "office"];

fn shipped(name: &str) -> String {
    format!("{}/../../docs/maps/{name}.txt", env!("CARGO_MANIFEST_DIR"))
}

/// A U-shaped room (two arms and the bar joining them below), written here.
const U_ROOM: &str = "\
....####....
....####....
....####....
....####....
....####....
............
............
............
";

fn text_map(text: &str, cell: f64) -> FloorMap {
    let o = TextOptions {
        cell,
        ..TextOptions::default()
    };
    FloorMap::from_text(text, &o).unwrap()
}

/// The `x1, x2` columns of curve CSV rows.
fn xs(rows: &[Vec<f64>]) -> Vec<[f64; 2]> {
    rows.iter().map(|r| [r[3], r[4]]).collect()
}

fn chord(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// Rows equal to the library's points, and `p` the normalised `x`.
fn assert_rows(rows: &[Vec<f64>], lib: &[ldcurves::floor::CurvePoint], map: &FloorMap) {
    assert_eq!(rows.len(), lib.len());
    let (lo, hi) = map.bbox();
    for (r, v) in rows.iter().zip(lib) {
        // the CSV's shortest round-trip text: equal up to one rounding of s
        let want = [v.s, v.p[0], v.p[1], v.x[0], v.x[1]];
        for (a, b) in r.iter().zip(want) {
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                "{r:?} vs {want:?}"
            );
        }
        for k in 0..2 {
            let p = (r[3 + k] - lo[k]) / (hi[k] - lo[k]);
            assert!((r[1 + k] - p).abs() <= 1e-15, "{r:?}");
        }
    }
}

#[test]
fn billiard_rows_are_the_librarys_on_the_shipped_maps() {
    for name in MAPS {
        let file = shipped(name);
        let space = format!("grid:{file}");
        let map = FloorMap::load(std::path::Path::new(&file)).unwrap();
        let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
        let out = ok(&[
            "curve",
            "--schedule",
            "billiard",
            "--space",
            &space,
            "--length",
            "2000",
            "--polyline",
        ]);
        let (h, rows) = parse_csv(&out);
        assert_eq!(h, ["s", "p1", "p2", "x1", "x2"]);
        assert_rows(
            &rows,
            &b.polyline(2000.0).unwrap().collect::<Vec<_>>(),
            &map,
        );
        let out = ok(&[
            "curve",
            "--schedule",
            "billiard",
            "--space",
            &space,
            "--length",
            "300",
            "--step",
            "0.37",
        ]);
        let lib: Vec<_> = b.samples(0.37, 300.0).unwrap().collect();
        assert_rows(&parse_csv(&out).1, &lib, &map);
    }
    // a direction and a start of one's own; n samples end exactly at the length
    let file = shipped("l-room");
    let map = FloorMap::load(std::path::Path::new(&file)).unwrap();
    let o = BilliardOptions {
        direction: [-0.3, 1.0],
        start: Some([10.25, 3.5]),
    };
    let b = Billiard::new(&map, &o).unwrap();
    let space = format!("grid:{file}");
    let base = [
        "curve",
        "--space",
        &space,
        "--alpha=-0.3,1",
        "--start",
        "10.25,3.5",
    ];
    let out = ok(&[&base[..], &["--length", "500", "--polyline"]].concat());
    assert_rows(
        &parse_csv(&out).1,
        &b.polyline(500.0).unwrap().collect::<Vec<_>>(),
        &map,
    );
    let out = ok(&[&base[..], &["--length", "90", "--samples", "7"]].concat());
    let rows = parse_csv(&out).1;
    assert_eq!(rows.len(), 7);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r[0], 15.0 * k as f64);
        let x = b.position(r[0]).unwrap();
        assert!(chord(x, [r[3], r[4]]) < 1e-12, "{r:?} vs {x:?}");
    }
}

#[test]
fn billiard_in_a_u_shaped_room_obeys_the_reflection_law() {
    let file = temp("floor-u-room.txt", U_ROOM);
    let space = format!("grid:{file}");
    let map = text_map(U_ROOM, 0.5);
    let out = ok(&[
        "curve",
        "--space",
        &space,
        "--cell",
        "0.5",
        "--direction",
        "sqrt-primes",
        "--start",
        "1.3,0.7",
        "--length",
        "400",
        "--polyline",
    ]);
    let rows = parse_csv(&out).1;
    let v = xs(&rows);
    assert_eq!(v[0], [1.3, 0.7]);
    assert!(rows.len() > 100, "{} rows", rows.len());
    // in free space all along (sampled every 1/100 of a cell)
    assert_eq!(points_outside(&map, &v, 0.005), Vec::<[f64; 2]>::new());
    // unit speed: s is the chord length, and the speed components keep
    // their magnitudes (sqrt 2, sqrt 3)/sqrt 5
    let unit = [(2.0f64 / 5.0).sqrt(), (3.0f64 / 5.0).sqrt()];
    let mut s = 0.0;
    for (w, r) in v.windows(2).zip(&rows[1..]) {
        let l = chord(w[0], w[1]);
        s += l;
        assert!((r[0] - s).abs() < 1e-9, "s {} vs chord sum {s}", r[0]);
        for k in 0..2 {
            let speed = (w[1][k] - w[0][k]).abs() / l;
            assert!((speed - unit[k]).abs() < 1e-9, "{w:?}");
        }
    }
    assert!((s - 400.0).abs() < 1e-9);
    for k in 1..v.len() - 1 {
        assert_reflects(&map, v[k - 1], v[k], v[k + 1]);
    }
}

/// At a vertex of the polyline some velocity component flips, and every
/// flip is on a grid line with a wall ahead (at a grid vertex, a corner,
/// the cells around decide, so only the line is checked).
fn assert_reflects(map: &FloorMap, a: [f64; 2], p: [f64; 2], q: [f64; 2]) {
    let u = map.to_cell_units(p);
    let on_line = |x: f64| (x - x.round()).abs() < 1e-9;
    let (din, dout) = ([p[0] - a[0], p[1] - a[1]], [q[0] - p[0], q[1] - p[1]]);
    let flips: Vec<usize> = (0..2).filter(|&k| din[k] * dout[k] < 0.0).collect();
    assert!(!flips.is_empty(), "a vertex without a reflection at {p:?}");
    for &k in &flips {
        assert!(on_line(u[k]), "flip off the grid at {p:?}");
        if !on_line(u[1 - k]) {
            let ahead = if din[k] > 0.0 {
                u[k].round()
            } else {
                u[k].round() - 1.0
            };
            let side = u[1 - k].floor();
            let (i, j) = if k == 0 { (ahead, side) } else { (side, ahead) };
            assert!(
                !map.is_free_at(i as i64, j as i64),
                "flip in open space at {p:?}"
            );
        }
    }
}

/// `ldc floor-shares` JSON for the path in `path_file` on `map_file`.
fn shares(path_file: &str, map_file: &str, extra: &[&str]) -> Value {
    let domain = format!("grid:{map_file}");
    let args = [
        &["floor-shares", "--input", path_file, "--domain", &domain],
        extra,
    ]
    .concat();
    json(&ok(&args))
}

#[test]
fn cli_shares_match_an_independent_clip() {
    let file = shipped("pillars");
    let map = FloorMap::load(std::path::Path::new(&file)).unwrap();
    let space = format!("grid:{file}");
    let csv = ok(&["curve", "--space", &space, "--length", "3000", "--polyline"]);
    let path = temp("floor-pillars-3000.csv", &csv);
    let v = xs(&parse_csv(&csv).1);
    let clip = clipped_cell_lengths(&map, &v);
    let report = shares(&path, &file, &[]);
    let (nx, _) = map.size();
    let n = map.free_cells() as f64;
    let rows = report["rows"].as_array().unwrap();
    assert_eq!(rows.len(), map.free_cells());
    let mut worst: f64 = 0.0;
    for r in rows {
        let r: Vec<f64> = r
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let (i, j) = (r[0] as usize, r[1] as usize);
        assert!(map.is_free(i, j));
        assert_eq!([r[2], r[3]], map.centre(i, j));
        assert!((r[4] - clip[j * nx + i]).abs() < 1e-9, "cell ({i}, {j})");
        assert!((r[5] - clip[j * nx + i] / 3000.0).abs() < 1e-12);
        assert!((r[6] - (r[5] * n - 1.0)).abs() < 1e-9);
        worst = worst.max(r[6].abs());
    }
    assert!((clip.iter().sum::<f64>() - 3000.0).abs() < 1e-6);
    // (serde_json's parser may miss the printed value by an ulp)
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * b.abs();
    assert!(close(
        report["worst_relative_error"].as_f64().unwrap(),
        worst
    ));
    assert!(close(report["fair_share"].as_f64().unwrap(), 1.0 / n));
    // the CSV form holds the same rows
    let csv_rows = parse_csv(&ok(&[
        "floor-shares",
        "--input",
        &path,
        "--domain",
        &space,
        "--format",
        "csv",
    ]))
    .1;
    assert_eq!(csv_rows.len(), rows.len());
    for (c, j) in csv_rows.iter().zip(rows) {
        for (a, b) in c.iter().zip(j.as_array().unwrap()) {
            assert!(close(b.as_f64().unwrap(), *a), "{c:?} vs {j}");
        }
    }
}

#[test]
fn shares_of_a_hand_made_path_with_cell_size_and_no_header() {
    // an L-shaped path in the U room (cells of 0.5): along the bottom row's
    // middle, then up the right arm; columns x y, no header
    let map_file = temp("floor-u-room-shares.txt", U_ROOM);
    let path = temp("floor-hand.txt", "0.25 0.3\n5.8 0.3\n5.8 3.9\n");
    let r = shares(&path, &map_file, &["--cell", "0.5"]);
    let map = text_map(U_ROOM, 0.5);
    let clip = clipped_cell_lengths(&map, &[[0.25, 0.3], [5.8, 0.3], [5.8, 3.9]]);
    let total = 5.55 + 3.6;
    assert!((r["length"].as_f64().unwrap() - total).abs() < 1e-12);
    for row in r["rows"].as_array().unwrap() {
        let (i, j) = (
            row[0].as_f64().unwrap() as usize,
            row[1].as_f64().unwrap() as usize,
        );
        assert!(
            (row[4].as_f64().unwrap() - clip[j * 12 + i]).abs() < 1e-12,
            "({i}, {j})"
        );
    }
    // the fullest cells hold 0.5 of 9.15 (the bar's, and the corner cell
    // (11, 0) with 0.3 of the bar and 0.2 of the arm)
    let worst = r["worst"].as_array().unwrap();
    assert!(
        (worst[4].as_f64().unwrap() - 0.5).abs() < 1e-12,
        "{worst:?}"
    );
    let n = map.free_cells() as f64;
    assert!((r["worst_relative_error"].as_f64().unwrap() - (0.5 / total * n - 1.0)).abs() < 1e-12);
}

/// `ldc discrepancy --as polyline --measure M` of `file`, on `domain`.
fn discrepancy(file: &str, measure: &str, domain: &[&str]) -> Value {
    let args = [
        &[
            "discrepancy",
            "--input",
            file,
            "--as",
            "polyline",
            "--measure",
            measure,
        ][..],
        domain,
    ]
    .concat();
    json(&ok(&args))
}

#[test]
fn domain_discrepancy_of_a_full_rectangle_is_the_unit_square_value() {
    // on a full 7 x 4 map of cells 0.5, a billiard's length fractions are the
    // same in normalised coordinates, so both values are those of
    // ldc-discrepancy on the p columns (docs/MATH.md section 9)
    let map_file = temp("floor-rect.txt", ".......\n.......\n.......\n.......\n");
    let space = format!("grid:{map_file}");
    let csv = ok(&[
        "curve",
        "--space",
        &space,
        "--cell",
        "0.5",
        "--length",
        "60",
        "--polyline",
    ]);
    let path = temp("floor-rect-path.csv", &csv);
    for measure in ["star", "extreme"] {
        let on_map = discrepancy(&path, measure, &["--domain", &space, "--cell", "0.5"]);
        let unit = discrepancy(&path, measure, &[]);
        assert_eq!(on_map["exact"], Value::Bool(true));
        assert_eq!(unit["exact"], Value::Bool(true));
        let (a, b) = (
            on_map["value"].as_f64().unwrap(),
            unit["value"].as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-12, "{measure}: map {a}, unit square {b}");
        assert!(a > 1e-3, "{measure}: {a}");
    }
}

/// `l(C ∩ B)/L - |Omega ∩ B|/|Omega|` of a closed box, by clipping every
/// segment and every free cell.
fn local_by_clipping(map: &FloorMap, v: &[[f64; 2]], lo: [f64; 2], hi: [f64; 2]) -> f64 {
    let total: f64 = v.windows(2).map(|w| chord(w[0], w[1])).sum();
    let inside: f64 = v
        .windows(2)
        .map(|w| segment_box_length(&w[0], &w[1], &lo, &hi))
        .sum();
    let (nx, ny) = map.size();
    let mut area = 0.0;
    for j in 0..ny {
        for i in 0..nx {
            if map.is_free(i, j) {
                let (a, b) = (map.grid_point(i as f64, j as f64), map.centre(i, j));
                let c = [2.0 * b[0] - a[0], 2.0 * b[1] - a[1]];
                let w = (c[0].min(hi[0]) - a[0].max(lo[0])).max(0.0);
                let h = (c[1].min(hi[1]) - a[1].max(lo[1])).max(0.0);
                area += w * h;
            }
        }
    }
    inside / total - area / map.area()
}

#[test]
fn domain_discrepancy_box_evaluates_to_its_value_and_beats_brute_force() {
    let file = shipped("pillars");
    let map = FloorMap::load(std::path::Path::new(&file)).unwrap();
    let space = format!("grid:{file}");
    let csv = ok(&["curve", "--space", &space, "--length", "500", "--polyline"]);
    let path = temp("floor-pillars-500.csv", &csv);
    let v = xs(&parse_csv(&csv).1);
    let star = discrepancy(&path, "star", &["--domain", &space]);
    let extreme = discrepancy(&path, "extreme", &["--domain", &space]);
    let f = |r: &Value, k: &str| r[k].as_f64().unwrap();
    for r in [&star, &extreme] {
        assert_eq!(r["exact"], Value::Bool(true));
        let b = &r["box"];
        let corner = |k: &str| [b[k][0].as_f64().unwrap(), b[k][1].as_f64().unwrap()];
        let local = local_by_clipping(&map, &v, corner("lo"), corner("hi"));
        assert!((local - f(b, "local")).abs() < 1e-9, "{local} vs {b}");
        assert!((f(b, "local").abs() - f(r, "value")).abs() < 1e-12);
    }
    assert_eq!(star["box"]["lo"], serde_json::json!([0.0, 0.0]));
    assert!(f(&star, "value") <= f(&extreme, "value"));
    // brute force over anchored boxes with corners every half cell never
    // beats the exact star value, and comes close to it
    let (nx, ny) = map.size();
    let mut best: f64 = 0.0;
    for a in 1..=2 * nx {
        for b in 1..=2 * ny {
            let hi = [a as f64 / 2.0, b as f64 / 2.0];
            best = best.max(local_by_clipping(&map, &v, [0.0, 0.0], hi).abs());
        }
    }
    assert!(
        best <= f(&star, "value") + 1e-12,
        "brute {best} > exact {}",
        star["value"]
    );
    assert!(
        best > 0.8 * f(&star, "value"),
        "brute {best}, exact {}",
        star["value"]
    );
}

#[test]
fn bad_maps_starts_and_arguments_are_refused() {
    let two_rooms = temp("floor-two-rooms.txt", "..#..\n..#..\n");
    // two components: the largest (or the one holding --start) is kept
    let out = ok(&[
        "curve",
        "--space",
        &format!("grid:{two_rooms}"),
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(out.lines().count() > 2, "{out}");
    let e = refused(&[
        "curve",
        "--space",
        &format!("grid:{two_rooms}"),
        "--length",
        "5",
        "--polyline",
        "--start",
        "2.5,0.5",
    ]);
    assert!(e.contains("--start") && e.contains("occupied"), "{e}");
    let u = temp("floor-u-room-bad.txt", U_ROOM);
    let g = format!("grid:{u}");
    let e = refused(&[
        "curve",
        "--space",
        &g,
        "--start",
        "5,7",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("--start") && e.contains("occupied"), "{e}");
    let e = refused(&[
        "curve",
        "--space",
        &g,
        "--start",
        "4,3",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("--start") && e.contains("on a wall"), "{e}");
    let e = refused(&[
        "curve",
        "--space",
        &g,
        "--start",
        "-1,3",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("outside the map"), "{e}");
    let e = refused(&[
        "curve",
        "--space",
        &g,
        "--alpha",
        "0,0",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("--alpha"), "{e}");
    for (name, text, what) in [
        ("floor-none.txt", "##\n##\n", "no free cell"),
        ("floor-char.txt", "...\n..x\n", "line 2, column 3"),
        ("floor-ragged.txt", "...\n..\n", "line 2 has 2 cells"),
        ("floor-empty.txt", "", "empty"),
    ] {
        let f = temp(name, text);
        let e = refused(&[
            "curve",
            "--space",
            &format!("grid:{f}"),
            "--length",
            "5",
            "--polyline",
        ]);
        assert!(e.contains(what) && e.contains(&f), "{e}");
    }
    let e = refused(&[
        "curve",
        "--space",
        "grid:/nonexistent/map.txt",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("cannot read"), "{e}");
    let dir = std::path::Path::new(&u)
        .parent()
        .unwrap()
        .display()
        .to_string();
    let e = refused(&[
        "curve",
        "--space",
        &format!("grid:{dir}"),
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("not a regular file"), "{e}");
    let e = refused(&["curve", "--space", "grid:", "--length", "5", "--polyline"]);
    assert!(e.contains("grid:"), "{e}");
    let e = refused(&[
        "curve",
        "--space",
        &g,
        "--cell",
        "0",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("--cell"), "{e}");
    let e = refused(&[
        "curve",
        "--space",
        "cube:d=2",
        "--cell",
        "2",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("--cell"), "{e}");
    let e = refused(&[
        "curve",
        "--space",
        &g,
        "--class",
        "c",
        "--length",
        "5",
        "--polyline",
    ]);
    assert!(e.contains("--class"), "{e}");
    let e = refused(&[
        "discrepancy",
        "--input",
        &u,
        "--domain",
        "room",
        "--measure",
        "star",
    ]);
    assert!(e.contains("grid:FILE"), "{e}");
}

#[test]
fn ros_yaml_maps_place_the_billiard_and_refuse_cell() {
    // 6 x 4 pixels, white free, one black pixel; resolution 0.05 at (-1.5, 2)
    let pgm = "P2\n6 4\n255\n255 255 255 255 255 255\n255 255 0 255 255 255\n255 255 255 255 255 255\n255 255 255 255 255 255\n";
    temp("floor-ros.pgm", pgm);
    let yaml = temp(
        "floor-ros.yaml",
        "image: floor-ros.pgm\nresolution: 0.05\norigin: [-1.5, 2.0, 0.0]\n",
    );
    let space = format!("grid:{yaml}");
    let rows = parse_csv(&ok(&[
        "curve",
        "--schedule",
        "billiard",
        "--space",
        &space,
        "--length",
        "3",
        "--polyline",
    ]))
    .1;
    let map = FloorMap::load(std::path::Path::new(&yaml)).unwrap();
    assert_eq!((map.cell(), map.origin()), (0.05, [-1.5, 2.0]));
    let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
    assert_rows(&rows, &b.polyline(3.0).unwrap().collect::<Vec<_>>(), &map);
    assert_eq!(rows[0][3..], [-1.475, 2.025]);
    for r in &rows {
        assert!(in_free(&map, [r[3], r[4]]), "{r:?}");
    }
    let e = refused(&[
        "curve",
        "--schedule",
        "billiard",
        "--space",
        &space,
        "--cell",
        "0.1",
        "--length",
        "3",
        "--polyline",
    ]);
    assert!(e.contains("--cell") && e.contains("resolution"), "{e}");
}

#[test]
fn bad_paths_name_file_line_and_column() {
    let m = temp("floor-u-room-paths.txt", U_ROOM);
    let domain = format!("grid:{m}");
    let check = |name: &str, text: &str, what: &str| {
        let f = temp(name, text);
        for cmd in [
            vec!["floor-shares", "--input", &f, "--domain", &domain],
            vec![
                "discrepancy",
                "--input",
                &f,
                "--as",
                "polyline",
                "--measure",
                "star",
                "--domain",
                &domain,
            ],
        ] {
            let e = refused(&cmd);
            assert!(e.contains(&format!("{f}:{what}")), "{e}");
        }
    };
    // a vertex in the obstacle (x1 is column 4 of the curve contract)
    check(
        "floor-p1.csv",
        "s,p1,p2,x1,x2\n0,0,0,1,1\n5,0,0,6,6.5\n",
        "3:4: the vertex (6, 6.5)",
    );
    // both ends free, the segment crosses the obstacle
    check(
        "floor-p2.csv",
        "x1,x2\n1,6\n11,6\n",
        "3:1: the segment from line 2",
    );
    check("floor-p3.csv", "x1,x2\n1,6\nnan,6\n", "3:1: non-finite");
    check(
        "floor-p4.csv",
        "x1,x2\n1,6\nfoo,6\n",
        "3:1: `foo` is not a number",
    );
    // s repeated at another point: a jump (the cube's wrap-around)
    check("floor-p5.csv", "s,x1,x2\n0,1,1\n0,2,1\n", "3:1: s repeats");
    let one = temp("floor-p6.csv", "x1,x2\n1,1\n");
    let e = refused(&["floor-shares", "--input", &one, "--domain", &domain]);
    assert!(e.contains("at least two rows"), "{e}");
    let still = temp("floor-p7.csv", "x1,x2\n1,1\n1,1\n");
    let e = refused(&["floor-shares", "--input", &still, "--domain", &domain]);
    assert!(e.contains("zero length"), "{e}");
    // normalised columns only: refused rather than read as map coordinates
    let p_only = temp("floor-p8.csv", "s,p1,p2\n0,0.1,0.1\n1,0.2,0.2\n");
    let e = refused(&["floor-shares", "--input", &p_only, "--domain", &domain]);
    assert!(e.contains("p1") && e.contains("x1"), "{e}");
    let three = temp("floor-p9.txt", "1 1 1\n2 2 2\n");
    let e = refused(&["floor-shares", "--input", &three, "--domain", &domain]);
    assert!(e.contains("3 coordinate columns"), "{e}");
    let e = refused(&[
        "discrepancy",
        "--input",
        &three,
        "--measure",
        "l2-star",
        "--domain",
        &domain,
    ]);
    assert!(e.contains("--as points"), "{e}");
}

/// The boustrophedon of `ldc baseline` on `map_file`: its vertices, after
/// checking the curve contract (s = chord length, p = normalised x).
fn boustrophedon(map: &FloorMap, domain: &str, radius: f64, extra: &[&str]) -> Vec<[f64; 2]> {
    let r = radius.to_string();
    let base = [
        "baseline",
        "--pattern",
        "boustrophedon",
        "--domain",
        domain,
        "--radius",
        &r,
    ];
    let (h, rows) = parse_csv(&ok(&[&base[..], extra].concat()));
    assert_eq!(h, ["s", "p1", "p2", "x1", "x2"]);
    let v = xs(&rows);
    let mut s = 0.0;
    for (k, r) in rows.iter().enumerate() {
        if k > 0 {
            s += chord(v[k - 1], v[k]);
        }
        assert!((r[0] - s).abs() < 1e-9 * (1.0 + s));
        assert_eq!([r[1], r[2]], map.normalise(v[k]));
    }
    v
}

#[test]
fn boustrophedon_covers_the_map() {
    let u = temp("floor-u-room-plan.txt", U_ROOM);
    let mut cases: Vec<(String, FloorMap)> = MAPS
        .iter()
        .map(|m| {
            (
                shipped(m),
                FloorMap::load(std::path::Path::new(&shipped(m))).unwrap(),
            )
        })
        .collect();
    cases.push((u, text_map(U_ROOM, 1.0)));
    for (file, map) in &cases {
        for radius in [1.0, 0.75] {
            let v = boustrophedon(map, &format!("grid:{file}"), radius, &[]);
            let gaps = uncovered(map, &v, radius, 4);
            assert!(
                gaps.is_empty(),
                "{file} R = {radius}: {} points uncovered, e.g. {:?}",
                gaps.len(),
                gaps[0]
            );
            assert_eq!(
                points_outside(map, &v, 1.0 / 64.0),
                Vec::<[f64; 2]>::new(),
                "{file}"
            );
            // the raster check can fail: half the radius leaves gaps
            assert!(!uncovered(map, &v, radius / 2.0, 4).is_empty(), "{file}");
        }
    }
}

#[test]
fn boustrophedon_of_the_unit_square_and_truncation() {
    // R = 0.1: k = 5 passes of length 1, joined by 4 steps of 1/5
    let unit = FloorMap::new([0.0, 0.0], 1.0, 1, 1, vec![true]).unwrap();
    let v = boustrophedon(&unit, "unit", 0.1, &[]);
    assert_eq!(v.len(), 10);
    let len: f64 = v.windows(2).map(|w| chord(w[0], w[1])).sum();
    assert!((len - 5.8).abs() < 1e-12, "{len}");
    let r = json(&ok(&[
        "baseline",
        "--pattern",
        "boustrophedon",
        "--radius",
        "0.1",
        "--format",
        "json",
    ]));
    assert!((r["plan_length"].as_f64().unwrap() - 5.8).abs() < 1e-12);
    assert_eq!(r["rectangles"], serde_json::json!(1));
    // the first 2.5 of arc length: two passes and a half, the last row on the third
    let w = boustrophedon(&unit, "unit", 0.1, &["--length", "2.5"]);
    assert_eq!(w.len(), 6);
    assert!(
        (w[5][0] - 0.1).abs() < 1e-12 && (w[5][1] - 0.5).abs() < 1e-12,
        "{:?}",
        w[5]
    );
    // longer than the plan (5.8): the whole plan, as the benchmark tables
    let whole = boustrophedon(&unit, "unit", 0.1, &["--length", "6"]);
    assert_eq!(whole, boustrophedon(&unit, "unit", 0.1, &[]));
    for bad in [["--length", "-1"], ["--length", "nan"]] {
        let bad = [format!("{}={}", bad[0], bad[1])];
        let bad: Vec<&str> = bad.iter().map(String::as_str).collect();
        let args = [
            &["baseline", "--pattern", "boustrophedon", "--radius", "0.1"][..],
            &bad[..],
        ]
        .concat();
        assert!(refused(&args).contains("--length"));
    }
    let e = refused(&["baseline", "--pattern", "boustrophedon"]);
    assert!(e.contains("--radius"), "{e}");
    let e = refused(&["baseline", "--pattern", "boustrophedon", "--radius", "0"]);
    assert!(e.contains("--radius"), "{e}");
}

#[test]
fn the_independent_checks_can_fail() {
    let map = text_map(U_ROOM, 1.0);
    // a segment through the obstacle between the arms
    assert!(!points_outside(&map, &[[1.0, 6.0], [11.0, 6.0]], 0.01).is_empty());
    // a turn in open space, and a turn without a flip, are no reflections
    for (a, p, q) in [
        ([1.0, 1.0], [2.5, 1.5], [3.0, 1.0]),
        ([1.0, 1.0], [2.0, 1.5], [3.0, 1.8]),
    ] {
        let r = std::panic::catch_unwind(|| assert_reflects(&map, a, p, q));
        assert!(r.is_err(), "{p:?} passed as a reflection");
    }
    // a reflection on the bottom wall passes
    assert_reflects(&map, [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]);
}

#[test]
fn bad_ros_maps_exit_2_saying_what_would_be_valid() {
    // the list: a missing or truncated image, a rotated origin, an
    // unknown key, an inflation that closes every cell, a one-cell map
    let pgm = "P2\n4 3\n255\n255 255 255 255\n255 255 255 255\n255 255 255 255\n";
    temp("floor-bad-ok.pgm", pgm);
    // the header promises 4 x 3 pixels, the data stops after one row
    temp("floor-bad-short.pgm", "P5\n4 3\n255\n\u{ff}\u{ff}");
    // 7 x 7 free cells of 0.05: the widest clearance is 3 cells, 3 * 0.05,
    // which is 0.15000000000000002 in floating point
    let row = "255 255 255 255 255 255 255\n";
    temp(
        "floor-bad-seven.pgm",
        format!("P2\n7 7\n255\n{}", row.repeat(7)),
    );
    temp("floor-bad-one.pgm", "P2\n3 1\n255\n0 255 0\n");
    let yaml = |name: &str, image: &str, extra: &str| {
        temp(
            name,
            format!("image: {image}\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n{extra}"),
        )
    };
    let cases = [
        (
            yaml("floor-bad-missing.yaml", "nowhere.pgm", ""),
            vec![],
            "cannot read",
        ),
        (
            yaml("floor-bad-short.yaml", "floor-bad-short.pgm", ""),
            vec![],
            "map image",
        ),
        (
            temp(
                "floor-bad-yaw.yaml",
                "image: floor-bad-ok.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.5]\n",
            ),
            vec![],
            "rotated maps are not supported",
        ),
        (
            yaml("floor-bad-key.yaml", "floor-bad-ok.pgm", "colour: red\n"),
            vec![],
            "colour",
        ),
        (
            yaml("floor-bad-inflate.yaml", "floor-bad-ok.pgm", ""),
            vec!["--inflate", "1"],
            "closes every free cell",
        ),
        (
            yaml("floor-bad-one.yaml", "floor-bad-one.pgm", ""),
            vec![],
            "single cell",
        ),
        (
            yaml("floor-bad-seven.yaml", "floor-bad-seven.pgm", ""),
            vec!["--inflate", "0.2"],
            "the widest clearance of the map is 0.15;",
        ),
    ];
    for (file, extra, what) in &cases {
        let space = format!("grid:{file}");
        let mut args = vec!["curve", "--space", &space, "--length", "1", "--polyline"];
        args.extend(extra.iter().copied());
        let e = refused(&args);
        assert!(e.contains(what), "{file}: {e}");
        assert!(
            !long_number(&e),
            "{file}: a number beyond the map's resolution: {e}"
        );
    }
}

/// Whether `text` has a number with more than six decimals (positions and
/// lengths in messages are printed at the map's resolution).
fn long_number(text: &str) -> bool {
    text.split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .any(|w| w.split_once('.').is_some_and(|(_, f)| f.len() > 6))
}

#[test]
fn a_plan_asked_for_more_length_is_given_whole_with_its_end_at_the_resolution() {
    let map = temp("floor-plan-end.txt", "........\n..##....\n........\n");
    let domain = format!("grid:{map}");
    let args = [
        "baseline",
        "--pattern",
        "boustrophedon",
        "--domain",
        &domain,
    ];
    let (code, whole, err) = run(&[&args[..], &["--radius", "0.3"]].concat());
    assert_eq!(code, 0, "{err}");
    // the note is the process's stderr (beside the progress output), so the
    // binary runs here
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_ldc"))
        .args(args)
        .args(["--radius", "0.3", "--length", "1000"])
        .output()
        .unwrap();
    let (long, err) = (
        String::from_utf8(o.stdout).unwrap(),
        String::from_utf8(o.stderr).unwrap(),
    );
    assert!(o.status.success(), "{err}");
    assert_eq!(whole, long, "the whole plan is given");
    assert!(err.contains("the whole plan is given"), "{err}");
    assert!(!long_number(&err), "{err}");
}
