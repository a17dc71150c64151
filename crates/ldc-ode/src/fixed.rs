//! Fixed-step integration: classic RK4, and any of the adaptive methods'
//! tableaux along a given step sequence (for internal numerical
//! differentiation of shooting maps, and for order tests).

use crate::tableau::{Tableau, RK4};
use crate::{Error, Method, Real, Result, System};
use nalgebra::{SMatrix, SVector};

/// A fixed-step scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FixedMethod {
    /// Classic fourth-order Runge-Kutta.
    Rk4,
    /// The 5th-order solution of DOPRI5.
    Dopri5,
    /// The 8th-order solution of DOP853.
    Dop853,
}

impl From<Method> for FixedMethod {
    fn from(m: Method) -> Self {
        match m {
            Method::Dopri5 => FixedMethod::Dopri5,
            Method::Dop853 => FixedMethod::Dop853,
        }
    }
}

impl FixedMethod {
    fn tableau(self) -> &'static Tableau {
        match self {
            FixedMethod::Rk4 => &RK4,
            FixedMethod::Dopri5 => Method::Dopri5.tableau(),
            FixedMethod::Dop853 => Method::Dop853.tableau(),
        }
    }
}

fn one_step<T: Real, const N: usize, S: System<T, N>>(
    tab: &Tableau,
    sys: &S,
    t: T,
    y: &SVector<T, N>,
    h: T,
    k: &mut [SVector<T, N>; 16],
    ys: &mut [SVector<T, N>; 16],
) -> SVector<T, N> {
    for s in 0..tab.ynew {
        let mut acc = *y;
        for &(j, a) in tab.a[s] {
            acc.axpy(h * T::c(a), &k[j], T::one());
        }
        ys[s] = acc;
        let mut dy = SVector::zeros();
        sys.rhs(t + T::c(tab.c[s]) * h, &acc, &mut dy);
        k[s] = dy;
    }
    let mut out = *y;
    for &(j, a) in tab.a[tab.ynew] {
        out.axpy(h * T::c(a), &k[j], T::one());
    }
    out
}

/// Classic RK4 with `n` equal steps from `t0` to `t1`.
///
/// ```
/// use ldc_ode::rk4;
/// use nalgebra::SVector;
/// let f = |_t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = y[0];
/// let y = rk4(&f, 0.0, SVector::from([1.0]), 1.0, 100).unwrap();
/// assert!((y[0] - 1f64.exp()).abs() < 1e-8);
/// ```
pub fn rk4<T: Real, const N: usize, S: System<T, N>>(
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    t1: T,
    n: usize,
) -> Result<SVector<T, N>> {
    fixed_uniform(FixedMethod::Rk4, sys, t0, y0, t1, n)
}

/// `n` equal steps of a fixed-step scheme from `t0` to `t1`.
pub fn fixed_uniform<T: Real, const N: usize, S: System<T, N>>(
    method: FixedMethod,
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    t1: T,
    n: usize,
) -> Result<SVector<T, N>> {
    if n == 0 {
        return Err(Error::InvalidInput("number of steps must be >= 1".into()));
    }
    let h = (t1 - t0) / T::c(n as f64);
    let tab = method.tableau();
    let mut k = [SVector::zeros(); 16];
    let mut ys = [SVector::zeros(); 16];
    let mut y = y0;
    for i in 0..n {
        let t = t0 + h * T::c(i as f64);
        y = one_step(tab, sys, t, &y, h, &mut k, &mut ys);
        if !y.iter().all(|v| v.is_finite()) {
            return Err(Error::NonFinite {
                t: (t + h).to_f64(),
            });
        }
    }
    Ok(y)
}

/// Integrates along the given step sequence (no error control): the map
/// `y0 -> y(t0 + sum steps)` is then smooth in `y0`, which is what internal
/// numerical differentiation needs (Bock 1981).
pub fn fixed_steps<T: Real, const N: usize, S: System<T, N>>(
    method: FixedMethod,
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    steps: &[T],
) -> Result<SVector<T, N>> {
    let tab = method.tableau();
    let mut k = [SVector::zeros(); 16];
    let mut ys = [SVector::zeros(); 16];
    let mut y = y0;
    let mut t = t0;
    for &h in steps {
        y = one_step(tab, sys, t, &y, h, &mut k, &mut ys);
        t += h;
        if !y.iter().all(|v| v.is_finite()) {
            return Err(Error::NonFinite { t: t.to_f64() });
        }
    }
    Ok(y)
}

/// Like [`fixed_steps`], and also propagates the sensitivity matrix
/// `Phi = dy/dy0` by the variational equations of the discrete scheme
/// (`K_s = J(t_s, y_s) Y_s`, `Y_s = Phi + h sum a_sj K_j`), with `J` from
/// [`System::jacobian`] or, when that returns `false`, central differences
/// of the right-hand side at each stage.
pub fn fixed_steps_variational<T: Real, const N: usize, S: System<T, N>>(
    method: FixedMethod,
    sys: &S,
    t0: T,
    y0: SVector<T, N>,
    steps: &[T],
) -> Result<(SVector<T, N>, SMatrix<T, N, N>)> {
    let tab = method.tableau();
    let mut k = [SVector::<T, N>::zeros(); 16];
    let mut kp = [SMatrix::<T, N, N>::zeros(); 16];
    let mut y = y0;
    let mut phi = SMatrix::<T, N, N>::identity();
    let mut t = t0;
    let mut jac = SMatrix::<T, N, N>::zeros();
    for &h in steps {
        for s in 0..tab.ynew {
            let mut ys = y;
            let mut ps = phi;
            for &(j, a) in tab.a[s] {
                ys.axpy(h * T::c(a), &k[j], T::one());
                ps += kp[j] * (h * T::c(a));
            }
            let ts = t + T::c(tab.c[s]) * h;
            let mut dy = SVector::zeros();
            sys.rhs(ts, &ys, &mut dy);
            k[s] = dy;
            if !sys.jacobian(ts, &ys, &mut jac) {
                numeric_jacobian(sys, ts, &ys, &mut jac);
            }
            kp[s] = jac * ps;
        }
        for &(j, a) in tab.a[tab.ynew] {
            y.axpy(h * T::c(a), &k[j], T::one());
            phi += kp[j] * (h * T::c(a));
        }
        t += h;
        if !y.iter().all(|v| v.is_finite()) || !phi.iter().all(|v| v.is_finite()) {
            return Err(Error::NonFinite { t: t.to_f64() });
        }
    }
    Ok((y, phi))
}

/// Central-difference Jacobian of the right-hand side.
pub fn numeric_jacobian<T: Real, const N: usize, S: System<T, N>>(
    sys: &S,
    t: T,
    y: &SVector<T, N>,
    jac: &mut SMatrix<T, N, N>,
) {
    let eps = T::default_epsilon().powf(T::c(1.0 / 3.0));
    let mut fp = SVector::zeros();
    let mut fm = SVector::zeros();
    for j in 0..N {
        let d = eps * y[j].abs().max(T::one());
        let mut yp = *y;
        yp[j] += d;
        let mut ym = *y;
        ym[j] -= d;
        sys.rhs(t, &yp, &mut fp);
        sys.rhs(t, &ym, &mut fm);
        let col = (fp - fm) / (d + d);
        jac.set_column(j, &col);
    }
}
