//! The reparametrisation for metrics that depend on one coordinate
//! (docs/MATH.md section 4; paper Remark 1, eqs. 28-31, 37-39), in any dimension,
//! with cross terms, and the shear of docs/MATH.md section 5.1 when the
//! reparametrised axis reflects and has cross terms.
//!
//! With `u_k = h(w)` and, at `u_k = h`,
//! `A = sum_{i,j != k} g_ij a_i a_j`, `B = sum_{i != k} g_ik a_i a_k`,
//! `C = g_kk a_k^2`, `D = det g`, `P = prod a_i^2`, constant `Q = q` means
//! `(q^2 P D - C) h'^2 - 2 B h' - A = 0`, so
//! `h' = (B + sqrt(B^2 + A K)) / K` and `dw/dh = (sqrt(B^2 + A K) - B) / A`
//! with `K = q^2 P D - C > 0`. `q` is found by quadrature (`W(q) = 1`) and,
//! independently, by shooting the ODE.

use crate::cheb::ChebTable;
use crate::q::check_direction;
use crate::FairError;
use ldc_metric::metric::check_dependence;
use ldc_metric::{Boundary, Dependence, Metric};
use ldc_ode::{
    brent_with_values, expand_upper, gauss_kronrod, newton_safe, shoot_scalar, tanh_sinh,
    QuadOptions, RootOptions, ScalarProblem, ShootOptions, Stop,
};
use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use std::collections::BTreeMap;

/// Options of [`Reparam::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Tail tolerance of the Chebyshev tables (relative).
    pub table_tol: f64,
    /// Grid points for the residual check of Q.
    pub residual_grid: usize,
    /// Residual above which solving fails.
    pub max_residual: f64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            table_tol: 1e-14,
            residual_grid: 2000,
            max_residual: 1e-9,
        }
    }
}

/// The coefficients of the quadratic at `u_k = h`.
#[derive(Debug, Clone, Copy)]
struct Coef {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

/// The reduced one-coordinate problem: metric, direction, axis, shear flag.
#[derive(Debug, Clone)]
pub struct Reduced<M, const D: usize> {
    metric: M,
    a: SVector<f64, D>,
    k: usize,
    shear: bool,
    p: f64,
    /// The tensor and its determinant of a metric declared (and checked)
    /// constant: the same at every point, computed once (a flat cube in 16
    /// dimensions otherwise spends its time on 16 x 16 determinants at
    /// every quadrature node and residual point).
    fixed: Option<(SMatrix<f64, D, D>, f64)>,
}

fn quad_opts() -> QuadOptions {
    QuadOptions {
        // GK15's error estimate is pessimistic (QUADPACK's (200 e)^1.5
        // scaling), so 1e-13 estimated is about 1e-15 actual.
        abs_tol: 1e-15,
        rel_tol: 1e-13,
        max_evals: 200_000,
    }
}

impl<M: Metric<D>, const D: usize> Reduced<M, D> {
    fn point(&self, h: f64) -> SVector<f64, D> {
        let mut u = SVector::<f64, D>::zeros();
        u[self.k] = h.clamp(0.0, 1.0);
        u
    }

    /// `G_oo^{-1} g_ok`, the shear rate `s'(h)` (zero in component `k`).
    fn shear_rate(&self, h: f64) -> SVector<f64, D> {
        let g = self.metric.tensor(&self.point(h));
        shear_rate_of(&g, self.k)
    }

    /// The tensor at `u` and its determinant (once for a constant metric).
    fn tensor_det(&self, u: &SVector<f64, D>) -> (SMatrix<f64, D, D>, f64) {
        self.fixed.unwrap_or_else(|| {
            let g = self.metric.tensor(u);
            (g, ldc_metric::metric::determinant(&g))
        })
    }

    fn coef(&self, h: f64) -> Coef {
        let (g, det) = self.tensor_det(&self.point(h));
        let k = self.k;
        let a = &self.a;
        let mut aa = 0.0;
        let mut bb = 0.0;
        for i in 0..D {
            if i == k {
                continue;
            }
            bb += g[(i, k)] * a[i] * a[k];
            for j in 0..D {
                if j != k {
                    aa += g[(i, j)] * a[i] * a[j];
                }
            }
        }
        let mut gkk = g[(k, k)];
        if self.shear {
            let s = shear_rate_of(&g, k);
            let mut corr = 0.0;
            for i in 0..D {
                if i != k {
                    corr += g[(i, k)] * s[i];
                }
            }
            gkk -= corr;
            bb = 0.0;
        }
        Coef {
            a: aa,
            b: bb,
            c: gkk * a[k] * a[k],
            d: det,
        }
    }

