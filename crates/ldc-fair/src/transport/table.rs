//! The level tables of the Knothe-Rosenblatt map (docs/MATH.md section 7.1)
//! and their evaluation.
//!
//! The density is replaced by `rho~`, a tensor piecewise polynomial: on each
//! cell of a regular grid (`n_l` cells on level `l`'s axis) a polynomial of
//! degree `p` per axis, in the Chebyshev basis of the local cell coordinates
//! `s_l in [-1, 1]`. Its marginals `rho~_l(z_0..z_l) = int rho~ dz_{l+1}..`
//! are again tensor piecewise polynomials, computed *exactly* from the
//! coefficients (`int_{-1}^1 T_k = 2/(1 - k^2)` for even `k`), and so are the
//! cumulative integrals `C_l(z_<l, t) = int_0^t rho~_l(z_<l, s) ds` (degree
//! `p + 1` in `t`). Level `l` stores, per earlier cell `E` and cell `c` of its
//! own axis, the block of coefficients of `C_l` (Chebyshev in
//! `s_0..s_{l-1}`, monomial in `s_l`), contiguous (`(p+1)^l (p+2)` numbers),
//! and the values
//! `C_l(z_<l, start of cell c)` as polynomials in the earlier coordinates.
//!
//! Because every level comes from the same `rho~`, the tables are consistent:
//! `C_{l+1}(z_<=l, 1) = d/dt C_l(z_<l, z_l)` up to rounding, so the map is the
//! exact Knothe-Rosenblatt map of `rho~` and `rho~(T(y)) det DT(y) = 1` to
//! rounding; the only approximation is `rho~ ~ rho` (measured at build).

use super::poly::{self, MAX_COEF};

/// One level: the conditional CDF of axis `axis` given the earlier levels.
#[derive(Debug, Clone)]
pub(crate) struct Level {
    /// The original (0-based) axis of this level.
    pub axis: usize,
    /// Cells along this axis.
    pub n: usize,
    /// Earlier Chebyshev index combinations, `(p + 1)^l`.
    pub ncoef: usize,
    /// Coefficients per cumulative polynomial in `s_l`, `p + 2`.
    pub nk: usize,
    /// `[E][c][K][k]`: coefficients of `C_l` on earlier cell `E`, cell `c`
    /// (Chebyshev in the earlier local coordinates, monomial `s_l^k` in this
    /// level's: Horner evaluates value and derivative in one short pass).
    pub coef: Vec<f64>,
    /// `[E][c in 0..=n][K]`: `C_l` at the start of cell `c` (`c = n`: the
    /// total `Z_l(z_<l) = rho~_{l-1}(z_<l)`).
    pub starts: Vec<f64>,
}

impl Level {
    #[inline(always)]
    fn block(&self, e: usize, c: usize) -> &[f64] {
        let len = self.ncoef * self.nk;
        let off = (e * self.n + c) * len;
        &self.coef[off..off + len]
    }

    #[inline(always)]
    fn start_row(&self, e: usize, c: usize) -> &[f64] {
        let off = (e * (self.n + 1) + c) * self.ncoef;
        &self.starts[off..off + self.ncoef]
    }

    /// `C_l(z_<l, start of cell c)` for the earlier weights `w`.
    #[inline(always)]
    pub fn start(&self, e: usize, c: usize, w: &[f64]) -> f64 {
        dot(self.start_row(e, c), w)
    }

    /// The monomial coefficients in `s_l` of `C_l(z_<l, .)` on cell `c`.
    #[inline(always)]
    pub fn contract(&self, e: usize, c: usize, w: &[f64], out: &mut [f64; MAX_COEF]) {
        let b = self.block(e, c);
        // The default degree's block width (6: eight coefficients) fixed,
        // so that it unrolls and vectorises; the others at run time (each
        // variant is inlined into every walker's SIMD path and costs build
        // time).
        if self.nk == 8 {
            contract_n::<8>(b, w, out);
        } else {
            contract_any(b, w, self.nk, out);
        }
    }

