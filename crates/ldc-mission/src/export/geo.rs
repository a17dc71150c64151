//! Local map frame to WGS 84 and back (docs/missions.md section 7.1): the
//! map's `(x1, x2, 0)` is east, north, up in the local tangent plane at the
//! [`Origin`]; points go through Earth-centred Earth-fixed coordinates on the
//! WGS 84 ellipsoid (map_3d's `enu2geodetic`, `geodetic2enu`), not a
//! flat-earth scale, so a 10 km mission keeps millimetres.

use crate::error::MissionError;
use map_3d::{enu2geodetic, geodetic2enu, Ellipsoid};
use serde::{Deserialize, Serialize};

/// The geographic position of the map's `(0, 0)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Origin {
    /// Latitude, degrees in `[-90, 90]`.
    pub lat: f64,
    /// Longitude, degrees in `[-180, 180]`.
    pub lon: f64,
    /// Altitude above the ellipsoid, metres (`None`: not given; 0 is used
    /// and geographic formats leave the altitude out where they can).
    pub alt: Option<f64>,
}

impl Origin {
    /// Parse `LAT,LON` or `LAT,LON,ALT` (degrees, degrees, metres).
    ///
    /// ```
    /// use ldc_mission::export::Origin;
    /// let o: Origin = "47.3977,8.5456,488".parse().unwrap();
    /// assert_eq!((o.lat, o.lon, o.alt), (47.3977, 8.5456, Some(488.0)));
    /// assert!("91,0".parse::<Origin>().is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Self, MissionError> {
        let bad = |why: String| {
            MissionError::Export(format!(
                "`{text}`: {why}; give LAT,LON or LAT,LON,ALT (degrees, degrees, metres), e.g. 47.3977,8.5456,488"
            ))
        };
        let v: Result<Vec<f64>, _> = text.split(',').map(|t| t.trim().parse::<f64>()).collect();
        let v = v.map_err(|_| bad("not a list of numbers".into()))?;
        if !(2..=3).contains(&v.len()) {
            return Err(bad(format!("{} numbers", v.len())));
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err(bad("a value is not finite".into()));
        }
        if v[0].abs() > 90.0 {
            return Err(bad(format!("latitude {} is outside [-90, 90]", v[0])));
        }
        if v[1].abs() > 180.0 {
            return Err(bad(format!("longitude {} is outside [-180, 180]", v[1])));
        }
        Ok(Origin {
            lat: v[0],
            lon: v[1],
            alt: v.get(2).copied(),
        })
    }

    fn alt0(&self) -> f64 {
        self.alt.unwrap_or(0.0)
    }

    /// `(lat, lon)` in degrees of the map point `(e, n)`, at the origin's
    /// altitude: the local tangent-plane point `(e, n, u)` with the `u` that
    /// puts it at height `alt0` above the ellipsoid (`u ~ -(e^2+n^2)/(2 R)`,
    /// found by three Newton steps, `d alt / d u = 1 - O(e/R)`;
    /// docs/missions.md section 7.1). Inverse: [`Origin::to_local`].
    pub fn to_wgs84(&self, e: f64, n: f64) -> (f64, f64) {
        let (lat0, lon0, alt0) = (self.lat.to_radians(), self.lon.to_radians(), self.alt0());
        let mut u = 0.0;
        let mut at = (0.0, 0.0, 0.0);
        for _ in 0..4 {
            at = enu2geodetic(e, n, u, lat0, lon0, alt0, Ellipsoid::WGS84);
            u -= at.2 - alt0;
        }
        (at.0.to_degrees(), at.1.to_degrees())
    }

    /// The map point `(e, n)` of a geographic point (degrees) at the
    /// origin's altitude.
    pub fn to_local(&self, lat: f64, lon: f64) -> (f64, f64) {
        let (e, n, _) = geodetic2enu(
            lat.to_radians(),
            lon.to_radians(),
            self.alt0(),
            self.lat.to_radians(),
            self.lon.to_radians(),
            self.alt0(),
            Ellipsoid::WGS84,
        );
        (e, n)
    }

    /// The altitude written for the origin (0 when none was given).
    pub fn altitude(&self) -> f64 {
        self.alt0()
    }
}

impl std::str::FromStr for Origin {
    type Err = MissionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Origin::parse(s)
    }
}
