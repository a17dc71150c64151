//! `ldc` end to end, in-process through the same entry point as the binary
//! (one test binary, one module per subcommand).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    missing_docs,
    clippy::float_cmp
)]

mod coverage;
mod curve;
mod discrepancy;
mod discrepancy_curve;
mod discrepancy_qmc;
mod fair_time;
mod fairness;
mod floor;
mod input;
mod mission;
mod urdf;

use serde_json::Value;

/// Run `ldc ARGS...` in-process; returns (exit status, stdout, stderr).
pub fn run(args: &[&str]) -> (i32, String, String) {
    run_with_stdout(args)
}

fn run_with_stdout(args: &[&str]) -> (i32, String, String) {
    let mut out = Vec::new();
    let mut err = Vec::new();
    let mut all = vec!["ldc"];
    all.extend_from_slice(args);
    let code = ldc_cli::main_with(all, &mut out, &mut err);
    (
        code,
        String::from_utf8(out).unwrap(),
        String::from_utf8(err).unwrap(),
    )
}

/// Write `text` to a fresh temporary file named `name`; returns its path.
pub fn temp(name: &str, text: impl AsRef<[u8]>) -> String {
    let dir = std::env::temp_dir().join(format!("ldc-cli-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join(name);
    std::fs::write(&f, text).unwrap();
    f.display().to_string()
}

/// `ldc ARGS` that must succeed; returns stdout.
pub fn ok(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "ldc {args:?}: {err}");
    out
}

/// `ldc ARGS` refused as a usage error: exit 2, nothing on stdout, one
/// line on stderr; returns that line.
pub fn refused(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "ldc {args:?}: {out}{err}");
    assert!(out.is_empty(), "ldc {args:?} wrote {out}");
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

/// Parse one JSON document.
pub fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// A top-level field of a JSON object as text (strings unquoted), for
/// comparisons with `"true"`, `"null"` or numbers parsed back.
pub fn field(text: &str, key: &str) -> String {
    match &json(text)[key] {
        Value::String(s) => s.clone(),
        Value::Null if json(text).get(key).is_none() => panic!("{key} missing in {text}"),
        v => v.to_string(),
    }
}

/// A top-level numeric field of a JSON object.
pub fn num(text: &str, key: &str) -> f64 {
    json(text)[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number in {text}"))
}

/// CSV text as its header and rows of numbers.
pub fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}
