//! Adaptive explicit Runge-Kutta: DOPRI5 and DOP853 with dense output,
//! events, and the stepping API.

use crate::dop853_coeffs as d8;
use crate::options::Checked;
use crate::roots::{brent_with_values, RootOptions};
use crate::tableau::{Tableau, DOP853, DOPRI5, DOPRI5_D, DOPRI5_E};
use crate::{Error, Options, Real, Result, System};
use nalgebra::SVector;
use std::collections::VecDeque;

/// An adaptive method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Method {
    /// Dormand-Prince 5(4) with Shampine's 4th-order dense output.
    Dopri5,
    /// Hairer's DOP853: 8th order, 5th and 3rd order error estimators,
    /// 7th-order dense output (three extra stages per step, only when dense
    /// output is on).
    #[default]
    Dop853,
}

impl Method {
    pub(crate) fn tableau(self) -> &'static Tableau {
        match self {
            Method::Dopri5 => &DOPRI5,
            Method::Dop853 => &DOP853,
        }
    }
}

/// Counters of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Right-hand side evaluations (as Hairer's `nfcn`, including the
    /// initial one, the one of the initial step selection and dense-output stages).
    pub n_eval: usize,
    /// Accepted steps.
    pub n_accept: usize,
    /// Rejected steps.
    pub n_reject: usize,
    /// Event function evaluations.
    pub n_event_eval: usize,
}

impl Stats {
    /// Accepted plus rejected steps.
    pub fn n_steps(&self) -> usize {
        self.n_accept + self.n_reject
    }
}

/// Why [`Solver::step`] returned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StopReason<T> {
    /// One step was accepted; `interpolate` is valid inside it.
    Step,
    /// Event `i` fired at time `t` (inside the last step). For a terminal
    /// event the solver's state is now at `t` and the next call returns `End`.
    Event(T, usize),
    /// The end time (or a terminal event) was reached.
    End,
}

/// Which sign changes of an event function count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Crossing {
    /// Both directions.
    #[default]
    Both,
    /// `g` goes from negative to non-negative.
    Increasing,
    /// `g` goes from positive to non-positive.
    Decreasing,
}

/// Boxed event function `g(t, y)`.
pub type EventFn<'a, T, const N: usize> = Box<dyn Fn(T, &SVector<T, N>) -> T + 'a>;

/// An event: a root of `g(t, y)`, located on the dense output by Brent.
pub struct Event<'a, T: Real, const N: usize> {
    g: EventFn<'a, T, N>,
    crossing: Crossing,
    terminal: bool,
}

impl<'a, T: Real, const N: usize> Event<'a, T, N> {
    /// A non-terminal event in both directions.
    pub fn new(g: impl Fn(T, &SVector<T, N>) -> T + 'a) -> Self {
        Event {
            g: Box::new(g),
            crossing: Crossing::Both,
            terminal: false,
        }
    }
    /// Makes the event terminal (integration stops there).
    pub fn terminal(mut self) -> Self {
        self.terminal = true;
        self
    }
    /// Only counts crossings in this direction.
    pub fn crossing(mut self, c: Crossing) -> Self {
        self.crossing = c;
        self
    }
}

/// Result of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution<T: Real, const N: usize> {
    /// Final time (`t_end`, or the time of a terminal event).
    pub t: T,
    /// State at `t`.
    pub y: SVector<T, N>,
    /// Counters.
    pub stats: Stats,
}