    /// `C / (P D)`: `q_min^2` is its maximum.
    fn ratio(&self, h: f64) -> f64 {
        let c = self.coef(h);
        c.c / (self.p * c.d)
    }

    /// `dw/dh` at `h` for constant `q` (cancellation-free form).
    fn dwdh(&self, h: f64, q: f64) -> f64 {
        let c = self.coef(h);
        let kk = (q * q * self.p * c.d - c.c).max(0.0);
        let s = (c.b * c.b + c.a * kk).sqrt();
        if c.b >= 0.0 {
            if s + c.b > 0.0 {
                kk / (s + c.b)
            } else {
                0.0
            }
        } else {
            (s - c.b) / c.a
        }
    }

    /// `h'` at `h` for constant `q` (the ODE, eqs. 28, 37, 39).
    fn hprime(&self, h: f64, q: f64) -> f64 {
        let c = self.coef(h);
        let kk = q * q * self.p * c.d - c.c;
        let s = (c.b * c.b + c.a * kk.max(0.0)).sqrt();
        if c.b >= 0.0 {
            (c.b + s) / kk
        } else {
            c.a / (s - c.b)
        }
    }
}

fn shear_rate_of<const D: usize>(g: &SMatrix<f64, D, D>, k: usize) -> SVector<f64, D> {
    let others: Vec<usize> = (0..D).filter(|&i| i != k).collect();
    let n = others.len();
    let goo = DMatrix::from_fn(n, n, |i, j| g[(others[i], others[j])]);
    let gok = DVector::from_fn(n, |i, _| g[(others[i], k)]);
    let mut out = SVector::<f64, D>::zeros();
    if let Some(ch) = goo.cholesky() {
        let s = ch.solve(&gok);
        for (i, &ax) in others.iter().enumerate() {
            out[ax] = s[i];
        }
    }
    out
}

/// Q (eq. 27) of the pulled-back tensor `J^T g J` without forming it:
/// `a^T J^T g J a = v^T g v` with `v = J a`, and `det(J^T g J) = det(J)^2
/// det g` with `det J = h'` (`J` is the identity but for column `k`, whose
/// diagonal entry is `h'`); `O(D^2)` instead of two matrix products and a
/// determinant per point. The same number as
/// `q_of_tensor(&(jac.transpose() * g * jac), a)` up to rounding.
pub(crate) fn q_of_pullback<const D: usize>(
    g: &SMatrix<f64, D, D>,
    det_g: f64,
    jac: &SMatrix<f64, D, D>,
    hp: f64,
    a: &SVector<f64, D>,
) -> f64 {
    let v = jac * a;
    let speed2 = v.dot(&(g * v));
    let prod: f64 = a.iter().map(|x| x.abs()).product();
    speed2.max(0.0).sqrt() / (hp.abs() * det_g.max(0.0).sqrt() * prod)
}

/// A cumulative table `F(x) = int_0^x f` on `[0, 1]`, node values by
/// adaptive Gauss-Kronrod between consecutive nodes (split at `split`).
fn cumulative_table<F: Fn(f64) -> f64>(f: F, tol: f64) -> Result<ChebTable, FairError> {
    let mut known: BTreeMap<u64, f64> = BTreeMap::new();
    known.insert(0.0_f64.to_bits(), 0.0);
    let opts = quad_opts();
    ChebTable::build(0.0, 1.0, tol, |a, b, x| {
        let start = *known
            .get(&a.to_bits())
            .ok_or_else(|| FairError::Numerical("cumulative table visited out of order".into()))?;
        let mut out = Vec::with_capacity(x.len());
        let mut acc = start;
        let mut prev = x[0];
        out.push(acc);
        for &xi in &x[1..] {
            acc += gauss_kronrod(&f, prev, xi, &opts)?.value;
            out.push(acc);
            prev = xi;
        }
        known.insert(b.to_bits(), acc);
        Ok(out)
    })
}

/// [`cumulative_table`] for the other modules of this crate.
pub(crate) fn cumulative_table_pub<F: Fn(f64) -> f64>(
    f: F,
    tol: f64,
) -> Result<ChebTable, FairError> {
    cumulative_table(f, tol)
}

/// [`invert`] for the other modules of this crate.
pub(crate) fn invert_pub(t: &ChebTable, y: f64) -> Result<f64, FairError> {
    invert(t, y)
}

/// Invert a monotone increasing table `t` on `[0,1]` at `y` by safeguarded Newton.
fn invert(t: &ChebTable, y: f64) -> Result<f64, FairError> {
    let (y0, y1) = (t.eval(0.0), t.eval(1.0));
    if y <= y0 {
        return Ok(0.0);
    }
    if y >= y1 {
        return Ok(1.0);
    }
    let r = newton_safe(
        |x: f64| (t.eval(x) - y, t.deriv(x)),
        0.0,
        1.0,
        &RootOptions {
            xtol: 1e-16,
            rtol: 4.0 * f64::EPSILON,
            max_iter: 200,
        },
    )?;
    Ok(r.x)
}

/// Result of shooting (the paper's method) for cross-checking.
#[derive(Debug, Clone)]
pub struct Shot {
    /// The constant Q found by shooting.
    pub q: f64,
    /// `h(w)` on the requested points, from DOP853 dense output at that `q`.
    pub h: Vec<f64>,
    /// `h(1) - 1` at that `q` (integrated to `w = 1` with no event).
    pub end_error: f64,
}

/// The solved fair reparametrisation: `u_k = h(w)`, the shear of the other
/// axes, the constant `q`, and the feasibility data.
#[derive(Debug, Clone)]
pub struct Reparam<M, const D: usize> {
    red: Reduced<M, D>,
    boundaries: [Boundary; D],
    q: f64,
    q_min: f64,
    h_star: f64,
    w_qmin: f64,
    w_tab: ChebTable,
    h_tab: ChebTable,
    shear_tabs: Vec<Option<ChebTable>>,
    residual: f64,
}

/// Feasibility of a direction, computed without solving.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Feasibility {
    /// 0-based reparametrised axis.
    pub axis: usize,
    /// `q_min = max_h sqrt(C / (P D))`.
    pub q_min: f64,
    /// Where the maximum is attained.
    pub h_star: f64,
    /// `W(q_min)`; feasible iff `<= 1`.
    pub w_qmin: f64,
    /// `|a_k|` divided by the Euclidean norm of the other components.
    pub ratio: f64,
    /// The largest feasible such ratio (`W(q_min)` is proportional to `|a_k|`).
    pub max_ratio: f64,
    /// Whether the shear is used.
    pub shear: bool,
}

