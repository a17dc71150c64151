//! Measures of a path on a map (docs/MATH.md section 9): the length share
//! of every free cell, and the curve discrepancy relative to the domain
//!
//! ```text
//! D_Omega(C) = sup over boxes B of | l(C ∩ B) / l(C) - |Omega ∩ B| / |Omega| |,
//! ```
//!
//! the curve discrepancy of the paper's eq. 8 with the free area in place
//! of the volume: *star* for boxes anchored at the lower-left corner of the
//! map, *extreme* for every box. Both are exact (docs/floorplans.md,
//! "Discrepancy relative to the domain"): the star value from the exact
//! extremes of the anchored local discrepancy on every cell of the grid cut
//! by the grid lines and the vertex coordinates (`model`), the extreme value
//! by a branch and bound over those cells with exactly solved leaves
//! (`extreme`). Boxes are open, closed or half-open; the attaining box is
//! returned so that the value can be checked ([`local_discrepancy`]).

mod area;
mod cuts;
mod extreme;
mod model;
mod path;
mod problem;
mod shares;
mod star;

pub use path::{segment_in_free, SNAP};
pub use shares::{cell_shares, cell_shares_runs, CellShare, CellShares};

pub use ldc_discrepancy::{Bounds, CurveMeasure};

use crate::error::MeasureError;
use crate::FloorMap;
use cuts::{Ext, Span};
use ldc_core::{Budget, Par};
use problem::Problem;

pub(crate) use ldc_core::search::same;

/// Largest number of cut cells (`x cells * y cells`) the extreme
/// discrepancy keeps bounds for (about 180 MB of bounds at this size).
pub const MAX_CUT_CELLS: usize = 1 << 23;

/// Options of [`domain_discrepancy`].
#[derive(Clone, Debug, Default)]
pub struct DiscrepancyOptions {
    /// Limits; a unit of work is one cut cell solved (star) or one branch
    /// and bound node (extreme). On expiry the result holds the bounds
    /// reached with `exact = false`.
    pub budget: Budget,
    /// Threads (the result does not depend on them).
    pub par: Par,
}

/// An axis-parallel box with open or closed sides and its local
/// discrepancy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalBox {
    /// Lower-left corner (map coordinates).
    pub lo: [f64; 2],
    /// Upper-right corner.
    pub hi: [f64; 2],
    /// Whether the lower side of each axis belongs to the box.
    pub lo_closed: [bool; 2],
    /// Whether the upper side of each axis belongs to the box.
    pub hi_closed: [bool; 2],
    /// `l(C ∩ B)/l(C) - |Omega ∩ B|/|Omega|` (positive: more length than area).
    pub value: f64,
}

/// The name of the algorithm in [`Bounds::method`].
const METHOD: &str = "floor cuts";

/// A discrepancy relative to the domain, with the box that attains the
/// lower bound.
#[derive(Clone, Debug, PartialEq)]
pub struct DomainDiscrepancy {
    /// `[lower, upper]`, exact unless the budget ran out (then `stopped`
    /// says why); `work` counts cut cells and extreme nodes.
    pub bounds: Bounds,
    /// A box whose `|value|` is `bounds.lower`.
    pub attained: LocalBox,
}

