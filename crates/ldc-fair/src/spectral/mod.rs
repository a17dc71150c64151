//! Length-fair curves for metrics that depend on several coordinates, when a
//! smooth solution exists (docs/MATH.md section 7.2).
//!
//! One coordinate is deformed as a function of all the others,
//! `Phi(y) = y + e_k f(y)` with `f` periodic; with `v = a + (a . grad f) e_k`
//! and `J = 1 + d_k f`, the curve `Phi(y(t))` is length-fair iff
//!
//! ```text
//! R(y) = |v(y)|_{g(Phi(y))} - q mu(Phi(y)) J(y) = 0,     mean(f) = 0,
//! ```
//!
//! unknowns `f` and `q` (this `q` is `|v|_g / (mu J)`; the one-coordinate
//! reparametrisation's `Q` of docs/MATH.md section 4 divides by
//! `|a_1 ... a_D|` as well: [`Spectral::q_section4`]). With `f = f(y_k)` and
//! `g` depending on `u_k` only it is section 4's equation.
//!
//! # Method
//!
//! Pseudo-spectral collocation on an `N^m` grid of the axes the metric
//! depends on (`f` cannot depend on the others), FFT derivatives (rustfft),
//! Newton with the exact linearisation (`problem`): dense LU (faer) up
//! to `dense_limit` unknowns, beyond that GMRES preconditioned by the
//! constant-coefficient operator, diagonal in Fourier space (`linear`).
//! Continuation from the grid mean `gbar` of the metric,
//! `g_s = (1 - s) gbar + s g`: at `s = 0` the solution is `f = 0`,
//! `q = |a|_gbar / sqrt(det gbar)`; steps in `s` double after easy Newton
//! solves and halve after failed ones (`newton`).
//!
//! # A discrete solution is not necessarily a solution
//!
//! Collocation can converge to a "solution" that is an artefact of the grid
//! (the planar 3R arm at `N = 12`). [`Spectral::solve`] accepts a solution
//! only when it holds up: Newton from its interpolant on the grid `2N`
//! converges (continuation there otherwise) to the same `q` (relative
//! `accept_q`), the residual on a 4x finer grid by spectral interpolation is
//! below `accept_residual |a|_g`, the Fourier coefficients beyond the
//! first grid's band are below `accept_tail`, and `J > 0` everywhere.
//! Otherwise a typed error says what failed and points to time-fair
//! transport ([`crate::transport`]), which is exact for any metric.
//! Existence is a KAM-type question (small divisors of the transport
//! operator `c a . grad - q mu d_k` of the linearisation): expect solutions
//! near integrable metrics and for good directions, not in general.

mod error;
mod grid;
mod linear;
mod newton;
mod problem;
mod table;

pub use error::SpectralError;
pub use table::TABLE_TOL;

use crate::q::check_direction;
use crate::transport::detect_dependence;
use crate::FairError;
use grid::Grid;
use ldc_core::{Budget, Meter};
use ldc_fft::Complex64;
use ldc_metric::{Boundary, Metric};
use nalgebra::{SMatrix, SVector};
use newton::{continuation, newton, State};
use problem::Problem;
use std::f64::consts::PI;
use table::Table;

/// Options of [`Spectral::solve`] and [`discrete`].
#[derive(Debug, Clone)]
pub struct SpectralOptions {
    /// Points per axis `N` of the first grid (default 32).
    pub grid: usize,
    /// The deformed axis `k` (default: the last axis the metric depends on).
    pub axis: Option<usize>,
    /// The axes the metric depends on (default: detected by sampling).
    pub depends: Option<Vec<usize>>,
    /// Newton stops when `max |R| < newton_tol |a|_gbar` (default 1e-12).
    pub newton_tol: f64,
    /// Newton iterations per continuation step (default 30).
    pub max_newton: usize,
    /// First continuation step in `s` (default 1: try the metric at once).
    pub first_step: f64,
    /// Smallest continuation step before giving up (default 1/1024).
    pub min_step: f64,
    /// Largest system solved by dense LU (default 1200 unknowns).
    pub dense_limit: usize,
    /// Largest number of unknowns (default 2^20).
    pub max_unknowns: usize,
    /// GMRES restart length (default 60).
    pub gmres_restart: usize,
    /// GMRES iterations per Newton step (default 1000).
    pub gmres_max: usize,
    /// Relative change of `q` from `N` to `2N` accepted (default 1e-9).
    pub accept_q: f64,
    /// Residual on the 4x finer grid accepted, relative to `|a|_gbar`
    /// (default 1e-9).
    pub accept_residual: f64,
    /// Largest Fourier coefficient of `f` at `2N` beyond the band of `N`
    /// accepted (default 1e-9).
    pub accept_tail: f64,
    /// Time and cancellation.
    pub budget: Budget,
}

