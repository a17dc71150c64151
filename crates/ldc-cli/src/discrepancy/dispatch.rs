//! From the table read to the library call and its [`Report`]: points or a
//! polyline, one function per family of measures.

use super::report::Report;
use super::{DiscrepancyArgs, Form, Measure, StarMethodArg};
use crate::input::Table;
use crate::CliError;
use ldcurves::discrepancy::{
    curve_discrepancy, dispersion, ergodic_cost_estimate, ergodic_points, ergodic_polyline,
    star_discrepancy, CurveMeasure, CurveOptions, DiscrepancyError, DispersionOptions,
    ErgodicInput, ErgodicParams, PointSet, Polyline, StarMethod, StarOptions,
};
use ldcurves::ArcLengthError;
use ldcurves::{Meter, Par};
use std::time::Duration;

/// Default `--gap` of the star bounds on points.
const STAR_GAP: f64 = 0.01;
/// Default `--gap` of the dispersion's bounds (`d >= 3`).
const DISPERSION_GAP: f64 = 1e-3;
/// Default `--gap` of certified curve bounds.
const CURVE_GAP: f64 = 1e-4;

/// A library error as a command-line error, with the file position of the
/// point or vertex it names.
pub(super) fn lib_err(t: &Table, e: DiscrepancyError) -> CliError {
    match e {
        DiscrepancyError::NonFinite { point, coord, .. }
        | DiscrepancyError::OutsideCube { point, coord, .. } => {
            CliError::usage(format!("{}: {e}", t.locate(point, coord)))
        }
        DiscrepancyError::Par(_) | DiscrepancyError::Internal(_) => {
            CliError::failure(e.to_string())
        }
        // the flag that gave them, not the input file
        DiscrepancyError::InvalidWeights { name, detail } => {
            CliError::usage(format!("--{}: {detail}", name.replace(' ', "-")))
        }
        _ => CliError::usage(format!("{}: {e}", t.source)),
    }
}

/// Refuse up front (exit 1, one line) a measure without bounds (the L2
/// family, the ergodic metric) whose estimated cost exceeds the time left:
/// it could not honour `--budget` and has nothing to return when stopped.
pub(super) fn fits_budget(
    args: &DiscrepancyArgs,
    estimate: Duration,
    meter: &Meter,
    par: Par,
) -> Result<(), CliError> {
    let Some(left) = meter.remaining() else {
        return Ok(());
    };
    if estimate <= left {
        return Ok(());
    }
    Err(CliError::failure(format!(
        "--measure {}: estimated {:.3} s on {} thread(s), more than the {:.3} s left of --budget {}; \
         raise --budget (inf: no limit) or --threads, or use fewer points",
        args.measure.name(),
        estimate.as_secs_f64(),
        par.threads(),
        left.as_secs_f64(),
        args.budget,
    )))
}

/// The squared value in the form `--form` asks for: `(value, squared)`.
pub(super) fn form(args: &DiscrepancyArgs, squared: f64, scipy_squared: bool) -> (f64, bool) {
    match args.form {
        Form::Squared => (squared, true),
        Form::Scipy if scipy_squared => (squared, true),
        Form::Scipy | Form::Root => (squared.max(0.0).sqrt(), false),
    }
}

/// Every measure of a point set.
pub fn points(
    args: &DiscrepancyArgs,
    mut table: Table,
    par: Par,
    meter: &Meter,
) -> Result<Report, CliError> {
    // the coordinates move into the point set (no copy of a large input)
    let data = std::mem::take(&mut table.data);
    let t = &table;
    let mut p = PointSet::new(data, t.d).map_err(|e| lib_err(t, e))?;
    let (n, d) = (p.n(), p.d());
    if let Some(kind) = super::l2::kind_of(args)? {
        return super::l2::points(args, kind, &mut p, par, meter, &|e| lib_err(t, e));
    }
    if args.prefix || args.exact || args.weights.is_some() || args.order_weights.is_some() {
        return Err(CliError::usage(format!(
            "--prefix, --exact, --weights and --order-weights belong to the L2 family (--measure l2-star, centered, wrap-around, mixture, unanchored, symmetric, periodic), not --measure {}",
            args.measure.name()
        )));
    }
    match args.measure {
        Measure::Ergodic => {
            let params = ErgodicParams { modes: args.modes };
            let est = ergodic_cost_estimate(n, d, params, ErgodicInput::Points, par);
            fits_budget(args, est, meter, par)?;
            let v = ergodic_points(&p, params, par).map_err(|e| lib_err(t, e))?;
            let (v, sq) = form(args, v, true);
            Ok(Report::exact("ergodic", n, d, v, sq))
        }
        Measure::Star => star_points(args, t, &p, par, meter),
        Measure::Dispersion => {
            let opts = DispersionOptions {
                gap: args.gap.unwrap_or(DISPERSION_GAP),
                budget: meter.budget_left(),
                par,
            };
            let r = dispersion(&p, &opts).map_err(|e| lib_err(t, e))?;
            Ok(Report {
                point: Some(r.point),
                ..Report::of_bounds("dispersion", (n, d), &r.bounds)
            })
        }
        Measure::Extreme => Err(CliError::usage(
            "--measure extreme is implemented for curves only; use --as polyline",
        )),
        // the L2 family returned above
        _ => Err(CliError::failure(format!(
            "internal error: --measure {} has no point-set evaluation",
            args.measure.name()
        ))),
    }
}

