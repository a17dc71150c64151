//! Embeddings `f: [0,1]^D -> R^M` and the metric they induce, `g = J^T J`,
//! with the Jacobian from forward-mode automatic differentiation
//! (`num-dual`: exact derivatives up to rounding, no step size to tune).

use crate::metric::{Dependence, Metric, Topology};
use nalgebra::{SMatrix, SVector};
use num_dual::{jacobian, DualNum};

/// A smooth map of the normalised parameter box into `R^M`.
///
/// The map is written once, generically over the scalar, so that the same
/// code gives values (`T = f64`) and exact derivatives (`T` a dual number).
pub trait Embedding<const D: usize, const M: usize> {
    /// The embedded point `f(u)`.
    fn embed_generic<T: Real>(&self, u: &SVector<T, D>) -> SVector<T, M>;

    /// `f(u)` in double precision.
    fn embed(&self, u: &SVector<f64, D>) -> SVector<f64, M> {
        self.embed_generic(u)
    }

    /// The Jacobian `J = df/du` (`M x D`) by forward-mode AD.
    fn jacobian(&self, u: &SVector<f64, D>) -> SMatrix<f64, M, D> {
        let (_, j) = jacobian(|x| self.embed_generic(&x), u);
        j
    }

    /// The induced metric `J^T J` at `u`.
    fn induced_tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let j = self.jacobian(u);
        let g = j.transpose() * j;
        // Symmetrise exactly (J^T J is symmetric up to rounding only).
        (g + g.transpose()) * 0.5
    }
}

/// The scalar an embedding is written over: `f64` or a forward-mode dual number.
pub trait Real: DualNum<Primitive = f64> + Copy + nalgebra::Scalar {}
impl<T: DualNum<Primitive = f64> + Copy + nalgebra::Scalar> Real for T {}

/// Something that knows the topology of its axes (used by [`Induced`]).
pub trait Axes<const D: usize> {
    /// Topology of each normalised axis.
    fn axes(&self) -> [Topology; D];
}

/// The metric induced by an embedding into `R^M`, `g = J^T J`, with the
/// dependence declared by the caller.
#[derive(Debug, Clone)]
pub struct Induced<E, const M: usize> {
    embedding: E,
    name: String,
    dependence: Dependence,
}

impl<E, const M: usize> Induced<E, M> {
    /// Wrap an embedding; `name` is used in messages.
    pub fn new(embedding: E, name: impl Into<String>, dependence: Dependence) -> Self {
        Induced {
            embedding,
            name: name.into(),
            dependence,
        }
    }

    /// The embedding.
    pub fn embedding(&self) -> &E {
        &self.embedding
    }
}

impl<const D: usize, const M: usize, E> Metric<D> for Induced<E, M>
where
    E: Embedding<D, M> + Axes<D>,
{
    fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        self.embedding.induced_tensor(u)
    }
    fn topology(&self) -> [Topology; D] {
        self.embedding.axes()
    }
    fn dependence(&self) -> Dependence {
        self.dependence
    }
    fn describe(&self) -> String {
        format!("{} (induced by its embedding)", self.name)
    }
}