impl Default for SpectralOptions {
    fn default() -> Self {
        SpectralOptions {
            grid: 32,
            axis: None,
            depends: None,
            newton_tol: 1e-12,
            max_newton: 30,
            first_step: 1.0,
            min_step: 1.0 / 1024.0,
            dense_limit: 1200,
            max_unknowns: 1 << 20,
            gmres_restart: 60,
            gmres_max: 1000,
            accept_q: 1e-9,
            accept_residual: 1e-9,
            accept_tail: 1e-9,
            budget: Budget::default(),
        }
    }
}

/// A solution of the collocation equations on one grid (not yet checked
/// under refinement).
#[derive(Debug, Clone)]
pub struct Discrete<const D: usize> {
    grid: Grid,
    axes: Vec<usize>,
    axis: usize,
    a: SVector<f64, D>,
    f: Vec<f64>,
    /// Fourier coefficients of `f` (computed once).
    coef: Vec<Complex64>,
    /// The terms of the interpolant that matter for evaluation: flat index
    /// and coefficient, those below `1e-17 max |c|` dropped (they change `f`
    /// by less than `1e-17 N^m max |c|`).
    terms: Vec<(usize, Complex64)>,
    q: f64,
    residual: f64,
    steps: usize,
    min_j: f64,
}

impl<const D: usize> Discrete<D> {
    /// `q = |v|_g / (mu J)`.
    pub fn q(&self) -> f64 {
        self.q
    }
    /// Points per axis.
    pub fn grid(&self) -> usize {
        self.grid.n
    }
    /// The axes of the grid (those the metric depends on, and `k`).
    pub fn axes(&self) -> &[usize] {
        &self.axes
    }
    /// The deformed axis `k`.
    pub fn axis(&self) -> usize {
        self.axis
    }
    /// Newton residual `max |R| / |a|_gbar` on the grid at `s = 1`.
    pub fn residual(&self) -> f64 {
        self.residual
    }
    /// Continuation steps taken.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Smallest `J = 1 + d_k f` on the grid.
    pub fn min_j(&self) -> f64 {
        self.min_j
    }
    /// `f` at the grid points (row-major over [`Discrete::axes`]).
    pub fn values(&self) -> &[f64] {
        &self.f
    }

    /// `f(y)` by the trigonometric interpolant (cost: one term per grid
    /// point).
    pub fn f(&self, y: &SVector<f64, D>) -> f64 {
        self.f_grad(y).0
    }

    /// `f(y)` and its gradient `grad f(y)` (zero on the axes off the grid)
    /// by the trigonometric interpolant, differentiated term by term.
    pub fn f_grad(&self, y: &SVector<f64, D>) -> (f64, SVector<f64, D>) {
        let g = &self.grid;
        // e^{2 pi i xi y_j} per grid axis and FFT index.
        let waves: Vec<Vec<Complex64>> = self
            .axes
            .iter()
            .map(|&ax| {
                (0..g.n)
                    .map(|t| Complex64::from_polar(1.0, 2.0 * PI * g.freq(t).0 * y[ax]))
                    .collect()
            })
            .collect();
        let (mut s, mut grad) = (0.0, SVector::<f64, D>::zeros());
        for &(i, ci) in &self.terms {
            let mut e = ci;
            for (j, w) in waves.iter().enumerate() {
                e *= w[g.digit(i, j)];
            }
            s += e.re;
            // d/dy_j of Re(c e^{i th}) = -Im(c e^{i th}) 2 pi xi_j
            for (j, &ax) in self.axes.iter().enumerate() {
                grad[ax] -= e.im * 2.0 * PI * g.freq(g.digit(i, j)).0;
            }
        }
        (s, grad)
    }