impl Feasibility {
    /// Whether a constant Q exists.
    pub fn feasible(&self) -> bool {
        self.w_qmin < 1.0
    }
}

fn reduce<M: Metric<D> + Clone, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
) -> Result<Reduced<M, D>, FairError> {
    check_direction(a)?;
    check_dependence(metric)?;
    let k = match metric.dependence() {
        Dependence::One(k) if k < D => k,
        Dependence::Constant => D - 1,
        _ => {
            return Err(FairError::NotOneCoordinate {
                space: metric.describe(),
            });
        }
    };
    let p: f64 = a.iter().map(|x| x * x).product();
    let mut red = Reduced {
        metric: metric.clone(),
        a: *a,
        k,
        shear: false,
        p,
        fixed: None,
    };
    // Check the metric along the axis and look for cross terms with k.
    let mut cross = 0.0_f64;
    let mut scale = 0.0_f64;
    for i in 0..=64 {
        let g = metric.checked_tensor(&red.point(i as f64 / 64.0))?;
        scale = g.iter().fold(scale, |m, x| m.max(x.abs()));
        for j in 0..D {
            if j != k {
                cross = cross.max(g[(j, k)].abs());
            }
        }
    }
    red.shear = metric.boundaries()[k] == Boundary::Reflect && cross > 1e-14 * scale;
    if metric.dependence() == Dependence::Constant {
        red.fixed = Some(red.tensor_det(&red.point(0.0)));
    }
    Ok(red)
}

