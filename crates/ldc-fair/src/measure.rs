//! Measuring fairness (docs/MATH.md section 3): does the length of a curve
//! inside a region track the region's share of the Riemannian volume?
//!
//! A curve is fair when, for every region `R`, its length fraction
//! `l(R) / L` tends to the volume share `V(R) / V` with
//! `V(R) = int_R sqrt(det g(u)) du` (paper eqs. 23-27). This module measures
//! both sides for any [`Metric`]:
//!
//! * [`Region`]: a closed box of the normalised parameter box `[0,1]^D`, and
//!   families of them ([`Region::bands`], [`Region::intersect`]).
//! * [`volume`], [`volume_share`]: `V(R)` and `V(R) / V` by tensor
//!   Gauss-Legendre quadrature over the axes the metric depends on, with an
//!   error estimate ([`ShareOptions`] states the accuracy).
//! * [`sample_fraction`], [`sample_fractions`]: the length fraction of a
//!   curve given by samples at equal Riemannian arc-length steps (the
//!   fraction of samples inside is a Riemann sum of `l(R) / L`; its error
//!   is about `ds` times the number of boundary crossings over `L`).
//! * [`polyline_fractions`]: the exact length fraction of a polyline in
//!   parameter space (Riemannian length of each clipped segment by
//!   adaptive Gauss-Kronrod).
//! * [`Comparison`]: shares against fractions and the worst error over a
//!   family of regions.
//!
//! ```
//! use ldc_fair::measure::{volume_share, Region, ShareOptions};
//! use ldc_metric::Torus;
//! // The outer half of the torus a = 2, b = 1 (tube angle within a quarter
//! // turn of the outer equator) has area share 1/2 + b / (pi a).
//! let outer = [
//!     Region::band(1, 0.0, 0.25).unwrap(),
//!     Region::band(1, 0.75, 1.0).unwrap(),
//! ];
//! let t = Torus::default();
//! let o = ShareOptions::default();
//! let share: f64 = outer.iter().map(|r| volume_share(&t, r, &o).unwrap().value).sum();
//! assert!((share - (0.5 + 1.0 / (2.0 * std::f64::consts::PI))).abs() < 1e-10);
//! ```

// `!(x > 0)` on purpose: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::FairError;
use ldc_core::geom::clip_interval;
use ldc_core::{Budget, Meter, Stop};
use ldc_metric::metric::{check_dependence, determinant};
use ldc_metric::{check_point, Dependence, Metric};
use ldc_ode::{gauss_kronrod, gauss_legendre, QuadOptions};
use nalgebra::SVector;

// ---------------------------------------------------------------- regions

/// A closed box `[lo, hi]` of the normalised parameter box `[0,1]^D`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region<const D: usize> {
    lo: [f64; D],
    hi: [f64; D],
}

impl<const D: usize> Region<D> {
    /// The box `[lo, hi]`: finite, `0 <= lo_i <= hi_i <= 1` on every axis.
    pub fn new(lo: [f64; D], hi: [f64; D]) -> Result<Self, FairError> {
        for axis in 0..D {
            let (a, b) = (lo[axis], hi[axis]);
            if !(a.is_finite() && b.is_finite() && 0.0 <= a && a <= b && b <= 1.0) {
                return Err(FairError::Region { axis, lo: a, hi: b });
            }
        }
        Ok(Region { lo, hi })
    }

    /// The whole parameter box `[0,1]^D`.
    pub fn whole() -> Self {
        Region {
            lo: [0.0; D],
            hi: [1.0; D],
        }
    }

    /// The slab `lo <= u_axis <= hi` (every other axis whole).
    pub fn band(axis: usize, lo: f64, hi: f64) -> Result<Self, FairError> {
        if axis >= D {
            return Err(FairError::Argument {
                what: "band axis",
                value: axis as f64,
                valid: "must be a 0-based axis below the dimension",
            });
        }
        let mut r = Self::whole();
        r.lo[axis] = lo;
        r.hi[axis] = hi;
        Self::new(r.lo, r.hi)
    }

    /// `n >= 1` equal bands along `axis`: `[k/n, (k+1)/n]`, `k = 0..n`.
    pub fn bands(axis: usize, n: usize) -> Result<Vec<Self>, FairError> {
        if n == 0 {
            return Err(FairError::Argument {
                what: "number of bands",
                value: 0.0,
                valid: "must be at least 1",
            });
        }
        (0..n)
            .map(|k| Self::band(axis, k as f64 / n as f64, (k + 1) as f64 / n as f64))
            .collect()
    }

    /// The intersection with `other`, `None` when it is empty or has no
    /// volume.
    pub fn intersect(&self, other: &Self) -> Option<Self> {
        let mut r = *self;
        for i in 0..D {
            r.lo[i] = self.lo[i].max(other.lo[i]);
            r.hi[i] = self.hi[i].min(other.hi[i]);
            if !(r.lo[i] < r.hi[i]) {
                return None;
            }
        }
        Some(r)
    }

