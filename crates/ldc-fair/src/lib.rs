//! # ldc-fair: making a curve fair on a Riemannian space
//!
//! A unit-cube curve mapped into a space covers it *fairly* (length in any
//! region proportional to its volume) iff the fairness quantity
//! `Q = sqrt(a^T g a) / (sqrt(det g) |a_1 ... a_d|)` (paper eqs. 23, 27) is
//! constant. For metrics that depend on one coordinate `u_k`, the
//! reparametrisation `u_k = h(w)` with `h(0) = 0, h(1) = 1` that makes it
//! constant solves a quadratic for `h'` (docs/MATH.md section 4, Algorithm 1):
//! [`Reparam::solve`] finds `q` by quadrature of the inverse map, and
//! [`Reparam::shoot`] by shooting the ODE (the paper's way); they agree to
//! about 1e-13. Directions that are too steep along `u_k` have no solution:
//! [`feasibility`] says so and gives the largest feasible ratio.
//!
//!
//! [`measure`] checks the result for any metric: the volume share of a
//! region against the length fraction of a curve in it.
//!
//! ```
//! use ldc_fair::{Reparam, SolveOptions};
//! use ldc_metric::Torus;
//! use nalgebra::SVector;
//! let a = SVector::from([1.0, (5.0_f64.sqrt() - 1.0) / 2.0]);
//! let r = Reparam::solve(&Torus::default(), &a, &SolveOptions::default()).unwrap();
//! assert!((r.q() - 0.2762017631668548).abs() < 1e-12);
//! assert!((r.h(0.25) - 0.23896911401312268).abs() < 1e-12);
//! assert!(r.residual() < 1e-9);
//! ```
#![warn(missing_docs)]

mod arclength;
mod cheb;
mod error;
pub mod measure;
mod q;
mod solve;
pub mod spectral;
pub mod transport;

pub use arclength::FoldedArc;
pub use error::FairError;
pub use q::{check_direction, q_at, q_of_tensor, q_stats, QStats};
pub use solve::{feasibility, Feasibility, Reparam, Shot, SolveOptions};
pub use spectral::{Spectral, SpectralError, SpectralOptions};
pub use transport::{
    Density, DensityGrid, SpeedOptions, SpeedProfile, Transport, TransportError, TransportOptions,
    TransportRoute, TtOptions, TtReport, VolumeDensity,
};

#[cfg(test)]
mod tests;
