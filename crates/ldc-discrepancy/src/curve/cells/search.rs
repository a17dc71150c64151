//! The cell engine as a problem of the workspace's one best-first branch
//! and bound ([`ldc_core::search`]): a cell's bound is its `upper`; its
//! expansion splits it and evaluates both children.

use super::*;
use ldc_core::search::{At, Driver, Expansion, Problem};

/// Cells expanded per batch (fixed, so results do not depend on the thread count).
pub(super) const BATCH: usize = 256;

/// Pruning tolerance of the exact mode (rounding of the cell bounds).
pub(super) const EXACT_TOL: f64 = 1e-14;

/// The cell search: certified to a gap, or exact (`exact`, 2D).
struct Cells<'m, 'a> {
    model: &'m Model<'a>,
    exact: bool,
}

impl Cells<'_, '_> {
    /// A cell just evaluated: attained `a`, resolved `r` (solved exactly:
    /// settled at its `upper`) or a child to search.
    fn add(&self, e: &mut Expansion<Cell, ()>, c: Cell, a: f64, resolved: bool) {
        e.found = match e.found {
            Some((v, ())) if v >= a => Some((v, ())),
            _ => Some((a, ())),
        };
        if resolved {
            e.settled = e.settled.max(c.upper);
        } else {
            e.children.push(c);
        }
    }
}

impl Problem for Cells<'_, '_> {
    type Node = Cell;
    type Found = ();

    fn bound(&self, c: &Cell) -> f64 {
        c.upper
    }

    fn expand(&self, c: Cell, at: &At<'_>) -> Expansion<Cell, ()> {
        let upper = c.upper;
        let Some((mut a, mut b)) = self.model.split(c) else {
            return Expansion::settle(upper, 0);
        };
        let (fa, ra) = self.model.eval(&mut a, self.exact, at.lower);
        let (fb, rb) = self.model.eval(&mut b, self.exact, at.lower);
        let mut e = Expansion::empty();
        e.work = 2;
        self.add(&mut e, a, fa, ra);
        self.add(&mut e, b, fb, rb);
        e
    }
}

/// Best-first branch and bound: certified to `gap`, or exact (`exact`, 2D).
/// The work limit counts cells evaluated.
pub(crate) fn branch_and_bound(
    model: &Model<'_>,
    gap: f64,
    exact: bool,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    let meter = options.budget.start();
    let name = if exact { "cells exact" } else { "cells" };
    let m = model.m;
    let mut root = Cell {
        iv: vec![
            Interval {
                lo: Ext::minus(0.0),
                hi: Ext::plus(1.0),
            };
            m
        ],
        c0: DdSum::new(),
        g: vec![0.0; m],
        kinked: (0..model.terms() as u32).collect(),
        upper: f64::INFINITY,
    };
    let problem = Cells { model, exact };
    let tol = if exact { EXACT_TOL } else { gap };
    let driver = Driver::new(BATCH, tol, options.par, &meter);
    let run = || {
        let (a, r) = model.eval(&mut root, exact, 0.0);
        let mut first = Expansion::roots(Vec::new(), 1);
        problem.add(&mut first, root, a, r);
        driver.run(&problem, 0.0, first)
    };
    let out = options.par.install(run)?;
    // a discrepancy is at most 1: the trivial bound where the cells' is larger
    let upper = out.upper.min(1.0);
    let b = match out.stop {
        Some(stop) => Bounds::stopped(out.lower, upper, stop, name),
        // every cell was solved exactly or bounded by `lower` (up to the
        // rounding tolerance)
        None if exact && out.upper <= out.lower + EXACT_TOL => Bounds::exact(out.lower, name),
        None => Bounds::new(out.lower, upper, false, name),
    };
    Ok(b.with_work(out.work))
}
