//! Local map frame to WGS 84 and back (docs/missions.md section 7.1): the
//! map's `(x1, x2, 0)` is east, north, up in the local tangent plane at the
//! [`Origin`]; points go through Earth-centred Earth-fixed coordinates on the
//! WGS 84 ellipsoid (map_3d's `enu2geodetic`, `geodetic2enu`), not a
//! flat-earth scale, so a 10 km mission keeps millimetres.

use crate::error::MissionError;
use map_3d::{geodetic2enu, Ellipsoid};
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
    /// altitude ([`Frame::to_wgs84`]; build the [`Frame`] once for many
    /// points).
    pub fn to_wgs84(&self, e: f64, n: f64) -> (f64, f64) {
        self.frame().to_wgs84(e, n)
    }

    /// The local tangent frame at the origin, precomputed.
    pub fn frame(&self) -> Frame {
        let (lat0, lon0) = (self.lat.to_radians(), self.lon.to_radians());
        let (x, y, z) = map_3d::geodetic2ecef(lat0, lon0, self.alt0(), Ellipsoid::WGS84);
        // radii of curvature of the ellipsoid at the origin: meridian M,
        // prime vertical N (docs/missions.md section 7.1)
        let (a, _, _, e2) = Ellipsoid::WGS84.parameters();
        let w = 1.0 - e2 * lat0.sin().powi(2);
        let n_radius = a / w.sqrt();
        let m_radius = a * (1.0 - e2) / (w * w.sqrt());
        Frame {
            ecef0: [x, y, z],
            sin_lat: lat0.sin(),
            cos_lat: lat0.cos(),
            sin_lon: lon0.sin(),
            cos_lon: lon0.cos(),
            alt0: self.alt0(),
            inv_2m: 0.5 / (m_radius + self.alt0()),
            inv_2n: 0.5 / (n_radius + self.alt0()),
        }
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

/// The east-north-up frame at an [`Origin`]: its Earth-centred position
/// and the sines and cosines of its latitude and longitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    ecef0: [f64; 3],
    sin_lat: f64,
    cos_lat: f64,
    sin_lon: f64,
    cos_lon: f64,
    alt0: f64,
    /// `1 / (2 (M + h0))` and `1 / (2 (N + h0))`: the drop of the surface
    /// at height `h0` below its tangent plane, to second order.
    inv_2m: f64,
    inv_2n: f64,
}

impl Frame {
    /// Earth-centred coordinates of the local point `(e, n, u)` (the
    /// standard ENU rotation).
    fn ecef(&self, e: f64, n: f64, u: f64) -> (f64, f64, f64) {
        let (sf, cf, sl, cl) = (self.sin_lat, self.cos_lat, self.sin_lon, self.cos_lon);
        let t = cf * u - sf * n;
        (
            self.ecef0[0] + cl * t - sl * e,
            self.ecef0[1] + sl * t + cl * e,
            self.ecef0[2] + sf * u + cf * n,
        )
    }

    /// `(lat, lon)` in degrees of the map point `(e, n)` at the origin's
    /// altitude: the local point `(e, n, u)` with the `u` that puts it at
    /// height `alt0` above the ellipsoid, by one Earth-centred to geodetic
    /// solution (map_3d's `ecef2geodetic`). `u` is the surface's drop below
    /// its tangent plane to second order, `-(n^2 / (M + h0) + e^2 / (N + h0)) / 2`
    /// (Euler's theorem with the radii of curvature `M`, `N` at the origin);
    /// the neglected terms are `O(d^3 e_c^2 / R^2 + d^4 / R^3)`, below a
    /// millimetre of height at `d = 10 km`, and a height error `du` moves
    /// the latitude and longitude by only `du d / R` (docs/missions.md
    /// section 7.1). Inverse: [`Origin::to_local`].
    #[inline]
    pub fn to_wgs84(&self, e: f64, n: f64) -> (f64, f64) {
        let u = -(n * n * self.inv_2m + e * e * self.inv_2n);
        let (x, y, z) = self.ecef(e, n, u);
        let (lat, lon, _) = map_3d::ecef2geodetic(x, y, z, Ellipsoid::WGS84);
        (lat.to_degrees(), lon.to_degrees())
    }

    /// Height above the ellipsoid of the point [`Frame::to_wgs84`] places
    /// for `(e, n)` (the origin's altitude up to the neglected terms).
    pub fn height(&self, e: f64, n: f64) -> f64 {
        let u = -(n * n * self.inv_2m + e * e * self.inv_2n);
        let (x, y, z) = self.ecef(e, n, u);
        map_3d::ecef2geodetic(x, y, z, Ellipsoid::WGS84).2
    }
}

impl std::str::FromStr for Origin {
    type Err = MissionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Origin::parse(s)
    }
}
