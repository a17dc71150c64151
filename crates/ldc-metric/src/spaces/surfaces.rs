//! Surfaces of the paper's examples: torus (5.3), annulus (5.2), sphere zone (5.4).

use super::{golden2, k, param, TAU};
use crate::embed::{Embedding, Real};
use crate::metric::{Dependence, Metric};
use crate::spec::{BuiltIn, ParamInfo, SpaceInfo};
use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;
use std::fmt;

// ---------------------------------------------------------------- torus

/// Torus of revolution, major radius `a`, tube radius `b < a` (paper 5.3).
///
/// `p1` goes around the main axis (angle `2 pi p1`), `p2` around the tube
/// (angle `2 pi p2`, the reparametrised axis). Embedding
/// `((a + b cos 2 pi p2) cos 2 pi p1, (a + b cos 2 pi p2) sin 2 pi p1, b sin 2 pi p2)`,
/// metric `diag(4 pi^2 (a + b cos 2 pi p2)^2, 4 pi^2 b^2)`. Both axes wrap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torus {
    a: f64,
    b: f64,
}

impl Torus {
    /// A torus with `0 < b < a`.
    pub fn new(a: f64, b: f64) -> Result<Self, MetricError> {
        param("torus", "b", b, b > 0.0, "tube radius b must be > 0")?;
        param(
            "torus",
            "a",
            a,
            a > b,
            &format!("major radius a must exceed the tube radius b = {b}"),
        )?;
        Ok(Torus { a, b })
    }
    /// Major radius.
    pub fn a(&self) -> f64 {
        self.a
    }
    /// Tube radius.
    pub fn b(&self) -> f64 {
        self.b
    }
}

impl Default for Torus {
    fn default() -> Self {
        Torus { a: 2.0, b: 1.0 }
    }
}

impl BuiltIn for Torus {
    const INFO: SpaceInfo = SpaceInfo {
        name: "torus",
        dim: "2",
        params: &[
            ParamInfo {
                name: "a",
                default: 2.0,
                meaning: "major radius, > b",
            },
            ParamInfo {
                name: "b",
                default: 1.0,
                meaning: "tube radius, > 0",
            },
        ],
        about: "torus of revolution (paper section 5.3, eq. 37)",
        parametrisation: "p1: angle 2 pi p1 around the main axis; p2: angle 2 pi p2 around the tube",
        embedding: "((a + b cos 2 pi p2) cos 2 pi p1, (a + b cos 2 pi p2) sin 2 pi p1, b sin 2 pi p2) in R^3",
        boundary: "both wrap; p2 reparametrised (h'(0) = h'(1), smooth across the seam)",
        depends: &[1],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Torus::new(v[0], v[1])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "torus:a={},b={}", self.a(), self.b())
    }
}

impl Metric<2> for Torus {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let r = self.a + self.b * (TAU * u[1]).cos();
        SMatrix::<f64, 2, 2>::new(TAU * TAU * r * r, 0.0, 0.0, TAU * TAU * self.b * self.b)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap, Boundary::Wrap]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("torus(a={}, b={})", self.a, self.b)
    }
    /// A direction (normalised coordinates) that is feasible for the
    /// default parameters, so a curve can be drawn without choosing one.
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

impl Embedding<2, 3> for Torus {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        let phi = u[0] * TAU;
        let th = u[1] * TAU;
        let r = th.cos() * self.b + k::<T>(self.a);
        SVector::from([r * phi.cos(), r * phi.sin(), th.sin() * self.b])
    }
}

// ---------------------------------------------------------------- annulus

/// Planar annulus `r0 <= r <= r1` (paper 5.2).
///
/// `p1` is the radius (`r = r0 + (r1 - r0) p1`, reparametrised, reflects),
/// `p2` the angle (`2 pi p2`, wraps). Embedding `(r cos, r sin)`, metric
/// `diag((r1 - r0)^2, 4 pi^2 r^2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Annulus {
    r0: f64,
    r1: f64,
}

impl Annulus {
    /// An annulus with `0 < r0 < r1`.
    pub fn new(r0: f64, r1: f64) -> Result<Self, MetricError> {
        param("annulus", "r0", r0, r0 > 0.0, "inner radius r0 must be > 0")?;
        param(
            "annulus",
            "r1",
            r1,
            r1 > r0,
            &format!("outer radius r1 must exceed r0 = {r0}"),
        )?;
        Ok(Annulus { r0, r1 })
    }
    /// Inner radius.
    pub fn r0(&self) -> f64 {
        self.r0
    }
    /// Outer radius.
    pub fn r1(&self) -> f64 {
        self.r1
    }
    /// Radius at normalised `p1`.
    pub fn radius(&self, p1: f64) -> f64 {
        self.r0 + (self.r1 - self.r0) * p1
    }
}

impl Default for Annulus {
    fn default() -> Self {
        Annulus { r0: 1.0, r1: 2.0 }
    }
}

