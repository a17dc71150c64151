//! The tensor-train route of the time-fair transport (docs/MATH.md section
//! 7.4): for densities that depend on more axes than the full tables can
//! hold (up to [`MAX_TT_AXES`]).
//!
//! The density on the dependent axes is sampled at the nodes of the same
//! piecewise Chebyshev-Lobatto grid as the full tables (`n` cells of
//! degree `p` per axis) but never on the whole grid: a TT-cross
//! ([`cross`]) approximates the nodal tensor by a tensor train
//! `G_1[i_1] G_2[i_2] ... G_m[i_m]` from `O(m r^2 N)` values (Dolgov,
//! Anaya-Izquierdo, Fox, Scheichl 2020). Interpolating each core along its
//! axis gives `rho~(z) = G_1(z_1) ... G_m(z_m)`, a sum of products of
//! one-dimensional piecewise polynomials, whose marginals are exact
//! contractions: with `R_l = int G_l ... int G_m` (a vector) and
//! `L_l = G_1(z_1) ... G_{l-1}(z_{l-1})` (a row vector), the conditional
//! density of axis `l` is `L_l G_l(t) R_{l+1}`, a piecewise polynomial in
//! `t` whose cumulative integral is tabulated per cell exactly as the full
//! tables do with their earlier-axis weights (the `table::Level` is reused
//! with the entries of `L_l` as weights). So the map is the exact
//! Knothe-Rosenblatt map of `rho~`; the only error is `rho~ ~ rho`,
//! measured on random points held back from the build
//! ([`TtReport`]).

pub(crate) mod cross;

use super::error::TransportError;
use super::poly::{self, MAX_COEF};
use super::table::{coordinate, locate, Level};
use super::walk::{end_values, linear_guess, newton_cell};
use crate::FairError;
use cross::{Cross, NodalTt, Rng};

/// Largest number of axes the tensor-train route takes.
pub const MAX_TT_AXES: usize = 7;

/// Options of the tensor-train route ([`super::TransportOptions::tt`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TtOptions {
    /// Accuracy wanted: `max |rho~ - rho| / mean rho` at the held-back
    /// points (default 1e-3: the share of any region is then within
    /// `tol / 2` of its volume share, docs/MATH.md section 7.4; the ranks,
    /// hence the build and sampling cost, grow as `tol` shrinks).
    pub tol: f64,
    /// Cells per axis of the first grid (default 4; doubled up to
    /// `max_grid` when the interpolation error dominates).
    pub grid: usize,
    /// Largest cells per axis (default 32).
    pub max_grid: usize,
    /// Rank of the first cross sweep (default 6).
    pub rank: usize,
    /// Largest rank tried (default 48).
    pub max_rank: usize,
    /// Random points held back to measure the error (default 4096).
    pub checks: usize,
    /// Seed of the random indices and held-back points (default 1).
    pub seed: u64,
}

impl Default for TtOptions {
    fn default() -> Self {
        TtOptions {
            tol: 1e-3,
            grid: 4,
            max_grid: 32,
            rank: 6,
            max_rank: 48,
            checks: 4096,
            seed: 1,
        }
    }
}

/// What the tensor-train build reached.
#[derive(Debug, Clone, PartialEq)]
pub struct TtReport {
    /// TT ranks `r_0 = 1, r_1, .., r_m = 1` after rounding.
    pub ranks: Vec<usize>,
    /// Cells per axis.
    pub cells: usize,
    /// `max |rho~ - rho| / mean rho` at the held-back random points.
    pub max_error: f64,
    /// `mean |rho~ - rho| / mean rho` there.
    pub mean_error: f64,
    /// The share error it implies: `sup_R |int_R rho~ - int_R rho| / V`
    /// is half the L1 distance, estimated by `mean_error / 2` (and at most
    /// `max_error / 2` wherever the held-back points are representative).
    pub share_error: f64,
    /// Held-back points.
    pub checks: usize,
    /// Density evaluations of the build (cross sweeps and checks).
    pub evaluations: u64,
}

