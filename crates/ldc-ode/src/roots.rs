//! Scalar root finding: Brent's method, bracket expansion, safeguarded Newton.

use crate::{Error, Real, Result};

/// Options of [`brent`] and [`newton_safe`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootOptions<T> {
    /// Absolute tolerance on x.
    pub xtol: T,
    /// Relative tolerance on x (at least 4 machine epsilons).
    pub rtol: T,
    /// Largest number of iterations.
    pub max_iter: usize,
}

impl<T: Real> Default for RootOptions<T> {
    fn default() -> Self {
        RootOptions {
            xtol: T::c(2e-12),
            rtol: T::c(4.0) * T::default_epsilon(),
            max_iter: 100,
        }
    }
}

impl<T: Real> RootOptions<T> {
    /// Default options with absolute tolerance `xtol`.
    pub fn xtol(xtol: T) -> Self {
        RootOptions {
            xtol,
            ..Self::default()
        }
    }
}

/// A root with its cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root<T> {
    /// The root.
    pub x: T,
    /// The function value there.
    pub fx: T,
    /// Number of function evaluations (including the two at the bracket ends).
    pub evals: usize,
    /// Number of iterations.
    pub iterations: usize,
}

/// Brent's method (van Wijngaarden-Dekker-Brent) on a bracket `[a, b]`.
///
/// One function evaluation per iteration: inverse quadratic interpolation or
/// secant when it is safe, bisection otherwise (Brent 1973, ch. 4; the
/// variant of SciPy's `brentq`). Converges when the bracket half-width is
/// below `(xtol + rtol |x|) / 2`.
///
/// ```
/// use ldc_ode::{brent, RootOptions};
/// let r = brent(|x: f64| x * x * x - 2.0 * x - 5.0, 2.0, 3.0, &RootOptions::xtol(1e-15)).unwrap();
/// assert!((r.x - 2.0945514815423265).abs() < 1e-15);
/// assert_eq!(r.evals, 8);
/// ```
pub fn brent<T: Real, F: FnMut(T) -> T>(
    mut f: F,
    a: T,
    b: T,
    opts: &RootOptions<T>,
) -> Result<Root<T>> {
    check_opts(opts)?;
    if !a.is_finite() || !b.is_finite() {
        return Err(Error::InvalidInput(format!(
            "bracket [{}, {}] must be finite",
            a.to_f64(),
            b.to_f64()
        )));
    }
    let fa = f(a);
    let fb = f(b);
    brent_with_values(f, a, b, fa, fb, opts, 2)
}

/// [`brent`] when `f(a)` and `f(b)` are already known (they are not re-evaluated).
#[allow(clippy::explicit_counter_loop)] // evals starts at the caller's count
pub fn brent_with_values<T: Real, F: FnMut(T) -> T>(
    mut f: F,
    a: T,
    b: T,
    fa: T,
    fb: T,
    opts: &RootOptions<T>,
    evals0: usize,
) -> Result<Root<T>> {
    let two = T::c(2.0);
    let (mut xpre, mut xcur, mut fpre, mut fcur) = (a, b, fa, fb);
    let mut evals = evals0;
    if !fpre.is_finite() {
        return Err(Error::NonFiniteValue { x: a.to_f64() });
    }
    if !fcur.is_finite() {
        return Err(Error::NonFiniteValue { x: b.to_f64() });
    }
    if fpre == T::zero() {
        return Ok(Root {
            x: xpre,
            fx: fpre,
            evals,
            iterations: 0,
        });
    }
    if fcur == T::zero() {
        return Ok(Root {
            x: xcur,
            fx: fcur,
            evals,
            iterations: 0,
        });
    }
    if (fpre > T::zero()) == (fcur > T::zero()) {
        return Err(Error::NoSignChange {
            a: a.to_f64(),
            b: b.to_f64(),
            fa: fa.to_f64(),
            fb: fb.to_f64(),
        });
    }
    let (mut xblk, mut fblk, mut spre, mut scur) = (T::zero(), T::zero(), T::zero(), T::zero());
    for it in 1..=opts.max_iter {
        if fpre != T::zero() && fcur != T::zero() && ((fpre > T::zero()) != (fcur > T::zero())) {
            xblk = xpre;
            fblk = fpre;
            spre = xcur - xpre;
            scur = spre;
        }
        if fblk.abs() < fcur.abs() {
            xpre = xcur;
            xcur = xblk;
            xblk = xpre;
            fpre = fcur;
            fcur = fblk;
            fblk = fpre;
        }
        let delta = (opts.xtol + opts.rtol * xcur.abs()) / two;
        let sbis = (xblk - xcur) / two;
        if fcur == T::zero() || sbis.abs() < delta {
            return Ok(Root {
                x: xcur,
                fx: fcur,
                evals,
                iterations: it,
            });
        }
        if spre.abs() > delta && fcur.abs() < fpre.abs() {
            let stry = if xpre == xblk {
                // secant
                -fcur * (xcur - xpre) / (fcur - fpre)
            } else {
                // inverse quadratic interpolation
                let dpre = (fpre - fcur) / (xpre - xcur);
                let dblk = (fblk - fcur) / (xblk - xcur);
                -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            };
            if two * stry.abs() < spre.abs().min(T::c(3.0) * sbis.abs() - delta) {
                spre = scur;
                scur = stry;
            } else {
                spre = sbis;
                scur = sbis;
            }
        } else {
            spre = sbis;
            scur = sbis;
        }
        xpre = xcur;
        fpre = fcur;
        if scur.abs() > delta {
            xcur += scur;
        } else if sbis > T::zero() {
            xcur += delta;
        } else {
            xcur -= delta;
        }
        fcur = f(xcur);
        evals += 1;
        if !fcur.is_finite() {
            return Err(Error::NonFiniteValue { x: xcur.to_f64() });
        }
    }
    Err(Error::RootNotConverged {
        iterations: opts.max_iter,
        x: xcur.to_f64(),
        fx: fcur.to_f64(),
    })
}