    /// The cell of this axis whose cumulative range holds `target`
    /// (`starts(c) <= target <= starts(c + 1)`), starting the search at `hint`.
    pub fn find_cell(&self, e: usize, w: &[f64], target: f64, hint: usize) -> usize {
        let n = self.n;
        let c = hint.min(n - 1);
        let lo = self.start(e, c, w);
        if target >= lo {
            if target <= self.start(e, c + 1, w) {
                return c;
            }
            if c + 2 <= n && target <= self.start(e, c + 2, w) {
                return c + 1;
            }
            return self.bisect(e, w, target, c + 1, n);
        }
        if c >= 1 && target >= self.start(e, c - 1, w) {
            return c - 1;
        }
        self.bisect(e, w, target, 0, c)
    }

    /// Bisection on `starts` with `starts(lo) <= target` assumed.
    fn bisect(&self, e: usize, w: &[f64], target: f64, mut lo: usize, mut hi: usize) -> usize {
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.start(e, mid, w) <= target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo.min(self.n - 1)
    }
}

/// `out[k] = sum_K w[K] b[K * N + k]` for blocks of width `N`.
#[inline(always)]
fn contract_n<const N: usize>(b: &[f64], w: &[f64], out: &mut [f64; MAX_COEF]) {
    let mut acc = [0.0; N];
    for (row, &wk) in b.chunks_exact(N).zip(w) {
        for k in 0..N {
            acc[k] += wk * row[k];
        }
    }
    out[..N].copy_from_slice(&acc);
}

/// [`contract_n`] for a block width `nk` known at run time.
#[inline(always)]
fn contract_any(b: &[f64], w: &[f64], nk: usize, out: &mut [f64; MAX_COEF]) {
    let acc = &mut out[..nk];
    acc.fill(0.0);
    for (row, &wk) in b.chunks_exact(nk).zip(w) {
        for (a, r) in acc.iter_mut().zip(row) {
            *a += wk * r;
        }
    }
}

#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The tables of every level plus the polynomial degree.
#[derive(Debug, Clone)]
pub(crate) struct Tables {
    /// Polynomial degree per cell and axis.
    pub p: usize,
    /// One per dependent axis, in transport order.
    pub levels: Vec<Level>,
}

/// The cell and local coordinate of `z in [0, 1]` on an axis of `n` cells.
#[inline]
pub(crate) fn locate(n: usize, z: f64) -> (usize, f64) {
    let x = z * n as f64;
    let c = (x.floor().max(0.0) as usize).min(n - 1);
    (c, (2.0 * (x - c as f64) - 1.0).clamp(-1.0, 1.0))
}

/// The level coordinate of cell `c`, local `s`.
#[inline(always)]
pub(crate) fn coordinate(n: usize, c: usize, s: f64) -> f64 {
    ((c as f64 + 0.5 * (1.0 + s)) / n as f64).clamp(0.0, 1.0)
}

impl Tables {
    /// Tables from the Chebyshev coefficients of `rho~` per cell: `full` is
    /// `[cells row-major over levels][K row-major]`, `(p+1)^m` per cell.
    /// Returns the tables (normalised to mass 1) and the mass of `rho~`.
    pub fn from_coefficients(
        p: usize,
        axes: &[usize],
        ns: &[usize],
        mut full: Vec<f64>,
    ) -> (Tables, f64) {
        let m = axes.len();
        let pp = p + 1;
        // Marginals A_l over levels 0..l-1, from A_m = full down to A_0.
        let mut marg: Vec<Vec<f64>> = vec![Vec::new(); m + 1];
        let mass = {
            let mut a = full.clone();
            for l in (0..m).rev() {
                a = integrate_last(&a, ns[l], pp, pp.pow(l as u32), 1.0 / ns[l] as f64);
            }
            a[0]
        };
        for v in full.iter_mut() {
            *v /= mass;
        }
        marg[m] = full;
        for l in (0..m).rev() {
            marg[l] = integrate_last(
                &marg[l + 1],
                ns[l],
                pp,
                pp.pow(l as u32),
                1.0 / ns[l] as f64,
            );
        }
        let levels = (0..m)
            .map(|l| level_from(&marg[l + 1], axes[l], ns, l, p))
            .collect();
        (Tables { p, levels }, mass)
    }

