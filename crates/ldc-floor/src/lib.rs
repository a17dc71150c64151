//! # ldc-floor: billiards and coverage in floor plans
//!
//! Floor plans with obstacles (occupancy grids), the billiard that covers
//! them uniformly, exact measures of how uniformly a path covers a plan,
//! and a boustrophedon baseline. (The star-convex annulus of the paper's
//! section 6 is a space of `ldc-metric`, `StarAnnulus`.) The mathematics is in docs/MATH.md section 9 and, in detail,
//! docs/floorplans.md.
//!
//! * [`map`]: [`FloorMap`], free and occupied square cells, read from text
//!   grids, images (PGM, PNG, ...) and ROS map_server YAML
//!   ([`FloorMap::load`]); free space must be connected through cell edges,
//!   and [`FloorMap::load_with`] inflates obstacles by the robot's radius
//!   and keeps one component, as SLAM maps need.
//! * `billiard`: [`Billiard`], unit speed, direction `(+-c, +-s)` (the
//!   golden slope by default), exact reflections by a walk over the cells
//!   on the unfolded square-tiled surface; the wall-to-wall polyline and
//!   equal-arc-length samples as [`CurvePoint`]s `(s, p, x)`.
//! * [`measure`]: per-cell length shares ([`cell_shares`]) and the exact
//!   star and extreme discrepancy relative to free space
//!   ([`domain_discrepancy`]), with the attaining box.
//! * [`mod@rooms`]: free space cut into regions joined by doors ([`rooms()`]),
//!   and the room-aware coverage path ([`rooms_path`]): a billiard in
//!   every region on a repeated depth-first tour whose visits track the areas.
//! * `plan`: a boustrophedon ([`boustrophedon`]) by rectangle
//!   decomposition, covering every free point within the sensor radius.
//!
//! ```
//! use ldc_floor::*;
//! // A room with a pillar, from a text grid (first line = top row).
//! let map = FloorMap::from_text("......\n..##..\n......\n", &TextOptions::default()).unwrap();
//! // The billiard with the golden slope from the lower-left free cell.
//! let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
//! let path: Vec<[f64; 2]> = b.polyline(300.0).unwrap().map(|v| v.x).collect();
//! // How fairly it shares its length among the 16 free cells ...
//! let shares = cell_shares(&map, &path).unwrap();
//! assert!(shares.worst_relative_error() < 0.5);
//! // ... and its exact discrepancy relative to the room (boxes anchored at
//! // the lower-left corner), with the box that attains it.
//! let d = domain_discrepancy(&map, &path, CurveMeasure::Star, &DiscrepancyOptions::default())
//!     .unwrap();
//! assert!(d.bounds.exact && d.bounds.upper < 0.1);
//! let f = local_discrepancy(&map, &path, &d.attained).unwrap();
//! assert!((f.abs() - d.bounds.upper).abs() < 1e-12);
//! // A boustrophedon for a sensor of radius 0.5 covers the room in one sweep.
//! let plan = boustrophedon(&map, &PlanOptions { radius: 0.5, ..Default::default() }).unwrap();
//! assert!(plan.length < 25.0);
//! ```
#![warn(missing_docs)]

mod billiard;
mod error;
pub mod map;
pub mod measure;
mod plan;
pub mod rooms;

pub use billiard::{
    Billiard, BilliardOptions, CurvePoint, PolylineIter, SampleIter, Trace, GOLDEN_SLOPE,
    MAX_CROSSINGS,
};
pub use error::{BilliardError, Component, MapError, MeasureError, PlanError};
pub use map::{
    office_map, Dropped, FloorMap, ImageOptions, Keep, LoadOptions, Loaded, Occupancy,
    OfficeOptions, RosMap, TextOptions, ThresholdMode, MAX_CELLS, SNAP,
};
pub use measure::{
    cell_shares, cell_shares_runs, domain_discrepancy, local_discrepancy, segment_in_free, Bounds,
    CellShare, CellShares, CurveMeasure, DiscrepancyOptions, DomainDiscrepancy, LocalBox,
    MAX_CUT_CELLS,
};
pub use plan::{boustrophedon, skip_order, CellRect, Plan, PlanOptions, Sweep, MAX_PASSES};
pub use rooms::{rooms, rooms_path, Door, Region, RoomOptions, Rooms, RoomsOptions, RoomsPath};