impl BuiltIn for Annulus {
    const INFO: SpaceInfo = SpaceInfo {
        name: "annulus",
        dim: "2",
        params: &[
            ParamInfo {
                name: "r0",
                default: 1.0,
                meaning: "inner radius, > 0",
            },
            ParamInfo {
                name: "r1",
                default: 2.0,
                meaning: "outer radius, > r0",
            },
        ],
        about: "planar annulus r0 <= r <= r1 (paper section 5.2, closed form eq. 31)",
        parametrisation: "p1: radius r = r0 + (r1 - r0) p1; p2: angle 2 pi p2",
        embedding: "(r cos 2 pi p2, r sin 2 pi p2) in R^2",
        boundary: "p1 reflects (reparametrised), p2 wraps",
        depends: &[0],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Annulus::new(v[0], v[1])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "annulus:r0={},r1={}", self.r0(), self.r1())
    }
}

impl Metric<2> for Annulus {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let r = self.radius(u[0]);
        let dr = self.r1 - self.r0;
        SMatrix::<f64, 2, 2>::new(dr * dr, 0.0, 0.0, TAU * TAU * r * r)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Reflect, Boundary::Wrap]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(0)
    }
    fn describe(&self) -> String {
        format!("annulus(r0={}, r1={})", self.r0, self.r1)
    }
    /// A direction (normalised coordinates) that is feasible for the
    /// default parameters, so a curve can be drawn without choosing one.
    fn default_direction(&self) -> SVector<f64, 2> {
        // Radial component small: the radial axis is the reparametrised one
        // and steep radial directions are infeasible (docs/MATH.md section 4.4).
        SVector::from([(5.0_f64.sqrt() - 1.0) / 2.0, 1.0])
    }
}

impl Embedding<2, 2> for Annulus {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 2> {
        let r = u[0] * (self.r1 - self.r0) + k::<T>(self.r0);
        let th = u[1] * TAU;
        SVector::from([r * th.cos(), r * th.sin()])
    }
}

// ---------------------------------------------------------------- sphere zone

/// Zone of the unit sphere between polar angles `pi v0` and `pi v1`
/// (paper 5.4, eq. 38).
///
/// `p1` azimuth (`2 pi p1`, wraps), `p2` polar angle
/// (`theta = pi (v0 + (v1 - v0) p2)`, reparametrised, reflects). Embedding
/// `(sin theta cos phi, sin theta sin phi, cos theta)`, metric
/// `diag(4 pi^2 sin^2 theta, pi^2 (v1 - v0)^2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereZone {
    v0: f64,
    v1: f64,
}

impl SphereZone {
    /// A zone with `0 < v0 < v1 < 1`.
    pub fn new(v0: f64, v1: f64) -> Result<Self, MetricError> {
        param(
            "sphere-zone",
            "v0",
            v0,
            v0 > 0.0 && v0 < 1.0,
            "v0 must satisfy 0 < v0 < v1 < 1",
        )?;
        param(
            "sphere-zone",
            "v1",
            v1,
            v1 > v0 && v1 < 1.0,
            &format!("v1 must satisfy v0 = {v0} < v1 < 1"),
        )?;
        Ok(SphereZone { v0, v1 })
    }
    /// Lower polar bound (in units of pi).
    pub fn v0(&self) -> f64 {
        self.v0
    }
    /// Upper polar bound (in units of pi).
    pub fn v1(&self) -> f64 {
        self.v1
    }
    /// Polar angle (radians) at normalised `p2`.
    pub fn polar(&self, p2: f64) -> f64 {
        PI * (self.v0 + (self.v1 - self.v0) * p2)
    }
}

impl Default for SphereZone {
    fn default() -> Self {
        SphereZone { v0: 0.2, v1: 0.8 }
    }
}

impl BuiltIn for SphereZone {
    const INFO: SpaceInfo = SpaceInfo {
        name: "sphere-zone",
        dim: "2",
        params: &[
            ParamInfo {
                name: "v0",
                default: 0.2,
                meaning: "lower polar angle in units of pi, 0 < v0 < v1",
            },
            ParamInfo {
                name: "v1",
                default: 0.8,
                meaning: "upper polar angle in units of pi, v1 < 1",
            },
        ],
        about: "zone of the unit sphere between polar angles pi v0 and pi v1 (paper section 5.4, eq. 38)",
        parametrisation: "p1: azimuth 2 pi p1; p2: polar angle pi (v0 + (v1 - v0) p2)",
        embedding: "(sin th cos ph, sin th sin ph, cos th) in R^3",
        boundary: "p1 wraps, p2 reflects (reparametrised)",
        depends: &[1],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        SphereZone::new(v[0], v[1])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "sphere-zone:v0={},v1={}", self.v0(), self.v1())
    }
}

impl Metric<2> for SphereZone {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let s = self.polar(u[1]).sin();
        let dv = PI * (self.v1 - self.v0);
        SMatrix::<f64, 2, 2>::new(TAU * TAU * s * s, 0.0, 0.0, dv * dv)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap, Boundary::Reflect]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("sphere-zone(v0={}, v1={})", self.v0, self.v1)
    }
    /// A direction (normalised coordinates) that is feasible for the
    /// default parameters, so a curve can be drawn without choosing one.
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

impl Embedding<2, 3> for SphereZone {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        let phi = u[0] * TAU;
        let th = u[1] * (PI * (self.v1 - self.v0)) + k::<T>(PI * self.v0);
        SVector::from([th.sin() * phi.cos(), th.sin() * phi.sin(), th.cos()])
    }
}