    /// `Phi(y) = y + e_k f(y)`, the deformed coordinate wrapped into `[0, 1)`.
    pub fn phi(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        let mut u = *y;
        let x = y[self.axis] + self.f(y);
        u[self.axis] = x - x.floor();
        u
    }

    /// `q` as docs/MATH.md section 4 normalises it: `q / |a_1 ... a_D|`.
    pub fn q_section4(&self) -> f64 {
        self.q / self.a.iter().map(|x| x.abs()).product::<f64>()
    }
}

/// The terms of `f`'s interpolant kept for evaluation (see `Discrete::terms`).
fn terms(g: &Grid, coef: &[Complex64]) -> Vec<(usize, Complex64)> {
    let big = coef.iter().fold(0.0_f64, |m, c| m.max(c.norm()));
    coef.iter()
        .enumerate()
        .filter(|&(i, c)| !g.is_nyquist(i) && c.norm() > 1e-17 * big)
        .map(|(i, &c)| (i, c))
        .collect()
}

/// What the refinement checks of [`Spectral::solve`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Acceptance {
    /// `q` at `N`.
    pub q_coarse: f64,
    /// `q` at `2N`.
    pub q_fine: f64,
    /// `|q_fine - q_coarse| / q_fine`.
    pub q_change: f64,
    /// `max |R| / |a|_gbar` on the check grid.
    pub residual: f64,
    /// Points per axis of the check grid.
    pub check_grid: usize,
    /// Largest Fourier coefficient of `f` at `2N` beyond the band of `N`.
    pub tail: f64,
    /// Smallest `J` on the check grid.
    pub min_j: f64,
}

/// An accepted length-fair deformation (docs/MATH.md section 7.2): the
/// solution on the grid `2N` that held up under refinement.
#[derive(Debug, Clone)]
pub struct Spectral<const D: usize> {
    solution: Discrete<D>,
    acceptance: Acceptance,
    /// `f` and `grad f` tabulated (within [`TABLE_TOL`] of the interpolant),
    /// if a table of at most 2^20 nodes meets it.
    table: Option<Table>,
}

fn option(what: &'static str, value: String, valid: &str) -> FairError {
    FairError::Spectral(SpectralError::Option {
        what,
        value,
        valid: valid.to_string(),
    })
}

/// Grid axes and deformed axis, checked.
fn plan<M: Metric<D> + ?Sized, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    n: usize,
    opts: &SpectralOptions,
) -> Result<(Vec<usize>, usize), FairError> {
    check_direction(a)?;
    if n < 4 {
        return Err(option("grid", n.to_string(), "at least 4 points per axis"));
    }
    if !(opts.min_step > 0.0 && opts.first_step >= opts.min_step && opts.first_step <= 1.0) {
        return Err(option(
            "first_step / min_step",
            format!("{} / {}", opts.first_step, opts.min_step),
            "0 < min_step <= first_step <= 1",
        ));
    }
    let dep: Vec<usize> = match &opts.depends {
        Some(d) => {
            if let Some(&bad) = d.iter().find(|&&i| i >= D) {
                return Err(option("depends", bad.to_string(), "0-based axes below D"));
            }
            d.clone()
        }
        None => {
            let flags =
                detect_dependence(|u: &SVector<f64, D>| metric.tensor(u).iter().copied().collect());
            (0..D).filter(|&i| flags[i]).collect()
        }
    };
    let k = match opts.axis {
        Some(k) if k < D => k,
        Some(k) => return Err(option("axis", k.to_string(), "a 0-based axis below D")),
        None => dep.last().copied().unwrap_or(D - 1),
    };
    let mut axes = dep;
    if !axes.contains(&k) {
        axes.push(k);
    }
    axes.sort_unstable();
    axes.dedup();
    let topo = metric.boundaries();
    if let Some(&axis) = axes.iter().find(|&&i| topo[i] != Boundary::Wrap) {
        return Err(FairError::Spectral(SpectralError::NotPeriodic { axis }));
    }
    let unknowns = n.checked_pow(axes.len() as u32).unwrap_or(usize::MAX);
    if unknowns > opts.max_unknowns {
        return Err(FairError::Spectral(SpectralError::TooLarge {
            unknowns,
            limit: opts.max_unknowns,
        }));
    }
    Ok((axes, k))
}

