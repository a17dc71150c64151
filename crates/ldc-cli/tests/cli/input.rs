//! The input reader through `ldc discrepancy`: delimiters, headers, `.npy`,
//! standard input, positions in errors; and the output rules (stdout empty
//! on error, a closed pipe ends quietly).

use crate::{field, json, run, temp};
use std::io::{BufRead, Read, Write};
use std::process::{Command, Stdio};

/// `n` and the L2-star value of `file` read as points.
fn n_and_value(file: &str, extra: &[&str]) -> (usize, f64) {
    let mut args = vec!["discrepancy", "--input", file, "--measure", "l2-star"];
    args.extend_from_slice(extra);
    let (c, o, e) = run(&args);
    assert_eq!(c, 0, "{file}: {e}");
    let j = json(&o);
    (
        j["n"].as_u64().unwrap() as usize,
        j["value"].as_f64().unwrap(),
    )
}

/// The same three points written in every text layout give the same answer.
#[test]
fn delimiters_and_headers() {
    let rows = [[0.1, 0.2], [0.3, 0.4], [0.9, 0.05]];
    let body = |sep: &str| -> String {
        rows.iter()
            .map(|r| format!("{:?}{sep}{:?}\n", r[0], r[1]))
            .collect()
    };
    let (n0, v0) = n_and_value(&temp("plain.csv", body(",")), &[]);
    assert_eq!(n0, 3, "a first row of numbers is data, not a header");
    for (name, text) in [
        ("header.csv", format!("x,y\n{}", body(","))),
        ("spaced.csv", format!("x , y\n{}", body(" , "))),
        ("tabs.tsv", format!("x\ty\n{}", body("\t"))),
        ("white.txt", body(" ")),
        // numpy.savetxt's default: '%.18e', space-delimited, '# ' header
        (
            "savetxt.txt",
            format!(
                "# x y\n{}",
                rows.iter()
                    .map(|r| format!("{:.18e} {:.18e}\n", r[0], r[1]))
                    .collect::<String>()
            ),
        ),
        ("blank.csv", format!("\n{}\n\n", body(","))),
    ] {
        let (n, v) = n_and_value(&temp(name, text), &[]);
        assert_eq!(n, 3, "{name}");
        assert!((v - v0).abs() < 1e-15, "{name}: {v} vs {v0}");
    }
    // --header yes drops the first row on purpose; --header no keeps a text row as an error
    let (n, _) = n_and_value(&temp("h_yes.csv", body(",")), &["--header", "yes"]);
    assert_eq!(n, 2);
    let f = temp("h_no.csv", format!("x,y\n{}", body(",")));
    let (c, o, e) = run(&[
        "discrepancy",
        "--input",
        &f,
        "--measure",
        "l2-star",
        "--header",
        "no",
    ]);
    assert!(c == 2 && o.is_empty() && e.contains("h_no.csv:1:1"), "{e}");
}

#[test]
fn every_rejection_names_the_position() {
    for (name, text, want) in [
        ("ragged.csv", "0.1,0.2\n0.3\n", ":2:"),
        ("word.csv", "p1,p2\n0.1,0.2\n0.3,abc\n", ":3:2"),
        ("nan.txt", "0.1 0.2\n0.3 nan\n", ":2:2"),
        ("inf.csv", "0.1,inf\n", ":1:2"),
        ("empty_field.csv", "p1,p2\n0.1,\n", ":2:2"),
        (
            "outside.csv",
            "p1,p2\n0.1,0.2\n\n# comment\n0.3,1.5\n",
            ":5:2",
        ),
    ] {
        let f = temp(name, text);
        let (c, o, e) = run(&["discrepancy", "--input", &f, "--measure", "centered"]);
        assert_eq!(c, 2, "{name}: {e}");
        assert!(o.is_empty(), "{name}: stdout must stay empty");
        assert!(e.contains(&format!("{name}{want}")), "{name}: {e}");
        assert_eq!(e.lines().count(), 1, "{name}: one line: {e}");
    }
    for (name, text, want) in [
        ("empty.csv", "", "empty"),
        ("only_header.csv", "x,y\n", "no data rows"),
    ] {
        let f = temp(name, text);
        let (c, _, e) = run(&["discrepancy", "--input", &f, "--measure", "centered"]);
        assert!(c == 2 && e.contains(name) && e.contains(want), "{e}");
    }
}

