//! Time-fair transport: the Knothe-Rosenblatt map of the unit box that
//! pushes Lebesgue measure to a density (docs/MATH.md section 7.1), exact
//! for any metric and any boundary rule.
//!
//! # What it is
//!
//! Let `rho = mu / V` on `[0,1]^D`, `mu = sqrt(det g)` of a metric (see
//! [`VolumeDensity`]) or any non-negative density (a closure
//! `Fn(&[f64]) -> f64`, a [`Density`], or a [`DensityGrid`]). With the axes
//! in a chosen order, the map `u = T(y)` is triangular: `u_1` inverts the
//! CDF of the first marginal of `rho`, `u_2` the CDF of the second given
//! `u_1`, and so on,
//!
//! ```text
//! T_j(y_j | u_<j) = F_j^{-1}(y_j | u_<j),
//! F_j(t | u_<j) = int_0^t rho_j(u_<j, s) ds / rho_{j-1}(u_<j),
//! rho_j(u_1..u_j) = int rho du_{j+1}..du_D,
//! ```
//!
//! so `rho(T(y)) det DT(y) = 1`. `T` maps the box onto itself and fixes every
//! face (walls stay walls, periodic seams stay seams). A unit-cube curve
//! `y(t)` at unit speed spends time `int_R rho` in a region `R` in the limit,
//! whatever the metric; the Riemannian speed `|DT(y) y'(t)|_g` varies
//! instead ([`Transport::speed_profile`]).
//!
//! # How
//!
//! Axes the density does not depend on come first: their maps are the
//! identity. On the others, the density is replaced by its tensor piecewise
//! polynomial interpolant `rho~` (degree `p` per axis on each cell of a
//! regular grid, Chebyshev-Lobatto nodes, so `rho~` is continuous); the
//! marginals and cumulative integrals of `rho~` are computed exactly from
//! its Chebyshev coefficients (the `table` module), so the tables of
//! every level are consistent and `T` is the exact Knothe-Rosenblatt map of
//! `rho~`: `rho~(T(y)) det DT(y) = 1` holds to rounding, and the error
//! against `rho` is the interpolation error `max |rho~ - rho| / mean rho`,
//! measured at build on check points and refined (doubling the cells) until
//! it is below `tol` ([`Transport::accuracy`]). Each conditional CDF is
//! inverted by Newton's method with its exact derivative (the conditional
//! density of `rho~`) safeguarded by bisection. Degree 1 interpolates
//! monotonically (piecewise linear, never negative: for densities with
//! zeros); a [`DensityGrid`] is degree 0, exact.
//!
//! ```
//! use ldc_fair::transport::{Transport, TransportOptions};
//! use nalgebra::SVector;
//! // rho(u) proportional to 1 + u1 u2 on the unit square.
//! let t = Transport::<2>::build(&|u: &[f64]| 1.0 + u[0] * u[1], &TransportOptions::default())
//!     .unwrap();
//! let y = SVector::from([0.3, 0.8]);
//! let u = t.map(&y).unwrap();
//! let rho = (1.0 + u[0] * u[1]) / 1.25;
//! assert!((rho * t.det_jacobian(&y).unwrap() - 1.0).abs() < 1e-9);
//! assert!((t.inverse(&u).unwrap() - y).norm() < 1e-12);
//! ```

mod build;
mod error;
mod grid;
mod poly;
mod speed;
mod table;
mod tt;
mod walk;

pub(crate) use build::detect_dependence;
pub use error::{GridError, TransportError, MAX_DEGREE, MAX_TRANSPORT_AXES};
pub use grid::{DensityGrid, CENTRE_TOL};
pub use speed::{SpeedOptions, SpeedProfile, MAP_BLOCK};
pub use tt::{TtOptions, TtReport, MAX_TT_AXES};
pub use walk::Walker;

use crate::FairError;
use ldc_core::{Budget, Par};
use ldc_metric::Metric;
use nalgebra::{SMatrix, SVector};
use table::{Level, Tables};
use tt::{TtTables, TtWalker};

