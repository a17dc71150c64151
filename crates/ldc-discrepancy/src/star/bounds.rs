//! Certified bounds by a bracketing cover of the corners (after Thiemard,
//! "An algorithm to compute bounds for the star discrepancy", 2001).
//!
//! A cell is a set of corners `a <= r <= b`. Point counts and volume are
//! non-decreasing in `r`, so on the cell
//!
//! * `#[0,r]/n - vol r <= #[0,b]/n - vol a`,
//! * `vol r - #[0,r)/n <= vol b - #[0,a)/n`,
//!
//! and the four corner values `#[0,b]/n - vol b`, `vol b - #[0,b)/n`,
//! `#[0,a]/n - vol a`, `vol a - #[0,a)/n` are exact local discrepancies, so
//! lower bounds. The upper bound exceeds the best corner value by at most
//! `vol b - vol a`, so splitting cells until that is below the gap (or until
//! the cell's upper bound is below the best lower bound plus the gap)
//! certifies `upper - lower <= gap`.
//!
//! Each cell keeps `#[0,a)` and the list of points that are in `[0, b]` but
//! not in `[0, a)`; a child only scans that list. Cells are split along the
//! axis and at the place that minimise the larger child's `vol b - vol a`.
//! The search is depth first per subtree (little memory), the subtrees run in
//! parallel, and each settles its cells against its own lower bound (started
//! from the heuristic's), so the result does not depend on the thread count.

use super::exact::make_box;
use super::heuristic::{self, HeuristicOptions};
use super::input::{volume, Pts};
use super::{BoxKind, StarBox, StarError};
use ldc_core::Par;
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// Options of [`star_bounds`].
#[derive(Clone, Debug)]
pub struct BoundsOptions {
    /// Target `upper - lower` (default 0.01).
    pub gap: f64,
    /// Wall-clock budget (default none): when it runs out the bounds reached
    /// are returned with [`StarBounds::gap_reached`] false.
    pub budget: Option<Duration>,
    /// Threads.
    pub par: Par,
    /// Seed of the heuristic that supplies the starting lower bound.
    pub seed: u64,
    /// Heuristic iterations per restart for the starting lower bound
    /// (default 2000; 0 to skip).
    pub heuristic_iterations: usize,
}

impl Default for BoundsOptions {
    fn default() -> Self {
        BoundsOptions {
            gap: 0.01,
            budget: None,
            par: Par::Auto,
            seed: 0,
            heuristic_iterations: 2000,
        }
    }
}

/// Certified bounds on the star discrepancy.
#[derive(Clone, Debug)]
pub struct StarBounds {
    /// A lower bound: the local discrepancy of [`StarBounds::attained`].
    pub lower: f64,
    /// An upper bound (rounded up by a few ulps for the floating-point
    /// evaluation of volumes).
    pub upper: f64,
    /// Whether `upper - lower <= gap` was reached within the budget.
    pub gap_reached: bool,
    /// Cells evaluated.
    pub cells: u64,
    /// The box attaining `lower`.
    pub attained: StarBox,
}

/// Certified `[lower, upper]` with `upper - lower <= opts.gap` (unless the
/// budget runs out first; see [`StarBounds::gap_reached`]).
pub fn star_bounds<P: AsRef<[f64]>>(
    points: &[P],
    opts: &BoundsOptions,
) -> Result<StarBounds, StarError> {
    let p = Pts::from_rows(points)?;
    run(&p, opts)
}

struct Cell {
    a: Vec<f64>,
    b: Vec<f64>,
    /// `#[0, a)`.
    base: usize,
    /// Points in `[0, b]` and not in `[0, a)`.
    pts: Vec<u32>,
}

#[derive(Clone)]
struct Low {
    value: f64,
    corner: Vec<f64>,
    kind: BoxKind,
}

struct Outcome {
    upper: f64,
    low: Low,
    cells: u64,
}

struct Ctx<'a> {
    p: &'a Pts,
    nf: f64,
    gap: f64,
    slack: f64,
    deadline: Option<Instant>,
}

