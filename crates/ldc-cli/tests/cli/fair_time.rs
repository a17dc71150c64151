//! Several-coordinate spaces end to end (docs/MATH.md section 7): the
//! time-fair curve (`--fairness time`) against volume shares computed here
//! independently, the honest length-fair refusal on the 3R arm, the spectral
//! solver against the one-coordinate solver and against the small-terrain
//! perturbation expansion, and target densities (`--density`).

use crate::{json, parse_csv, run, temp};
use std::f64::consts::TAU;

/// `sqrt(det g)` of the planar 3R arm, written here from scratch: point
/// masses `m_i` at the link ends, `x_i = sum_{j<=i} l_j e(q_1 + .. + q_j)`,
/// `g = sum_i m_i J_i^T J_i` (the factor `(2 pi)^2` of the normalised
/// coordinates cancels in shares). `q1` does not matter (rotation).
#[allow(clippy::needless_range_loop)] // index notation of the mass matrix
fn arm3_volume(q2: f64, q3: f64) -> f64 {
    let (l, m) = ([1.0, 0.8, 0.6], [1.0, 0.7, 0.4]);
    let th = [0.0, q2, q2 + q3];
    let mut g = [[0.0; 3]; 3];
    for i in 0..3 {
        // d x_i / d q_j = sum over links k with j <= k <= i of l_k e'(th_k)
        let mut jac = [[0.0; 3]; 2];
        for j in 0..3 {
            for k in j..=i {
                jac[0][j] -= l[k] * th[k].sin();
                jac[1][j] += l[k] * th[k].cos();
            }
        }
        for a in 0..3 {
            for b in 0..3 {
                g[a][b] += m[i] * (jac[0][a] * jac[0][b] + jac[1][a] * jac[1][b]);
            }
        }
    }
    let det = g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1])
        - g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0])
        + g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0]);
    det.sqrt()
}

