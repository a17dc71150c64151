//! `ldc coverage` and `ldc baseline` end to end, against references
//! computed here: a boustrophedon written in this file, whose coverage in
//! the middle of a pass has a closed form, and a Monte-Carlo first-hit
//! computation with exact point-segment distances.

use crate::{json, ok, parse_csv, refused, temp};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::Value;
use std::f64::consts::PI;

/// Rows `(s, x, y)` as a file in the curve contract `s,p1,p2,x1,x2`.
fn curve_file(name: &str, rows: &[(f64, [f64; 2])]) -> String {
    let mut text = String::from("s,p1,p2,x1,x2\n");
    for (s, p) in rows {
        text += &format!("{s:?},{:?},{:?},{:?},{:?}\n", p[0], p[1], p[0], p[1]);
    }
    temp(name, text)
}

/// The vertices of a polyline with their cumulative chord length.
fn with_s(points: &[[f64; 2]]) -> Vec<(f64, [f64; 2])> {
    let mut s = 0.0;
    let mut out = vec![];
    for (k, &p) in points.iter().enumerate() {
        if k > 0 {
            let q = points[k - 1];
            s += (p[0] - q[0]).hypot(p[1] - q[1]);
        }
        out.push((s, p));
    }
    out
}

/// A boustrophedon of the unit square written here: `n = 1 / (2R)` passes
/// at heights `R, 3R, ...`, from wall to wall, joined along the walls.
fn lawnmower(r: f64) -> Vec<[f64; 2]> {
    let n = (0.5 / r).round() as usize;
    let mut v = vec![];
    for i in 0..n {
        let y = (2 * i + 1) as f64 * r;
        let (a, b) = if i % 2 == 0 { (0.0, 1.0) } else { (1.0, 0.0) };
        v.push([a, y]);
        v.push([b, y]);
    }
    v
}

/// Arc length at which a sensor of radius `r` moving along the rows first
/// sees `q` (`None`: never), with exact point-segment distances; a
/// repeated `s` is a jump (no segment).
fn first_hit(rows: &[(f64, [f64; 2])], q: [f64; 2], r: f64) -> Option<f64> {
    let mut arc = 0.0;
    for w in rows.windows(2) {
        let ((s0, a), (s1, b)) = (w[0], w[1]);
        if s1 <= s0 {
            continue;
        }
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let u = [(b[0] - a[0]) / len, (b[1] - a[1]) / len];
        let d = [q[0] - a[0], q[1] - a[1]];
        let t0 = d[0] * u[0] + d[1] * u[1];
        let h2 = r * r - (d[0] * d[0] + d[1] * d[1] - t0 * t0);
        if h2 >= 0.0 {
            let (lo, hi) = (t0 - h2.sqrt(), t0 + h2.sqrt());
            if hi >= 0.0 && lo <= len {
                return Some(arc + lo.max(0.0));
            }
        }
        arc += len;
    }
    None
}

/// Monte-Carlo `E[min(T, L)]` over `n` uniform targets (mean, standard error).
fn mc_detection(rows: &[(f64, [f64; 2])], r: f64, n: usize) -> (f64, f64) {
    let l: f64 = rows
        .windows(2)
        .filter(|w| w[1].0 > w[0].0)
        .map(|w| (w[1].1[0] - w[0].1[0]).hypot(w[1].1[1] - w[0].1[1]))
        .sum();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let t: Vec<f64> = (0..n)
        .map(|_| {
            let q = [rng.r#gen::<f64>(), rng.r#gen::<f64>()];
            first_hit(rows, q, r).unwrap_or(l)
        })
        .collect();
    let mean = t.iter().sum::<f64>() / n as f64;
    let var = t.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, (var / n as f64).sqrt())
}

fn coverage_json(args: &[&str]) -> Value {
    json(&ok(&[&["coverage"][..], args].concat()))
}

fn fractions(rep: &Value) -> Vec<f64> {
    rep["coverage"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["fraction"].as_f64().unwrap())
        .collect()
}

