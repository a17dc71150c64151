//! `ldc fairness`, `ldc spaces` and `ldc curve --space` on every space.

use crate::{num as field, run};

#[test]
fn fairness_json_matches_the_reference_values() {
    let (code, out, err) = run(&[
        "fairness",
        "--space",
        "torus:a=2,b=1",
        "--alpha",
        "1,0.6180339887498949",
        "--grid",
        "4",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!((field(&out, "q") - 0.2762017631668548).abs() < 1e-12);
    assert!((field(&out, "max_feasible_ratio") - 1.3476623123626543).abs() < 1e-9);
    assert_eq!(field(&out, "axis"), 1.0);
    assert!(field(&out, "residual") < 1e-9);
    assert!(field(&out, "naive_q_ratio") > 1.1);
    let h = crate::json(&out)["h"].clone();
    assert_eq!(h[0], serde_json::json!([0.0, 0.0]));
    assert_eq!(h[4], serde_json::json!([1.0, 1.0]));
    assert!(
        (h[1][1].as_f64().unwrap() - 0.23896911401312268).abs() < 1e-12,
        "{out}"
    );
    // Annulus reference and eq. 27 exactly as given.
    let (code, out, _) = run(&[
        "fairness", "--space", "annulus", "--alpha", "0.3,0.1", "--grid", "2",
    ]);
    assert_eq!(code, 0);
    assert!((field(&out, "q") - 3.5190552962061807).abs() < 1e-11);
    assert_eq!(field(&out, "axis"), 0.0);
}

#[test]
fn fairness_rejects_infeasible_and_bad_input() {
    let (code, out, err) = run(&["fairness", "--space", "torus", "--alpha", "1,1.5"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(err.contains("max feasible 1.347662"), "{err}");
    assert_eq!(err.lines().count(), 1);
    for bad in [
        &["fairness", "--space", "torus", "--alpha", "1,0"][..],
        &["fairness", "--space", "torus", "--alpha", "1"],
        &["fairness", "--space", "torus:a=1,b=2"],
        &["fairness", "--space", "torus:c=1"],
        &["fairness", "--space", "klein"],
        &["fairness", "--space", "cube-surface"],
        &["fairness", "--space", "torus", "--grid", "0"],
        &["fairness", "--space", "torus", "--format", "csv"],
    ] {
        let (code, out, err) = run(bad);
        assert_eq!(code, 2, "{bad:?}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

#[test]
fn spaces_lists_every_space() {
    let (code, out, _) = run(&["spaces"]);
    assert_eq!(code, 0);
    for name in [
        "cube:d=2",
        "annulus:r0=1,r1=2",
        "torus:a=2,b=1",
        "sphere-zone:v0=0.2,v1=0.8",
        "cube-surface",
        "so3-zone:b0=0.3,b1=2.8",
        "arm2:l1=1,l2=0.7,t0=0.3,t1=2.8",
        "arm3:l1=1,l2=0.8,l3=0.6,m1=1,m2=0.7,m3=0.4",
        "terrain:amp=0.05",
        "metric depends on: p2, p3",
        "metric depends on: p1, p2",
    ] {
        assert!(out.contains(name), "{name} missing");
    }
    let (code, out, _) = run(&["spaces", "--json"]);
    assert_eq!(code, 0);
    let list = crate::json(&out);
    assert!(
        list.as_array().unwrap().iter().any(|s| s["name"] == "arm2"),
        "{out}"
    );
    let arm3 = list
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "arm3")
        .unwrap();
    assert_eq!(arm3["depends"], serde_json::json!(["p2", "p3"]), "{out}");
}

// The one-coordinate solver asked for on the spaces whose metrics depend on
// several coordinates: a one-line usage error that says why and what
// applies instead; names in any case.
#[test]
fn several_coordinates_are_a_typed_usage_error() {
    for args in [
        &[
            "curve",
            "--space",
            "arm3",
            "--length",
            "5",
            "--step",
            "1",
            "--solver",
            "one-coordinate",
        ][..],
        &[
            "curve",
            "--space",
            "terrain",
            "--length",
            "5",
            "--step",
            "1",
            "--solver",
            "one-coordinate",
        ],
        &[
            "fairness",
            "--space",
            "Terrain:amp=0.1",
            "--solver",
            "one-coordinate",
        ],
        &["fairness", "--space", "arm3", "--solver", "one-coordinate"],
    ] {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains("several coordinates") && err.contains("7.1"),
            "{err}"
        );
    }
    let (code, out, err) = run(&[
        "curve",
        "--space",
        "TORUS:A=3",
        "--length",
        "2",
        "--step",
        "1",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 4);
}

#[test]
fn curve_runs_on_every_space_with_its_default_direction() {
    for (space, d, m) in [
        ("annulus", 2, 2),
        ("torus", 2, 3),
        ("sphere-zone", 2, 3),
        ("so3-zone", 3, 9),
        ("arm2", 2, 2),
    ] {
        for naive in [false, true] {
            let mut args = vec!["curve", "--space", space, "--length", "10", "--step", "0.5"];
            if naive {
                args.push("--naive");
            }
            let (code, out, err) = run(&args);
            assert_eq!(code, 0, "{space}: {err}");
            let mut lines = out.lines();
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            assert_eq!(header.len(), 1 + d + m);
            assert_eq!(header[d], format!("p{d}"));
            assert_eq!(header[d + m], format!("x{m}"));
            let rows: Vec<Vec<f64>> = lines
                .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
                .collect();
            assert_eq!(rows.len(), 21);
            for (k, r) in rows.iter().enumerate() {
                assert_eq!(r[0], k as f64 * 0.5);
                assert!(
                    r[1..=d].iter().all(|p| (0.0..=1.0).contains(p)),
                    "{space}: {r:?}"
                );
            }
            // Consecutive points 0.5 apart in Riemannian length are at most
            // 0.5 apart in the embedding (chord <= arc; so3's matrix norm
            // is sqrt(2) times the bi-invariant length).
            let lim = if space == "so3-zone" {
                0.5 * 2f64.sqrt()
            } else {
                0.5
            };
            for w in rows.windows(2) {
                let chord: f64 = (0..m)
                    .map(|i| (w[1][1 + d + i] - w[0][1 + d + i]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(chord <= lim * (1.0 + 1e-9), "{space}: chord {chord}");
            }
        }
    }
}

#[test]
fn cube_surface_has_a_face_column() {
    let (code, out, err) = run(&[
        "curve",
        "--space",
        "cube-surface",
        "--length",
        "30",
        "--samples",
        "301",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(lines.next().unwrap(), "s,p1,p2,x1,x2,x3,face");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 301);
    for r in &rows {
        let face = r[6] as usize;
        assert!(face < 6);
        // The point lies on the face it names.
        assert_eq!(r[3 + face / 2], (face % 2) as f64);
    }
    let faces: std::collections::BTreeSet<usize> = rows.iter().map(|r| r[6] as usize).collect();
    assert_eq!(faces.len(), 6);
}

#[test]
fn curve_rejects_what_a_space_does_not_support() {
    for bad in [
        &["curve", "--space", "torus", "--length", "5", "--polyline"][..],
        &[
            "curve", "--space", "torus", "--class", "c", "--length", "5", "--step", "1",
        ],
        &[
            "curve", "--space", "torus", "--alpha", "1,1.5", "--length", "5", "--step", "1",
        ],
        &[
            "curve",
            "--space",
            "torus",
            "--alpha",
            "1,0.5,0.2",
            "--length",
            "5",
            "--step",
            "1",
        ],
        &[
            "curve", "--space", "torus", "--start", "0.5,1.5", "--length", "5", "--step", "1",
        ],
        &["curve", "--space", "klein", "--length", "5", "--step", "1"],
    ] {
        let (code, out, err) = run(bad);
        assert_eq!(code, 2, "{bad:?}: {err}");
        assert!(out.is_empty(), "{bad:?}");
        assert_eq!(err.lines().count(), 1);
    }
}
