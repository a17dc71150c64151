//! The typed errors of the crate, one enum per layer: maps, the billiard,
//! measures on a map, coverage plans.

use std::fmt;
use thiserror::Error;

/// One connected component of free space (for [`MapError::Disconnected`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// Number of free cells in the component.
    pub cells: usize,
    /// Column (from the left, 0-based) of one of its cells.
    pub column: usize,
    /// Row (from the bottom, 0-based) of the same cell.
    pub row: usize,
    /// Centre of that cell in map coordinates.
    pub centre: [f64; 2],
    /// The centre printed at the map's resolution.
    pub at: String,
}

impl fmt::Display for Component {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} cells, e.g. column {}, row {} (centre {})",
            self.cells, self.column, self.row, self.at
        )
    }
}

/// How many components an error message lists (the error value holds all).
const LISTED: usize = 8;

fn list_components(c: &[Component]) -> String {
    let mut s: Vec<String> = c.iter().take(LISTED).map(|c| c.to_string()).collect();
    if c.len() > LISTED {
        s.push(format!("and {} more", c.len() - LISTED));
    }
    s.join("; ")
}

/// What can go wrong reading or validating a floor map.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MapError {
    /// A file could not be read.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A text grid line has a different width from the first line.
    #[error(
        "text grid line {line} has {found} cells but line 1 has {expected}: every line must have the same width"
    )]
    Ragged {
        /// 1-based line number.
        line: usize,
        /// Width of the first line.
        expected: usize,
        /// Width of this line.
        found: usize,
    },
    /// A text grid holds a character other than `.` and `#`.
    #[error(
        "text grid line {line}, column {column}: unexpected character {found:?} (use '.' for a free cell and '#' for an occupied one)"
    )]
    Character {
        /// 1-based line number.
        line: usize,
        /// 1-based column (in characters).
        column: usize,
        /// The character.
        found: char,
    },
    /// The map has no cells at all.
    #[error("the map is empty: at least one line (text) or one pixel (image) is needed")]
    Empty,
    /// The map is larger than the crate handles.
    #[error("the map has {nx} x {ny} cells, more than the {max} cells supported")]
    TooLarge {
        /// Columns.
        nx: usize,
        /// Rows.
        ny: usize,
        /// Largest number of cells.
        max: usize,
    },
    /// A numeric map parameter is out of range.
    #[error("{name} = {value}: {valid}")]
    Parameter {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: String,
        /// What would be valid.
        valid: &'static str,
    },
    /// The mask has the wrong number of values.
    #[error("{nx} x {ny} cells need {} mask values, got {found}", nx * ny)]
    MaskLength {
        /// Columns.
        nx: usize,
        /// Rows.
        ny: usize,
        /// Values given.
        found: usize,
    },
    /// No cell is free.
    #[error("the map has no free cell: a billiard and a coverage plan need at least one")]
    NoFreeCell,
    /// Free space falls into several pieces.
    #[error("free space is not connected through shared cell edges (cells touching only at a corner are not neighbours): {} components: {}; join them, mark the unwanted ones occupied, or read the map keeping one component (the largest, or the one holding the start)", components.len(), list_components(components))]
    Disconnected {
        /// Every component, largest first.
        components: Vec<Component>,
    },
    /// A map image could not be decoded.
    #[error("map image: {what}")]
    Image {
        /// What the decoder said, and what is expected.
        what: String,
    },
    /// Inflation closed every free cell.
    #[error("inflation by {radius} closes every free cell: the widest clearance of the map is {}; give a radius below it (the robot's radius in map units)", crate::map::fmt_at(*.widest, *.decimals))]
    InflatedShut {
        /// The radius given.
        radius: f64,
        /// The largest clearance of a free cell (map units).
        widest: f64,
        /// Decimals of the map's resolution ([`crate::FloorMap::decimals`]),
        /// for the message.
        decimals: usize,
    },
    /// The start that picks the component is not in free space.
    #[error("start {at} is {what}: start in a free cell of the component to keep")]
    StartOutside {
        /// The start, printed at the map's resolution.
        at: String,
        /// Where it is.
        what: &'static str,
    },
    /// Free space is a single cell.
    #[error(
        "free space is a single cell: a floor plan needs at least two free cells (for one square use the unit square domain)"
    )]
    OneCell,
    /// A line of the map YAML could not be read.
    #[error("map YAML line {line}: {what}")]
    Yaml {
        /// 1-based line number.
        line: usize,
        /// What is wrong and what is expected.
        what: String,
    },
    /// A required YAML key is missing.
    #[error("map YAML: the key `{key}` is missing (required: image, resolution, origin)")]
    YamlMissing {
        /// The key.
        key: &'static str,
    },
    /// The map's origin is rotated.
    #[error(
        "map YAML line {line}: origin yaw {yaw} is not 0: rotated maps are not supported (rotate the image instead)"
    )]
    Yaw {
        /// 1-based line number.
        line: usize,
        /// The yaw given.
        yaw: f64,
    },
}