/// `--block I,J`: one block pair's exact partial (see [`super::l2::write_partial`]).
pub fn partial(
    args: &DiscrepancyArgs,
    mut table: Table,
    block: &str,
    par: Par,
) -> Result<serde_json::Value, CliError> {
    if args.kind != super::InputKind::Points {
        return Err(CliError::usage(
            "--block: partials are of point sets (--as points)",
        ));
    }
    let data = std::mem::take(&mut table.data);
    let t = &table;
    let p = PointSet::new(data, t.d).map_err(|e| lib_err(t, e))?;
    super::l2::write_partial(args, &p, block, par, &|e| lib_err(t, e))
}

fn star_points(
    args: &DiscrepancyArgs,
    t: &Table,
    p: &PointSet,
    par: Par,
    meter: &Meter,
) -> Result<Report, CliError> {
    let method = match args.method {
        StarMethodArg::Exact => StarMethod::Exact,
        StarMethodArg::Bounds => StarMethod::Bounds,
        StarMethodArg::Heuristic => StarMethod::Heuristic,
        StarMethodArg::Auto => StarMethod::Auto,
    };
    let opts = StarOptions {
        method,
        gap: args.gap.unwrap_or(STAR_GAP),
        budget: meter.budget_left(),
        par,
        seed: args.seed,
        ..StarOptions::default()
    };
    let b = star_discrepancy(p, &opts).map_err(|e| lib_err(t, e))?;
    Ok(Report::of_bounds("star", (p.n(), p.d()), &b))
}

/// The polyline through the rows, jumps (equal `s`) left open
/// ([`Polyline::from_rows`], the curve-CSV contract).
fn polyline_of(t: &Table) -> Result<Polyline, CliError> {
    Polyline::from_rows(t.s.as_deref(), &t.data, t.d).map_err(|e| match e {
        DiscrepancyError::ZeroLength => CliError::usage(format!(
            "{}: {e} ({} rows read; a polyline needs two distinct consecutive rows)",
            t.source,
            t.n()
        )),
        DiscrepancyError::ArcLength(
            ArcLengthError::NonFinite { row, .. } | ArcLengthError::Decreasing { row, .. },
        ) => CliError::usage(format!("{}: {e}", t.locate_s(row))),
        e => lib_err(t, e),
    })
}

/// Every measure of a polyline.
pub fn polyline(
    args: &DiscrepancyArgs,
    t: &Table,
    par: Par,
    meter: &Meter,
) -> Result<Report, CliError> {
    let c = polyline_of(t)?;
    let nd = (t.n(), t.d);
    let with_segments = |r: Report| Report {
        segments: Some(c.segments()),
        ..r
    };
    let measure = match args.measure {
        Measure::Star => CurveMeasure::Star,
        Measure::Extreme => CurveMeasure::Extreme,
        Measure::Ergodic => {
            let params = ErgodicParams { modes: args.modes };
            let est = ergodic_cost_estimate(c.segments(), t.d, params, ErgodicInput::Polyline, par);
            fits_budget(args, est, meter, par)?;
            let v = ergodic_polyline(&c, params, par).map_err(|e| lib_err(t, e))?;
            let (v, sq) = form(args, v, true);
            return Ok(with_segments(Report::exact("ergodic", nd.0, nd.1, v, sq)));
        }
        m => {
            return Err(CliError::usage(format!(
                "--measure {} is defined for point sets; use --as points (curves: star, extreme, ergodic)",
                m.name()
            )));
        }
    };
    // the time left bounds the work; no separate cell limit
    let opts = CurveOptions {
        gap: args.gap.unwrap_or(CURVE_GAP),
        par,
        budget: meter.budget_left(),
    };
    let b = curve_discrepancy(&c, measure, &opts).map_err(|e| lib_err(t, e))?;
    Ok(with_segments(Report::of_bounds(
        args.measure.name(),
        nd,
        &b,
    )))
}