/// A non-negative density on `[0,1]^D` (need not integrate to 1).
///
/// Closures `Fn(&[f64]) -> f64` are densities; [`VolumeDensity`] makes one
/// of a metric.
pub trait Density<const D: usize>: Sync {
    /// The density at `u in [0,1]^D` (finite, `>= 0`).
    fn density(&self, u: &SVector<f64, D>) -> f64;
}

impl<F, const D: usize> Density<D> for F
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    fn density(&self, u: &SVector<f64, D>) -> f64 {
        self(u.as_slice())
    }
}

/// The Riemannian volume density `mu = sqrt(det g)` of a metric (paper
/// eq. 26) as a [`Density`]: its transport is time-fair for the metric.
#[derive(Debug, Clone, Copy)]
pub struct VolumeDensity<'a, M>(pub &'a M);

impl<M: Metric<D> + Sync, const D: usize> Density<D> for VolumeDensity<'_, M> {
    fn density(&self, u: &SVector<f64, D>) -> f64 {
        self.0.volume_density(u)
    }
}

/// Which tables a transport uses (docs/MATH.md sections 7.1, 7.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TransportRoute {
    /// Full tables for up to [`MAX_TRANSPORT_AXES`] dependent axes, the
    /// tensor train beyond (up to [`MAX_TT_AXES`]).
    #[default]
    Auto,
    /// Full tables only.
    Tables,
    /// The tensor train (also for few axes, to compare the two).
    TensorTrain,
}

/// Options of [`Transport::build`].
#[derive(Debug, Clone)]
pub struct TransportOptions {
    /// Cells per dependent axis of the first table tried (default 8).
    pub grid: usize,
    /// Largest cells per axis tried when refining for `tol` (default 64).
    pub max_grid: usize,
    /// Polynomial degree per cell and axis, `0..=MAX_DEGREE` (default 6);
    /// 1 is monotone (never negative), 0 is piecewise constant.
    pub degree: usize,
    /// Accuracy wanted: `max |rho~ - rho| / mean rho` at the check points
    /// (default 1e-9).
    pub tol: f64,
    /// The axis order (a permutation of `0..D`; default `0, 1, ..`). Axes
    /// the density does not depend on are taken first whatever the order.
    pub order: Option<Vec<usize>>,
    /// The axes the density depends on (default: detected by sampling; a
    /// missed dependence shows in the accuracy check).
    pub depends: Option<Vec<usize>>,
    /// Largest number of table entries (default 4e7, about 320 MB).
    pub max_entries: usize,
    /// Time, work (one unit per density evaluation) and cancellation.
    pub budget: Budget,
    /// Threads for the density evaluations (results do not depend on it).
    pub par: Par,
    /// Full tables or tensor train (default: by the number of axes).
    pub route: TransportRoute,
    /// Options of the tensor-train route (its own accuracy target, grid
    /// and ranks; `degree` is shared).
    pub tt: TtOptions,
}

impl Default for TransportOptions {
    fn default() -> Self {
        TransportOptions {
            grid: 8,
            max_grid: 64,
            degree: 6,
            tol: 1e-9,
            order: None,
            depends: None,
            max_entries: 40_000_000,
            budget: Budget::default(),
            par: Par::Seq,
            route: TransportRoute::Auto,
            tt: TtOptions::default(),
        }
    }
}

/// The Knothe-Rosenblatt map `T` of `[0,1]^D` for a density (docs/MATH.md
/// section 7.1). See the [module docs](self).
#[derive(Debug, Clone)]
pub struct Transport<const D: usize> {
    route: Route,
    mass: f64,
    accuracy: f64,
    checks: usize,
}

fn check_box<const D: usize>(x: &SVector<f64, D>) -> Result<(), FairError> {
    for (axis, &v) in x.iter().enumerate() {
        if !(0.0..=1.0).contains(&v) {
            return Err(TransportError::Point {
                point: x.iter().copied().collect(),
                axis,
            }
            .into());
        }
    }
    Ok(())
}

impl<const D: usize> Transport<D> {
    /// Build the tables for `density` (refining the grid until the
    /// interpolant is within `opts.tol` of the density, see
    /// [`TransportOptions`]).
    pub fn build(density: &impl Density<D>, opts: &TransportOptions) -> Result<Self, FairError> {
        Self::build_dyn(density, opts)
    }