/// Volume share of `{p2 in [lo, hi]}` by the midpoint rule in (p2, p3).
fn arm3_share(lo: f64, hi: f64) -> f64 {
    let n = 400;
    let (mut inside, mut all) = (0.0, 0.0);
    for i in 0..n {
        for j in 0..n {
            let (p2, p3) = ((i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64);
            let v = arm3_volume(TAU * p2, TAU * p3);
            all += v;
            if (lo..hi).contains(&p2) {
                inside += v;
            }
        }
    }
    inside / all
}

/// Fraction of rows with `p2` (column 3 of `t,s,p1,p2,..`) in `[lo, hi)`.
fn time_share(rows: &[Vec<f64>], lo: f64, hi: f64) -> f64 {
    rows.iter().filter(|r| (lo..hi).contains(&r[3])).count() as f64 / rows.len() as f64
}

#[test]
fn arm3_time_fair_shares_are_volume_shares() {
    let (lo, hi) = (0.375, 0.625);
    let want = arm3_share(lo, hi);
    // the region is one where the volume share is far from the naive 0.25
    assert!((want - 0.25).abs() > 0.02, "{want}");
    let args = [
        "curve",
        "--space",
        "arm3",
        "--fairness",
        "time",
        "--length",
        "400",
        "--step",
        "0.01",
    ];
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let (header, rows) = parse_csv(&out);
    assert_eq!(header, ["t", "s", "p1", "p2", "p3", "x1", "x2"]);
    assert_eq!(rows.len(), 40_001);
    for (k, r) in rows.iter().enumerate().step_by(997) {
        assert!((r[0] - 0.01 * k as f64).abs() < 1e-9, "{r:?}");
    }
    assert!(rows.windows(2).all(|w| w[1][1] > w[0][1]), "s increases");
    let fair = time_share(&rows, lo, hi);
    assert!(
        (fair - want).abs() < 0.004,
        "time-fair {fair} vs volume {want}"
    );
    let mut naive = args.to_vec();
    naive.push("--naive");
    let (code, out, err) = run(&naive);
    assert_eq!(code, 0, "{err}");
    let naive = time_share(&parse_csv(&out).1, lo, hi);
    assert!(
        (naive - want).abs() > 0.015,
        "naive {naive} vs volume {want}"
    );
}

// No certified length-fair curve on the 3R arm: exit 1, nothing on stdout,
// one line on stderr that says so and names --fairness time. On the 16^2
// grid, where the continuation stalls as on the default 32^2 grid (0.2 s,
// not 2.6 s); a grid below 4 is bad input for both commands.
#[test]
fn arm3_length_fair_is_refused_honestly() {
    for args in [
        &["curve", "--space", "arm3", "--length", "2", "--step", "1"][..],
        &["fairness", "--space", "arm3"],
    ] {
        let (code, out, err) = run(&[args, &["--spectral-grid", "16"]].concat());
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(out.is_empty(), "{out}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains("no certified length-fair") && err.contains("--fairness time"),
            "{err}"
        );
        let (code, out, err) = run(&[args, &["--spectral-grid", "2"]].concat());
        assert_eq!((code, out.is_empty()), (2, true), "{args:?}: {err}");
        assert!(err.contains("--spectral-grid"), "{err}");
    }
}

#[test]
fn spectral_torus_gives_the_one_coordinate_q() {
    let (code, one, err) = run(&["fairness", "--space", "torus"]);
    assert_eq!(code, 0, "{err}");
    let (code, spec, err) = run(&["fairness", "--space", "torus", "--solver", "spectral"]);
    assert_eq!(code, 0, "{err}");
    let (one, spec) = (json(&one), json(&spec));
    assert_eq!(one["solver"], "one-coordinate");
    assert_eq!(spec["solver"], "spectral");
    assert_eq!(one["axis"], spec["axis"]);
    let (q1, q2) = (one["q"].as_f64().unwrap(), spec["q"].as_f64().unwrap());
    assert!((q1 - q2).abs() < 1e-9 * q1, "{q1} vs {q2}");
    assert!(spec["residual"].as_f64().unwrap() < 1e-9);
    assert!(spec["grid"].as_u64().unwrap() >= 64);
}

// Small terrain against the second-order expansion
// q = |a| + A^2 (mean[(a.grad h1)^2] / (2|a|) - |a| mean|grad h1|^2 / 2),
// h = A h1 (the gradient of h1 written here), to 5% of the A^2 term.
#[test]
fn terrain_small_amplitude_against_perturbation() {
    let amp = 0.01;
    let (code, out, err) = run(&["fairness", "--space", &format!("terrain:amp={amp}")]);
    assert_eq!(code, 0, "{err}");
    let r = json(&out);
    assert_eq!(r["solver"], "spectral");
    assert_eq!(r["fairness"], "length");
    assert_eq!(r["axis"], 1);
    let a = [
        r["alpha"][0].as_f64().unwrap(),
        r["alpha"][1].as_f64().unwrap(),
    ];
    let na = a[0].hypot(a[1]);
    let grad = |x: f64, y: f64| {
        let (x, y) = (TAU * x, TAU * y);
        let w = x + 2.0 * y;
        [
            TAU * (x.cos() * y.cos() - 0.5 * w.sin()),
            TAU * (-x.sin() * y.sin() - w.sin()),
        ]
    };
    let m = 128;
    let (mut s1, mut s2) = (0.0, 0.0);
    for i in 0..m * m {
        let g = grad((i / m) as f64 / m as f64, (i % m) as f64 / m as f64);
        s1 += (a[0] * g[0] + a[1] * g[1]).powi(2);
        s2 += g[0] * g[0] + g[1] * g[1];
    }
    let n = (m * m) as f64;
    let q2 = s1 / n / (2.0 * na) - na * s2 / n / 2.0;
    let q = r["q_spectral"].as_f64().unwrap();
    let e = q - (na + amp * amp * q2);
    assert!(
        e.abs() < 0.05 * (amp * amp * q2).abs(),
        "{q}: {e:e} vs {:e}",
        amp * amp * q2
    );
    assert!(r["residual"].as_f64().unwrap() < 1e-9);
}

#[test]
fn time_fair_report_has_the_speed_profile() {
    // The cube's transport is the identity: speed 1, efficiency 1.
    let (code, out, err) = run(&["fairness", "--space", "cube:d=2", "--fairness", "time"]);
    assert_eq!(code, 0, "{err}");
    let r = json(&out);
    assert_eq!(
        (r["fairness"].as_str(), r["solver"].as_str()),
        (Some("time"), Some("transport"))
    );
    assert!(
        (r["efficiency"].as_f64().unwrap() - 1.0).abs() < 1e-12,
        "{out}"
    );
    let (code, out, err) = run(&["fairness", "--space", "arm3", "--fairness", "time"]);
    assert_eq!(code, 0, "{err}");
    let r = json(&out);
    let (e, mean, max) = (
        r["efficiency"].as_f64().unwrap(),
        r["mean_speed"].as_f64().unwrap(),
        r["max_speed"].as_f64().unwrap(),
    );
    assert!(
        (e - mean / max).abs() < 1e-12 && e > 0.2 && e < 0.95,
        "{out}"
    );
    assert!(r["residual"].as_f64().unwrap() < 1e-9);
}

#[test]
fn density_cells_get_their_mass() {
    // 3 x 2 cells, rows in a scrambled order; masses 1..6 / 21 except one empty cell.
    let cells = [
        (2, 1, 6.0),
        (0, 0, 1.0),
        (1, 1, 0.0),
        (2, 0, 3.0),
        (0, 1, 4.0),
        (1, 0, 7.0),
    ];
    let mut text = String::from("p1,p2,density\n");
    for (i, j, v) in cells {
        text += &format!(
            "{},{},{v}\n",
            (i as f64 + 0.5) / 3.0,
            (j as f64 + 0.5) / 2.0
        );
    }
    let f = temp("density-3x2.csv", &text);
    let (code, out, err) = run(&[
        "curve",
        "--space",
        "cube:d=2",
        "--density",
        &f,
        "--length",
        "3000",
        "--step",
        "0.05",
    ]);
    assert_eq!(code, 0, "{err}");
    let (header, rows) = parse_csv(&out);
    assert_eq!(header, ["t", "s", "p1", "p2", "x1", "x2"]);
    let total: f64 = cells.iter().map(|c| c.2).sum();
    for (i, j, v) in cells {
        let n = rows
            .iter()
            .filter(|r| (r[2] * 3.0).floor() as usize == i && (r[3] * 2.0).floor() as usize == j)
            .count();
        let share = n as f64 / rows.len() as f64;
        assert!(
            (share - v / total).abs() < 0.005,
            "cell ({i},{j}): {share} vs {}",
            v / total
        );
    }
    for (name, text, needle) in [
        (
            "neg.csv",
            "p1,p2,density\n0.25,0.5,1\n0.75,0.5,-2\n",
            ">= 0",
        ),
        (
            "zero.csv",
            "p1,p2,density\n0.25,0.5,0\n0.75,0.5,0\n",
            "density 0",
        ),
        (
            "hole.csv",
            "p1,p2,density\n0.25,0.25,1\n0.75,0.25,1\n0.25,0.75,1\n",
            "no row",
        ),
        ("header.csv", "p1,density\n0.5,1\n", "p1,p2,density"),
    ] {
        let f = temp(name, text);
        let (code, out, err) = run(&[
            "curve",
            "--space",
            "cube:d=2",
            "--density",
            &f,
            "--length",
            "1",
            "--step",
            "0.5",
        ]);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(needle) && err.contains(name), "{name}: {err}");
    }
    let (code, _, err) = run(&[
        "curve",
        "--space",
        "torus",
        "--density",
        &f,
        "--length",
        "1",
        "--step",
        "0.5",
    ]);
    assert_eq!(code, 2, "{err}");
}

