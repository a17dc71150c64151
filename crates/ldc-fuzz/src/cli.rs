//! The `ldc` entry point: random argument lists and small random inputs.

use crate::{spec_text, AWKWARD_NUMBERS};
use proptest::prelude::*;
use std::io::Write;
use std::sync::mpsc;
use std::time::Duration;

/// Bytes of output accepted before the output behaves like a closed pipe.
pub const OUTPUT_CAP: usize = 1 << 20;
/// Longest a single case may run.
const WATCHDOG: Duration = Duration::from_secs(60);
/// Where the case's input file goes in the argument list.
const INPUT: &str = "@INPUT";

/// One command line, with the content of its `--input` file.
#[derive(Clone)]
pub struct CliCase {
    /// Arguments after `ldc`.
    pub args: Vec<String>,
    /// Content of the file that `@INPUT` stands for.
    pub input: Vec<u8>,
}

/// Mostly plausible numbers, sometimes awkward ones.
impl std::fmt::Debug for CliCase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CliCase")
            .field("args", &self.args)
            .field("input", &String::from_utf8_lossy(&self.input))
            .finish()
    }
}

fn num() -> impl Strategy<Value = String> {
    prop_oneof![
        1 => proptest::sample::select(AWKWARD_NUMBERS).prop_map(String::from),
        3 => (0.01f64..20.0).prop_map(|v| format!("{v}")),
    ]
}

fn list(n: std::ops::Range<usize>) -> impl Strategy<Value = String> {
    proptest::collection::vec(num(), n).prop_map(|v| v.join(","))
}

fn flag(
    name: &'static str,
    value: impl Strategy<Value = String>,
) -> impl Strategy<Value = Vec<String>> {
    prop_oneof![
        3 => Just(vec![]),
        1 => value.prop_map(move |v| vec![name.to_string(), v]),
    ]
}

fn pick(values: &'static [&'static str]) -> impl Strategy<Value = String> {
    proptest::sample::select(values).prop_map(String::from)
}

fn switch(name: &'static str) -> impl Strategy<Value = Vec<String>> {
    prop_oneof![Just(vec![]), Just(vec![name.to_string()])]
}

fn space() -> impl Strategy<Value = String> {
    prop_oneof![
        2 => pick(&["cube:d=2", "cube:d=3", "cube:d=1", "torus", "annulus", "sphere-zone", "so3-zone", "arm2", "cube-surface", "cube:d=16", "star-annulus", "star-annulus:r1=0.5,r1c1=0.2,r2s3=0.1"]),
        1 => spec_text(),
    ]
}

fn curve() -> impl Strategy<Value = Vec<Vec<String>>> {
    (
        flag("--space", space()),
        flag("--class", pick(&["a", "b", "c", "x"])),
        flag(
            "--rules",
            pick(&["wrap,reflect", "reflect", "w,r,w", "bounce,wrap", ""]),
        ),
        flag("--alpha", list(1..4)),
        flag("--direction", pick(&["golden", "sqrt-primes", "pi"])),
        flag("--start", list(1..4)),
        num().prop_map(|v| vec!["--length".to_string(), v]),
        prop_oneof![
            num().prop_map(|v| vec!["--step".to_string(), v]),
            num().prop_map(|v| vec!["--samples".to_string(), v]),
            Just(vec!["--polyline".to_string()]),
            Just(vec![]),
        ],
        switch("--naive"),
        flag("--format", pick(&["csv", "json", "xml"])),
        budget(),
    )
        .prop_map(|t| {
            vec![
                vec!["curve".to_string()],
                t.0,
                t.1,
                t.2,
                t.3,
                t.4,
                t.5,
                t.6,
                t.7,
                t.8,
                t.9,
                t.10,
            ]
        })
}

/// Always a small budget: the default (none) would outlast the watchdog on
/// inputs whose cost is legitimately large (a fair curve's accumulated
/// length grows with `--length`); the watchdog catches what ignores it.
fn budget() -> impl Strategy<Value = Vec<String>> {
    prop_oneof![
        6 => pick(&["0.05", "0.2", "0.5", "5"]),
        1 => pick(&["0", "-1", "nan", "abc", "1e-9"]),
    ]
    .prop_map(|b| vec!["--budget".to_string(), b])
}

