//! Phases 1 and 2 together: the strip searches on both axes, the grid rows
//! the surviving pairs need, and the candidate 4D cells.

use super::*;

/// A surviving y cell pair `(a, b, upper)` of the strip branch and bound.
pub(super) type Strip = (usize, usize, f64);

/// A surviving elementary cell pair `(upper, i, j, a, b)`: x cells `i <= j`
/// for `(c1, r1)`, y cells `a <= b` for `(c2, r2)`.
pub(super) type Pair = (f64, usize, usize, usize, usize);

/// What the strip phase leaves: the cells on both axes, the bounds of the
/// x cell pairs from the transposed strip search, and the corner models of
/// the grid rows the surviving y pairs touch.
pub(super) struct Grid<'a> {
    pub(super) curve: &'a Polyline,
    pub(super) xcuts: Vec<f64>,
    pub(super) cx: Vec<Interval>,
    pub(super) cy: Vec<Interval>,
    /// Upper bound of x cell pair `(i, j)` at `i * cx.len() + j`.
    pub(super) xub: Vec<f64>,
    pub(super) rows: Vec<Option<Vec<Grid2>>>,
    pub(super) ltot: f64,
}

impl Grid<'_> {
    /// The corner model of grid cell (x cell `i`, y cell `a`), if built.
    pub(super) fn model(&self, i: usize, a: usize) -> Option<&Grid2> {
        self.rows[a].as_ref().and_then(|r| r.get(i))
    }
}

/// Phase 1: the strip branch and bound on both axes (raising `lower`), the
/// surviving y cell pairs, and the grid rows they need.
pub(super) fn strips<'a>(
    curve: &'a Polyline,
    lower: &mut f64,
    work: &mut Work,
) -> Result<(Vec<Strip>, Grid<'a>), Halt> {
    let swapped = curve.swap_axes(0, 1);
    let ys = strip_bnb(curve, lower, work)?;
    let xs = strip_bnb(&swapped, lower, work)?;
    let (xcuts, ycuts) = (cuts(curve, 0), cuts(curve, 1));
    let (cx, cy) = (cells_of(&xcuts), cells_of(&ycuts));
    // x cell pairs that survive the transposed branch and bound
    let mx = cx.len();
    let mut xub = vec![f64::NEG_INFINITY; mx * mx];
    for x in &xs {
        xub[x.0 * mx + x.1] = x.2;
    }
    let ys: Vec<_> = ys.into_iter().filter(|y| y.2 > *lower + TOL).collect();
    work.spend(ys.len(), *lower, 1.0)?;
    // the corner models of every grid cell in the rows the pairs touch
    let mut need = vec![false; cy.len()];
    for &(a, b, _) in &ys {
        need[a] = true;
        need[b] = true;
    }
    let row_ids: Vec<usize> = (0..cy.len()).filter(|&r| need[r]).collect();
    work.spend(row_ids.len() * curve.segments(), *lower, 1.0)?;
    let built = work
        .par
        .map(row_ids.clone(), |r| grid_row(curve, &xcuts, &cx, cy[r]));
    let mut rows: Vec<Option<Vec<Grid2>>> = (0..cy.len()).map(|_| None).collect();
    for (r, g) in row_ids.into_iter().zip(built) {
        rows[r] = Some(g);
    }
    let ltot = curve.length();
    let grid = Grid {
        curve,
        xcuts,
        cx,
        cy,
        xub,
        rows,
        ltot,
    };
    Ok((ys, grid))
}

/// Phase 2: for every surviving `(c2, r2)` cell pair, the x cell pairs whose
/// bound (the strip scans, localised to the x cells) exceeds `lower`; best
/// first, ties in index order.
pub(super) fn candidate_cells(g: &Grid<'_>, ys: &[Strip], lower: f64, par: Par) -> Vec<Pair> {
    let per_y = par.map(ys.to_vec(), |(a, b, _)| {
        pairs_of_strip(g, a, b, lower + TOL)
    });
    let mut pairs: Vec<Pair> = per_y.into_iter().flatten().collect();
    pairs.sort_by(|p, q| {
        q.0.total_cmp(&p.0)
            .then_with(|| (p.1, p.2, p.3, p.4).cmp(&(q.1, q.2, q.3, q.4)))
    });
    pairs
}

