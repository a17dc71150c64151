//! Reading a map as a robot user has it (docs/floorplans.md, "Maps"): any
//! of the readers, then the robot's radius (inflation), then the one
//! component of free space the robot is in.
//!
//! * **Inflation** by `R` (map units), as a costmap's inflation layer: a
//!   free cell stays free only if its closed square keeps a distance of at
//!   least `R` from every occupied cell and from the map's edge (the
//!   clearance of the `distance` module). A path in what stays free keeps
//!   `R` from every wall; a passage `w` cells wide stays open only if
//!   `w h >= 2 R + h` (the rule is conservative by less than one cell).
//! * **Components**: SLAM maps have stray free pixels and closed rooms.
//!   The component that holds the start (a point in map coordinates; on a
//!   cell edge any free cell beside it) is kept, by default the largest;
//!   the others are marked occupied and counted in [`Dropped`].

use super::components::components;
use super::distance::clearance2;
use super::{FloorMap, SNAP};
use crate::error::MapError;
use std::path::Path;

/// Which component of free space to keep.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Keep {
    /// The largest (ties: the one whose first cell comes first in row-major
    /// order from the bottom).
    #[default]
    Largest,
    /// The one holding this point (map coordinates).
    Containing([f64; 2]),
}

/// How a map file is read.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoadOptions {
    /// Cell size of a text grid or a bare image (default 1; a ROS YAML
    /// gives its own `resolution`, and a cell size given with one is an
    /// error).
    pub cell: Option<f64>,
    /// Robot radius `R >= 0` in map units by which obstacles grow (default 0).
    pub inflate: f64,
    /// The component kept.
    pub keep: Keep,
}

/// What [`FloorMap::load_with`] left out of free space.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dropped {
    /// Components of free space other than the kept one.
    pub components: usize,
    /// Their cells.
    pub cells: usize,
    /// Free cells closed by inflation.
    pub inflated: usize,
}

/// A map as read, and what was dropped on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The map (connected free space).
    pub map: FloorMap,
    /// What was dropped.
    pub dropped: Dropped,
}

/// An unchecked grid: what the readers produce.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RawGrid {
    pub origin: [f64; 2],
    pub cell: f64,
    pub nx: usize,
    pub ny: usize,
    pub free: Vec<bool>,
}

impl RawGrid {
    /// Grow the obstacles by `r` map units; the number of cells closed.
    pub(crate) fn inflate(&mut self, r: f64) -> Result<usize, MapError> {
        if !(r.is_finite() && r >= 0.0) {
            return Err(MapError::Parameter {
                name: "inflation radius",
                value: r.to_string(),
                valid: "a finite radius >= 0 (map units) is needed",
            });
        }
        if r == 0.0 {
            return Ok(0);
        }
        let before = self.free.iter().filter(|&&f| f).count();
        let d2 = clearance2(self.nx, self.ny, &self.free);
        let need = (r / self.cell).powi(2) * (1.0 - 1e-12);
        let widest = d2.iter().copied().fold(0.0f64, f64::max).sqrt() * self.cell;
        for (f, &d) in self.free.iter_mut().zip(&d2) {
            *f = *f && d >= need;
        }
        let after = self.free.iter().filter(|&&f| f).count();
        if after == 0 && before > 0 {
            return Err(MapError::InflatedShut {
                radius: r,
                widest,
                decimals: super::decimals_of(self.cell),
            });
        }
        Ok(before - after)
    }
}

impl FloorMap {
    /// Free space of a checked-size grid reduced to one component (module
    /// docs), and the components and cells dropped.
    pub fn new_keeping(
        origin: [f64; 2],
        cell: f64,
        nx: usize,
        ny: usize,
        mut free: Vec<bool>,
        keep: Keep,
    ) -> Result<(FloorMap, Dropped), MapError> {
        // sizes, cell and origin checked first (on the full mask, no
        // connectivity needed for that)
        let probe = FloorMap::unchecked(origin, cell, nx, ny, free.clone())?;
        let (label, comps) = components(&probe);
        if comps.is_empty() {
            return Err(MapError::NoFreeCell);
        }
        let kept = match keep {
            Keep::Largest => 0,
            Keep::Containing(p) => {
                let (ci, cj) = probe
                    .closure_cells(p)
                    .ok_or_else(|| MapError::StartOutside {
                        at: probe.fmt_point(p),
                        what: "outside the map",
                    })?;
                let hit = ci
                    .iter()
                    .flat_map(|&i| cj.iter().map(move |&j| (i, j)))
                    .find(|&(i, j)| probe.is_free_at(i, j))
                    .map(|(i, j)| label[j as usize * nx + i as usize]);
                match hit {
                    Some(l) => comps.iter().position(|c| c.label == l).unwrap_or(0),
                    None => {
                        return Err(MapError::StartOutside {
                            at: probe.fmt_point(p),
                            what: "in an occupied cell",
                        });
                    }
                }
            }
        };
        let mut dropped = Dropped::default();
        if comps.len() > 1 {
            let keep_label = comps[kept].label;
            for (f, &l) in free.iter_mut().zip(&label) {
                if *f && l != keep_label {
                    *f = false;
                    dropped.cells += 1;
                }
            }
            dropped.components = comps.len() - 1;
        }
        // what is left is the kept component: connected by construction
        let map = FloorMap::unchecked(origin, cell, nx, ny, free)?;
        if map.free_cells() == 0 {
            return Err(MapError::NoFreeCell);
        }
        Ok((map, dropped))
    }

    /// Read a map file (the reader chosen by the file name as in
    /// [`FloorMap::load`]), inflate its obstacles and keep one component
    /// (module docs).
    pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Loaded, MapError> {
        let bytes = super::read_bytes(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let mut raw = super::raw_grid(path, &bytes, dir, options.cell)?;
        let inflated = raw.inflate(options.inflate)?;
        let (map, mut dropped) =
            FloorMap::new_keeping(raw.origin, raw.cell, raw.nx, raw.ny, raw.free, options.keep)
                .map_err(|e| match e {
                    MapError::StartOutside {
                        at,
                        what: "in an occupied cell",
                    } if inflated > 0 => MapError::StartOutside {
                        at,
                        what: "in an occupied cell or within the inflation radius of a wall",
                    },
                    e => e,
                })?;
        dropped.inflated = inflated;
        if map.free_cells() < 2 {
            return Err(MapError::OneCell);
        }
        Ok(Loaded { map, dropped })
    }
}

/// Whether `v` is within [`SNAP`] of an integer.
pub(super) fn near_integer(v: f64) -> Option<i64> {
    let r = v.round();
    ((v - r).abs() <= SNAP).then_some(r as i64)
}
