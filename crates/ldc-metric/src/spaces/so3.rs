//! Rotations: a zone of SO(3) in ZYZ Euler angles (docs/MATH.md section 5.3).

use super::{k, param, TAU};
use crate::embed::{Embedding, Real};
use crate::metric::{Dependence, Metric};
use crate::spec::{BuiltIn, ParamInfo, SpaceInfo};
use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;
use std::fmt;

// ---------------------------------------------------------------- SO(3) zone

/// Rotations with ZYZ Euler angles `(alpha, beta, gamma)` and the tilt
/// `beta` in a zone `[b0, b1]` inside `(0, pi)` (docs/MATH.md section 5.3).
///
/// Normalised: `alpha = 2 pi p1` (wraps), `beta = b0 + (b1 - b0) p2`
/// (reparametrised, reflects), `gamma = 2 pi p3` (wraps). The bi-invariant
/// metric `ds^2 = dal^2 + dbe^2 + dga^2 + 2 cos(be) dal dga` (Haar volume
/// `sin be`), scaled to normalised coordinates. The embedding is the
/// rotation matrix `Rz(al) Ry(be) Rz(ga)`, row-major in `R^9`; its induced
/// metric is exactly twice this one (`|dR|_F^2 = 2 |omega|^2`), which
/// changes neither Q's constancy nor any length fraction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct So3Zone {
    b0: f64,
    b1: f64,
}

impl So3Zone {
    /// A zone with `0 < b0 < b1 < pi` (radians).
    pub fn new(b0: f64, b1: f64) -> Result<Self, MetricError> {
        param(
            "so3-zone",
            "b0",
            b0,
            b0 > 0.0 && b0 < PI,
            "b0 must satisfy 0 < b0 < b1 < pi (radians)",
        )?;
        param(
            "so3-zone",
            "b1",
            b1,
            b1 > b0 && b1 < PI,
            &format!("b1 must satisfy b0 = {b0} < b1 < pi (radians)"),
        )?;
        Ok(So3Zone { b0, b1 })
    }
    /// Lower tilt bound (radians).
    pub fn b0(&self) -> f64 {
        self.b0
    }
    /// Upper tilt bound (radians).
    pub fn b1(&self) -> f64 {
        self.b1
    }
    /// Tilt (radians) at normalised `p2`.
    pub fn tilt(&self, p2: f64) -> f64 {
        self.b0 + (self.b1 - self.b0) * p2
    }
}

impl Default for So3Zone {
    fn default() -> Self {
        So3Zone { b0: 0.3, b1: 2.8 }
    }
}

impl BuiltIn for So3Zone {
    const INFO: SpaceInfo = SpaceInfo {
        name: "so3-zone",
        dim: "3",
        params: &[
            ParamInfo {
                name: "b0",
                default: 0.3,
                meaning: "lower tilt (radians), 0 < b0 < b1",
            },
            ParamInfo {
                name: "b1",
                default: 2.8,
                meaning: "upper tilt (radians), b1 < pi",
            },
        ],
        about: "rotations, ZYZ Euler angles, tilt in a zone; bi-invariant metric, Haar volume (docs/MATH.md section 5.3)",
        parametrisation: "p1: alpha = 2 pi p1; p2: beta = b0 + (b1 - b0) p2; p3: gamma = 2 pi p3",
        embedding: "the rotation matrix Rz(alpha) Ry(beta) Rz(gamma), row-major in R^9",
        boundary: "p1, p3 wrap; p2 reflects (reparametrised; its cross term is between the two periodic axes only)",
        depends: &[1],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        So3Zone::new(v[0], v[1])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "so3-zone:b0={},b1={}", self.b0(), self.b1())
    }
}

impl Metric<3> for So3Zone {
    fn tensor(&self, u: &SVector<f64, 3>) -> SMatrix<f64, 3, 3> {
        let c = self.tilt(u[1]).cos();
        let db = self.b1 - self.b0;
        SMatrix::<f64, 3, 3>::new(
            TAU * TAU,
            0.0,
            TAU * TAU * c,
            0.0,
            db * db,
            0.0,
            TAU * TAU * c,
            0.0,
            TAU * TAU,
        )
    }
    fn boundaries(&self) -> [Boundary; 3] {
        [Boundary::Wrap, Boundary::Reflect, Boundary::Wrap]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("so3-zone(b0={}, b1={})", self.b0, self.b1)
    }
    /// A direction (normalised coordinates) that is feasible for the
    /// default parameters, so a curve can be drawn without choosing one.
    fn default_direction(&self) -> SVector<f64, 3> {
        // (1, 1/phi_2, 1/phi_2^2), phi_2 the plastic number (docs/MATH.md sections 1.7 and 5.3).
        let phi2 = 1.324_717_957_244_746_f64;
        SVector::from([1.0, 1.0 / phi2, 1.0 / (phi2 * phi2)])
    }
}

impl Embedding<3, 9> for So3Zone {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 3>) -> SVector<T, 9> {
        let al = u[0] * TAU;
        let be = u[1] * (self.b1 - self.b0) + k::<T>(self.b0);
        let ga = u[2] * TAU;
        let (sa, ca) = (al.sin(), al.cos());
        let (sb, cb) = (be.sin(), be.cos());
        let (sg, cg) = (ga.sin(), ga.cos());
        SVector::from([
            ca * cb * cg - sa * sg,
            -(ca * cb * sg) - sa * cg,
            ca * sb,
            sa * cb * cg + ca * sg,
            -(sa * cb * sg) + ca * cg,
            sa * sb,
            -(sb * cg),
            sb * sg,
            cb,
        ])
    }
}