#[test]
fn boustrophedon_written_here_against_closed_forms() {
    let r = 0.05;
    let rows = with_s(&lawnmower(r));
    let file = curve_file("cov-lawnmower.csv", &rows);
    // in the middle of pass i, X along it: the i bands below, the swept
    // part of this one and the half disc ahead (the turns lie on the walls)
    let cases: Vec<(f64, f64)> = [(0, 0.3), (1, 0.5), (4, 0.2), (9, 0.8)]
        .iter()
        .map(|&(i, x)| {
            let l = i as f64 * (1.0 + 2.0 * r) + x;
            (
                2.0 * r * l,
                2.0 * r * i as f64 + 2.0 * r * x + PI * r * r / 2.0,
            )
        })
        .collect();
    let taus: Vec<String> = cases.iter().map(|c| format!("{:?}", c.0)).collect();
    let rep = coverage_json(&[
        "--input",
        &file,
        "--radius",
        "0.05",
        "--tau",
        &taus.join(","),
    ]);
    for (got, (tau, want)) in fractions(&rep).iter().zip(&cases) {
        assert!((got - want).abs() < 2e-3, "tau {tau}: {got} vs {want}");
    }
    let total = 10.0 + 9.0 * 2.0 * r;
    assert!((rep["length"].as_f64().unwrap() - total).abs() < 1e-12);
    assert!((rep["area"].as_f64().unwrap() - 1.0).abs() < 1e-15);
    // the top corner of the last pass is seen at its very end
    let t_cov = rep["cover_length"].as_f64().unwrap();
    assert!((t_cov - total).abs() < 0.01, "{t_cov}");
    assert!(rep["uncovered"].as_f64().unwrap() < 1e-3);
    // two right angles per step up
    assert_eq!(rep["turns"], serde_json::json!(18));
    assert!((rep["turning_angle"].as_f64().unwrap() - 9.0 * PI).abs() < 1e-9);
    let (mc, se) = mc_detection(&rows, r, 20_000);
    let e = rep["expected_detection_length"].as_f64().unwrap();
    assert!(
        (e - mc).abs() < 5.0 * se + 1e-3 * total,
        "{e} vs {mc} +- {se}"
    );
    assert!(rep["ergodic"].as_f64().unwrap() > 0.0);
}

#[test]
fn golden_billiard_against_monte_carlo() {
    // class C reflects at the walls (the default); class A wraps, with jumps
    for class in ["c", "a"] {
        golden_curve_against_monte_carlo(class);
    }
}

