//! `ldc split`: one path shared out (docs/missions.md section 6).
//!
//! * `--robots N`: `N` robots start together at the arc offsets `k L / N`
//!   of the polyline and each drives the next `L / N` at unit speed; the
//!   report gives the exact closest approach of any two of them over the
//!   mission (distance, moment, which two).
//! * `--battery B`: consecutive sorties of length at most `B`, each
//!   continuing where the previous one ended (no overlap needed to resume).
//!
//! With `--radius r` every piece's coverage (`ldc coverage`'s final
//! fraction) and the union's (the whole path's) are reported, and with
//! `--robots` the fleet's coverage against time (`fleet_coverage`: the
//! union of the robots' drives so far at ten moments). One JSON
//! object on stdout; `--pieces PREFIX` also writes each piece as
//! `PREFIX{k}.csv` (`s,x1,x2`).

use crate::args::DomainArgs;
use crate::coverage::load_domain;
use crate::drive::read_polyline;
use crate::input::HeaderArg;
use crate::output::{open_out, write_json};
use crate::CliError;
use ldcurves::coverage::{coverage, CoverageOptions, Domain, Path};
use ldcurves::mission::fleet::{min_separation, offsets, sorties, Polyline};
use serde_json::{json, Value};
use std::io::Write;
use std::path::PathBuf;

/// Most robots `--robots` accepts (the closest approach is `O(N^2)` pairs).
pub const MAX_ROBOTS: usize = 256;

