//! Rooms: free space cut into regions joined by narrow passages (doors),
//! and the room-aware coverage path that drives a billiard in every region
//! on a repeated depth-first tour of the rooms (docs/floorplans.md, "Rooms").
//!
//! **Decomposition** ([`rooms`]): a watershed of the clearance (the
//! distance from each closed free cell to the nearest occupied one, exact,
//! `map::distance`) with a persistence rule. Cells are added from the
//! largest clearance down; a cell joins the component of its highest
//! neighbour, and two components that meet at a cell of clearance `d`
//! merge unless the passage is narrow relative to the rooms it joins:
//! they stay apart (a door) when `d < ratio * max(pa, pb)` and the smaller
//! peak rises at least `persistence` cells above `d` (`pa, pb` the largest
//! clearances of the two, the radii of the largest discs they hold). A
//! corridor meeting a corridor, or a nook meeting a room, merges; a door
//! a fraction of a room's width wide separates. Every region is
//! 4-connected (each cell joins a component it touches), and every pair of
//! adjacent regions has one [`Door`]: the shared cell edge of largest
//! clearance.

mod schedule;
mod tour;

pub use schedule::{
    auto_direction, direction_for, max_partial_quotient, rooms_path, RoomsOptions, RoomsPath, Visit,
};
pub use tour::{tour, Step};

use crate::map::distance::clearance2;
use crate::plan::CellRect;
use crate::FloorMap;

/// Options of [`rooms`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoomOptions {
    /// A passage is a door when its clearance is below this fraction of the
    /// larger room's peak clearance (default 0.5).
    pub ratio: f64,
    /// ... and the smaller room's peak rises at least this many cells above
    /// it (default 0.75).
    pub persistence: f64,
}

impl Default for RoomOptions {
    fn default() -> Self {
        RoomOptions {
            ratio: 0.5,
            persistence: 0.75,
        }
    }
}

/// One region (a room, a corridor, a hall).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// Free cells.
    pub cells: usize,
    /// Area (map units).
    pub area: f64,
    /// Bounding box of its cells.
    pub bbox: CellRect,
    /// The cell of largest clearance (column, row).
    pub deepest: (usize, usize),
    /// Its clearance in map units (the radius of the largest disc in the
    /// region's cells, up to one cell).
    pub peak: f64,
}

/// A door between two regions: the shared cell edge of largest clearance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Door {
    /// The two regions (`a < b`).
    pub regions: [usize; 2],
    /// The cell of each region at the door edge.
    pub cells: [(usize, usize); 2],
    /// The midpoint of the door edge (map coordinates).
    pub point: [f64; 2],
    /// Cell edges shared by the two regions.
    pub width: usize,
}

/// The decomposition of a map's free space into regions and doors.
#[derive(Clone, Debug, PartialEq)]
pub struct Rooms {
    nx: usize,
    /// Region of every cell (`u32::MAX`: occupied), row-major from the bottom.
    pub label: Vec<u32>,
    /// The regions, largest first.
    pub regions: Vec<Region>,
    /// The doors, by their regions.
    pub doors: Vec<Door>,
}

impl Rooms {
    /// The region of cell `(i, j)`, if free.
    pub fn region_of(&self, i: usize, j: usize) -> Option<usize> {
        let l = *self.label.get(j * self.nx + i)?;
        (l != u32::MAX).then_some(l as usize)
    }

    /// The doors of region `r`, as indices into [`Rooms::doors`].
    pub fn doors_of(&self, r: usize) -> Vec<usize> {
        (0..self.doors.len())
            .filter(|&k| self.doors[k].regions.contains(&r))
            .collect()
    }