    /// Lower corner.
    pub fn lo(&self) -> &[f64; D] {
        &self.lo
    }

    /// Upper corner.
    pub fn hi(&self) -> &[f64; D] {
        &self.hi
    }

    /// Whether `u` lies in the closed box.
    pub fn contains(&self, u: &SVector<f64, D>) -> bool {
        (0..D).all(|i| self.lo[i] <= u[i] && u[i] <= self.hi[i])
    }

    /// Volume in the parameters (Lebesgue measure), `prod (hi_i - lo_i)`.
    pub fn lebesgue(&self) -> f64 {
        (0..D).map(|i| self.hi[i] - self.lo[i]).product()
    }
}

// ---------------------------------------------------------------- volumes

/// Options of [`volume`] and [`volume_share`].
#[derive(Debug, Clone)]
pub struct ShareOptions {
    /// Relative accuracy of each volume: the quadrature doubles its panels
    /// per axis until two levels agree to `rel_tol` (default `1e-10`).
    pub rel_tol: f64,
    /// Gauss-Legendre nodes per panel and axis (default 8, at most 64).
    pub nodes: usize,
    /// Limits; one unit of work is one evaluation of the metric tensor.
    /// Default: `Budget::work(10_000_000)`.
    pub budget: Budget,
}

impl Default for ShareOptions {
    fn default() -> Self {
        ShareOptions {
            rel_tol: 1e-10,
            nodes: 8,
            budget: Budget::work(10_000_000),
        }
    }
}

impl ShareOptions {
    fn check(&self) -> Result<(), FairError> {
        if !(self.rel_tol > 0.0 && self.rel_tol < 1.0) {
            return Err(FairError::Argument {
                what: "rel_tol",
                value: self.rel_tol,
                valid: "must lie in (0, 1)",
            });
        }
        if !(1..=64).contains(&self.nodes) {
            return Err(FairError::Argument {
                what: "nodes",
                value: self.nodes as f64,
                valid: "1..=64 Gauss-Legendre nodes per panel",
            });
        }
        Ok(())
    }
}

/// A Riemannian volume `int_R sqrt(det g) du` with its error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Volume {
    /// The estimate (the finest level computed).
    pub value: f64,
    /// Estimated absolute error: the change from the previous level (an
    /// overestimate once the rule converges; 0 for a constant density).
    pub error: f64,
    /// Tensor evaluations used.
    pub evals: u64,
    /// Whether `error <= rel_tol * value` was reached.
    pub converged: bool,
    /// Why the quadrature stopped early, if it did.
    pub stop: Option<Stop>,
}

/// A volume share `V(R) / V` with its error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Share {
    /// The estimate.
    pub value: f64,
    /// Estimated absolute error (from both volumes' estimates).
    pub error: f64,
    /// Whether both volumes converged.
    pub converged: bool,
    /// Why a quadrature stopped early, if one did.
    pub stop: Option<Stop>,
}

/// The axes the density can vary along, from the (checked) dependence.
fn varying_axes<M: Metric<D>, const D: usize>(metric: &M) -> Result<Vec<usize>, FairError> {
    check_dependence(metric)?;
    Ok(match metric.dependence() {
        Dependence::Constant => Vec::new(),
        Dependence::One(k) => vec![k],
        Dependence::Several => (0..D).collect(),
    })
}

/// One tensor Gauss-Legendre level: `p` panels per varying axis.
fn level<M: Metric<D>, const D: usize>(
    metric: &M,
    region: &Region<D>,
    axes: &[usize],
    rule: &(Vec<f64>, Vec<f64>),
    p: usize,
) -> Result<f64, FairError> {
    let (x, w) = rule;
    let per_axis = p * x.len();
    let total = per_axis.pow(axes.len() as u32);
    let mut base = SVector::<f64, D>::zeros();
    let mut width_rest = 1.0;
    for i in 0..D {
        base[i] = 0.5 * (region.lo[i] + region.hi[i]);
        if !axes.contains(&i) {
            width_rest *= region.hi[i] - region.lo[i];
        }
    }
    let mut sum = 0.0;
    for idx in 0..total {
        let mut r = idx;
        let mut u = base;
        let mut weight = width_rest;
        for &ax in axes {
            let j = r % per_axis;
            r /= per_axis;
            let (panel, node) = (j / x.len(), j % x.len());
            let h = (region.hi[ax] - region.lo[ax]) / p as f64;
            let a = region.lo[ax] + panel as f64 * h;
            u[ax] = (a + 0.5 * h * (x[node] + 1.0)).clamp(0.0, 1.0);
            weight *= 0.5 * h * w[node];
        }
        let g = metric.checked_tensor(&u)?;
        sum += weight * determinant(&g).max(0.0).sqrt();
    }
    Ok(sum)
}

