//! Chebyshev polynomials of one local cell coordinate `s in [-1, 1]`, for
//! any degree `p <= MAX_DEGREE` (the transport tables of docs/MATH.md
//! section 7.1; `crate::cheb` is the fixed-degree adaptive variant for one
//! variable).

use super::error::MAX_DEGREE;
use std::f64::consts::PI;

/// Coefficients of one table block: at most `MAX_DEGREE + 2` (the degree of
/// a cumulative integral is one more than the density's).
pub(crate) const MAX_COEF: usize = MAX_DEGREE + 2;

/// The `p + 1` Chebyshev-Lobatto nodes `-cos(pi j / p)` of `[-1, 1]`,
/// increasing; for `p = 0` the single node 0 (the cell centre).
pub(crate) fn lobatto(p: usize) -> Vec<f64> {
    if p == 0 {
        return vec![0.0];
    }
    (0..=p)
        .map(|j| match j {
            0 => -1.0,
            j if j == p => 1.0,
            j if 2 * j == p => 0.0,
            j => -(PI * j as f64 / p as f64).cos(),
        })
        .collect()
}

/// The matrix `M` (row-major, `(p+1)^2`) with `c = M f`: the Chebyshev
/// coefficients (`f = sum c_k T_k`) of the degree-`p` interpolant of values
/// `f` at [`lobatto`] nodes (a DCT-I; nodes increasing, so
/// `T_k(s_j) = (-1)^k cos(pi k j / p)`).
pub(crate) fn coefficient_matrix(p: usize) -> Vec<f64> {
    if p == 0 {
        return vec![1.0];
    }
    let mut m = vec![0.0; (p + 1) * (p + 1)];
    for k in 0..=p {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let end = if k == 0 || k == p { 0.5 } else { 1.0 };
        for j in 0..=p {
            let w = if j == 0 || j == p { 0.5 } else { 1.0 };
            let c = (PI * ((k * j) % (2 * p)) as f64 / p as f64).cos();
            m[k * (p + 1) + j] = end * sign * 2.0 / p as f64 * w * c;
        }
    }
    m
}

/// `out = M f` for a [`coefficient_matrix`] `m`.
#[inline]
pub(crate) fn apply(m: &[f64], f: &[f64], out: &mut [f64]) {
    let n = f.len();
    for (k, o) in out.iter_mut().enumerate().take(n) {
        *o = m[k * n..(k + 1) * n]
            .iter()
            .zip(f)
            .map(|(a, b)| a * b)
            .sum();
    }
}

/// Chebyshev coefficients of the interpolant of `f` at [`lobatto`] nodes.
#[cfg(test)]
pub(crate) fn coefficients(f: &[f64], out: &mut [f64]) {
    apply(&coefficient_matrix(f.len() - 1), f, out);
}

/// `int_{-1}^{1} T_k(s) ds`: `2 / (1 - k^2)` for even `k`, 0 for odd.
pub(crate) fn integral_t(k: usize) -> f64 {
    if k % 2 == 1 {
        0.0
    } else {
        2.0 / (1.0 - (k * k) as f64)
    }
}

/// Coefficients (`len(d) + 1` of them) of the antiderivative of
/// `sum d_k T_k` that vanishes at `s = -1`.
pub(crate) fn antiderivative(d: &[f64], out: &mut [f64]) {
    let n = d.len();
    let at = |k: usize| if k < n { d[k] } else { 0.0 };
    for o in out.iter_mut().take(n + 1) {
        *o = 0.0;
    }
    if n == 0 {
        return;
    }
    out[1] = at(0) - 0.5 * at(2);
    for (j, o) in out.iter_mut().enumerate().take(n + 1).skip(2) {
        *o = (at(j - 1) - at(j + 1)) / (2.0 * j as f64);
    }
    // T_k(-1) = (-1)^k: choose the constant so that the value at -1 is 0.
    let mut v = 0.0;
    for (j, &c) in out.iter().enumerate().take(n + 1).skip(1) {
        v += if j % 2 == 0 { c } else { -c };
    }
    out[0] = -v;
}

/// Coefficients (`len(c) - 1` of them) of the derivative of `sum c_k T_k`.
#[cfg(test)]
pub(crate) fn derivative(c: &[f64], out: &mut [f64]) {
    let n = c.len() - 1;
    if n == 0 {
        out[0] = 0.0;
        return;
    }
    // d_{k-1} = d_{k+1} + 2 k c_k, then halve d_0.
    let mut next2 = 0.0; // d_{k+1}
    let mut next1 = 0.0; // d_k
    for k in (1..=n).rev() {
        let dk1 = next2 + 2.0 * k as f64 * c[k];
        next2 = next1;
        next1 = dk1;
        out[k - 1] = dk1;
    }
    out[0] *= 0.5;
}

/// `sum c_k T_k(s)` by Clenshaw's recurrence.
#[cfg(test)]
pub(crate) fn clenshaw(c: &[f64], s: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = 2.0 * s * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    s * b1 - b2 + c[0]
}