fn golden_curve_against_monte_carlo(class: &str) {
    let csv = ok(&["curve", "--class", class, "--length", "20", "--polyline"]);
    let (h, data) = parse_csv(&csv);
    assert_eq!(h, ["s", "p1", "p2", "x1", "x2"]);
    let rows: Vec<(f64, [f64; 2])> = data.iter().map(|r| (r[0], [r[1], r[2]])).collect();
    let file = temp(&format!("cov-billiard-{class}.csv"), &csv);
    let r = 0.02;
    let rep = coverage_json(&["--input", &file, "--radius", "0.02", "--tau", "0.2,0.8"]);
    let (mc, se) = mc_detection(&rows, r, 20_000);
    let e = rep["expected_detection_length"].as_f64().unwrap();
    assert!((e - mc).abs() < 5.0 * se + 0.02, "{e} vs {mc} +- {se}");
    // tau = 0.8 < 1: not covered yet, and a fraction no exhaustive search beats
    let f = fractions(&rep);
    assert!(f[0] < f[1] && f[1] <= 0.8 + 1e-3, "{f:?}");
    assert_eq!(rep["cover_length"], Value::Null);
    // the Monte-Carlo fraction seen within L/2 = 10 (tau = 0.4)
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let n = 20_000;
    let seen = (0..n)
        .filter(|_| {
            let q = [rng.r#gen::<f64>(), rng.r#gen::<f64>()];
            first_hit(&rows, q, r).is_some_and(|t| t <= 10.0)
        })
        .count() as f64
        / n as f64;
    let half = coverage_json(&["--input", &file, "--radius", "0.02", "--tau", "0.4"]);
    let p = fractions(&half)[0];
    assert!(
        (p - seen).abs() < 5.0 * (seen * (1.0 - seen) / n as f64).sqrt() + 1e-3,
        "{p} vs {seen}"
    );
}

#[test]
fn length_truncates_and_jumps_join_nothing() {
    let r = 0.05;
    let rows = with_s(&lawnmower(r));
    let file = curve_file("cov-lawnmower-trunc.csv", &rows);
    let full = coverage_json(&["--input", &file, "--radius", "0.05", "--tau", "0.3"]);
    let cut = coverage_json(&[
        "--input", &file, "--radius", "0.05", "--tau", "0.3", "--length", "5",
    ]);
    assert!((cut["length"].as_f64().unwrap() - 5.0).abs() < 1e-12);
    assert_eq!(fractions(&full), fractions(&cut));
    assert_eq!(cut["cover_length"], Value::Null);
    // P(5) = 2R 4 + 2R (5 - 4.4) + pi R^2 / 2 in pass 4
    let p5 = 0.4 + 0.1 * 0.6 + PI * r * r / 2.0;
    assert!((cut["uncovered"].as_f64().unwrap() - (1.0 - p5)).abs() < 2e-3);
    // two passes joined by a jump cover two bands, nothing between them
    let jump = curve_file(
        "cov-jump.csv",
        &[
            (0.0, [0.0, 0.25]),
            (1.0, [1.0, 0.25]),
            (1.0, [0.0, 0.75]),
            (2.0, [1.0, 0.75]),
        ],
    );
    let rep = coverage_json(&["--input", &jump, "--radius", "0.05", "--tau", "0.2"]);
    assert!((rep["length"].as_f64().unwrap() - 2.0).abs() < 1e-12);
    assert!((fractions(&rep)[0] - 0.2).abs() < 1e-3, "{rep}");
    assert_eq!(rep["turns"], serde_json::json!(0));
    // the same rows without the s column are one polyline with a diagonal
    let plain = temp("cov-no-s.csv", "0,0.25\n1,0.25\n0,0.75\n1,0.75\n");
    let rep = coverage_json(&["--input", &plain, "--radius", "0.05"]);
    let l = 2.0 + 1.25f64.sqrt();
    assert!((rep["length"].as_f64().unwrap() - l).abs() < 1e-12);
}

#[test]
fn csv_output_has_the_rows_and_the_fields() {
    let file = curve_file("cov-csv.csv", &with_s(&lawnmower(0.05)));
    let out = ok(&[
        "coverage", "--input", &file, "--radius", "0.05", "--tau", "0.5,1", "--format", "csv",
    ]);
    let comments: Vec<&str> = out.lines().filter(|l| l.starts_with('#')).collect();
    for key in [
        "length",
        "radius",
        "area",
        "expected_detection_length",
        "cover_length",
    ] {
        assert!(
            comments
                .iter()
                .any(|c| c.starts_with(&format!("# {key} = "))),
            "{key}: {out}"
        );
    }
    let body: String = out
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    let (h, rows) = parse_csv(&body);
    assert_eq!(h, ["tau", "length", "fraction"]);
    assert_eq!(rows.len(), 2);
    let rep = coverage_json(&["--input", &file, "--radius", "0.05", "--tau", "0.5,1"]);
    for (row, c) in rows.iter().zip(rep["coverage"].as_array().unwrap()) {
        let want = ["tau", "length", "fraction"].map(|k| c[k].as_f64().unwrap());
        assert_eq!(row[..], want[..]);
    }
    // in pass 4 at X = 0.6 (tau = 0.5, L = 5): 2R 4 + 2R X + pi R^2 / 2
    assert!(
        (rows[0][2] - (0.4 + 0.06 + PI * 0.0025 / 2.0)).abs() < 2e-3,
        "{rows:?}"
    );
}

#[test]
fn bad_paths_and_arguments_are_refused() {
    let good = "s,p1,p2,x1,x2\n0,0.1,0.1,0.1,0.1\n0.5,0.6,0.1,0.6,0.1\n";
    let f = temp("cov-good.csv", good);
    let cases: [(&str, &str, &str); 4] = [
        (
            "cov-nan.csv",
            "s,p1,p2,x1,x2\n0,0.1,0.1,0.1,0.1\n0.5,nan,0.1,0.6,0.1\n",
            "cov-nan.csv:3:2",
        ),
        (
            "cov-out.csv",
            "s,p1,p2,x1,x2\n0,0.1,0.1,0.1,0.1\n0.5,0.6,1.5,0.6,1.5\n",
            "cov-out.csv:3:3",
        ),
        (
            "cov-one.csv",
            "s,p1,p2,x1,x2\n0,0.1,0.1,0.1,0.1\n",
            "at least two rows",
        ),
        (
            "cov-decr.csv",
            "s,p1,p2,x1,x2\n0,0.1,0.1,0.1,0.1\n0.5,0.6,0.1,0.6,0.1\n0.2,0.6,0.3,0.6,0.3\n",
            "cov-decr.csv:4:1",
        ),
    ];
    for (name, text, want) in cases {
        let file = temp(name, text);
        let e = refused(&["coverage", "--input", &file, "--radius", "0.05"]);
        assert!(e.contains(want), "{name}: {e}");
    }
    let e = refused(&["coverage", "--input", &f, "--radius", "0.05", "--tau", "9"]);
    assert!(e.contains("--tau"), "{e}");
    let e = refused(&["coverage", "--input", &f, "--radius", "0.05", "--tau", "a"]);
    assert!(e.contains("--tau"), "{e}");
    let e = refused(&[
        "coverage", "--input", &f, "--radius", "0.05", "--length", "2",
    ]);
    assert!(e.contains("length"), "{e}");
    let e = refused(&["coverage", "--input", &f, "--radius=-1"]);
    assert!(e.contains("--radius"), "{e}");
    let e = refused(&["coverage", "--input", &f, "--radius", "0.05", "--cell", "2"]);
    assert!(e.contains("--cell"), "{e}");
    // a segment through the pillar of a map written here
    let map = temp("cov-map.txt", "...\n.#.\n...\n");
    let through = temp("cov-through.csv", "s,x1,x2\n0,0.5,1.5\n2,2.5,1.5\n");
    let e = refused(&[
        "coverage",
        "--input",
        &through,
        "--radius",
        "0.1",
        "--domain",
        &format!("grid:{map}"),
    ]);
    assert!(
        e.contains("cov-through.csv:3:2") && e.contains("occupied"),
        "{e}"
    );
}

#[test]
fn coverage_of_a_floor_plan() {
    // a 3 x 3 room with a pillar: a ring around it at the cells' centres
    let map = temp("cov-ring-map.txt", "...\n.#.\n...\n");
    let ring = [[0.5, 0.5], [2.5, 0.5], [2.5, 2.5], [0.5, 2.5], [0.5, 0.5]];
    let mut text = String::from("s,x1,x2\n");
    for (s, p) in with_s(&ring) {
        text += &format!("{s},{},{}\n", p[0], p[1]);
    }
    let f = temp("cov-ring.csv", text);
    let rep = coverage_json(&[
        "--input",
        &f,
        "--radius",
        "0.5",
        "--domain",
        &format!("grid:{map}"),
    ]);
    assert!((rep["area"].as_f64().unwrap() - 8.0).abs() < 1e-12);
    assert!((rep["length"].as_f64().unwrap() - 8.0).abs() < 1e-12);
    // every free cell is within 0.5 of the ring except its four outer corners
    let corners = 4.0 * (1.0 - PI / 4.0) * 0.25;
    assert!(
        (rep["uncovered"].as_f64().unwrap() - corners / 8.0).abs() < 1e-3,
        "{rep}"
    );
    assert_eq!(rep["ergodic"], Value::Null);
    // the worst cell's share error: tau = L / 8; at L = 4 the bottom and
    // right sides, (0.5, 1, 1, 1, 0.5) of 4 in five cells and none in
    // three: 1; at L = 8 a unit in every cell: 0
    let grid = format!("grid:{map}");
    let base = ["--input", &f, "--radius", "0.5", "--domain", &grid];
    let rep = coverage_json(&[&base[..], &["--tau", "0.5,1"]].concat());
    let errs: Vec<f64> = rep["coverage"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["share_error"].as_f64().unwrap())
        .collect();
    assert!(
        (errs[0] - 1.0).abs() < 1e-12 && errs[1].abs() < 1e-12,
        "{errs:?}"
    );
    // the scenarios: a stop uniform in [0, L], and the true radius F R
    // equal to a run at that radius
    let i = &rep["interrupted"];
    let e = rep["expected_detection_length"].as_f64().unwrap();
    assert_eq!(i["horizon"].as_f64(), Some(8.0));
    assert!((i["mean_coverage"].as_f64().unwrap() - (1.0 - e / 8.0)).abs() < 1e-15);
    assert_eq!(i["worst_share_error"].as_f64(), Some(errs[0]));
    let unknown = rep["unknown_radius"].as_array().unwrap();
    assert_eq!(unknown.len(), 2);
    for (u, r) in unknown.iter().zip([0.25, 0.1]) {
        assert_eq!(u["radius"].as_f64(), Some(r));
        let alone = coverage_json(&["--input", &f, "--radius", &r.to_string(), "--domain", &grid]);
        let want = 1.0 - alone["uncovered"].as_f64().unwrap();
        assert_eq!(u["fraction"].as_f64(), Some(want), "radius {r}");
    }
    let rep = coverage_json(&[&base[..], &["--unknown-radius", "0.7"]].concat());
    assert_eq!(rep["unknown_radius"].as_array().unwrap().len(), 1);
    // CSV: the share error is a column on plans, not on the square
    let args = [
        &["coverage"][..],
        &base[..],
        &["--tau", "0.5,1", "--format", "csv"],
    ]
    .concat();
    let csv = ok(&args);
    // past the `# key = value` lines
    let table: String = csv
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    let (h, rows) = parse_csv(&table);
    assert_eq!(h, ["tau", "length", "fraction", "share_error"]);
    assert!((rows[0][3] - 1.0).abs() < 1e-12);
    // 1e-9: the true radius's raster is too fine (named by the flag, not --radius)
    for bad in ["0", "1.5", "x", "1e-9"] {
        let e = refused(&[&["coverage"][..], &base[..], &["--unknown-radius", bad]].concat());
        assert!(e.contains("--unknown-radius"), "{bad}: {e}");
    }
}

/// The rows of `ldc baseline ARGS` (curve contract, p = x on the unit square).
fn baseline_rows(args: &[&str]) -> Vec<(f64, [f64; 2])> {
    let (h, rows) = parse_csv(&ok(&[&["baseline"][..], args].concat()));
    assert_eq!(h, ["s", "p1", "p2", "x1", "x2"]);
    rows.iter()
        .map(|r| {
            assert_eq!([r[1], r[2]], [r[3], r[4]]);
            (r[0], [r[1], r[2]])
        })
        .collect()
}

#[test]
fn every_planned_baseline_covers_the_square() {
    for r in [0.05, 0.03] {
        let rs = r.to_string();
        for pattern in ["boustrophedon", "spiral", "hilbert"] {
            let rows = baseline_rows(&["--pattern", pattern, "--radius", &rs]);
            let f = curve_file(&format!("cov-base-{pattern}-{rs}.csv"), &rows);
            let rep = coverage_json(&["--input", &f, "--radius", &rs]);
            let end = fractions(&rep).last().copied().unwrap();
            assert!(end > 1.0 - 1e-3, "{pattern} R = {r}: P = {end}");
            assert!(rep["cover_length"].is_number(), "{pattern} {r}");
            // and independently: a grid of targets all seen
            let n = 60;
            for i in 0..=n {
                for j in 0..=n {
                    let q = [i as f64 / n as f64, j as f64 / n as f64];
                    assert!(
                        first_hit(&rows, q, r * (1.0 + 1e-9)).is_some(),
                        "{pattern} R = {r}: {q:?} unseen"
                    );
                }
            }
            // half the radius leaves gaps: the check can fail
            let half = coverage_json(&["--input", &f, "--radius", &(r / 2.0).to_string()]);
            assert!(half["cover_length"].is_null(), "{pattern}");
        }
    }
}

#[test]
fn random_walk_and_smc_need_a_length_and_follow_the_seed() {
    let e = refused(&["baseline", "--pattern", "random-walk", "--radius", "0.05"]);
    assert!(e.contains("--length"), "{e}");
    let e = refused(&["baseline", "--pattern", "smc", "--radius", "0.05"]);
    assert!(e.contains("--length"), "{e}");
    let walk = |seed: &str| {
        baseline_rows(&[
            "--pattern",
            "random-walk",
            "--radius",
            "0.05",
            "--length",
            "3",
            "--seed",
            seed,
        ])
    };
    let (a, b, c) = (walk("1"), walk("1"), walk("2"));
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert!((a.last().unwrap().0 - 3.0).abs() < 1e-9);
    for (_, p) in &a {
        assert!((0.0..=1.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1]));
    }
    let e = refused(&[
        "baseline",
        "--pattern",
        "spiral",
        "--radius",
        "0.05",
        "--domain",
        &format!("grid:{}", temp("cov-base-map.txt", "..\n")),
    ]);
    assert!(e.contains("--domain"), "{e}");
    // a planned pattern shorter than --length is given whole
    let out = ok(&[
        "baseline",
        "--pattern",
        "hilbert",
        "--radius",
        "0.05",
        "--length",
        "1e9",
    ]);
    let last: f64 = out
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(last > 1.0 && last < 1e9, "{last}");
}

#[test]
fn smc_ergodic_metric_decays_like_one_over_length_squared() {
    let r = "0.05";
    let mut pts = vec![];
    for l in [10.0, 40.0, 160.0] {
        let rows = baseline_rows(&[
            "--pattern",
            "smc",
            "--radius",
            r,
            "--length",
            &l.to_string(),
        ]);
        assert!((rows.last().unwrap().0 - l).abs() < 1e-6 * l);
        let f = curve_file(&format!("cov-smc-{l}.csv"), &rows);
        let rep = coverage_json(&["--input", &f, "--radius", r, "--tau", "0.1"]);
        pts.push((l.ln(), rep["ergodic"].as_f64().unwrap().ln()));
    }
    let slope = (pts[2].1 - pts[0].1) / (pts[2].0 - pts[0].0);
    assert!((-2.5..=-1.5).contains(&slope), "log-log slope {slope}");
}
