//! The ergodic metric of Mathew and Mezic (docs/MATH.md section 2.3).
//!
//! On `[0,1]^d` with the cosine basis `f_k(x) = prod_i cos(k_i pi x_i) / h_k`
//! (`h_k` normalises `f_k` to unit L2 norm: `1/h_k = sqrt(2)^#{i: k_i > 0}`),
//! `c_k` the average of `f_k` over the points (or along the curve by arc
//! length) and the uniform target (`mu_0 = 1`, others 0):
//! `Phi^2 = sum_k Lambda_k (c_k - mu_k)^2`, `Lambda_k = (1 + |k|^2)^(-(d+1)/2)`
//! (the paper's weights), `k_i in 0..modes`.
//!
//! For a segment `x(t) = p + t v`, `t in [0,1]`, the average of a product of
//! cosines is exact: `prod_i cos(theta_i) = 2^(1-m) sum_sigma cos(sum_i sigma_i theta_i)`
//! over sign patterns with `sigma_1 = +1`, and
//! `int_0^1 cos(alpha + beta t) dt = cos(alpha + beta/2) sinc(beta/2)`.

use crate::{DiscrepancyError, PointSet, Polyline};
use ldc_core::sum::DdSum;
use ldc_core::Par;
use std::f64::consts::PI;

/// Parameters of the ergodic metric.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ErgodicParams {
    /// Number of modes per axis: `k_i in 0..modes` (default 10).
    pub modes: usize,
}

impl Default for ErgodicParams {
    fn default() -> Self {
        ErgodicParams { modes: 10 }
    }
}

/// Largest number of coefficients `modes^d` accepted.
pub const MAX_COEFFICIENTS: usize = 1 << 22;

fn check(d: usize, p: ErgodicParams) -> Result<usize, DiscrepancyError> {
    if p.modes == 0 {
        return Err(DiscrepancyError::InvalidParameter {
            name: "modes",
            value: "0".into(),
            valid: "at least 1 mode per axis",
        });
    }
    let mut total = 1usize;
    for _ in 0..d {
        total = total.saturating_mul(p.modes);
    }
    if total > MAX_COEFFICIENTS {
        return Err(DiscrepancyError::InvalidParameter {
            name: "modes",
            value: format!("{} (modes^d = {} coefficients)", p.modes, total),
            valid: "modes^d must not exceed 4194304 coefficients",
        });
    }
    Ok(total)
}

fn multi_index(mut idx: usize, modes: usize, d: usize, k: &mut [usize]) {
    for slot in k.iter_mut().take(d) {
        *slot = idx % modes;
        idx /= modes;
    }
}

fn combine(coeffs: &[f64], modes: usize, d: usize) -> f64 {
    let mut k = vec![0usize; d];
    let mut s = DdSum::new();
    for (idx, &c) in coeffs.iter().enumerate() {
        multi_index(idx, modes, d, &mut k);
        let k2: usize = k.iter().map(|x| x * x).sum();
        let lambda = (1.0 + k2 as f64).powf(-(d as f64 + 1.0) / 2.0);
        let diff = if idx == 0 { c - 1.0 } else { c };
        s.add(lambda * diff * diff);
    }
    s.value().to_f64()
}

fn map_coeffs(
    total: usize,
    par: Par,
    f: impl Fn(usize) -> f64 + Sync + Send,
) -> Result<Vec<f64>, DiscrepancyError> {
    Ok(par.install(|| par.map((0..total).collect(), &f))?)
}

/// `Phi^2` of a point set (each point weighs `1/n`).
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{ergodic_points, ErgodicParams, PointSet};
/// // One point: c_0 = 1, every other c_k = prod sqrt2 cos(k_i pi x_i).
/// let p = PointSet::new(vec![0.5], 1).unwrap();
/// let phi2 = ergodic_points(&p, ErgodicParams { modes: 3 }, Par::Seq).unwrap();
/// // k = 1: cos(pi/2) = 0; k = 2: sqrt2 cos(pi) = -sqrt2, weight 5^-1.
/// assert!((phi2 - 2.0 / 5.0).abs() < 1e-15);
/// ```
pub fn ergodic_points(
    points: &PointSet,
    params: ErgodicParams,
    par: Par,
) -> Result<f64, DiscrepancyError> {
    let d = points.d();
    let m = params.modes;
    let total = check(d, params)?;
    // table[(j*d + i)*m + k] = f_k factor of coordinate i of point j
    let mut table = vec![0.0; points.n() * d * m];
    for (j, p) in points.iter().enumerate() {
        for (i, &x) in p.iter().enumerate() {
            for k in 0..m {
                table[(j * d + i) * m + k] = if k == 0 {
                    1.0
                } else {
                    std::f64::consts::SQRT_2 * (k as f64 * PI * x).cos()
                };
            }
        }
    }
    let n = points.n();
    let coeffs = map_coeffs(total, par, |idx| {
        let mut k = vec![0usize; d];
        multi_index(idx, m, d, &mut k);
        let mut s = DdSum::new();
        for j in 0..n {
            let mut prod = 1.0;
            for (i, &ki) in k.iter().enumerate() {
                prod *= table[(j * d + i) * m + ki];
            }
            s.add(prod);
        }
        s.value().to_f64() / n as f64
    })?;
    Ok(combine(&coeffs, m, d))
}

fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// `Phi^2` of a polyline, each segment integrated exactly (weight = length / L).
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{ergodic_polyline, ErgodicParams, Polyline, PointSet};
/// let diag = Polyline::from_vertices(&PointSet::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap()).unwrap();
/// let phi2 = ergodic_polyline(&diag, ErgodicParams::default(), Par::Seq).unwrap();
/// assert!((phi2 - 0.25336390784746216).abs() < 1e-15);
/// ```
pub fn ergodic_polyline(
    curve: &Polyline,
    params: ErgodicParams,
    par: Par,
) -> Result<f64, DiscrepancyError> {
    curve.check_nonempty()?;
    let d = curve.d();
    let m = params.modes;
    let total = check(d, params)?;
    let l = curve.length();
    let coeffs = map_coeffs(total, par, |idx| {
        let mut k = vec![0usize; d];
        multi_index(idx, m, d, &mut k);
        let active: Vec<usize> = (0..d).filter(|&i| k[i] > 0).collect();
        let na = active.len();
        let norm = std::f64::consts::SQRT_2.powi(na as i32);
        let mut s = DdSum::new();
        for seg in 0..curve.segments() {
            let (p, q) = (curve.start(seg), curve.end(seg));
            let avg = if na == 0 {
                1.0
            } else {
                // sum over sign patterns of the active axes with the first sign +1
                let mut acc = 0.0;
                for pattern in 0..(1usize << (na - 1)) {
                    let (mut alpha, mut beta) = (0.0, 0.0);
                    for (pos, &i) in active.iter().enumerate() {
                        let sign = if pos > 0 && (pattern >> (pos - 1)) & 1 == 1 {
                            -1.0
                        } else {
                            1.0
                        };
                        let w = sign * k[i] as f64 * PI;
                        alpha += w * p[i];
                        beta += w * (q[i] - p[i]);
                    }
                    acc += (alpha + 0.5 * beta).cos() * sinc(0.5 * beta);
                }
                acc * 0.5f64.powi(na as i32 - 1)
            };
            s.add(curve.segment_length(seg) * norm * avg);
        }
        s.value().to_f64() / l
    })?;
    Ok(combine(&coeffs, m, d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn diagonal_reference_and_closed_form() {
        let diag =
            Polyline::from_vertices(&PointSet::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap()).unwrap();
        let v = ergodic_polyline(&diag, ErgodicParams::default(), Par::Seq).unwrap();
        // closed form: c_k = 1 iff k1 = k2 > 0, so Phi^2 = sum_{k=1}^{9} (1 + 2k^2)^(-3/2)
        let closed: f64 = (1..10)
            .map(|k| (1.0 + 2.0 * (k * k) as f64).powf(-1.5))
            .sum();
        assert_relative_eq!(v, closed, max_relative = 1e-14);
        assert_relative_eq!(v, 0.25336390784746216, max_relative = 1e-14);
    }

    #[test]
    fn polyline_matches_dense_midpoint_sampling() {
        // 3D zig-zag: the midpoint rule with many samples converges (O(h^2)) to the exact value.
        let verts = vec![0.1, 0.2, 0.3, 0.9, 0.4, 0.8, 0.3, 0.95, 0.1, 0.6, 0.05, 0.7];
        let v = PointSet::new(verts.clone(), 3).unwrap();
        let c = Polyline::from_vertices(&v).unwrap();
        let params = ErgodicParams { modes: 5 };
        let exact = ergodic_polyline(&c, params, Par::threads_n(2)).unwrap();
        let mut samples = vec![];
        let h = 1e-4;
        for s in 0..c.segments() {
            let (p, q) = (c.start(s), c.end(s));
            let m = (c.segment_length(s) / h).round() as usize;
            for j in 0..m {
                let t = (j as f64 + 0.5) / m as f64;
                samples.extend((0..3).map(|i| p[i] + t * (q[i] - p[i])));
            }
        }
        // uniform per-length sampling only if each segment's step is equal; close enough at h
        let pts = PointSet::new(samples, 3).unwrap();
        let approx = ergodic_points(&pts, params, Par::Seq).unwrap();
        assert_relative_eq!(exact, approx, max_relative = 1e-4);
        let seq = ergodic_polyline(&c, params, Par::Seq).unwrap();
        assert_eq!(seq.to_bits(), exact.to_bits());
    }
}
