//! Quadrature: adaptive Gauss-Kronrod (G7K15) and tanh-sinh.
//!
//! The fairness inverse map (docs/MATH.md sections 4.3-4.4, `w(h) = int dw/dh dh`) is
//! integrated up to points where the ODE's right-hand side is singular;
//! [`tanh_sinh`] handles integrable endpoint singularities, [`gauss_kronrod`]
//! smooth integrands.

use crate::{Error, Result};
use std::collections::BinaryHeap;

/// Options of the quadrature routines.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadOptions {
    /// Absolute error target.
    pub abs_tol: f64,
    /// Relative error target.
    pub rel_tol: f64,
    /// Largest number of function evaluations.
    pub max_evals: usize,
}

impl Default for QuadOptions {
    fn default() -> Self {
        QuadOptions {
            abs_tol: 1e-14,
            rel_tol: 1e-12,
            max_evals: 100_000,
        }
    }
}

impl QuadOptions {
    /// Default options with the given absolute and relative tolerances.
    pub fn tol(abs_tol: f64, rel_tol: f64) -> Self {
        QuadOptions {
            abs_tol,
            rel_tol,
            ..Self::default()
        }
    }

    fn check(&self) -> Result<()> {
        if !(self.abs_tol >= 0.0) || !self.abs_tol.is_finite() {
            return Err(Error::InvalidOption {
                name: "abs_tol",
                value: format!("{}", self.abs_tol),
                valid: "finite and >= 0",
            });
        }
        if !(self.rel_tol >= 0.0) || !self.rel_tol.is_finite() {
            return Err(Error::InvalidOption {
                name: "rel_tol",
                value: format!("{}", self.rel_tol),
                valid: "finite and >= 0",
            });
        }
        if self.abs_tol <= 0.0 && self.rel_tol < 5e-15 {
            return Err(Error::InvalidOption {
                name: "rel_tol",
                value: format!("{}", self.rel_tol),
                valid: ">= 5e-15 when abs_tol = 0",
            });
        }
        if self.max_evals < 15 {
            return Err(Error::InvalidOption {
                name: "max_evals",
                value: format!("{}", self.max_evals),
                valid: ">= 15",
            });
        }
        Ok(())
    }
}

/// An integral with its error estimate and cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integral {
    /// The estimate.
    pub value: f64,
    /// Estimated absolute error.
    pub error: f64,
    /// Function evaluations used.
    pub evals: usize,
}

// Kronrod nodes (descending, last is 0) and weights of the 15-point rule,
// Gauss weights of the embedded 7-point rule (QUADPACK qk15).
#[allow(clippy::excessive_precision)]
const XGK: [f64; 8] = [
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.000000000000000000000000000000000,
];
#[allow(clippy::excessive_precision)]
const WGK: [f64; 8] = [
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714,
];
#[allow(clippy::excessive_precision)]
const WG: [f64; 4] = [
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327,
];

/// One G7K15 panel on `[a, b]`: (Kronrod value, QUADPACK error estimate).
fn gk15(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64) -> Result<(f64, f64)> {
    let c = 0.5 * (a + b);
    let hl = 0.5 * (b - a);
    let fc = f(c);
    if !fc.is_finite() {
        return Err(Error::NonFiniteValue { x: c });
    }
    let mut resg = fc * WG[3];
    let mut resk = fc * WGK[7];
    let mut fv1 = [0.0; 7];
    let mut fv2 = [0.0; 7];
    for j in 0..7 {
        let dx = hl * XGK[j];
        let (x1, x2) = (c - dx, c + dx);
        let (f1, f2) = (f(x1), f(x2));
        if !f1.is_finite() {
            return Err(Error::NonFiniteValue { x: x1 });
        }
        if !f2.is_finite() {
            return Err(Error::NonFiniteValue { x: x2 });
        }
        fv1[j] = f1;
        fv2[j] = f2;
        resk += WGK[j] * (f1 + f2);
        if j % 2 == 1 {
            resg += WG[j / 2] * (f1 + f2);
        }
    }
    let reskh = resk * 0.5;
    let mut resasc = WGK[7] * (fc - reskh).abs();
    for j in 0..7 {
        resasc += WGK[j] * ((fv1[j] - reskh).abs() + (fv2[j] - reskh).abs());
    }
    let result = resk * hl;
    resasc *= hl.abs();
    let mut err = ((resk - resg) * hl).abs();
    if resasc != 0.0 && err != 0.0 {
        err = resasc * (200.0 * err / resasc).powf(1.5).min(1.0);
    }
    // QUADPACK: the error cannot be resolved below round-off of the result.
    let resabs = result.abs();
    if resabs > f64::MIN_POSITIVE / (50.0 * f64::EPSILON) {
        err = err.max(50.0 * f64::EPSILON * resabs);
    }
    Ok((result, err))
}