/// A stepping solver for `y' = f(t, y)` from `t0` to `t_end` (either direction).
///
/// ```
/// use ldc_ode::{Method, Options, Solver, StopReason};
/// use nalgebra::SVector;
/// let f = |_t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = -y[0];
/// let mut s = Solver::new(Method::Dop853, &f, 0.0, SVector::from([1.0]), 2.0, &Options::tol(1e-10, 1e-12)).unwrap();
/// loop {
///     match s.step().unwrap() {
///         StopReason::End => break,
///         _ => {
///             let (a, b) = s.last_step();
///             let m = 0.5 * (a + b);
///             assert!((s.interpolate(m).unwrap()[0] - (-m).exp()).abs() < 1e-9);
///         }
///     }
/// }
/// assert!((s.y()[0] - (-2.0f64).exp()).abs() < 1e-10);
/// ```
pub struct Solver<'a, T: Real, const N: usize, S: System<T, N>> {
    sys: &'a S,
    tab: &'static Tableau,
    method: Method,
    opts: Checked<T, N>,
    t: T,
    y: SVector<T, N>,
    t_end: T,
    dir: T,
    h: T,
    h_max: T,
    k: [SVector<T, N>; 16],
    // dense output of the last step
    dense_on: bool,
    t_old: T,
    h_old: T,
    y_old: SVector<T, N>,
    f_coef: [SVector<T, N>; 7],
    n_coef: usize,
    // controller state
    facold: T,
    last_rejected: bool,
    started: bool,
    finished: bool,
    stats: Stats,
    events: Vec<Event<'a, T, N>>,
    g_old: Vec<T>,
    pending: VecDeque<(T, usize)>,
    record: Option<Vec<T>>,
}

#[inline(always)]
fn lin<T: Real, const N: usize>(
    y: &SVector<T, N>,
    h: T,
    row: &[(usize, f64)],
    k: &[SVector<T, N>; 16],
) -> SVector<T, N> {
    let mut acc = SVector::<T, N>::zeros();
    for &(j, a) in row {
        acc.axpy(T::c(a), &k[j], T::one());
    }
    let mut out = *y;
    out.axpy(h, &acc, T::one());
    out
}

#[inline(always)]
fn comb<T: Real, const N: usize>(row: &[(usize, f64)], k: &[SVector<T, N>; 16]) -> SVector<T, N> {
    let mut acc = SVector::<T, N>::zeros();
    for &(j, a) in row {
        acc.axpy(T::c(a), &k[j], T::one());
    }
    acc
}

#[inline(always)]
fn comb_full<T: Real, const N: usize>(w: &[f64], k: &[SVector<T, N>; 16]) -> SVector<T, N> {
    let mut acc = SVector::<T, N>::zeros();
    for (j, &a) in w.iter().enumerate() {
        if a != 0.0 {
            acc.axpy(T::c(a), &k[j], T::one());
        }
    }
    acc
}

