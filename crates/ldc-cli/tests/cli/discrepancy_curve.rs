//! `ldc discrepancy` on curves end to end: `ldc curve --polyline` output fed
//! back, exact 2D star and extreme values against the library.

use ldcurves::discrepancy::{curve_extreme_exact_2d, curve_star_exact_2d, CurveOptions, Polyline};
use ldcurves::prelude::*;

use crate::{field, run, temp};

#[test]
fn extreme_and_star_of_a_2d_curve_are_exact() {
    let (code, csv, err) = run(&["curve", "--class", "a", "--length", "8", "--polyline"]);
    assert_eq!(code, 0, "{err}");
    let f = temp("golden8.csv", &csv);
    // the same polyline, built by the library
    let c = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let mut p = Polyline::new(2).unwrap();
    for (i, s) in c.polyline(8.0).unwrap().enumerate() {
        p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
    }
    let o = CurveOptions {
        par: Par::Seq,
        ..CurveOptions::default()
    };
    let star = curve_star_exact_2d(&p, &o).unwrap().upper;
    let ext = curve_extreme_exact_2d(&p, &o).unwrap();
    assert!(ext.exact && ext.upper >= star - 1e-15);
    for (measure, want) in [("star", star), ("extreme", ext.upper)] {
        let (code, out, err) = run(&[
            "discrepancy",
            "--input",
            &f,
            "--as",
            "polyline",
            "--measure",
            measure,
            "--threads",
            "2",
            "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(field(&out, "exact"), "true", "{out}");
        assert_eq!(field(&out, "measure"), measure);
        let v: f64 = field(&out, "value").parse().unwrap();
        let (lo, hi): (f64, f64) = (
            field(&out, "lower").parse().unwrap(),
            field(&out, "upper").parse().unwrap(),
        );
        assert!(
            (v - want).abs() < 1e-15 && lo == v && hi == v,
            "{measure}: {out} vs {want}"
        );
        assert_eq!(field(&out, "segments"), p.segments().to_string());
        assert_eq!(field(&out, "n"), (csv.lines().count() - 1).to_string());
    }
}

#[test]
fn extreme_of_a_segment_in_a_face_is_one() {
    // a horizontal segment: the thin box around it has l = L and volume -> 0
    let f = temp("face.csv", "p1,p2\n0,1\n0.5,1\n");
    let (code, out, err) = run(&[
        "discrepancy",
        "--input",
        &f,
        "--as",
        "polyline",
        "--measure",
        "extreme",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(field(&out, "exact"), "true");
    let v: f64 = field(&out, "value").parse().unwrap();
    assert!((v - 1.0).abs() < 1e-14, "{out}");
}

#[test]
fn certified_3d_curve_meets_the_gap() {
    let (code, csv, err) = run(&[
        "curve",
        "--space",
        "cube:d=3",
        "--class",
        "a",
        "--length",
        "6",
        "--polyline",
    ]);
    assert_eq!(code, 0, "{err}");
    let f = temp("golden3d.csv", &csv);
    let (code, out, err) = run(&[
        "discrepancy",
        "--input",
        &f,
        "--as",
        "polyline",
        "--measure",
        "star",
        "--gap",
        "1e-4",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(field(&out, "exact"), "false");
    let (lo, hi): (f64, f64) = (
        field(&out, "lower").parse().unwrap(),
        field(&out, "upper").parse().unwrap(),
    );
    assert!(lo <= hi && hi - lo <= 1e-4, "{out}");
}
