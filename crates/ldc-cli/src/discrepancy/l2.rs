//! The L2 family on the command line (docs/qmc.md): the kernel and its
//! weights (`--measure`, `--alpha`, `--weights`, `--order-weights`), the
//! exact sum (`--exact`), every prefix (`--prefix`), and one block pair's
//! exact partial for a scheduler (`--block I,J --blocks B --partial-out P`;
//! `ldc combine` merges them, [`super::combine`]).

use super::report::Report;
use super::{DiscrepancyArgs, Measure};
use crate::CliError;
use ldcurves::discrepancy::{
    l2_algorithm, l2_cost_estimate_with, l2_evaluate_in_place, l2_prefix, L2Kind, L2Method,
    L2Partial, PointSet, Weights,
};
use ldcurves::{Meter, Par};
use serde_json::{json, Value};
use std::path::Path;

/// Version of the partial-file format (`ldc combine` refuses others).
pub const PARTIAL_VERSION: u32 = 1;
/// The `format` field of a partial file.
pub const PARTIAL_FORMAT: &str = "ldc-l2-partial";

/// The kernel of an L2 `--measure` (with `--alpha` for `periodic`).
pub fn kind_of(args: &DiscrepancyArgs) -> Result<Option<L2Kind>, CliError> {
    let kind = match args.measure {
        Measure::L2Star => L2Kind::L2Star,
        Measure::Centered => L2Kind::Centered,
        Measure::WrapAround => L2Kind::WrapAround,
        Measure::Mixture => L2Kind::Mixture,
        Measure::Unanchored => L2Kind::Unanchored,
        Measure::Symmetric => L2Kind::Symmetric,
        Measure::Periodic => L2Kind::periodic(args.alpha.unwrap_or(2))
            .map_err(|e| CliError::usage(format!("--alpha: {e}")))?,
        _ => return Ok(None),
    };
    if args.alpha.is_some() && args.measure != Measure::Periodic {
        return Err(CliError::usage(format!(
            "--alpha belongs to --measure periodic (the Bernoulli polynomial B_alpha), not --measure {}",
            args.measure.name()
        )));
    }
    Ok(Some(kind))
}

/// A comma-separated list of numbers.
fn numbers(flag: &str, text: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|t| {
            t.trim().parse::<f64>().map_err(|_| {
                CliError::usage(format!(
                    "{flag} {text}: {t:?} is not a number (a comma-separated list, one weight per coordinate)"
                ))
            })
        })
        .collect()
}

/// `--weights` (product weights) and `--order-weights` (POD's `Gamma_l`).
pub fn weights_of(args: &DiscrepancyArgs) -> Result<Weights, CliError> {
    match (&args.weights, &args.order_weights) {
        (None, None) => Ok(Weights::Classical),
        (Some(w), None) => Ok(Weights::Product(numbers("--weights", w)?)),
        (Some(w), Some(o)) => Ok(Weights::Pod {
            product: numbers("--weights", w)?,
            order: numbers("--order-weights", o)?,
        }),
        (None, Some(_)) => Err(CliError::usage(
            "--order-weights needs --weights (POD weights: gamma_k per coordinate and Gamma_l per projection order)",
        )),
    }
}

/// The weights as JSON (in reports and partial files).
pub fn weights_json(w: &Weights) -> Value {
    match w {
        Weights::Classical => json!("classical"),
        Weights::Product(g) => json!({ "product": g }),
        Weights::Pod { product, order } => json!({ "product": product, "order": order }),
    }
}

/// The inverse of [`weights_json`].
pub fn weights_from_json(v: &Value) -> Option<Weights> {
    let list =
        |v: &Value| -> Option<Vec<f64>> { v.as_array()?.iter().map(Value::as_f64).collect() };
    if v.as_str() == Some("classical") {
        return Some(Weights::Classical);
    }
    let product = list(v.get("product")?)?;
    match v.get("order") {
        None => Some(Weights::Product(product)),
        Some(o) => Some(Weights::Pod {
            product,
            order: list(o)?,
        }),
    }
}

/// The squared value in the form `--form` asks for.
fn shown(args: &DiscrepancyArgs, squared: f64, kind: L2Kind) -> (f64, bool) {
    super::dispatch::form(args, squared, kind.scipy_squared())
}