/// The x cell pairs `(i, j)` of the y cell pair `(a, b)` whose bound exceeds
/// `thr`, output-sensitive: `j >= i` with `out_max[j] > out_min[i] + thr` or
/// `inn_min[j] < inn_max[i] - thr`.
pub(super) fn pairs_of_strip(g: &Grid<'_>, a: usize, b: usize, thr: f64) -> Vec<Pair> {
    let (ca, cb) = (g.cy[a], g.cy[b]);
    let (out, inn) = strip_scans(g, ca, cb);
    let t_out = MaxTree::new(&out.iter().map(|r| r.1).collect::<Vec<_>>());
    let t_in = MaxTree::new(&inn.iter().map(|r| -r.0).collect::<Vec<_>>());
    // the O(1) model bounds of the elementary pairs, split into the
    // parts of the corners of c1 (cell i) and of r1 (cell j)
    let halves = |x: usize| -> Vec<Option<[f64; 6]>> {
        (0..out.len())
            .map(|i| match (g.model(i, a), g.model(i, b)) {
                (Some(ga), Some(gb)) => Some(half_bound(x, ga, gb, g.ltot)),
                _ => None,
            })
            .collect()
    };
    let (left, right) = (halves(0), halves(1));
    let mx = g.cx.len();
    let mut found = Vec::new();
    let (mut ja, mut jb) = (Vec::new(), Vec::new());
    for i in 0..out.len() {
        ja.clear();
        jb.clear();
        t_out.report(i, out[i].0 + thr, &mut ja);
        t_in.report(i, thr - inn[i].1, &mut jb);
        // each j once: those of the second list not already in the first
        jb.retain(|&j| out[j].1 - out[i].0 <= thr);
        for &j in ja.iter().chain(&jb) {
            let u = (out[j].1 - out[i].0).max(inn[i].1 - inn[j].0);
            let ux = g.xub[i * mx + j];
            if u <= thr || ux <= thr {
                continue;
            }
            let ub = match (left[i], right[j]) {
                (Some(l), Some(r)) => {
                    let iv = [g.cx[i], g.cx[j], ca, cb];
                    let c = [l[1], r[1], l[2] + r[2], l[3] + r[3]];
                    vertex_bound(&iv, l[0] + r[0], c, g.ltot, l[4] + r[4], l[5] + r[5])
                }
                _ => 1.0,
            };
            let ub = ub.min(u).min(ux);
            if ub > thr {
                found.push((ub, i, j, a, b));
            }
        }
    }
    found
}

/// The outer and inner strip scans of the y cell pair `(ca, cb)`, localised
/// to the x cells: per x cell, `(min, max)` of the outer strip's `F` and of
/// the inner strip's.
#[allow(clippy::type_complexity)]
pub(super) fn strip_scans(
    g: &Grid<'_>,
    ca: Interval,
    cb: Interval,
) -> (Vec<(f64, f64)>, Vec<(f64, f64)>) {
    let h_min = (cb.lo.x - ca.hi.x).max(0.0);
    let h_max = cb.hi.x - ca.lo.x;
    let mut ev = Vec::new();
    let (mut out, mut inn) = (Vec::new(), Vec::new());
    let outer = Some((ca.lo, cb.hi));
    scan_rec(g.curve, outer, h_min, &mut ev, Some((&g.xcuts, &mut out)));
    let inner = if ca.hi.le(cb.lo) {
        Some((ca.hi, cb.lo))
    } else {
        None
    };
    scan_rec(g.curve, inner, h_max, &mut ev, Some((&g.xcuts, &mut inn)));
    (out, inn)
}
