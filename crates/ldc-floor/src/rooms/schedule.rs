//! The room-aware coverage path (docs/floorplans.md, "Rooms"): a billiard
//! in every region, resumed where it stopped, and a closed depth-first tour
//! of the region graph, repeated, that decides which region comes next.
//!
//! * **Schedule.** The region graph has the regions as vertices and one
//!   edge per door. The walk repeats one closed tour of it
//!   ([`super::tour()`]): depth first from the start region, leaving each
//!   region by the nearest door to an unvisited region, back through the
//!   door it came in by when there is none. One round takes every door of
//!   the spanning tree once each way (`2 (n - 1)` moves for `n` regions), a
//!   region of tree degree `k` is visited `k` times per round, and a visit
//!   re-enters a region through the door the walk left it by, where the
//!   region's billiard stopped (see Transits), so walks in are short.
//! * **Quota.** A visit to `v` owes `q_v = area_v / (k_v w)` of length
//!   (`w` = [`RoomsOptions::width`]), so that `visits * q_v` is
//!   proportional to the area. Whatever a visit spends in the region (the
//!   walk in from the door, the billiard, the walk out) is booked against
//!   the region's running total; the billiard gets the rest of what the
//!   region is owed, so the length in each region stays within one quota
//!   and one transit of its share at every moment, as long as no region's
//!   transits in a round exceed its round quota `area_v / w` (a corridor
//!   that every round crosses many times can: it then gets more than its
//!   share, docs/floorplans.md, "Rooms").
//! * **Starts.** Each region's billiard starts in the region's corner cell
//!   nearest to where the walk first enters it.
//! * **Transits.** From a door to the billiard's resume point and from its
//!   stop to the next door: the breadth-first path through the region's
//!   cells, shortened by string pulling (every straight piece checked in
//!   free space by `segment_in_free`). After its quota the billiard goes
//!   on until it passes within [`RoomsOptions::near`] of the next door (at
//!   most one more quota), so the walk out is short, and in a room with one
//!   door so is the walk in of the next visit.

use super::tour::tour;
use super::{rooms, Door, RoomOptions, Rooms};
use crate::billiard::{Billiard, BilliardOptions, CurvePoint, PolylineIter, GOLDEN_SLOPE};
use crate::error::BilliardError;
use crate::measure::segment_in_free;
use crate::FloorMap;
use std::collections::VecDeque;

/// Options of [`rooms_path`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoomsOptions {
    /// The decomposition.
    pub rooms: RoomOptions,
    /// Start (map coordinates; default: the free cell nearest the lower-left
    /// corner).
    pub start: Option<[f64; 2]>,
    /// `Some(d)`: every region's billiard has direction `d`; `None`: the
    /// slope matched to each region ([`auto_direction`]).
    pub direction: Option<[f64; 2]>,
    /// A visit's quota is `area / (doors * width)` (map units; default 3
    /// cells): one round of the tour covers the plan `width` apart.
    pub width: Option<f64>,
    /// After its quota the billiard goes on until it is this close to the
    /// next door (map units; default two cells).
    pub near: Option<f64>,
}

/// One visit of the walk to a region.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Visit {
    /// The region.
    pub region: usize,
    /// Arc length at which the walk entered and left it.
    pub s: [f64; 2],
}

/// The room-aware path and how it was made.
#[derive(Clone, Debug, PartialEq)]
pub struct RoomsPath {
    /// The polyline's vertices (`s, p, x`).
    pub vertices: Vec<CurvePoint>,
    /// The visits in order.
    pub visits: Vec<Visit>,
    /// The decomposition.
    pub rooms: Rooms,
    /// The direction of each region's billiard.
    pub directions: Vec<[f64; 2]>,
}

/// The slope matched to a region whose bounding box is `w x h` cells:
/// `(sqrt5 - 1)/2 * h / w`. Unfolded, the billiard in a `w x h` rectangle is
/// the flow on a `2w x 2h` torus, whose slope in the torus's own
/// coordinates is `slope * w / h`: this makes it the golden ratio's, with
/// all partial quotients 1 (docs/MATH.md section 9.2, badly approximable),
/// whatever the aspect. Irrational in cell units, so it equidistributes.
pub fn direction_for(w: usize, h: usize) -> [f64; 2] {
    [1.0, GOLDEN_SLOPE * h as f64 / w as f64]
}

