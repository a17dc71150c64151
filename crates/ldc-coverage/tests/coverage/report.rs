//! The report: its JSON shape, its independence of the thread count, its
//! errors, budget and refinement, and the ergodic metric it quotes.
#![allow(clippy::unwrap_used)]

use ldc_core::{Budget, Par, Stop};
use ldc_coverage::*;
use ldc_discrepancy::{ergodic_polyline, ErgodicParams, PointSet, Polyline};

fn walk(length: f64) -> Path {
    let o = BaselineOptions {
        radius: 0.05,
        length,
        seed: 2,
        ..Default::default()
    };
    baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).unwrap()
}

fn opts(r: f64) -> CoverageOptions {
    CoverageOptions {
        radius: r,
        taus: vec![0.5, 0.1],
        ..Default::default()
    }
}

#[test]
fn json_has_exactly_the_documented_keys() {
    let rep = coverage(&walk(10.0), &Domain::UnitSquare, &opts(0.05)).unwrap();
    let v = serde_json::to_value(&rep).unwrap();
    let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        [
            "area",
            "cover_length",
            "coverage",
            "ergodic",
            "expected_detection_length",
            "length",
            "radius",
            "turning_angle",
            "turns",
            "uncovered"
        ]
    );
    assert!(v["cover_length"].is_null());
    let c = &v["coverage"][0];
    let mut ck: Vec<&str> = c.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    ck.sort_unstable();
    assert_eq!(ck, ["fraction", "length", "share_error", "tau"]);
    assert!(c["share_error"].is_null(), "none on the square");
    // in the order given, with L = tau |Omega| / (2 r)
    assert!((c["tau"].as_f64().unwrap() - 0.5).abs() < 1e-15);
    assert!((c["length"].as_f64().unwrap() - 5.0).abs() < 1e-12);
    assert!(v["coverage"][1]["fraction"].as_f64().unwrap() < c["fraction"].as_f64().unwrap());
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let path = walk(20.0);
    let run = |par: Par| {
        let o = CoverageOptions { par, ..opts(0.03) };
        coverage(&path, &Domain::UnitSquare, &o).unwrap()
    };
    let seq = run(Par::Seq);
    for n in [2, 3] {
        assert_eq!(seq, run(Par::threads_n(n)), "{n} threads");
    }
    // another seed moves the estimates a little, within their bounds
    let other = coverage(
        &path,
        &Domain::UnitSquare,
        &CoverageOptions {
            seed: 7,
            ..opts(0.03)
        },
    )
    .unwrap();
    assert_ne!(seq.coverage, other.coverage);
    for ((a, b), e) in seq
        .coverage
        .iter()
        .zip(&other.coverage)
        .zip(&seq.accuracy.coverage)
    {
        assert!((a.fraction - b.fraction).abs() <= 2.0 * e.error);
    }
}

#[test]
fn ergodic_is_ldc_discrepancy_s_number_for_the_truncated_path() {
    let path = walk(12.0);
    let o = CoverageOptions {
        length: Some(7.25),
        modes: 7,
        taus: vec![0.1],
        ..opts(0.05)
    };
    let rep = coverage(&path, &Domain::UnitSquare, &o).unwrap();
    assert!((rep.length - 7.25).abs() < 1e-15);
    // the rows up to 7.25, the last one cut there, built independently
    let (s, x) = (path.s(), path.points());
    let k = s.iter().position(|&v| v > 7.25).unwrap();
    let f = (7.25 - s[k - 1]) / (s[k] - s[k - 1]);
    let mut v: Vec<f64> = x[..k].iter().flat_map(|p| [p[0], p[1]]).collect();
    v.extend([
        x[k - 1][0] + f * (x[k][0] - x[k - 1][0]),
        x[k - 1][1] + f * (x[k][1] - x[k - 1][1]),
    ]);
    let poly = Polyline::from_vertices(&PointSet::new(v, 2).unwrap()).unwrap();
    let phi2 = ergodic_polyline(&poly, ErgodicParams { modes: 7 }, Par::Seq).unwrap();
    let got = rep.ergodic.unwrap();
    assert!((got - phi2).abs() <= 1e-12 * phi2, "{got} vs {phi2}");
}

#[test]
fn typed_errors() {
    let path = walk(5.0);
    let d = Domain::UnitSquare;
    let bad = |o: CoverageOptions| coverage(&path, &d, &o).unwrap_err();
    for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            bad(CoverageOptions {
                radius: r,
                ..opts(0.05)
            }),
            CoverageError::InvalidOption { name: "radius", .. }
        ));
    }
    match bad(CoverageOptions {
        taus: vec![0.6],
        ..opts(0.05)
    }) {
        CoverageError::TauBeyondEnd { max_tau, .. } => assert!((max_tau - 0.5).abs() < 1e-12),
        e => panic!("{e}"),
    }
    assert!(matches!(
        bad(CoverageOptions {
            taus: vec![f64::NAN],
            ..opts(0.05)
        }),
        CoverageError::InvalidOption { name: "tau", .. }
    ));
    assert!(matches!(
        bad(CoverageOptions {
            length: Some(6.0),
            ..opts(0.05)
        }),
        CoverageError::Path(PathError::BeyondEnd { .. })
    ));
    assert!(matches!(
        bad(CoverageOptions {
            modes: 0,
            ..opts(0.05)
        }),
        CoverageError::Ergodic(_)
    ));
    assert!(matches!(
        bad(CoverageOptions {
            radius: 1e-7,
            taus: vec![],
            ..opts(0.05)
        }),
        CoverageError::TooManyPixels { .. }
    ));
    // a work budget stops the first pass
    match bad(CoverageOptions {
        budget: Budget::work(10),
        ..opts(0.05)
    }) {
        CoverageError::Budget {
            stop: Stop::Work,
            done,
            total,
        } => assert!(done < total),
        e => panic!("{e}"),
    }
    let shifted = Domain::Rect(Rect::new([0.5, 0.0], [1.5, 1.0]).unwrap());
    assert!(matches!(
        coverage(&path, &shifted, &opts(0.05)).unwrap_err(),
        CoverageError::Path(PathError::Outside { column: 1, .. })
    ));
}

#[test]
fn refinement_meets_a_tighter_target() {
    // A fragmented footprint (a long walk with a small radius): 2e-4 needs
    // finer pixels than the default target.
    let path = walk(60.0);
    let o = CoverageOptions {
        taus: vec![0.3, 0.6],
        ..opts(0.005)
    };
    let coarse = coverage(&path, &Domain::UnitSquare, &o).unwrap();
    assert!(coarse.accuracy.met, "{:?}", coarse.accuracy);
    let fine = coverage(
        &path,
        &Domain::UnitSquare,
        &CoverageOptions {
            accuracy: 2e-4,
            ..o.clone()
        },
    )
    .unwrap();
    let a = &fine.accuracy;
    assert!(
        a.passes > 1 && a.pixel[0] < coarse.accuracy.pixel[0],
        "{a:?}"
    );
    assert!(a.met && a.coverage.iter().all(|b| b.error <= 2e-4), "{a:?}");
    for (c, f) in coarse.coverage.iter().zip(&fine.coverage) {
        assert!((c.fraction - f.fraction).abs() <= 1e-3 + 2e-4);
    }
    // a given pixel is used as is
    let fixed = coverage(
        &path,
        &Domain::UnitSquare,
        &CoverageOptions {
            accuracy: 1e-9,
            pixel: Some(0.004),
            ..o
        },
    )
    .unwrap();
    assert_eq!(fixed.accuracy.passes, 1);
    assert!(!fixed.accuracy.met);
}