fn volume_with<M: Metric<D>, const D: usize>(
    metric: &M,
    region: &Region<D>,
    axes: &[usize],
    opts: &ShareOptions,
    meter: &Meter,
    evals: &mut u64,
) -> Result<Volume, FairError> {
    let rule = gauss_legendre(opts.nodes)?;
    let cost = |p: usize| ((p * opts.nodes) as u64).saturating_pow(axes.len() as u32);
    let mut prev: Option<f64> = None;
    let mut p = 1usize;
    loop {
        let need = cost(p);
        if let Some(stop) = meter.check(evals.saturating_add(need)) {
            return match prev {
                Some(v) => Ok(Volume {
                    value: v,
                    error: f64::INFINITY,
                    evals: *evals,
                    converged: false,
                    stop: Some(stop),
                }),
                None => Err(FairError::ShareBudget {
                    axes: axes.len(),
                    evals: need,
                    stop: stop.name(),
                }),
            };
        }
        let v = level(metric, region, axes, &rule, p)?;
        *evals += need;
        if axes.is_empty() {
            return Ok(Volume {
                value: v,
                error: 0.0,
                evals: *evals,
                converged: true,
                stop: None,
            });
        }
        if let Some(pv) = prev {
            let diff = (v - pv).abs();
            if diff <= opts.rel_tol * v.abs() {
                return Ok(Volume {
                    value: v,
                    error: diff,
                    evals: *evals,
                    converged: true,
                    stop: None,
                });
            }
        }
        prev = Some(v);
        p *= 2;
    }
}

/// The Riemannian volume `int_R sqrt(det g(u)) du` of a region (paper
/// eq. 26), by tensor Gauss-Legendre quadrature over the axes the metric
/// depends on (checked: [`check_dependence`]); the others contribute their
/// width. Every tensor is checked (finite, symmetric, positive definite).
pub fn volume<M: Metric<D>, const D: usize>(
    metric: &M,
    region: &Region<D>,
    opts: &ShareOptions,
) -> Result<Volume, FairError> {
    opts.check()?;
    let axes = varying_axes(metric)?;
    let meter = opts.budget.start();
    volume_with(metric, region, &axes, opts, &meter, &mut 0)
}

/// The share `V(R) / V` of a region in the Riemannian volume of the whole
/// parameter box, with an error estimate. The budget covers both volumes.
pub fn volume_share<M: Metric<D>, const D: usize>(
    metric: &M,
    region: &Region<D>,
    opts: &ShareOptions,
) -> Result<Share, FairError> {
    opts.check()?;
    let axes = varying_axes(metric)?;
    let meter = opts.budget.start();
    let mut evals = 0;
    let total = volume_with(metric, &Region::whole(), &axes, opts, &meter, &mut evals)?;
    let part = volume_with(metric, region, &axes, opts, &meter, &mut evals)?;
    if !(total.value > 0.0) {
        return Err(FairError::Numerical(format!(
            "{}: the total volume is {}, not positive",
            metric.describe(),
            total.value
        )));
    }
    let value = part.value / total.value;
    Ok(Share {
        value,
        error: part.error / total.value + value * total.error / total.value,
        converged: part.converged && total.converged,
        stop: total.stop.or(part.stop),
    })
}

// ---------------------------------------------------------------- fractions

/// The fraction of `samples` for which `inside` holds: the length fraction
/// of a region when the samples are at equal steps of arc length (any
/// region, e.g. one of the embedding). Fails on an empty sample.
pub fn sample_fraction<P, I, F>(samples: I, inside: F) -> Result<f64, FairError>
where
    I: IntoIterator<Item = P>,
    F: Fn(&P) -> bool,
{
    let (mut n, mut k) = (0usize, 0usize);
    for s in samples {
        n += 1;
        k += usize::from(inside(&s));
    }
    if n == 0 {
        return Err(FairError::Argument {
            what: "number of samples",
            value: 0.0,
            valid: "a length fraction needs at least one sample",
        });
    }
    Ok(k as f64 / n as f64)
}

/// [`sample_fraction`] of each region for samples in the parameters.
pub fn sample_fractions<const D: usize>(
    samples: &[SVector<f64, D>],
    regions: &[Region<D>],
) -> Result<Vec<f64>, FairError> {
    regions
        .iter()
        .map(|r| sample_fraction(samples, |u: &&SVector<f64, D>| r.contains(u)))
        .collect()
}

