//! Exact extreme (any box) discrepancy of a 2D polyline, paper eq. 8:
//! `D = sup over boxes B = [c1, r1] x [c2, r2] of |l(B)/L - vol(B)|`, boxes
//! open, closed or half-open.
//!
//! # Mathematics
//!
//! *Strips.* For a fixed horizontal strip `c2 <= y <= r2` let `G(x)` be the
//! length of the curve inside the strip and left of `x`. Then
//! `l(B) = G(r1) - G(c1)` and `F = l/L - vol = phi(r1) - phi(c1)` with
//! `phi(x) = G(x)/L - h x`, `h = r2 - c2`. `G` is piecewise linear in `x`
//! (breakpoints: clipped segment ends; steps: vertical segments), so the best
//! `(c1, r1)` of a strip is a max-difference (and min-difference) scan over
//! the breakpoints of `phi`, `O(k log k)` ([`scan()`]).
//!
//! *Extended coordinates and cells.* Every coordinate lives on the extended
//! line where a value `v` has two copies `v^- < v^+` ([`Ext`], the
//! convention of [`ldc_core::search`]): a segment lying in the line `x = v` is in `[c1, r1]` iff
//! `c1 < v < r1` there, so `[0^-, 1^+]` holds every closed, open and
//! half-open box and every limit of boxes. Cut each axis at the vertex
//! coordinates (with 0 and 1): the cells are the open intervals between
//! consecutive cuts (whose closures end at `lo^+` and `hi^-`, the limits
//! from inside) and the two points `0^-`, `1^+`; their closures cover the
//! extended line. A box is a choice of one cell for each of the four
//! parameters `(c1, r1, c2, r2)`.
//!
//! *Bounds.* `l` is monotone under inclusion of boxes (docs/MATH.md section 2.5,
//! the bracketing), so over all strips with `c2` in a range of cells and `r2`
//! in another, `F <= scan(outer strip, h_min)` and
//! `-F <= -scan(inner strip, h_max)`: a proven bound of a whole family of
//! strips with one scan, and the scan at one strip of the family is an
//! attained value. A best-first branch and bound over pairs of cell ranges
//! (first for `(c2, r2)`, then on the transposed curve for `(c1, r1)`)
//! leaves the few cell pairs whose bound exceeds the best attained value.
//!
//! *Exact cells.* A surviving 4D cell (a `(c1, r1)` cell pair times a
//! `(c2, r2)` cell pair) is solved exactly. By inclusion-exclusion
//! `l = sum over corners of +-S(corner)` with `S(a, b) = l([0, a] x [0, b])`
//! (docs/MATH.md section 2.6: piecewise linear, kinks on the vertex lines and on the
//! segments). Inside a cell no vertex line passes, so a corner's `S` is affine
//! except for the segments crossing the corner's 2D cell (each adds one
//! oblique kink plane); `F = affine - w1 w2` on every piece of that
//! arrangement. The quadratic part is a saddle on any face whose image in
//! `(w1, w2)` is two-dimensional and constant along some direction otherwise,
//! so the maximum of `|F|` over the cell is at a vertex of the arrangement or
//! at the critical point of `F` on an edge (the argument of the cell
//! engine, `curve::cells`). We
//! enumerate every line through three of the planes (cell facets and kinks),
//! its breakpoints with the other planes, and the critical point of the
//! quadratic on every piece.
//!
//! Some maxima genuinely need the edges with two or three sliding corners
//! (for example a `V` whose two arms carry the top corners of the best box,
//! or the largest box avoiding a closed diamond), which a scan over fixed
//! strips alone would miss; the exact cells catch them.
//!
//! *Cost.* The 4D cells stay inside cells of the vertex grid, so each
//! corner's function is modelled once per grid cell ([`Grid2`]: the affine
//! sum of the segments not crossing the grid cell, and the few that cross);
//! a row of the grid (one y cell, every x cell) costs two strip scans for
//! `S` at its vertices plus the crossings ([`grid_row`]). A sub-cell's model
//! then only re-examines the segments crossing its grid cells, and the model
//! bound of an elementary pair is `O(1)` ([`root_bound`]). For a surviving
//! `(c2, r2)` pair the x cell pairs passing the localised strip bounds are
//! listed output-sensitively (max trees over the per-cell `phi` ranges,
//! [`MaxTree`]) and kept only if their model bound exceeds the best value.
//!
//! Every value reported is `|F|` of an actual (extended) box; pruning uses a
//! rounding tolerance of [`TOL`]. Both searches are problems of the
//! workspace's one best-first driver ([`ldc_core::search`]): batches of a
//! fixed size merged in order, so the result does not depend on the thread
//! count.
//!
//! *Files.* `scan` (the strip scans), `strips` (phase 1: the search over
//! strip pairs), `candidates` (phases 1 and 2: both axes, the grid rows,
//! the candidate 4D cells), `grid` (the corner models of the grid cells),
//! `cell4` (the exact solver of one 4D cell), `cells` (phase 3: the search
//! over 4D cells); here the budget shared by the phases and the entry
//! point.

