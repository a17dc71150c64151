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
//! and `-F` likewise; the `pyramid` answers those range queries. Nodes are
//! refined in batches of fixed size (leaves solved in parallel, results
//! merged in batch order), so the result does not depend on the threads.

mod leaf;
mod pyramid;

use super::cuts::Ext;
use super::model::CellModel;
use super::problem::Problem;
use super::star::Grid2;
use ldc_core::{Meter, Par};
use leaf::Leaf;
use pyramid::{Pyramid, Range};
use std::collections::{BinaryHeap, HashMap};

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

#[derive(Clone, Copy, Debug)]
struct Node {
    bound: f64,
    seq: u64,
    r: [Range; 4],
}

impl PartialEq for Node {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o).is_eq()
    }
}
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Node {
    /// Largest bound first; among equal bounds the older node.
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.bound
            .total_cmp(&o.bound)
            .then_with(|| o.seq.cmp(&self.seq))
    }
}

struct Search<'a> {
    problem: &'a Problem,
    pyr: Pyramid,
    n: [usize; 4],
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

    fn leaf(&self, r: &[Range; 4], cache: &HashMap<(usize, usize), CellModel>) -> Option<Found> {
        let c: [usize; 4] = std::array::from_fn(|i| r[i].first());
        let (xs, ys) = (&self.problem.xs, &self.problem.ys);
        let spans = [xs.span(c[0]), xs.span(c[1]), ys.span(c[2]), ys.span(c[3])];
        let key = [(c[1], c[3]), (c[0], c[3]), (c[1], c[2]), (c[0], c[2])];
        let models = [
            cache.get(&key[0])?,
            cache.get(&key[1])?,
            cache.get(&key[2])?,
            cache.get(&key[3])?,
        ];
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
        Some(Found {
            lo: [x0, y0],
            hi: [x1, y1],
            value: v,
        })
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
    };
    let root = [
        Range::root(grid.nxc),
        Range::root(grid.nxc),
        Range::root(grid.nyc),
        Range::root(grid.nyc),
    ];
    let mut heap = BinaryHeap::new();
    let mut seq = 0u64;
    heap.push(Node {
        bound: search.bound(&root),
        seq,
        r: root,
    });
    let (mut best, mut found) = (lower, None);
    let mut nodes = 0usize;
    let mut cache: HashMap<(usize, usize), CellModel> = HashMap::new();
    loop {
        let mut batch = Vec::with_capacity(BATCH);
        while batch.len() < BATCH {
            match heap.peek() {
                Some(n) if n.bound > best + TOL => batch.extend(heap.pop()),
                _ => break,
            }
        }
        if batch.is_empty() {
            return Solved {
                best: found,
                upper: best,
                exact: true,
                nodes,
                stop: None,
            };
        }
        if let Some(stop) = meter.check(nodes as u64) {
            let top = batch.iter().map(|n| n.bound).fold(best, f64::max);
            return Solved {
                best: found,
                upper: top.min(1.0),
                exact: false,
                nodes,
                stop: Some(stop),
            };
        }
        nodes += batch.len();
        let (leaves, inner): (Vec<Node>, Vec<Node>) =
            batch.into_iter().partition(|n| children(&n.r).is_none());
        for n in &inner {
            for c in children(&n.r).into_iter().flatten() {
                let b = search.bound(&c);
                if b > best + TOL {
                    seq += 1;
                    heap.push(Node {
                        bound: b,
                        seq,
                        r: c,
                    });
                }
            }
        }
        if leaves.is_empty() {
            continue;
        }
        prepare_models(&search, &leaves, &mut cache, par);
        let solve_one = |n: &Node| search.leaf(&n.r, &cache);
        let results: Vec<Option<Found>> = if par.is_parallel() {
            use rayon::prelude::*;
            leaves.par_iter().map(solve_one).collect()
        } else {
            leaves.iter().map(solve_one).collect()
        };
        for f in results.into_iter().flatten() {
            if f.value > best {
                best = f.value;
                found = Some(f);
            }
        }
    }
}

/// Build the cell models the leaves need and are not cached.
fn prepare_models(
    search: &Search,
    leaves: &[Node],
    cache: &mut HashMap<(usize, usize), CellModel>,
    par: Par,
) {
    if cache.len() > CACHE {
        cache.clear();
    }
    let mut need: Vec<(usize, usize)> = Vec::new();
    for n in leaves {
        let c: [usize; 4] = std::array::from_fn(|i| n.r[i].first());
        for k in [(c[1], c[3]), (c[0], c[3]), (c[1], c[2]), (c[0], c[2])] {
            if !cache.contains_key(&k) {
                need.push(k);
            }
        }
    }
    need.sort_unstable();
    need.dedup();
    let build = |&(cx, cy): &(usize, usize)| ((cx, cy), search.problem.model(cx, cy));
    let built: Vec<((usize, usize), CellModel)> = if par.is_parallel() {
        use rayon::prelude::*;
        need.par_iter().map(build).collect()
    } else {
        need.iter().map(build).collect()
    };
    cache.extend(built);
}
