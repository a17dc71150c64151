//! `ldc curve` end to end (in-process, through the same entry point as the binary).

use ldcurves::prelude::*;

use crate::{ok, parse_csv, run};

#[test]
fn step_rows_match_the_library() {
    let (code, out, err) = run(&[
        "curve", "--space", "cube:d=3", "--class", "b", "--length", "10", "--step", "0.5",
    ]);
    assert_eq!(code, 0, "{err}");
    let (h, rows) = parse_csv(&out);
    assert_eq!(h, ["s", "p1", "p2", "p3", "x1", "x2", "x3"]);
    assert_eq!(rows.len(), 21);
    let c = CubeCurve::<3>::class_b(Direction::golden()).unwrap();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r[0], k as f64 * 0.5);
        let p = c.position(r[0]);
        for i in 0..3 {
            // Round-trip formatting: the printed value parses back to the same f64 sample.
            assert!((r[1 + i] - p[i]).abs() < 1e-13);
            assert_eq!(r[1 + i], r[4 + i]);
        }
    }
}

#[test]
fn polyline_rows_mark_jumps_with_equal_s() {
    let (code, out, _) = run(&["curve", "--class", "a", "--length", "20", "--polyline"]);
    assert_eq!(code, 0);
    let (_, rows) = parse_csv(&out);
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows.last().unwrap()[0], 20.0);
    let mut jumps = 0;
    let mut len = 0.0;
    for w in rows.windows(2) {
        if w[0][0] == w[1][0] {
            // Exit on one wall, re-entry on the opposite one.
            jumps += 1;
            let moved: Vec<usize> = (1..3).filter(|&i| w[0][i] != w[1][i]).collect();
            assert_eq!(moved.len(), 1);
            assert_eq!((w[0][moved[0]] - w[1][moved[0]]).abs(), 1.0);
        } else {
            let chord = ((w[1][1] - w[0][1]).powi(2) + (w[1][2] - w[0][2]).powi(2)).sqrt();
            assert!((chord - (w[1][0] - w[0][0])).abs() < 1e-9);
            len += chord;
        }
    }
    assert!(jumps > 10);
    assert!((len - 20.0).abs() < 1e-9);
    // Class C never jumps.
    let (_, out) = (
        0,
        run(&["curve", "--class", "c", "--length", "20", "--polyline"]).1,
    );
    let (_, rows) = parse_csv(&out);
    assert!(rows.windows(2).all(|w| w[0][0] < w[1][0]));
}

#[test]
fn samples_include_both_ends_and_json_is_valid_shape() {
    let (code, out, _) = run(&[
        "curve",
        "--length",
        "2",
        "--samples",
        "5",
        "--rules",
        "reflect,wrap",
        "--alpha",
        "0.3,-0.7",
        "--start",
        "0.5,0.5",
    ]);
    assert_eq!(code, 0);
    let (_, rows) = parse_csv(&out);
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[0][1..3], [0.5, 0.5]);
    assert_eq!(rows[4][0], 2.0);
    let (code, out, _) = run(&[
        "curve",
        "--length",
        "1",
        "--samples",
        "3",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let j = crate::json(&out);
    assert_eq!(
        j["columns"],
        serde_json::json!(["s", "p1", "p2", "x1", "x2"])
    );
    assert_eq!(j["n_rows"], 3);
    assert_eq!(j["rows"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_arguments_exit_2_with_one_line_and_no_stdout() {
    for args in [
        vec!["curve", "--length", "1"],
        vec!["curve", "--length", "1", "--step", "0"],
        vec!["curve", "--length", "-1", "--step", "0.1"],
        vec!["curve", "--length", "1", "--step", "0.1", "--alpha", "1,0"],
        vec![
            "curve", "--length", "1", "--step", "0.1", "--alpha", "1,2,3",
        ],
        vec![
            "curve", "--length", "1", "--step", "0.1", "--alpha", "1,nan",
        ],
        vec![
            "curve", "--length", "1", "--step", "0.1", "--start", "0.5,2",
        ],
        vec![
            "curve",
            "--length",
            "1",
            "--step",
            "0.1",
            "--rules",
            "wrap,bounce",
        ],
        vec![
            "curve", "--length", "1", "--step", "0.1", "--space", "cube:d=0",
        ],
        vec![
            "curve", "--length", "1", "--step", "0.1", "--space", "cube:e=2",
        ],
        vec![
            "curve", "--length", "1", "--step", "0.1", "--class", "b", "--space", "cube:d=1",
        ],
        vec!["curve", "--length", "1", "--samples", "1"],
        vec!["curve", "--length", "1", "--step", "0.1", "--polyline"],
        vec![
            "curve",
            "--length",
            "1",
            "--step",
            "0.1",
            "--class",
            "a",
            "--rules",
            "wrap,wrap",
        ],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?} wrote to stdout");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.len() > 20, "{args:?}: {err}");
    }
}

#[test]
fn high_dimensions_dispatch() {
    let (code, out, _) = run(&[
        "curve",
        "--space",
        "cube:d=12",
        "--direction",
        "sqrt-primes",
        "--length",
        "5",
        "--step",
        "1",
    ]);
    assert_eq!(code, 0);
    let (h, rows) = parse_csv(&out);
    assert_eq!(h.len(), 1 + 24);
    assert_eq!(rows.len(), 6);
    assert!(rows
        .iter()
        .all(|r| r[1..].iter().all(|v| (0.0..=1.0).contains(v))));
}

/// The torus's first sample (curve parameter 0), with a step longer than
/// the curve: the folded table's inverse at 0 came out a few ulps below 0
/// and the command exited 2 after writing its header (found by the fuzzer).
#[test]
fn torus_first_sample_with_a_step_beyond_the_length() {
    let out = ok(&[
        "curve",
        "--space",
        "torus",
        "--direction",
        "sqrt-primes",
        "--start",
        "0.25,0.001",
        "--length",
        "1.651062909588538",
        "--step",
        "2.1135023414315635",
        "--quiet",
    ]);
    let (_, rows) = parse_csv(&out);
    assert_eq!(rows.len(), 1, "{out}");
    assert!(rows[0][0] == 0.0 && rows[0][1] == 0.25, "{out}");
}