fn max_ratio<M: Metric<D>, const D: usize>(red: &Reduced<M, D>) -> Result<(f64, f64), FairError> {
    let n = 1024;
    let mut best = (0.0, f64::NEG_INFINITY);
    for i in 0..=n {
        let h = i as f64 / n as f64;
        let r = red.ratio(h);
        if !r.is_finite() {
            return Err(FairError::Numerical(format!(
                "C/(P D) is not finite at u_k = {h}"
            )));
        }
        if r > best.1 {
            best = (h, r);
        }
    }
    // Golden-section refinement of the maximum around the best grid point.
    let (mut lo, mut hi) = (
        (best.0 - 1.0 / n as f64).max(0.0),
        (best.0 + 1.0 / n as f64).min(1.0),
    );
    let gr = (5.0_f64.sqrt() - 1.0) / 2.0;
    let mut x1 = hi - gr * (hi - lo);
    let mut x2 = lo + gr * (hi - lo);
    let (mut f1, mut f2) = (red.ratio(x1), red.ratio(x2));
    for _ in 0..60 {
        if f1 < f2 {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + gr * (hi - lo);
            f2 = red.ratio(x2);
        } else {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - gr * (hi - lo);
            f1 = red.ratio(x1);
        }
    }
    for (h, r) in [
        (x1, f1),
        (x2, f2),
        (0.0, red.ratio(0.0)),
        (1.0, red.ratio(1.0)),
    ] {
        if r > best.1 {
            best = (h, r);
        }
    }
    Ok(best)
}

/// `W(q) = int_0^1 dw/dh dh`, split at `h_star`.
fn w_total<M: Metric<D>, const D: usize>(
    red: &Reduced<M, D>,
    q: f64,
    h_star: f64,
) -> Result<f64, FairError> {
    let opts = quad_opts();
    let mut s = 0.0;
    for (lo, hi) in [(0.0, h_star), (h_star, 1.0)] {
        if hi > lo {
            s += gauss_kronrod(|h| red.dwdh(h, q), lo, hi, &opts)?.value;
        }
    }
    Ok(s)
}

/// `q` with `W(q) = 1` (docs/MATH.md section 4.3): `W(q_min) < 1` and `W`
/// grows without bound, so widening `[q_min, 2 q_min]` to the right
/// brackets it ([`expand_upper`]); Brent.
fn solve_q<M: Metric<D>, const D: usize>(
    red: &Reduced<M, D>,
    q_min: f64,
    h_star: f64,
    w_qmin: f64,
) -> Result<f64, FairError> {
    let w = |q: f64| w_total(red, q, h_star).map(|w| w - 1.0).unwrap_or(f64::NAN);
    let br = expand_upper(w, q_min, w_qmin - 1.0, 2.0 * q_min.max(1e-300), 1.0, 200).map_err(
        |e| match e {
            ldc_ode::Error::NoSignChange { .. } => {
                FairError::Numerical("could not bracket W(q) = 1".into())
            }
            e => e.into(),
        },
    )?;
    let root = brent_with_values(
        w,
        br.a,
        br.b,
        br.fa,
        br.fb,
        &RootOptions {
            xtol: 1e-17 * q_min.max(1e-300),
            rtol: 4.0 * f64::EPSILON,
            max_iter: 200,
        },
        0,
    )?;
    Ok(root.x)
}

/// Feasibility of direction `a` for `metric` (docs/MATH.md section 4.4).
pub fn feasibility<M: Metric<D> + Clone, const D: usize>(
    metric: &M,
    a: &SVector<f64, D>,
) -> Result<Feasibility, FairError> {
    let red = reduce(metric, a)?;
    feasibility_of(&red)
}

fn feasibility_of<M: Metric<D>, const D: usize>(
    red: &Reduced<M, D>,
) -> Result<Feasibility, FairError> {
    let (h_star, r) = max_ratio(red)?;
    let q_min = r.max(0.0).sqrt();
    // At q_min dw/dh vanishes like a square root (or linearly) at h_star:
    // tanh-sinh on both sides is robust to that.
    let opts = quad_opts();
    let mut w = 0.0;
    for (lo, hi) in [(0.0, h_star), (h_star, 1.0)] {
        if hi > lo {
            w += tanh_sinh(|h, _, _| red.dwdh(h, q_min), lo, hi, &opts)?.value;
        }
    }
    let ak = red.a[red.k].abs();
    let others = (0..D)
        .filter(|&i| i != red.k)
        .map(|i| red.a[i] * red.a[i])
        .sum::<f64>()
        .sqrt();
    let others = if D == 1 { 1.0 } else { others };
    Ok(Feasibility {
        axis: red.k,
        q_min,
        h_star,
        w_qmin: w,
        ratio: ak / others,
        max_ratio: ak / w / others,
        shear: red.shear,
    })
}