    /// Per-level `(cell, s)` of a point given in level coordinates.
    fn locate_all(&self, z: &[f64]) -> Vec<(usize, f64)> {
        self.levels
            .iter()
            .zip(z)
            .map(|(lv, &zl)| locate(lv.n, zl))
            .collect()
    }

    /// Earlier-cell index and weights `prod_i T_{K_i}(s_i)` of level `l`.
    fn weights(&self, loc: &[(usize, f64)], l: usize) -> (usize, Vec<f64>) {
        let pp = self.p + 1;
        let mut w = vec![1.0];
        let mut e = 0;
        let mut t = vec![0.0; pp];
        for (i, &(c, s)) in loc.iter().enumerate().take(l) {
            e = e * self.levels[i].n + c;
            poly::t_values(s, &mut t);
            w = w
                .iter()
                .flat_map(|a| t.iter().map(move |b| a * b))
                .collect();
        }
        (e, w)
    }

    /// `rho~` (mass 1) at a point in level coordinates.
    pub fn density(&self, z: &[f64]) -> f64 {
        let m = self.levels.len();
        if m == 0 {
            return 1.0;
        }
        let loc = self.locate_all(z);
        let (e, w) = self.weights(&loc, m - 1);
        let lv = &self.levels[m - 1];
        let (c, s) = loc[m - 1];
        let mut q = [0.0; MAX_COEF];
        lv.contract(e, c, &w, &mut q);
        poly::horner2(&q[..lv.nk], s).1 * 2.0 * lv.n as f64
    }

    /// The forward conditional CDFs `y_l = C_l(z_<=l) / Z_l(z_<l)`.
    pub fn cdfs(&self, z: &[f64]) -> Vec<f64> {
        let loc = self.locate_all(z);
        (0..self.levels.len())
            .map(|l| {
                let lv = &self.levels[l];
                let (e, w) = self.weights(&loc, l);
                let (c, s) = loc[l];
                let total = lv.start(e, lv.n, &w);
                let mut q = [0.0; MAX_COEF];
                lv.contract(e, c, &w, &mut q);
                if total > 0.0 {
                    (poly::horner2(&q[..lv.nk], s).0 / total).clamp(0.0, 1.0)
                } else {
                    z[l]
                }
            })
            .collect()
    }

    /// The lower-triangular Jacobian `dz/dy` (level order) at the point with
    /// level coordinates `z` and CDF values `y`, by implicit differentiation
    /// of `C_l(z_<l, z_l) = y_l Z_l(z_<l)`:
    /// `dz_l = (Z_l dy_l + sum_i (y_l dZ_l/dz_i - dC_l/dz_i) dz_i) / rho~_l`.
    #[allow(clippy::needless_range_loop)] // rows of jac are read while a new row is built
    pub fn jacobian(&self, z: &[f64], y: &[f64]) -> Vec<Vec<f64>> {
        let m = self.levels.len();
        let loc = self.locate_all(z);
        let pp = self.p + 1;
        let mut jac = vec![vec![0.0; m]; m];
        let mut t = vec![0.0; pp];
        let mut dt = vec![0.0; pp];
        for l in 0..m {
            let lv = &self.levels[l];
            let (e, w) = self.weights(&loc, l);
            let (c, s) = loc[l];
            let total = lv.start(e, lv.n, &w);
            let mut q = [0.0; MAX_COEF];
            lv.contract(e, c, &w, &mut q);
            let rho = poly::horner2(&q[..lv.nk], s).1 * 2.0 * lv.n as f64;
            let positive = rho > 0.0;
            if !positive {
                continue;
            }
            let mut row = vec![0.0; m];
            row[l] = total;
            for i in 0..l {
                // Weights with the factor of level i differentiated.
                let mut wi = vec![1.0];
                for (j, &(_, sj)) in loc.iter().enumerate().take(l) {
                    if j == i {
                        poly::t_derivatives(sj, &mut dt);
                        let sc = 2.0 * self.levels[j].n as f64;
                        wi = wi
                            .iter()
                            .flat_map(|a| dt.iter().map(move |b| a * b * sc))
                            .collect();
                    } else {
                        poly::t_values(sj, &mut t);
                        wi = wi
                            .iter()
                            .flat_map(|a| t.iter().map(move |b| a * b))
                            .collect();
                    }
                }
                let dz_total = lv.start(e, lv.n, &wi);
                let mut qi = [0.0; MAX_COEF];
                lv.contract(e, c, &wi, &mut qi);
                let dc = poly::horner2(&qi[..lv.nk], s).0;
                let coef = y[l] * dz_total - dc;
                for (r, jr) in row.iter_mut().zip(&jac[i]) {
                    *r += coef * jr;
                }
            }
            for (r, v) in jac[l].iter_mut().zip(row) {
                *r = v / rho;
            }
        }
        jac
    }

