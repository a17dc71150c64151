//! Embeddings `f: [0,1]^D -> R^M` and the metric they induce, `g = J^T J`,
//! with the Jacobian from forward-mode automatic differentiation
//! (`num-dual`: exact derivatives up to rounding, no step size to tune).

use crate::metric::{Dependence, Metric};
use ldc_core::Boundary;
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

/// The metric induced by an embedding into `R^M`, `g = J^T J`, on a
/// parameter box with the given boundary rules.
///
/// The dependence is [`Dependence::Several`] unless declared with
/// [`Induced::with_dependence`] (it is checked where it matters, see
/// [`crate::metric::check_dependence`]).
///
/// ```
/// use ldc_metric::{Boundary, Dependence, Embedding, Induced, Metric, Real};
/// use nalgebra::SVector;
/// // A cylinder of radius 2 and height 3: flat, so its metric is constant.
/// struct Cylinder;
/// impl Embedding<2, 3> for Cylinder {
///     fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
///         let th = u[0] * (2.0 * std::f64::consts::PI);
///         SVector::from([th.cos() * 2.0, th.sin() * 2.0, u[1] * 3.0])
///     }
/// }
/// let m = Induced::<_, 2, 3>::new(Cylinder, [Boundary::Wrap, Boundary::Reflect], "cylinder")
///     .with_dependence(Dependence::Constant);
/// let g = m.tensor(&SVector::from([0.3, 0.7]));
/// assert!((g[(0, 0)] - 16.0 * std::f64::consts::PI.powi(2)).abs() < 1e-12);
/// assert!((g[(1, 1)] - 9.0).abs() < 1e-12);
/// assert!(ldc_metric::metric::check_dependence(&m).is_ok());
/// ```
#[derive(Debug, Clone)]
pub struct Induced<E, const D: usize, const M: usize> {
    embedding: E,
    boundaries: [Boundary; D],
    name: String,
    dependence: Dependence,
}

impl<E, const D: usize, const M: usize> Induced<E, D, M> {
    /// Wrap an embedding with the boundary rule of each axis; `name` is
    /// used in messages.
    pub fn new(embedding: E, boundaries: [Boundary; D], name: impl Into<String>) -> Self {
        Induced {
            embedding,
            boundaries,
            name: name.into(),
            dependence: Dependence::Several,
        }
    }

    /// Declare which coordinates the induced metric depends on.
    pub fn with_dependence(mut self, dependence: Dependence) -> Self {
        self.dependence = dependence;
        self
    }

    /// The embedding.
    pub fn embedding(&self) -> &E {
        &self.embedding
    }
}

impl<const D: usize, const M: usize, E: Embedding<D, M>> Embedding<D, M> for Induced<E, D, M> {
    fn embed_generic<T: Real>(&self, u: &SVector<T, D>) -> SVector<T, M> {
        self.embedding.embed_generic(u)
    }
}

impl<const D: usize, const M: usize, E: Embedding<D, M>> Metric<D> for Induced<E, D, M> {
    fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        self.embedding.induced_tensor(u)
    }
    fn boundaries(&self) -> [Boundary; D] {
        self.boundaries
    }
    fn dependence(&self) -> Dependence {
        self.dependence
    }
    fn describe(&self) -> String {
        format!("{} (induced by its embedding)", self.name)
    }
}
