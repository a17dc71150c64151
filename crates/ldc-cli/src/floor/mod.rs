//! Floor plans on the command line (docs/MATH.md section 9): reading the
//! map of `grid:FILE` with its `--cell`, reading a path in map
//! coordinates, and naming the file position of whatever is wrong with
//! either. `ldc floor-shares` ([`shares`]) lives here; the billiard is
//! `ldc curve --space grid:FILE`, the exact discrepancy relative to the
//! map `ldc discrepancy --domain grid:FILE`, the boustrophedon
//! `ldc baseline --pattern boustrophedon --domain grid:FILE`.
//!
//! Map files, chosen by the file name: `.yaml`/`.yml` a ROS map_server
//! description (its `image` is a PGM file relative to the YAML's folder,
//! its `resolution` the cell size, its `origin` the lower-left corner),
//! `.pgm` an image read with the ROS thresholds, anything else a text grid
//! (`.` free, `#` occupied, the first line the top row). Text grids and
//! bare images have their lower-left corner at `(0, 0)` and cells of side
//! `--cell` (default 1).
//!
//! Paths are the rows of a file read by [`crate::input`] with the columns
//! `x1, x2` (map coordinates, as `ldc curve --space grid:FILE` writes
//! them); a file without a header has exactly two columns, x and y.

pub mod shares;

use crate::args::CellArg;
use crate::input::{read_table_as, Coords, HeaderArg, Table};
use crate::CliError;
use ldcurves::core::Meter;
use ldcurves::floor::measure::SNAP;
use ldcurves::floor::{FloorMap, MapError, MeasureError, PgmOptions, TextOptions, MAX_CELLS};
use std::path::Path;