impl<M: Metric<D> + Clone, const D: usize> Reparam<M, D> {
    /// Solve for direction `a` (normalised coordinates, as given).
    pub fn solve(metric: &M, a: &SVector<f64, D>, opts: &SolveOptions) -> Result<Self, FairError> {
        let red = reduce(metric, a)?;
        let f = feasibility_of(&red)?;
        if !f.feasible() {
            return Err(FairError::Infeasible {
                space: metric.describe(),
                axis: f.axis,
                ratio: f.ratio,
                max_ratio: f.max_ratio,
                w_qmin: f.w_qmin,
            });
        }
        let (q_min, h_star) = (f.q_min, f.h_star);
        // One axis: A = B = 0, so the quadratic is K h'^2 = 0 and Q = 1 =
        // q_min for every h (eq. 27: sqrt(g a^2) / (sqrt(g) |a|)); the
        // identity h is chosen (dw/dh = 1).
        let one_axis = D == 1;
        let q = if one_axis {
            q_min
        } else {
            solve_q(&red, q_min, h_star, f.w_qmin)?
        };
        let w_tab = cumulative_table(
            |h| if one_axis { 1.0 } else { red.dwdh(h, q) },
            opts.table_tol,
        )?;
        let h_tab = ChebTable::build(0.0, 1.0, opts.table_tol, |_, _, x| {
            x.iter().map(|&w| invert(&w_tab, w)).collect()
        })?;
        let mut shear_tabs = vec![None; D];
        if red.shear {
            for (i, slot) in shear_tabs.iter_mut().enumerate() {
                if i != red.k {
                    *slot = Some(cumulative_table(|h| red.shear_rate(h)[i], opts.table_tol)?);
                }
            }
        }
        let mut r = Reparam {
            boundaries: metric.boundaries(),
            red,
            q,
            q_min,
            h_star,
            w_qmin: f.w_qmin,
            w_tab,
            h_tab,
            shear_tabs,
            residual: f64::NAN,
        };
        r.residual = r.residual_on(opts.residual_grid.max(10));
        if r.residual.is_nan() || r.residual > opts.max_residual {
            return Err(FairError::Numerical(format!(
                "Q is not constant after solving: residual {:.3e} > {:.1e}",
                r.residual, opts.max_residual
            )));
        }
        Ok(r)
    }

    /// The constant `Q = q` (eq. 27 for the direction as given).
    pub fn q(&self) -> f64 {
        self.q
    }
    /// `q_min`: no constant below it.
    pub fn q_min(&self) -> f64 {
        self.q_min
    }
    /// `W(q_min)`.
    pub fn w_qmin(&self) -> f64 {
        self.w_qmin
    }
    /// Where `C/(P D)` is largest.
    pub fn h_star(&self) -> f64 {
        self.h_star
    }
    /// 0-based reparametrised axis `k`.
    pub fn axis(&self) -> usize {
        self.red.k
    }
    /// The direction.
    pub fn direction(&self) -> &SVector<f64, D> {
        &self.red.a
    }
    /// The metric.
    pub fn metric(&self) -> &M {
        &self.red.metric
    }
    /// Boundary rule of each axis (of the original space; the shear keeps
    /// them).
    pub fn boundaries(&self) -> [Boundary; D] {
        self.boundaries
    }
    /// Whether the shear of docs/MATH.md section 5.1 is applied.
    pub fn sheared(&self) -> bool {
        self.red.shear
    }
    /// `max |Q - q| / q` on the residual grid.
    pub fn residual(&self) -> f64 {
        self.residual
    }
    /// Largest feasible `|a_k| / |a_others|` (see [`Feasibility`]).
    pub fn max_feasible_ratio(&self) -> f64 {
        let f = self.feasibility_data();
        f.max_ratio
    }
    fn feasibility_data(&self) -> Feasibility {
        let ak = self.red.a[self.red.k].abs();
        let others = (0..D)
            .filter(|&i| i != self.red.k)
            .map(|i| self.red.a[i].powi(2))
            .sum::<f64>()
            .sqrt();
        let others = if D == 1 { 1.0 } else { others };
        Feasibility {
            axis: self.red.k,
            q_min: self.q_min,
            h_star: self.h_star,
            w_qmin: self.w_qmin,
            ratio: ak / others,
            max_ratio: ak / self.w_qmin / others,
            shear: self.red.shear,
        }
    }