/// The tensor train of `rho~` in the piecewise Chebyshev basis, and the
/// level tables of its conditional CDFs.
#[derive(Debug, Clone)]
pub(crate) struct TtTables {
    /// Degree per cell.
    pub p: usize,
    /// One per dependent axis (weights: the entries of `L_l`).
    pub levels: Vec<Level>,
    /// `[c][a][k][b]`: Chebyshev coefficients of core `l` on cell `c`, each
    /// row of `b` padded with zeros to `stride[l]` entries (a multiple of
    /// [`LANES`], so [`advance`](Self::advance) runs on whole blocks).
    pub cores: Vec<Vec<f64>>,
    /// Row length of `cores[l]`: `ranks[l + 1]` rounded up to [`LANES`].
    pub stride: Vec<usize>,
    /// TT ranks.
    pub ranks: Vec<usize>,
    /// The build's report.
    pub report: TtReport,
}

/// Node coordinates of an axis of `n` cells, degree `p >= 1`.
pub(crate) fn axis_nodes(n: usize, p: usize) -> Vec<f64> {
    let h = 1.0 / n as f64;
    let loc = poly::lobatto(p);
    let mut x = Vec::with_capacity(n * p + 1);
    for c in 0..n {
        for &s in loc.iter().take(p) {
            x.push((c as f64 + 0.5 * (1.0 + s)) * h);
        }
    }
    x.push(1.0);
    x
}

impl TtTables {
    /// From a nodal tensor train on `n` cells of degree `p` per axis
    /// (normalised to mass 1; returns the mass).
    pub fn from_nodal(
        tt: &NodalTt,
        axes: &[usize],
        n: usize,
        p: usize,
        report: TtReport,
    ) -> (Self, f64) {
        let m = tt.n.len();
        let pp = p + 1;
        let h = 1.0 / n as f64;
        let dct = poly::coefficient_matrix(p);
        let mut cores = Vec::with_capacity(m);
        let mut line = vec![0.0; pp];
        let mut coef = vec![0.0; pp];
        for l in 0..m {
            let (ra, nl, rb) = (tt.ranks[l], tt.n[l], tt.ranks[l + 1]);
            let g = &tt.cores[l];
            let mut out = vec![0.0; n * ra * pp * rb];
            for c in 0..n {
                for a in 0..ra {
                    for b in 0..rb {
                        for (j, v) in line.iter_mut().enumerate() {
                            *v = g[(a * nl + c * p + j) * rb + b];
                        }
                        poly::apply(&dct, &line, &mut coef);
                        for (k, v) in coef.iter().enumerate() {
                            out[((c * ra + a) * pp + k) * rb + b] = *v;
                        }
                    }
                }
            }
            cores.push(out);
        }
        let wts: Vec<f64> = (0..pp).map(|k| 0.5 * h * poly::integral_t(k)).collect();
        // right integrals R_l = int G_l R_{l+1}
        let mut right: Vec<Vec<f64>> = vec![Vec::new(); m + 1];
        right[m] = vec![1.0];
        for l in (0..m).rev() {
            let (ra, rb) = (tt.ranks[l], tt.ranks[l + 1]);
            let mut r = vec![0.0; ra];
            for c in 0..n {
                for (a, ra_v) in r.iter_mut().enumerate() {
                    for k in 0..pp {
                        let row = &cores[l]
                            [((c * ra + a) * pp + k) * rb..((c * ra + a) * pp + k + 1) * rb];
                        let s: f64 = row.iter().zip(&right[l + 1]).map(|(x, y)| x * y).sum();
                        *ra_v += wts[k] * s;
                    }
                }
            }
            right[l] = r;
        }
        let mass = right[0][0];
        // normalise: core 0 and every right integral of level 0
        for v in cores[0].iter_mut() {
            *v /= mass;
        }
        right[0][0] = 1.0;
        let levels = (0..m)
            .map(|l| {
                level_from_core(
                    &cores[l],
                    &right[l + 1],
                    axes[l],
                    n,
                    p,
                    tt.ranks[l],
                    tt.ranks[l + 1],
                    if l == 0 { 1.0 / mass } else { 1.0 },
                )
            })
            .collect();
        let (cores, stride) = pad_rows(cores, &tt.ranks);
        (
            TtTables {
                p,
                levels,
                cores,
                stride,
                ranks: tt.ranks.clone(),
                report,
            },
            mass,
        )
    }

