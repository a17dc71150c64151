//! `ldc discrepancy` on point sets and polylines: values against the
//! library and closed forms, errors with file positions, budgets.

use crate::{field, run, temp};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `ldc discrepancy ARGS...`.
fn disc(args: &[&str]) -> (i32, String, String) {
    let mut all = vec!["discrepancy"];
    all.extend_from_slice(args);
    run(&all)
}

#[test]
fn points_l2_and_ergodic() {
    let f = temp("pts.csv", "label,x,y\na,0.5,0.5\n");
    let (c, o, e) = disc(&["--input", &f, "--measure", "l2-star", "--form", "squared"]);
    assert_eq!(c, 0, "{e}");
    let v: f64 = field(&o, "value").parse().unwrap();
    assert!((v - (1.0 / 9.0 - 0.5 * 0.5625 + 0.25)).abs() < 1e-15);
    assert_eq!(field(&o, "squared"), "true");
    assert_eq!(field(&o, "exact"), "true");
    assert_eq!(field(&o, "d"), "2");
    let (c, o, _) = disc(&["--input", &f, "--measure", "centered"]);
    assert_eq!((c, field(&o, "squared")), (0, "true".to_string()));
}

#[test]
fn polyline_with_jump_convention() {
    // the diagonal in two pieces, then a jump (equal s) to a horizontal segment:
    // s column present; p1, p2 used.
    let f = temp(
        "diag.csv",
        "s,p1,p2\n0,0,0\n0.7,0.5,0.5\n1.4142135623730951,1,1\n",
    );
    let (c, o, e) = disc(&[
        "--input",
        &f,
        "--as",
        "polyline",
        "--measure",
        "star",
        "--threads",
        "2",
    ]);
    assert_eq!(c, 0, "{e}");
    let v: f64 = field(&o, "value").parse().unwrap();
    assert!((v - 0.25).abs() < 1e-15);
    assert_eq!(
        (field(&o, "n"), field(&o, "segments")),
        ("3".into(), "2".into())
    );
    // a jump: rows 2 and 3 have equal s, so (1,1) -> (0, 0.3) is not joined
    let g = temp("jump.csv", "s,p1,p2\n0,0,0\n1,1,1\n1,0,0.3\n2,1,0.3\n");
    let (c, o, _) = disc(&["--input", &g, "--as", "polyline", "--measure", "ergodic"]);
    assert_eq!(
        (c, field(&o, "n"), field(&o, "segments")),
        (0, "4".into(), "2".into())
    );
    let (c, o, _) = disc(&[
        "--input",
        &g,
        "--as",
        "polyline",
        "--measure",
        "extreme",
        "--gap",
        "0.01",
    ]);
    assert_eq!(c, 0);
    let (lo, hi): (f64, f64) = (
        field(&o, "lower").parse().unwrap(),
        field(&o, "upper").parse().unwrap(),
    );
    // 2D curves: the extreme discrepancy is exact too
    assert_eq!(field(&o, "exact"), "true");
    assert!((hi - lo).abs() <= 0.0);
    let want = ldcurves::discrepancy::curve_extreme_exact_2d(
        &{
            let mut p = ldcurves::discrepancy::Polyline::new(2).unwrap();
            p.push(&[0.0, 0.0], &[1.0, 1.0], 0).unwrap();
            p.push(&[0.0, 0.3], &[1.0, 0.3], 2).unwrap();
            p
        },
        &ldcurves::discrepancy::CurveOptions::default(),
    )
    .unwrap();
    assert!((hi - want.upper).abs() < 1e-15, "{hi} vs {want:?}");
}