/// The largest of the first `n` partial quotients of the continued
/// fraction of `x > 0` (`a1, a2, ...`; the integer part left out), the
/// measure of how badly approximable a slope is (docs/MATH.md section 9.2).
pub fn max_partial_quotient(x: f64, n: usize) -> u64 {
    let mut f = x.abs().fract();
    let mut worst = 0u64;
    for _ in 0..n {
        if f < 1e-9 {
            return u64::MAX;
        }
        let y = 1.0 / f;
        let a = y.floor();
        worst = worst.max(a as u64);
        f = y - a;
    }
    worst
}

/// The region billiards' state during the walk.
struct Cursor<'b, 'm> {
    it: std::iter::Peekable<PolylineIter<'b, 'm>>,
    /// Current position and arc length of the region's billiard.
    at: [f64; 2],
    s: f64,
}

impl Cursor<'_, '_> {
    /// Move the billiard on by `len`; the vertices passed (the end included).
    fn advance(&mut self, len: f64, out: &mut Vec<[f64; 2]>) {
        let end = self.s + len;
        while let Some(v) = self.it.peek().copied() {
            if v.s <= self.s {
                self.it.next();
                continue;
            }
            if v.s <= end {
                out.push(v.x);
                self.at = v.x;
                self.s = v.s;
                self.it.next();
            } else {
                let t = (end - self.s) / (v.s - self.s);
                self.at = lerp(self.at, v.x, t);
                self.s = end;
                out.push(self.at);
                return;
            }
        }
    }

    /// Move on until within `r` of `p`, at most `cap` of length.
    fn advance_near(&mut self, p: [f64; 2], r: f64, cap: f64, out: &mut Vec<[f64; 2]>) {
        if dist(self.at, p) <= r {
            return;
        }
        let end = self.s + cap;
        while let Some(v) = self.it.peek().copied() {
            if v.s <= self.s {
                self.it.next();
                continue;
            }
            let seg_end = v.s.min(end);
            let t_end = (seg_end - self.s) / (v.s - self.s);
            if let Some(t) = first_within(self.at, v.x, p, r).filter(|&t| t <= t_end) {
                let q = lerp(self.at, v.x, t);
                self.s += t * (v.s - self.s);
                self.at = q;
                out.push(q);
                return;
            }
            if v.s <= end {
                out.push(v.x);
                self.at = v.x;
                self.s = v.s;
                self.it.next();
            } else {
                let q = lerp(self.at, v.x, t_end);
                self.at = q;
                self.s = end;
                out.push(q);
                return;
            }
        }
    }
}

fn lerp(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// The first `t in [0, 1]` with `|a + t (b - a) - p| <= r`.
fn first_within(a: [f64; 2], b: [f64; 2], p: [f64; 2], r: f64) -> Option<f64> {
    let d = [b[0] - a[0], b[1] - a[1]];
    let f = [a[0] - p[0], a[1] - p[1]];
    let qa = d[0] * d[0] + d[1] * d[1];
    let qb = 2.0 * (f[0] * d[0] + f[1] * d[1]);
    let qc = f[0] * f[0] + f[1] * f[1] - r * r;
    if qc <= 0.0 {
        return Some(0.0);
    }
    if qa == 0.0 {
        return None;
    }
    let disc = qb * qb - 4.0 * qa * qc;
    if disc < 0.0 {
        return None;
    }
    let t = (-qb - disc.sqrt()) / (2.0 * qa);
    (0.0..=1.0).contains(&t).then_some(t)
}

/// Breadth-first parents over one region's cells towards one door cell.
struct Field {
    parent: Vec<u32>,
}

struct Transits<'a> {
    map: &'a FloorMap,
    rooms: &'a Rooms,
    /// `(door, side)` -> field, made when first needed.
    fields: std::collections::HashMap<(usize, usize), Field>,
}