    /// `L_{l+1} = L_l G_l(z_l)` for the cell `c` and local `s` of `z_l`
    /// (`t` the Chebyshev values `T_k(s)`) into `out[..ranks[l + 1]]`.
    #[inline(always)]
    pub fn advance(&self, l: usize, c: usize, t: &[f64], left: &[f64], out: &mut [f64]) {
        let (ra, rb, stride) = (self.ranks[l], self.ranks[l + 1], self.stride[l]);
        let pp = self.p + 1;
        let rows = &self.cores[l][c * ra * pp * stride..(c + 1) * ra * pp * stride];
        advance_n(rows, stride, &t[..pp], &left[..ra], &mut out[..rb]);
    }

    /// `rho~` (mass 1) at a point in level coordinates.
    pub fn density(&self, z: &[f64]) -> f64 {
        let pp = self.p + 1;
        let mut left = vec![1.0];
        let mut t = vec![0.0; pp];
        for (l, lv) in self.levels.iter().enumerate() {
            let (c, s) = locate(lv.n, z[l]);
            poly::t_values(s, &mut t);
            let mut next = vec![0.0; self.ranks[l + 1]];
            self.advance(l, c, &t, &left, &mut next);
            left = next;
        }
        left[0]
    }

    /// The forward conditional CDFs `y_l` at `z`.
    pub fn cdfs(&self, z: &[f64]) -> Vec<f64> {
        let pp = self.p + 1;
        let mut left = vec![1.0];
        let mut t = vec![0.0; pp];
        let mut out = Vec::with_capacity(self.levels.len());
        for (l, lv) in self.levels.iter().enumerate() {
            let (c, s) = locate(lv.n, z[l]);
            let total = lv.start(0, lv.n, &left);
            let mut q = [0.0; MAX_COEF];
            lv.contract(0, c, &left, &mut q);
            out.push(if total > 0.0 {
                (poly::horner2(&q[..lv.nk], s).0 / total).clamp(0.0, 1.0)
            } else {
                z[l]
            });
            poly::t_values(s, &mut t);
            let mut next = vec![0.0; self.ranks[l + 1]];
            self.advance(l, c, &t, &left, &mut next);
            left = next;
        }
        out
    }