#[test]
fn reads_ldc_curve_polyline_output() {
    // class A wraps on both axes: the polyline output has jumps (equal s).
    let dir = std::env::temp_dir().join(format!("ldc-disc-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("curve.csv").display().to_string();
    let args = [
        "curve",
        "--class",
        "a",
        "--length",
        "10",
        "--polyline",
        "--out",
        &f,
    ];
    let (c, _, e) = run(&args);
    assert_eq!(c, 0, "{e}");
    let (c, o, e) = disc(&["--input", &f, "--as", "polyline", "--measure", "star"]);
    assert_eq!(c, 0, "{e}");
    let v: f64 = field(&o, "value").parse().unwrap();
    // the same curve built by the library (about 0.046 at L = 10, docs/MATH.md section 2.7)
    let cc = ldcurves::cube::CubeCurve::<2>::class_a(ldcurves::cube::Direction::golden()).unwrap();
    let mut p = ldcurves::discrepancy::Polyline::new(2).unwrap();
    for (i, s) in cc.polyline(10.0).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    let o = ldcurves::discrepancy::CurveOptions {
        par: ldcurves::Par::Seq,
        ..Default::default()
    };
    let want = ldcurves::discrepancy::curve_star_exact_2d(&p, &o)
        .unwrap()
        .upper;
    assert!((v - want).abs() < 1e-9, "{v} vs {want}");
    assert!((v - 0.046).abs() < 0.002);
}

#[test]
fn bad_input_names_file_line_column() {
    let f = temp("bad.csv", "p1,p2\n0.1,0.2\n0.3,1.5\n");
    let (c, o, e) = disc(&["--input", &f, "--measure", "mixture"]);
    assert_eq!(c, 2);
    assert!(o.is_empty());
    assert!(e.contains("bad.csv:3:2") && e.contains("outside"), "{e}");
    let f = temp("nan.csv", "p1,p2\nNaN,0.2\n");
    let (c, _, e) = disc(&["--input", &f, "--measure", "mixture"]);
    assert!(
        c == 2 && e.contains("nan.csv:2:1") && e.contains("non-finite"),
        "{e}"
    );
    let f = temp("ragged.csv", "p1,p2\n0.1,0.2\n0.3\n");
    let (c, _, e) = disc(&["--input", &f, "--measure", "mixture"]);
    assert!(c == 2 && e.contains("ragged.csv:3"), "{e}");
    let f = temp("empty.csv", "");
    let (c, _, e) = disc(&["--input", &f, "--measure", "mixture"]);
    assert!(
        c == 2 && e.contains("empty.csv") && e.contains("empty"),
        "{e}"
    );
    let (c, o, e) = disc(&["--input", "/nonexistent/x.csv", "--measure", "mixture"]);
    assert!(
        c == 2 && o.is_empty() && e.contains("/nonexistent/x.csv"),
        "{e}"
    );
}

#[test]
fn star_points_methods() {
    // the single point (g, g): D* = g, attained by the open box [0,1) x [0,g)
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let f = temp("star.csv", format!("p1,p2\n{g:?},{g:?}\n"));
    let (c, o, e) = disc(&["--input", &f, "--measure", "star"]);
    assert_eq!(c, 0, "{e}");
    assert_eq!(field(&o, "method"), "exact-sweep-2d");
    assert_eq!(field(&o, "exact"), "true");
    let v: f64 = field(&o, "value").parse().unwrap();
    assert!((v - g).abs() < 1e-15);
    assert_eq!(crate::json(&o)["box"]["kind"], "open");
    let (c, o, e) = disc(&[
        "--input",
        &f,
        "--measure",
        "star",
        "--method",
        "bounds",
        "--gap",
        "0.01",
    ]);
    assert_eq!(c, 0, "{e}");
    assert_eq!(field(&o, "method"), "bounds");
    assert_eq!(field(&o, "exact"), "false");
    let lo: f64 = field(&o, "lower").parse().unwrap();
    let up: f64 = field(&o, "upper").parse().unwrap();
    assert!(lo <= g && g <= up && up - lo <= 0.01);
    let (c, o, _) = disc(&["--input", &f, "--measure", "star", "--method", "heuristic"]);
    assert_eq!(c, 0);
    // the heuristic proves no upper bound but the trivial one
    assert!((crate::num(&o, "upper") - 1.0).abs() < 1e-15);
    assert_eq!(field(&o, "exact"), "false");
    // its value is the best box it found (its lower bound, the box's local
    // discrepancy), never more than the exact g (the midpoint of [lower, 1]
    // would be (g + 1) / 2)
    let (v, lo) = (crate::num(&o, "value"), crate::num(&o, "lower"));
    assert_eq!(v.to_bits(), lo.to_bits(), "{o}");
    assert_eq!(crate::json(&o)["box"]["local"].as_f64(), Some(v), "{o}");
    assert!(v <= g + 1e-15, "{o}");
    // the one budget rule (ldc_core::Budget::seconds, as Python's
    // time_budget): 0 stops at the first check, a negative budget is bad input
    let (c, o, e) = disc(&["--input", &f, "--measure", "star", "--budget", "0"]);
    assert!(c == 0 && field(&o, "exact") == "false", "{e}");
    let (lo, up) = (crate::num(&o, "lower"), crate::num(&o, "upper"));
    assert!((0.0..=1.0).contains(&lo) && lo <= up && up <= 1.0, "{o}");
    let (c, o, e) = disc(&["--input", &f, "--measure", "star", "--budget=-1"]);
    assert!(c == 2 && o.is_empty() && e.contains("--budget"), "{e}");
}

/// 1200 seeded random rows in the unit cube of dimension 3.
fn random_rows_3d(name: &str) -> String {
    let mut rng = ChaCha8Rng::seed_from_u64(12345);
    let mut csv = String::from("p1,p2,p3\n");
    for _ in 0..1200 {
        let row: Vec<String> = (0..3)
            .map(|_| format!("{:?}", rng.r#gen::<f64>()))
            .collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    temp(name, &csv)
}

#[test]
fn expired_budget_has_one_shape_for_points_and_polylines() {
    // the same rows as points (star bounds) and as a polyline (star, extreme),
    // to a tiny gap under a 1 ms budget: the same answer shape, exit 0
    let f = random_rows_3d("shape3d.csv");
    let run = |kind: &str, measure: &str| {
        let (c, o, e) = disc(&[
            "--input",
            &f,
            "--as",
            kind,
            "--measure",
            measure,
            "--method",
            "bounds",
            "--gap",
            "1e-9",
            "--budget",
            "0.001",
        ]);
        assert!(c == 0 && e.is_empty(), "{kind} {measure}: {c} {e}");
        crate::json(&o)
    };
    let shape = |v: &serde_json::Value| {
        let m = v.as_object().unwrap();
        assert_eq!(m["exact"], false, "{v}");
        assert_eq!(m["stopped"], "time", "{v}");
        let (lo, up) = (m["lower"].as_f64().unwrap(), m["upper"].as_f64().unwrap());
        assert!(0.0 <= lo && lo <= up && up <= 1.0, "{v}");
        // the keys every bounded result has (points add "box", polylines "segments")
        let mut keys: Vec<&String> = m
            .keys()
            .filter(|k| *k != "box" && *k != "segments")
            .collect();
        keys.sort();
        keys.into_iter().cloned().collect::<Vec<_>>()
    };
    let points = shape(&run("points", "star"));
    assert_eq!(points, shape(&run("polyline", "star")));
    assert_eq!(points, shape(&run("polyline", "extreme")));
    for k in ["lower", "upper", "exact", "stopped", "method", "value"] {
        assert!(points.iter().any(|p| p == k), "{k} in {points:?}");
    }
}

#[test]
fn unbounded_measures_are_refused_up_front_when_over_budget() {
    // the L2 family and ergodic have no bounds to return: an estimate over
    // the budget (0.1 ms: every estimate of 1200 points in 3D is above it)
    // is refused before any work, exit 1, one line, no stdout
    let f = random_rows_3d("refuse3d.csv");
    for measure in ["centered", "l2-star", "wrap-around", "mixture", "ergodic"] {
        let (c, o, e) = disc(&["--input", &f, "--measure", measure, "--budget", "0.0001"]);
        assert_eq!(c, 1, "{measure}: {e}");
        assert!(o.is_empty(), "{measure}: {o}");
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
        for word in ["estimated", "--budget", "--threads", measure] {
            assert!(e.contains(word), "{measure}: {word} in {e}");
        }
        // a generous budget runs it
        let (c, o, e) = disc(&["--input", &f, "--measure", measure, "--budget", "600"]);
        assert_eq!(c, 0, "{measure}: {e}");
        assert_eq!(field(&o, "exact"), "true");
    }
    let (c, o, e) = disc(&[
        "--input",
        &f,
        "--as",
        "polyline",
        "--measure",
        "ergodic",
        "--budget",
        "0.0001",
    ]);
    assert!(c == 1 && o.is_empty() && e.contains("estimated"), "{c} {e}");
}

#[test]
fn polyline_time_budget() {
    // a long 3D polyline (1200 seeded random vertices) to a tiny gap under a
    // 1 ms budget: the bounds reached, not exact, exit 0, for both measures
    let mut rng = ChaCha8Rng::seed_from_u64(12345);
    let mut csv = String::from("p1,p2,p3\n");
    for _ in 0..1200 {
        let row: Vec<String> = (0..3)
            .map(|_| format!("{:?}", rng.r#gen::<f64>()))
            .collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    let f = temp("long3d.csv", &csv);
    for measure in ["star", "extreme"] {
        let (c, o, e) = disc(&[
            "--input",
            &f,
            "--as",
            "polyline",
            "--measure",
            measure,
            "--gap",
            "1e-9",
            "--budget",
            "0.001",
        ]);
        assert_eq!(c, 0, "{measure}: {e}");
        assert_eq!(field(&o, "exact"), "false");
        assert_eq!(field(&o, "stopped"), "time");
        let lo: f64 = field(&o, "lower").parse().unwrap();
        let up: f64 = field(&o, "upper").parse().unwrap();
        assert!((0.0..=1.0).contains(&lo) && lo <= up && up <= 1.0, "{o}");
    }
    let (c, o, e) = disc(&[
        "--input",
        &f,
        "--as",
        "polyline",
        "--measure",
        "star",
        "--budget",
        "0",
    ]);
    // the one budget rule (ldc_core::Budget::seconds): 0 stops at once
    assert!(c == 0 && field(&o, "exact") == "false", "{e}");
    assert_eq!(field(&o, "stopped"), "time");
    let (c, o, e) = disc(&["--input", &f, "--measure", "star", "--budget=nan"]);
    assert!(c == 2 && o.is_empty() && e.contains("--budget"), "{e}");
}

/// `--measure dispersion`: the closed forms (one point at the centre of the
/// square: sqrt(2)/2, of the cube: bounds around sqrt(3)/2), the point
/// printed at that distance, bad input refused.
#[test]
fn dispersion_of_points() {
    let f = temp("disp2.csv", "x,y\n0.5,0.5\n");
    let (c, o, e) = disc(&["--input", &f, "--measure", "dispersion"]);
    assert_eq!(c, 0, "{e}");
    assert_eq!(field(&o, "method"), "voronoi-2d");
    assert_eq!(field(&o, "exact"), "true");
    assert!(
        (crate::num(&o, "value") - 0.5f64.sqrt()).abs() < 1e-15,
        "{o}"
    );
    let pt = crate::json(&o)["point"].clone();
    let (a, b) = (pt[0].as_f64().unwrap(), pt[1].as_f64().unwrap());
    assert!((((a - 0.5).powi(2) + (b - 0.5).powi(2)).sqrt() - 0.5f64.sqrt()).abs() < 1e-15);
    let f3 = temp("disp3.csv", "0.5,0.5,0.5\n");
    let (c, o, e) = disc(&["--input", &f3, "--measure", "dispersion", "--gap", "1e-3"]);
    assert_eq!(c, 0, "{e}");
    let (lo, up) = (crate::num(&o, "lower"), crate::num(&o, "upper"));
    let want = 3f64.sqrt() / 2.0;
    assert!(
        lo <= want + 1e-15 && want <= up + 1e-15 && up - lo <= 1e-3,
        "{o}"
    );
    assert_eq!(field(&o, "method"), "bounds");
    let (c, o, e) = disc(&["--input", &f3, "--measure", "dispersion", "--gap", "0"]);
    assert!(c == 2 && o.is_empty() && e.contains("--gap"), "{e}");
    let line = temp("disp_line.csv", "0.1,0.1\n0.9,0.9\n");
    let (c, o, e) = disc(&[
        "--input",
        &line,
        "--measure",
        "dispersion",
        "--as",
        "polyline",
    ]);
    assert!(c == 2 && o.is_empty() && e.contains("point sets"), "{e}");
}