/// The grid mean of the metric.
fn grid_mean<M: Metric<D> + ?Sized, const D: usize>(
    metric: &M,
    g: &Grid,
    axes: &[usize],
) -> SMatrix<f64, D, D> {
    let mut sum = SMatrix::<f64, D, D>::zeros();
    for i in 0..g.len {
        let mut u = SVector::<f64, D>::zeros();
        for (j, &ax) in axes.iter().enumerate() {
            u[ax] = g.digit(i, j) as f64 / g.n as f64;
        }
        sum += metric.tensor(&u);
    }
    sum / g.len as f64
}

fn problem<'a, M: Metric<D> + ?Sized, const D: usize>(
    metric: &'a M,
    a: &SVector<f64, D>,
    (axes, k): (&[usize], usize),
    g: &Grid,
    meter: &Meter,
) -> Problem<'a, M, D> {
    Problem {
        metric,
        a: *a,
        axes: axes.to_vec(),
        kd: axes.iter().position(|&i| i == k).unwrap_or(0),
        gbar: grid_mean(metric, g, axes),
        meter: meter.clone(),
    }
}

/// Solve the collocation equations on the grid `n` by continuation, with no
/// refinement check (a discrete solution is not necessarily a solution: see
/// [`Spectral::solve`]).
pub fn discrete<M: Metric<D>, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    n: usize,
    opts: &SpectralOptions,
) -> Result<Discrete<D>, FairError> {
    let metric: &dyn Metric<D> = metric;
    discrete_in(metric, a, n, opts, &opts.budget.start())
}

/// [`discrete`] within a started budget.
fn discrete_in<M: Metric<D> + ?Sized, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    n: usize,
    opts: &SpectralOptions,
    meter: &Meter,
) -> Result<Discrete<D>, FairError> {
    let (axes, k) = plan(metric, a, n, opts)?;
    let g = Grid::new(n, axes.len());
    let pb = problem(metric, a, (&axes, k), &g, meter);
    let (st, out, steps) = continuation(&pb, &g, opts, meter)?;
    let coef = g.forward(&st.f);
    Ok(Discrete {
        terms: terms(&g, &coef),
        coef,
        grid: g,
        axes,
        axis: k,
        a: *a,
        f: st.f,
        q: st.q,
        residual: out.residual,
        steps,
        min_j: out.min_j,
    })
}

impl<const D: usize> Spectral<D> {
    /// Solve at `opts.grid` and `2 opts.grid` and accept the finer solution
    /// only if it holds up (see the [module docs](self)).
    pub fn solve<M: Metric<D>>(
        metric: &M,
        a: &SVector<f64, D>,
        opts: &SpectralOptions,
    ) -> Result<Self, FairError> {
        Self::solve_dyn(metric, a, opts)
    }