/// Riemannian length `int sqrt(v^T g(a + t v) v) dt` of the segment `a -> b`
/// (`v = b - a`) over the parameter interval `[t0, t1]`.
fn segment_length<M: Metric<D>, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
    b: &SVector<f64, D>,
    (t0, t1): (f64, f64),
) -> Result<f64, FairError> {
    let v = b - a;
    if t1 <= t0 || v.iter().all(|x| *x == 0.0) {
        return Ok(0.0);
    }
    let opts = QuadOptions::tol(0.0, 1e-12);
    let r = gauss_kronrod(
        |t| {
            let u = (a + v * t).map(|x| x.clamp(0.0, 1.0));
            metric.speed(&u, &v)
        },
        t0,
        t1,
        &opts,
    )?;
    Ok(r.value)
}

/// Length fractions `l(R) / L` of a polyline in the parameters (segments
/// `[a, b]`, each inside `[0,1]^D`; consecutive segments need not join, so
/// wrap-around jumps are allowed), with Riemannian lengths by adaptive
/// Gauss-Kronrod on each segment clipped to each region (relative accuracy
/// about `1e-12`).
pub fn polyline_fractions<M: Metric<D>, const D: usize>(
    metric: &M,
    segments: &[[SVector<f64, D>; 2]],
    regions: &[Region<D>],
) -> Result<Vec<f64>, FairError> {
    let mut total = 0.0;
    for [a, b] in segments {
        check_point(a)?;
        check_point(b)?;
        total += segment_length(metric, a, b, (0.0, 1.0))?;
    }
    if !(total > 0.0) {
        return Err(FairError::Argument {
            what: "polyline length",
            value: total,
            valid: "a length fraction needs a polyline of positive length",
        });
    }
    regions
        .iter()
        .map(|r| {
            let mut inside = 0.0;
            for [a, b] in segments {
                if let Some(t) = clip_interval(a.as_slice(), b.as_slice(), &r.lo, &r.hi) {
                    inside += segment_length(metric, a, b, t)?;
                }
            }
            Ok(inside / total)
        })
        .collect()
}

// ---------------------------------------------------------------- comparison

/// The region where a length fraction is furthest from its share.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Worst {
    /// Index of the region.
    pub index: usize,
    /// `|fraction - share|`.
    pub error: f64,
    /// Its share.
    pub share: f64,
    /// Its length fraction.
    pub fraction: f64,
}

/// Volume shares against length fractions over a family of regions.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    shares: Vec<f64>,
    fractions: Vec<f64>,
}

impl Comparison {
    /// Pair shares with fractions (same non-zero length, finite values).
    pub fn new(shares: Vec<f64>, fractions: Vec<f64>) -> Result<Self, FairError> {
        if shares.is_empty() || shares.len() != fractions.len() {
            return Err(FairError::Argument {
                what: "number of fractions",
                value: fractions.len() as f64,
                valid: "must equal the number of shares, and be at least 1",
            });
        }
        if let Some(x) = shares.iter().chain(&fractions).find(|x| !x.is_finite()) {
            return Err(FairError::Argument {
                what: "share or fraction",
                value: *x,
                valid: "must be finite",
            });
        }
        Ok(Comparison { shares, fractions })
    }

    /// The shares.
    pub fn shares(&self) -> &[f64] {
        &self.shares
    }

    /// The fractions.
    pub fn fractions(&self) -> &[f64] {
        &self.fractions
    }

    /// `fraction - share` per region.
    pub fn errors(&self) -> Vec<f64> {
        self.fractions
            .iter()
            .zip(&self.shares)
            .map(|(f, s)| f - s)
            .collect()
    }

    /// The worst region (the first one on ties).
    pub fn worst(&self) -> Worst {
        let mut w = Worst {
            index: 0,
            error: -1.0,
            share: self.shares[0],
            fraction: self.fractions[0],
        };
        for (i, (&s, &f)) in self.shares.iter().zip(&self.fractions).enumerate() {
            if (f - s).abs() > w.error {
                w = Worst {
                    index: i,
                    error: (f - s).abs(),
                    share: s,
                    fraction: f,
                };
            }
        }
        w
    }
}

/// Shares of `regions` by quadrature against the fractions of `samples`
/// (equal Riemannian arc-length steps, in the parameters). Fails if a share
/// does not converge within the options' budget.
pub fn compare<M: Metric<D>, const D: usize>(
    metric: &M,
    samples: &[SVector<f64, D>],
    regions: &[Region<D>],
    opts: &ShareOptions,
) -> Result<Comparison, FairError> {
    let mut shares = Vec::with_capacity(regions.len());
    for (index, r) in regions.iter().enumerate() {
        let s = volume_share(metric, r, opts)?;
        if !s.converged {
            return Err(FairError::ShareNotConverged {
                index,
                value: s.value,
                error: s.error,
                stop: s.stop.map_or("accuracy", Stop::name),
            });
        }
        shares.push(s.value);
    }
    Comparison::new(shares, sample_fractions(samples, regions)?)
}

#[cfg(test)]
#[path = "measure_tests.rs"]
mod tests;