/// What can go wrong setting up or running a billiard.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BilliardError {
    /// A direction component is not finite, or both are zero.
    #[error("direction ({c}, {s}): both components must be finite and at least one non-zero")]
    Direction {
        /// x component.
        c: f64,
        /// y component.
        s: f64,
    },
    /// The start point is not a finite point of the plane.
    #[error("start ({x}, {y}): both coordinates must be finite")]
    StartNotFinite {
        /// x.
        x: f64,
        /// y.
        y: f64,
    },
    /// The start point is outside free space or on a wall.
    #[error(
        "start ({x}, {y}) is {what}: start in the interior of free space (inside a free cell, or on an edge or corner shared only by free cells)"
    )]
    StartOutside {
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// `"outside the map"`, `"in an occupied cell"`, `"on a wall"`.
        what: &'static str,
    },
    /// A length or step is not a finite positive number.
    #[error("{name} = {value}: {valid}")]
    Parameter {
        /// The parameter.
        name: &'static str,
        /// The value.
        value: f64,
        /// What would be valid.
        valid: &'static str,
    },
    /// Too many cells would be crossed.
    #[error("the path would cross more than {max} cells; use a shorter length")]
    TooLong {
        /// Largest number of crossings.
        max: u64,
    },
    /// The budget ran out.
    #[error(
        "budget exhausted ({stop}) after {crossings} cell crossings (arc length {reached} of {length})"
    )]
    Budget {
        /// `time`, `work` or `cancelled`.
        stop: &'static str,
        /// Cell crossings done.
        crossings: u64,
        /// Arc length reached.
        reached: f64,
        /// Arc length requested.
        length: f64,
    },
}

/// What can go wrong measuring a path on a map.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeasureError {
    /// Fewer than two vertices or zero total length.
    #[error("the path has zero length: at least two distinct vertices are needed")]
    ZeroLength,
    /// A vertex is not finite.
    #[error("path vertex {index} is ({x}, {y}): coordinates must be finite")]
    NotFinite {
        /// 0-based vertex.
        index: usize,
        /// x.
        x: f64,
        /// y.
        y: f64,
    },
    /// A segment leaves free space.
    #[error("path segment {index} (from vertex {index} to {}) leaves free space near ({x}, {y}): every segment must stay in the closed free region", index + 1)]
    Outside {
        /// 0-based segment.
        index: usize,
        /// x of a point outside.
        x: f64,
        /// y.
        y: f64,
    },
    /// The exact computation would need too much memory.
    #[error("{what}: {cells} cut cells, more than the {max} supported; use a shorter path")]
    TooLarge {
        /// Which computation.
        what: &'static str,
        /// Number of cells needed.
        cells: usize,
        /// Largest number.
        max: usize,
    },
    /// A thread pool could not be built.
    #[error("{0}")]
    Par(String),
}

impl From<ldc_core::ParError> for MeasureError {
    fn from(e: ldc_core::ParError) -> Self {
        MeasureError::Par(e.to_string())
    }
}

/// What can go wrong planning a coverage path.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// The sensor radius is not a finite positive number.
    #[error("sensor radius {value}: a finite radius > 0 is needed")]
    Radius {
        /// The value.
        value: f64,
    },
    /// The turning radius is not a finite number >= 0.
    #[error("turning radius {value}: a finite radius >= 0 is needed (0: a point robot)")]
    TurnRadius {
        /// The value.
        value: f64,
    },
    /// The plan would have too many passes.
    #[error("the plan needs {passes} passes, more than the {max} supported; use a larger radius")]
    TooManyPasses {
        /// Passes needed.
        passes: u64,
        /// Largest number.
        max: u64,
    },
    /// The budget ran out.
    #[error("budget exhausted ({stop}) after {cells} of {total} decomposition cells")]
    Budget {
        /// `time`, `work` or `cancelled`.
        stop: &'static str,
        /// Cells planned.
        cells: usize,
        /// Cells in the decomposition.
        total: usize,
    },
}