/// Arguments of `ldc split`.
#[derive(Debug, clap::Args)]
pub struct SplitArgs {
    /// The polyline (columns x1, x2); `-` reads standard input.
    #[arg(long)]
    pub input: PathBuf,
    /// Whether the first row of a text file is a header (auto: unless it is all numbers).
    #[arg(long, value_enum, default_value = "auto")]
    pub header: HeaderArg,
    /// Robots at equal arc offsets along the path.
    #[arg(long, value_name = "N", conflicts_with = "battery")]
    pub robots: Option<usize>,
    /// Sortie length (battery range): consecutive pieces of at most this length.
    #[arg(long, value_name = "L")]
    pub battery: Option<f64>,
    /// Sensor radius for the coverage of every piece and of the union.
    #[arg(long, value_name = "R")]
    pub radius: Option<f64>,
    /// Where the path lives (for the coverage).
    #[command(flatten)]
    pub domain: DomainArgs,
    /// Also write each piece to `PREFIX{k}.csv`.
    #[arg(long, value_name = "PREFIX")]
    pub pieces: Option<String>,
    /// Write the report to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// The final coverage fraction of the polyline `x` with radius `r`.
fn covered(x: &[[f64; 2]], r: f64, domain: &Domain) -> Result<f64, CliError> {
    covered_runs(vec![x.to_vec()], r, domain)
}

/// The final coverage fraction of the union of the polylines `runs` with
/// radius `r` (one path whose runs are joined by jumps: a repeated `s`
/// carries no length, the curve-CSV contract).
fn covered_runs(runs: Vec<Vec<[f64; 2]>>, r: f64, domain: &Domain) -> Result<f64, CliError> {
    let (mut s, mut flat) = (Vec::new(), Vec::new());
    for run in runs.into_iter().filter(|run| !run.is_empty()) {
        let p = Polyline::new(run).map_err(|e| CliError::usage(format!("--input: {e}")))?;
        let base = s.last().copied().unwrap_or(0.0);
        s.extend(p.s.iter().map(|v| base + v));
        flat.extend(p.x.iter().flat_map(|q| [q[0], q[1]]));
    }
    let path =
        Path::from_table(&s, &flat, 2).map_err(|e| CliError::usage(format!("--input: {e}")))?;
    path.check_inside(domain)
        .map_err(|e| CliError::usage(format!("--input: {e}")))?;
    let o = CoverageOptions {
        radius: r,
        ..CoverageOptions::default()
    };
    let rep = coverage(&path, domain, &o).map_err(|e| CliError::usage(format!("--radius: {e}")))?;
    Ok(1.0 - rep.uncovered)
}

/// Run `ldc split`.
pub fn run(a: SplitArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let domain = load_domain(&a.domain)?;
    if let Some(r) = a.radius
        && !(r.is_finite() && r > 0.0)
    {
        return Err(CliError::usage(format!(
            "--radius {r}: the sensor radius must be a finite number > 0"
        )));
    }
    let (t, x) = read_polyline(&a.input, a.header)?;
    let p = Polyline::new(x).map_err(|e| CliError::usage(format!("{}: {e}", t.source)))?;
    let len = p.length();
    let (ranges, mut report) = match (a.robots, a.battery) {
        (Some(n), None) => {
            if !(1..=MAX_ROBOTS).contains(&n) {
                return Err(CliError::usage(format!(
                    "--robots {n}: give 1 to {MAX_ROBOTS} robots"
                )));
            }
            let starts = offsets(len, n);
            let dur = len / n as f64;
            let sep = min_separation(&p, &starts, dur);
            let ranges: Vec<(f64, f64)> = starts.iter().map(|&s| (s, s + dur)).collect();
            (
                ranges,
                json!({"robots": n, "length_each": dur, "closest_approach": sep}),
            )
        }
        (None, Some(b)) => {
            let s = sorties(len, b).map_err(|e| CliError::usage(format!("--{e}")))?;
            (s.clone(), json!({"battery": b, "sorties": s.len()}))
        }
        _ => {
            return Err(CliError::usage(
                "give --robots N (robots at arc offsets) or --battery L (consecutive sorties)",
            ));
        }
    };
    let mut pieces = vec![];
    for (k, &(s0, s1)) in ranges.iter().enumerate() {
        let cut = p.cut(s0, s1);
        let cov = a.radius.map(|r| covered(&cut, r, &domain)).transpose()?;
        pieces.push(json!({"index": k, "start": s0, "end": s1, "coverage": cov}));
        if let Some(prefix) = &a.pieces {
            write_piece(&format!("{prefix}{k}.csv"), &cut)?;
        }
    }
    report["length"] = json!(len);
    report["pieces"] = Value::Array(pieces);
    if let Some(r) = a.radius {
        report["union_coverage"] = json!(covered(&p.x, r, &domain)?);
        if let Some(n) = a.robots {
            report["fleet_coverage"] = fleet_coverage(&p, n, r, &domain)?;
        }
    }
    let mut out = open_out(a.out.as_deref(), stdout)?;
    write_json(&mut *out, &report)?;
    out.flush()?;
    Ok(())
}

/// Moments of the fleet's coverage against time: `j / FLEET_STOPS` of each
/// robot's drive, `j = 1..=FLEET_STOPS`.
const FLEET_STOPS: usize = 10;

/// The fleet's coverage against time (docs/missions.md section 6): at
/// `tau`, the union of every robot's drive so far, `gamma([a_k, a_k +
/// tau])`; at the last moment it is the whole path's coverage.
fn fleet_coverage(p: &Polyline, n: usize, r: f64, domain: &Domain) -> Result<Value, CliError> {
    let starts = offsets(p.length(), n);
    let dur = p.length() / n as f64;
    let mut out = Vec::with_capacity(FLEET_STOPS);
    for j in 1..=FLEET_STOPS {
        let tau = dur * j as f64 / FLEET_STOPS as f64;
        let runs: Vec<Vec<[f64; 2]>> = starts.iter().map(|&a| p.cut(a, a + tau)).collect();
        let cov = covered_runs(runs, r, domain)?;
        out.push(json!({"time": tau, "coverage": cov}));
    }
    Ok(Value::Array(out))
}

fn write_piece(name: &str, x: &[[f64; 2]]) -> Result<(), CliError> {
    let mut text = String::from("s,x1,x2\n");
    let mut s = 0.0;
    for (k, q) in x.iter().enumerate() {
        if k > 0 {
            s += (q[0] - x[k - 1][0]).hypot(q[1] - x[k - 1][1]);
        }
        text.push_str(&format!("{s:?},{:?},{:?}\n", q[0], q[1]));
    }
    std::fs::write(name, text)
        .map_err(|e| CliError::usage(format!("--pieces: cannot write {name}: {e}")))
}
