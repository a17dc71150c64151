//! Typed errors of mission building: each says what was wrong and what
//! would be valid.

use thiserror::Error;

/// Why a path could not be made into a mission.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum MissionError {
    /// An option out of its range.
    #[error("{name} = {value}: {valid}")]
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What would be valid.
        valid: &'static str,
    },
    /// Fewer than two distinct vertices.
    #[error("the path has {distinct} distinct vertices; a mission needs at least two")]
    TooShort {
        /// Distinct vertices found.
        distinct: usize,
    },
    /// A vertex with a non-finite coordinate.
    #[error("vertex {row}: non-finite coordinate {value} (every coordinate must be finite)")]
    NonFinite {
        /// 0-based input vertex.
        row: usize,
        /// The value.
        value: f64,
    },
    /// The path turns back on itself: no turning radius can follow it.
    #[error(
        "vertex {row} at ({x}, {y}) is a reversal (the path turns back by {degrees:.6} degrees): a vehicle with a minimum turning radius cannot follow it; remove the reversal or split the path there"
    )]
    Reversal {
        /// 0-based input vertex.
        row: usize,
        /// Its coordinates.
        x: f64,
        /// Its coordinates.
        y: f64,
        /// The turning angle.
        degrees: f64,
    },
    /// A turn does not fit between its neighbours.
    #[error(
        "the turn at vertex {row} ({x}, {y}) does not fit: it needs {needed} of the segments beside it, which are {available} long; {fits}"
    )]
    TurnDoesNotFit {
        /// 0-based input vertex of the first corner that does not fit.
        row: usize,
        /// Its coordinates.
        x: f64,
        /// Its coordinates.
        y: f64,
        /// Tangent lengths needed on the shorter segment beside it.
        needed: f64,
        /// That segment's length.
        available: f64,
        /// The largest radius with which every turn fits (`None`: none does at this sigma).
        largest_radius: Option<f64>,
        /// The sentence naming it.
        fits: String,
    },
    /// A turn leaves the free space of the floor plan.
    #[error(
        "the turn at vertex {row} ({x}, {y}) leaves free space near ({px}, {py}); a smaller --turn-radius, or a path that keeps further from the obstacles there"
    )]
    LeavesFreeSpace {
        /// 0-based input vertex.
        row: usize,
        /// The corner.
        x: f64,
        /// The corner.
        y: f64,
        /// A point of the turn where the check failed.
        px: f64,
        /// A point of the turn where the check failed.
        py: f64,
    },
    /// Rows of a timed path or a table that do not form one.
    #[error("{0}")]
    BadPath(String),
    /// An export could not be made.
    #[error("{0}")]
    Export(String),
}