    /// The region's cells as a map of their own (the region's bounding
    /// box, the other cells occupied), in the map's coordinates.
    pub fn region_map(&self, map: &FloorMap, r: usize) -> FloorMap {
        let b = self.regions[r].bbox;
        let (w, h) = (b.width(), b.height());
        let mut free = vec![false; w * h];
        for j in 0..h {
            for i in 0..w {
                free[j * w + i] = self.label[(b.j0 + j) * self.nx + b.i0 + i] == r as u32;
            }
        }
        let origin = map.grid_point(b.i0 as f64, b.j0 as f64);
        // a region is 4-connected and has a cell (module docs)
        FloorMap::unchecked(origin, map.cell(), w, h, free).unwrap_or_else(|_| map.clone())
    }
}

/// Union-find with the peak clearance of each root.
struct Forest {
    parent: Vec<u32>,
    peak: Vec<f64>,
}

impl Forest {
    fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            self.parent[x as usize] = self.parent[p as usize];
            x = p;
        }
        x
    }
}

/// Decompose the free space of `map` (module docs).
///
/// ```
/// use ldc_floor::{rooms::{rooms, RoomOptions}, FloorMap, TextOptions};
/// // two 5 x 5 rooms joined by a door one cell wide
/// let m = FloorMap::from_text(
///     ".....#.....\n.....#.....\n...........\n.....#.....\n.....#.....\n",
///     &TextOptions::default(),
/// )
/// .unwrap();
/// let r = rooms(&m, &RoomOptions::default());
/// assert_eq!(r.regions.len(), 2);
/// assert_eq!(r.doors.len(), 1);
/// assert_eq!(r.regions[0].cells + r.regions[1].cells, m.free_cells());
/// ```
pub fn rooms(map: &FloorMap, options: &RoomOptions) -> Rooms {
    let (nx, ny) = map.size();
    let mask = map.mask();
    let d2 = clearance2(nx, ny, mask);
    let d: Vec<f64> = d2.iter().map(|v| v.sqrt()).collect();
    // from the largest clearance down: a counting sort by the squared
    // clearance (an integer), cells of one value in index order
    let top = d2.iter().copied().fold(0.0f64, f64::max) as usize;
    let mut count = vec![0u32; top + 2];
    for c in 0..nx * ny {
        if mask[c] {
            count[top - d2[c] as usize + 1] += 1;
        }
    }
    for k in 1..count.len() {
        count[k] += count[k - 1];
    }
    let mut order = vec![0u32; count[top + 1] as usize];
    for c in 0..nx * ny {
        if mask[c] {
            let k = &mut count[top - d2[c] as usize];
            order[*k as usize] = c as u32;
            *k += 1;
        }
    }
    let mut f = Forest {
        parent: (0..(nx * ny) as u32).collect(),
        peak: d.clone(),
    };
    let mut added = vec![false; nx * ny];
    let mut roots: Vec<u32> = Vec::with_capacity(4);
    for &c in &order {
        let cu = c as usize;
        let (i, j) = (cu % nx, cu / nx);
        roots.clear();
        let mut look = |n: usize, f: &mut Forest| {
            if added[n] {
                let r = f.find(n as u32);
                if !roots.contains(&r) {
                    roots.push(r);
                }
            }
        };
        if i > 0 {
            look(cu - 1, &mut f);
        }
        if i + 1 < nx {
            look(cu + 1, &mut f);
        }
        if j > 0 {
            look(cu - nx, &mut f);
        }
        if j + 1 < ny {
            look(cu + nx, &mut f);
        }
        added[cu] = true;
        if roots.is_empty() {
            continue;
        }
        roots.sort_by(|a, b| f.peak[*b as usize].total_cmp(&f.peak[*a as usize]));
        let top = roots[0];
        f.parent[cu] = top;
        let dc = d[cu];
        for &r in &roots[1..] {
            let (pa, pb) = (f.peak[top as usize], f.peak[r as usize]);
            let (lo, hi) = (pa.min(pb), pa.max(pb));
            let door = dc < options.ratio * hi && lo - dc >= options.persistence;
            if !door {
                f.parent[r as usize] = top;
            }
        }
    }
    label_regions(map, &mut f, &d)
}