    /// `h(w)`: `u_k = h(w)`, `h(0) = 0`, `h(1) = 1`.
    pub fn h(&self, w: f64) -> f64 {
        if w <= 0.0 {
            0.0
        } else if w >= 1.0 {
            1.0
        } else {
            self.h_tab.eval(w).clamp(0.0, 1.0)
        }
    }
    /// `h'(w)` from the quadratic at `h(w)` (exact given `h`).
    pub fn h_prime(&self, w: f64) -> f64 {
        if D == 1 {
            return 1.0; // the identity (see Reparam::solve)
        }
        self.red.hprime(self.h(w), self.q)
    }
    /// The inverse map `w(h)`.
    pub fn w(&self, h: f64) -> f64 {
        if h <= 0.0 {
            0.0
        } else if h >= 1.0 {
            1.0
        } else {
            self.w_tab.eval(h).clamp(0.0, 1.0)
        }
    }
    /// `dw/dh` at `h` (exact).
    pub fn dw_dh(&self, h: f64) -> f64 {
        if D == 1 {
            return 1.0; // the identity (see Reparam::solve)
        }
        self.red.dwdh(h, self.q)
    }
    /// The shear `s(h)` (zero vector when not sheared; component `k` is 0).
    pub fn shear(&self, h: f64) -> SVector<f64, D> {
        let mut s = SVector::<f64, D>::zeros();
        for (i, t) in self.shear_tabs.iter().enumerate() {
            if let Some(t) = t {
                s[i] = t.eval(h.clamp(0.0, 1.0));
            }
        }
        s
    }

    /// Original normalised coordinates `u` of a point `y` of the curve's
    /// cube (`y_k = w`, `y_i = u'_i`): `u_k = h(w)`, `u_i = u'_i - s_i(u_k)`
    /// wrapped into `[0,1)` on the periodic axes.
    pub fn to_original(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        let k = self.red.k;
        let h = self.h(y[k]);
        let s = self.shear(h);
        let mut u = *y;
        u[k] = h;
        for i in 0..D {
            if i != k && self.shear_tabs[i].is_some() {
                let v = y[i] - s[i];
                u[i] = v - v.floor();
            }
        }
        u
    }

    /// The inverse of [`Reparam::to_original`]: `y_k = w(u_k)`,
    /// `y_i = u_i + s_i(u_k)` wrapped into `[0,1)` on sheared axes.
    pub fn from_original(&self, u: &SVector<f64, D>) -> SVector<f64, D> {
        let k = self.red.k;
        let s = self.shear(u[k]);
        let mut y = *u;
        y[k] = self.w(u[k]);
        for i in 0..D {
            if i != k && self.shear_tabs[i].is_some() {
                let v = u[i] + s[i];
                y[i] = v - v.floor();
            }
        }
        y
    }

    /// The Jacobian `du/dy` at `y`, using `h'` from the formula.
    pub fn jacobian(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        self.jacobian_with(y, self.h_prime(y[self.red.k]))
    }

    fn jacobian_with(&self, y: &SVector<f64, D>, hp: f64) -> SMatrix<f64, D, D> {
        let k = self.red.k;
        let h = self.h(y[k]);
        let mut j = SMatrix::<f64, D, D>::identity();
        j[(k, k)] = hp;
        if self.red.shear {
            let rate = self.red.shear_rate(h);
            for i in 0..D {
                if i != k {
                    j[(i, k)] = -rate[i] * hp;
                }
            }
        }
        j
    }

    /// The metric pulled back to the curve's cube, `J^T g J`.
    pub fn pulled_back(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        let u = self.to_original(y);
        let j = self.jacobian(y);
        j.transpose() * self.red.metric.tensor(&u) * j
    }

