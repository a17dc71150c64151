//! Certified bounds on the dispersion in any dimension by branch and bound
//! over boxes, on the one search driver ([`ldc_core::search`]).
//!
//! For a box `B`, every `u` in `B` has `min_i |u - x_i| <= min_i max_{v in B} |v - x_i|`
//! (the distance to `B`'s farthest corner from `x_i`): the node's bound.
//! Its centre's distance to the nearest point is a value attained. A point
//! whose distance to `B` exceeds the bound is nearest to no `u` in `B`, so
//! a child keeps only the points of its parent within its own bound
//! (docs/qmc.md, "Dispersion").

use super::{dist2, nearest, Dispersion, DispersionOptions};
use crate::{Bounds, DiscrepancyError, PointSet};
use ldc_core::search::{At, Driver, Expansion, Problem};
use ldc_core::Meter;

/// Nodes expanded per batch of the driver.
const BATCH: usize = 64;

/// Relative inflation of a bound computed in floating point (a few
/// roundings of a sum of `d` squares and a square root).
const ROUND: f64 = 1e-14;

struct Node {
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The points that may be nearest to some point of the box.
    cand: Vec<u32>,
    upper: f64,
}

struct Ctx<'a> {
    p: &'a PointSet<'a>,
}

impl Ctx<'_> {
    /// The node of box `[lo, hi]` from its parent's candidates.
    fn node(&self, lo: Vec<f64>, hi: Vec<f64>, parent: &[u32]) -> Node {
        let far2 = |x: &[f64]| -> f64 {
            (0..x.len())
                .map(|k| {
                    let t = (x[k] - lo[k]).abs().max((hi[k] - x[k]).abs());
                    t * t
                })
                .sum()
        };
        let near2 = |x: &[f64]| -> f64 {
            (0..x.len())
                .map(|k| {
                    let t = (lo[k] - x[k]).max(x[k] - hi[k]).max(0.0);
                    t * t
                })
                .sum()
        };
        let up2 = parent
            .iter()
            .map(|&i| far2(self.p.point(i as usize)))
            .fold(f64::INFINITY, f64::min);
        let upper = up2.sqrt() * (1.0 + ROUND);
        let keep = upper * upper;
        let cand = parent
            .iter()
            .copied()
            .filter(|&i| near2(self.p.point(i as usize)) <= keep)
            .collect();
        Node {
            lo,
            hi,
            cand,
            upper,
        }
    }

    /// The centre of a box and its distance to the nearest point (the
    /// candidates hold it: it is within the bound).
    fn centre(&self, n: &Node) -> (f64, Vec<f64>) {
        let c: Vec<f64> = n.lo.iter().zip(&n.hi).map(|(a, b)| (a + b) / 2.0).collect();
        let v = n
            .cand
            .iter()
            .map(|&i| dist2(self.p.point(i as usize), &c))
            .fold(f64::INFINITY, f64::min)
            .sqrt();
        (v, c)
    }
}

impl Problem for Ctx<'_> {
    type Node = Node;
    type Found = Vec<f64>;

    fn bound(&self, n: &Node) -> f64 {
        n.upper
    }

    /// Halve the longest edge; each half is bounded and its centre evaluated.
    fn expand(&self, n: Node, _at: &At<'_>) -> Expansion<Node, Vec<f64>> {
        let k = (0..n.lo.len())
            .max_by(|&a, &b| (n.hi[a] - n.lo[a]).total_cmp(&(n.hi[b] - n.lo[b])))
            .unwrap_or(0);
        let mid = (n.lo[k] + n.hi[k]) / 2.0;
        if !(mid > n.lo[k] && mid < n.hi[k]) {
            // a box no wider than two doubles: nothing to split
            return Expansion::settle(n.upper, 1);
        }
        let mut e = Expansion::roots(Vec::new(), 1);
        let (mut hi1, mut lo2) = (n.hi.clone(), n.lo.clone());
        hi1[k] = mid;
        lo2[k] = mid;
        for (lo, hi) in [(n.lo.clone(), hi1), (lo2, n.hi.clone())] {
            let child = self.node(lo, hi, &n.cand);
            let (v, c) = self.centre(&child);
            e = e.with_found(v, c);
            e.children.push(child);
        }
        e
    }
}

pub(super) fn run(
    p: &PointSet,
    opts: &DispersionOptions,
    meter: &Meter,
) -> Result<Dispersion, DiscrepancyError> {
    let d = p.d();
    let ctx = Ctx { p };
    let all: Vec<u32> = (0..p.n() as u32).collect();
    let root = ctx.node(vec![0.0; d], vec![1.0; d], &all);
    let (v, c) = ctx.centre(&root);
    let start = c.clone();
    let first = Expansion::roots(vec![root], 1).with_found(v, c);
    let out = Driver::new(BATCH, opts.gap, opts.par, meter).run_in_pool(
        &ctx,
        f64::NEG_INFINITY,
        first,
    )?;
    let point = out.found.unwrap_or(start);
    let lower = nearest(p, &point);
    let upper = out.upper.max(lower);
    let b = Bounds::reached(lower, upper, out.stop, "bounds");
    Ok(Dispersion {
        bounds: b.with_work(out.work),
        point,
    })
}
