//! Scalar shooting for two-point boundary value problems: an IVP solver + a
//! root finder + a residual, kept separate. Vector shooting and multiple
//! shooting are in `bvp.rs` (the `bvp` feature).

#[cfg(feature = "bvp")]
use crate::bvp::Sensitivity;
#[cfg(feature = "bvp")]
use crate::newton::NewtonOptions;
use crate::roots::{brent, check_opts, RootOptions};
use crate::{Error, Event, Method, Options, Result, Solution, Solver, System};
use nalgebra::SVector;
use std::cell::Cell;

/// Options of the shooting solvers, validated once per call
/// ([`ShootOptions::check`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ShootOptions {
    /// IVP method (default [`Method::Dop853`]).
    pub method: Method,
    /// IVP options (default `Options::tol(1e-10, 1e-12)`).
    pub ode: Options<f64>,
    /// Root finder of [`shoot_scalar`] (default [`RootOptions::default`]).
    pub root: RootOptions<f64>,
    /// Newton of `shoot_newton` and `multiple_shooting` (default
    /// `NewtonOptions::default`; feature `bvp`).
    #[cfg(feature = "bvp")]
    pub newton: NewtonOptions,
    /// How shooting Jacobians are computed (default `Sensitivity::Ind`;
    /// feature `bvp`).
    #[cfg(feature = "bvp")]
    pub sensitivity: Sensitivity,
}

impl Default for ShootOptions {
    fn default() -> Self {
        ShootOptions {
            method: Method::Dop853,
            ode: Options::tol(1e-10, 1e-12),
            root: RootOptions::default(),
            #[cfg(feature = "bvp")]
            newton: NewtonOptions::default(),
            #[cfg(feature = "bvp")]
            sensitivity: Sensitivity::Ind,
        }
    }
}

impl ShootOptions {
    /// Default options with the IVP tolerances `rtol`, `atol`.
    pub fn tol(rtol: f64, atol: f64) -> Self {
        ShootOptions {
            ode: Options::tol(rtol, atol),
            ..Self::default()
        }
    }

    /// Validate the root-finder (and, with `bvp`, the Newton) options (the
    /// IVP options are validated against the state dimension by the first
    /// IVP, before any shooting).
    pub fn check(&self) -> Result<()> {
        check_opts(&self.root)?;
        #[cfg(feature = "bvp")]
        self.newton.check()?;
        Ok(())
    }
}

/// The interval `[t0, t1]` of a shooting problem: finite, non-empty.
#[allow(clippy::float_cmp)] // an exactly empty interval
pub(crate) fn check_span(t0: f64, t1: f64) -> Result<()> {
    if !(t0.is_finite() && t1.is_finite()) || t0 == t1 {
        return Err(Error::InvalidInput(format!(
            "shooting interval [{t0}, {t1}] must be finite and non-empty"
        )));
    }
    Ok(())
}

/// A terminal event of a shot: it ends when `y[component]` reaches `value`
/// (either direction), before `t1` if it happens before.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// The component of the state.
    pub component: usize,
    /// The value that ends the shot.
    pub value: f64,
}

/// A scalar shooting problem for [`shoot_scalar`]: `y(t0) = init(s)` for
/// the system `family(s)`, find `s` in `bracket` with
/// `residual(t, y(t)) = 0` at the end `t` of the shot (so `s` may enter the
/// initial value, the equation, or both). The end is `t1`, or earlier where
/// the optional [`Stop`] fires.
#[derive(Debug, Clone, Copy)]
pub struct ScalarProblem<Fam, I, R> {
    /// The system for a value of the parameter.
    pub family: Fam,
    /// The initial state for a value of the parameter.
    pub init: I,
    /// The residual of the end time and state.
    pub residual: R,
    /// Start of the interval.
    pub t0: f64,
    /// End of the interval.
    pub t1: f64,
    /// An event that ends a shot early (`None`: every shot ends at `t1`).
    pub stop: Option<Stop>,
    /// A bracket of the parameter with a sign change of the residual (see
    /// [`crate::expand_upper`] to find one).
    pub bracket: (f64, f64),
}

impl<Fam, I, R> ScalarProblem<Fam, I, R> {
    /// One shot for the parameter `s`: the IVP from `t0` to `t1` (or the
    /// stop), without dense output.
    pub fn shot<const N: usize, S>(&self, s: f64, opts: &ShootOptions) -> Result<Solution<f64, N>>
    where
        S: System<f64, N>,
        Fam: Fn(f64) -> S,
        I: Fn(f64) -> SVector<f64, N>,
    {
        let sys = (self.family)(s);
        let mut solver = Solver::new(
            opts.method,
            &sys,
            self.t0,
            (self.init)(s),
            self.t1,
            &opts.ode,
        )?
        .without_dense();
        if let Some(Stop { component, value }) = self.stop {
            if component >= N {
                return Err(Error::InvalidInput(format!(
                    "stop component {component} of a state of dimension {N}"
                )));
            }
            let ev = Event::new(move |_t: f64, y: &SVector<f64, N>| y[component] - value);
            solver = solver.with_event(ev.terminal());
        }
        solver.run()
    }