fn all_finite<T: Real, const N: usize>(v: &SVector<T, N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl<'a, T: Real, const N: usize, S: System<T, N>> Solver<'a, T, N, S> {
    /// Sets up the problem; options are validated here, once.
    pub fn new(
        method: Method,
        sys: &'a S,
        t0: T,
        y0: SVector<T, N>,
        t_end: T,
        opts: &Options<T>,
    ) -> Result<Self> {
        let tab = method.tableau();
        let opts = opts.check::<N>(tab.defaults)?;
        if !t0.is_finite() || !t_end.is_finite() {
            return Err(Error::InvalidInput(format!(
                "times must be finite: t0 = {}, t_end = {}",
                t0.to_f64(),
                t_end.to_f64()
            )));
        }
        if !all_finite(&y0) {
            return Err(Error::InvalidInput(
                "initial state has a NaN or infinite component".into(),
            ));
        }
        let dir = if t_end >= t0 { T::one() } else { -T::one() };
        let span = (t_end - t0).abs();
        let h_max = opts.h_max.map_or(span, |h| h.min(span));
        Ok(Solver {
            sys,
            tab,
            method,
            opts,
            t: t0,
            y: y0,
            t_end,
            dir,
            h: T::zero(),
            h_max,
            k: [SVector::zeros(); 16],
            dense_on: true,
            t_old: t0,
            h_old: T::zero(),
            y_old: y0,
            f_coef: [SVector::zeros(); 7],
            n_coef: 0,
            facold: T::c(1e-4),
            last_rejected: false,
            started: false,
            finished: false,
            stats: Stats::default(),
            events: Vec::new(),
            g_old: Vec::new(),
            pending: VecDeque::new(),
            record: None,
        })
    }

    /// Switches dense output off (no extra DOP853 stages; `interpolate` then
    /// fails). Events switch it back on.
    pub fn without_dense(mut self) -> Self {
        self.dense_on = false;
        self
    }

    /// Adds an event function.
    pub fn with_event(mut self, e: Event<'a, T, N>) -> Self {
        self.events.push(e);
        self.dense_on = true;
        self
    }

    /// Records the accepted step sizes (for internal numerical differentiation
    /// along the same step sequence, see `fixed_steps` of the feature `bvp`).
    pub fn record_steps(mut self) -> Self {
        self.record = Some(Vec::new());
        self
    }

    /// Accepted step sizes so far (empty unless [`Self::record_steps`]).
    pub fn steps(&self) -> &[T] {
        self.record.as_deref().unwrap_or(&[])
    }

    /// The method.
    pub fn method(&self) -> Method {
        self.method
    }
    /// Current time.
    pub fn t(&self) -> T {
        self.t
    }
    /// Current state.
    pub fn y(&self) -> &SVector<T, N> {
        &self.y
    }
    /// Counters so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }
    /// The interval of the last accepted step `(t_old, t_new)` (for a terminal
    /// event, `t_new` is the event time).
    pub fn last_step(&self) -> (T, T) {
        (self.t_old, self.t)
    }

    fn eval(&mut self, t: T, y: &SVector<T, N>, idx: usize) {
        let mut dy = SVector::zeros();
        self.sys.rhs(t, y, &mut dy);
        self.k[idx] = dy;
        self.stats.n_eval += 1;
    }

    fn sk(&self, y0: &SVector<T, N>, y1: &SVector<T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| {
            self.opts.atol[i] + self.opts.rtol[i] * y0[i].abs().max(y1[i].abs())
        })
    }

    /// Hairer's initial step size selection (`hinit`).
    fn hinit(&mut self) -> T {
        let f0 = self.k[0];
        let sk = self.sk(&self.y, &self.y);
        let n = T::c(N as f64);
        let _ = n;
        let mut dnf = T::zero();
        let mut dny = T::zero();
        for i in 0..N {
            dnf += (f0[i] / sk[i]).powi(2);
            dny += (self.y[i] / sk[i]).powi(2);
        }
        let mut h = if dnf <= T::c(1e-10) || dny <= T::c(1e-10) {
            T::c(1e-6)
        } else {
            (dny / dnf).sqrt() * T::c(0.01)
        };
        h = h.min(self.h_max);
        let y1 = self.y + f0 * (h * self.dir);
        let t1 = self.t + h * self.dir;
        self.eval(t1, &y1, 1);
        let f1 = self.k[1];
        let mut der2 = T::zero();
        for i in 0..N {
            der2 += ((f1[i] - f0[i]) / sk[i]).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if !(der12 > T::c(1e-15)) {
            T::c(1e-6).max(h * T::c(1e-3))
        } else {
            (T::c(0.01) / der12).powf(T::one() / T::c(self.tab.order))
        };
        let h = (T::c(100.0) * h).min(h1).min(self.h_max);
        if h.is_finite() && h > T::zero() {
            h * self.dir
        } else {
            T::c(1e-6).min(self.h_max) * self.dir
        }
    }

    fn start(&mut self) -> Result<()> {
        self.started = true;
        let y = self.y;
        self.eval(self.t, &y, 0);
        if !all_finite(&self.k[0]) {
            return Err(Error::NonFinite { t: self.t.to_f64() });
        }
        self.h = match self.opts.h0 {
            Some(h0) => h0.min(self.h_max) * self.dir,
            None => self.hinit(),
        };
        self.g_old = self.events.iter().map(|e| (e.g)(self.t, &y)).collect();
        self.stats.n_event_eval += self.events.len();
        Ok(())
    }

    /// Advances by one accepted step, or reports a pending event or the end.
    pub fn step(&mut self) -> Result<StopReason<T>> {
        if let Some((te, i)) = self.pending.pop_front() {
            return Ok(self.report_event(te, i));
        }
        if self.finished {
            return Ok(StopReason::End);
        }
        if !self.started {
            self.start()?;
            if self.t == self.t_end {
                self.finished = true;
                return Ok(StopReason::End);
            }
        }
        self.advance()?;
        if let Some((te, i)) = self.pending.pop_front() {
            return Ok(self.report_event(te, i));
        }
        if self.finished {
            Ok(StopReason::End)
        } else {
            Ok(StopReason::Step)
        }
    }

    fn report_event(&mut self, te: T, i: usize) -> StopReason<T> {
        if self.events[i].terminal {
            if let Ok(ye) = self.interpolate(te) {
                self.y = ye;
            }
            self.t = te;
            self.finished = true;
            self.pending.clear();
        }
        StopReason::Event(te, i)
    }

    /// One accepted step (Hairer's `dopcor`/`dp86co` loop body).
    fn advance(&mut self) -> Result<()> {
        let tab = self.tab;
        let uround = T::default_epsilon();
        let expo1 = T::c(tab.expo) - T::c(tab.beta_coef) * self.opts.beta;
        let facc1 = T::one() / self.opts.fac_min;
        let facc2 = T::one() / self.opts.fac_max;
        let safe = self.opts.safety;
        let mut nonfinite = 0usize;
        loop {
            if self.stats.n_steps() >= self.opts.max_steps {
                return Err(Error::MaxStepsExceeded {
                    max_steps: self.opts.max_steps,
                    t: self.t.to_f64(),
                });
            }
            if T::c(0.1) * self.h.abs() <= self.t.abs() * uround || self.h == T::zero() {
                return Err(Error::StepSizeTooSmall {
                    t: self.t.to_f64(),
                    h: self.h.to_f64(),
                });
            }
            let mut last = false;
            if (self.t + T::c(1.01) * self.h - self.t_end) * self.dir > T::zero() {
                self.h = self.t_end - self.t;
                last = true;
            }
            let h = self.h;
            let t = self.t;
            let y = self.y;
            for s in 1..tab.ynew {
                let ys = lin(&y, h, tab.a[s], &self.k);
                self.eval(t + T::c(tab.c[s]) * h, &ys, s);
            }
            let y_new = lin(&y, h, tab.a[tab.ynew], &self.k);
            let t_new = if last { self.t_end } else { t + h };
            if tab.err_uses_fsal {
                self.eval(t_new, &y_new, tab.ynew);
            }
            let err = self.error_norm(h, &y, &y_new);
            if !err.is_finite() {
                nonfinite += 1;
                if nonfinite > 30 {
                    return Err(Error::NonFinite { t: t.to_f64() });
                }
                self.h = h * T::c(0.1);
                self.last_rejected = true;
                self.stats.n_reject += 1;
                continue;
            }
            let fac11 = err.powf(expo1);
            // Lund stabilisation (PI control)
            let fac = fac11 / self.facold.powf(self.opts.beta);
            let fac = facc2.max(facc1.min(fac / safe));
            let mut h_new = h / fac;
            if err <= T::one() {
                self.facold = err.max(T::c(1e-4));
                self.stats.n_accept += 1;
                if !tab.err_uses_fsal {
                    self.eval(t_new, &y_new, tab.ynew);
                }
                if !all_finite(&self.k[tab.ynew]) {
                    return Err(Error::NonFinite { t: t_new.to_f64() });
                }
                if self.dense_on {
                    self.build_dense(t, h, &y, &y_new);
                }
                if let Some(r) = self.record.as_mut() {
                    r.push(t_new - t);
                }
                self.t_old = t;
                self.h_old = h;
                self.y_old = y;
                self.t = t_new;
                self.y = y_new;
                self.k[0] = self.k[tab.ynew];
                if h_new.abs() > self.h_max {
                    h_new = self.h_max * self.dir;
                }
                if self.last_rejected {
                    h_new = self.dir * h_new.abs().min(h.abs());
                }
                self.last_rejected = false;
                self.h = h_new;
                if !self.events.is_empty() {
                    self.locate_events();
                }
                if last {
                    self.finished = true;
                }
                return Ok(());
            }
            h_new = h / facc1.min(fac11 / safe);
            self.last_rejected = true;
            self.stats.n_reject += 1;
            self.h = h_new;
        }
    }

    fn error_norm(&self, h: T, y: &SVector<T, N>, y_new: &SVector<T, N>) -> T {
        let sk = self.sk(y, y_new);
        let n = T::c(N as f64);
        match self.method {
            Method::Dopri5 => {
                let e = comb(&DOPRI5_E, &self.k);
                let mut s = T::zero();
                for i in 0..N {
                    s += (e[i] / sk[i]).powi(2);
                }
                h.abs() * (s / n).sqrt()
            }
            Method::Dop853 => {
                let e5 = comb_full(&d8::E5, &self.k);
                let e3 = comb_full(&d8::E3, &self.k);
                let (mut s5, mut s3) = (T::zero(), T::zero());
                for i in 0..N {
                    s5 += (e5[i] / sk[i]).powi(2);
                    s3 += (e3[i] / sk[i]).powi(2);
                }
                let mut deno = s5 + T::c(0.01) * s3;
                if !(deno > T::zero()) {
                    deno = T::one();
                }
                h.abs() * s5 * (T::one() / (n * deno)).sqrt()
            }
        }
    }

    fn build_dense(&mut self, t: T, h: T, y: &SVector<T, N>, y_new: &SVector<T, N>) {
        let f_old = self.k[0];
        let f_new = self.k[self.tab.ynew];
        let dy = y_new - y;
        self.f_coef[0] = dy;
        self.f_coef[1] = f_old * h - dy;
        self.f_coef[2] = dy - f_new * h - self.f_coef[1];
        match self.method {
            Method::Dopri5 => {
                self.f_coef[3] = comb(&DOPRI5_D, &self.k) * h;
                self.n_coef = 4;
            }
            Method::Dop853 => {
                for s in 13..16 {
                    let ys = lin(y, h, self.tab.a[s], &self.k);
                    self.eval(t + T::c(self.tab.c[s]) * h, &ys, s);
                }
                for r in 0..4 {
                    self.f_coef[3 + r] = comb_full(&d8::D[r], &self.k) * h;
                }
                self.n_coef = 7;
            }
        }
    }

    fn locate_events(&mut self) {
        let t_old = self.t_old;
        let t_new = self.t;
        let y_new = self.y;
        let mut found: Vec<(T, usize)> = Vec::new();
        let xtol = self.opts.event_tol;
        for i in 0..self.events.len() {
            let g1 = (self.events[i].g)(t_new, &y_new);
            self.stats.n_event_eval += 1;
            let g0 = self.g_old[i];
            self.g_old[i] = g1;
            if g0 == T::zero() || !g0.is_finite() || !g1.is_finite() {
                continue;
            }
            let up = g0 < T::zero() && g1 >= T::zero();
            let down = g0 > T::zero() && g1 <= T::zero();
            let wanted = match self.events[i].crossing {
                Crossing::Both => up || down,
                Crossing::Increasing => up,
                Crossing::Decreasing => down,
            };
            if !wanted {
                continue;
            }
            let ev = &self.events[i];
            let mut count = 0usize;
            let interp = |s: T| -> T {
                count += 1;
                match self.dense_eval(s) {
                    Some(ys) => (ev.g)(s, &ys),
                    None => T::zero(),
                }
            };
            let ropts = RootOptions {
                xtol,
                rtol: T::c(4.0) * T::default_epsilon(),
                max_iter: 200,
            };
            let te = match brent_with_values(interp, t_old, t_new, g0, g1, &ropts, 0) {
                Ok(r) => r.x,
                Err(_) => t_new,
            };
            self.stats.n_event_eval += count;
            found.push((te, i));
        }
        if found.is_empty() {
            return;
        }
        let dir = self.dir;
        found.sort_by(|a, b| {
            (a.0 * dir)
                .partial_cmp(&(b.0 * dir))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        // keep events up to and including the first terminal one
        let mut out = VecDeque::new();
        for (te, i) in found {
            out.push_back((te, i));
            if self.events[i].terminal {
                break;
            }
        }
        self.pending = out;
    }

    fn dense_eval(&self, t: T) -> Option<SVector<T, N>> {
        if self.n_coef == 0 || self.h_old == T::zero() {
            return None;
        }
        let th = (t - self.t_old) / self.h_old;
        let th1 = T::one() - th;
        let m = self.n_coef;
        let mut acc = self.f_coef[m - 1];
        for i in (0..m - 1).rev() {
            let f = if i % 2 == 0 { th1 } else { th };
            acc = self.f_coef[i] + acc * f;
        }
        Some(self.y_old + acc * th)
    }

    /// The dense-output solution at `t` inside the last step.
    pub fn interpolate(&self, t: T) -> Result<SVector<T, N>> {
        let (lo, hi) = if self.dir > T::zero() {
            (self.t_old, self.t)
        } else {
            (self.t, self.t_old)
        };
        let slack = T::c(8.0) * T::default_epsilon() * (lo.abs().max(hi.abs()));
        if !(t >= lo - slack && t <= hi + slack) || self.n_coef == 0 {
            return Err(Error::OutOfRange {
                t: t.to_f64(),
                t_lo: lo.to_f64(),
                t_hi: hi.to_f64(),
            });
        }
        if t == self.t {
            return Ok(self.y);
        }
        self.dense_eval(t).ok_or(Error::OutOfRange {
            t: t.to_f64(),
            t_lo: lo.to_f64(),
            t_hi: hi.to_f64(),
        })
    }

    /// Runs to the end (or a terminal event) and returns the final state.
    pub fn run(&mut self) -> Result<Solution<T, N>> {
        loop {
            if let StopReason::End = self.step()? {
                return Ok(Solution {
                    t: self.t,
                    y: self.y,
                    stats: self.stats,
                });
            }
        }
    }

    pub(crate) fn dense_segment(&self) -> Option<Segment<T, N>> {
        if self.n_coef == 0 {
            return None;
        }
        Some(Segment {
            t0: self.t_old,
            h: self.h_old,
            t1: self.t,
            y0: self.y_old,
            y1: self.y,
            f: self.f_coef,
            m: self.n_coef,
        })
    }
}

/// Integrates from `t0` to `t_end` and returns the final state only: no
/// dense output work is done.
///
/// ```
/// use ldc_ode::{solve, Method, Options};
/// use nalgebra::SVector;
/// let f = |t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = t.cos();
/// let s = solve(Method::Dop853, &f, 0.0, SVector::from([0.0]), 10.0, &Options::tol(1e-12, 1e-14)).unwrap();
/// assert!((s.y[0] - 10f64.sin()).abs() < 1e-11);
/// ```
pub fn solve<T: Real, const N: usize, S: System<T, N>>(
    method: Method,
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    t_end: T,
    opts: &Options<T>,
) -> Result<Solution<T, N>> {
    Solver::new(method, sys, t0, y0, t_end, opts)?
        .without_dense()
        .run()
}

/// Integrates up to the last point of `t_out` (monotone, starting at or
/// after `t0` in the direction of integration) and returns the solution at
/// every point of `t_out` from the dense output. A point equal to the end
/// time returns the end state exactly.
pub fn solve_grid<T: Real, const N: usize, S: System<T, N>>(
    method: Method,
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    t_out: &[T],
    opts: &Options<T>,
) -> Result<(Vec<SVector<T, N>>, Stats)> {
    let Some(&t_end) = t_out.last() else {
        return Ok((Vec::new(), Stats::default()));
    };
    let dir = if t_end >= t0 { T::one() } else { -T::one() };
    for w in t_out.windows(2) {
        if !((w[1] - w[0]) * dir >= T::zero()) {
            return Err(Error::InvalidInput(
                "output times must be monotone in the direction of integration".into(),
            ));
        }
    }
    if !((t_out[0] - t0) * dir >= T::zero()) {
        return Err(Error::InvalidInput(format!(
            "first output time {} lies before t0 = {}",
            t_out[0].to_f64(),
            t0.to_f64()
        )));
    }
    let mut s = Solver::new(method, sys, t0, y0, t_end, opts)?;
    let mut out = Vec::with_capacity(t_out.len());
    let mut idx = 0;
    while idx < t_out.len() && t_out[idx] == t0 {
        out.push(y0);
        idx += 1;
    }
    while idx < t_out.len() {
        let r = s.step()?;
        while idx < t_out.len() && (t_out[idx] - s.t()) * dir <= T::zero() {
            out.push(s.interpolate(t_out[idx])?);
            idx += 1;
        }
        if let StopReason::End = r {
            break;
        }
    }
    Ok((out, s.stats()))
}

/// One step's dense-output polynomial.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Segment<T: Real, const N: usize> {
    t0: T,
    h: T,
    t1: T,
    y0: SVector<T, N>,
    y1: SVector<T, N>,
    f: [SVector<T, N>; 7],
    m: usize,
}

/// The continuous solution over the whole interval (all steps' dense output).
#[derive(Debug, Clone)]
pub struct DenseSolution<T: Real, const N: usize> {
    segs: Vec<Segment<T, N>>,
    dir: T,
    /// Counters of the run.
    pub stats: Stats,
}

impl<T: Real, const N: usize> DenseSolution<T, N> {
    /// Start and end times.
    pub fn span(&self) -> (T, T) {
        match (self.segs.first(), self.segs.last()) {
            (Some(a), Some(b)) => (a.t0, b.t1),
            _ => (T::zero(), T::zero()),
        }
    }
    /// Final state.
    pub fn end_state(&self) -> Option<SVector<T, N>> {
        self.segs.last().map(|s| s.y1)
    }
    /// Number of steps.
    pub fn n_steps(&self) -> usize {
        self.segs.len()
    }
    /// Evaluates the solution at `t` (binary search over steps).
    pub fn eval(&self, t: T) -> Result<SVector<T, N>> {
        let (a, b) = self.span();
        let (lo, hi) = if self.dir > T::zero() { (a, b) } else { (b, a) };
        if !(t >= lo && t <= hi) || self.segs.is_empty() {
            return Err(Error::OutOfRange {
                t: t.to_f64(),
                t_lo: lo.to_f64(),
                t_hi: hi.to_f64(),
            });
        }
        let key = t * self.dir;
        let i = self
            .segs
            .partition_point(|s| s.t1 * self.dir < key)
            .min(self.segs.len() - 1);
        let s = &self.segs[i];
        if t == s.t1 {
            return Ok(s.y1);
        }
        if t == s.t0 {
            return Ok(s.y0);
        }
        let th = (t - s.t0) / s.h;
        let th1 = T::one() - th;
        let mut acc = s.f[s.m - 1];
        for j in (0..s.m - 1).rev() {
            let f = if j % 2 == 0 { th1 } else { th };
            acc = s.f[j] + acc * f;
        }
        Ok(s.y0 + acc * th)
    }
}

/// Integrates from `t0` to `t_end` keeping every step's dense output, so the
/// solution can be evaluated anywhere afterwards.
///
/// ```
/// use ldc_ode::{solve_dense, Method, Options};
/// use nalgebra::SVector;
/// let f = |_t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = y[0];
/// let d = solve_dense(Method::Dop853, &f, 0.0, SVector::from([1.0]), 1.0, &Options::tol(1e-12, 1e-14)).unwrap();
/// assert!((d.eval(0.3).unwrap()[0] - 0.3f64.exp()).abs() < 1e-11);
/// ```
pub fn solve_dense<T: Real, const N: usize, S: System<T, N>>(
    method: Method,
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    t_end: T,
    opts: &Options<T>,
) -> Result<DenseSolution<T, N>> {
    let mut s = Solver::new(method, sys, t0, y0, t_end, opts)?;
    let mut segs = Vec::new();
    loop {
        let r = s.step()?;
        if let Some(seg) = s.dense_segment()
            && segs.last().is_none_or(|l: &Segment<T, N>| l.t1 != seg.t1)
        {
            segs.push(seg);
        }
        if let StopReason::End = r {
            break;
        }
    }
    let dir = if t_end >= t0 { T::one() } else { -T::one() };
    if segs.is_empty() {
        // zero-length interval: a constant segment
        segs.push(Segment {
            t0,
            h: T::one(),
            t1: t0,
            y0,
            y1: y0,
            f: [SVector::zeros(); 7],
            m: 1,
        });
    }
    Ok(DenseSolution {
        segs,
        dir,
        stats: s.stats(),
    })
}