/// A `.npy` file written by hand (format version 1.0).
fn npy(descr: &str, fortran: bool, shape: &[usize], payload: &[u8]) -> Vec<u8> {
    let shape = match shape {
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let py_bool = if fortran { "True" } else { "False" };
    let mut dict =
        format!("{{'descr': '{descr}', 'fortran_order': {py_bool}, 'shape': {shape}, }}");
    while (10 + dict.len() + 1) % 64 != 0 {
        dict.push(' ');
    }
    dict.push('\n');
    let mut b = b"\x93NUMPY\x01\x00".to_vec();
    b.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    b.extend_from_slice(dict.as_bytes());
    b.extend_from_slice(payload);
    b
}

#[test]
fn npy_in_every_layout() {
    let rows = [[0.1, 0.2], [0.3, 0.4], [0.9, 0.05]];
    let (_, v0) = n_and_value(&temp("ref.csv", "0.1,0.2\n0.3,0.4\n0.9,0.05\n"), &[]);
    let c_f64: Vec<u8> = rows
        .iter()
        .flatten()
        .flat_map(|v: &f64| v.to_le_bytes())
        .collect();
    let f_f64: Vec<u8> = (0..2)
        .flat_map(|k| rows.iter().map(move |r| r[k]))
        .flat_map(|v: f64| v.to_le_bytes())
        .collect();
    let c_be: Vec<u8> = rows
        .iter()
        .flatten()
        .flat_map(|v: &f64| v.to_be_bytes())
        .collect();
    for (name, bytes, tol) in [
        ("c.npy", npy("<f8", false, &[3, 2], &c_f64), 1e-15),
        ("f.npy", npy("<f8", true, &[3, 2], &f_f64), 1e-15),
        ("be.npy", npy(">f8", false, &[3, 2], &c_be), 1e-15),
        (
            "c32.npy",
            npy(
                "<f4",
                false,
                &[3, 2],
                &rows
                    .iter()
                    .flatten()
                    .flat_map(|&v| (v as f32).to_le_bytes())
                    .collect::<Vec<u8>>(),
            ),
            1e-6,
        ),
    ] {
        let (n, v) = n_and_value(&temp(name, bytes), &[]);
        assert_eq!(n, 3, "{name}");
        assert!((v - v0).abs() < tol, "{name}: {v} vs {v0}");
    }
    // 1-D arrays are points in d = 1
    let one: Vec<u8> = [0.25f64, 0.75]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let (c, o, e) = run(&[
        "discrepancy",
        "--input",
        &temp("one.npy", npy("<f8", false, &[2], &one)),
        "--measure",
        "star",
    ]);
    assert_eq!(c, 0, "{e}");
    assert_eq!((field(&o, "n"), field(&o, "d")), ("2".into(), "1".into()));
    // what is refused, with the position of the bad value
    let bad: Vec<u8> = [0.1f64, f64::NAN]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    for (name, bytes, want) in [
        (
            "nan.npy",
            npy("<f8", false, &[1, 2], &bad),
            "row 1, column 2",
        ),
        (
            "int.npy",
            npy("<i8", false, &[1, 2], &[0u8; 16]),
            "float64 or float32",
        ),
        (
            "cube.npy",
            npy("<f8", false, &[1, 1, 2], &c_f64[..16]),
            "2-D",
        ),
        (
            "short.npy",
            npy("<f8", false, &[3, 2], &c_f64[..20]),
            "cannot read",
        ),
        // a header that is no Python dict (the fuzz harness's seed 5151):
        // one line, no raw byte quoted
        (
            "header.npy",
            b"\x93NUMPY\x01\x00\x01\x00\x0e\xb1\xa5".to_vec(),
            "not a valid .npy file: the header has no dict at byte 0 (valid: the magic",
        ),
        // bytes after the values are not dropped in silence
        (
            "long.npy",
            npy("<f8", false, &[1, 2], &c_f64[..24]),
            "bytes follow the 2 values",
        ),
        // a version numpy never wrote
        (
            "v9.npy",
            b"\x93NUMPY\x09\x00\x00\x00".to_vec(),
            "format version 9.0",
        ),
    ] {
        let (c, o, e) = run(&[
            "discrepancy",
            "--input",
            &temp(name, bytes),
            "--measure",
            "star",
        ]);
        assert!(
            c == 2 && o.is_empty() && e.contains(name) && e.contains(want),
            "{name}: {e}"
        );
        assert_eq!(e.trim_end().lines().count(), 1, "{name}: {e}");
        assert!(!e.trim_end().chars().any(char::is_control), "{name}: {e:?}");
    }
}

fn ldc() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ldc"))
}

/// `ldc ARGS` with `bytes` on standard input: exit code, stdout, stderr.
fn piped(args: &[&str], bytes: &[u8]) -> (Option<i32>, String, String) {
    let mut child = ldc()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(bytes).unwrap();
    let out = child.wait_with_output().unwrap();
    let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
    (out.status.code(), text(out.stdout), text(out.stderr))
}

#[test]
fn standard_input() {
    let (code, out, err) = piped(
        &["discrepancy", "--input", "-", "--measure", "l2-star"],
        b"0.1 0.2\n0.3 0.4\n0.9 0.05\n",
    );
    assert_eq!(code, Some(0), "{err}");
    let j = json(&out);
    assert_eq!(j["n"], 3);
}

#[test]
fn errors_leave_stdout_empty() {
    let (c, o, e) = run(&[
        "curve", "--space", "cube:d=2", "--length", "1e12", "--step", "1e-6",
    ]);
    assert!(c == 2 && o.is_empty() && e.contains("--step"), "{c} {e}");
    let (c, o, _) = run(&[
        "curve", "--space", "cube:d=2", "--length", "10", "--step", "0.1", "--start", "2,0",
    ]);
    assert!(c == 2 && o.is_empty());
}

