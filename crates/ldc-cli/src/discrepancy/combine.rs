//! `ldc combine P...`: merge the exact partials written by `ldc discrepancy
//! --block I,J --blocks B --partial-out P` (one per block pair `I <= J`,
//! `B (B + 1) / 2` in all, from any machines, in any order) into the value,
//! the same bits as the whole set in one process with `--exact`
//! (docs/qmc.md section 3).
//!
//! Refused (exit 2, one line naming the file and the mismatch): files of
//! another format or version, of a different `n`, `d`, measure, kernel,
//! weights or block count, a block pair given twice, and an incomplete set
//! (naming the first missing pair).

use super::l2::{weights_from_json, weights_json, PARTIAL_FORMAT, PARTIAL_VERSION};
use super::report::Report;
use super::{Form, Measure};
use crate::output::write_json;
use crate::CliError;
use clap::ValueEnum;
use ldcurves::discrepancy::{L2Kind, L2Partial};
use ldcurves::ExactSum;
use serde_json::Value;
use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Arguments of `ldc combine`.
#[derive(Debug, clap::Args)]
pub struct CombineArgs {
    /// The partial files (JSON, from `ldc discrepancy --block ... --partial-out`).
    #[arg(required = true)]
    pub partials: Vec<PathBuf>,
    /// Squared or root form of the value.
    #[arg(long, value_enum, default_value = "scipy")]
    pub form: Form,
}

/// What every partial of one set must agree on.
#[derive(Debug, PartialEq)]
struct Header {
    measure: String,
    kernel: String,
    weights: Value,
    n: u64,
    d: u64,
    blocks: u64,
}

fn bad(path: &Path, what: impl std::fmt::Display) -> CliError {
    CliError::usage(format!("{}: {what}", path.display()))
}

fn sum_of(path: &Path, v: &Value, key: &str) -> Result<ExactSum, CliError> {
    let chunks: Option<Vec<(usize, i64)>> = v.get(key).and_then(Value::as_array).and_then(|a| {
        a.iter()
            .map(|c| Some((c.get(0)?.as_u64()? as usize, c.get(1)?.as_i64()?)))
            .collect()
    });
    chunks
        .and_then(|c| ExactSum::from_chunks(&c))
        .ok_or_else(|| bad(path, format!("\"{key}\" is not a list of exact-sum chunks")))
}

/// Read one partial file: its header, block pair and partial.
fn read(path: &Path) -> Result<(Header, (u64, u64), L2Partial), CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| bad(path, e))?;
    let v: Value = serde_json::from_str(&text).map_err(|e| bad(path, format!("not JSON: {e}")))?;
    if v.get("format").and_then(Value::as_str) != Some(PARTIAL_FORMAT) {
        return Err(bad(path, format!("not an {PARTIAL_FORMAT} file")));
    }
    let version = v.get("version").and_then(Value::as_u64);
    if version != Some(u64::from(PARTIAL_VERSION)) {
        return Err(bad(
            path,
            format!("version {version:?}, this ldc reads version {PARTIAL_VERSION}"),
        ));
    }
    let s = |k: &str| v.get(k).and_then(Value::as_str).map(str::to_string);
    let u = |k: &str| v.get(k).and_then(Value::as_u64);
    let (Some(measure), Some(kernel), Some(n), Some(d), Some(blocks), Some(points)) = (
        s("measure"),
        s("kernel"),
        u("n"),
        u("d"),
        u("blocks"),
        u("points"),
    ) else {
        return Err(bad(path, "missing measure, kernel, n, d, blocks or points"));
    };
    let weights = v.get("weights").cloned().unwrap_or(Value::Null);
    let block = v
        .get("block")
        .and_then(Value::as_array)
        .and_then(|b| Some((b.first()?.as_u64()?, b.get(1)?.as_u64()?)))
        .ok_or_else(|| bad(path, "missing \"block\": [I, J]"))?;
    let kind = L2Kind::from_name(&kernel, None).map_err(|e| bad(path, e))?;
    let w = weights_from_json(&weights).ok_or_else(|| bad(path, "unreadable \"weights\""))?;
    let part = L2Partial::from_parts(
        kind,
        w,
        d as usize,
        points as usize,
        sum_of(path, &v, "single")?,
        sum_of(path, &v, "pairs")?,
    )
    .map_err(|e| bad(path, e))?;
    let header = Header {
        measure,
        kernel,
        weights,
        n,
        d,
        blocks,
    };
    Ok((header, block, part))
}

/// The first field in which two headers differ, for the refusal.
fn mismatch(a: &Header, b: &Header) -> String {
    let pairs = [
        ("n", a.n.to_string(), b.n.to_string()),
        ("d", a.d.to_string(), b.d.to_string()),
        ("measure", a.measure.clone(), b.measure.clone()),
        ("kernel", a.kernel.clone(), b.kernel.clone()),
        ("weights", a.weights.to_string(), b.weights.to_string()),
        ("blocks", a.blocks.to_string(), b.blocks.to_string()),
    ];
    pairs
        .into_iter()
        .find(|(_, x, y)| x != y)
        .map_or_else(String::new, |(k, x, y)| {
            format!("{k} = {y}, but the first partial has {k} = {x}")
        })
}

/// Run `ldc combine`.
pub fn run(args: CombineArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let mut first: Option<(Header, L2Partial)> = None;
    let mut seen = BTreeSet::new();
    for path in &args.partials {
        let (h, block, part) = read(path)?;
        if !seen.insert(block) {
            return Err(bad(
                path,
                format!("block pair {},{} given twice", block.0, block.1),
            ));
        }
        match &mut first {
            None => first = Some((h, part)),
            Some((h0, total)) => {
                if *h0 != h {
                    return Err(bad(path, mismatch(h0, &h)));
                }
                total.merge(&part).map_err(|e| bad(path, e))?;
            }
        }
    }
    let Some((h, total)) = first else {
        return Err(CliError::usage("ldc combine: no partial files given"));
    };
    for i in 0..h.blocks {
        for j in i..h.blocks {
            if !seen.contains(&(i, j)) {
                return Err(CliError::usage(format!(
                    "ldc combine: incomplete set: block pair {i},{j} is missing ({} of the {} pairs I <= J of --blocks {} given)",
                    seen.len(),
                    h.blocks * (h.blocks + 1) / 2,
                    h.blocks
                )));
            }
        }
    }
    let v = total
        .finish(h.n as usize)
        .map_err(|e| CliError::usage(format!("ldc combine: {e}")))?;
    let measure = Measure::from_str(&h.measure, false)
        .map_err(|_| CliError::usage(format!("ldc combine: unknown measure {}", h.measure)))?;
    let squared = v.squared();
    let (value, sq) = match args.form {
        Form::Squared => (squared, true),
        Form::Scipy if v.kind.scipy_squared() => (squared, true),
        Form::Scipy | Form::Root => (v.root(), false),
    };
    let w = total.weights();
    let report = Report {
        method: Some("exact-pairs"),
        weights: (*w != ldcurves::discrepancy::Weights::Classical).then(|| weights_json(w)),
        ..Report::exact(measure.name(), h.n as usize, h.d as usize, value, sq)
    };
    write_json(out, &report)
}