/// The star-convex annulus `R1 = 1 + 0.3 cos th`, `R2 = 2.5 + 0.4 sin th`
/// on the command line: `--fairness time` uses the closed-form map; the
/// time share of the half-plane `x1 > 0.5` matches its area share by polar
/// quadrature written here; every point lies in the region.
#[test]
fn star_annulus_time_fair_by_the_closed_form() {
    let (r1, r2) = (
        |th: f64| 1.0 + 0.3 * th.cos(),
        |th: f64| 2.5 + 0.4 * th.sin(),
    );
    let spec = "star-annulus:r1=1,r1c1=0.3,r1c3=0,r2=2.5,r2s1=0.4,r2s2=0";
    let args = [
        "curve",
        "--space",
        spec,
        "--fairness",
        "time",
        "--length",
        "600",
        "--step",
        "0.03",
    ];
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let (header, rows) = parse_csv(&out);
    assert_eq!(header, ["t", "s", "p1", "p2", "x1", "x2"]);
    assert_eq!(rows.len(), 20_001);
    for r in &rows {
        let (x, y) = (r[4], r[5]);
        let (rad, th) = (x.hypot(y), y.atan2(x));
        assert!(rad >= r1(th) - 1e-9 && rad <= r2(th) + 1e-9, "{r:?}");
    }
    // area share of x > 0.5: for each angle the radial integral of r dr
    let (m, mut part, mut total) = (20_000, 0.0, 0.0);
    for i in 0..m {
        let th = TAU * (i as f64 + 0.5) / m as f64;
        let (a, b) = (r1(th), r2(th));
        total += 0.5 * (b * b - a * a);
        if th.cos() > 0.0 {
            let lo = a.max(0.5 / th.cos()).min(b);
            part += 0.5 * (b * b - lo * lo);
        }
    }
    let want = part / total;
    let time = rows.iter().filter(|r| r[4] > 0.5).count() as f64 / rows.len() as f64;
    assert!((time - want).abs() < 4e-3, "time {time} vs area {want}");
    let mut naive = args.to_vec();
    naive.push("--naive");
    let (code, out, err) = run(&naive);
    assert_eq!(code, 0, "{err}");
    let rows = parse_csv(&out).1;
    let naive = rows.iter().filter(|r| r[4] > 0.5).count() as f64 / rows.len() as f64;
    assert!((naive - want).abs() > 0.02, "naive {naive} vs area {want}");
    let mut meta = args[..args.len() - 2].to_vec();
    meta.extend(["--step", "100", "--format", "json"]);
    let (code, out, err) = run(&meta);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["solver"], "closed-form", "{out}");
    // the fairness report: closed form, residual at rounding
    let (code, out, err) = run(&["fairness", "--space", spec, "--fairness", "time"]);
    assert_eq!(code, 0, "{err}");
    let r = json(&out);
    assert_eq!(r["solver"], "closed-form");
    assert!(r["residual"].as_f64().unwrap() < 1e-12, "{out}");
    // length-fair is refused honestly, bad radii are a usage error
    let (code, out, err) = run(&["curve", "--space", spec, "--length", "1", "--step", "1"]);
    assert_eq!((code, out.is_empty()), (1, true), "{err}");
    assert!(err.contains("--fairness time"), "{err}");
    for (bad, says) in [
        ("star-annulus:r1=1,r1c1=1.5", "R1(th) > 0"),
        ("star-annulus:r2=1.1,r2c1=0.5", "R2(th) - R1(th) > 0"),
        ("star-annulus:r1c99=1", "r1cK, r1sK"),
    ] {
        let (code, out, err) = run(&[
            "curve",
            "--space",
            bad,
            "--fairness",
            "time",
            "--length",
            "1",
        ]);
        assert_eq!((code, out.is_empty()), (2, true), "{bad}: {err}");
        assert!(err.contains(says), "{bad}: {err}");
    }
}