    /// [`Transport::build`] with the density behind a pointer: the tables'
    /// construction is compiled once per dimension, not once per density
    /// type (a virtual call per density value is nothing beside the
    /// interpolation around it).
    fn build_dyn(density: &dyn Density<D>, opts: &TransportOptions) -> Result<Self, FairError> {
        let axes = build::plan(density, opts)?;
        let meter = opts.budget.start();
        let mut used = 0u64;
        let tt = match opts.route {
            TransportRoute::Auto => axes.len() > MAX_TRANSPORT_AXES,
            TransportRoute::Tables => false,
            TransportRoute::TensorTrain => !axes.is_empty(),
        };
        if tt {
            let (tables, mass) = build::tensor_train(density, &axes, opts, &meter, &mut used)?;
            let accuracy = tables.report.max_error;
            let checks = tables.report.checks;
            return Ok(Transport {
                route: Route::Tt(tables),
                mass,
                accuracy,
                checks,
            });
        }
        let mut n = opts.grid;
        let mut last = None;
        while n <= opts.max_grid {
            let ns = vec![n; axes.len()];
            let (tables, mass) = build::tables_at(density, &axes, &ns, opts, &meter, &mut used)?;
            let (acc, checks, negative) =
                build::accuracy(density, &tables, &axes, mass, &meter, &mut used)?;
            if acc <= opts.tol && negative.is_none() {
                return Ok(Transport {
                    route: Route::Tables(tables),
                    mass,
                    accuracy: acc,
                    checks,
                });
            }
            last = Some((acc, checks, negative, n));
            if axes.is_empty() {
                break;
            }
            n *= 2;
        }
        match last {
            Some((_, _, Some((point, value, exact)), _)) => Err(TransportError::NotPositive {
                degree: opts.degree,
                point,
                value,
                exact,
            }
            .into()),
            Some((reached, checks, None, cells)) => Err(TransportError::Accuracy {
                reached,
                tol: opts.tol,
                cells,
                degree: opts.degree,
                checks,
            }
            .into()),
            None => Err(TransportError::Option {
                what: "grid",
                value: opts.grid.to_string(),
                valid: "at most max_grid".into(),
            }
            .into()),
        }
    }

    /// The transport of a metric's volume density `sqrt(det g)`: time-fair
    /// for the metric.
    pub fn from_metric<M: Metric<D> + Sync>(
        metric: &M,
        opts: &TransportOptions,
    ) -> Result<Self, FairError> {
        Self::build(&VolumeDensity(metric), opts)
    }

    /// The exact transport of a piecewise-constant density: the marginals
    /// are piecewise linear, the CDFs exact (no interpolation error).
    pub fn from_grid(grid: &DensityGrid, opts: &TransportOptions) -> Result<Self, FairError> {
        if grid.dim() != D {
            return Err(TransportError::Dimension {
                got: grid.dim(),
                expected: D,
            }
            .into());
        }
        let axes: Vec<usize> = match &opts.order {
            Some(o) => {
                let probe = TransportOptions {
                    order: Some(o.clone()),
                    depends: Some((0..D).collect()),
                    ..TransportOptions::default()
                };
                build::plan::<D>(&|_: &[f64]| 1.0, &probe)?
            }
            None => (0..D).collect(),
        };
        // Axes with one cell are constant: identity maps.
        let axes: Vec<usize> = axes.into_iter().filter(|&a| grid.shape()[a] > 1).collect();
        if axes.len() > MAX_TRANSPORT_AXES {
            return Err(TransportError::TooManyAxes {
                depends: axes,
                max: MAX_TRANSPORT_AXES,
            }
            .into());
        }
        let (tables, mass) = grid.tables(&axes);
        Ok(Transport {
            route: Route::Tables(tables),
            mass,
            accuracy: 0.0,
            checks: 0,
        })
    }

    /// `V = int mu` (the mass of the interpolated density).
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// `max |rho~ - rho| / mean rho` at the check points of the build
    /// (0 for a [`DensityGrid`], which is exact).
    pub fn accuracy(&self) -> f64 {
        self.accuracy
    }

