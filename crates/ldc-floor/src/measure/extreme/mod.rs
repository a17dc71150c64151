//! The exact extreme discrepancy relative to the domain: a best-first
//! branch and bound over the cut cells of the four box parameters
//! `(c1, r1, c2, r2)`, with exactly solved leaves (`leaf`).
//!
//! By inclusion-exclusion `F = Phi(r1, r2) - Phi(c1, r2) - Phi(r1, c2) +
//! Phi(c1, c2)`, and swapping `c1, r1` flips its sign, so the extreme
//! discrepancy is `max |F|` over all parameters with `c1 <= r1`, `c2 <= r2`
//! (cell indices; inside one cell both orders occur, and both are boxes).
//! Over a family of boxes (a dyadic range of cells per parameter) the exact
//! per-cell extremes of `Phi` from the star pass bound `F` above by
//! `max Phi(R1 x R2) - min Phi(C1 x R2) - min Phi(R1 x C2) + max Phi(C1 x C2)`
//! and `-F` likewise; the `pyramid` answers those range queries. The
//! search is the workspace's one best-first driver ([`ldc_core::search`]):
//! nodes are refined in batches of fixed size (in parallel, results merged
//! in batch order), so the result does not depend on the threads.

mod leaf;
mod pyramid;

use super::cuts::Ext;
use super::model::CellModel;
use super::problem::Problem;
use super::star::Grid2;
use ldc_core::search::{self, At, Driver, Expansion};
use ldc_core::{Meter, Par};
use leaf::Leaf;
use pyramid::{Pyramid, Range};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Pruning tolerance (rounding of the bounds).
const TOL: f64 = 1e-12;
/// Nodes refined per batch.
const BATCH: usize = 256;
/// Cell models kept between batches.
const CACHE: usize = 1 << 17;

/// A box found by the search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Found {
    pub lo: [Ext; 2],
    pub hi: [Ext; 2],
    pub value: f64,
}

/// What the search reached.
pub(crate) struct Solved {
    pub best: Option<Found>,
    pub upper: f64,
    pub exact: bool,
    pub nodes: usize,
    /// Why the search stopped early, if it did.
    pub stop: Option<ldc_core::Stop>,
}

/// A node: a dyadic range of cells per parameter, and its bound.
#[derive(Clone, Copy, Debug)]
struct Node {
    bound: f64,
    r: [Range; 4],
}

/// A key of the cell models: (x cell, y cell).
type Key = (usize, usize);

struct Search<'a> {
    problem: &'a Problem,
    pyr: Pyramid,
    n: [usize; 4],
    /// Cell models built so far (at most [`CACHE`] keys). Each is built
    /// once, by the first expansion asking for it (the others wait for it);
    /// a model is a function of its key, so who builds it does not change
    /// any result.
    cache: Mutex<HashMap<Key, Arc<OnceLock<CellModel>>>>,
}

