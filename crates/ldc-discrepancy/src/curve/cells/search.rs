//! The best-first branch and bound over cells, in fixed batches evaluated
//! in parallel (the result does not depend on the thread count).

use super::*;

/// Two evaluated children `(cell, attained, solved)`, or the upper bound
/// of a parent that cannot be split.
pub(super) type Expanded = Result<[(Cell, f64, bool); 2], f64>;

/// Cells refined per batch (fixed, so results do not depend on the thread count).
pub(super) const BATCH: usize = 256;

/// Best-first branch and bound: certified to `gap`, or exact (`exact`, 2D).
pub(crate) fn branch_and_bound(
    model: &Model<'_>,
    gap: f64,
    exact: bool,
    options: &CurveOptions,
) -> Result<Bounds, DiscrepancyError> {
    let par = options.par;
    // the budget is checked between batches (a batch is milliseconds)
    let meter = options.budget.start();
    let name = if exact { "cells exact" } else { "cells" };
    let m = model.m;
    let root = Cell {
        iv: vec![
            Iv {
                lo: Ext {
                    x: 0.0,
                    plus: false
                },
                hi: Ext { x: 1.0, plus: true },
            };
            m
        ],
        c0: DdSum::new(),
        g: vec![0.0; m],
        kinked: (0..model.terms() as u32).collect(),
        upper: f64::INFINITY,
        id: 0,
    };
    let thresh = if exact { EXACT_TOL } else { gap };
    let run = || -> Bounds {
        let mut heap = BinaryHeap::new();
        let mut lower = 0.0f64;
        let mut evals = 0usize;
        let mut settled = 0.0f64;
        let mut next_id = 1u64;
        // the root, then the children of the popped parents, split and
        // evaluated in parallel (in a fixed order: thread-count invariant)
        let mut root = root;
        let (a, r) = model.eval(&mut root, exact, lower);
        let mut evaluated = vec![(root, a, r)];
        loop {
            evals += evaluated.len();
            for (_, a, _) in &evaluated {
                lower = lower.max(*a);
            }
            for (mut c, _, resolved) in evaluated {
                if resolved || c.upper <= lower + thresh {
                    settled = settled.max(c.upper);
                } else {
                    c.id = next_id;
                    next_id += 1;
                    heap.push(c);
                }
            }
            let top = heap.peek().map_or(lower, |c| c.upper);
            let upper = top.max(lower).max(settled);
            if heap.is_empty() || (!exact && upper - lower <= gap) {
                if exact {
                    // every cell was solved exactly or bounded by `lower` (up
                    // to the rounding tolerance)
                    let ok = upper <= lower + EXACT_TOL;
                    return Bounds::new(lower, upper, ok, name).with_work(evals as u64);
                }
                return Bounds::new(lower, upper, false, name).with_work(evals as u64);
            }
            // the work limit counts cells evaluated
            if let Some(stop) = meter.check(evals as u64 + 1) {
                return Bounds::stopped(lower, upper, stop, name).with_work(evals as u64);
            }
            let mut parents = Vec::with_capacity(BATCH);
            while parents.len() < BATCH {
                match heap.pop() {
                    Some(c) if c.upper > lower + thresh => parents.push(c),
                    Some(c) => settled = settled.max(c.upper),
                    None => break,
                }
            }
            let expand = |c: Cell| -> Expanded {
                let upper = c.upper;
                let (mut a, mut b) = model.split(c).ok_or(upper)?;
                let (fa, ra) = model.eval(&mut a, exact, lower);
                let (fb, rb) = model.eval(&mut b, exact, lower);
                Ok([(a, fa, ra), (b, fb, rb)])
            };
            let expanded: Vec<Expanded> = if par.is_parallel() {
                use rayon::prelude::*;
                parents.into_par_iter().map(expand).collect()
            } else {
                parents.into_iter().map(expand).collect()
            };
            evaluated = Vec::with_capacity(2 * expanded.len());
            for e in expanded {
                match e {
                    Ok(pair) => evaluated.extend(pair),
                    Err(upper) => settled = settled.max(upper),
                }
            }
        }
    };
    Ok(par.install(run)?)
}

/// Pruning tolerance of the exact mode (rounding of the cell bounds).
pub(super) const EXACT_TOL: f64 = 1e-14;