    /// Numbers the tables hold.
    pub fn entries(&self) -> usize {
        self.levels
            .iter()
            .map(|l| l.coef.len() + l.starts.len())
            .sum()
    }
}

/// Integrate out the last level of a tensor `[cells][K]` whose last cell
/// axis has `n` cells of width `h` and whose last K factor has `pp` terms;
/// `ncoef_out` is the K size of the result.
fn integrate_last(a: &[f64], n: usize, pp: usize, ncoef_out: usize, h: f64) -> Vec<f64> {
    let per_cell = ncoef_out * pp;
    let cells_out = a.len() / per_cell / n;
    let mut out = vec![0.0; cells_out * ncoef_out];
    let wts: Vec<f64> = (0..pp).map(|k| 0.5 * h * poly::integral_t(k)).collect();
    for e in 0..cells_out {
        for c in 0..n {
            let blk = &a[(e * n + c) * per_cell..(e * n + c + 1) * per_cell];
            for kk in 0..ncoef_out {
                let row = &blk[kk * pp..(kk + 1) * pp];
                out[e * ncoef_out + kk] += dot(row, &wts);
            }
        }
    }
    out
}

/// Level `l`'s table from the marginal `marg` over levels `0..=l`
/// (`[cells 0..=l][K 0..=l]`).
fn level_from(marg: &[f64], axis: usize, ns: &[usize], l: usize, p: usize) -> Level {
    let pp = p + 1;
    let n = ns[l];
    let h = 1.0 / n as f64;
    let ncoef = pp.pow(l as u32);
    let nk = p + 2;
    let ecells: usize = ns[..l].iter().product();
    let mut coef = vec![0.0; ecells * n * ncoef * nk];
    let mut starts = vec![0.0; ecells * (n + 1) * ncoef];
    let per_cell = ncoef * pp;
    let wts: Vec<f64> = (0..pp).map(|k| 0.5 * h * poly::integral_t(k)).collect();
    let mut anti = [0.0; MAX_COEF];
    let mut mono = [0.0; MAX_COEF];
    let to_mono = poly::chebyshev_to_monomial(nk);
    for e in 0..ecells {
        for kk in 0..ncoef {
            let mut run = 0.0;
            for c in 0..n {
                let cell = e * n + c;
                let d = &marg[cell * per_cell + kk * pp..cell * per_cell + (kk + 1) * pp];
                poly::antiderivative(d, &mut anti);
                poly::apply(&to_mono, &anti[..nk], &mut mono[..nk]);
                let off = (cell * ncoef + kk) * nk;
                for k in 0..nk {
                    coef[off + k] = 0.5 * h * mono[k];
                }
                coef[off] += run;
                starts[(e * (n + 1) + c) * ncoef + kk] = run;
                run += dot(d, &wts);
            }
            starts[(e * (n + 1) + n) * ncoef + kk] = run;
        }
    }
    Level {
        axis,
        n,
        ncoef,
        nk,
        coef,
        starts,
    }
}
