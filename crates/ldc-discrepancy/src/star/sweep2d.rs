//! Exact star discrepancy in two dimensions in `O(n log^2 n)`: a sweep over
//! the first coordinate with a kinetic segment tree over the second
//! (docs/qmc.md, "Exact star discrepancy in 2D"; the sweep of Dobkin,
//! Eppstein and Mitchell, ACM TOG 15(4), 1996, section 4, with the kinetic
//! tree in place of their dynamic convex hulls).
//!
//! For the closed boxes `[0, a] x [0, b_j]` (`b_j` the distinct second
//! coordinates) the sweep keeps, at time `a`, the lines
//! `C_j / n - a b_j` with `C_j = #{x <= a, y <= b_j}`; a point `(x, y)`
//! reached by the sweep adds 1 to `C_j` for every `b_j >= y`, a suffix.
//! For the open boxes `[0, a) x [0, b_j)` (`b_j` also 1) the lines are
//! `a b_j - O_j / n` with `O_j = #{x < a, y < b_j}`, the point adding to
//! `b_j > y`. The maximum of both over every first coordinate (and 1 for
//! the open boxes) is the star discrepancy (docs/MATH.md section 2.1). The
//! value of each line is computed by the same expression as the rest of the
//! star code (`fl(fl(count / n) - fl(a b))` and its mirror), and every line
//! within the tree's rounding slack of the best value so far is evaluated
//! (kinetic::Kinetic::report), so the result is the same double as the DEM
//! decomposition's and brute force's on every input.

use super::exact::make_box;
use super::input::Pts;
use super::kinetic::{Kinetic, SLACK};
use super::StarResult;
use crate::{BoxKind, DiscrepancyError};
use ldc_core::search::same;
use ldc_core::{Meter, Par, Stop};

/// Events between two looks at the budget.
const CHECK_EVERY: usize = 1 << 12;

/// The points sorted by first coordinate, with the rank of their second
/// coordinate among the distinct values `ys` (sorted).
struct Sorted {
    /// `(x, rank of y)`, sorted by `x`.
    events: Vec<(f64, u32)>,
    ys: Vec<f64>,
}

/// Non-negative doubles order like their bit patterns (`-0.0` is made `0.0`).
fn key(v: f64) -> u64 {
    (v + 0.0).to_bits()
}

fn sorted(p: &Pts) -> Sorted {
    let mut by_y: Vec<(u64, u32)> = (0..p.n).map(|i| (key(p.c(i, 1)), i as u32)).collect();
    by_y.sort_unstable();
    let mut rank = vec![0u32; p.n];
    let mut ys: Vec<f64> = Vec::new();
    let mut last = None;
    for &(y, i) in &by_y {
        if last != Some(y) {
            ys.push(f64::from_bits(y));
            last = Some(y);
        }
        rank[i as usize] = (ys.len() - 1) as u32;
    }
    drop(by_y);
    let mut by_x: Vec<(u64, u32)> = (0..p.n).map(|i| (key(p.c(i, 0)), rank[i])).collect();
    drop(rank);
    by_x.sort_unstable();
    let events = by_x
        .into_iter()
        .map(|(x, r)| (f64::from_bits(x), r))
        .collect();
    Sorted { events, ys }
}

/// The best line of one side: value, corner, and whether the sweep stopped.
struct Side {
    value: f64,
    corner: [f64; 2],
    stop: Option<Stop>,
}

/// Offer the lines above `best` at the tree's current time `a`; a line's
/// slope `m` names its second coordinate `b = sign m`.
fn offer(tree: &Kinetic, sign: f64, a: f64, best: &mut Side, buf: &mut Vec<(f64, f64)>) {
    let (m, top) = tree.top();
    if top > best.value {
        *best = Side {
            value: top,
            corner: [a, sign * m],
            stop: None,
        };
    }
    if top + SLACK < best.value {
        return;
    }
    buf.clear();
    tree.report(best.value, buf);
    for &(m, v) in buf.iter() {
        if v > best.value {
            best.value = v;
            best.corner = [a, sign * m];
        }
    }
}

