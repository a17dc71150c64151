//! Phase 1: the branch and bound over `(c2, r2)` cell pairs by strip
//! scans, a problem of the one driver ([`ldc_core::search`]).

use super::*;

/// A node of the strip branch and bound: `c2` in cells `a0..=a1`, `r2` in
/// `b0..=b1`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node {
    pub(super) a: (usize, usize),
    pub(super) b: (usize, usize),
    pub(super) upper: f64,
}

/// Evaluate a node: (upper bound, attained value).
pub(super) fn eval_node(
    curve: &Polyline,
    cells: &[Interval],
    a: (usize, usize),
    b: (usize, usize),
) -> (f64, f64) {
    let mut ev = Vec::with_capacity(2 * curve.segments() + 2);
    let (ca0, ca1, cb0, cb1) = (cells[a.0], cells[a.1], cells[b.0], cells[b.1]);
    let h_min = (cb0.lo.x - ca1.hi.x).max(0.0);
    let h_max = cb1.hi.x - ca0.lo.x;
    let (out_max, _) = scan(curve, Some((ca0.lo, cb1.hi)), h_min, &mut ev);
    let inner = if ca1.hi.le(cb0.lo) {
        Some((ca1.hi, cb0.lo))
    } else {
        None
    };
    let (_, in_min) = scan(curve, inner, h_max, &mut ev);
    let upper = out_max.max(-in_min).min(1.0);
    // attained: the outermost strip of the node, exactly
    let (m, n) = scan(curve, Some((ca0.lo, cb1.hi)), h_max, &mut ev);
    (upper, m.max(-n))
}

/// Strip pairs expanded per batch (fixed: results independent of threads).
pub(super) const STRIP_BATCH: usize = 32;

/// The strip branch and bound over `(c2, r2)` cell pairs as a problem of
/// the one driver: a node's expansion splits its wider range and scans
/// both halves (one unit of work per half); an elementary pair is a leaf.
pub(super) struct Strips<'a> {
    pub(super) curve: &'a Polyline,
    pub(super) cells: Vec<Interval>,
}

impl Problem for Strips<'_> {
    type Node = Node;
    type Found = ();

    fn bound(&self, n: &Node) -> f64 {
        n.upper
    }

    fn expand(&self, nd: Node, _: &At<'_>) -> Expansion<Node, ()> {
        if nd.a.0 == nd.a.1 && nd.b.0 == nd.b.1 {
            return Expansion::leaf(nd);
        }
        let (wa, wb) = (nd.a.1 - nd.a.0, nd.b.1 - nd.b.0);
        let halves = |r: (usize, usize)| {
            let mid = (r.0 + r.1) / 2;
            [(r.0, mid), (mid + 1, r.1)]
        };
        let kids = if wa >= wb {
            halves(nd.a).map(|a| (a, nd.b))
        } else {
            halves(nd.b).map(|b| (nd.a, b))
        };
        let mut e = Expansion::empty();
        for (a, b) in kids {
            // `c2 <= r2`: the pair holds a box
            if a.0 <= b.1 {
                let b = (b.0.max(a.0), b.1);
                let (u, v) = eval_node(self.curve, &self.cells, a, b);
                e.work += 1;
                e.children.push(Node { a, b, upper: u });
                e = e.with_found(v, ());
            }
        }
        e
    }
}

/// Branch and bound over `(c2, r2)` cell pairs; returns the surviving
/// elementary pairs `(a, b, upper)` and raises `lower`.
pub(super) fn strip_bnb(
    curve: &Polyline,
    lower: &mut f64,
    work: &mut Work,
) -> Result<Vec<(usize, usize, f64)>, Halt> {
    let cells = cells_of(&cuts(curve, 1));
    let m = cells.len() - 1;
    let (u, v) = eval_node(curve, &cells, (0, m), (0, m));
    let root = Node {
        a: (0, m),
        b: (0, m),
        upper: u,
    };
    let first = Expansion::roots(vec![root], 1).with_found(v, ());
    let problem = Strips { curve, cells };
    let out = work.driver(STRIP_BATCH).run(&problem, *lower, first);
    *lower = out.lower;
    work.finish(&out)?;
    Ok(out.leaves.iter().map(|l| (l.a.0, l.b.0, l.upper)).collect())
}