/// Star or extreme discrepancy of the polyline through `vertices` (map
/// coordinates) relative to the map's free space (module docs).
///
/// ```
/// use ldc_floor::{domain_discrepancy, CurveMeasure, DiscrepancyOptions, FloorMap, TextOptions};
/// // An L-shaped room; the path runs along the bottom row only.
/// let m = FloorMap::from_text("#.\n..\n", &TextOptions::default()).unwrap();
/// let o = DiscrepancyOptions::default();
/// let d = domain_discrepancy(&m, &[[0.0, 0.5], [2.0, 0.5]], CurveMeasure::Star, &o).unwrap();
/// // the box [0, 2] x [0, 0.5] holds all the length and 1/3 of the area
/// assert!(d.bounds.exact && (d.bounds.upper - 2.0 / 3.0).abs() < 1e-15);
/// let e = domain_discrepancy(&m, &[[0.0, 0.5], [2.0, 0.5]], CurveMeasure::Extreme, &o).unwrap();
/// // a thin box around the path holds all the length and no area
/// assert!(e.bounds.exact && (e.bounds.upper - 1.0).abs() < 1e-15);
/// ```
pub fn domain_discrepancy(
    map: &FloorMap,
    vertices: &[[f64; 2]],
    measure: CurveMeasure,
    options: &DiscrepancyOptions,
) -> Result<DomainDiscrepancy, MeasureError> {
    let problem = Problem::new(map, vertices)?;
    let meter = options.budget.start();
    let keep = measure == CurveMeasure::Extreme;
    let cells = problem.xs.cells() * problem.ys.cells();
    if keep && cells > MAX_CUT_CELLS {
        return Err(MeasureError::TooLarge {
            what: "the exact extreme discrepancy",
            cells,
            max: MAX_CUT_CELLS,
        });
    }
    let pass = options
        .par
        .install(|| star::pass(&problem, keep, options.par, &meter))?;
    let star_box = star_box(map, &problem, &pass.best);
    if measure == CurveMeasure::Star || pass.stop.is_some() {
        let exact = pass.stop.is_none() && measure == CurveMeasure::Star;
        let lower = pass.best.value.abs();
        let bounds = Bounds {
            stopped: pass.stop,
            ..if exact {
                Bounds::exact(lower, METHOD)
            } else {
                Bounds::new(lower, 1.0, false, METHOD)
            }
        };
        return Ok(DomainDiscrepancy {
            bounds: bounds.with_work(cells as u64),
            attained: star_box,
        });
    }
    let Some(grid) = pass.grid else {
        return Ok(DomainDiscrepancy {
            bounds: Bounds::new(star_box.value.abs(), 1.0, false, METHOD).with_work(cells as u64),
            attained: star_box,
        });
    };
    let r = options
        .par
        .install(|| extreme::solve(&problem, &grid, star_box.value.abs(), options.par, &meter))?;
    let attained = match r.best {
        Some(b) => to_local_box(map, b.lo, b.hi, problem.box_value(b.lo, b.hi)),
        None => star_box,
    };
    let lower = attained.value.abs();
    let bounds = Bounds {
        stopped: r.stop,
        // the search's bound covers the box found; a discrepancy is at most 1
        ..if r.exact {
            Bounds::exact(lower, METHOD)
        } else {
            Bounds::new(lower, r.upper.max(lower).min(1.0), false, METHOD)
        }
    };
    Ok(DomainDiscrepancy {
        bounds: bounds.with_work((cells + r.nodes) as u64),
        attained,
    })
}

/// The extended coordinate of `v` in the closure of `span`.
fn ext_in(span: Span, v: f64) -> Ext {
    if same(v, span.lo.x) {
        span.lo
    } else if same(v, span.hi.x) {
        span.hi
    } else {
        Ext { x: v, plus: true }
    }
}

fn star_box(map: &FloorMap, problem: &Problem, b: &star::Best) -> LocalBox {
    let lo = [
        Ext {
            x: problem.xs.cuts[0],
            plus: false,
        },
        Ext {
            x: problem.ys.cuts[0],
            plus: false,
        },
    ];
    let hi = [
        ext_in(problem.xs.span(b.cell.0), b.at[0]),
        ext_in(problem.ys.span(b.cell.1), b.at[1]),
    ];
    to_local_box(map, lo, hi, problem.box_value(lo, hi))
}

fn to_local_box(map: &FloorMap, lo: [Ext; 2], hi: [Ext; 2], value: f64) -> LocalBox {
    let m = |e: [Ext; 2]| map.grid_point(e[0].x, e[1].x);
    LocalBox {
        lo: m(lo),
        hi: m(hi),
        lo_closed: [!lo[0].plus, !lo[1].plus],
        hi_closed: [hi[0].plus, hi[1].plus],
        value,
    }
}

/// The local discrepancy `l(C ∩ B)/l(C) - |Omega ∩ B|/|Omega|` of one box,
/// computed directly (clipping every segment, the free area by prefix
/// counts). Box sides within [`SNAP`] cell units of a cut line of the path
/// (a grid line or a vertex coordinate) are put on it, so that a box
/// reported by [`domain_discrepancy`] evaluates to its value.
pub fn local_discrepancy(
    map: &FloorMap,
    vertices: &[[f64; 2]],
    b: &LocalBox,
) -> Result<f64, MeasureError> {
    let problem = Problem::new(map, vertices)?;
    let snap = |axis: &cuts::Axis, v: f64| {
        let k = axis.cuts.partition_point(|&c| c < v);
        [k.checked_sub(1), Some(k)]
            .into_iter()
            .flatten()
            .filter_map(|k| axis.cuts.get(k).copied())
            .find(|&c| (c - v).abs() <= SNAP)
            .unwrap_or(v)
    };
    let lo = map.to_cell_units(b.lo);
    let hi = map.to_cell_units(b.hi);
    let ext = |axis: &cuts::Axis, v: f64, plus: bool| Ext {
        x: snap(axis, v),
        plus,
    };
    let elo = [
        ext(&problem.xs, lo[0], !b.lo_closed[0]),
        ext(&problem.ys, lo[1], !b.lo_closed[1]),
    ];
    let ehi = [
        ext(&problem.xs, hi[0], b.hi_closed[0]),
        ext(&problem.ys, hi[1], b.hi_closed[1]),
    ];
    Ok(problem.box_value(elo, ehi))
}

#[cfg(test)]
mod tests;