pub(crate) fn check_opts<T: Real>(opts: &RootOptions<T>) -> Result<()> {
    if !(opts.xtol >= T::zero()) || !opts.xtol.is_finite() {
        return Err(Error::InvalidOption {
            name: "xtol",
            value: format!("{}", opts.xtol.to_f64()),
            valid: "finite and >= 0",
        });
    }
    if !(opts.rtol >= T::c(4.0) * T::default_epsilon()) || !opts.rtol.is_finite() {
        return Err(Error::InvalidOption {
            name: "rtol",
            value: format!("{}", opts.rtol.to_f64()),
            valid: ">= 4 machine epsilons",
        });
    }
    if opts.max_iter == 0 {
        return Err(Error::InvalidOption {
            name: "max_iter",
            value: "0".into(),
            valid: ">= 1",
        });
    }
    Ok(())
}

/// A bracket `[a, b]` with the function values at its ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket<T> {
    /// Left end.
    pub a: T,
    /// Right end.
    pub b: T,
    /// `f(a)`.
    pub fa: T,
    /// `f(b)`.
    pub fb: T,
    /// Evaluations used to find it.
    pub evals: usize,
}

/// Expands `[a, b]` geometrically (factor 1.6, moving the end with the smaller
/// `|f|`) until `f` changes sign, at most `max_iter` times.
pub fn expand_bracket<T: Real, F: FnMut(T) -> T>(
    mut f: F,
    a: T,
    b: T,
    max_iter: usize,
) -> Result<Bracket<T>> {
    check_initial(a, b)?;
    let (fa, fb) = (f(a), f(b));
    let br = Bracket {
        a,
        b,
        fa,
        fb,
        evals: 2,
    };
    expand_with(f, br, max_iter, |br| br.fa.abs() < br.fb.abs(), T::c(1.6))
}

/// Expands `[a, b]` to the right only, `b <- b + factor (b - a)`, until `f`
/// changes sign, at most `max_iter` times; `f(a)` is known as `fa` (not
/// re-evaluated). For a parameter whose lower end is a limit of validity
/// (the shooting of ldc-fair's `Reparam::shoot`: `q` just above `q_min`).
/// `factor` must be finite and above 0.
pub fn expand_upper<T: Real, F: FnMut(T) -> T>(
    mut f: F,
    a: T,
    fa: T,
    b: T,
    factor: T,
    max_iter: usize,
) -> Result<Bracket<T>> {
    check_initial(a, b)?;
    if !(factor > T::zero()) || !factor.is_finite() {
        return Err(Error::InvalidOption {
            name: "factor",
            value: format!("{}", factor.to_f64()),
            valid: "finite and > 0",
        });
    }
    let fb = f(b);
    let br = Bracket {
        a,
        b,
        fa,
        fb,
        evals: 1,
    };
    expand_with(f, br, max_iter, |_| false, factor)
}

