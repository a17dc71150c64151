//! A boustrophedon coverage plan on a map (docs/MATH.md section 8; the
//! baseline the billiard is compared with, docs/floorplans.md): free space
//! cut into rectangles of free cells ([`CellRect`]), each swept by a
//! lawnmower of wall-to-wall passes at most `2R` apart, the rectangles
//! visited nearest first and joined by shortest paths in free space.
//!
//! * Passes: a rectangle `w x t` (sweep along the side `w`) gets
//!   `k = ceil(t / 2R)` passes at `t (i + 1/2) / k`, `i = 0..k`: every point
//!   of it is within `t / 2k <= R` (straight across) of a pass, and passes
//!   run from wall to wall, so the sensor of radius `R` covers the
//!   rectangle, corners included. Consecutive passes are joined along the
//!   wall they end at.
//! * Order: from the current position, a breadth-first search over the
//!   free cells (4-neighbours) finds the nearest cell holding a start point
//!   (one per corner) of a rectangle not swept yet; that rectangle is swept
//!   next from that corner.
//! * Joins: the breadth-first path through cell centres, shortened by
//!   string pulling (a vertex is skipped whenever the straight segment past
//!   it stays in free space, checked exactly by [`segment_in_free`], which
//!   also refuses to slip between two obstacles through a grid vertex).

mod decompose;

pub use decompose::CellRect;

use crate::billiard::CurvePoint;
use crate::error::PlanError;
use crate::measure::segment_in_free;
use crate::FloorMap;
use ldc_core::Budget;
use std::collections::VecDeque;

/// Largest number of passes of a plan.
pub const MAX_PASSES: u64 = 10_000_000;

/// Direction of the passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Sweep {
    /// Passes along x (the decomposition by rows).
    Horizontal,
    /// Passes along y (the decomposition by columns).
    Vertical,
    /// Rectangles by rows, each swept along its longer side (the default:
    /// fewer turns).
    #[default]
    Longest,
}

/// Options of [`boustrophedon`].
#[derive(Clone, Debug)]
pub struct PlanOptions {
    /// Sensor radius `R` in map units (passes are at most `2R` apart;
    /// default 0.5).
    pub radius: f64,
    /// Direction of the passes (default [`Sweep::Longest`]).
    pub sweep: Sweep,
    /// Limits; a unit of work is one rectangle swept.
    pub budget: Budget,
    /// The vehicle's smallest turning radius `rho` in map units (default 0:
    /// a point robot). With `2 rho` above the pass spacing a U-turn between
    /// neighbouring passes does not fit, so each rectangle's passes are
    /// visited in a skip order whose consecutive passes are at least
    /// `2 rho` apart ([`skip_order`]).
    pub turn_radius: f64,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            radius: 0.5,
            sweep: Sweep::Longest,
            budget: Budget::default(),
            turn_radius: 0.0,
        }
    }
}

/// The rectangles of free cells of the decomposition by rows (module docs).
pub fn decompose_rects(map: &FloorMap) -> Vec<CellRect> {
    decompose::decompose(map, true)
}

/// A coverage plan: a polyline in map coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// The path's vertices (map coordinates).
    pub vertices: Vec<[f64; 2]>,
    /// The rectangles of the decomposition, in the order swept.
    pub cells: Vec<CellRect>,
    /// Total length.
    pub length: f64,
    /// Length of the joins between rectangles.
    pub join_length: f64,
}