    /// The residual of one [`ScalarProblem::shot`] for the parameter `s`.
    pub fn residual_at<const N: usize, S>(&self, s: f64, opts: &ShootOptions) -> Result<f64>
    where
        S: System<f64, N>,
        Fam: Fn(f64) -> S,
        I: Fn(f64) -> SVector<f64, N>,
        R: Fn(f64, &SVector<f64, N>) -> f64,
    {
        self.shot(s, opts).map(|sol| (self.residual)(sol.t, &sol.y))
    }
}

/// Result of [`shoot_scalar`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalarShot<const N: usize> {
    /// The shooting parameter.
    pub s: f64,
    /// Initial state `init(s)`.
    pub y0: SVector<f64, N>,
    /// End time (`t1`, or where the problem's [`Stop`] fired).
    pub t_end: f64,
    /// End state.
    pub y1: SVector<f64, N>,
    /// Residual at `s`.
    pub residual: f64,
    /// Right-hand side evaluations of all IVP solves.
    pub rhs_evals: usize,
    /// IVP solves (= residual evaluations).
    pub shots: usize,
}

/// Scalar single shooting on a bracket (see [`ScalarProblem`]): Brent's
/// method on the bracket; IVPs by `opts.method` with `opts.ode`
/// ([`ScalarProblem::shot`]).
///
/// ```
/// use ldc_ode::{shoot_scalar, ScalarProblem, ShootOptions};
/// use nalgebra::SVector;
/// // y'' = -y, y(0) = 0, y(1) = 1: y'(0) = 1 / sin 1.
/// let p = ScalarProblem {
///     family: |_s: f64| |_t: f64, y: &SVector<f64, 2>, dy: &mut SVector<f64, 2>| {
///         dy[0] = y[1];
///         dy[1] = -y[0];
///     },
///     init: |s: f64| SVector::from([0.0, s]),
///     residual: |_t: f64, y: &SVector<f64, 2>| y[0] - 1.0,
///     t0: 0.0,
///     t1: 1.0,
///     stop: None,
///     bracket: (0.0, 3.0),
/// };
/// let r = shoot_scalar(&p, &ShootOptions::tol(1e-12, 1e-12)).unwrap();
/// assert!((r.s - 1.0 / 1f64.sin()).abs() < 1e-9);
/// ```
pub fn shoot_scalar<const N: usize, S, Fam, I, R>(
    problem: &ScalarProblem<Fam, I, R>,
    opts: &ShootOptions,
) -> Result<ScalarShot<N>>
where
    S: System<f64, N>,
    Fam: Fn(f64) -> S,
    I: Fn(f64) -> SVector<f64, N>,
    R: Fn(f64, &SVector<f64, N>) -> f64,
{
    opts.check()?;
    let (t0, t1, bracket) = (problem.t0, problem.t1, problem.bracket);
    check_span(t0, t1)?;
    // validate the IVP options once, so that a bad option is reported as such
    Solver::new(
        opts.method,
        &(problem.family)(bracket.0),
        t0,
        (problem.init)(bracket.0),
        t1,
        &opts.ode,
    )?;
    let evals = Cell::new(0usize);
    let shots = Cell::new(0usize);
    let failure: Cell<Option<Error>> = Cell::new(None);
    let g = |s: f64| -> f64 {
        shots.set(shots.get() + 1);
        match problem.shot(s, opts) {
            Ok(sol) => {
                evals.set(evals.get() + sol.stats.n_eval);
                (problem.residual)(sol.t, &sol.y)
            }
            Err(e) => {
                failure.set(Some(e));
                f64::NAN
            }
        }
    };
    let r = match brent(g, bracket.0, bracket.1, &opts.root) {
        Ok(r) => r,
        Err(e) => {
            return Err(match (e, failure.take()) {
                (Error::NonFiniteValue { .. }, Some(ode)) => ode,
                (e, _) => e,
            });
        }
    };
    let y0 = (problem.init)(r.x);
    let sol = problem.shot(r.x, opts)?;
    Ok(ScalarShot {
        s: r.x,
        y0,
        y1: sol.y,
        t_end: sol.t,
        residual: (problem.residual)(sol.t, &sol.y),
        rhs_evals: evals.get() + sol.stats.n_eval,
        shots: shots.get() + 1,
    })
}
