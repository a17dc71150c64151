//! Floor plans on the command line (docs/MATH.md section 9): reading the
//! map of `grid:FILE` with its `--cell`, reading a path in map
//! coordinates, and naming the file position of whatever is wrong with
//! either. `ldc floor-shares` ([`shares`]) lives here; the billiard is
//! `ldc curve --space grid:FILE`, the exact discrepancy relative to the
//! map `ldc discrepancy --domain grid:FILE`, the boustrophedon
//! `ldc baseline --pattern boustrophedon --domain grid:FILE`.
//!
//! Map files, chosen by the file name: `.yaml`/`.yml` a ROS map_server
//! description (its `image`, PGM or PNG or another image format, relative
//! to the YAML's folder, its `resolution` the cell size, its `origin` the
//! lower-left corner), `.pgm`, `.png`, ... an image read with the ROS
//! thresholds (unknown cells count as occupied), anything else a text grid
//! (`.` free, `#` occupied, the first line the top row). Text grids and
//! bare images have their lower-left corner at `(0, 0)` and cells of side
//! `--cell` (default 1). `--inflate R` grows the obstacles by the robot's
//! radius first; then the component of free space holding `--start` (where
//! a command has one; else the largest) is kept and the others are dropped,
//! with a note on stderr saying how many cells of how many components.
//!
//! Paths are the rows of a file read by [`crate::input`] with the columns
//! `x1, x2` (map coordinates, as `ldc curve --space grid:FILE` writes
//! them); a file without a header has exactly two columns, x and y.

pub mod shares;

use crate::args::CellArg;
use crate::input::{read_table_as, Coords, HeaderArg, Table};
use crate::CliError;
use ldcurves::floor::{FloorMap, Keep, LoadOptions, Loaded, MapError, MeasureError, MAX_CELLS};
use ldcurves::{curve_jumps, ArcLengthError, Meter};
use std::path::Path;

/// Read the floor plan `grid:FILE` given to the argument `arg`
/// (`--space`, `--domain`), with `--cell` for text grids and images and
/// `--inflate`, keeping the largest component of free space.
pub fn load_map(arg: &str, path: &Path, cell: CellArg) -> Result<FloorMap, CliError> {
    load_map_keeping(arg, path, cell, Keep::Largest)
}

/// [`load_map`] keeping the component of free space that `keep` names
/// (the one holding `--start`); the components dropped are said on stderr.
pub fn load_map_keeping(
    arg: &str,
    path: &Path,
    cell: CellArg,
    keep: Keep,
) -> Result<FloorMap, CliError> {
    let name = format!("{arg} grid:{}", path.display());
    if let Some(h) = cell.size
        && !(h.is_finite() && h > 0.0)
    {
        return Err(CliError::usage(format!(
            "--cell {h}: the cell size must be a finite number > 0"
        )));
    }
    let inflate = cell.inflate.unwrap_or(0.0);
    if !(inflate.is_finite() && inflate >= 0.0) {
        return Err(CliError::usage(format!(
            "--inflate {inflate}: the robot's radius must be a finite number >= 0 (map units)"
        )));
    }
    // a device or a pipe could be endless: only regular files of a size a
    // map can have (a 16-bit image of the largest map and its header)
    let limit = 8 * MAX_CELLS as u64 + (1 << 20);
    match std::fs::metadata(path) {
        Ok(m) if !m.is_file() => {
            return Err(CliError::usage(format!(
                "{name}: not a regular file (give a text grid, an image such as .pgm or .png, or a ROS map .yaml)"
            )));
        }
        Ok(m) if m.len() > limit => {
            return Err(CliError::usage(format!(
                "{name}: {} bytes, more than a map of at most {MAX_CELLS} cells needs",
                m.len()
            )));
        }
        Err(e) => {
            return Err(CliError::usage(format!(
                "{name}: cannot read the map file: {e} (give a text grid, an image such as .pgm or .png, or a ROS map .yaml)"
            )));
        }
        _ => {}
    }
    let o = LoadOptions {
        cell: cell.size,
        inflate,
        keep,
    };
    let Loaded { map, dropped } = FloorMap::load_with(path, &o).map_err(|e| match e {
        e @ MapError::StartOutside { .. } => CliError::usage(format!("--start: {e} ({name})")),
        e @ MapError::InflatedShut { .. } => CliError::usage(format!("--inflate: {e}")),
        MapError::Parameter {
            name: "cell size",
            ..
        } => CliError::usage(format!(
            "--cell {}: {} is a ROS map YAML, whose `resolution` is the cell size; leave --cell out",
            cell.size.unwrap_or(f64::NAN),
            path.display()
        )),
        e => CliError::usage(format!("{name}: {e}")),
    })?;
    if dropped.components > 0 {
        eprintln!(
            "note: {name}: kept the component of free space {} ({} free cells); dropped {} cells of {} other component{}",
            match keep {
                Keep::Largest => "that is largest".to_string(),
                Keep::Containing(p) => format!("holding the start {}", map.fmt_point(p)),
            },
            map.free_cells(),
            dropped.cells,
            dropped.components,
            if dropped.components == 1 { "" } else { "s" }
        );
    }
    if dropped.inflated > 0 {
        eprintln!(
            "note: {name}: --inflate {inflate} closed {} free cells within {inflate} of a wall",
            dropped.inflated
        );
    }
    Ok(map)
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
        for i in curve_jumps(s).map_err(|e| arc_length_error(&table, e))? {
            let moved = vertices[i]
                .iter()
                .zip(&vertices[i - 1])
                .any(|(a, b)| a.to_bits() != b.to_bits());
            if moved {
                return Err(CliError::usage(format!(
                    "{}: s repeats the previous row's value at a different point, a jump (the cube's wrap-around); a path on a floor plan is continuous",
                    table.locate_s(i)
                )));
            }
        }
    }
    Ok(MapPath { table, vertices })
}

/// A broken `s` column ([`curve_jumps`]) as a command-line error at its
/// file position.
pub fn arc_length_error(t: &Table, e: ArcLengthError) -> CliError {
    let (ArcLengthError::NonFinite { row, .. } | ArcLengthError::Decreasing { row, .. }) = e;
    CliError::usage(format!("{}: {e}", t.locate_s(row)))
}

/// Whether `p` is in the closed free region (the map's one rule for points
/// on walls, `FloorMap::contains`).
fn in_free(map: &FloorMap, p: [f64; 2]) -> bool {
    map.contains(p)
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
                    "{}: the vertex {} is outside free space (every vertex and segment of the path must lie in the map's free cells)",
                    t.locate(k, 0),
                    map.fmt_point(p.vertices[k])
                )),
                None => CliError::usage(format!(
                    "{}: the segment from line {} to this one passes through occupied space near {} (every segment must stay in the map's free cells)",
                    t.locate(index + 1, 0),
                    t.line_of(index),
                    map.fmt_point([x, y])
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
