//! Independent references for the tests of the transport and spectral
//! modules: Gauss-Legendre quadrature and bisection.
#![allow(dead_code)]

use nalgebra::SVector;
use std::f64::consts::PI;

/// Gauss-Legendre nodes and weights on `[0, 1]` (Newton on the Legendre
/// recurrence), for independent quadratures in the tests.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((0.5 * (1.0 - x), 0.5 * w));
    }
    out
}

/// `int_box f` by tensor Gauss-Legendre with `n` nodes per axis on each of
/// `panels` panels per axis.
pub fn box_integral<const D: usize>(
    f: &dyn Fn(&SVector<f64, D>) -> f64,
    lo: &[f64; D],
    hi: &[f64; D],
    n: usize,
    panels: usize,
) -> f64 {
    let gl = gauss_legendre(n);
    let per_axis: Vec<(f64, f64)> = (0..panels)
        .flat_map(|p| {
            gl.iter()
                .map(move |&(x, w)| ((p as f64 + x) / panels as f64, w / panels as f64))
        })
        .collect();
    let m = per_axis.len();
    let total = m.pow(D as u32);
    let mut s = 0.0;
    for flat in 0..total {
        let mut r = flat;
        let mut u = SVector::<f64, D>::zeros();
        let mut w = 1.0;
        for i in 0..D {
            let (x, wi) = per_axis[r % m];
            r /= m;
            u[i] = lo[i] + (hi[i] - lo[i]) * x;
            w *= wi * (hi[i] - lo[i]);
        }
        s += w * f(&u);
    }
    s
}

/// The root of an increasing function on `[0, 1]` by bisection to 1e-16.
pub fn bisect(f: impl Fn(f64) -> f64, target: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-16 {
            break;
        }
    }
    0.5 * (lo + hi)
}