fn discrepancy() -> impl Strategy<Value = Vec<Vec<String>>> {
    (
        prop_oneof![4 => Just(INPUT.to_string()), 1 => pick(&["/nonexistent.csv", "-", ""])],
        flag("--as", pick(&["points", "polyline", "lines"])),
        pick(&[
            "star",
            "extreme",
            "l2-star",
            "centered",
            "wrap-around",
            "mixture",
            "ergodic",
            "cd",
        ])
        .prop_map(|m| vec!["--measure".to_string(), m]),
        flag("--gap", num()),
        flag("--threads", pick(&["1", "2", "0", "3", "abc", "100000"])),
        flag("--form", pick(&["scipy", "squared", "root"])),
        flag("--modes", pick(&["0", "1", "3", "10", "1000000"])),
        flag(
            "--method",
            pick(&["exact", "bounds", "heuristic", "auto", "fast"]),
        ),
        budget(),
        flag("--header", pick(&["auto", "yes", "no", "maybe"])),
    )
        .prop_map(|t| {
            vec![
                vec!["discrepancy".into(), "--input".into(), t.0],
                t.1,
                t.2,
                t.3,
                t.4,
                t.5,
                t.6,
                t.7,
                t.8,
                t.9,
            ]
        })
}

fn fairness() -> impl Strategy<Value = Vec<Vec<String>>> {
    (
        flag("--space", space()),
        flag("--alpha", list(1..4)),
        flag("--direction", pick(&["golden", "sqrt-primes"])),
        flag("--grid", pick(&["0", "1", "4", "100", "100001", "x"])),
        budget(),
    )
        .prop_map(|t| vec![vec!["fairness".to_string()], t.0, t.1, t.2, t.3, t.4])
}

fn noise() -> impl Strategy<Value = Vec<Vec<String>>> {
    proptest::collection::vec("[-a-z0-9=:,.]{0,12}", 0..6).prop_map(|v| vec![v])
}

/// A random command line with a small random input file.
pub fn cli_case() -> impl Strategy<Value = CliCase> {
    let args = prop_oneof![
        3 => curve(),
        4 => discrepancy(),
        2 => fairness(),
        1 => Just(vec![vec!["spaces".to_string()], vec!["--json".to_string()]]),
        1 => noise(),
    ];
    let input = crate::reader_case().prop_map(|c| c.bytes);
    (args, input).prop_map(|(groups, input)| {
        let mut args: Vec<String> = groups.into_iter().flatten().collect();
        args.push("--quiet".to_string());
        CliCase { args, input }
    })
}

/// Output that refuses more than [`OUTPUT_CAP`] bytes, like a closed pipe.
struct Capped(Vec<u8>);

impl Write for Capped {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.0.len() + buf.len() > OUTPUT_CAP {
            return Err(std::io::ErrorKind::BrokenPipe.into());
        }
        self.0.extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// Run `ldc ARGS` in-process under the watchdog: `(code, stdout, stderr)`.
fn run(args: Vec<String>) -> Result<(i32, Vec<u8>, String), String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let r = std::panic::catch_unwind(move || {
            let mut out = Capped(Vec::new());
            let mut err = Vec::new();
            let all = std::iter::once("ldc".to_string()).chain(args);
            let code = ldc_cli::main_with(all, &mut out, &mut err);
            (code, out.0, String::from_utf8_lossy(&err).into_owned())
        });
        let _ = tx.send(r);
    });
    match rx.recv_timeout(WATCHDOG) {
        Ok(Ok(r)) => Ok(r),
        Ok(Err(p)) => {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(format!("panic: {msg}"))
        }
        Err(_) => Err(format!("no answer within {WATCHDOG:?} (a hang)")),
    }
}

/// What must hold for every command line: exit 0 with valid output, or
/// exit 1/2 with one line on stderr and nothing on stdout.
pub fn check_cli(case: &CliCase) -> Result<(), String> {
    check_cli_code(case).map(|_| ())
}