    /// Riemannian speed `sqrt(v^T J^T g J v)` of the curve's cube at
    /// `y_k = w` for a cube velocity `v` (it does not depend on the other
    /// coordinates).
    pub fn speed(&self, w: f64, v: &SVector<f64, D>) -> f64 {
        let mut y = SVector::<f64, D>::zeros();
        y[self.red.k] = w;
        (v.transpose() * self.pulled_back(&y) * v)[(0, 0)]
            .max(0.0)
            .sqrt()
    }

    /// `max |Q - q| / q` over `n + 1` equally spaced `w` (and a few values
    /// of the other coordinates), with the full pulled-back metric, the
    /// general cross-term Q, and `h'` differentiated from the `h` table
    /// (so the table, not only the formula, is checked).
    pub fn residual_on(&self, n: usize) -> f64 {
        let k = self.red.k;
        let mut worst = 0.0_f64;
        for i in 0..=n {
            let w = i as f64 / n as f64;
            for other in [0.13, 0.61] {
                let mut y = SVector::<f64, D>::repeat(other);
                y[k] = w;
                let hp = self.h_tab.deriv(w);
                let jac = self.jacobian_with(&y, hp);
                let (g, det) = self.red.tensor_det(&self.to_original(&y));
                let qv = q_of_pullback(&g, det, &jac, hp, &self.red.a);
                worst = worst.max((qv - self.q).abs() / self.q);
            }
        }
        worst
    }

    /// Solve again by shooting (the paper's method): DOP853 from `h(0) = 0`
    /// with a terminal event at `h = 1` (ldc-ode's [`ScalarProblem`] with a
    /// [`Stop`]), Brent on `q` for `h(1) = 1` ([`shoot_scalar`]) on a
    /// bracket from just above `q_min` upwards ([`expand_upper`]), then the
    /// dense output at the points `ws`. Independent of the quadrature
    /// except for `q_min` (which only brackets the root).
    pub fn shoot(&self, ws: &[f64]) -> Result<Shot, FairError> {
        let red = &self.red;
        let problem = ScalarProblem {
            family: |q: f64| {
                move |_w: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| {
                    dy[0] = red.hprime(y[0], q);
                }
            },
            init: |_q| SVector::from([0.0]),
            // reaching h = 1 at w < 1: q is too small, by 1 - w
            residual: |w: f64, y: &SVector<f64, 1>| if w < 1.0 { 1.0 - w } else { y[0] - 1.0 },
            t0: 0.0,
            t1: 1.0,
            stop: Some(Stop {
                component: 0,
                value: 1.0,
            }),
            bracket: (f64::NAN, f64::NAN),
        };
        let mut opts = ShootOptions::tol(1e-13, 1e-15);
        let mut lower = None;
        for d in [1e-2, 1e-4, 1e-6, 1e-8] {
            let q = self.q_min * (1.0 + d);
            if let Ok(r) = problem.residual_at(q, &opts)
                && r > 0.0
            {
                lower = Some((q, r));
                break;
            }
        }
        let (q_lo, r_lo) = lower
            .ok_or_else(|| FairError::Numerical("shooting: no lower bracket above q_min".into()))?;
        // the first failing shot is the error to report, not its NaN
        let failure = std::cell::Cell::new(None);
        let resid = |q: f64| {
            problem.residual_at(q, &opts).unwrap_or_else(|e| {
                failure.set(Some(e));
                f64::NAN
            })
        };
        let br = expand_upper(resid, q_lo, r_lo, 2.0 * q_lo, 1.0, 200).map_err(|e| {
            match (e, failure.take()) {
                (ldc_ode::Error::NonFiniteValue { .. }, Some(ode)) => ode,
                (e, _) => e,
            }
        })?;
        opts.root = RootOptions {
            xtol: 1e-16 * q_lo,
            rtol: 4.0 * f64::EPSILON,
            max_iter: 200,
        };
        let root = shoot_scalar(
            &ScalarProblem {
                bracket: (br.a, br.b),
                ..problem
            },
            &opts,
        )?;
        let q = root.s;
        let f = (problem.family)(q);
        let dense =
            ldc_ode::solve_dense(opts.method, &f, 0.0, SVector::from([0.0]), 1.0, &opts.ode)?;
        let h = ws
            .iter()
            .map(|&w| dense.eval(w).map(|v| v[0]))
            .collect::<Result<Vec<_>, _>>()?;
        let end_error = dense.end_state().map(|v| v[0] - 1.0).unwrap_or(f64::NAN);
        Ok(Shot { q, h, end_error })
    }
}
