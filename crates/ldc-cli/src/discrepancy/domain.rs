//! `ldc discrepancy --domain grid:FILE`: the curve discrepancy of a path
//! relative to the free space `Omega` of a floor plan (docs/MATH.md
//! section 9),
//!
//! ```text
//! D_Omega(C) = sup over boxes B of | l(C ∩ B)/l(C) - |Omega ∩ B|/|Omega| |,
//! ```
//!
//! `--measure star` over the boxes anchored at the map's lower-left
//! corner, `--measure extreme` over every axis-parallel box; both exact.
//! The path is read with `--as polyline` in map coordinates (the columns
//! `x1, x2` of `ldc curve --space grid:FILE`).
//!
//! Output: `{"measure", "domain", "map", "n", "d", "value", "lower",
//! "upper", "exact", "squared", "box"}` (and `"stopped"`, the library's
//! reason, `"time"`, `"work"` or `"cancelled"`, when the computation
//! stopped early: then `[lower, upper]` brackets the value), `box` the
//! box attaining `lower`: `lo`, `hi` (map coordinates), `lo_closed`,
//! `hi_closed` (per axis, whether that side belongs to the box) and
//! `local`, its signed local discrepancy (positive: more length than
//! area).

use super::{DiscrepancyArgs, InputKind, Measure};
use crate::floor::{load_map, map_json, path_error, read_path};
use crate::output::write_json;
use crate::progress::Progress;
use crate::CliError;
use ldcurves::floor::{domain_discrepancy, CurveMeasure, DiscrepancyOptions, LocalBox};
use ldcurves::{Budget, Par};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// The JSON report.
#[derive(Debug, Serialize)]
struct DomainReport {
    measure: &'static str,
    domain: String,
    map: serde_json::Value,
    n: usize,
    d: usize,
    value: f64,
    lower: f64,
    upper: f64,
    exact: bool,
    squared: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    stopped: Option<&'static str>,
    #[serde(rename = "box")]
    attained: BoxReport,
}

/// The attaining box.
#[derive(Debug, Serialize)]
struct BoxReport {
    lo: [f64; 2],
    hi: [f64; 2],
    lo_closed: [bool; 2],
    hi_closed: [bool; 2],
    local: f64,
}

impl From<LocalBox> for BoxReport {
    fn from(b: LocalBox) -> Self {
        BoxReport {
            lo: b.lo,
            hi: b.hi,
            lo_closed: b.lo_closed,
            hi_closed: b.hi_closed,
            local: b.value,
        }
    }
}

/// Run `ldc discrepancy` relative to the floor plan in `file`.
pub fn run(
    args: &DiscrepancyArgs,
    file: &Path,
    par: Par,
    budget: &Budget,
    show_progress: bool,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    if args.kind != InputKind::Polyline {
        return Err(CliError::usage(
            "--as points: relative to a floor plan (--domain grid:FILE) the measures are of paths; use --as polyline",
        ));
    }
    let measure = match args.measure {
        Measure::Star => CurveMeasure::Star,
        Measure::Extreme => CurveMeasure::Extreme,
        m => {
            return Err(CliError::usage(format!(
                "--measure {}: relative to a floor plan (--domain grid:FILE) star and extreme are defined (for the length in each free cell, see `ldc floor-shares`)",
                m.name()
            )));
        }
    };
    let map = load_map("--domain", file, args.domain.cell)?;
    let meter = budget.start();
    let progress = Progress::timer(show_progress, budget.time_limit(), args.measure.name());
    let path = read_path(&args.input, args.header, &meter)?;
    let options = DiscrepancyOptions {
        budget: meter.budget_left(),
        par,
    };
    let r = domain_discrepancy(&map, &path.vertices, measure, &options)
        .map_err(|e| path_error(&path, &map, e))?;
    progress.finish();
    let b = r.bounds;
    let report = DomainReport {
        measure: args.measure.name(),
        domain: args.domain.domain.to_string(),
        map: map_json(&map),
        n: path.vertices.len(),
        d: 2,
        value: b.value(),
        lower: b.lower,
        upper: b.upper,
        exact: b.exact,
        squared: false,
        stopped: b.stopped.map(|s| s.name()),
        attained: r.attained.into(),
    };
    write_json(out, &report)
}