impl Transits<'_> {
    fn field(&mut self, door: usize, side: usize) -> &Field {
        let (map, rooms) = (self.map, self.rooms);
        self.fields.entry((door, side)).or_insert_with(|| {
            let (nx, ny) = map.size();
            let d: &Door = &rooms.doors[door];
            let region = d.regions[side] as u32;
            let (ci, cj) = d.cells[side];
            let mut parent = vec![u32::MAX; nx * ny];
            let s = cj * nx + ci;
            parent[s] = s as u32;
            let mut q = VecDeque::from([s]);
            while let Some(c) = q.pop_front() {
                let (i, j) = (c % nx, c / nx);
                let mut push = |n: usize| {
                    if parent[n] == u32::MAX && rooms.label[n] == region {
                        parent[n] = c as u32;
                        q.push_back(n);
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
            Field { parent }
        })
    }

    /// The path from `x` (in region `door.regions[side]`) to the door
    /// point, string-pulled; `x` first, the door point last.
    fn door_path(&mut self, x: [f64; 2], door: usize, side: usize) -> Vec<[f64; 2]> {
        let (map, rooms) = (self.map, self.rooms);
        let (nx, _) = map.size();
        let region = rooms.doors[door].regions[side] as u32;
        let target = rooms.doors[door].point;
        let start = map.closure_cells(x).and_then(|(ci, cj)| {
            ci.iter()
                .flat_map(|&i| cj.iter().map(move |&j| (i, j)))
                .find(|&(i, j)| {
                    map.is_free_at(i, j) && rooms.label[j as usize * nx + i as usize] == region
                })
        });
        let f = self.field(door, side);
        let mut pts = vec![x];
        if let Some((i, j)) = start {
            let mut c = j as usize * nx + i as usize;
            if f.parent[c] != u32::MAX {
                while f.parent[c] as usize != c {
                    c = f.parent[c] as usize;
                    pts.push(map.centre(c % nx, c / nx));
                }
            }
        }
        pts.push(target);
        string_pull(map, &pts)
    }
}

impl Transits<'_> {
    /// From door `a` to door `b` through their common region (`sa`, `sb`:
    /// the region's side of each), string-pulled.
    fn between(&mut self, a: usize, sa: usize, b: usize, sb: usize) -> Vec<[f64; 2]> {
        let (map, rooms) = (self.map, self.rooms);
        let (nx, _) = map.size();
        let f = self.field(b, sb);
        let (ci, cj) = rooms.doors[a].cells[sa];
        let mut pts = vec![rooms.doors[a].point];
        let mut c = cj * nx + ci;
        if f.parent[c] != u32::MAX {
            pts.push(map.centre(ci, cj));
            while f.parent[c] as usize != c {
                c = f.parent[c] as usize;
                pts.push(map.centre(c % nx, c / nx));
            }
        }
        pts.push(rooms.doors[b].point);
        string_pull(map, &pts)
    }
}

/// Shorten a polyline in free space: from each kept vertex jump to the
/// farthest later vertex the straight segment reaches in free space
/// (found by galloping, then bisection; every jump checked exactly).
pub(crate) fn string_pull(map: &FloorMap, pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out = vec![pts[0]];
    let mut i = 0;
    let n = pts.len();
    while i + 1 < n {
        let ok = |j: usize| segment_in_free(map, pts[i], pts[j]);
        let (mut good, mut step) = (i + 1, 1);
        while good + step < n && ok(good + step) {
            good += step;
            step *= 2;
        }
        let mut bad = (good + step).min(n);
        while bad - good > 1 {
            let mid = (good + bad) / 2;
            if ok(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        out.push(pts[good]);
        i = good;
    }
    out
}

/// The room-aware coverage path of arc length `length` (module docs).
///
/// ```
/// use ldc_floor::{rooms::{rooms_path, RoomsOptions}, cell_shares, FloorMap, TextOptions};
/// let m = FloorMap::from_text(
///     ".....#.....\n.....#.....\n...........\n.....#.....\n.....#.....\n",
///     &TextOptions::default(),
/// )
/// .unwrap();
/// let p = rooms_path(&m, 400.0, &RoomsOptions::default()).unwrap();
/// let x: Vec<[f64; 2]> = p.vertices.iter().map(|v| v.x).collect();
/// // in free space at every point (cell_shares checks every segment exactly)
/// assert!(cell_shares(&m, &x).is_ok());
/// assert!((p.vertices.last().unwrap().s - 400.0).abs() < 1e-9);
/// assert_eq!(p.rooms.regions.len(), 2);
/// ```
pub fn rooms_path(
    map: &FloorMap,
    length: f64,
    options: &RoomsOptions,
) -> Result<RoomsPath, BilliardError> {
    if !(length.is_finite() && length >= 0.0) {
        return Err(BilliardError::Parameter {
            name: "length",
            value: length,
            valid: "a finite length >= 0 is needed",
        });
    }
    let rooms = rooms(map, &options.rooms);
    let h = map.cell();
    let width = options.width.unwrap_or(3.0 * h);
    let near = options.near.unwrap_or(2.0 * h);
    for (name, v) in [("width", width), ("near", near)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(BilliardError::Parameter {
                name,
                value: v,
                valid: "a finite length > 0 (map units) is needed",
            });
        }
    }
    let n = rooms.regions.len();
    let submaps: Vec<FloorMap> = (0..n).map(|r| rooms.region_map(map, r)).collect();
    let directions: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            options
                .direction
                .unwrap_or_else(|| auto_direction(&submaps[k]))
        })
        .collect();
    // the start region and its billiard's start
    let (fi, fj) = map.first_free_cell();
    let start_region = match options.start {
        Some(p) => map
            .closure_cells(p)
            .and_then(|(ci, cj)| {
                ci.iter()
                    .flat_map(|&i| cj.iter().map(move |&j| (i, j)))
                    .find(|&(i, j)| map.is_free_at(i, j))
            })
            .and_then(|(i, j)| rooms.region_of(i as usize, j as usize))
            .ok_or(BilliardError::StartOutside {
                x: p[0],
                y: p[1],
                what: "not in free space",
            })?,
        None => rooms.region_of(fi, fj).unwrap_or(0),
    };
    // every region's billiard starts in the corner cell of the region
    // nearest to where the walk first reaches it (the door cell it is first
    // entered by; for the start region, the start): a billiard started in a
    // corner cell unfolds into four nearly coincident lines on the torus,
    // one from the centre into four lines offset by half the torus, which
    // overlap (docs/floorplans.md, "Rooms")
    let (si, sj) = options
        .start
        .and_then(|p| map.closure_cells(p))
        .map(|(ci, cj)| (ci[0].max(0) as usize, cj[0].max(0) as usize))
        .unwrap_or((fi, fj));
    let start_corner = corner_near(&rooms, start_region, (si, sj));
    let start_at = options
        .start
        .unwrap_or_else(|| map.centre(start_corner.0, start_corner.1));
    let steps = tour(&rooms, start_region, start_at);
    let mut first_cell: Vec<Option<(usize, usize)>> = vec![None; n];
    first_cell[start_region] = Some(start_corner);
    for st in &steps {
        let d = rooms.doors[st.door];
        let side = usize::from(d.regions[0] == st.region);
        let u = d.regions[side];
        if first_cell[u].is_none() {
            first_cell[u] = Some(corner_near(&rooms, u, d.cells[side]));
        }
    }
    let mut billiards = Vec::with_capacity(n);
    for r in 0..n {
        let g = rooms.regions[r];
        let deepest = match first_cell[r] {
            Some((i, j)) => map.centre(i, j),
            None => map.centre(g.deepest.0, g.deepest.1),
        };
        let mut o = BilliardOptions {
            direction: directions[r],
            start: Some(deepest),
        };
        if r == start_region
            && let Some(p) = options.start
        {
            o.start = Some(p);
        }
        let b = match Billiard::new(&submaps[r], &o) {
            Ok(b) => b,
            // a start on a door edge: the region's own start instead
            Err(BilliardError::StartOutside { .. }) if o.start != Some(deepest) => Billiard::new(
                &submaps[r],
                &BilliardOptions {
                    start: Some(deepest),
                    ..o
                },
            )?,
            Err(e) => return Err(e),
        };
        billiards.push(b);
    }
    let mut cursors = Vec::with_capacity(n);
    for b in &billiards {
        cursors.push(Cursor {
            it: b.polyline(length)?.peekable(),
            at: b.start(),
            s: 0.0,
        });
    }
    // how often the tour is in each region: a visit's share of its quota
    let mut occurs = vec![0usize; n];
    for st in &steps {
        occurs[st.region] += 1;
    }
    let mut step = 0usize;
    let mut transits = Transits {
        map,
        rooms: &rooms,
        fields: Default::default(),
    };
    let mut xs: Vec<[f64; 2]> = vec![cursors[start_region].at];
    let mut s_total = 0.0;
    let mut spent = vec![0.0f64; n];
    let mut owed = vec![0.0f64; n];
    let mut visits = Vec::new();
    let mut region = start_region;
    let mut entry: Option<(usize, usize)> = None; // (door, side) entered by
    let push = |xs: &mut Vec<[f64; 2]>, pts: &[[f64; 2]], s_total: &mut f64| -> f64 {
        let mut l = 0.0;
        for &p in pts {
            let last = xs[xs.len() - 1];
            let d = dist(last, p);
            if d > 0.0 {
                l += d;
                xs.push(p);
            }
        }
        *s_total += l;
        l
    };
    while s_total < length {
        let s0 = s_total;
        let area = rooms.regions[region].area;
        let quota = area / (occurs[region].max(1) as f64 * width);
        owed[region] += quota;
        let door = steps.get(step).map(|st| st.door);
        // a region owed no more than a transit is crossed door to door
        if let (Some((din, sin)), Some(dout)) = (entry, door) {
            let through = dist(rooms.doors[din].point, rooms.doors[dout].point);
            if owed[region] - spent[region] <= through {
                let side = usize::from(rooms.doors[dout].regions[1] == region);
                let path = transits.between(din, sin, dout, side);
                spent[region] += push(&mut xs, &path[1..], &mut s_total);
                step = (step + 1) % steps.len();
                visits.push(Visit {
                    region,
                    s: [s0, s_total],
                });
                let d = rooms.doors[dout];
                entry = Some((dout, 1 - side));
                region = d.regions[1 - side];
                continue;
            }
        }
        // walk in: from the door to where the billiard stopped
        if let Some((door, side)) = entry {
            let mut path = transits.door_path(cursors[region].at, door, side);
            path.reverse();
            spent[region] += push(&mut xs, &path[1..], &mut s_total);
        }
        let Some(door) = door else {
            // one region: its billiard alone
            let mut pts = Vec::new();
            cursors[region].advance(length - s_total, &mut pts);
            push(&mut xs, &pts, &mut s_total);
            visits.push(Visit {
                region,
                s: [s0, s_total],
            });
            break;
        };
        step = (step + 1) % steps.len();
        let d = rooms.doors[door];
        let side = usize::from(d.regions[1] == region);
        // the billiard: what the region is still owed, then on to the door
        let bill = (owed[region] - spent[region])
            .max(0.0)
            .min(length - s_total);
        let mut pts = Vec::new();
        cursors[region].advance(bill, &mut pts);
        spent[region] += push(&mut xs, &pts, &mut s_total);
        if s_total >= length {
            visits.push(Visit {
                region,
                s: [s0, s_total],
            });
            break;
        }
        pts.clear();
        cursors[region].advance_near(d.point, near, quota, &mut pts);
        spent[region] += push(&mut xs, &pts, &mut s_total);
        let out = transits.door_path(cursors[region].at, door, side);
        spent[region] += push(&mut xs, &out[1..], &mut s_total);
        visits.push(Visit {
            region,
            s: [s0, s_total],
        });
        entry = Some((door, 1 - side));
        region = d.regions[1 - side];
    }
    let vertices = to_curve(map, &xs, length);
    Ok(RoomsPath {
        vertices,
        visits,
        rooms,
        directions,
    })
}