/// Compact labels, the regions and the doors of a finished forest.
fn label_regions(map: &FloorMap, f: &mut Forest, d: &[f64]) -> Rooms {
    let (nx, ny) = map.size();
    let mask = map.mask();
    let mut id = vec![u32::MAX; nx * ny];
    let mut label = vec![u32::MAX; nx * ny];
    let mut regions: Vec<Region> = Vec::new();
    for c in 0..nx * ny {
        if !mask[c] {
            continue;
        }
        let r = f.find(c as u32) as usize;
        if id[r] == u32::MAX {
            id[r] = regions.len() as u32;
            regions.push(Region {
                cells: 0,
                area: 0.0,
                bbox: CellRect {
                    i0: usize::MAX,
                    i1: 0,
                    j0: usize::MAX,
                    j1: 0,
                },
                deepest: (c % nx, c / nx),
                peak: -1.0,
            });
        }
        let k = id[r];
        label[c] = k;
        let g = &mut regions[k as usize];
        let (i, j) = (c % nx, c / nx);
        g.cells += 1;
        g.bbox.i0 = g.bbox.i0.min(i);
        g.bbox.i1 = g.bbox.i1.max(i + 1);
        g.bbox.j0 = g.bbox.j0.min(j);
        g.bbox.j1 = g.bbox.j1.max(j + 1);
        if d[c] > g.peak {
            g.peak = d[c];
            g.deepest = (i, j);
        }
    }
    let h = map.cell();
    for g in &mut regions {
        g.area = g.cells as f64 * h * h;
        g.peak *= h;
    }
    // largest first, labels renumbered
    let mut by_size: Vec<usize> = (0..regions.len()).collect();
    by_size.sort_by_key(|&k| (std::cmp::Reverse(regions[k].cells), k));
    let mut rank = vec![0u32; regions.len()];
    for (new, &old) in by_size.iter().enumerate() {
        rank[old] = new as u32;
    }
    for l in &mut label {
        if *l != u32::MAX {
            *l = rank[*l as usize];
        }
    }
    let regions: Vec<Region> = by_size.iter().map(|&k| regions[k]).collect();
    let doors = doors(map, &label, d);
    Rooms {
        nx,
        label,
        regions,
        doors,
    }
}

/// One door per pair of adjacent regions: the shared edge whose two cells
/// have the largest clearance (ties: the first in row-major order).
fn doors(map: &FloorMap, label: &[u32], d: &[f64]) -> Vec<Door> {
    let (nx, ny) = map.size();
    let mut best: std::collections::BTreeMap<(u32, u32), (f64, Door)> = Default::default();
    let mut edge = |c: usize, n: usize, vertical: bool| {
        let (a, b) = (label[c], label[n]);
        if a == u32::MAX || b == u32::MAX || a == b {
            return;
        }
        let (i, j) = (c % nx, c / nx);
        let (ni, nj) = (n % nx, n / nx);
        // the edge between c and its right (vertical edge) or upper neighbour
        let point = if vertical {
            map.grid_point(i as f64 + 1.0, j as f64 + 0.5)
        } else {
            map.grid_point(i as f64 + 0.5, j as f64 + 1.0)
        };
        let (lo, hi, cl, ch) = if a < b {
            (a, b, (i, j), (ni, nj))
        } else {
            (b, a, (ni, nj), (i, j))
        };
        let score = d[c].min(d[n]);
        let e = best.entry((lo, hi)).or_insert((
            -1.0,
            Door {
                regions: [lo as usize, hi as usize],
                cells: [cl, ch],
                point,
                width: 0,
            },
        ));
        e.1.width += 1;
        if score > e.0 {
            e.0 = score;
            e.1.cells = [cl, ch];
            e.1.point = point;
        }
    };
    for j in 0..ny {
        for i in 0..nx {
            let c = j * nx + i;
            if i + 1 < nx {
                edge(c, c + 1, true);
            }
            if j + 1 < ny {
                edge(c, c + nx, false);
            }
        }
    }
    best.into_values().map(|(_, d)| d).collect()
}

#[cfg(test)]
mod tests;
