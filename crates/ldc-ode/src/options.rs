//! Options of the adaptive solvers, validated once.

use crate::{Error, Real, Result};
use nalgebra::SVector;

/// A tolerance: one value for all components, or one per component.
#[derive(Debug, Clone, PartialEq)]
pub enum Tol<T> {
    /// The same tolerance for every component.
    Scalar(T),
    /// One tolerance per component (length must equal the dimension).
    PerComponent(Vec<T>),
}

impl<T: Real> From<T> for Tol<T> {
    fn from(x: T) -> Self {
        Tol::Scalar(x)
    }
}

/// Options of [`crate::Solver`] and the one-call drivers.
///
/// Defaults follow Hairer's DOPRI5/DOP853 codes: `rtol = 1e-6`,
/// `atol = 1e-9`, automatic initial step (Hairer's `hinit`), `h_max` = the
/// whole interval, 100 000 steps, safety factor 0.9, and the method's own
/// step-size factor bounds and PI parameter `beta` (0.04 for DOPRI5, 0 for
/// DOP853) when left at `None`.
#[derive(Debug, Clone, PartialEq)]
pub struct Options<T> {
    /// Relative tolerance (each > 0 unless the matching `atol` is > 0).
    pub rtol: Tol<T>,
    /// Absolute tolerance (each >= 0).
    pub atol: Tol<T>,
    /// Initial step size (`None`: Hairer's automatic selection).
    pub h0: Option<T>,
    /// Largest step size (`None`: the length of the interval).
    pub h_max: Option<T>,
    /// Largest number of steps (accepted + rejected).
    pub max_steps: usize,
    /// PI control parameter beta in `[0, 0.2]` (`None`: the method's default).
    pub beta: Option<T>,
    /// Safety factor in `(1e-4, 1)`.
    pub safety: T,
    /// Smallest step-size ratio `h_new / h` (`None`: method default, 0.2 or 1/3).
    pub fac_min: Option<T>,
    /// Largest step-size ratio `h_new / h` (`None`: method default, 10 or 6).
    pub fac_max: Option<T>,
    /// Absolute tolerance on event times (Brent's `xtol`).
    pub event_tol: T,
}

impl<T: Real> Default for Options<T> {
    fn default() -> Self {
        Options {
            rtol: Tol::Scalar(T::c(1e-6)),
            atol: Tol::Scalar(T::c(1e-9)),
            h0: None,
            h_max: None,
            max_steps: 100_000,
            beta: None,
            safety: T::c(0.9),
            fac_min: None,
            fac_max: None,
            event_tol: T::c(4.0) * T::default_epsilon(),
        }
    }
}

impl<T: Real> Options<T> {
    /// Options with the given relative and absolute tolerances (scalars).
    pub fn tol(rtol: T, atol: T) -> Self {
        Options {
            rtol: Tol::Scalar(rtol),
            atol: Tol::Scalar(atol),
            ..Self::default()
        }
    }

    /// Validates against dimension `n` and fills in method defaults.
    pub(crate) fn check<const N: usize>(&self, defaults: MethodDefaults) -> Result<Checked<T, N>> {
        let rtol = expand::<T, N>("rtol", &self.rtol)?;
        let atol = expand::<T, N>("atol", &self.atol)?;
        let eps = T::default_epsilon();
        for i in 0..N {
            if !(atol[i] >= T::zero()) || !atol[i].is_finite() {
                return Err(invalid("atol", atol[i], "finite and >= 0"));
            }
            if !(rtol[i] >= T::zero()) || !rtol[i].is_finite() {
                return Err(invalid("rtol", rtol[i], "finite and >= 0"));
            }
            if rtol[i] <= T::zero() && atol[i] <= T::zero() {
                return Err(invalid(
                    "rtol",
                    rtol[i],
                    "rtol > 0 or atol > 0 for every component",
                ));
            }
        }
        // Hairer's codes raise tiny rtol to this floor.
        let floor = T::c(10.0) * eps;
        let rtol = rtol.map(|r| if r > T::zero() && r < floor { floor } else { r });
        if let Some(h0) = self.h0
            && (!(h0 > T::zero()) || !h0.is_finite())
        {
            return Err(invalid(
                "h0",
                h0,
                "finite and > 0 (the sign follows the direction)",
            ));
        }
        if let Some(hm) = self.h_max
            && !(hm > T::zero())
        {
            return Err(invalid("h_max", hm, "> 0"));
        }
        if self.max_steps == 0 {
            return Err(Error::InvalidOption {
                name: "max_steps",
                value: "0".into(),
                valid: ">= 1",
            });
        }
        let beta = self.beta.unwrap_or(T::c(defaults.beta));
        if !(beta >= T::zero() && beta <= T::c(0.2)) {
            return Err(invalid("beta", beta, "in [0, 0.2]"));
        }
        if !(self.safety > T::c(1e-4) && self.safety < T::one()) {
            return Err(invalid("safety", self.safety, "in (1e-4, 1)"));
        }
        let fac_min = self.fac_min.unwrap_or(T::c(defaults.fac_min));
        let fac_max = self.fac_max.unwrap_or(T::c(defaults.fac_max));
        if !(fac_min > T::zero() && fac_min <= T::one()) {
            return Err(invalid("fac_min", fac_min, "in (0, 1]"));
        }
        if !(fac_max >= T::one()) || !fac_max.is_finite() {
            return Err(invalid("fac_max", fac_max, "finite and >= 1"));
        }
        if !(self.event_tol >= T::zero()) || !self.event_tol.is_finite() {
            return Err(invalid("event_tol", self.event_tol, "finite and >= 0"));
        }
        Ok(Checked {
            rtol,
            atol,
            h0: self.h0,
            h_max: self.h_max,
            max_steps: self.max_steps,
            beta,
            safety: self.safety,
            fac_min,
            fac_max,
            event_tol: self.event_tol,
        })
    }
}

/// Per-method defaults (Hairer's codes).
#[derive(Debug, Clone, Copy)]
pub(crate) struct MethodDefaults {
    pub beta: f64,
    pub fac_min: f64,
    pub fac_max: f64,
}

/// Validated options, tolerances expanded to vectors.
#[derive(Debug, Clone)]
pub(crate) struct Checked<T: Real, const N: usize> {
    pub rtol: SVector<T, N>,
    pub atol: SVector<T, N>,
    pub h0: Option<T>,
    pub h_max: Option<T>,
    pub max_steps: usize,
    pub beta: T,
    pub safety: T,
    pub fac_min: T,
    pub fac_max: T,
    pub event_tol: T,
}

fn invalid<T: Real>(name: &'static str, v: T, valid: &'static str) -> Error {
    Error::InvalidOption {
        name,
        value: format!("{}", v.to_f64()),
        valid,
    }
}

fn expand<T: Real, const N: usize>(name: &'static str, t: &Tol<T>) -> Result<SVector<T, N>> {
    match t {
        Tol::Scalar(x) => Ok(SVector::from_element(*x)),
        Tol::PerComponent(v) => {
            if v.len() != N {
                return Err(Error::InvalidOption {
                    name,
                    value: format!("vector of length {}", v.len()),
                    valid: "one tolerance per component (length = dimension N)",
                });
            }
            Ok(SVector::from_fn(|i, _| v[i]))
        }
    }
}
