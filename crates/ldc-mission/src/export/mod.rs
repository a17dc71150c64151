//! The formats robots load (docs/missions.md section 7): a [`Track`] (the
//! rows of a path, with times and speeds when it was timed) written as a
//! `nav_msgs/Path` YAML ([`nav_path`]), a GeoJSON FeatureCollection
//! ([`geojson`]), a QGroundControl `.plan` ([`qgc`]) or a QGC WPL 110 text
//! ([`wpl`]). Each format is a set of typed serde structs; the geographic
//! ones place the local map frame (x1 east, x2 north, metres) at an
//! [`Origin`] on the WGS 84 ellipsoid ([`geo`]).

pub mod geo;
pub mod geojson;
pub mod nav_path;
pub mod qgc;
pub mod wpl;

pub use geo::{Frame, Origin};

use crate::error::MissionError;
use crate::geom::same;

/// The rows of a path to export, in local map coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Positions (x1 east, x2 north).
    pub x: Vec<[f64; 2]>,
    /// Heading at every row (radians from the x1 axis).
    pub heading: Vec<f64>,
    /// Time at every row, for a timed path.
    pub t: Option<Vec<f64>>,
    /// Speed at every row, for a timed path.
    pub v: Option<Vec<f64>>,
}

impl Track {
    /// A polyline's vertices as waypoints: the heading of each is that of
    /// the segment leaving it (the last keeps the one arriving); repeated
    /// vertices are kept (they are the input's rows).
    pub fn from_polyline(x: Vec<[f64; 2]>) -> Result<Self, MissionError> {
        if x.len() < 2 {
            return Err(MissionError::TooShort { distinct: x.len() });
        }
        let mut heading = vec![0.0; x.len()];
        let mut last = None;
        for k in (0..x.len()).rev() {
            let next = (k + 1..x.len()).find(|&j| !same(x[j], x[k]));
            let h = match next {
                Some(j) => (x[j][1] - x[k][1]).atan2(x[j][0] - x[k][0]),
                None => last.unwrap_or_else(|| {
                    let j = (0..k).rev().find(|&j| !same(x[j], x[k])).unwrap_or(0);
                    (x[k][1] - x[j][1]).atan2(x[k][0] - x[j][0])
                }),
            };
            heading[k] = h;
            last = Some(h);
        }
        Ok(Track {
            x,
            heading,
            t: None,
            v: None,
        })
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Check that the columns agree in length and are finite, and that
    /// times do not decrease.
    pub fn check(&self) -> Result<(), MissionError> {
        let n = self.x.len();
        let bad = |what: &str| Err(MissionError::BadPath(what.to_string()));
        if self.heading.len() != n
            || self.t.as_ref().is_some_and(|t| t.len() != n)
            || self.v.as_ref().is_some_and(|v| v.len() != n)
        {
            return bad("the columns of the track have different lengths");
        }
        if let Some(k) = self
            .x
            .iter()
            .position(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(MissionError::BadPath(format!(
                "row {k}: non-finite coordinate"
            )));
        }
        if let Some(t) = &self.t
            && let Some(k) = (1..n).find(|&k| !t[k].is_finite() || t[k] < t[k - 1])
        {
            return Err(MissionError::BadPath(format!(
                "row {k}: t = {} is before the previous row's {} (times must not decrease)",
                t[k],
                t[k - 1]
            )));
        }
        Ok(())
    }
}
