//! # ldc-metric: Riemannian metrics on normalised parameter boxes
//!
//! A space is the parameter box `[0,1]^D` (every built-in space is
//! normalised so that a direction means the same thing everywhere) with a
//! metric tensor `g(u)`, a boundary rule per axis ([`Boundary`]: wrap for a
//! periodic axis, reflect for an interval), and
//! optionally an embedding `f: [0,1]^D -> R^M` whose induced metric is
//! `J^T J` (paper section 4, eqs. 23-27). The Jacobian comes from
//! forward-mode automatic differentiation (`num-dual`), exact to rounding.
//!
//! ```
//! use ldc_metric::{Embedding, Metric, Space, Torus};
//! use nalgebra::SVector;
//! let t = Torus::new(2.0, 1.0).unwrap();
//! let u = SVector::from([0.1, 0.3]);
//! // Closed-form tensor against J^T J of the embedding.
//! assert!((t.tensor(&u) - t.induced_tensor(&u)).norm() < 1e-10);
//! // Specifications as on the command line.
//! let s: Space = "torus:a=3,b=1".parse().unwrap();
//! assert_eq!(s.to_string(), "torus:a=3,b=1");
//! assert!("torus:a=1,b=2".parse::<Space>().is_err());
//! ```
//!
//! Modules: [`metric`] (the trait and its checks), `embed` (embeddings,
//! `J^T J`), `spaces` (the built-in spaces, among them two whose metrics
//! depend on several coordinates: the three-link arm [`Arm3`] and the
//! periodic [`Terrain`]; and the star-convex annulus [`StarAnnulus`] with
//! its closed-form time-fair map), `spec` (parsing and the
//! catalogue), `rolling` (the cube surface by rolling, paper 5.1).
#![warn(missing_docs)]

pub mod dim;
mod embed;
mod error;
pub mod metric;
mod rolling;
mod spaces;
mod spec;

pub use dim::DimError;
pub use embed::{Embedding, Induced, Real};
pub use error::MetricError;
pub use ldc_core::Boundary;
pub use metric::{
    check_dependence, check_point, check_tensor, ClosedTransport, Dependence, Metric,
};
pub use rolling::{roll, CubeSurface, RolledPoint, Roller};
// every built-in space's type, as `spaces` lists them (adding a space
// does not touch this file)
pub use spaces::*;
pub use spec::{BuiltIn, ParamInfo, Space, SpaceInfo, SpaceVisitor, CATALOGUE, MAX_CUBE_DIM};

#[cfg(test)]
mod tests;