/// The corner cell of region `r` nearest to cell `c` (squared distance in
/// cells; ties: the first in row-major order): a cell of the region whose
/// neighbours on one horizontal and one vertical side are not in it.
fn corner_near(rooms: &Rooms, r: usize, c: (usize, usize)) -> (usize, usize) {
    let g = rooms.regions[r];
    let inside =
        |i: i64, j: i64| i >= 0 && j >= 0 && rooms.region_of(i as usize, j as usize) == Some(r);
    let mut best = (u64::MAX, g.deepest);
    for j in g.bbox.j0..g.bbox.j1 {
        for i in g.bbox.i0..g.bbox.i1 {
            let (x, y) = (i as i64, j as i64);
            if !inside(x, y) {
                continue;
            }
            let open_x = [inside(x - 1, y), inside(x + 1, y)];
            let open_y = [inside(x, y - 1), inside(x, y + 1)];
            let corner = open_x.iter().any(|o| !o) && open_y.iter().any(|o| !o);
            let d = (x - c.0 as i64).pow(2) as u64 + (y - c.1 as i64).pow(2) as u64;
            if corner && d < best.0 {
                best = (d, (i, j));
            }
        }
    }
    best.1
}

/// Vertices with arc length, cut at `length` (the last one interpolated).
/// A vertex that repeats the one before at the resolution of `s` (a
/// transit ending a rounding away from where the billiard resumes: `s + d
/// == s`) is left out: in the curve contract a repeated `s` is a jump.
fn to_curve(map: &FloorMap, xs: &[[f64; 2]], length: f64) -> Vec<CurvePoint> {
    let mut out: Vec<CurvePoint> = Vec::with_capacity(xs.len());
    let mut s = 0.0;
    for &x in xs {
        if let Some(prev) = out.last().map(|v| v.x) {
            let d = dist(prev, x);
            if s + d >= length {
                let t = if d > 0.0 { (length - s) / d } else { 1.0 };
                let q = lerp(prev, x, t.clamp(0.0, 1.0));
                if length > s {
                    out.push(CurvePoint {
                        s: length,
                        p: map.normalise(q),
                        x: q,
                    });
                }
                return out;
            }
            if s + d <= s {
                continue;
            }
            s += d;
        }
        out.push(CurvePoint {
            s,
            p: map.normalise(x),
            x,
        });
    }
    out
}