#[derive(PartialEq)]
struct Panel {
    a: f64,
    b: f64,
    value: f64,
    error: f64,
}
impl Eq for Panel {}
impl PartialOrd for Panel {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Panel {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.error.total_cmp(&other.error)
    }
}

/// Globally adaptive Gauss-Kronrod (G7K15) quadrature of `f` over `[a, b]`
/// (QUADPACK `qag` strategy: bisect the panel with the largest error until
/// the summed error estimate meets `max(abs_tol, rel_tol |I|)`).
///
/// ```
/// use ldc_ode::{gauss_kronrod, QuadOptions};
/// let r = gauss_kronrod(|x: f64| x.sin(), 0.0, std::f64::consts::PI, &QuadOptions::default()).unwrap();
/// assert!((r.value - 2.0).abs() < 1e-13);
/// ```
pub fn gauss_kronrod<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    opts: &QuadOptions,
) -> Result<Integral> {
    gauss_kronrod_dyn(&mut f, a, b, opts)
}

/// [`gauss_kronrod`] with the integrand behind a pointer: compiled once,
/// not once per closure (a virtual call per evaluation is small beside an
/// integrand worth adaptive quadrature).
#[allow(clippy::float_cmp)] // `a == b`: an exactly empty interval
fn gauss_kronrod_dyn(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    opts: &QuadOptions,
) -> Result<Integral> {
    opts.check()?;
    if !a.is_finite() || !b.is_finite() {
        return Err(Error::InvalidInput(format!(
            "interval [{a}, {b}] must be finite"
        )));
    }
    if a == b {
        return Ok(Integral {
            value: 0.0,
            error: 0.0,
            evals: 0,
        });
    }
    let (v, e) = gk15(f, a, b)?;
    let mut evals = 15;
    let mut heap = BinaryHeap::new();
    heap.push(Panel {
        a,
        b,
        value: v,
        error: e,
    });
    let (mut total, mut total_err) = (v, e);
    loop {
        // the error cannot be resolved below the round-off floor of the panels
        let target = opts
            .abs_tol
            .max(opts.rel_tol * total.abs())
            .max(100.0 * f64::EPSILON * total.abs());
        if total_err <= target {
            // re-sum for accuracy (running sums drift)
            let value: f64 = heap.iter().map(|p| p.value).sum();
            let error: f64 = heap.iter().map(|p| p.error).sum();
            return Ok(Integral {
                value,
                error,
                evals,
            });
        }
        if evals + 30 > opts.max_evals {
            return Err(Error::QuadNotConverged {
                estimate: total,
                error: total_err,
                evals,
            });
        }
        let Some(p) = heap.pop() else {
            return Err(Error::QuadNotConverged {
                estimate: total,
                error: total_err,
                evals,
            });
        };
        let m = 0.5 * (p.a + p.b);
        if !(m > p.a.min(p.b) && m < p.a.max(p.b)) {
            // cannot bisect further: the panel is at floating-point resolution
            return Err(Error::QuadNotConverged {
                estimate: total,
                error: total_err,
                evals,
            });
        }
        let (v1, e1) = gk15(f, p.a, m)?;
        let (v2, e2) = gk15(f, m, p.b)?;
        evals += 30;
        total += v1 + v2 - p.value;
        total_err += e1 + e2 - p.error;
        heap.push(Panel {
            a: p.a,
            b: m,
            value: v1,
            error: e1,
        });
        heap.push(Panel {
            a: m,
            b: p.b,
            value: v2,
            error: e2,
        });
    }
}