/// Every L2 measure of a point set.
pub fn points(
    args: &DiscrepancyArgs,
    kind: L2Kind,
    p: &mut PointSet,
    par: Par,
    meter: &Meter,
    err: &dyn Fn(ldcurves::discrepancy::DiscrepancyError) -> CliError,
) -> Result<Report, CliError> {
    let w = weights_of(args)?;
    let (n, d) = (p.n(), p.d());
    let method = if args.exact || args.prefix {
        L2Method::Exact
    } else {
        L2Method::Auto
    };
    let mut est = l2_cost_estimate_with(n, d, kind, &w, method, par);
    if args.prefix {
        // the prefix pass sums the same pairs, one superaccumulator per row
        est *= 2;
    }
    super::dispatch::fits_budget(args, est, meter, par)?;
    let name = args.measure.name();
    if args.prefix {
        let all = l2_prefix(p, kind, &w, par).map_err(err)?;
        let last = all.last().map_or(0.0, |v| v.to_f64());
        let (v, sq) = shown(args, last, kind);
        let values = all
            .iter()
            .map(|v| shown(args, v.to_f64(), kind).0)
            .collect();
        return Ok(Report {
            method: Some("exact-pairs"),
            prefix: Some(values),
            weights: Some(weights_json(&w)),
            ..Report::exact(name, n, d, v, sq)
        });
    }
    // the rows may be reordered: a 2D sweep sorts them, not a copy
    let v = l2_evaluate_in_place(p, kind, &w, method, par).map_err(err)?;
    let (value, sq) = shown(args, v.squared(), kind);
    Ok(Report {
        method: Some(l2_algorithm(kind, &w, n, d, method)),
        weights: (w != Weights::Classical).then(|| weights_json(&w)),
        ..Report::exact(name, n, d, value, sq)
    })
}

/// `--block I,J`: the block indices, checked against `--blocks`.
fn block_pair(text: &str, blocks: usize) -> Result<(usize, usize), CliError> {
    let bad = || {
        CliError::usage(format!(
            "--block {text}: two block indices I,J with 0 <= I <= J < --blocks {blocks}"
        ))
    };
    let mut it = text.split(',').map(|t| t.trim().parse::<usize>());
    let (Some(Ok(i)), Some(Ok(j)), None) = (it.next(), it.next(), it.next()) else {
        return Err(bad());
    };
    if i > j || j >= blocks {
        return Err(bad());
    }
    Ok((i, j))
}

/// Rows of block `b` of `blocks` over `n` rows (contiguous, sizes differing by at most one).
pub fn block_rows(b: usize, blocks: usize, n: usize) -> std::ops::Range<usize> {
    b * n / blocks..(b + 1) * n / blocks
}

/// `--block I,J --blocks B --partial-out P`: write the exact partial of one
/// block pair of the points to `P` and print `{"partial", "block",
/// "blocks", "measure", "n", "d", "rows"}`.
pub fn write_partial(
    args: &DiscrepancyArgs,
    p: &PointSet,
    block: &str,
    par: Par,
    err: &dyn Fn(ldcurves::discrepancy::DiscrepancyError) -> CliError,
) -> Result<Value, CliError> {
    let kind = kind_of(args)?.ok_or_else(|| {
        CliError::usage(format!(
            "--block: block partials are for the L2 family (--measure l2-star, centered, wrap-around, mixture, unanchored, symmetric, periodic), not --measure {}",
            args.measure.name()
        ))
    })?;
    if args.prefix || args.exact {
        return Err(CliError::usage(
            "--block: a partial is always exact; --prefix and --exact belong to a whole evaluation",
        ));
    }
    let w = weights_of(args)?;
    let (n, d) = (p.n(), p.d());
    let blocks = args
        .blocks
        .ok_or_else(|| CliError::usage("--block needs --blocks B (the number of blocks)"))?;
    if blocks == 0 || blocks > n {
        return Err(CliError::usage(format!(
            "--blocks {blocks}: between 1 and the number of points ({n})"
        )));
    }
    let out = args.partial_out.as_deref().ok_or_else(|| {
        CliError::usage("--block needs --partial-out FILE (where the partial sums go)")
    })?;
    let (i, j) = block_pair(block, blocks)?;
    let rows = |b| {
        let r = block_rows(b, blocks, n);
        PointSet::from_slice(&p.data()[r.start * d..r.end * d], d).map_err(err)
    };
    let part = if i == j {
        L2Partial::single_block(&rows(i)?, kind, &w, par)
    } else {
        L2Partial::pair_block(&rows(i)?, &rows(j)?, kind, &w, par)
    }
    .map_err(err)?;
    let (s1, s2) = part.sums();
    let file = json!({
        "format": PARTIAL_FORMAT,
        "version": PARTIAL_VERSION,
        "measure": args.measure.name(),
        "kernel": kind.scipy_name(),
        "weights": weights_json(&w),
        "n": n,
        "d": d,
        "blocks": blocks,
        "block": [i, j],
        "points": part.points(),
        "single": s1.chunks(),
        "pairs": s2.chunks(),
    });
    write_file(out, &file)?;
    Ok(json!({
        "partial": out.display().to_string(),
        "measure": args.measure.name(),
        "n": n,
        "d": d,
        "blocks": blocks,
        "block": [i, j],
    }))
}

fn write_file(path: &Path, v: &Value) -> Result<(), CliError> {
    let text = serde_json::to_string(v).map_err(|e| CliError::failure(e.to_string()))?;
    std::fs::write(path, text + "\n")
        .map_err(|e| CliError::failure(format!("--partial-out {}: {e}", path.display())))
}