/// A slope badly approximable relative to the aspect of every large
/// rectangle of a map's free space (`--direction auto`; docs/floorplans.md,
/// "Rooms"): the rectangles of the boustrophedon's decomposition with a
/// side of at least 4 cells and an aspect up to 8 holding at least a tenth
/// of the area (at least the largest such); among the golden
/// slope and the slopes matched to each of them ([`direction_for`]), the
/// one whose worst rectangle has the smallest largest partial quotient of
/// `slope * w / h` (first 8 quotients; ties: the first candidate). Unfolded,
/// a billiard in a `w x h` rectangle is a flow of slope `slope * w / h` on
/// a torus, and bounded partial quotients bound its discrepancy there
/// (docs/MATH.md section 9.2).
pub fn auto_direction(map: &FloorMap) -> [f64; 2] {
    let mut rects = crate::plan::decompose_rects(map);
    rects.sort_by_key(|r| std::cmp::Reverse(r.width() * r.height()));
    let big = map.free_cells() / 10;
    // rooms, not strips: a side of 4 cells or more, an aspect up to 8
    let roomy = |r: &crate::plan::CellRect| {
        let (a, b) = (r.width().min(r.height()), r.width().max(r.height()));
        a >= 4 && b <= 8 * a
    };
    let keep: Vec<_> = rects
        .iter()
        .filter(|r| roomy(r))
        .enumerate()
        .filter(|(k, r)| *k == 0 || r.width() * r.height() >= big.max(1))
        .map(|(_, r)| *r)
        .collect();
    let mut candidates = vec![[1.0, GOLDEN_SLOPE]];
    candidates.extend(keep.iter().map(|r| direction_for(r.width(), r.height())));
    let score = |d: &[f64; 2]| {
        keep.iter()
            .map(|r| {
                let aspect = r.width() as f64 / r.height() as f64;
                max_partial_quotient(d[1] / d[0] * aspect, 8)
            })
            .max()
            .unwrap_or(0)
    };
    let mut best = candidates[0];
    let mut best_score = score(&best);
    for c in &candidates[1..] {
        let s = score(c);
        if s < best_score {
            best = *c;
            best_score = s;
        }
    }
    best
}