impl Ctx<'_> {
    /// Upper bound of a cell; raises `low` with its corner values.
    fn evaluate(&self, c: &Cell, low: &mut Low) -> f64 {
        let mut open_b = c.base;
        let mut closed_a = c.base;
        for &i in &c.pts {
            let row = self.p.row(i as usize);
            let mut lt_b = true;
            let mut le_a = true;
            for ((&x, &b), &a) in row.iter().zip(&c.b).zip(&c.a) {
                lt_b &= x < b;
                le_a &= x <= a;
            }
            open_b += usize::from(lt_b);
            closed_a += usize::from(le_a);
        }
        let closed_b = c.base + c.pts.len();
        let (va, vb, nf) = (volume(&c.a), volume(&c.b), self.nf);
        let cands = [
            (closed_b as f64 / nf - vb, &c.b, BoxKind::Closed),
            (vb - open_b as f64 / nf, &c.b, BoxKind::Open),
            (closed_a as f64 / nf - va, &c.a, BoxKind::Closed),
            (va - c.base as f64 / nf, &c.a, BoxKind::Open),
        ];
        for (v, r, kind) in cands {
            if v > low.value {
                low.value = v;
                low.corner.clone_from(r);
                low.kind = kind;
            }
        }
        (vb - c.base as f64 / nf).max(closed_b as f64 / nf - va) + self.slack
    }

    /// Split along the axis minimising the larger child's `vol b - vol a`;
    /// `Err(cell)` when no split makes progress (widths at rounding level).
    fn split(&self, c: Cell) -> Result<(Cell, Cell), Cell> {
        let d = self.p.d;
        // (larger child's vol b - vol a, minus the slab volume, axis, place)
        let mut best = (f64::INFINITY, 0.0, usize::MAX, 0.0);
        for k in 0..d {
            if c.b[k] <= c.a[k] {
                continue;
            }
            let (mut pa, mut pb) = (1.0, 1.0);
            for j in 0..d {
                if j != k {
                    pa *= c.a[j];
                    pb *= c.b[j];
                }
            }
            let (ak, bk) = (c.a[k], c.b[k]);
            let mut m = (ak * pa + bk * pb) / (pa + pb);
            if !(m > ak && m < bk) {
                m = 0.5 * (ak + bk);
                if !(m > ak && m < bk) {
                    continue;
                }
            }
            let worst = (m * pb - ak * pa).max(bk * pb - m * pa);
            let slab = -(bk - ak) * pb;
            if worst < best.0 || (worst <= best.0 && slab < best.1) {
                best = (worst, slab, k, m);
            }
        }
        let (_, _, k, m) = best;
        if k == usize::MAX {
            return Err(c);
        }
        let mut b1 = c.b.clone();
        b1[k] = m;
        let mut a2 = c.a.clone();
        a2[k] = m;
        let mut p1 = Vec::with_capacity(c.pts.len());
        let mut p2 = Vec::with_capacity(c.pts.len());
        let mut base2 = c.base;
        for &i in &c.pts {
            let row = self.p.row(i as usize);
            if row[k] <= m {
                p1.push(i);
            }
            if row.iter().zip(&a2).all(|(&x, &a)| x < a) {
                base2 += 1;
            } else {
                p2.push(i);
            }
        }
        Ok((
            Cell {
                a: c.a,
                b: b1,
                base: c.base,
                pts: p1,
            },
            Cell {
                a: a2,
                b: c.b,
                base: base2,
                pts: p2,
            },
        ))
    }

    /// Depth-first search of one subtree.
    fn subtree(&self, root: Cell, mut low: Low) -> (Outcome, bool) {
        let mut stack = vec![root];
        let mut upper = f64::NEG_INFINITY;
        let mut cells = 0u64;
        let mut expired = false;
        while let Some(c) = stack.pop() {
            cells += 1;
            if cells % 256 == 0 {
                if let Some(t) = self.deadline {
                    if Instant::now() > t {
                        expired = true;
                    }
                }
            }
            let u = self.evaluate(&c, &mut low);
            if expired || u <= low.value + self.gap {
                upper = upper.max(u);
                continue;
            }
            match self.split(c) {
                Ok((c1, c2)) => {
                    stack.push(c2);
                    stack.push(c1);
                }
                Err(_) => upper = upper.max(u),
            }
        }
        (Outcome { upper, low, cells }, expired)
    }
}

pub(crate) fn run(p: &Pts, opts: &BoundsOptions) -> Result<StarBounds, StarError> {
    if !(opts.gap.is_finite() && opts.gap > 0.0) {
        return Err(StarError::InvalidGap { gap: opts.gap });
    }
    let start = Instant::now();
    let deadline = opts.budget.map(|b| start + b);
    let d = p.d;
    let mut low = Low {
        value: f64::NEG_INFINITY,
        corner: vec![1.0; d],
        kind: BoxKind::Open,
    };
    if opts.heuristic_iterations > 0 {
        let h = HeuristicOptions {
            seed: opts.seed,
            iterations: opts.heuristic_iterations,
            restarts: 8,
            budget: opts.budget.map(|b| b / 4),
            par: opts.par,
        };
        let r = heuristic::run(p, &h)?;
        low = Low {
            value: r.value,
            corner: r.attained.corner,
            kind: r.attained.kind,
        };
    }
    let ctx = Ctx {
        p,
        nf: p.n as f64,
        gap: opts.gap,
        slack: 4.0 * (d as f64 + 1.0) * f64::EPSILON,
        deadline,
    };
    let root = Cell {
        a: vec![0.0; d],
        b: vec![1.0; d],
        base: 0,
        pts: (0..p.n as u32).collect(),
    };
    // breadth-first to a frontier of subtrees (fixed size: thread-independent)
    let mut frontier = vec![root];
    let mut settled_upper = f64::NEG_INFINITY;
    let mut cells = 0u64;
    while !frontier.is_empty() && frontier.len() < 256 {
        let mut next = Vec::with_capacity(2 * frontier.len());
        for c in frontier {
            cells += 1;
            let u = ctx.evaluate(&c, &mut low);
            if u <= low.value + ctx.gap {
                settled_upper = settled_upper.max(u);
            } else {
                match ctx.split(c) {
                    Ok((c1, c2)) => {
                        next.push(c1);
                        next.push(c2);
                    }
                    Err(_) => settled_upper = settled_upper.max(u),
                }
            }
        }
        frontier = next;
    }
    let low0 = low.clone();
    let go = |c: Cell| ctx.subtree(c, low0.clone());
    let outs: Vec<(Outcome, bool)> = if opts.par.is_parallel() {
        opts.par
            .install(|| frontier.into_par_iter().map(go).collect::<Vec<_>>())?
    } else {
        frontier.into_iter().map(go).collect()
    };
    let mut upper = settled_upper;
    let mut expired = false;
    for (o, e) in outs {
        upper = upper.max(o.upper);
        cells += o.cells;
        expired |= e;
        if o.low.value > low.value {
            low = o.low;
        }
    }
    let attained = make_box(p, low.corner, low.kind);
    let lower = attained.local;
    let upper = upper.max(lower);
    Ok(StarBounds {
        lower,
        upper,
        gap_reached: !expired && upper - lower <= opts.gap,
        cells,
        attained,
    })
}