    /// Number of check points behind [`Transport::accuracy`].
    pub fn checks(&self) -> usize {
        self.checks
    }

    /// The axes the map acts on, in transport order (the others are the
    /// identity).
    pub fn axes(&self) -> Vec<usize> {
        self.route.levels().iter().map(|l| l.axis).collect()
    }

    /// Cells per axis of the tables, in transport order.
    pub fn cells(&self) -> Vec<usize> {
        self.route.levels().iter().map(|l| l.n).collect()
    }

    /// Numbers held by the tables.
    pub fn table_entries(&self) -> usize {
        match &self.route {
            Route::Tables(t) => t.entries(),
            Route::Tt(t) => t.entries(),
        }
    }

    /// What the tensor-train route reached (ranks, the error at held-back
    /// points and the share error it implies); `None` for full tables.
    pub fn tt_report(&self) -> Option<&TtReport> {
        match &self.route {
            Route::Tables(_) => None,
            Route::Tt(t) => Some(&t.report),
        }
    }

    /// `tables` or `tensor-train`.
    pub fn route_name(&self) -> &'static str {
        match &self.route {
            Route::Tables(_) => "tables",
            Route::Tt(_) => "tensor-train",
        }
    }

    /// An evaluator that reuses each inversion as the start of the next
    /// (for points along a curve).
    pub fn walker(&self) -> TransportWalker<'_, D> {
        TransportWalker {
            walker: match &self.route {
                Route::Tables(t) => RouteWalker::Tables(Walker::new(t)),
                Route::Tt(t) => RouteWalker::Tt(TtWalker::new(t)),
            },
            axes: self.axes(),
            y: Vec::new(),
            z: Vec::new(),
        }
    }

    /// `u = T(y)`.
    pub fn map(&self, y: &SVector<f64, D>) -> Result<SVector<f64, D>, FairError> {
        check_box(y)?;
        Ok(self.walker().map(y))
    }

    /// `y = T^{-1}(u)`: the forward conditional CDFs.
    pub fn inverse(&self, u: &SVector<f64, D>) -> Result<SVector<f64, D>, FairError> {
        check_box(u)?;
        let z: Vec<f64> = self.axes().iter().map(|&a| u[a]).collect();
        let y = self.route.cdfs(&z);
        let mut out = *u;
        for (&a, v) in self.axes().iter().zip(y) {
            out[a] = v;
        }
        Ok(out)
    }

    /// The interpolated density `rho~` (mass 1) at `u`.
    pub fn density(&self, u: &SVector<f64, D>) -> Result<f64, FairError> {
        check_box(u)?;
        let z: Vec<f64> = self.axes().iter().map(|&a| u[a]).collect();
        Ok(self.route.density(&z))
    }

    /// `DT(y)`, from the conditional densities (diagonal) and the
    /// derivatives of the tables in the earlier coordinates.
    pub fn jacobian(&self, y: &SVector<f64, D>) -> Result<SMatrix<f64, D, D>, FairError> {
        let u = self.map(y)?;
        Ok(self.jacobian_at(y, &u))
    }

    /// `DT(y)` when `u = T(y)` is known.
    pub(crate) fn jacobian_at(
        &self,
        y: &SVector<f64, D>,
        u: &SVector<f64, D>,
    ) -> SMatrix<f64, D, D> {
        let axes = self.axes();
        let z: Vec<f64> = axes.iter().map(|&a| u[a]).collect();
        let yl: Vec<f64> = axes.iter().map(|&a| y[a]).collect();
        let jl = self.route.jacobian(&z, &yl);
        let mut j = SMatrix::<f64, D, D>::identity();
        for (l, &a) in axes.iter().enumerate() {
            j[(a, a)] = 0.0;
            for (i, &b) in axes.iter().enumerate() {
                j[(a, b)] = jl[l][i];
            }
        }
        j
    }

    /// `det DT(y) = 1 / rho~(T(y))`, from the conditional densities.
    pub fn det_jacobian(&self, y: &SVector<f64, D>) -> Result<f64, FairError> {
        let u = self.map(y)?;
        let axes = self.axes();
        let z: Vec<f64> = axes.iter().map(|&a| u[a]).collect();
        let yl: Vec<f64> = axes.iter().map(|&a| y[a]).collect();
        let jl = self.route.jacobian(&z, &yl);
        Ok((0..axes.len()).map(|l| jl[l][l]).product())
    }
}