/// Tanh-sinh (double exponential) quadrature of `f` over `[a, b]`, robust
/// to integrable singularities at the end points (Takahasi & Mori 1974).
///
/// `f` receives `(x, da, db)`: the point and its distances to `a` and `b`
/// computed without cancellation, so an integrand like `1/sqrt(x - a)` can
/// use `da` directly (very close to an end point `x` itself may round onto
/// it, while `da`, `db` stay exact and positive). The step size is
/// halved until two levels agree to the tolerance.
///
/// ```
/// use ldc_ode::{tanh_sinh, QuadOptions};
/// // int_0^1 dx / sqrt(x) = 2, singular at 0
/// let r = tanh_sinh(|_x, da, _db| 1.0 / da.sqrt(), 0.0, 1.0, &QuadOptions::tol(0.0, 1e-12)).unwrap();
/// assert!((r.value - 2.0).abs() < 1e-11);
/// ```
#[allow(clippy::float_cmp)] // `a == b`: an exactly empty interval
pub fn tanh_sinh<F: FnMut(f64, f64, f64) -> f64>(
    mut f: F,
    a: f64,
    b: f64,
    opts: &QuadOptions,
) -> Result<Integral> {
    opts.check()?;
    if !a.is_finite() || !b.is_finite() {
        return Err(Error::InvalidInput(format!(
            "interval [{a}, {b}] must be finite"
        )));
    }
    if a == b {
        return Ok(Integral {
            value: 0.0,
            error: 0.0,
            evals: 0,
        });
    }
    let (lo, hi, sign) = if a < b { (a, b, 1.0) } else { (b, a, -1.0) };
    let half = 0.5 * (hi - lo);
    let pi2 = std::f64::consts::FRAC_PI_2;
    let mut evals = 0usize;
    // Sum over t = k h of w(t) [f(x(t)) + f(x(-t))] for k in `ks`;
    // stops where the weights and distances underflow.
    let sum_level =
        |f: &mut F, h: f64, start: usize, stride: usize, evals: &mut usize| -> Result<f64> {
            let mut s = 0.0;
            let mut k = start;
            loop {
                let t = k as f64 * h;
                let u = pi2 * t.sinh();
                // distance from the nearer end point: half * (1 - tanh u) = hi-lo / (1 + e^{2u})
                let e2u = (2.0 * u).exp();
                let d = (hi - lo) / (1.0 + e2u);
                let w = half * pi2 * t.cosh() / (u.cosh() * u.cosh());
                if !(d > 0.0) || !w.is_finite() || w == 0.0 {
                    break;
                }
                let xr = hi - d; // near hi
                let xl = lo + d; // near lo
                let mut term = 0.0;
                // x may round onto an end point; the distances stay exact
                {
                    let fr = f(xr, xr - lo, d);
                    *evals += 1;
                    if !fr.is_finite() {
                        return Err(Error::NonFiniteValue { x: xr });
                    }
                    term += fr;
                }
                if k > 0 {
                    let fl = f(xl, d, hi - xl);
                    *evals += 1;
                    if !fl.is_finite() {
                        return Err(Error::NonFiniteValue { x: xl });
                    }
                    term += fl;
                }
                let contrib = w * term;
                s += contrib;
                if k > 6 && contrib.abs() <= f64::EPSILON * 1e-3 * s.abs() {
                    break;
                }
                k += stride;
                if k > 1_000_000 {
                    break;
                }
            }
            Ok(s)
        };
    let mut h = 1.0;
    let mut sum = sum_level(&mut f, h, 0, 1, &mut evals)?;
    let mut prev = sum * h;
    let mut prev_diff = f64::INFINITY;
    for _level in 1..=12 {
        h *= 0.5;
        sum += sum_level(&mut f, h, 1, 2, &mut evals)?;
        let cur = sum * h;
        let diff = (cur - prev).abs();
        let target = opts.abs_tol.max(opts.rel_tol * cur.abs());
        // tanh-sinh converges quadratically: the error of `cur` is about diff^2/prev_diff
        let err_est = if prev_diff.is_finite() && prev_diff > 0.0 {
            (diff * diff / prev_diff).max(4.0 * f64::EPSILON * cur.abs())
        } else {
            diff
        };
        if diff <= target || (err_est <= target && diff <= 1e3 * target) {
            return Ok(Integral {
                value: sign * cur,
                error: err_est.min(diff),
                evals,
            });
        }
        if evals > opts.max_evals {
            return Err(Error::QuadNotConverged {
                estimate: sign * cur,
                error: diff,
                evals,
            });
        }
        prev_diff = diff;
        prev = cur;
    }
    Err(Error::QuadNotConverged {
        estimate: sign * prev,
        error: prev_diff,
        evals,
    })
}

