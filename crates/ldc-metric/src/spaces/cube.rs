//! The unit cube with the Euclidean metric.

use crate::embed::{Embedding, Real};
use crate::metric::{Dependence, Metric};
use crate::spec::{ParamInfo, SpaceInfo};
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};

// ---------------------------------------------------------------- cube

/// The catalogue entry of `cube:d=D` (its dimension is a parameter, so
/// it is no [`crate::spec::BuiltIn`]: the spec module builds it).
pub(crate) const CUBE: SpaceInfo = SpaceInfo {
    name: "cube",
    dim: "d",
    params: &[ParamInfo {
        name: "d",
        default: 2.0,
        meaning: "dimension, integer 1..=16",
    }],
    about: "the unit cube [0,1]^d with the Euclidean metric (paper section 3, Theorem 3)",
    parametrisation: "p_i = x_i",
    embedding: "x_i = p_i (m = d)",
    boundary: "one rule per axis, chosen by the curve's class (A: wrap, B: axis 2 reflects, C: reflect); no reparametrisation",
    depends: &[],
};

/// The unit cube `[0,1]^D` with the Euclidean metric; one boundary rule per
/// axis (the paper's classes A, B, C and their d-dimensional extension).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Euclidean<const D: usize> {
    rules: [Boundary; D],
}

impl<const D: usize> Euclidean<D> {
    /// The cube with the given boundary rule per axis.
    pub fn new(rules: [Boundary; D]) -> Self {
        Euclidean { rules }
    }
}

impl<const D: usize> Metric<D> for Euclidean<D> {
    fn tensor(&self, _u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        SMatrix::identity()
    }
    fn boundaries(&self) -> [Boundary; D] {
        self.rules
    }
    fn dependence(&self) -> Dependence {
        Dependence::Constant
    }
    fn describe(&self) -> String {
        format!("cube(d={D})")
    }
}

impl<const D: usize> Embedding<D, D> for Euclidean<D> {
    fn embed_generic<T: Real>(&self, u: &SVector<T, D>) -> SVector<T, D> {
        *u
    }
}