impl Search<'_> {
    /// `max |F|` bound of a node (`-inf` if it holds no ordered box).
    fn bound(&self, r: &[Range; 4]) -> f64 {
        if r.iter().zip(self.n).any(|(r, n)| r.first() >= n) {
            return f64::NEG_INFINITY;
        }
        if r[0].first() > r[1].last().min(self.n[1] - 1)
            || r[2].first() > r[3].last().min(self.n[3] - 1)
        {
            return f64::NEG_INFINITY;
        }
        let (rr_max, rr_min) = self.pyr.extremes(r[1], r[3]);
        let (cr_max, cr_min) = self.pyr.extremes(r[0], r[3]);
        let (rc_max, rc_min) = self.pyr.extremes(r[1], r[2]);
        let (cc_max, cc_min) = self.pyr.extremes(r[0], r[2]);
        let pos = rr_max - cr_min - rc_min + cc_max;
        let neg = cr_max + rc_max - rr_min - cc_min;
        let b = pos.max(neg);
        if b.is_nan() {
            f64::NEG_INFINITY
        } else {
            b
        }
    }

    /// The cache slot of the model of cell `key` (built by the first
    /// `get_or_init` on it).
    fn slot(&self, key: Key) -> Arc<OnceLock<CellModel>> {
        {
            let mut c = self.cache.lock().unwrap_or_else(|e| e.into_inner());
            if c.len() >= CACHE && !c.contains_key(&key) {
                c.clear();
            }
            c.entry(key).or_default().clone()
        }
    }

    /// Solve a leaf (one cell per parameter) exactly.
    fn leaf(&self, r: &[Range; 4]) -> Found {
        let c: [usize; 4] = std::array::from_fn(|i| r[i].first());
        let (xs, ys) = (&self.problem.xs, &self.problem.ys);
        let spans = [xs.span(c[0]), xs.span(c[1]), ys.span(c[2]), ys.span(c[3])];
        let key = [(c[1], c[3]), (c[0], c[3]), (c[1], c[2]), (c[0], c[2])];
        let owned = key.map(|k| self.slot(k));
        let built = |k: usize| owned[k].get_or_init(|| self.problem.model(key[k].0, key[k].1));
        let models = [built(0), built(1), built(2), built(3)];
        let res = Leaf { spans, models }.solve();
        let (v, p) = if res.max.0 >= -res.min.0 {
            res.max
        } else {
            (-res.min.0, res.min.1)
        };
        let e: [Ext; 4] = std::array::from_fn(|i| super::ext_in(spans[i], p[i]));
        let order = |a: Ext, b: Ext| {
            if (a.x, a.plus) <= (b.x, b.plus) {
                (a, b)
            } else {
                (b, a)
            }
        };
        let (x0, x1) = order(e[0], e[1]);
        let (y0, y1) = order(e[2], e[3]);
        Found {
            lo: [x0, y0],
            hi: [x1, y1],
            value: v,
        }
    }
}

impl search::Problem for Search<'_> {
    type Node = Node;
    type Found = Found;

    fn bound(&self, n: &Node) -> f64 {
        n.bound
    }

    /// A leaf is solved exactly (settled at its value); an inner node is
    /// split on its coarsest parameter. One unit of work either way.
    fn expand(&self, n: Node, _: &At<'_>) -> Expansion<Node, Found> {
        match children(&n.r) {
            None => {
                let f = self.leaf(&n.r);
                Expansion::settle(f.value, 1).with_found(f.value, f)
            }
            Some(kids) => {
                let kids = kids
                    .into_iter()
                    .map(|r| Node {
                        bound: self.bound(&r),
                        r,
                    })
                    .collect();
                Expansion::roots(kids, 1)
            }
        }
    }
}

/// Split the parameter with the coarsest range (ties: the first).
fn children(r: &[Range; 4]) -> Option<[[Range; 4]; 2]> {
    let (i, lev) = (0..4)
        .map(|i| (i, r[i].lev))
        .max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(&a.0)))?;
    if lev == 0 {
        return None;
    }
    let [a, b] = r[i].children();
    let (mut ra, mut rb) = (*r, *r);
    ra[i] = a;
    rb[i] = b;
    Some([ra, rb])
}

/// Run the branch and bound from the attained value `lower`.
pub(crate) fn solve(
    problem: &Problem,
    grid: &Grid2,
    lower: f64,
    par: Par,
    meter: &Meter,
) -> Solved {
    let search = Search {
        problem,
        pyr: Pyramid::new(grid),
        n: [grid.nxc, grid.nxc, grid.nyc, grid.nyc],
        cache: Mutex::new(HashMap::new()),
    };
    let r = [
        Range::root(grid.nxc),
        Range::root(grid.nxc),
        Range::root(grid.nyc),
        Range::root(grid.nyc),
    ];
    let root = Node {
        bound: search.bound(&r),
        r,
    };
    let out =
        Driver::new(BATCH, TOL, par, meter).run(&search, lower, Expansion::roots(vec![root], 0));
    Solved {
        best: out.found,
        upper: out.upper,
        exact: out.stop.is_none(),
        nodes: out.work as usize,
        stop: out.stop,
    }
}
