//! Phase 3: the best-first search over 4D cells (a problem of the one
//! driver, [`ldc_core::search`]): bracket, split, solve exactly.

use super::*;

/// Largest number of kinked terms of a cell solved exactly (more: split).
pub(super) const SOLVE_KINKS: usize = 3;

/// A 4D cell of the best-first search.
#[derive(Clone, Copy, Debug)]
pub(super) struct C4 {
    pub(super) iv: [Interval; 4],
    /// Indices of the grid cells holding the four parameters.
    pub(super) g: [usize; 4],
    pub(super) upper: f64,
    /// Whether the cell is an elementary pair (its O(1) bound is tried first).
    pub(super) root: bool,
}

/// Phase 3: best-first over 4D cells: bracket, split the widest parameter
/// at its midpoint (no vertex line inside, so the cells stay free of axis
/// kinks) until few segments cross the corners' cells, then solve exactly.
/// The pairs (sorted, best first) are the roots, in that order (ties: the
/// earlier pair first, and every pair before the cells split from it).
pub(super) fn search_cells(
    g: &Grid<'_>,
    pairs: &[Pair],
    lower: &mut f64,
    work: &mut Work,
) -> Result<(), Halt> {
    let roots = pairs
        .iter()
        .map(|&(u, i, j, a, b)| C4 {
            iv: [g.cx[i], g.cx[j], g.cy[a], g.cy[b]],
            g: [i, j, a, b],
            upper: u,
            root: true,
        })
        .collect();
    let out = work
        .driver(BATCH)
        .run(&Cells4 { g }, *lower, Expansion::roots(roots, 0));
    *lower = out.lower;
    work.finish(&out)
}

/// The 4D cells as a problem of the one driver.
pub(super) struct Cells4<'g, 'a> {
    pub(super) g: &'g Grid<'a>,
}

impl Problem for Cells4<'_, '_> {
    type Node = C4;
    type Found = ();

    fn bound(&self, c: &C4) -> f64 {
        c.upper
    }

    fn expand(&self, c: C4, at: &At<'_>) -> Expansion<C4, ()> {
        expand(self.g, &c, at.lower)
    }
}

/// Evaluate one 4D cell against the best value `lo`: pruned (settled at the
/// bound that prunes it), solved exactly, or split in two along its widest
/// parameter. Work: one unit per bound, `(k + 8)^3` per exact solve with `k`
/// kinks.
pub(super) fn expand(g: &Grid<'_>, c: &C4, lo: f64) -> Expansion<C4, ()> {
    // every corner's grid cell has a model (the keys cover all pairs)
    let own = CORNERS.map(|(p, q, _)| match g.model(c.g[p], c.g[q]) {
        Some(_) => None,
        None => Some(Grid2::new(g.curve, g.cx[c.g[p]], g.cy[c.g[q]])),
    });
    let ms: [Option<&Grid2>; 4] = std::array::from_fn(|k| {
        let (p, q, _) = CORNERS[k];
        own[k].as_ref().or_else(|| g.model(c.g[p], c.g[q]))
    });
    // (always all present: `own[k]` is built when the lookup fails)
    let [Some(m0), Some(m1), Some(m2), Some(m3)] = ms else {
        return Expansion::settle(c.upper, 1);
    };
    let ms = [m0, m1, m2, m3];
    // a root (an elementary pair): its model bound in O(1) first
    if c.root {
        let ub = root_bound(&c.iv, ms, g.ltot).min(c.upper);
        if ub <= lo + TOL {
            return Expansion::settle(ub, 1);
        }
    }
    let cell = Cell4::new(g.curve, c.iv, ms);
    // the model bound first (cheaper), then the bracket
    let k = cell.kinks();
    let ub = cell.model_bound().min(c.upper);
    if ub <= lo + TOL {
        return Expansion::settle(ub, 1);
    }
    let br = cell.bracket();
    if br <= lo + TOL {
        return Expansion::settle(br, 1);
    }
    let width = |k: usize| c.iv[k].hi.x - c.iv[k].lo.x;
    let widest = (0..4)
        .max_by(|&p, &q| width(p).total_cmp(&width(q)))
        .unwrap_or(0);
    let w = width(widest);
    if k <= SOLVE_KINKS || (k <= 3 * SOLVE_KINKS && w < 1e-3) || w < 1e-6 {
        let h = (k + 8) as u64;
        let v = cell.solve();
        return Expansion::settle(v, 1 + h * h * h).with_found(v, ());
    }
    let mid = 0.5 * (c.iv[widest].lo.x + c.iv[widest].hi.x);
    let halves = [
        Interval {
            lo: c.iv[widest].lo,
            hi: Ext::plus(mid),
        },
        Interval {
            lo: Ext::plus(mid),
            hi: c.iv[widest].hi,
        },
    ];
    let children = halves
        .into_iter()
        .map(|half| {
            let mut iv = c.iv;
            iv[widest] = half;
            C4 {
                iv,
                g: c.g,
                upper: ub,
                root: false,
            }
        })
        .collect();
    Expansion::roots(children, 3)
}