    /// The lower-triangular Jacobian `dz/dy` at level coordinates `z` with
    /// CDF values `y` (implicit differentiation as for the full tables:
    /// `dz_l = (Z_l dy_l + sum_i (y_l dZ_l/dz_i - dC_l/dz_i) dz_i) / rho_l`,
    /// the derivatives of `L_l` carried along).
    #[allow(clippy::needless_range_loop)] // rows of jac are read while a new row is built
    pub fn jacobian(&self, z: &[f64], y: &[f64]) -> Vec<Vec<f64>> {
        let m = self.levels.len();
        let pp = self.p + 1;
        let mut jac = vec![vec![0.0; m]; m];
        let mut left = vec![1.0];
        // dleft[i] = dL_l / dz_i for i < l
        let mut dleft: Vec<Vec<f64>> = Vec::new();
        let mut t = vec![0.0; pp];
        let mut dt = vec![0.0; pp];
        for l in 0..m {
            let lv = &self.levels[l];
            let (c, s) = locate(lv.n, z[l]);
            let total = lv.start(0, lv.n, &left);
            let mut q = [0.0; MAX_COEF];
            lv.contract(0, c, &left, &mut q);
            let rho = poly::horner2(&q[..lv.nk], s).1 * 2.0 * lv.n as f64;
            if rho > 0.0 {
                let mut row = vec![0.0; m];
                row[l] = total;
                for i in 0..l {
                    let dz_total = lv.start(0, lv.n, &dleft[i]);
                    let mut qi = [0.0; MAX_COEF];
                    lv.contract(0, c, &dleft[i], &mut qi);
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
            poly::t_values(s, &mut t);
            poly::t_derivatives(s, &mut dt);
            let sc = 2.0 * lv.n as f64;
            for v in dt.iter_mut() {
                *v *= sc;
            }
            let rb = self.ranks[l + 1];
            let mut next_d = Vec::with_capacity(l + 1);
            for d in &dleft {
                let mut nd = vec![0.0; rb];
                self.advance(l, c, &t, d, &mut nd);
                next_d.push(nd);
            }
            let mut nd = vec![0.0; rb];
            self.advance(l, c, &dt, &left, &mut nd);
            next_d.push(nd);
            dleft = next_d;
            let mut next = vec![0.0; rb];
            self.advance(l, c, &t, &left, &mut next);
            left = next;
        }
        jac
    }

    /// Numbers held.
    pub fn entries(&self) -> usize {
        self.cores.iter().map(Vec::len).sum::<usize>()
            + self
                .levels
                .iter()
                .map(|l| l.coef.len() + l.starts.len())
                .sum::<usize>()
    }
}

/// Lanes of one vector register of `f64` (AVX2): the core rows are padded
/// to a multiple of it.
const LANES: usize = 4;

/// The cores with every row of `b` padded with zeros to a multiple of
/// [`LANES`], and the padded row lengths.
fn pad_rows(cores: Vec<Vec<f64>>, ranks: &[usize]) -> (Vec<Vec<f64>>, Vec<usize>) {
    let stride: Vec<usize> = ranks[1..]
        .iter()
        .map(|&rb| rb.div_ceil(LANES) * LANES)
        .collect();
    let cores = cores
        .into_iter()
        .zip(ranks[1..].iter().zip(&stride))
        .map(|(core, (&rb, &st))| {
            let mut out = vec![0.0; core.len() / rb * st];
            for (o, row) in out.chunks_exact_mut(st).zip(core.chunks_exact(rb)) {
                o[..rb].copy_from_slice(row);
            }
            out
        })
        .collect();
    (cores, stride)
}

/// `out[b] = sum_a left[a] sum_k t[k] rows[a][k][b]` (`rows`: one cell's
/// `[a][k][b]`, rows of `stride` entries, `t` the `p + 1` Chebyshev
/// values): blocks of 16, 8 or 4 outputs stay in registers while every row
/// passes. Only the block width is a compile-time constant: the kernel is
/// inlined into every walker's SIMD path, so each variant costs build time.
#[inline(always)]
fn advance_n(rows: &[f64], stride: usize, t: &[f64], left: &[f64], out: &mut [f64]) {
    let mut b = 0;
    while b < out.len() {
        let args = (rows, stride, b, t, left, &mut *out);
        if b + 4 * LANES <= stride {
            advance_block::<{ 4 * LANES }>(args);
            b += 4 * LANES;
        } else if b + 2 * LANES <= stride {
            advance_block::<{ 2 * LANES }>(args);
            b += 2 * LANES;
        } else {
            advance_block::<LANES>(args);
            b += LANES;
        }
    }
}

/// Outputs `b..b + W` (those below `out.len()`) of [`advance_n`], for
/// `b + W <= stride`. Rows are taken in pairs, the first of each pair into
/// one set of accumulators and the second into another, so that the
/// additions overlap; slicing whole rows (`chunks_exact`) lets the
/// compiler drop the bounds checks.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn advance_block<const W: usize>(
    (rows, stride, b, t, left, out): (&[f64], usize, usize, &[f64], &[f64], &mut [f64]),
) {
    let (mut even, mut odd) = ([0.0; W], [0.0; W]);
    let add = |acc: &mut [f64; W], w: f64, row: &[f64]| {
        if let Some(row) = row[b..].first_chunk::<W>() {
            for i in 0..W {
                acc[i] += w * row[i];
            }
        }
    };
    for (block, &la) in rows.chunks_exact(t.len() * stride).zip(left) {
        let mut pairs = block.chunks_exact(2 * stride);
        let mut tk = t.chunks_exact(2);
        for (pair, tt) in pairs.by_ref().zip(tk.by_ref()) {
            let (r0, r1) = pair.split_at(stride);
            add(&mut even, la * tt[0], r0);
            add(&mut odd, la * tt[1], r1);
        }
        if let ([t_last], false) = (tk.remainder(), pairs.remainder().is_empty()) {
            add(&mut even, la * t_last, pairs.remainder());
        }
    }
    for (i, o) in out.iter_mut().skip(b).take(W).enumerate() {
        *o = even[i] + odd[i];
    }
}

/// Level `l`'s cumulative tables from core `l` contracted with the right
/// integral `R_{l+1}`: per cell `c` and left index `a`, the monomial
/// coefficients of `int_0^t L_a G_l(s) R_{l+1}` (as `table::level_from`
/// does per earlier Chebyshev index). `scale` is already applied to the
/// core (kept for the signature's clarity: 1 after normalisation).
#[allow(clippy::too_many_arguments)]
fn level_from_core(
    core: &[f64],
    right: &[f64],
    axis: usize,
    n: usize,
    p: usize,
    ra: usize,
    rb: usize,
    _scale: f64,
) -> Level {
    let pp = p + 1;
    let nk = p + 2;
    let h = 1.0 / n as f64;
    let wts: Vec<f64> = (0..pp).map(|k| 0.5 * h * poly::integral_t(k)).collect();
    let to_mono = poly::chebyshev_to_monomial(nk);
    let mut coef = vec![0.0; n * ra * nk];
    let mut starts = vec![0.0; (n + 1) * ra];
    let mut d = vec![0.0; pp];
    let mut anti = [0.0; MAX_COEF];
    let mut mono = [0.0; MAX_COEF];
    for a in 0..ra {
        let mut run = 0.0;
        for c in 0..n {
            for (k, dk) in d.iter_mut().enumerate() {
                let row = &core[((c * ra + a) * pp + k) * rb..((c * ra + a) * pp + k + 1) * rb];
                *dk = row.iter().zip(right).map(|(x, y)| x * y).sum();
            }
            poly::antiderivative(&d, &mut anti);
            poly::apply(&to_mono, &anti[..nk], &mut mono[..nk]);
            let off = (c * ra + a) * nk;
            for k in 0..nk {
                coef[off + k] = 0.5 * h * mono[k];
            }
            coef[off] += run;
            starts[c * ra + a] = run;
            run += d.iter().zip(&wts).map(|(x, y)| x * y).sum::<f64>();
        }
        starts[n * ra + a] = run;
    }
    Level {
        axis,
        n,
        ncoef: ra,
        nk,
        coef,
        starts,
    }
}

/// The density at a batch of points (level coordinates).
pub(crate) type PointSampler<'a> = dyn FnMut(&[Vec<f64>]) -> Result<Vec<f64>, FairError> + 'a;

/// Build the tensor-train tables of `f` (a density on the level
/// coordinates `z in [0,1]^m`, evaluated in batches) with degree `p`:
/// cross sweeps with growing rank until the nodal tensor train holds at
/// random grid points, rounding, then the error at held-back random points
/// of the box; the grid is refined while the interpolation error dominates.
pub(crate) fn build(
    f: &mut PointSampler<'_>,
    axes: &[usize],
    p: usize,
    opts: &TtOptions,
) -> Result<(TtTables, f64), FairError> {
    let m = axes.len();
    let bad = |what: &'static str, value: String, valid: &str| -> FairError {
        TransportError::Option {
            what,
            value,
            valid: valid.to_string(),
        }
        .into()
    };
    if p == 0 {
        return Err(bad(
            "degree",
            "0".into(),
            "1..=8 for the tensor-train route",
        ));
    }
    if !(opts.tol.is_finite() && opts.tol > 0.0) {
        return Err(bad("tt.tol", opts.tol.to_string(), "a finite number > 0"));
    }
    if opts.grid == 0 || opts.max_grid < opts.grid {
        return Err(bad(
            "tt.grid",
            format!("{} (max {})", opts.grid, opts.max_grid),
            "at least 1 and at most tt.max_grid",
        ));
    }
    if opts.rank == 0 || opts.max_rank < opts.rank {
        return Err(bad(
            "tt.rank",
            format!("{} (max {})", opts.rank, opts.max_rank),
            "at least 1 and at most tt.max_rank",
        ));
    }
    let mut rng = Rng::new(opts.seed);
    let checks = opts.checks.max(64);
    let held: Vec<Vec<f64>> = (0..checks)
        .map(|_| (0..m).map(|_| rng.uniform()).collect())
        .collect();
    let exact = f(&held)?;
    let mut evaluations = checks as u64;
    let mut cells = opts.grid;
    let mut rank = opts.rank;
    let mut last;
    loop {
        let nodes: Vec<Vec<f64>> = (0..m).map(|_| axis_nodes(cells, p)).collect();
        let n: Vec<usize> = nodes.iter().map(Vec::len).collect();
        let mut count = 0u64;
        let mut sample = |idx: &[Vec<usize>]| -> Result<Vec<f64>, FairError> {
            count += idx.len() as u64;
            let pts: Vec<Vec<f64>> = idx
                .iter()
                .map(|i| i.iter().enumerate().map(|(l, &k)| nodes[l][k]).collect())
                .collect();
            f(&pts)
        };
        let mut cross = Cross::new(&n, rank, &mut rng);
        // random grid points for the cross's own error
        let grid_checks: Vec<Vec<usize>> = (0..256)
            .map(|_| n.iter().map(|&k| rng.below(k)).collect())
            .collect();
        let grid_exact = sample(&grid_checks)?;
        let grid_mean = grid_exact.iter().sum::<f64>() / grid_exact.len() as f64;
        let grid_tol = 0.1 * opts.tol;
        let mut tt;
        loop {
            tt = cross.sweep_right(&mut sample)?;
            let err = grid_checks
                .iter()
                .zip(&grid_exact)
                .map(|(i, e)| (tt.eval(i) - e).abs())
                .fold(0.0_f64, f64::max)
                / grid_mean;
            if err <= grid_tol || rank >= opts.max_rank {
                break;
            }
            cross.sweep_left(&mut sample)?;
            rank = (rank * 3 / 2 + 1).min(opts.max_rank);
            cross.pad(rank, &mut rng);
        }
        let tt = cross::round(&tt, 0.1 * grid_tol);
        evaluations += count;
        let report = TtReport {
            ranks: tt.ranks.clone(),
            cells,
            max_error: 0.0,
            mean_error: 0.0,
            share_error: 0.0,
            checks,
            evaluations,
        };
        let (tables, mass) = TtTables::from_nodal(&tt, axes, cells, p, report);
        let (mut worst, mut sum) = (0.0_f64, 0.0);
        let mut negative = None;
        for (z, e) in held.iter().zip(&exact) {
            let approx = tables.density(z);
            let err = (approx - e / mass).abs();
            worst = worst.max(err);
            sum += err;
            if negative.is_none() && *e > 0.0 && approx <= 0.0 {
                negative = Some((z.clone(), approx * mass, *e));
            }
        }
        let mean = sum / checks as f64;
        let grid_err = grid_checks
            .iter()
            .zip(&grid_exact)
            .map(|(i, e)| (tt.eval(i) - e).abs())
            .fold(0.0_f64, f64::max)
            / mass;
        if worst <= opts.tol && negative.is_none() {
            let mut tables = tables;
            tables.report.max_error = worst;
            tables.report.mean_error = mean;
            tables.report.share_error = 0.5 * mean;
            return Ok((tables, mass));
        }
        last = (worst, negative);
        // the interpolation error dominates: refine the grid; else the rank
        // ran out
        if grid_err < 0.25 * worst && cells * 2 <= opts.max_grid {
            cells *= 2;
            continue;
        }
        break;
    }
    match last {
        (_, Some((point, value, exact))) => Err(TransportError::NotPositive {
            degree: p,
            point,
            value,
            exact,
        }
        .into()),
        (reached, None) => Err(TransportError::Accuracy {
            reached,
            tol: opts.tol,
            cells,
            degree: p,
            checks,
        }
        .into()),
    }
}