/// The `n`-point Gauss-Legendre rule on `[-1, 1]`: nodes (increasing) and
/// weights, exact for polynomials of degree `2n - 1`.
///
/// Nodes by Newton's method on the Legendre polynomial `P_n` (three-term
/// recurrence) from Tricomi's initial guesses; weights
/// `2 / ((1 - x^2) P_n'(x)^2)`. Accurate to a few ulps for `n <= 200`.
///
/// ```
/// use ldc_ode::gauss_legendre;
/// let (x, w) = gauss_legendre(3).unwrap();
/// // nodes 0, +-sqrt(3/5); weights 8/9, 5/9
/// assert!((x[2] - 0.6_f64.sqrt()).abs() < 1e-15 && (w[1] - 8.0 / 9.0).abs() < 1e-15);
/// ```
pub fn gauss_legendre(n: usize) -> Result<(Vec<f64>, Vec<f64>)> {
    if n == 0 || n > 200 {
        return Err(Error::InvalidOption {
            name: "n",
            value: n.to_string(),
            valid: "1..=200 Gauss-Legendre nodes",
        });
    }
    let nf = n as f64;
    // P_n(x) and P_n'(x) by the recurrence.
    let legendre = |x: f64| {
        let (mut p0, mut p1) = (1.0, x);
        for k in 2..=n {
            let kf = k as f64;
            let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
            p0 = p1;
            p1 = p2;
        }
        let p = if n == 1 { x } else { p1 };
        let pm1 = if n == 1 { 1.0 } else { p0 };
        (p, nf * (x * p - pm1) / (x * x - 1.0))
    };
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        // Tricomi: the i-th largest root.
        let theta = std::f64::consts::PI * (4.0 * i as f64 + 3.0) / (4.0 * nf + 2.0);
        let mut r = (1.0 - (nf - 1.0) / (8.0 * nf * nf * nf)) * theta.cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre(r);
            dp = d;
            let step = p / d;
            r -= step;
            if step.abs() <= 1e-17 {
                break;
            }
        }
        let (_, d) = legendre(r);
        dp = if d.is_finite() { d } else { dp };
        let wi = 2.0 / ((1.0 - r * r) * dp * dp);
        x[n - 1 - i] = r;
        x[i] = -r;
        w[n - 1 - i] = wi;
        w[i] = wi;
    }
    if n % 2 == 1 {
        // the middle node is exactly 0
        x[n / 2] = 0.0;
    }
    Ok((x, w))
}

#[cfg(test)]
mod gauss_legendre_tests {
    use super::*;

    // Exact for degree 2n - 1; for x^(2n) the error is the classical
    // 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2) (so the test can fail); the
    // 7-point rule equals the Gauss nodes embedded in QUADPACK's G7K15.
    #[test]
    fn exactness_and_known_nodes() {
        for n in [1usize, 2, 5, 8, 16, 33] {
            let (x, w) = gauss_legendre(n).unwrap();
            for deg in 0..2 * n {
                let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
                let exact = if deg % 2 == 1 {
                    0.0
                } else {
                    2.0 / (deg as f64 + 1.0)
                };
                assert!(
                    (s - exact).abs() < 1e-14,
                    "n {n} degree {deg}: {s} vs {exact}"
                );
            }
            if n <= 8 {
                let deg = 2 * n;
                let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
                let fact = |k: usize| (1..=k).map(|i| i as f64).product::<f64>();
                let e = 2f64.powi(deg as i32 + 1) * fact(n).powi(4)
                    / ((deg as f64 + 1.0) * fact(deg).powi(2));
                let got = 2.0 / (deg as f64 + 1.0) - s;
                assert!((got / e - 1.0).abs() < 1e-6, "n {n}: {got} vs {e}");
            }
            assert!(x.windows(2).all(|p| p[0] < p[1]));
        }
        let (x, w) = gauss_legendre(7).unwrap();
        for j in 0..4 {
            assert!((x[6 - j] - XGK[2 * j + 1]).abs() < 1e-15, "node {j}");
            assert!((w[6 - j] - WG[j]).abs() < 1e-15, "weight {j}");
        }
        assert!(gauss_legendre(0).is_err() && gauss_legendre(201).is_err());
    }
}
