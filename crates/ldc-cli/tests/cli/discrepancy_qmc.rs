//! `ldc discrepancy` with the QMC kernels, weights, `--exact`, `--prefix`,
//! and the block partials merged by `ldc combine` (docs/qmc.md).

use crate::{json, num, ok, refused, temp};
use std::f64::consts::PI;

fn points_csv(n: usize, d: usize, seed: u64) -> String {
    let mut s = seed;
    let mut text = String::new();
    for _ in 0..n {
        let row: Vec<String> = (0..d)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                format!("{}", (s >> 11) as f64 / (1u64 << 53) as f64)
            })
            .collect();
        text += &row.join(",");
        text += "\n";
    }
    text
}

#[test]
fn new_kernels_of_one_point_match_their_closed_forms() {
    let f = temp("qmc-one.csv", "0.5,0.5\n");
    let v = |m: &[&str]| {
        let mut a = vec!["discrepancy", "--input", &f];
        a.extend_from_slice(m);
        num(&ok(&a), "value")
    };
    // symmetric (Hickernell 1998): (4/3)^2 - 2 (3/2)^2 + 2^2 = 16/9 - 1/2
    let s2 = v(&["--measure", "symmetric"]);
    assert!((s2 - (16.0 / 9.0 - 0.5)).abs() < 1e-15, "{s2}");
    // unanchored (Morokoff-Caflisch): 1/144 - (1/2)(1/4)^2 + (1/4)^2
    let l2 = v(&["--measure", "unanchored"]);
    assert!((l2 - (1.0 / 144.0 + 1.0 / 32.0)).abs() < 1e-16, "{l2}");
    // periodic alpha = 2: (1 + 2 zeta(2))^2 - 1 = (1 + pi^2/3)^2 - 1
    let p2 = v(&["--measure", "periodic"]);
    let want = (1.0 + PI * PI / 3.0).powi(2) - 1.0;
    assert!((p2 - want).abs() < 1e-14 * want, "{p2}");
    // weights 1/2, 1/2 on the centered discrepancy: (1 + 1/24)^2 - 2 (1 + 0)^2 + (1 + 0)^2
    let cd = v(&["--measure", "centered", "--weights", "0.5,0.5"]);
    assert!(
        (cd - ((1.0f64 + 1.0 / 24.0).powi(2) - 1.0)).abs() < 1e-15,
        "{cd}"
    );
}

#[test]
fn bad_weights_and_alpha_are_refused_with_the_valid_values() {
    let f = temp("qmc-bad.csv", "0.1,0.2\n0.3,0.4\n");
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "centered",
        "--weights",
        "1,2,3",
    ]);
    assert!(e.contains("--weights: ") && e.contains("d = 2"), "{e}");
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "centered",
        "--weights",
        "1,-1",
    ]);
    assert!(
        e.contains("--weights: entry 1") && e.contains(">= 0"),
        "{e}"
    );
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "centered",
        "--weights",
        "1,x",
    ]);
    assert!(e.contains("not a number"), "{e}");
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "periodic",
        "--alpha",
        "3",
    ]);
    assert!(e.contains("alpha") && e.contains("2, 4 or 6"), "{e}");
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "centered",
        "--alpha",
        "4",
    ]);
    assert!(e.contains("--alpha belongs to --measure periodic"), "{e}");
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "star",
        "--prefix",
    ]);
    assert!(e.contains("L2 family"), "{e}");
}

#[test]
fn prefix_values_are_those_of_the_prefixes() {
    let text = points_csv(30, 3, 5);
    let f = temp("qmc-prefix.csv", &text);
    let out = json(&ok(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "symmetric",
        "--prefix",
    ]));
    let pre: Vec<f64> = out["prefix"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(pre.len(), 30);
    for k in [1usize, 7, 30] {
        let head: String = text.lines().take(k).map(|l| format!("{l}\n")).collect();
        let g = temp(&format!("qmc-prefix-{k}.csv"), head);
        let v = num(
            &ok(&[
                "discrepancy",
                "--input",
                &g,
                "--measure",
                "symmetric",
                "--exact",
            ]),
            "value",
        );
        assert_eq!(pre[k - 1], v, "k = {k}");
    }
}

#[test]
fn block_partials_combine_to_the_exact_value_and_refuse_mismatches() {
    let f = temp("qmc-blocks.csv", points_csv(40, 3, 9));
    let measure = [
        "--measure",
        "periodic",
        "--alpha",
        "4",
        "--weights",
        "0.5,1,2",
    ];
    let mut args = vec!["discrepancy", "--input", &f, "--exact"];
    args.extend_from_slice(&measure);
    let whole = json(&ok(&args));
    let b = 3;
    let mut files = Vec::new();
    for i in 0..b {
        for j in i..b {
            let p = temp(&format!("qmc-part-{i}-{j}.json"), "");
            let block = format!("{i},{j}");
            let mut a = vec![
                "discrepancy",
                "--input",
                &f,
                "--blocks",
                "3",
                "--block",
                &block,
                "--partial-out",
                &p,
            ];
            a.extend_from_slice(&measure);
            let r = json(&ok(&a));
            assert_eq!(r["block"], serde_json::json!([i, j]));
            files.push(p);
        }
    }
    // any order: the same bits as the whole set
    files.reverse();
    let mut c = vec!["combine"];
    c.extend(files.iter().map(String::as_str));
    let merged = json(&ok(&c));
    assert_eq!(merged["value"], whole["value"]);
    assert_eq!(merged["method"], "exact-pairs");
    // incomplete
    let e = refused(&c[..c.len() - 1]);
    assert!(e.contains("incomplete") && e.contains("missing"), "{e}");
    // twice
    let mut twice = c.clone();
    twice.push(&files[0]);
    let e = refused(&twice);
    assert!(e.contains("twice"), "{e}");
    // a partial of another set (n = 41)
    let g = temp("qmc-blocks-41.csv", points_csv(41, 3, 9));
    let p = temp("qmc-other.json", "");
    let mut a = vec![
        "discrepancy",
        "--input",
        &g,
        "--blocks",
        "3",
        "--block",
        "0,0",
        "--partial-out",
        &p,
    ];
    a.extend_from_slice(&measure);
    ok(&a);
    let mut other: Vec<&str> = c
        .iter()
        .copied()
        .filter(|f| !f.ends_with("qmc-part-0-0.json"))
        .collect();
    other.push(&p);
    let e = refused(&other);
    assert!(e.contains("n = 41") && e.contains("n = 40"), "{e}");
    // a bad block index
    let e = refused(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "centered",
        "--blocks",
        "3",
        "--block",
        "2,1",
        "--partial-out",
        &p,
    ]);
    assert!(e.contains("0 <= I <= J < --blocks 3"), "{e}");
}