/// Read the floor plan `grid:FILE` given to the argument `arg`
/// (`--space`, `--domain`), with `--cell` for text grids and images.
pub fn load_map(arg: &str, path: &Path, cell: CellArg) -> Result<FloorMap, CliError> {
    let name = format!("{arg} grid:{}", path.display());
    if let Some(h) = cell.size {
        if !(h.is_finite() && h > 0.0) {
            return Err(CliError::usage(format!(
                "--cell {h}: the cell size must be a finite number > 0"
            )));
        }
    }
    // a device or a pipe could be endless: only regular files of a size a
    // map can have (a 16-bit image of the largest map and its header)
    let limit = 2 * MAX_CELLS as u64 + (1 << 20);
    match std::fs::metadata(path) {
        Ok(m) if !m.is_file() => {
            return Err(CliError::usage(format!(
                "{name}: not a regular file (give a text grid, a .pgm image or a ROS map .yaml)"
            )))
        }
        Ok(m) if m.len() > limit => {
            return Err(CliError::usage(format!(
                "{name}: {} bytes, more than a map of at most {MAX_CELLS} cells needs",
                m.len()
            )))
        }
        _ => {}
    }
    let bytes = std::fs::read(path).map_err(|e| {
        CliError::usage(format!(
            "{name}: cannot read the map file: {e} (give a text grid, a .pgm image or a ROS map .yaml)"
        ))
    })?;
    let text = |bytes: Vec<u8>| {
        String::from_utf8(bytes).map_err(|_| {
            CliError::usage(format!(
                "{name}: not UTF-8 text (a text grid or a map YAML is text; images end in .pgm)"
            ))
        })
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let map_err = |e: MapError| CliError::usage(format!("{name}: {e}"));
    let h = cell.size.unwrap_or(1.0);
    match ext.as_deref() {
        Some("yaml" | "yml") => {
            if let Some(h) = cell.size {
                return Err(CliError::usage(format!(
                    "--cell {h}: {} is a ROS map YAML, whose `resolution` is the cell size; leave --cell out",
                    path.display()
                )));
            }
            let dir = path.parent().unwrap_or(Path::new("."));
            FloorMap::from_ros_yaml(&text(bytes)?, dir).map_err(map_err)
        }
        Some("pgm") => {
            let o = PgmOptions {
                cell: h,
                ..PgmOptions::default()
            };
            FloorMap::from_pgm(&bytes, &o).map_err(map_err)
        }
        _ => {
            let o = TextOptions {
                cell: h,
                ..TextOptions::default()
            };
            FloorMap::from_text(&text(bytes)?, &o).map_err(map_err)
        }
    }
}

/// The map as a JSON object: columns `nx`, rows `ny`, `cell`, `origin`
/// (lower-left corner), `free_cells`, `free_area`.
pub fn map_json(map: &FloorMap) -> serde_json::Value {
    let (nx, ny) = map.size();
    serde_json::json!({
        "nx": nx,
        "ny": ny,
        "cell": map.cell(),
        "origin": map.origin(),
        "free_cells": map.free_cells(),
        "free_area": map.area(),
    })
}

/// A path in map coordinates and the table it was read from.
#[derive(Debug, Clone)]
pub struct MapPath {
    /// Where each vertex is in the file.
    pub table: Table,
    /// The vertices, one per data row.
    pub vertices: Vec<[f64; 2]>,
}

/// Read a path in map coordinates: the columns `x1, x2` of a file with a
/// header, both columns of one without; at least two rows, and no jumps
/// (two consecutive rows with the same `s` at different points).
pub fn read_path(input: &Path, header: HeaderArg, meter: &Meter) -> Result<MapPath, CliError> {
    let table = read_table_as(input, header, Coords::Embedded, meter)?;
    if table.d != 2 {
        return Err(CliError::usage(format!(
            "{}: {} coordinate columns; a path on a floor plan needs two, x1 and x2 (map coordinates, as `ldc curve --space grid:FILE` writes them)",
            table.source, table.d
        )));
    }
    let vertices: Vec<[f64; 2]> = table.data.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
    if vertices.len() < 2 {
        return Err(CliError::usage(format!(
            "{}: {} data row: a path needs at least two rows (its vertices)",
            table.source,
            vertices.len()
        )));
    }
    if let Some(s) = &table.s {
        for i in 1..vertices.len() {
            let moved = vertices[i]
                .iter()
                .zip(&vertices[i - 1])
                .any(|(a, b)| a.to_bits() != b.to_bits());
            if s[i].to_bits() == s[i - 1].to_bits() && moved {
                return Err(CliError::usage(format!(
                    "{}: s repeats the previous row's value at a different point, a jump (the cube's wrap-around); a path on a floor plan is continuous",
                    table.locate_s(i)
                )));
            }
        }
    }
    Ok(MapPath { table, vertices })
}

/// Whether `p` is in the closed free region (on a grid line within the
/// library's snap distance, the cells on both sides count).
fn in_free(map: &FloorMap, p: [f64; 2]) -> bool {
    let u = map.to_cell_units(p);
    let around = |v: f64| {
        let r = v.round();
        if (v - r).abs() <= SNAP {
            [r as i64 - 1, r as i64]
        } else {
            [v.floor() as i64; 2]
        }
    };
    let (ci, cj) = (around(u[0]), around(u[1]));
    ci.iter().any(|&i| cj.iter().any(|&j| map.is_free_at(i, j)))
}

/// A library error about a path as a command-line error naming the file
/// position of the vertex (or segment) at fault.
pub fn path_error(p: &MapPath, map: &FloorMap, e: MeasureError) -> CliError {
    let t = &p.table;
    match e {
        MeasureError::Outside { index, x, y } => {
            let bad = [index, index + 1]
                .into_iter()
                .find(|&k| p.vertices.get(k).is_some_and(|&v| !in_free(map, v)));
            match bad {
                Some(k) => CliError::usage(format!(
                    "{}: the vertex ({}, {}) is outside free space (every vertex and segment of the path must lie in the map's free cells)",
                    t.locate(k, 0),
                    p.vertices[k][0],
                    p.vertices[k][1]
                )),
                None => CliError::usage(format!(
                    "{}: the segment from line {} to this one passes through occupied space near ({x}, {y}) (every segment must stay in the map's free cells)",
                    t.locate(index + 1, 0),
                    t.line_of(index)
                )),
            }
        }
        MeasureError::NotFinite { index, .. } => {
            CliError::usage(format!("{}: {e}", t.locate(index, 0)))
        }
        MeasureError::ZeroLength => CliError::usage(format!(
            "{}: {e} ({} rows, all at one point)",
            t.source,
            p.vertices.len()
        )),
        MeasureError::TooLarge { .. } => CliError::usage(format!("{}: {e}", t.source)),
        MeasureError::Par(_) => CliError::failure(e.to_string()),
    }
}