/// Per-level state of a walk: the cell and local coordinate found last and,
/// while the walk stays in that cell, the two before (for the first guess).
#[derive(Debug, Clone, Copy)]
struct State {
    cell: usize,
    s: f64,
    prev: f64,
    prev2: f64,
    /// How many of `s`, `prev`, `prev2` are valid (0 to 3).
    known: u8,
}

/// `u = T(y)` along a path of nearby points for the tensor-train tables:
/// each level starts its cell search and Newton iteration where the
/// previous point ended (extrapolated from the last three points of the
/// same cell, as the full tables' walker does).
#[derive(Debug, Clone)]
pub(crate) struct TtWalker<'a> {
    tables: &'a TtTables,
    state: Vec<State>,
    left: Vec<Vec<f64>>,
    t: [f64; MAX_COEF],
}

impl<'a> TtWalker<'a> {
    pub fn new(tables: &'a TtTables) -> Self {
        let m = tables.levels.len();
        let mut left: Vec<Vec<f64>> = (0..=m).map(|l| vec![0.0; tables.ranks[l]]).collect();
        left[0][0] = 1.0;
        TtWalker {
            tables,
            state: vec![
                State {
                    cell: 0,
                    s: 0.0,
                    prev: 0.0,
                    prev2: 0.0,
                    known: 0,
                };
                m
            ],
            left,
            t: [0.0; MAX_COEF],
        }
    }