    /// [`Spectral::solve`] with the metric behind a pointer: the solver is
    /// compiled once per dimension, not once per metric type (a virtual
    /// call per tensor is small beside the collocation's linear algebra).
    fn solve_dyn(
        metric: &dyn Metric<D>,
        a: &SVector<f64, D>,
        opts: &SpectralOptions,
    ) -> Result<Self, FairError> {
        // one budget for both grids and the refinement check
        let meter = opts.budget.start();
        let coarse = discrete_in(metric, a, opts.grid, opts, &meter)?;
        let rejected = |q_fine: f64, residual: f64, tail: f64, min_j: f64, reason: String| {
            FairError::Spectral(SpectralError::Rejected {
                grid: coarse.grid.n,
                dims: coarse.axes.len(),
                q: coarse.q,
                q_fine,
                residual,
                tail,
                min_j,
                reason,
            })
        };
        let (axes, k) = (coarse.axes.clone(), coarse.axis);
        let n2 = 2 * opts.grid;
        plan(metric, a, n2, opts)?;
        let g2 = Grid::new(n2, axes.len());
        let pb = problem(metric, a, (&axes, k), &g2, &meter);
        // Newton from the interpolant of the coarse solution at s = 1.
        let c = coarse.grid.forward(&coarse.f);
        let mut st = State {
            f: g2.inverse(&coarse.grid.resample(&c, n2)),
            q: coarse.q,
        };
        let mut out = newton(&pb, &g2, &mut st, 1.0, opts, &meter)?;
        let mut steps = 0;
        if !(out.converged && out.min_j > 0.0) {
            match continuation(&pb, &g2, opts, &meter) {
                Ok((s2, o2, n_steps)) => {
                    st = s2;
                    out = o2;
                    steps = n_steps;
                }
                Err(FairError::Spectral(SpectralError::Continuation { s, residual, .. })) => {
                    return Err(rejected(
                        f64::NAN,
                        f64::NAN,
                        f64::NAN,
                        f64::NAN,
                        format!(
                            "no solution on the {n2}-grid (Newton from the interpolant fails, continuation stalls at s = {s:.4}, residual {residual:.2e})"
                        ),
                    ));
                }
                Err(e) => return Err(e),
            }
        }
        let coef = g2.forward(&st.f);
        let fine = Discrete {
            terms: terms(&g2, &coef),
            coef,
            grid: g2.clone(),
            axes: axes.clone(),
            axis: k,
            a: *a,
            f: st.f,
            q: st.q,
            residual: out.residual,
            steps,
            min_j: out.min_j,
        };
        let q_change = (fine.q - coarse.q).abs() / fine.q.abs();
        // Fourier tail beyond the coarse band.
        let cf = fine.coef.clone();
        let half = opts.grid / 2;
        let tail = cf
            .iter()
            .enumerate()
            .filter(|&(i, _)| (0..g2.m).any(|j| g2.freq(g2.digit(i, j)).0.abs() >= half as f64))
            .fold(0.0_f64, |m, (_, c)| m.max(c.norm()));
        // Residual on a finer grid (4x, or 2x when that would exceed 2^22
        // points) by spectral interpolation, with the metric itself.
        let factor = if (4 * n2).pow(axes.len() as u32) <= 1 << 22 {
            4
        } else {
            2
        };
        let n4 = factor * n2;
        let g4 = Grid::new(n4, axes.len());
        let f4 = g4.inverse(&g2.resample(&cf, n4));
        let e4 = pb.eval(&g4, &f4, fine.q, 1.0, false)?;
        let residual = e4.r.iter().fold(0.0_f64, |m, r| m.max(r.abs())) / pb.scale();
        let acceptance = Acceptance {
            q_coarse: coarse.q,
            q_fine: fine.q,
            q_change,
            residual,
            check_grid: n4,
            tail,
            min_j: e4.min_j,
        };
        let (q_ok, r_ok, t_ok) = (
            q_change <= opts.accept_q,
            residual <= opts.accept_residual,
            tail <= opts.accept_tail,
        );
        let j_ok = e4.min_j > 0.0;
        let reason = if !q_ok {
            Some(format!(
                "q changes by {q_change:.2e} (relative) from N = {} to {n2}, more than {:.0e}",
                opts.grid, opts.accept_q
            ))
        } else if !r_ok {
            Some(format!(
                "the residual on the {n4}-grid is {residual:.2e} of |a|_g, more than {:.0e}",
                opts.accept_residual
            ))
        } else if !t_ok {
            Some(format!(
                "Fourier coefficients beyond the {}-grid band reach {tail:.2e}, more than {:.0e}",
                opts.grid, opts.accept_tail
            ))
        } else if !j_ok {
            Some(format!(
                "J = 1 + d_k f reaches {:.2e} <= 0: Phi is not a diffeomorphism",
                e4.min_j
            ))
        } else {
            None
        };
        if let Some(reason) = reason {
            return Err(rejected(fine.q, residual, tail, e4.min_j, reason));
        }
        let exact = |y: &[f64]| {
            let mut u = SVector::<f64, D>::zeros();
            for (j, &ax) in fine.axes.iter().enumerate() {
                u[ax] = y[j];
            }
            let (f, g) = fine.f_grad(&u);
            (f, fine.axes.iter().map(|&ax| g[ax]).collect())
        };
        let table = Table::build(&fine.grid, &fine.coef, &exact);
        Ok(Spectral {
            solution: fine,
            acceptance,
            table,
        })
    }

