//! # ldc-mission: robot-ready missions from ldcurves paths
//!
//! Every path the workspace writes is a polyline with corners. A robot
//! follows it only with a minimum turning radius, a top speed and bounded
//! accelerations, and loads it only in its own format. This crate makes a
//! mission of a path (the mathematics: docs/missions.md):
//!
//! * [`drive`]: every corner replaced by a circular fillet of radius `R`
//!   or a continuous-curvature turn with clothoids of curvature rate
//!   `sigma` ([`TurnShape`]); a turn that does not fit names its corner
//!   and the largest radius that fits; a reversal is refused;
//! * [`wall_families`]: the standoff `R (1/sin(beta/2) - 1)` of the turns
//!   at each wall family and the band a sensor of radius `r` never sees;
//!   [`check_free`]: every turn inside the free space of a floor plan;
//! * [`speed_profile`]: the exact time-optimal speed profile under
//!   `v <= vmax`, `|dv/dt| <= amax`, `v^2 |kappa| <= alat` ([`Limits`]),
//!   sampled by length or by time ([`Sample`]); with a jerk limit
//!   `|d^2v/dt^2| <= J`, a conservative (feasible, not optimal) profile
//!   ([`jerk_profile`]);
//! * [`export`]: `nav_msgs/Path` YAML, GeoJSON, QGroundControl `.plan`
//!   and QGC WPL 110, with local ENU to WGS 84 on the ellipsoid;
//! * [`fleet`]: robots at arc offsets along one curve and battery sorties,
//!   with the exact closest approach of two robots.
//!
//! ```
//! use ldc_mission::*;
//! // a square loop, corners filleted with R = 0.25, driven at most 1 m/s
//! let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [0.0, 0.5]];
//! let path = drive(&square, &TurnShape { radius: 0.25, sigma: None }).unwrap();
//! let lim = Limits { vmax: 1.0, amax: 0.5, alat: 0.5 };
//! let prof = speed_profile(&path, &lim).unwrap();
//! let rows = prof.rows_by_length(&path, Some(0.1), 0.05);
//! // never faster than the lateral limit allows in a turn: v^2 / R <= alat
//! assert!(rows.iter().all(|r| r.v * r.v * r.kappa.abs() <= lim.alat + 1e-9));
//! assert!(prof.total_time > path.length / lim.vmax);
//! ```
#![warn(missing_docs)]

mod drive;
mod error;
pub mod export;
pub mod fleet;
mod geom;
mod jerk;
mod profile;
mod turn;
mod walls;

pub use drive::{drive, Corner, DrivePath, REVERSAL_TOL, STRAIGHT_TOL};
pub use error::MissionError;
pub use geom::{angle_diff, Piece};
pub use jerk::{jerk_profile, JerkProfile};
pub use profile::{speed_profile, Law, Limits, Profile, Sample, Span};
pub use turn::{LocalTurn, TurnShape};
pub use walls::{check_free, overfly_margin, wall_families, WallFamily};
