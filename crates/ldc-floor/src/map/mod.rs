//! Occupancy grids: the floor plans of docs/MATH.md section 9.
//!
//! A [`FloorMap`] is a grid of `nx x ny` square cells of side `h` (the
//! *cell size*), each free or occupied. Map coordinates have x to the right
//! and y up; cell `(i, j)` (column `i` from the left, row `j` from the
//! bottom) is the square `[ox + i h, ox + (i+1) h] x [oy + j h, oy + (j+1) h]`
//! with `(ox, oy)` the *origin*, the lower-left corner of the map. Free space
//! `Omega` is the union of the closed free cells; it must be connected
//! through shared edges (cells touching only at a corner are not
//! neighbours), which every constructor checks.
//!
//! Readers: text grids ([`FloorMap::from_text`]), images (PGM, PNG, ...)
//! with or without a ROS map_server YAML ([`FloorMap::from_image`],
//! [`FloorMap::from_ros_yaml`]), and [`FloorMap::load`], which picks the
//! reader from the file name; [`FloorMap::load_with`] also inflates the
//! obstacles and keeps one component of free space, as a robot needs.
//!
//! **Points on walls.** One tolerance rule decides where a point is, for
//! every reader of paths (measures, coverage, plans, the command line): a
//! coordinate within [`SNAP`] cell units (`SNAP h` map units) of a grid
//! line is on it ([`FloorMap::closure_cells`]). A vertex written as
//! `ox + k h` in map coordinates rounds by far less, at any cell size and
//! origin.

mod components;
pub(crate) mod distance;
mod image;
mod load;
mod office;
mod ros;
mod text;

pub use self::image::{ImageOptions, Occupancy, ThresholdMode};
pub use load::{Dropped, Keep, LoadOptions, Loaded};
pub use office::{office_map, OfficeOptions};
pub use ros::RosMap;
pub use text::TextOptions;

/// Tolerance for points on grid lines, in cell units (module docs).
pub const SNAP: f64 = 1e-9;