    /// The accepted solution (on the grid `2N`).
    pub fn solution(&self) -> &Discrete<D> {
        &self.solution
    }

    /// What the refinement checks measured.
    pub fn acceptance(&self) -> &Acceptance {
        &self.acceptance
    }

    /// `q = |v|_g / (mu J)`.
    pub fn q(&self) -> f64 {
        self.solution.q
    }

    /// `q / |a_1 ... a_D|` (docs/MATH.md section 4's normalisation).
    pub fn q_section4(&self) -> f64 {
        self.solution.q_section4()
    }

    /// `f(y)` (by the table when there is one: see [`Spectral::f_grad`]).
    pub fn f(&self, y: &SVector<f64, D>) -> f64 {
        self.f_grad(y).0
    }

    /// `Phi(y) = y + e_k f(y)`, the deformed coordinate wrapped into `[0, 1)`.
    pub fn phi(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        let mut u = *y;
        let k = self.solution.axis;
        let x = y[k] + self.f(y);
        u[k] = x - x.floor();
        u
    }

    /// Nodes per axis of the table of `f` and `grad f` ([`Spectral::f_grad`]),
    /// or `None` when the exact interpolant is used.
    pub fn table_nodes(&self) -> Option<usize> {
        self.table.as_ref().map(Table::nodes)
    }

    /// The deformed axis.
    pub fn axis(&self) -> usize {
        self.solution.axis
    }

    /// `f(y)` and `grad f(y)`: from the table (tensor Lagrange
    /// interpolation of the exact nodal values, within [`TABLE_TOL`] of the
    /// trigonometric interpolant, checked when the table is made), or, if no
    /// table met that, the interpolant itself ([`Discrete::f_grad`], whose
    /// cost is one term per Fourier mode).
    pub fn f_grad(&self, y: &SVector<f64, D>) -> (f64, SVector<f64, D>) {
        let Some(t) = &self.table else {
            return self.solution.f_grad(y);
        };
        let axes = &self.solution.axes;
        let (mut yy, mut out) = ([0.0; 9], [0.0; 9]);
        for (j, &ax) in axes.iter().enumerate() {
            yy[j] = y[ax];
        }
        let m = axes.len();
        t.eval(&yy[..m], &mut out[..=m]);
        let mut grad = SVector::<f64, D>::zeros();
        for (j, &ax) in axes.iter().enumerate() {
            grad[ax] = out[j + 1];
        }
        (out[0], grad)
    }

    /// `DPhi(y) = I + e_k (grad f)^T`.
    pub fn jacobian(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let (_, grad) = self.f_grad(y);
        let mut j = SMatrix::<f64, D, D>::identity();
        let k = self.solution.axis;
        for i in 0..D {
            j[(k, i)] += grad[i];
        }
        j
    }

    /// `y = Phi^{-1}(u)`: the deformed coordinate solves
    /// `y_k + f(y) = u_k` (mod 1) with the others fixed, by Newton's method
    /// (`J = 1 + d_k f > 0`, so the map is monotone in `y_k`).
    pub fn inverse(&self, u: &SVector<f64, D>) -> SVector<f64, D> {
        let k = self.solution.axis;
        let mut y = *u;
        for _ in 0..60 {
            let (f, grad) = self.f_grad(&y);
            let r = y[k] + f - u[k];
            let r = r - r.round();
            let step = r / (1.0 + grad[k]);
            y[k] -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        y[k] -= y[k].floor();
        y
    }
}