/// [`check_cli`], returning the exit status when the case passes.
pub fn check_cli_code(case: &CliCase) -> Result<i32, String> {
    let dir = std::env::temp_dir().join(format!("ldc-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("in-{:?}.csv", std::thread::current().id()));
    std::fs::write(&path, &case.input).map_err(|e| e.to_string())?;
    let file = path.display().to_string();
    let args: Vec<String> = case
        .args
        .iter()
        .map(|a| if a == INPUT { file.clone() } else { a.clone() })
        .collect();
    let (code, out, err) = run(args.clone())?;
    check_run(&args, code, &out, &err)
}

/// The check of [`check_cli`] on one run's exit status, stdout and stderr
/// (public so that tests can feed it bad runs and see it fire).
pub fn check_run(args: &[String], code: i32, out: &[u8], err: &str) -> Result<i32, String> {
    match code {
        0 => check_output(args, out, err).map(|()| 0),
        1 | 2 => {
            if !out.is_empty() {
                return Err(format!(
                    "exit {code} with {} bytes on stdout; stderr: {err}",
                    out.len()
                ));
            }
            if err.trim().is_empty() || err.trim_end().contains('\n') {
                return Err(format!("exit {code} needs one line on stderr, got {err:?}"));
            }
            Ok(code)
        }
        c => Err(format!("exit status {c}; stderr: {err}")),
    }
}

/// Exit 0: no message, and output that is what it claims to be.
fn check_output(args: &[String], out: &[u8], err: &str) -> Result<(), String> {
    if !err.is_empty() {
        return Err(format!("exit 0 with a message: {err}"));
    }
    let text = std::str::from_utf8(out).map_err(|_| "output is not UTF-8".to_string())?;
    let capped = out.len() + 4096 > OUTPUT_CAP;
    if args.first().map(String::as_str) == Some("discrepancy") {
        let j: serde_json::Value =
            serde_json::from_str(text).map_err(|e| format!("not JSON ({e}): {text}"))?;
        return check_bounds(&j);
    }
    let is_json = args
        .windows(2)
        .any(|w| w[0] == "--format" && w[1] == "json");
    if args.first().map(String::as_str) == Some("curve") && !is_json {
        let complete = if capped {
            text.rsplit_once('\n').map_or("", |x| x.0)
        } else {
            text
        };
        for line in complete.lines().skip(1) {
            for v in line.split(',') {
                let x: f64 = v
                    .parse()
                    .map_err(|_| format!("`{v}` in the CSV output is not a number"))?;
                if !x.is_finite() {
                    return Err(format!("non-finite {x} in the CSV output"));
                }
            }
        }
    }
    Ok(())
}

/// A discrepancy report: a finite `lower >= 0`; for the sup-type measures
/// (star, extreme) a finite `upper` too (a missing one is an error, not
/// "equal to lower") with `lower <= upper <= 1`; a `value`, where given,
/// finite and inside `[lower, upper]`.
fn check_bounds(j: &serde_json::Value) -> Result<(), String> {
    let lower = j["lower"].as_f64().ok_or("no lower bound")?;
    if !(lower.is_finite() && lower >= 0.0) {
        return Err(format!("bad lower bound in {j}"));
    }
    let value = j.get("value").filter(|v| !v.is_null());
    let value = match value {
        Some(v) => Some(
            v.as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("bad value in {j}"))?,
        ),
        None => None,
    };
    if matches!(j["measure"].as_str(), Some("star" | "extreme")) {
        let upper = j["upper"]
            .as_f64()
            .ok_or_else(|| format!("no upper bound in {j}"))?;
        if !(upper.is_finite() && lower <= upper && upper <= 1.0) {
            return Err(format!("bounds out of [0, 1] or crossed: {j}"));
        }
        if let Some(v) = value
            && !(lower <= v && v <= upper)
        {
            return Err(format!("value {v} outside [lower, upper]: {j}"));
        }
    }
    Ok(())
}