mod candidates;
mod cell4;
mod cells;
mod grid;
mod scan;
mod strips;

use candidates::*;
use cell4::*;
use cells::*;
use grid::*;
use scan::*;
use strips::*;

use super::CurveOptions;
use crate::{Bounds, DiscrepancyError, Polyline};
use ldc_core::geom::clip_interval;
use ldc_core::search::{same, At, Driver, Expansion, Ext, Interval, Outcome, Problem};
use ldc_core::sum::DdSum;
use ldc_core::{Dd, Meter, Par, Stop};

/// `slope * d` of a scan's running slope, kept in double-double: a nearly
/// axis-parallel segment's ramp adds a huge slope (its length over a tiny
/// extent) and removes it at its end, and in `f64` the other ramps'
/// slopes would be lost to it (a fuzz find: values above 1).
#[inline]
fn ramp(slope: Dd, d: f64) -> f64 {
    slope.hi * d + slope.lo * d
}

/// Pruning tolerance (rounding of the bounds).
const TOL: f64 = 1e-13;
/// Nodes evaluated per parallel batch (fixed: results independent of threads).
const BATCH: usize = 64;

/// The name of the algorithm in [`Bounds::method`].
const NAME: &str = "strips";

/// The work done so far across the phases, against one meter.
struct Work {
    used: u64,
    meter: Meter,
    par: Par,
}

/// The budget ran out: the bounds reached (`lower` attained, `upper` proven).
struct Halt(Bounds);

impl Work {
    /// Counts `k` units of work; past the budget, [`Halt`] carries the
    /// bounds reached.
    fn spend(&mut self, k: usize, lower: f64, upper: f64) -> Result<(), Halt> {
        self.used += k as u64;
        match self.meter.check(self.used) {
            None => Ok(()),
            Some(stop) => Err(Halt(self.halt(lower, upper, stop))),
        }
    }

    fn halt(&self, lower: f64, upper: f64, stop: Stop) -> Bounds {
        Bounds::stopped(lower, upper.min(1.0), stop, NAME).with_work(self.used)
    }

    /// The driver of a phase, continuing the work count.
    fn driver(&self, batch: usize) -> Driver<'_> {
        Driver {
            batch,
            tol: TOL,
            par: self.par,
            meter: &self.meter,
            work: self.used,
        }
    }

    /// The end of a phase: its work counted; a stop is a [`Halt`].
    fn finish<N, F>(&mut self, out: &Outcome<N, F>) -> Result<(), Halt> {
        self.used = out.work;
        match out.stop {
            None => Ok(()),
            Some(stop) => Err(Halt(self.halt(out.lower, out.upper, stop))),
        }
    }
}

/// Exact extreme discrepancy of a 2D polyline (module docs).
pub(super) fn extreme_exact_2d(
    curve: &Polyline,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    let work = Work {
        used: 0,
        meter: options.budget.start(),
        par: options.par,
    };
    let r = options.par.install(|| run(curve, work))?;
    Ok(r.unwrap_or_else(|Halt(b)| b))
}

/// The phases of the algorithm (module docs): strips, candidate 4D cells,
/// best-first search over them.
fn run(curve: &Polyline, mut work: Work) -> Result<Bounds, Halt> {
    let mut lower = 0.0f64;
    let (ys, grid) = strips(curve, &mut lower, &mut work)?;
    let pairs = candidate_cells(&grid, &ys, lower, work.par);
    search_cells(&grid, &pairs, &mut lower, &mut work)?;
    Ok(Bounds::exact(lower, NAME).with_work(work.used))
}