/// `v` with `d` decimals, trailing zeros (and a bare point) dropped, `-0`
/// as `0` ([`FloorMap::fmt_length`]).
pub(crate) fn fmt_at(v: f64, d: usize) -> String {
    let s = format!("{v:.d$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// Decimals that show a position at the resolution of cells of side
/// `cell` ([`FloorMap::decimals`]).
pub(crate) fn decimals_of(cell: f64) -> usize {
    (20.0 / cell).log10().ceil().clamp(0.0, 15.0) as usize
}

use crate::error::MapError;
use std::path::Path;

/// Largest number of cells of a map (`2^28`, a 16384 x 16384 image).
pub const MAX_CELLS: usize = 1 << 28;

/// A floor plan: free and occupied square cells (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct FloorMap {
    origin: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    /// `free[j * nx + i]`, row 0 at the bottom.
    free: Vec<bool>,
    n_free: usize,
}

impl FloorMap {
    /// A map from its free-cell mask, row-major from the bottom row
    /// (`free[j * nx + i]`). Checks the sizes, that some cell is free and
    /// that free space is connected.
    ///
    /// ```
    /// use ldc_floor::FloorMap;
    /// // Two rooms joined at a corner only: not connected.
    /// let e = FloorMap::new([0.0, 0.0], 1.0, 2, 2, vec![true, false, false, true]);
    /// assert!(e.unwrap_err().to_string().contains("2 components"));
    /// let m = FloorMap::new([0.0, 0.0], 0.5, 2, 1, vec![true, true]).unwrap();
    /// assert_eq!(m.free_cells(), 2);
    /// assert_eq!(m.area(), 0.5);
    /// ```
    pub fn new(
        origin: [f64; 2],
        cell: f64,
        nx: usize,
        ny: usize,
        free: Vec<bool>,
    ) -> Result<Self, MapError> {
        let map = FloorMap::unchecked(origin, cell, nx, ny, free)?;
        if map.n_free == 0 {
            return Err(MapError::NoFreeCell);
        }
        let comps = components::components(&map).1;
        if comps.len() > 1 {
            return Err(MapError::Disconnected {
                components: comps.into_iter().map(|c| c.component).collect(),
            });
        }
        Ok(map)
    }

    /// The map without the connectivity check (sizes, cell and origin
    /// checked).
    pub(crate) fn unchecked(
        origin: [f64; 2],
        cell: f64,
        nx: usize,
        ny: usize,
        free: Vec<bool>,
    ) -> Result<Self, MapError> {
        if !(cell.is_finite() && cell > 0.0) {
            return Err(MapError::Parameter {
                name: "cell size",
                value: cell.to_string(),
                valid: "a finite size > 0 is needed",
            });
        }
        if !(origin[0].is_finite() && origin[1].is_finite()) {
            return Err(MapError::Parameter {
                name: "origin",
                value: format!("({}, {})", origin[0], origin[1]),
                valid: "finite coordinates are needed",
            });
        }
        if nx == 0 || ny == 0 {
            return Err(MapError::Empty);
        }
        if nx.checked_mul(ny).is_none_or(|n| n > MAX_CELLS) {
            return Err(MapError::TooLarge {
                nx,
                ny,
                max: MAX_CELLS,
            });
        }
        if free.len() != nx * ny {
            return Err(MapError::MaskLength {
                nx,
                ny,
                found: free.len(),
            });
        }
        let n_free = free.iter().filter(|&&f| f).count();
        Ok(FloorMap {
            origin,
            cell,
            nx,
            ny,
            free,
            n_free,
        })
    }

    /// The cells whose closure holds `p` within [`SNAP`] (module docs):
    /// per axis one index, or two on a grid line; `None` outside the map.
    pub fn closure_cells(&self, p: [f64; 2]) -> Option<([i64; 2], [i64; 2])> {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return None;
        }
        let u = self.to_cell_units(p);
        let axis = |v: f64, n: usize| -> Option<[i64; 2]> {
            let c = match load::near_integer(v) {
                Some(k) => [k - 1, k],
                None => [v.floor() as i64; 2],
            };
            (c[1] >= 0 && c[0] < n as i64).then_some(c)
        };
        Some((axis(u[0], self.nx)?, axis(u[1], self.ny)?))
    }

    /// Whether `p` lies in the closed free region (module docs: on a grid
    /// line within [`SNAP`], the cells on both sides count).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        self.closure_cells(p).is_some_and(|(ci, cj)| {
            ci.iter()
                .any(|&i| cj.iter().any(|&j| self.is_free_at(i, j)))
        })
    }

    /// Decimals that show a position at the map's resolution (a tenth of
    /// a half cell: cell centres and corners exactly).
    pub fn decimals(&self) -> usize {
        decimals_of(self.cell)
    }

    /// `(x, y)` printed at the map's resolution ([`FloorMap::decimals`],
    /// trailing zeros dropped), for messages.
    ///
    /// ```
    /// use ldc_floor::FloorMap;
    /// let m = FloorMap::new([-1.2, 0.0], 0.05, 4, 2, vec![true; 8]).unwrap();
    /// assert_eq!(m.fmt_point([-1.0749999999999993, 0.1]), "(-1.075, 0.1)");
    /// ```
    pub fn fmt_point(&self, p: [f64; 2]) -> String {
        format!("({}, {})", self.fmt_length(p[0]), self.fmt_length(p[1]))
    }

    /// A coordinate or a length printed at the map's resolution, as
    /// [`FloorMap::fmt_point`] prints each coordinate.
    ///
    /// ```
    /// use ldc_floor::FloorMap;
    /// let m = FloorMap::new([0.0, 0.0], 0.05, 4, 2, vec![true; 8]).unwrap();
    /// assert_eq!(m.fmt_length(1115.0454545454545), "1115.045");
    /// assert_eq!(m.fmt_length(-0.0001), "0");
    /// ```
    pub fn fmt_length(&self, v: f64) -> String {
        fmt_at(v, self.decimals())
    }

    /// Read a map file, choosing the reader by the file name: `.yaml` or
    /// `.yml` is a ROS map_server description (its `image` is relative to
    /// the YAML's folder), `.pgm`, `.png` (and the other image formats of
    /// [`FloorMap::from_image`]) an image with the ROS defaults, anything
    /// else a text grid with unit cells ([`TextOptions::default`]). Free
    /// space must be connected; [`FloorMap::load_with`] keeps one component.
    pub fn load(path: &Path) -> Result<Self, MapError> {
        let bytes = read_bytes(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let g = raw_grid(path, &bytes, dir, None)?;
        FloorMap::new(g.origin, g.cell, g.nx, g.ny, g.free)
    }

    /// Whether cell `(i, j)` is free (cells outside the map are not).
    pub fn is_free(&self, i: usize, j: usize) -> bool {
        i < self.nx && j < self.ny && self.free[j * self.nx + i]
    }

    /// [`FloorMap::is_free`] for signed indices (negative: outside).
    pub fn is_free_at(&self, i: i64, j: i64) -> bool {
        i >= 0 && j >= 0 && self.is_free(i as usize, j as usize)
    }

    /// `(nx, ny)`: columns and rows.
    pub fn size(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// Cell side `h`.
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// Lower-left corner of the map.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// Number of free cells.
    pub fn free_cells(&self) -> usize {
        self.n_free
    }

    /// Area of free space, `free cells * h^2`.
    pub fn area(&self) -> f64 {
        self.n_free as f64 * self.cell * self.cell
    }

    /// The free mask, row-major from the bottom row.
    pub fn mask(&self) -> &[bool] {
        &self.free
    }

    /// Bounding box `(lo, hi)` of the map.
    pub fn bbox(&self) -> ([f64; 2], [f64; 2]) {
        (self.origin, self.grid_point(self.nx as f64, self.ny as f64))
    }

    /// Map coordinates of the point `(u, v)` in cell units (`u = 0` is the
    /// left edge of the map, `u = nx` the right edge).
    pub fn grid_point(&self, u: f64, v: f64) -> [f64; 2] {
        [
            self.origin[0] + u * self.cell,
            self.origin[1] + v * self.cell,
        ]
    }

    /// Cell units `((x - ox)/h, (y - oy)/h)` of a map point.
    pub fn to_cell_units(&self, p: [f64; 2]) -> [f64; 2] {
        [
            (p[0] - self.origin[0]) / self.cell,
            (p[1] - self.origin[1]) / self.cell,
        ]
    }

    /// Centre of cell `(i, j)` in map coordinates.
    pub fn centre(&self, i: usize, j: usize) -> [f64; 2] {
        self.grid_point(i as f64 + 0.5, j as f64 + 0.5)
    }

    /// `p` normalised to the bounding box: `(x - lo) / (hi - lo)` per axis.
    pub fn normalise(&self, p: [f64; 2]) -> [f64; 2] {
        [
            (p[0] - self.origin[0]) / (self.nx as f64 * self.cell),
            (p[1] - self.origin[1]) / (self.ny as f64 * self.cell),
        ]
    }

    /// The free cell whose centre is nearest the lower-left corner of the
    /// map (ties: the lower row, then the left column).
    pub fn first_free_cell(&self) -> (usize, usize) {
        let mut best = (u128::MAX, 0usize, 0usize);
        for j in 0..self.ny {
            for i in 0..self.nx {
                if self.free[j * self.nx + i] {
                    // squared distance of the centre in half-cells: (2i+1)^2 + (2j+1)^2
                    let d = (2 * i as u128 + 1).pow(2) + (2 * j as u128 + 1).pow(2);
                    if d < best.0 {
                        best = (d, i, j);
                    }
                }
            }
        }
        (best.1, best.2)
    }
}

fn read_bytes(path: &Path) -> Result<Vec<u8>, MapError> {
    std::fs::read(path).map_err(|e| MapError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// Whether a file name names an image (by its extension).
pub fn is_image_name(path: &Path) -> bool {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    matches!(
        ext.as_deref(),
        Some("pgm" | "pnm" | "ppm" | "pbm" | "pam" | "png" | "bmp" | "jpg" | "jpeg")
    )
}

/// The grid of a map file's bytes, by the file name (see [`FloorMap::load`]);
/// `cell` for text grids and bare images.
pub(crate) fn raw_grid(
    path: &Path,
    bytes: &[u8],
    dir: &Path,
    cell: Option<f64>,
) -> Result<load::RawGrid, MapError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    let text = || {
        std::str::from_utf8(bytes).map_err(|e| MapError::Io {
            path: path.display().to_string(),
            message: format!("not UTF-8 text ({e}); a text grid or a map YAML is text, images end in .pgm, .png, ..."),
        })
    };
    let h = cell.unwrap_or(1.0);
    if matches!(ext.as_deref(), Some("yaml" | "yml")) {
        if let Some(c) = cell {
            return Err(MapError::Parameter {
                name: "cell size",
                value: c.to_string(),
                valid: "a ROS map YAML gives its own `resolution`; give no cell size with one",
            });
        }
        return ros::raw_from_yaml(text()?, dir);
    }
    if is_image_name(path) {
        let (nx, ny, free) = self::image::free_mask(bytes, &Occupancy::default())?;
        return Ok(load::RawGrid {
            origin: [0.0, 0.0],
            cell: h,
            nx,
            ny,
            free,
        });
    }
    let (nx, ny, free) = text::parse(text()?)?;
    Ok(load::RawGrid {
        origin: [0.0, 0.0],
        cell: h,
        nx,
        ny,
        free,
    })
}

#[cfg(test)]
mod tests;
