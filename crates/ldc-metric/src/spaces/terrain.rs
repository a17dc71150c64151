//! Periodic terrain: the graph of a height function over the unit torus
//! (docs/MATH.md section 7.3).

use super::{golden2, k, param, TAU};
use crate::embed::{Embedding, Real};
use crate::metric::{Dependence, Metric};
use crate::spec::{BuiltIn, ParamInfo, SpaceInfo};
use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::fmt;

/// The surface `z = h(x, y)` over the periodic unit square, with
/// `h = A (sin 2 pi x cos 2 pi y + 0.5 cos 2 pi (x + 2 y))`.
///
/// Its metric is `g = I + grad h grad h^T` (so `sqrt(det g) =
/// sqrt(1 + |grad h|^2)`), it depends on both coordinates, and both axes
/// wrap. The embedding is `(x, y, h(x, y))` in `R^3`. The default amplitude
/// `A = 0.05` gives slopes up to `|grad h| = 0.648` (about 33 degrees; the
/// largest slope is `12.95 A`), a gentle terrain on which a length-fair
/// curve for several coordinates may exist (docs/MATH.md section 7.2),
/// while time-fair transport (section 7.1) works for any amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terrain {
    amp: f64,
}

impl Terrain {
    /// A terrain of amplitude `amp >= 0` (0 is the flat torus).
    pub fn new(amp: f64) -> Result<Self, MetricError> {
        param(
            "terrain",
            "amp",
            amp,
            amp >= 0.0,
            "amplitude amp must be a finite number >= 0",
        )?;
        Ok(Terrain { amp })
    }

    /// The amplitude `A`.
    pub fn amp(&self) -> f64 {
        self.amp
    }

    /// The height `h(x, y)`.
    pub fn height(&self, u: &SVector<f64, 2>) -> f64 {
        self.height_generic(u)
    }

    /// `grad h = (h_x, h_y)` in closed form.
    pub fn gradient(&self, u: &SVector<f64, 2>) -> [f64; 2] {
        let (x, y) = (TAU * u[0], TAU * u[1]);
        let s = TAU * self.amp;
        let w = x + 2.0 * y;
        [
            s * (x.cos() * y.cos() - 0.5 * w.sin()),
            s * (-(x.sin() * y.sin()) - w.sin()),
        ]
    }

    fn height_generic<T: Real>(&self, u: &SVector<T, 2>) -> T {
        let x = u[0] * TAU;
        let y = u[1] * TAU;
        let w = x + y * 2.0;
        (x.sin() * y.cos() + w.cos() * 0.5) * self.amp
    }
}

impl Default for Terrain {
    fn default() -> Self {
        Terrain { amp: 0.05 }
    }
}

impl BuiltIn for Terrain {
    const INFO: SpaceInfo = SpaceInfo {
        name: "terrain",
        dim: "2",
        params: &[ParamInfo {
            name: "amp",
            default: 0.05,
            meaning: "amplitude A >= 0 (largest slope |grad h| = 12.95 A)",
        }],
        about: "periodic terrain z = h(x, y) = A (sin 2 pi x cos 2 pi y + 0.5 cos 2 pi (x + 2 y)) over the unit torus, metric I + grad h grad h^T (docs/MATH.md section 7.3)",
        parametrisation: "p1 = x, p2 = y",
        embedding: "(x, y, h(x, y)) in R^3",
        boundary: "both wrap; the metric depends on p1 and p2, so the one-coordinate reparametrisation does not apply (docs/MATH.md section 7)",
        depends: &[0, 1],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Terrain::new(v[0])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "terrain:amp={}", self.amp())
    }
}

impl Metric<2> for Terrain {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let [hx, hy] = self.gradient(u);
        SMatrix::<f64, 2, 2>::new(1.0 + hx * hx, hx * hy, hx * hy, 1.0 + hy * hy)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap; 2]
    }
    fn dependence(&self) -> Dependence {
        if self.amp == 0.0 {
            Dependence::Constant
        } else {
            Dependence::Several
        }
    }
    fn describe(&self) -> String {
        format!("terrain(amp={})", self.amp)
    }
    /// The golden direction `(1, (sqrt5 - 1)/2)`.
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

impl Embedding<2, 3> for Terrain {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        SVector::from([u[0], u[1], self.height_generic(u) + k::<T>(0.0)])
    }
}