/// The matrix (row-major, `n x n`) taking Chebyshev coefficients
/// `c_0..c_{n-1}` to monomial coefficients: `sum_k c_k T_k(s) = sum_j m_j s^j`
/// with `m = M c` (from `T_{k+1} = 2 s T_k - T_{k-1}`).
pub(crate) fn chebyshev_to_monomial(n: usize) -> Vec<f64> {
    // t[k][j]: coefficient of s^j in T_k.
    let mut t = vec![vec![0.0; n]; n];
    for k in 0..n {
        match k {
            0 => t[0][0] = 1.0,
            1 => t[1][1] = 1.0,
            _ => {
                for j in 0..n {
                    let up = if j > 0 { 2.0 * t[k - 1][j - 1] } else { 0.0 };
                    t[k][j] = up - t[k - 2][j];
                }
            }
        }
    }
    let mut m = vec![0.0; n * n];
    for j in 0..n {
        for k in 0..n {
            m[j * n + k] = t[k][j];
        }
    }
    m
}

/// `(p(s), p'(s))` of `p = sum c_j s^j` by Horner's scheme.
#[inline(always)]
pub(crate) fn horner2(c: &[f64], s: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &cj in c.iter().rev() {
        d = d * s + v;
        v = v * s + cj;
    }
    (v, d)
}

/// `(p(s), p'(s), p''(s))` of `p = sum c_j s^j` by Horner's scheme.
#[inline(always)]
pub(crate) fn horner3(c: &[f64], s: f64) -> (f64, f64, f64) {
    let (mut v, mut d, mut d2) = (0.0, 0.0, 0.0);
    for &cj in c.iter().rev() {
        d2 = d2 * s + 2.0 * d;
        d = d * s + v;
        v = v * s + cj;
    }
    (v, d, d2)
}

/// `T_0(s) .. T_p(s)` into `out[..=p]`.
#[inline(always)]
pub(crate) fn t_values(s: f64, out: &mut [f64]) {
    out[0] = 1.0;
    if out.len() > 1 {
        out[1] = s;
    }
    for k in 2..out.len() {
        out[k] = 2.0 * s * out[k - 1] - out[k - 2];
    }
}

/// `T_0'(s) .. T_p'(s)` into `out` (from `T_k' = k U_{k-1}`).
pub(crate) fn t_derivatives(s: f64, out: &mut [f64]) {
    // U_{-1} = 0, U_0 = 1, U_k = 2 s U_{k-1} - U_{k-2}.
    let (mut u_prev, mut u) = (0.0, 1.0);
    out[0] = 0.0;
    for (k, o) in out.iter_mut().enumerate().skip(1) {
        *o = k as f64 * u;
        let next = 2.0 * s * u - u_prev;
        u_prev = u;
        u = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolate_integrate_differentiate() {
        // f(s) = exp(s) at degree 12: interpolation, antiderivative and
        // derivative against the closed forms.
        let p = 12;
        let x = lobatto(p);
        let f: Vec<f64> = x.iter().map(|s| s.exp()).collect();
        let mut c = vec![0.0; p + 1];
        coefficients(&f, &mut c);
        let mut a = vec![0.0; p + 2];
        antiderivative(&c, &mut a);
        let mut d = vec![0.0; p];
        derivative(&c, &mut d);
        let mut t = vec![0.0; p + 1];
        let mut dt = vec![0.0; p + 1];
        for i in 0..=40 {
            let s = -1.0 + i as f64 / 20.0;
            assert!((clenshaw(&c, s) - s.exp()).abs() < 1e-12);
            assert!((clenshaw(&a, s) - (s.exp() - (-1.0f64).exp())).abs() < 1e-12);
            assert!((clenshaw(&d, s) - s.exp()).abs() < 1e-10);
            t_values(s, &mut t);
            t_derivatives(s, &mut dt);
            let v: f64 = c.iter().zip(&t).map(|(a, b)| a * b).sum();
            let dv: f64 = c.iter().zip(&dt).map(|(a, b)| a * b).sum();
            assert!((v - s.exp()).abs() < 1e-12);
            assert!((dv - s.exp()).abs() < 1e-10);
        }
        let total: f64 = c.iter().enumerate().map(|(k, ck)| ck * integral_t(k)).sum();
        assert!((total - (1f64.exp() - (-1f64).exp())).abs() < 1e-13);
        // Monomial form and Horner.
        let cm = chebyshev_to_monomial(p + 1);
        let mut mono = vec![0.0; p + 1];
        apply(&cm, &c, &mut mono);
        for i in 0..=40 {
            let s = -1.0 + i as f64 / 20.0;
            let (v, dv) = horner2(&mono, s);
            assert!((v - s.exp()).abs() < 1e-12 && (dv - s.exp()).abs() < 1e-10);
        }
    }
}