fn check_initial<T: Real>(a: T, b: T) -> Result<()> {
    if !(a < b) || !a.is_finite() || !b.is_finite() {
        return Err(Error::InvalidInput(format!(
            "initial bracket [{}, {}] must be finite with a < b",
            a.to_f64(),
            b.to_f64()
        )));
    }
    Ok(())
}

/// Moves the end `move_left` picks by `factor` times the bracket's width
/// until the signs at the ends differ (or one is zero).
fn expand_with<T: Real, F: FnMut(T) -> T>(
    mut f: F,
    mut br: Bracket<T>,
    max_iter: usize,
    move_left: impl Fn(&Bracket<T>) -> bool,
    factor: T,
) -> Result<Bracket<T>> {
    for _ in 0..max_iter {
        if !br.fa.is_finite() {
            return Err(Error::NonFiniteValue { x: br.a.to_f64() });
        }
        if !br.fb.is_finite() {
            return Err(Error::NonFiniteValue { x: br.b.to_f64() });
        }
        if (br.fa > T::zero()) != (br.fb > T::zero()) || br.fa == T::zero() || br.fb == T::zero() {
            return Ok(br);
        }
        if move_left(&br) {
            br.a += factor * (br.a - br.b);
            br.fa = f(br.a);
        } else {
            br.b += factor * (br.b - br.a);
            br.fb = f(br.b);
        }
        br.evals += 1;
    }
    Err(Error::NoSignChange {
        a: br.a.to_f64(),
        b: br.b.to_f64(),
        fa: br.fa.to_f64(),
        fb: br.fb.to_f64(),
    })
}

/// Safeguarded Newton on a bracket (`rtsafe`): Newton steps from the current
/// point, falling back to bisection whenever a step would leave the bracket
/// or does not halve the bracket fast enough. `fdf` returns `(f(x), f'(x))`.
#[allow(clippy::explicit_counter_loop)]
pub fn newton_safe<T: Real, F: FnMut(T) -> (T, T)>(
    mut fdf: F,
    a: T,
    b: T,
    opts: &RootOptions<T>,
) -> Result<Root<T>> {
    check_opts(opts)?;
    let two = T::c(2.0);
    let (fa, _) = fdf(a);
    let (fb, _) = fdf(b);
    let mut evals = 2;
    if !fa.is_finite() {
        return Err(Error::NonFiniteValue { x: a.to_f64() });
    }
    if !fb.is_finite() {
        return Err(Error::NonFiniteValue { x: b.to_f64() });
    }
    if fa == T::zero() {
        return Ok(Root {
            x: a,
            fx: fa,
            evals,
            iterations: 0,
        });
    }
    if fb == T::zero() {
        return Ok(Root {
            x: b,
            fx: fb,
            evals,
            iterations: 0,
        });
    }
    if (fa > T::zero()) == (fb > T::zero()) {
        return Err(Error::NoSignChange {
            a: a.to_f64(),
            b: b.to_f64(),
            fa: fa.to_f64(),
            fb: fb.to_f64(),
        });
    }
    // orient so that f(lo) < 0 < f(hi)
    let (mut lo, mut hi) = if fa < T::zero() { (a, b) } else { (b, a) };
    let mut x = (a + b) / two;
    let mut dx_old = (b - a).abs();
    let mut dx = dx_old;
    let (mut fx, mut dfx) = fdf(x);
    evals += 1;
    for it in 1..=opts.max_iter {
        if !fx.is_finite() || !dfx.is_finite() {
            return Err(Error::NonFiniteValue { x: x.to_f64() });
        }
        let newton_out = ((x - hi) * dfx - fx) * ((x - lo) * dfx - fx) > T::zero();
        let slow = (two * fx).abs() > (dx_old * dfx).abs();
        dx_old = dx;
        if newton_out || slow || dfx == T::zero() {
            dx = (hi - lo) / two;
            x = lo + dx;
        } else {
            dx = fx / dfx;
            x -= dx;
        }
        let tol = opts.xtol + opts.rtol * x.abs();
        let r = fdf(x);
        fx = r.0;
        dfx = r.1;
        evals += 1;
        if dx.abs() < tol || fx == T::zero() {
            return Ok(Root {
                x,
                fx,
                evals,
                iterations: it,
            });
        }
        if fx < T::zero() {
            lo = x;
        } else {
            hi = x;
        }
    }
    Err(Error::RootNotConverged {
        iterations: opts.max_iter,
        x: x.to_f64(),
        fx: fx.to_f64(),
    })
}