/// The closed boxes `[0, a] x [0, b]`, `a` a first and `b` a second coordinate.
fn closed(s: &Sorted, n: usize, meter: &Meter) -> Side {
    let mut tree = Kinetic::new(&s.ys, n, 0.0);
    let mut best = Side {
        value: f64::NEG_INFINITY,
        corner: [0.0; 2],
        stop: None,
    };
    let mut buf = Vec::new();
    let (ev, len) = (&s.events, s.ys.len());
    let mut i = 0;
    let mut round = 0;
    while i < ev.len() {
        let a = ev[i].0;
        while i < ev.len() && same(ev[i].0, a) {
            tree.add(ev[i].1 as usize, len, 1);
            i += 1;
        }
        tree.advance(a);
        offer(&tree, 1.0, a, &mut best, &mut buf);
        round += 1;
        if round % CHECK_EVERY == 0
            && let Some(stop) = meter.interrupted()
        {
            best.stop = Some(stop);
            return best;
        }
    }
    best
}

/// The open boxes `[0, a) x [0, b)`, `a` a first coordinate or 1, `b` a
/// second coordinate or 1.
fn open(s: &Sorted, n: usize, meter: &Meter) -> Side {
    let mut b = s.ys.clone();
    if b.last().is_none_or(|&y| y < 1.0) {
        b.push(1.0);
    }
    let neg: Vec<f64> = b.iter().map(|&y| -y).collect();
    let mut tree = Kinetic::new(&neg, n, 0.0);
    drop(neg);
    let mut best = Side {
        value: f64::NEG_INFINITY,
        corner: [0.0; 2],
        stop: None,
    };
    let mut buf = Vec::new();
    let (ev, len) = (&s.events, b.len());
    let mut i = 0;
    let mut round = 0;
    while i < ev.len() {
        let a = ev[i].0;
        tree.advance(a);
        offer(&tree, -1.0, a, &mut best, &mut buf);
        while i < ev.len() && same(ev[i].0, a) {
            tree.add(ev[i].1 as usize + 1, len, -1);
            i += 1;
        }
        round += 1;
        if round % CHECK_EVERY == 0
            && let Some(stop) = meter.interrupted()
        {
            best.stop = Some(stop);
            return best;
        }
    }
    if ev.last().is_none_or(|e| e.0 < 1.0) {
        tree.advance(1.0);
        offer(&tree, -1.0, 1.0, &mut best, &mut buf);
    }
    best
}

/// The exact star discrepancy of a 2D set (or, when `meter` stops it, the
/// best value found, with the reason). Both sides run at once when `par`
/// has two threads.
pub(crate) fn exact_sweep_2d(
    p: &Pts,
    par: Par,
    meter: &Meter,
) -> Result<(StarResult, Option<Stop>), DiscrepancyError> {
    debug_assert!(p.d == 2 && p.n >= 1);
    let s = sorted(p);
    let kinds = vec![BoxKind::Closed, BoxKind::Open];
    let sides = par.install(|| par.map(kinds, |k| (k, side(&s, p.n, k, meter))))?;
    let stop = sides.iter().find_map(|(_, s)| s.stop);
    // the closed side first on a tie (either box attains the value)
    let mut win = (BoxKind::Open, [1.0; 2], f64::NEG_INFINITY);
    for (kind, side) in sides {
        if side.value > win.2 {
            win = (kind, side.corner, side.value);
        }
    }
    let b = make_box(p, win.1.to_vec(), win.0);
    debug_assert!(stop.is_some() || b.local.to_bits() == win.2.to_bits());
    Ok((
        StarResult {
            value: b.local,
            attained: b,
        },
        stop,
    ))
}

fn side(s: &Sorted, n: usize, kind: BoxKind, meter: &Meter) -> Side {
    match kind {
        BoxKind::Closed => closed(s, n, meter),
        BoxKind::Open => open(s, n, meter),
    }
}
