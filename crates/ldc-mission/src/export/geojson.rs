//! GeoJSON (RFC 7946): one `FeatureCollection` with one `Feature` whose
//! geometry is a `LineString` of `[lon, lat]` or `[lon, lat, alt]` positions
//! on WGS 84 (longitude first, section 3.1.1; no `crs` member, section 4),
//! rounded to 7 decimals (about 1.1 cm; section 11.2 recommends no more
//! precision than needed). Times and speeds are `properties` arrays, one
//! value per position, never extra coordinates (section 3.1.1 allows
//! only altitude as a third element).

use super::{Origin, Track};
use crate::error::MissionError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Decimal places of longitude and latitude.
pub const DECIMALS: i32 = 7;

/// `{"type": "LineString", "coordinates": [...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineString {
    /// Always `LineString`.
    #[serde(rename = "type")]
    pub kind: String,
    /// `[lon, lat]` or `[lon, lat, alt]`.
    pub coordinates: Vec<Vec<f64>>,
}

/// The mission's properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Properties {
    /// What the feature is.
    pub name: String,
    /// The local frame the path came from.
    pub frame: String,
    /// Seconds from the start, one per position (timed paths).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub times: Option<Vec<f64>>,
    /// Speed in m/s, one per position (timed paths).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub speeds: Option<Vec<f64>>,
}

/// `{"type": "Feature", "geometry": ..., "properties": ...}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Feature {
    /// Always `Feature`.
    #[serde(rename = "type")]
    pub kind: String,
    /// The path.
    pub geometry: LineString,
    /// Its properties.
    pub properties: Properties,
}

/// `{"type": "FeatureCollection", "features": [...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeatureCollection {
    /// Always `FeatureCollection`.
    #[serde(rename = "type")]
    pub kind: String,
    /// The features (one).
    pub features: Vec<Feature>,
}

/// `x` rounded to `d` decimals.
pub fn round_to(x: f64, d: i32) -> f64 {
    let s = 10f64.powi(d);
    (x * s).round() / s
}

/// The FeatureCollection of `track` placed at `origin`.
pub fn geojson(
    track: &Track,
    origin: &Origin,
    frame: &str,
) -> Result<FeatureCollection, MissionError> {
    track.check()?;
    let local = origin.frame();
    let coordinates = track
        .x
        .par_iter()
        .map(|p| {
            let (lat, lon) = local.to_wgs84(p[0], p[1]);
            let mut c = vec![round_to(lon, DECIMALS), round_to(lat, DECIMALS)];
            if let Some(alt) = origin.alt {
                c.push(round_to(alt, 3));
            }
            c
        })
        .collect();
    Ok(FeatureCollection {
        kind: "FeatureCollection".into(),
        features: vec![Feature {
            kind: "Feature".into(),
            geometry: LineString {
                kind: "LineString".into(),
                coordinates,
            },
            properties: Properties {
                name: "ldcurves mission".into(),
                frame: frame.into(),
                times: track.t.clone(),
                speeds: track.v.clone(),
            },
        }],
    })
}

impl FeatureCollection {
    /// The local path back from the coordinates (the first feature).
    pub fn local(&self, origin: &Origin) -> Result<Vec<[f64; 2]>, MissionError> {
        let f = self
            .features
            .first()
            .ok_or_else(|| MissionError::Export("no feature".into()))?;
        f.geometry
            .coordinates
            .iter()
            .map(|c| match c.as_slice() {
                [lon, lat] | [lon, lat, _] => {
                    let (e, n) = origin.to_local(*lat, *lon);
                    Ok([e, n])
                }
                _ => Err(MissionError::Export(format!(
                    "a position has {} elements (2 or 3 expected)",
                    c.len()
                ))),
            })
            .collect()
    }
}