    pub fn reset(&mut self) {
        for s in &mut self.state {
            s.known = 0;
        }
    }

    /// Level coordinates `z` from CDF values `y`.
    #[inline(always)]
    pub fn map_levels(&mut self, y: &[f64], z: &mut [f64]) {
        let tabs = self.tables;
        let pp = tabs.p + 1;
        for (l, lv) in tabs.levels.iter().enumerate() {
            let n = lv.n;
            let st = self.state[l];
            let (done, rest) = self.left.split_at_mut(l + 1);
            let w = &done[l];
            let yl = y[l];
            let (c, s) = if yl <= 0.0 {
                (0, -1.0)
            } else if yl >= 1.0 {
                (n - 1, 1.0)
            } else {
                let total = lv.start(0, n, w);
                let target = yl * total;
                let nk = lv.nk;
                let mut q = [0.0; MAX_COEF];
                let mut c = st.cell.min(n - 1);
                lv.contract(0, c, w, &mut q);
                let (a, b) = end_values(&q[..nk]);
                if !(target >= a && target <= b) {
                    c = lv.find_cell(0, w, target, c);
                    lv.contract(0, c, w, &mut q);
                }
                let s0 = if st.known > 0 && st.cell == c {
                    // the curve is sampled at equal steps: quadratic,
                    // linear or constant extrapolation
                    match st.known {
                        3 => 3.0 * (st.s - st.prev) + st.prev2,
                        2 => 2.0 * st.s - st.prev,
                        _ => st.s,
                    }
                } else {
                    linear_guess(&q[..nk], target)
                };
                (c, newton_cell(&q[..nk], target, s0))
            };
            let same = st.known > 0 && st.cell == c;
            self.state[l] = State {
                cell: c,
                s,
                prev: st.s,
                prev2: st.prev,
                known: if same { (st.known + 1).min(3) } else { 1 },
            };
            z[l] = coordinate(n, c, s);
            if l + 1 < tabs.levels.len() {
                poly::t_values(s, &mut self.t[..pp]);
                tabs.advance(l, c, &self.t[..pp], w, &mut rest[0]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transport::error::MAX_DEGREE;

    /// The blocked kernel against the triple sum it computes, for ranks
    /// below, at and above each block width (1 to 37) and every degree.
    #[test]
    fn advance_is_the_triple_sum() {
        let mut rng = Rng::new(7);
        for pp in 2..=MAX_DEGREE + 1 {
            for (ra, rb) in [
                (1, 1),
                (3, 2),
                (5, 4),
                (2, 7),
                (6, 13),
                (4, 16),
                (17, 29),
                (9, 37),
            ] {
                let core: Vec<f64> = (0..2 * ra * pp * rb).map(|_| rng.uniform() - 0.5).collect();
                let ranks = [ra, rb];
                let (padded, stride) = pad_rows(vec![core.clone()], &ranks);
                let tables = TtTables {
                    p: pp - 1,
                    levels: Vec::new(),
                    cores: padded,
                    stride,
                    ranks: ranks.to_vec(),
                    report: TtReport {
                        ranks: ranks.to_vec(),
                        cells: 2,
                        max_error: 0.0,
                        mean_error: 0.0,
                        share_error: 0.0,
                        checks: 0,
                        evaluations: 0,
                    },
                };
                let t: Vec<f64> = (0..pp).map(|_| rng.uniform() * 2.0 - 1.0).collect();
                let left: Vec<f64> = (0..ra).map(|_| rng.uniform()).collect();
                for c in 0..2 {
                    let mut out = vec![f64::NAN; rb + 3];
                    tables.advance(0, c, &t, &left, &mut out);
                    for b in 0..rb {
                        let mut want = 0.0;
                        for a in 0..ra {
                            for k in 0..pp {
                                want += left[a] * t[k] * core[((c * ra + a) * pp + k) * rb + b];
                            }
                        }
                        let got = out[b];
                        assert!(
                            (got - want).abs() <= 1e-14 * (ra * pp) as f64,
                            "pp {pp} ranks {ra}x{rb} cell {c} b {b}: {got} vs {want}"
                        );
                    }
                    assert!(out[rb..].iter().all(|v| v.is_nan()), "wrote past rank {rb}");
                }
            }
        }
    }
}