// Past 2^50 the fold of a position loses its digits (docs/MATH.md 1.4):
// the length is refused up front for every space, not answered with NaN
// rows; 2^50 itself is accepted.
#[test]
fn lengths_beyond_2_pow_50_are_refused() {
    for space in ["cube:d=2", "torus", "arm3"] {
        for length in ["1e308", "1.2e15"] {
            let (c, o, e) = run(&[
                "curve",
                "--space",
                space,
                "--length",
                length,
                "--samples",
                "3",
                "--naive",
            ]);
            assert!(
                c == 2 && o.is_empty() && e.contains("--length") && e.contains("2^50"),
                "{space} {length}: {c} {e}"
            );
        }
    }
    let (c, o, e) = run(&["curve", "--length", "1125899906842624", "--samples", "3"]);
    assert_eq!(c, 0, "{e}");
    assert!(!o.contains("NaN") && o.lines().count() == 4, "{o}");
}

// The accumulated length of a curve on a metric of several coordinates
// costs time in proportion to the length: `--budget` (the whole call)
// stops it with exit 1 and nothing on stdout, where no budget would run
// for hours (0.3 s of budget against about 1e6 s of work).
#[test]
fn the_budget_bounds_the_accumulated_length() {
    let (c, o, e) = run(&[
        "curve",
        "--space",
        "arm3",
        "--length",
        "1e11",
        "--samples",
        "3",
        "--naive",
        "--budget",
        "0.3",
    ]);
    assert!(
        c == 1 && o.is_empty() && e.contains("raise --budget"),
        "{c} {e}"
    );
}

#[test]
fn closed_pipe_ends_quietly() {
    let mut child = ldc()
        .args([
            "curve", "--space", "cube:d=2", "--length", "1e7", "--step", "0.01",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert_eq!(first, "s,p1,p2,x1,x2\n");
    // the reader goes away (the BufReader and the pipe are dropped above)
    let status = child.wait().unwrap();
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    assert!(
        status.code() == Some(0) || status.code() == Some(141),
        "{status:?}"
    );
    assert!(err.is_empty(), "no message on a closed pipe: {err}");
}

/// `.npy` files numpy wrote (`tests/cli/npy/make.py`: every layout its
/// writer produces) give the value of the same points read as text:
/// exactly for float64, to float32's rounding for float32.
#[test]
fn npy_files_numpy_wrote() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cli/npy");
    let at = |f: &str| dir.join(f).display().to_string();
    let (n0, v0) = n_and_value(&at("points.csv"), &[]);
    assert_eq!(n0, 5);
    for (file, tol) in [
        ("c_f8.npy", 0.0),
        ("f_f8.npy", 0.0),
        ("be_f8.npy", 0.0),
        ("v2.npy", 0.0),
        ("v3.npy", 0.0),
        ("c_f4.npy", 1e-6),
        ("f_be_f4.npy", 1e-6),
    ] {
        let (n, v) = n_and_value(&at(file), &[]);
        assert_eq!(n, 5, "{file}");
        assert!((v - v0).abs() <= tol, "{file}: {v} vs {v0}");
    }
    let (n1, v1) = n_and_value(&at("one_d.csv"), &[]);
    assert_eq!((n1, n_and_value(&at("one_d.npy"), &[])), (5, (5, v1)));
    // from a pipe (size unknown: the table grows, Fortran order is
    // transposed at the end), and cut short there
    let piped = |bytes: &[u8]| {
        piped(
            &["discrepancy", "--input", "-", "--measure", "l2-star"],
            bytes,
        )
    };
    for file in ["f_f8.npy", "c_f8.npy", "f_be_f4.npy"] {
        let (code, o, e) = piped(&std::fs::read(dir.join(file)).unwrap());
        assert_eq!(code, Some(0), "{file}: {e}");
        let v = json(&o)["value"].as_f64().unwrap();
        assert!(
            (v - v0).abs() <= 1e-6 * f64::from(file.contains("f4")),
            "{file}: {v}"
        );
    }
    // a FIFO (as `<(cat f.npy)` gives) is a stream, not a file of size 0
    let fifo = std::env::temp_dir().join(format!("ldc-npy-fifo-{}", std::process::id()));
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let bytes = std::fs::read(dir.join("f_f8.npy")).unwrap();
        let path = fifo.clone();
        let writer = std::thread::spawn(move || std::fs::write(path, bytes).unwrap());
        let (n, v) = n_and_value(&fifo.display().to_string(), &[]);
        writer.join().unwrap();
        assert_eq!((n, v), (5, v0), "through a FIFO");
        std::fs::remove_file(&fifo).unwrap();
    }
    let f = std::fs::read(dir.join("f_f8.npy")).unwrap();
    let (code, o, e) = piped(&f[..f.len() - 8]);
    assert!(
        code == Some(2) && o.is_empty() && e.contains("ends after 9 of the 10 values"),
        "{e}"
    );
}