/// [`Walker`] in the coordinates of the box: `u = T(y)` for successive
/// nearby points `y`, each inversion starting from the previous one.
#[derive(Debug, Clone)]
pub struct TransportWalker<'a, const D: usize> {
    walker: RouteWalker<'a>,
    axes: Vec<usize>,
    /// Scratch: the dependent coordinates of the points being walked, and
    /// their level coordinates.
    y: Vec<f64>,
    z: Vec<f64>,
}

impl<const D: usize> TransportWalker<'_, D> {
    /// `u = T(y)` for `y in [0,1]^D` (coordinates are clamped to the box).
    pub fn map(&mut self, y: &SVector<f64, D>) -> SVector<f64, D> {
        let mut u = [*y];
        self.map_block(&[], &mut u);
        u[0]
    }

    /// [`map`](Self::map) for the `replay` points (results dropped), then
    /// for `out` in place. Only the dependent coordinates are gathered and
    /// scattered here, per `D`; the walk itself runs in
    /// [`speed::map_levels_block`], which is not generic, so its SIMD code
    /// is compiled once rather than once per dimension.
    pub(crate) fn map_block(&mut self, replay: &[SVector<f64, D>], out: &mut [SVector<f64, D>]) {
        if self.axes.is_empty() {
            return;
        }
        self.walk(replay);
        self.walk(out);
        let m = self.axes.len();
        for (u, z) in out.iter_mut().zip(self.z.chunks_exact(m)) {
            for (&zl, &a) in z.iter().zip(&self.axes) {
                u[a] = zl;
            }
        }
    }

    /// The dependent coordinates of `ys` (clamped to `[0, 1]`) into `self.y`
    /// and their level coordinates into `self.z`, walking on from the last
    /// point.
    fn walk(&mut self, ys: &[SVector<f64, D>]) {
        let axes = &self.axes;
        self.y.clear();
        self.y.extend(
            ys.iter()
                .flat_map(|y| axes.iter().map(move |&a| y[a].clamp(0.0, 1.0))),
        );
        self.z.resize(self.y.len(), 0.0);
        speed::map_levels_block(&mut self.walker, axes.len(), &self.y, &mut self.z);
    }

    /// Forget the previous point.
    pub fn reset(&mut self) {
        match &mut self.walker {
            RouteWalker::Tables(w) => w.reset(),
            RouteWalker::Tt(w) => w.reset(),
        }
    }
}

/// The tables behind a transport: full level tables or a tensor train.
#[derive(Debug, Clone)]
enum Route {
    Tables(Tables),
    Tt(TtTables),
}

impl Route {
    fn levels(&self) -> &[Level] {
        match self {
            Route::Tables(t) => &t.levels,
            Route::Tt(t) => &t.levels,
        }
    }
    fn cdfs(&self, z: &[f64]) -> Vec<f64> {
        match self {
            Route::Tables(t) => t.cdfs(z),
            Route::Tt(t) => t.cdfs(z),
        }
    }
    fn density(&self, z: &[f64]) -> f64 {
        match self {
            Route::Tables(t) => t.density(z),
            Route::Tt(t) => t.density(z),
        }
    }
    fn jacobian(&self, z: &[f64], y: &[f64]) -> Vec<Vec<f64>> {
        match self {
            Route::Tables(t) => t.jacobian(z, y),
            Route::Tt(t) => t.jacobian(z, y),
        }
    }
}

/// The walker of a [`Route`].
#[derive(Debug, Clone)]
enum RouteWalker<'a> {
    Tables(Walker<'a>),
    Tt(TtWalker<'a>),
}

impl RouteWalker<'_> {
    /// Level coordinates `z` from CDF values `y`.
    #[inline(always)]
    fn map_levels(&mut self, y: &[f64], z: &mut [f64]) {
        match self {
            RouteWalker::Tables(w) => w.map_levels(y, z),
            RouteWalker::Tt(w) => w.map_levels(y, z),
        }
    }
}
