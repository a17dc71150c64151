//! The lateral surface of a cone frustum (a hopper, a silo roof, a lamp
//! shade): a surface of revolution whose radius changes linearly along
//! its slant, so its metric depends on one coordinate, like the sphere
//! zone's (docs/MATH.md section 5.6; the one-coordinate reparametrisation
//! of section 4).
//!
//! Adding this space took this file and one line of the catalogue
//! (`spec.rs`), with its module line in `spaces/mod.rs`.

use super::{golden2, k, param, TAU};
use crate::embed::{Embedding, Real};
use crate::metric::{Dependence, Metric};
use crate::spec::{BuiltIn, ParamInfo, SpaceInfo};
use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;
use std::fmt;

/// The frustum between the circle of radius `r0` at height 0 and the
/// circle of radius `r1` at height `h`.
///
/// Normalised coordinates: `p1` the azimuth `2 pi p1` (wraps), `p2` the
/// position along the slant (reflects), radius `r(p2) = r0 + (r1 - r0) p2`,
/// height `h p2`. The metric is `g = diag((2 pi r(p2))^2, l^2)` with the
/// slant length `l = sqrt((r1 - r0)^2 + h^2)`, so `sqrt(det g) = 2 pi l
/// r(p2)` and the area is `pi l (r0 + r1)`; a band `a <= p2 <= b` holds the
/// share `(R(b) - R(a)) / R(1)` of it, `R(p) = r0 p + (r1 - r0) p^2 / 2`.
/// Equal radii make the cylinder, a flat metric.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    r0: f64,
    r1: f64,
    h: f64,
}

impl Cone {
    /// A frustum with radii `r0, r1 > 0` and height `h >= 0` (`h = 0` with
    /// `r0 != r1` is a flat ring, `r0 = r1` needs `h > 0`).
    pub fn new(r0: f64, r1: f64, h: f64) -> Result<Self, MetricError> {
        let positive =
            "radii must be finite numbers > 0 (an apex, radius 0, makes the metric singular)";
        param("cone", "r0", r0, r0 > 0.0, positive)?;
        param("cone", "r1", r1, r1 > 0.0, positive)?;
        param(
            "cone",
            "h",
            h,
            h > 0.0 || (h == 0.0 && r1 - r0 != 0.0),
            "height h must be a finite number >= 0, and > 0 when r0 = r1 (the slant must have a length)",
        )?;
        Ok(Cone { r0, r1, h })
    }

    /// Radius at height 0.
    pub fn r0(&self) -> f64 {
        self.r0
    }
    /// Radius at height `h`.
    pub fn r1(&self) -> f64 {
        self.r1
    }
    /// Height.
    pub fn h(&self) -> f64 {
        self.h
    }
    /// Slant length `l = sqrt((r1 - r0)^2 + h^2)`.
    pub fn slant(&self) -> f64 {
        (self.r1 - self.r0).hypot(self.h)
    }
    /// Radius at normalised `p2`.
    pub fn radius(&self, p2: f64) -> f64 {
        self.r0 + (self.r1 - self.r0) * p2
    }
    /// Area `pi l (r0 + r1)`.
    pub fn area(&self) -> f64 {
        PI * self.slant() * (self.r0 + self.r1)
    }
    /// Share of the area in the band `a <= p2 <= b` (`0 <= a <= b <= 1`).
    pub fn band_share(&self, a: f64, b: f64) -> f64 {
        let big_r = |p: f64| self.r0 * p + 0.5 * (self.r1 - self.r0) * p * p;
        (big_r(b) - big_r(a)) / big_r(1.0)
    }
}

impl Default for Cone {
    fn default() -> Self {
        Cone {
            r0: 1.0,
            r1: 0.5,
            h: 1.0,
        }
    }
}