impl Plan {
    /// The path as `(s, x)`: arc length and map position of every vertex.
    pub fn points(&self) -> impl Iterator<Item = (f64, [f64; 2])> + '_ {
        let mut s = 0.0;
        let mut prev = self.vertices.first().copied();
        self.vertices.iter().map(move |&v| {
            if let Some(p) = prev {
                s += dist(p, v);
            }
            prev = Some(v);
            (s, v)
        })
    }

    /// The vertices in the curve contract `(s, p, x)`, `p` normalised to
    /// the map's bounding box (the map the plan was made for).
    pub fn curve_points<'a>(&'a self, map: &'a FloorMap) -> impl Iterator<Item = CurvePoint> + 'a {
        self.points().map(|(s, x)| CurvePoint {
            s,
            p: map.normalise(x),
            x,
        })
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// The lawnmower of one rectangle.
struct Mower {
    /// Map bounds `[x0, x1] x [y0, y1]`.
    lo: [f64; 2],
    hi: [f64; 2],
    /// The axis the passes run along.
    along: usize,
    /// Positions of the passes across.
    passes: Vec<f64>,
}

impl Mower {
    /// Map bounds of a rectangle and the axis its passes run along.
    fn frame(map: &FloorMap, r: &CellRect, sweep: Sweep) -> ([f64; 2], [f64; 2], usize) {
        let lo = map.grid_point(r.i0 as f64, r.j0 as f64);
        let hi = map.grid_point(r.i1 as f64, r.j1 as f64);
        let along = match sweep {
            Sweep::Horizontal => 0,
            Sweep::Vertical => 1,
            Sweep::Longest => usize::from(r.height() > r.width()),
        };
        (lo, hi, along)
    }

    fn new(map: &FloorMap, r: &CellRect, sweep: Sweep, radius: f64, turn_radius: f64) -> Mower {
        let (lo, hi, along) = Mower::frame(map, r, sweep);
        let across = 1 - along;
        let t = hi[across] - lo[across];
        let k = passes_for(t, radius);
        let at = |i: usize| lo[across] + t * (i as f64 + 0.5) / k as f64;
        // the smallest jump in passes whose offset fits a U-turn: `m`
        // spacings of `t / k` at least `2 rho` (up to rounding)
        let spacing = t / k as f64;
        let jump = (2.0 * turn_radius / spacing * (1.0 - 1e-12))
            .ceil()
            .max(1.0) as usize;
        let passes = skip_order(k as usize, jump).into_iter().map(at).collect();
        Mower {
            lo,
            hi,
            along,
            passes,
        }
    }

    /// The four start points: `corner = (end along, end across)`, 0 = low.
    fn start(&self, corner: (usize, usize)) -> [f64; 2] {
        let a = if corner.0 == 0 { self.lo } else { self.hi }[self.along];
        let c = if corner.1 == 0 {
            self.passes[0]
        } else {
            self.passes[self.passes.len() - 1]
        };
        point(self.along, a, c)
    }

    /// The sweep's vertices from `corner`.
    fn sweep(&self, corner: (usize, usize), out: &mut Vec<[f64; 2]>) {
        let ends = [self.lo[self.along], self.hi[self.along]];
        let mut side = corner.0;
        let order: Vec<f64> = if corner.1 == 0 {
            self.passes.clone()
        } else {
            self.passes.iter().rev().copied().collect()
        };
        for c in order {
            out.push(point(self.along, ends[side], c));
            side = 1 - side;
            out.push(point(self.along, ends[side], c));
        }
    }
}

/// An order of the passes `0..n` in which consecutive passes are at least
/// `m` apart (docs/missions.md, section 10): blocks of `2m` passes, the last
/// one taking the rest (`2m` to `4m - 1` passes), each visited by residue
/// classes, `m - 1, 2m - 1, ..., m - 2, 2m - 2, ..., 0, m, ...` from its
/// first pass. Inside a class the step is `m`; from the top of one class to
/// the bottom of the next it is at least `m + 1`; from the last pass of a
/// block (its class 0, at least `m` above the block's start) to the first
/// of the next (`m - 1` above that block's start) at least `m`. With
/// `m = 1`, or fewer than `2m` passes, the plain order `0..n` (no such
/// order exists for `2 <= n < 2m`: a pass `i` with `n - m <= i <= m - 1` is
/// less than `m` from every other; the caller's U-turns then do not fit).
pub fn skip_order(n: usize, m: usize) -> Vec<usize> {
    if m <= 1 || n < 2 * m {
        return (0..n).collect();
    }
    let blocks = n / (2 * m);
    let mut out = Vec::with_capacity(n);
    for b in 0..blocks {
        let base = b * 2 * m;
        let size = if b + 1 == blocks { n - base } else { 2 * m };
        for class in (0..m).rev() {
            out.extend((class..size).step_by(m).map(|k| base + k));
        }
    }
    out
}

fn passes_for(t: f64, radius: f64) -> u64 {
    ((t / (2.0 * radius)).ceil() as u64).max(1)
}

fn point(along: usize, a: f64, c: f64) -> [f64; 2] {
    if along == 0 {
        [a, c]
    } else {
        [c, a]
    }
}

/// A free cell whose closure holds `p`.
fn cell_of(map: &FloorMap, p: [f64; 2]) -> Option<(usize, usize)> {
    let u = map.to_cell_units(p);
    let near = |v: f64| {
        let r = v.round();
        if (v - r).abs() <= crate::measure::SNAP {
            vec![r as i64 - 1, r as i64]
        } else {
            vec![v.floor() as i64]
        }
    };
    for i in near(u[0]) {
        for j in near(u[1]) {
            if map.is_free_at(i, j) {
                return Some((i as usize, j as usize));
            }
        }
    }
    None
}

/// Plan a boustrophedon covering the whole free space (module docs),
/// starting at the free cell nearest the map's lower-left corner.
///
/// ```
/// use ldc_floor::{boustrophedon, FloorMap, PlanOptions, TextOptions};
/// let m = FloorMap::from_text("#...\n....\n", &TextOptions::default()).unwrap();
/// let p = boustrophedon(&m, &PlanOptions { radius: 0.5, ..Default::default() }).unwrap();
/// // two rectangles (the bottom row, and the three cells above it), one pass
/// // per row of cells (4 and 3 long), joined along the right wall (1 long)
/// assert_eq!(p.cells.len(), 2);
/// assert_eq!(p.vertices, vec![[0.0, 0.5], [4.0, 0.5], [4.0, 1.5], [1.0, 1.5]]);
/// assert!((p.length - 8.0).abs() < 1e-12 && (p.join_length - 1.0).abs() < 1e-12);
/// // as (s, p, x) rows for the curve CSV
/// let last = p.curve_points(&m).last().unwrap();
/// assert_eq!((last.s, last.p, last.x), (8.0, [0.25, 0.75], [1.0, 1.5]));
/// ```
pub fn boustrophedon(map: &FloorMap, options: &PlanOptions) -> Result<Plan, PlanError> {
    let radius = options.radius;
    if !(radius.is_finite() && radius > 0.0) {
        return Err(PlanError::Radius { value: radius });
    }
    let rho = options.turn_radius;
    if !(rho.is_finite() && rho >= 0.0) {
        return Err(PlanError::TurnRadius { value: rho });
    }
    let rects = decompose::decompose(map, options.sweep != Sweep::Vertical);
    let passes = rects.iter().fold(0u64, |n, r| {
        let (lo, hi, along) = Mower::frame(map, r, options.sweep);
        n.saturating_add(passes_for(hi[1 - along] - lo[1 - along], radius))
    });
    if passes > MAX_PASSES {
        return Err(PlanError::TooManyPasses {
            passes,
            max: MAX_PASSES,
        });
    }
    let mowers: Vec<Mower> = rects
        .iter()
        .map(|r| Mower::new(map, r, options.sweep, radius, options.turn_radius))
        .collect();
    let starts = start_cells(map, &mowers);
    let meter = options.budget.start();
    let mut done = vec![false; mowers.len()];
    let mut plan = Plan {
        vertices: Vec::new(),
        cells: Vec::with_capacity(mowers.len()),
        length: 0.0,
        join_length: 0.0,
    };
    let (fi, fj) = map.first_free_cell();
    let mut at = (fi, fj);
    while let Some((path, k, corner)) = nearest(map, &starts, &done, at) {
        if let Some(stop) = meter.check(plan.cells.len() as u64) {
            return Err(PlanError::Budget {
                stop: stop.name(),
                cells: plan.cells.len(),
                total: mowers.len(),
            });
        }
        let target = mowers[k].start(corner);
        if let Some(&from) = plan.vertices.last() {
            let mut pts = vec![from];
            pts.extend(path.iter().skip(1).map(|&(i, j)| map.centre(i, j)));
            pts.push(target);
            let pulled = string_pull(map, &pts);
            plan.join_length += pulled.windows(2).map(|w| dist(w[0], w[1])).sum::<f64>();
            plan.vertices.extend(pulled.iter().skip(1));
        }
        mowers[k].sweep(corner, &mut plan.vertices);
        done[k] = true;
        plan.cells.push(rects[k]);
        let end = plan.vertices[plan.vertices.len() - 1];
        at = cell_of(map, end).unwrap_or(at);
    }
    plan.vertices
        .dedup_by(|a, b| crate::measure::same(a[0], b[0]) && crate::measure::same(a[1], b[1]));
    plan.length = plan.vertices.windows(2).map(|w| dist(w[0], w[1])).sum();
    Ok(plan)
}

/// For every cell, the rectangles (and corners) with a start point in it.
fn start_cells(map: &FloorMap, mowers: &[Mower]) -> Vec<Vec<(usize, (usize, usize))>> {
    let (nx, ny) = map.size();
    let mut starts = vec![Vec::new(); nx * ny];
    for (k, m) in mowers.iter().enumerate() {
        for corner in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            if let Some((i, j)) = cell_of(map, m.start(corner)) {
                starts[j * nx + i].push((k, corner));
            }
        }
    }
    starts
}

