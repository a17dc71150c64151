//! The numerical engine of ldcurves: adaptive Runge-Kutta with dense output
//! and events, scalar and vector root finding, quadrature, and shooting for
//! boundary value problems.
//!
//! The fairness reparametrisation (paper eqs. 28, 37, 39; docs/MATH.md section 4)
//! is a boundary value problem `h' = F(h; q)`, `h(0) = 0`, `h(1) = 1`, solved
//! by shooting on `q`; its inverse `w(h) = int dw/dh dh` is a quadrature with
//! possibly singular end points. This crate supplies both, generic and
//! self-contained.
//!
//! # API at a glance (stable names)
//!
//! * Systems: [`System`] (`rhs(t, y, &mut dy)`, optional `jacobian`),
//!   implemented by closures `Fn(T, &SVector<T, N>, &mut SVector<T, N>)`;
//!   scalars implement [`Real`] (`f64`, `f32`).
//! * IVPs: [`Method`] (`Dopri5`, `Dop853`), [`Options`] (`Default`,
//!   [`Options::tol`], scalar or per-component [`Tol`], `h0`, `h_max`,
//!   `max_steps`, PI `beta`), [`Stats`].
//!   - [`solve`]: end state only, no dense-output work.
//!   - [`solve_grid`]: values on an output grid (dense output).
//!   - [`solve_dense`]: a [`DenseSolution`] you can [`DenseSolution::eval`] anywhere.
//!   - [`Solver`]: `step() -> StopReason { Step, Event(t, i), End }`,
//!     `interpolate(t)` inside the last step, [`Event`]s with [`Crossing`]
//!     filters, terminal or not.
//! * Roots: [`brent`] (one evaluation per iteration), [`expand_bracket`],
//!   [`expand_upper`] (one end fixed), [`newton_safe`], options
//!   [`RootOptions`], result [`Root`].
//! * Quadrature: [`gauss_kronrod`] (adaptive G7K15 with error estimate),
//!   [`tanh_sinh`] (integrable end-point singularities), [`gauss_legendre`]
//!   (nodes and weights of the n-point rule), options
//!   [`QuadOptions`], result [`Integral`].
//! * Shooting: [`shoot_scalar`] (bracketed, Brent) on a [`ScalarProblem`]
//!   (optionally ended early by a [`Stop`] event) with [`ShootOptions`]
//!   (`Default`, validated once); ldc-fair's `Reparam::shoot` solves the
//!   fairness BVP with it.
//! * Errors: one typed [`Error`] enum.
//!
//! # Feature `bvp` (off by default)
//!
//! General boundary value problems, which nothing else in ldcurves uses:
//! `shoot_newton` (vector unknowns), `multiple_shooting` (user node
//! profile), their damped Newton `newton` (optional Broyden updates, faer
//! LU, with `NewtonOptions` and `fd_jacobian`), the fixed-step integrators
//! `rk4`, `fixed_uniform`, `fixed_steps`, `fixed_steps_variational` that
//! compute their Jacobians (`Sensitivity::Ind`: internal numerical
//! differentiation along the nominal step sequence, or
//! `Sensitivity::Variational`), and `faer` as a dependency. Their tests run
//! with `cargo test -p ldc-ode --features bvp`; the peer benchmark
//! (`benches/ode-peers`) turns the feature on.
//!
//! # Example: a fairness-type BVP by shooting
//!
//! Find `q` such that the solution of `h' = q (1 + h^2)`, `h(0) = 0`, has
//! `h(1) = 1` (exact: `q = pi/4`), then read `h` anywhere from the dense output.
//!
//! ```
//! use ldc_ode::{brent, solve, solve_dense, Method, Options, RootOptions};
//! use nalgebra::SVector;
//! let opts = Options::tol(1e-12, 1e-14);
//! let end = |q: f64| {
//!     let f = move |_w: f64, h: &SVector<f64, 1>, dh: &mut SVector<f64, 1>| dh[0] = q * (1.0 + h[0] * h[0]);
//!     solve(Method::Dop853, &f, 0.0, SVector::from([0.0]), 1.0, &opts).map(|s| s.y[0] - 1.0).unwrap_or(f64::NAN)
//! };
//! let q = brent(end, 0.5, 1.0, &RootOptions::xtol(1e-14)).unwrap().x;
//! assert!((q - std::f64::consts::FRAC_PI_4).abs() < 1e-11);
//! let f = move |_w: f64, h: &SVector<f64, 1>, dh: &mut SVector<f64, 1>| dh[0] = q * (1.0 + h[0] * h[0]);
//! let sol = solve_dense(Method::Dop853, &f, 0.0, SVector::from([0.0]), 1.0, &opts).unwrap();
//! assert!((sol.eval(0.5).unwrap()[0] - (q * 0.5).tan()).abs() < 1e-11);
//! ```
#![warn(missing_docs)]
// `!(x > 0)` is used on purpose throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(feature = "bvp")]
mod bvp;
mod dop853_coeffs;
mod error;
#[cfg(feature = "bvp")]
mod fixed;
mod options;
mod quad;
mod real;
mod rk;
mod roots;
mod system;
mod tableau;

#[cfg(feature = "bvp")]
pub use bvp::{
    multiple_shooting, shoot_newton, MultiProblem, MultiShot, Sensitivity, VectorProblem,
    VectorShot,
};
pub use error::{Error, Result};
#[cfg(feature = "bvp")]
pub use fixed::{
    fixed_steps, fixed_steps_variational, fixed_uniform, numeric_jacobian, rk4, FixedMethod,
};
pub use options::{Options, Tol};
pub use quad::{gauss_kronrod, gauss_legendre, tanh_sinh, Integral, QuadOptions};
pub use real::Real;
pub use rk::{
    solve, solve_dense, solve_grid, Crossing, DenseSolution, Event, EventFn, Method, Solution,
    Solver, Stats, StopReason,
};
pub use roots::{
    brent, brent_with_values, expand_bracket, expand_upper, newton_safe, Bracket, Root, RootOptions,
};
pub use system::System;
#[cfg(feature = "bvp")]
mod newton;
mod shoot;
#[cfg(feature = "bvp")]
pub use newton::{fd_jacobian, newton, NewtonOptions, NewtonResult};
pub use shoot::{shoot_scalar, ScalarProblem, ScalarShot, ShootOptions, Stop};