impl BuiltIn for Cone {
    const INFO: SpaceInfo = SpaceInfo {
        name: "cone",
        dim: "2",
        params: &[
            ParamInfo {
                name: "r0",
                default: 1.0,
                meaning: "radius at height 0, > 0",
            },
            ParamInfo {
                name: "r1",
                default: 0.5,
                meaning: "radius at height h, > 0",
            },
            ParamInfo {
                name: "h",
                default: 1.0,
                meaning: "height, >= 0 (> 0 when r0 = r1: the cylinder)",
            },
        ],
        about: "lateral surface of a cone frustum between radii r0 (height 0) and r1 (height h), area pi l (r0 + r1) with slant l (docs/MATH.md section 5.6)",
        parametrisation: "p1: azimuth 2 pi p1; p2: along the slant, radius r0 + (r1 - r0) p2, height h p2",
        embedding: "(r cos 2 pi p1, r sin 2 pi p1, h p2) in R^3",
        boundary: "p1 wraps, p2 reflects (reparametrised)",
        depends: &[1],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Cone::new(v[0], v[1], v[2])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cone:r0={},r1={},h={}", self.r0, self.r1, self.h)
    }
}

impl Metric<2> for Cone {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let c = TAU * self.radius(u[1]);
        let l = self.slant();
        SMatrix::<f64, 2, 2>::new(c * c, 0.0, 0.0, l * l)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap, Boundary::Reflect]
    }
    fn dependence(&self) -> Dependence {
        // exact: the radius is constant only for equal radii (for finite
        // numbers, `r1 - r0 == 0` exactly when `r1 == r0`)
        if self.r1 - self.r0 == 0.0 {
            Dependence::Constant
        } else {
            Dependence::One(1)
        }
    }
    fn describe(&self) -> String {
        format!("cone(r0={}, r1={}, h={})", self.r0, self.r1, self.h)
    }
    /// The golden direction `(1, (sqrt5 - 1)/2)` (feasible for the default
    /// frustum).
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

impl Embedding<2, 3> for Cone {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        let phi = u[0] * TAU;
        let r = u[1] * (self.r1 - self.r0) + k::<T>(self.r0);
        SVector::from([r * phi.cos(), r * phi.sin(), u[1] * self.h + k::<T>(0.0)])
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::Space;

    /// The closed form against `J^T J` of the embedding (automatic
    /// differentiation), and the area against the quadrature of
    /// `sqrt(det g)` (the midpoint rule is exact for a density linear in
    /// `p2`).
    #[test]
    fn the_metric_is_induced_and_the_area_closed() {
        for c in [
            Cone::default(),
            Cone::new(0.3, 2.0, 0.0).unwrap(),
            Cone::new(1.0, 1.0, 2.0).unwrap(),
        ] {
            for (a, b) in [(0.1, 0.2), (0.7, 0.95), (0.5, 0.5)] {
                let u = SVector::from([a, b]);
                let (g, ind) = (c.tensor(&u), c.induced_tensor(&u));
                assert!((g - ind).abs().max() < 1e-12 * g.abs().max(), "{c:?} {u}");
            }
            let n = 1000;
            let area: f64 = (0..n)
                .map(|i| c.volume_density(&SVector::from([0.3, (i as f64 + 0.5) / n as f64])))
                .sum::<f64>()
                / n as f64;
            assert!((area - c.area()).abs() < 1e-12 * c.area(), "{c:?}");
            // the band shares add up, and a band's share is its quadrature
            let lower = c.band_share(0.0, 0.4);
            assert!((lower + c.band_share(0.4, 1.0) - 1.0).abs() < 1e-15);
            let m = 400;
            let q: f64 = (0..m)
                .map(|i| c.radius(0.4 * (i as f64 + 0.5) / m as f64))
                .sum::<f64>()
                * 0.4
                / m as f64;
            let whole = 0.5 * (c.r0 + c.r1);
            assert!((lower - q / whole).abs() < 1e-12, "{c:?}");
        }
    }

    #[test]
    fn the_spec_round_trips_and_bad_frusta_are_refused() {
        let s: Space = "cone:r0=2,r1=0.5,h=3".parse().unwrap();
        assert_eq!(s, Space::Cone(Cone::new(2.0, 0.5, 3.0).unwrap()));
        assert_eq!(s.to_string().parse::<Space>().unwrap(), s);
        assert_eq!((s.dim(), s.embedding_dim()), (2, 3));
        for bad in [
            "cone:r0=0",
            "cone:r1=-1",
            "cone:h=-0.5",
            "cone:r0=1,r1=1,h=0",
            "cone:h=nan",
        ] {
            assert!(bad.parse::<Space>().is_err(), "{bad}");
        }
        assert_eq!(
            Cone::new(1.0, 1.0, 1.0).unwrap().dependence(),
            Dependence::Constant
        );
    }
}