/// Breadth-first search from `from` to the nearest start cell of a
/// rectangle not swept yet: the cell path, the rectangle and its corner.
#[allow(clippy::type_complexity)]
fn nearest(
    map: &FloorMap,
    starts: &[Vec<(usize, (usize, usize))>],
    done: &[bool],
    from: (usize, usize),
) -> Option<(Vec<(usize, usize)>, usize, (usize, usize))> {
    let (nx, ny) = map.size();
    let mut parent = vec![usize::MAX; nx * ny];
    let s = from.1 * nx + from.0;
    parent[s] = s;
    let mut queue = VecDeque::from([s]);
    while let Some(c) = queue.pop_front() {
        if let Some(&(k, corner)) = starts[c].iter().find(|(k, _)| !done[*k]) {
            let mut path = vec![(c % nx, c / nx)];
            let mut p = c;
            while parent[p] != p {
                p = parent[p];
                path.push((p % nx, p / nx));
            }
            path.reverse();
            return Some((path, k, corner));
        }
        let (i, j) = (c % nx, c / nx);
        let mut push = |n: usize| {
            if parent[n] == usize::MAX && map.mask()[n] {
                parent[n] = c;
                queue.push_back(n);
            }
        };
        if i > 0 {
            push(c - 1);
        }
        if i + 1 < nx {
            push(c + 1);
        }
        if j > 0 {
            push(c - nx);
        }
        if j + 1 < ny {
            push(c + nx);
        }
    }
    None
}

/// Shorten a polyline in free space: from each kept vertex go on to the
/// next vertex as long as the straight segment to it stays in free space.
fn string_pull(map: &FloorMap, pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out = vec![pts[0]];
    let mut i = 0;
    while i + 1 < pts.len() {
        let mut j = i + 1;
        while j + 1 < pts.len() && segment_in_free(map, pts[i], pts[j + 1]) {
            j += 1;
        }
        out.push(pts[j]);
        i = j;
    }
    out
}

#[cfg(test)]
mod tests;
