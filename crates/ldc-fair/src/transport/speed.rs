//! A transport along a unit-cube curve: the time-parametrised curve
//! `u(t) = T(y(t))` sampled fast, and its Riemannian speed profile
//! `v(t) = |DT(y) y'(t)|_g` with the efficiency `mean v / max v`
//! (docs/MATH.md section 7.1).

use super::{RouteWalker, Transport, TransportError};
use crate::FairError;
use ldc_core::simd::{dispatch, Kernel};
use ldc_core::{Budget, Par};
use ldc_cube::CubeCurve;
use ldc_metric::Metric;
use nalgebra::SVector;

/// Samples per walker block of [`Transport::map_curve`]: each block starts
/// its inversions cold at an index that is a multiple of this, so a sample's
/// value does not depend on where a call starts or on the threads.
pub const MAP_BLOCK: usize = 4096;

/// Options of [`Transport::speed_profile`].
#[derive(Debug, Clone)]
pub struct SpeedOptions {
    /// Arc length (time) of the unit-cube curve (default 100).
    pub length: f64,
    /// Equally spaced samples from `t = 0` to `t = length`, both included
    /// (default 100 000).
    pub samples: usize,
    /// Time and cancellation (work: one unit per sample).
    pub budget: Budget,
}

impl Default for SpeedOptions {
    fn default() -> Self {
        SpeedOptions {
            length: 100.0,
            samples: 100_000,
            budget: Budget::default(),
        }
    }
}

/// The Riemannian speed of the time-fair curve `T(y(t))`, `y` at unit speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedProfile {
    /// Mean speed over the samples (the time average).
    pub mean: f64,
    /// Largest sampled speed (a lower bound of the true maximum).
    pub max: f64,
    /// Smallest sampled speed.
    pub min: f64,
    /// `mean / max`: the share of its top speed a robot keeps on average
    /// (1 exactly when the curve is also length-fair).
    pub efficiency: f64,
    /// Samples taken.
    pub samples: usize,
}

/// Points of [`Transport::map_curve`] in level coordinates (`m` per
/// point): `ys` mapped into `zs`, the walker going on from its last point;
/// compiled for the best instruction set of the CPU
/// (`ldc_core::simd::dispatch`: AVX2 and fused multiply-add where present;
/// every point of every call takes the same path, so the samples stay
/// bitwise independent of threads and splits).
struct LevelBlock<'w, 'a> {
    walker: &'w mut RouteWalker<'a>,
    m: usize,
    ys: &'w [f64],
    zs: &'w mut [f64],
}

impl Kernel for LevelBlock<'_, '_> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        for (y, z) in self
            .ys
            .chunks_exact(self.m)
            .zip(self.zs.chunks_exact_mut(self.m))
        {
            self.walker.map_levels(y, z);
        }
    }
}

/// [`LevelBlock`] under [`dispatch`] (`m >= 1`); not generic, so the
/// walkers' SIMD code is compiled once (in this crate), whatever the
/// dimensions of the transports that call it.
pub(super) fn map_levels_block(walker: &mut RouteWalker<'_>, m: usize, ys: &[f64], zs: &mut [f64]) {
    dispatch(LevelBlock { walker, m, ys, zs });
}

impl<const D: usize> Transport<D> {
    /// `out[i] = T(y(ds (first + i)))` for the unit-cube curve `y`
    /// (samples from [`CubeCurve::fill_samples`]); blocks of [`MAP_BLOCK`]
    /// samples reuse each inversion as the next Newton start. Bitwise
    /// identical for every thread count and every `first`/length split.
    pub fn map_curve(
        &self,
        curve: &CubeCurve<D>,
        ds: f64,
        first: u64,
        out: &mut [SVector<f64, D>],
        par: Par,
    ) -> Result<(), FairError> {
        curve
            .fill_samples(ds, first, out)
            .map_err(TransportError::from)?;
        // Split at absolute indices that are multiples of MAP_BLOCK.
        let head = ((MAP_BLOCK as u64 - first % MAP_BLOCK as u64) % MAP_BLOCK as u64) as usize;
        let head = head.min(out.len());
        let (a, rest) = out.split_at_mut(head);
        let run = |chunk: &mut [SVector<f64, D>]| self.walker().map_block(&[], chunk);
        if !a.is_empty() {
            // Replay the block from its aligned start so that the warm
            // starts are those of a call starting there.
            let skip = (first % MAP_BLOCK as u64) as usize;
            let mut prefix = vec![SVector::<f64, D>::zeros(); skip];
            curve
                .fill_samples(ds, first - skip as u64, &mut prefix)
                .map_err(TransportError::from)?;
            self.walker().map_block(&prefix, a);
        }
        if par.is_parallel() && rest.len() > MAP_BLOCK {
            par.install(|| ldc_core::par::for_each_chunk_mut(rest, MAP_BLOCK, |_, c| run(c)))
                .map_err(|e| TransportError::Threads(e.to_string()))?;
        } else {
            rest.chunks_mut(MAP_BLOCK).for_each(run);
        }
        Ok(())
    }

    /// The speed profile of `T(y(t))` for the unit-cube curve `y` over
    /// `[0, opts.length]`: `v = |DT(y) y'|_g` with `g` the metric at `T(y)`.
    pub fn speed_profile<M: Metric<D>>(
        &self,
        metric: &M,
        curve: &CubeCurve<D>,
        opts: &SpeedOptions,
    ) -> Result<SpeedProfile, FairError> {
        if !(opts.length.is_finite() && opts.length > 0.0) {
            return Err(TransportError::Option {
                what: "length",
                value: opts.length.to_string(),
                valid: "a finite number > 0".into(),
            }
            .into());
        }
        if opts.samples < 2 {
            return Err(TransportError::Option {
                what: "samples",
                value: opts.samples.to_string(),
                valid: "at least 2".into(),
            }
            .into());
        }
        let meter = opts.budget.start();
        let mut walker = self.walker();
        let (mut sum, mut max, mut min) = (0.0, 0.0_f64, f64::INFINITY);
        let den = (opts.samples - 1) as f64;
        for i in 0..opts.samples {
            if i % 4096 == 0
                && let Some(s) = meter.check(i as u64)
            {
                return Err(TransportError::Budget {
                    stop: s.name(),
                    during: "sampling the speed profile",
                }
                .into());
            }
            let t = opts.length * i as f64 / den;
            let y = curve.position(t);
            let u = walker.map(&y);
            let v = self.jacobian_at(&y, &u) * curve.tangent(t);
            let speed = metric.speed(&u, &v);
            if !speed.is_finite() {
                return Err(FairError::Numerical(format!(
                    "speed is not finite at t = {t}, u = {:?}",
                    u.as_slice()
                )));
            }
            sum += speed;
            max = max.max(speed);
            min = min.min(speed);
        }
        let mean = sum / opts.samples as f64;
        Ok(SpeedProfile {
            mean,
            max,
            min,
            efficiency: if max > 0.0 { mean / max } else { 0.0 },
            samples: opts.samples,
        })
    }
}
