//! Branch and bound over boxes with a linear model of `l` on every cell.
//!
//! Parameters: star, `z = r` (`m = d`); extreme, by inclusion-exclusion
//! `l([c, r]) = sum over corners of +-S(corner)` with `S(z) = l([0, z])`
//! the star length, so `F = sum +-S(corner)/L - prod (r_k - c_k)` over
//! `(c, r)` in `[0,1]^(2d)` with `c` and `r` unordered (`c_k > r_k` gives
//! `-F` of the box with the ends swapped), `m = 2d`.
//!
//! For one segment `p + t (q - p)` the clipped star length is
//! `|pq| (t_hi - t_lo)^+` with `t_hi = min(1, (z_k - p_k)/d_k : d_k > 0)`,
//! `t_lo = max(0, (z_k - p_k)/d_k : d_k < 0)` (and a step `[p_k <= z_k]` on
//! axes with `d_k = 0`): every candidate depends on one coordinate. On a
//! cell (a box of parameters) a term is *linear* when the same candidates
//! win everywhere and `t_hi >= t_lo` throughout, *zero* when `t_hi <= t_lo`
//! throughout, otherwise *kinked*. Linear terms are folded into an affine
//! function `lin` inherited by the children; only kinked terms are passed
//! down (a kd-tree of the segments that matter). On the cell
//! `F = lin - vol + K`, `lin - vol` multilinear (its extremes over the cell
//! are at vertices) and `K` the kinked terms, bracketed by monotonicity of
//! `S`: this gives a proven upper bound whose slack is the variation of the
//! kinked terms only, and the value at the best vertex is attained.
//!
//! Vertex bounds (`m <= 6`, so at most 64 vertices): `g = t_hi - t_lo` is
//! a min of affine functions minus a max of affine functions, so concave,
//! and a term is `len/L g^+` (times its steps). A multilinear function is
//! fixed by its vertex values and its extremes over the cell are at
//! vertices, so per kinked term we add to per-vertex sums the values of
//! multilinear `U >= S/L >= W` valid on the whole cell:
//! * exact `F` at every vertex (attained);
//! * `W`: the exact vertex values when `g >= 0` at every vertex (then
//!   everywhere, `S/L = len/L g` concave, above the multilinear
//!   interpolant of its vertex values by Jensen for the product weights);
//!   else the interpolant of `g` (`S/L >= g`) or the constant `S(lo)`;
//! * `U`: `max(P, 0)` for an affine `P = len/L (u_a - w_b) >= g` (one
//!   candidate of each side, or the constants 1 and 0; convex, so below
//!   its vertex interpolant), the one of least vertex sum, or the constant
//!   `S(hi)` (monotonicity).
//!
//! With the sign of the term, the plus side takes `U` or `W` and the minus
//! side the other: `sup F <= max_v (lin - vol + sum +-U|W)(v)` and likewise
//! for `-F`. For the star discrepancy the lower side is then exact on
//! concave terms (before, it carried the slack of an affine bound), which
//! cuts the cells of the 1402-segment 3D case from 432k to 70k. Larger `m`
//! keeps the affine bound and interval arithmetic.
//!
//! Parameter intervals live on the extended line where every `x` has two
//! copies `x^- < x^+` (`S(x^+)` counts the segments lying in the face
//! `z_k = x`, `S(x^-)` does not): the domain `[0^-, 1^+]` holds every limit
//! of closed, open and half-open boxes, and a cell split at `x` becomes
//! `[lo, x^-]` and `[x^+, hi]`.
//!
//! Exact mode (2D): once a cell's kinked terms only have oblique kinks (the
//! segment lines `ell = 0`; axis kinks at endpoint coordinates are removed
//! by splitting there), `F` is piecewise `linear - w1 w2` on the
//! arrangement of those lines and the cell facets. The quadratic part
//! `-w1 w2` (`w_k = r_k - c_k`) is negative semidefinite only on subspaces
//! whose image in `(w1, w2)` is at most one-dimensional, so a maximum of
//! `|F|` in the relative interior of a face of dimension `>= 2` can be
//! moved along a direction where `F` is constant to a lower face: the max
//! is attained at a vertex or at the critical point of `F` along an edge.
//! We enumerate every line through `m - 1` planes and evaluate `F` at its
//! ends in the cell, at its crossings with the other planes and at the
//! critical point of each quadratic piece: the cell's exact maximum.

use super::{CurveBounds, CurveOptions};
use crate::{DiscrepancyError, Polyline};
use ldc_core::sum::DdSum;
use std::collections::BinaryHeap;
use std::time::Instant;

/// A point of the extended line: `x^+` (`plus`) or `x^-`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Ext {
    x: f64,
    plus: bool,
}

/// Exact float equality: the geometry needs exact ties (a segment lying in a
/// face, an endpoint on a split line), not a tolerance.
#[allow(clippy::float_cmp)]
fn same(a: f64, b: f64) -> bool {
    a == b
}

/// `min` without NaN handling (one instruction; the operands are numbers).
#[inline(always)]
fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `max` without NaN handling.
#[inline(always)]
fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// Whether a step at `p` (a segment in the hyperplane `z_k = p`) counts at `z`.
fn incl(p: f64, z: Ext) -> bool {
    p < z.x || (same(p, z.x) && z.plus)
}

#[derive(Clone, Copy, Debug)]
struct Iv {
    lo: Ext,
    hi: Ext,
}

impl Iv {
    fn width(&self) -> f64 {
        self.hi.x - self.lo.x
    }
}

/// The problem: segments, parameter layout, measure.
pub(super) struct Model<'a> {
    curve: &'a Polyline,
    d: usize,
    m: usize,
    extreme: bool,
    ncorner: usize,
    /// `log2(ncorner)`: terms are `segment << shift | corner`.
    shift: u32,
    /// Per segment, contiguous (one record per term read): `p`, `q`,
    /// `q - p`, `1 / (q - p)` (`d` values each) and `|pq| / L`.
    rec: Vec<f64>,
}

enum Class {
    Zero,
    /// `S = c + a.1 z[a.0] + b.1 z[b.0]` (`usize::MAX`: no term).
    Linear {
        c: f64,
        a: (usize, f64),
        b: (usize, f64),
    },
    Kinked {
        oblique: bool,
    },
}

const NONE: usize = usize::MAX;

/// A cell: parameter intervals, the affine model of the linear terms
/// (normalised by `1/L`, signed), the kinked terms.
#[derive(Clone, Debug)]
pub(super) struct Cell {
    iv: Vec<Iv>,
    c0: DdSum,
    g: Vec<f64>,
    kinked: Vec<u32>,
    upper: f64,
    id: u64,
}

crate::order::best_first_order!(Cell, |c| (c.upper, c.id));

impl Cell {
    /// Folds a term that is linear on the cell, `c + a.1 z_(a.0) + b.1
    /// z_(b.0)` (`NONE` for an absent parameter), into the affine model.
    fn fold_linear(&mut self, c: f64, a: (usize, f64), b: (usize, f64)) {
        self.c0.add(c);
        if a.0 != NONE {
            self.g[a.0] += a.1;
        }
        if b.0 != NONE {
            self.g[b.0] += b.1;
        }
    }
}

impl<'a> Model<'a> {
    pub(super) fn new(curve: &'a Polyline, extreme: bool) -> Self {
        let d = curve.d();
        let n = curve.segments();
        let inv_l = 1.0 / curve.length();
        let mut rec = Vec::with_capacity(n * (4 * d + 1));
        for s in 0..n {
            let (p, q) = (curve.start(s), curve.end(s));
            rec.extend_from_slice(p);
            rec.extend_from_slice(q);
            rec.extend(p.iter().zip(q).map(|(a, b)| b - a));
            rec.extend(p.iter().zip(q).map(|(a, b)| 1.0 / (b - a)));
            rec.push(inv_l * curve.segment_length(s));
        }
        Model {
            curve,
            d,
            m: if extreme { 2 * d } else { d },
            extreme,
            ncorner: if extreme { 1 << d } else { 1 },
            shift: if extreme { d as u32 } else { 0 },
            rec,
        }
    }

    /// Segment `s`: `(p, q, q - p, |pq| / L)`.
    #[inline(always)]
    fn seg(&self, s: usize) -> (&[f64], &[f64], &[f64], f64) {
        let d = self.d;
        let st = 4 * d + 1;
        let r = &self.rec[s * st..(s + 1) * st];
        (&r[..d], &r[d..2 * d], &r[2 * d..3 * d], r[4 * d])
    }

    /// `1 / (q - p)` of segment `s` (infinite on axes with `q_k = p_k`, and
    /// possibly where `|q_k - p_k|` is subnormal: callers divide there).
    #[inline(always)]
    fn inv_dir(&self, s: usize) -> &[f64] {
        let d = self.d;
        let st = 4 * d + 1;
        &self.rec[s * st + 3 * d..s * st + 4 * d]
    }

    fn terms(&self) -> usize {
        self.curve.segments() * self.ncorner
    }

    #[inline]
    fn param(&self, k: usize, corner: usize) -> usize {
        if self.extreme {
            2 * k + ((corner >> k) & 1)
        } else {
            k
        }
    }

    #[inline]
    fn sign(&self, corner: usize) -> f64 {
        if self.extreme && (self.d - corner.count_ones() as usize) % 2 == 1 {
            -1.0
        } else {
            1.0
        }
    }

    #[inline]
    fn split_term(&self, t: u32) -> (usize, usize) {
        let t = t as usize;
        (t >> self.shift, t & (self.ncorner - 1))
    }

    /// `vol` at a parameter point: `prod z_k` (star), `prod (z_2k+1 - z_2k)`.
    fn vol(&self, z: &[f64]) -> f64 {
        if self.extreme {
            (0..self.d).map(|k| z[2 * k + 1] - z[2 * k]).product()
        } else {
            z.iter().product()
        }
    }

    /// Signed, normalised value `+-S(corner)/L` of a term at a parameter point.
    fn term_value(&self, t: u32, z: &[Ext]) -> f64 {
        let (s, corner) = self.split_term(t);
        let (p, _, dir, wl) = self.seg(s);
        let (mut thi, mut tlo) = (1.0f64, 0.0f64);
        for k in 0..self.d {
            let zk = z[self.param(k, corner)];
            if dir[k] > 0.0 {
                thi = thi.min((zk.x - p[k]) / dir[k]);
            } else if dir[k] < 0.0 {
                tlo = tlo.max((zk.x - p[k]) / dir[k]);
            } else if !incl(p[k], zk) {
                return 0.0;
            }
        }
        self.sign(corner) * wl * (thi - tlo).max(0.0)
    }

    /// Classify a term on a cell; when `out.record`, also leave its
    /// candidates there (for [`Self::kinked_vertices`]).
    #[inline(always)]
    fn classify(&self, t: u32, iv: &[Iv], out: &mut Cands) -> Class {
        out.nh = 0;
        out.nl = 0;
        out.step_fail_lo = 0;
        let (s, corner) = self.split_term(t);
        let (p, q, dir, wl) = self.seg(s);
        let inv = self.inv_dir(s);
        // t_hi: candidate with the smallest range maximum, the smallest and
        // second smallest range minima
        let (mut hmax, mut harg) = (1.0f64, NONE);
        let (mut hmin1, mut hmin1_arg, mut hmin2) = (1.0f64, NONE, f64::INFINITY);
        let (mut lmin, mut larg) = (0.0f64, NONE);
        let (mut lmax1, mut lmax1_arg, mut lmax2) = (0.0f64, NONE, f64::NEG_INFINITY);
        let mut oblique = true;
        let mut step_kink = false;
        for k in 0..self.d {
            let j = self.param(k, corner);
            let (lo, hi) = (iv[j].lo, iv[j].hi);
            let dk = dir[k];
            if dk == 0.0 {
                if !incl(p[k], hi) {
                    return Class::Zero;
                }
                if !incl(p[k], lo) {
                    step_kink = true;
                    out.step_fail_lo |= 1 << (j & 63);
                }
                continue;
            }
            if out.need_oblique && ((lo.x < p[k] && p[k] < hi.x) || (lo.x < q[k] && q[k] < hi.x)) {
                oblique = false;
            }
            // (z - p_k) / d_k, by the reciprocal (within an ulp or so of the
            // quotient; every bound below carries rounding of this order)
            let (a, b) = if inv[k].is_finite() {
                ((lo.x - p[k]) * inv[k], (hi.x - p[k]) * inv[k])
            } else {
                ((lo.x - p[k]) / dk, (hi.x - p[k]) / dk)
            };
            if out.record {
                if dk > 0.0 {
                    out.hc[out.nh] = (j, a, b);
                    out.nh += 1;
                } else {
                    out.lc[out.nl] = (j, a, b);
                    out.nl += 1;
                }
            }
            if dk > 0.0 {
                // range [a, b]
                if b <= hmax {
                    hmax = b;
                    harg = k;
                }
                if a < hmin1 {
                    hmin2 = hmin1;
                    hmin1 = a;
                    hmin1_arg = k;
                } else if a < hmin2 {
                    hmin2 = a;
                }
            } else {
                // range [b, a]
                if b >= lmin {
                    lmin = b;
                    larg = k;
                }
                if a > lmax1 {
                    lmax2 = lmax1;
                    lmax1 = a;
                    lmax1_arg = k;
                } else if a > lmax2 {
                    lmax2 = a;
                }
            }
        }
        // t_hi ranges over [hmin1, hmax], t_lo over [lmin, lmax1]
        if hmax <= lmin {
            return Class::Zero;
        }
        if step_kink {
            return Class::Kinked { oblique: false };
        }
        let h_other = if hmin1_arg == harg { hmin2 } else { hmin1 };
        let l_other = if lmax1_arg == larg { lmax2 } else { lmax1 };
        let h_unique = h_other >= hmax;
        let l_unique = l_other <= lmin;
        if !(h_unique && l_unique && hmin1 >= lmax1) {
            return Class::Kinked { oblique };
        }
        let w = self.sign(corner) * wl;
        let mut c = w;
        let mut a = (NONE, 0.0);
        let mut b = (NONE, 0.0);
        if harg != NONE {
            let dk = dir[harg];
            c = -w * p[harg] / dk;
            a = (self.param(harg, corner), w / dk);
        }
        if larg != NONE {
            let dk = dir[larg];
            c += w * p[larg] / dk;
            b = (self.param(larg, corner), -w / dk);
        }
        Class::Linear { c, a, b }
    }

    /// Affine bounds of a kinked term without a step inside the cell:
    /// `A = len/L (u_a - w_b)` with `a`, `b` the candidates winning at the
    /// cell's centre. `g = t_hi - t_lo <= u_a - w_b`, so if `A >= 0` on the
    /// cell then `S = len (g)^+ <= A`; and `A - len g` is convex
    /// (`g` is concave) and separable, bounded on the cell by
    /// `delta = len/L (max_a' (u_a^max - u_a'^min) + max_b' (w_b'^max - w_b^min))`,
    /// so `A - delta <= S <= A`. Returns the signed affine part
    /// `(c, (param, coef), (param, coef))`, `delta` and the sign.
    #[allow(clippy::type_complexity)]
    #[allow(clippy::needless_range_loop)]
    fn affine_bound(
        &self,
        t: u32,
        iv: &[Iv],
    ) -> Option<(f64, (usize, f64), (usize, f64), f64, f64)> {
        let (s, corner) = self.split_term(t);
        let (p, _, dir, wl) = self.seg(s);
        // centre winners
        let (mut hc, mut ha) = (1.0f64, NONE);
        let (mut lc, mut la) = (0.0f64, NONE);
        for k in 0..self.d {
            let v = iv[self.param(k, corner)];
            if dir[k] == 0.0 {
                if !incl(p[k], v.lo) {
                    return None; // a step inside: constant bracket
                }
                continue;
            }
            let u = (0.5 * (v.lo.x + v.hi.x) - p[k]) / dir[k];
            if dir[k] > 0.0 && u < hc {
                (hc, ha) = (u, k);
            } else if dir[k] < 0.0 && u > lc {
                (lc, la) = (u, k);
            }
        }
        let range = |k: usize| -> (f64, f64) {
            let v = iv[self.param(k, corner)];
            let (a, b) = ((v.lo.x - p[k]) / dir[k], (v.hi.x - p[k]) / dir[k]);
            (a.min(b), a.max(b))
        };
        let (amin, amax) = if ha == NONE { (1.0, 1.0) } else { range(ha) };
        let (bmin, bmax) = if la == NONE { (0.0, 0.0) } else { range(la) };
        // A at the lower corner: u_a at its minimum, w_b at its maximum
        if amin - bmax < 0.0 {
            return None;
        }
        let mut dh = 0.0f64;
        let mut dl = 0.0f64;
        if ha != NONE {
            dh = dh.max(amax - 1.0);
        }
        if la != NONE {
            dl = dl.max(-bmin);
        }
        for k in 0..self.d {
            if dir[k] > 0.0 && k != ha {
                dh = dh.max(amax - range(k).0);
            } else if dir[k] < 0.0 && k != la {
                dl = dl.max(range(k).1 - bmin);
            }
        }
        let sign = self.sign(corner);
        let wabs = wl;
        let w = sign * wabs;
        let mut c = w;
        let mut a = (NONE, 0.0);
        let mut b = (NONE, 0.0);
        if ha != NONE {
            c = -w * p[ha] / dir[ha];
            a = (self.param(ha, corner), w / dir[ha]);
        }
        if la != NONE {
            c += w * p[la] / dir[la];
            b = (self.param(la, corner), -w / dir[la]);
        }
        Some((c, a, b, wabs * (dh + dl), sign))
    }

    fn lin(&self, cell: &Cell, z: &[f64]) -> f64 {
        cell.c0.value().to_f64() + cell.g.iter().zip(z).map(|(g, z)| g * z).sum::<f64>()
    }

    /// `F` at a parameter point of the cell (every coordinate in its interval).
    fn f_at(&self, cell: &Cell, z: &[Ext], zx: &[f64]) -> f64 {
        let k: f64 = cell.kinked.iter().map(|&t| self.term_value(t, z)).sum();
        self.lin(cell, zx) + k - self.vol(zx)
    }

    /// Refine a cell from its parent's model. Returns the best attained `|F|`
    /// and whether the cell was solved exactly (then `upper` is that value).
    fn eval(&self, cell: &mut Cell, exact: bool, lower: f64) -> (f64, bool) {
        let m = self.m;
        match m {
            1 => return self.eval_vertices::<2>(cell, exact, lower),
            2 => return self.eval_vertices::<4>(cell, exact, lower),
            3 => return self.eval_vertices::<8>(cell, exact, lower),
            4 => return self.eval_vertices::<16>(cell, exact, lower),
            5 => return self.eval_vertices::<32>(cell, exact, lower),
            6 => return self.eval_vertices::<64>(cell, exact, lower),
            _ => {}
        }
        let parent = std::mem::take(&mut cell.kinked);
        let mut keep = Vec::with_capacity(parent.len());
        let (mut kmin, mut kmax) = (0.0f64, 0.0f64);
        let mut oblique = true;
        // affine bounds of kinked terms: sum of +-A, one-sided slacks
        let mut tc0 = 0.0f64;
        let mut tg = vec![0.0f64; m];
        let (mut slack_plus, mut slack_minus) = (0.0f64, 0.0f64);
        let lo: Vec<Ext> = cell.iv.iter().map(|v| v.lo).collect();
        let hi: Vec<Ext> = cell.iv.iter().map(|v| v.hi).collect();
        let mut cands = Cands::new(false, exact);
        for t in parent {
            match self.classify(t, &cell.iv, &mut cands) {
                Class::Zero => {}
                Class::Linear { c, a, b } => cell.fold_linear(c, a, b),
                Class::Kinked { oblique: ob } => {
                    oblique &= ob;
                    if let Some((c, a, b, delta, sign)) = self.affine_bound(t, &cell.iv) {
                        tc0 += c;
                        if a.0 != NONE {
                            tg[a.0] += a.1;
                        }
                        if b.0 != NONE {
                            tg[b.0] += b.1;
                        }
                        if sign > 0.0 {
                            slack_minus += delta;
                        } else {
                            slack_plus += delta;
                        }
                    } else {
                        let (x, y) = (self.term_value(t, &lo), self.term_value(t, &hi));
                        kmin += x.min(y);
                        kmax += x.max(y);
                    }
                    keep.push(t);
                }
            }
        }
        cell.kinked = keep;
        if m <= 12 {
            let (mut best, mut worst) = ((f64::NEG_INFINITY, 0usize), (f64::INFINITY, 0usize));
            let mut zx = vec![0.0; m];
            for v in 0..(1usize << m) {
                for (i, z) in zx.iter_mut().enumerate() {
                    *z = if (v >> i) & 1 == 1 {
                        cell.iv[i].hi.x
                    } else {
                        cell.iv[i].lo.x
                    };
                }
                let f = self.lin(cell, &zx) - self.vol(&zx)
                    + tc0
                    + tg.iter().zip(&zx).map(|(g, z)| g * z).sum::<f64>();
                if f > best.0 {
                    best = (f, v);
                }
                if f < worst.0 {
                    worst = (f, v);
                }
            }
            cell.upper = (best.0 + kmax + slack_plus).max(-(worst.0 + kmin) + slack_minus);
            let mut attained = 0.0f64;
            for v in [best.1, worst.1] {
                let z: Vec<Ext> = (0..m)
                    .map(|i| if (v >> i) & 1 == 1 { hi[i] } else { lo[i] })
                    .collect();
                let zx: Vec<f64> = z.iter().map(|e| e.x).collect();
                attained = attained.max(self.f_at(cell, &z, &zx).abs());
            }
            // solve exactly only cells that can still beat the best value
            // (`lower` is the snapshot at the start of the batch)
            let tiny = cell.iv.iter().all(|v| v.width() < 1e-12);
            if exact
                && oblique
                && (cell.kinked.len() <= EXACT_TERMS || tiny)
                && cell.upper > lower + EXACT_TOL
            {
                let v = self.solve_cell(cell).max(attained);
                cell.upper = v;
                return (v, true);
            }
            (attained, false)
        } else {
            // interval arithmetic for many parameters
            let c0 = cell.c0.value().to_f64() + tc0;
            let (mut lmax, mut lmin) = (c0, c0);
            let gs: Vec<f64> = cell.g.iter().zip(&tg).map(|(a, b)| a + b).collect();
            for (g, v) in gs.iter().zip(&cell.iv) {
                let (a, b) = (g * v.lo.x, g * v.hi.x);
                lmax += a.max(b);
                lmin += a.min(b);
            }
            let (mut vlo, mut vhi) = (1.0f64, 1.0f64);
            for k in 0..self.d {
                let (a, b) = if self.extreme {
                    (
                        cell.iv[2 * k + 1].lo.x - cell.iv[2 * k].hi.x,
                        cell.iv[2 * k + 1].hi.x - cell.iv[2 * k].lo.x,
                    )
                } else {
                    (cell.iv[k].lo.x, cell.iv[k].hi.x)
                };
                let c = [vlo * a, vlo * b, vhi * a, vhi * b];
                vlo = c.iter().copied().fold(f64::INFINITY, f64::min);
                vhi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            }
            cell.upper = (lmax - vlo + kmax + slack_plus).max(vhi - lmin - kmin + slack_minus);
            let mut attained = 0.0f64;
            for z in [&lo, &hi] {
                let zx: Vec<f64> = z.iter().map(|e| e.x).collect();
                attained = attained.max(self.f_at(cell, z, &zx).abs());
            }
            (attained, false)
        }
    }

    /// Vertex bounds of one kinked term on a cell (module docs, "vertex
    /// bounds"): adds the signed exact values `+-S/L` at the cell's
    /// vertices to `ex`, and signed values of multilinear functions bounding
    /// the term from above and below on the whole cell to `up` and `lo`.
    #[allow(clippy::needless_range_loop)]
    fn kinked_vertices<const NV: usize>(
        &self,
        t: u32,
        cands: &Cands,
        up: &mut [f64; NV],
        lo: &mut [f64; NV],
        ex: &mut [f64; NV],
    ) {
        let (s, corner) = self.split_term(t);
        let nv = NV;
        let sign = self.sign(corner);
        let w = self.seg(s).3;
        let (hc, nh) = (&cands.hc, cands.nh);
        let (lc, nl) = (&cands.lc, cands.nl);
        // vertices where a step fails: a mask on the bit of its parameter
        let step_fail_lo = cands.step_fail_lo;
        // g = t_hi - t_lo (concave) and the exact values at the vertices
        let mut g = [0.0f64; NV];
        let mut f = [0.0f64; NV];
        let mut ub = [0.0f64; NV];
        let mut lb = [0.0f64; NV];
        // candidates outer, vertices inner (branch-free selections)
        let mut th = [1.0f64; NV];
        for &(j, a, b) in &hc[..nh] {
            for v in 0..nv {
                th[v] = fmin(th[v], if (v >> j) & 1 == 1 { b } else { a });
            }
        }
        let mut tl = [0.0f64; NV];
        for &(j, a, b) in &lc[..nl] {
            for v in 0..nv {
                tl[v] = fmax(tl[v], if (v >> j) & 1 == 1 { b } else { a });
            }
        }
        let mut gmin = f64::INFINITY;
        for v in 0..nv {
            g[v] = w * (th[v] - tl[v]);
            gmin = fmin(gmin, g[v]);
            // a failing step at `lo` fails at the vertices taking `lo` there
            let ok = (!v) & step_fail_lo == 0;
            f[v] = if ok { fmax(g[v], 0.0) } else { 0.0 };
        }
        // upper: the constant S(hi) (monotonicity), or max(P, 0) for an
        // affine P = w (u_a - w_b) >= g (one candidate of each side, or the
        // constants 1 and 0): max(P, 0) is convex, below the multilinear
        // interpolant of its vertex values. Take the least vertex sum.
        let fhi = f[nv - 1];
        let mut best = fhi * nv as f64;
        let mut best_pair: Option<(usize, usize)> = None;
        // P depends on at most two parameters (distinct: one candidate per
        // axis), so its vertex sum has at most four distinct values
        let q = nv as f64 * 0.25;
        for a in 0..=nh {
            let (ua0, ua1) = if a < nh {
                (hc[a].1, hc[a].2)
            } else {
                (1.0, 1.0)
            };
            for b in 0..=nl {
                let (wb0, wb1) = if b < nl {
                    (lc[b].1, lc[b].2)
                } else {
                    (0.0, 0.0)
                };
                let sum = q
                    * (fmax(w * (ua0 - wb0), 0.0)
                        + fmax(w * (ua0 - wb1), 0.0)
                        + fmax(w * (ua1 - wb0), 0.0)
                        + fmax(w * (ua1 - wb1), 0.0));
                if sum < best {
                    best = sum;
                    best_pair = Some((a, b));
                }
            }
        }
        match best_pair {
            None => ub[..nv].fill(fhi),
            Some((a, b)) => {
                // a parameter index beyond the cell's bits selects the constant
                let (ja, ua0, ua1) = if a < nh { hc[a] } else { (0, 1.0, 1.0) };
                let (jb, wb0, wb1) = if b < nl { lc[b] } else { (0, 0.0, 0.0) };
                for v in 0..nv {
                    let ua = if (v >> ja) & 1 == 1 { ua1 } else { ua0 };
                    let wb = if (v >> jb) & 1 == 1 { wb1 } else { wb0 };
                    // at least the exact value (rounding of the two forms)
                    ub[v] = fmax(fmax(w * (ua - wb), 0.0), f[v]);
                }
            }
        }
        // lower: exact vertex values when the term is concave on the cell
        // (no failing step, g >= 0 at every vertex hence everywhere); else
        // the multilinear interpolant of g (g concave, S >= g) or the
        // constant S(lo), whichever has the larger vertex sum.
        if step_fail_lo == 0 && gmin >= 0.0 {
            lb[..nv].copy_from_slice(&f[..nv]);
        } else {
            let flo = f[0];
            let gsum: f64 = g[..nv].iter().sum();
            if step_fail_lo == 0 && gsum > flo * nv as f64 {
                for v in 0..nv {
                    lb[v] = fmin(g[v], f[v]);
                }
            } else {
                lb[..nv].fill(flo);
            }
        }
        let (uu, ll) = if sign > 0.0 { (&ub, &lb) } else { (&lb, &ub) };
        for v in 0..nv {
            up[v] += sign * uu[v];
            lo[v] += sign * ll[v];
            ex[v] += sign * f[v];
        }
    }

    /// [`Self::eval`] with vertex bounds of the kinked terms (`m <= MAXV`).
    fn eval_vertices<const NV: usize>(
        &self,
        cell: &mut Cell,
        exact: bool,
        lower: f64,
    ) -> (f64, bool) {
        let m = self.m;
        let nv = NV;
        let parent = std::mem::take(&mut cell.kinked);
        let mut keep = Vec::with_capacity(parent.len());
        let mut oblique = true;
        let mut up = [0.0f64; NV];
        let mut lo = [0.0f64; NV];
        let mut ex = [0.0f64; NV];
        let mut cands = Cands::new(true, exact);
        for t in parent {
            match self.classify(t, &cell.iv, &mut cands) {
                Class::Zero => {}
                Class::Linear { c, a, b } => cell.fold_linear(c, a, b),
                Class::Kinked { oblique: ob } => {
                    oblique &= ob;
                    self.kinked_vertices(t, &cands, &mut up, &mut lo, &mut ex);
                    keep.push(t);
                }
            }
        }
        cell.kinked = keep;
        let c0 = cell.c0.value().to_f64();
        let mut zx = [0.0f64; MAXV];
        let (mut umax, mut lmin) = (f64::NEG_INFINITY, f64::INFINITY);
        let mut attained = 0.0f64;
        for v in 0..nv {
            for (i, z) in zx[..m].iter_mut().enumerate() {
                *z = if (v >> i) & 1 == 1 {
                    cell.iv[i].hi.x
                } else {
                    cell.iv[i].lo.x
                };
            }
            let base = c0 + cell.g.iter().zip(&zx[..m]).map(|(g, z)| g * z).sum::<f64>()
                - self.vol(&zx[..m]);
            umax = umax.max(base + up[v]);
            lmin = lmin.min(base + lo[v]);
            attained = attained.max((base + ex[v]).abs());
        }
        // the parent's bound holds on the child too
        cell.upper = umax.max(-lmin).min(cell.upper).max(attained);
        let tiny = cell.iv.iter().all(|v| v.width() < 1e-12);
        if exact
            && oblique
            && (cell.kinked.len() <= EXACT_TERMS || tiny)
            && cell.upper > lower + EXACT_TOL
        {
            let v = self.solve_cell(cell).max(attained);
            cell.upper = v;
            return (v, true);
        }
        (attained, false)
    }

    /// Split a cell: at a step lying in its boundary, else along its widest
    /// interval at the kink coordinate nearest the middle (if it is in the
    /// middle half), else in the middle. `None` if the cell is a point.
    fn split(&self, cell: Cell) -> Option<(Cell, Cell)> {
        let mut at: Option<(usize, f64)> = None;
        // the parameter with the largest slack: width times (volume slope 1 +
        // the slopes |len / (L d_k)| of the kinked terms using it), plus jumps
        let mut score: Vec<f64> = cell.iv.iter().map(|v| v.width()).collect();
        for &t in &cell.kinked {
            let (s, corner) = self.split_term(t);
            let (p, _, dir, w) = self.seg(s);
            for k in 0..self.d {
                let i = self.param(k, corner);
                let v = cell.iv[i];
                if dir[k] == 0.0 {
                    if incl(p[k], v.hi) && !incl(p[k], v.lo) {
                        score[i] += w;
                    }
                } else {
                    score[i] += v.width() * (w / dir[k]).abs();
                }
            }
        }
        let (mut j, mut sj) = (0usize, -1.0f64);
        for (i, &sc) in score.iter().enumerate() {
            if sc > sj && cell.iv[i].width() > 0.0 {
                sj = sc;
                j = i;
            }
        }
        let wj = cell.iv[j].width();
        let mid = 0.5 * (cell.iv[j].lo.x + cell.iv[j].hi.x);
        let mut best_c = (f64::INFINITY, mid);
        'terms: for &t in &cell.kinked {
            let (s, corner) = self.split_term(t);
            let (p, q, dir, _) = self.seg(s);
            for k in 0..self.d {
                let i = self.param(k, corner);
                let v = cell.iv[i];
                if dir[k] == 0.0 {
                    if incl(p[k], v.hi) && !incl(p[k], v.lo) {
                        if same(p[k], v.lo.x) || same(p[k], v.hi.x) {
                            at = Some((i, p[k]));
                            break 'terms;
                        }
                        if i == j {
                            best_c = (0.0, p[k]); // a jump: always split there
                        }
                    }
                } else if i == j {
                    for x in [p[k], q[k]] {
                        if v.lo.x < x && x < v.hi.x && (x - mid).abs() < best_c.0 {
                            best_c = ((x - mid).abs(), x);
                        }
                    }
                }
            }
        }
        let (i, x) = match at {
            Some(a) => a,
            None => {
                if wj <= 0.0 {
                    return None;
                }
                let x = if best_c.0 <= 0.25 * wj { best_c.1 } else { mid };
                if !(cell.iv[j].lo.x < x && x < cell.iv[j].hi.x) {
                    return None;
                }
                (j, x)
            }
        };
        let mut b = cell.clone();
        let mut a = cell;
        a.iv[i].hi = Ext { x, plus: false };
        b.iv[i].lo = Ext { x, plus: true };
        Some((a, b))
    }

    /// Exact maximum of `|F|` over a cell whose kinked terms only have
    /// oblique kinks (d = 2, so at most 4 parameters; module docs).
    fn solve_cell(&self, cell: &Cell) -> f64 {
        let m = self.m;
        debug_assert!(m <= MAXM);
        // hyperplanes a.z = b
        let mut planes: Vec<([f64; MAXM], f64)> = Vec::with_capacity(2 * m + cell.kinked.len());
        for i in 0..m {
            let mut a = [0.0; MAXM];
            a[i] = 1.0;
            planes.push((a, cell.iv[i].lo.x));
            if cell.iv[i].width() > 0.0 {
                planes.push((a, cell.iv[i].hi.x));
            }
        }
        for &t in &cell.kinked {
            let (s, corner) = self.split_term(t);
            let (p, _, dir, _) = self.seg(s);
            for k in 0..self.d {
                for l in (k + 1)..self.d {
                    if dir[k] == 0.0 || dir[l] == 0.0 {
                        continue;
                    }
                    // (z_k - p_k) d_l - (z_l - p_l) d_k = 0
                    let mut a = [0.0; MAXM];
                    a[self.param(k, corner)] += dir[l];
                    a[self.param(l, corner)] -= dir[k];
                    planes.push((a, p[k] * dir[l] - p[l] * dir[k]));
                }
            }
        }
        let mut best = 0.0f64;
        // the cell's vertices (covers cells without any line, e.g. points)
        let mut zx = [0.0; MAXM];
        for v in 0..(1usize << m) {
            for (i, z) in zx[..m].iter_mut().enumerate() {
                *z = if (v >> i) & 1 == 1 {
                    cell.iv[i].hi.x
                } else {
                    cell.iv[i].lo.x
                };
            }
            best = best.max(self.f_in_cell(cell, &zx).abs());
        }
        let r = m - 1;
        let np = planes.len();
        if np < r {
            return best;
        }
        let mut comb = [0usize; MAXM];
        for (i, c) in comb[..r].iter_mut().enumerate() {
            *c = i;
        }
        let mut center = [0.0; MAXM];
        for (c, v) in center.iter_mut().zip(&cell.iv) {
            *c = 0.5 * (v.lo.x + v.hi.x);
        }
        let scale: f64 = cell.iv.iter().map(|v| v.width()).fold(0.0, f64::max);
        let mut ts: Vec<f64> = Vec::with_capacity(np + 2);
        let mut fs: Vec<f64> = Vec::with_capacity(np + 2);
        loop {
            if let Some((z0, dir)) = line_through(&planes, &comb[..r], &center, m) {
                best = best.max(self.along_line(cell, &planes, &z0, &dir, scale, &mut ts, &mut fs));
            }
            // next combination
            let mut i = r;
            loop {
                if i == 0 {
                    return best;
                }
                i -= 1;
                if comb[i] < np - r + i {
                    comb[i] += 1;
                    for k in (i + 1)..r {
                        comb[k] = comb[k - 1] + 1;
                    }
                    break;
                }
            }
        }
    }

    /// `F` at a point of the cell (clamped into it; steps decided by the cell).
    fn f_in_cell(&self, cell: &Cell, z: &[f64; MAXM]) -> f64 {
        let m = self.m;
        let mut zx = [0.0; MAXM];
        let mut e = [Ext { x: 0.0, plus: true }; MAXM];
        for i in 0..m {
            let v = cell.iv[i];
            let x = z[i].clamp(v.lo.x, v.hi.x);
            let plus = if x >= v.hi.x {
                v.hi.plus
            } else if x <= v.lo.x {
                v.lo.plus
            } else {
                true
            };
            zx[i] = x;
            e[i] = Ext { x, plus };
        }
        self.f_at(cell, &e[..m], &zx[..m])
    }

    #[allow(clippy::too_many_arguments)]
    fn along_line(
        &self,
        cell: &Cell,
        planes: &[([f64; MAXM], f64)],
        z0: &[f64; MAXM],
        dir: &[f64; MAXM],
        scale: f64,
        ts: &mut Vec<f64>,
        fs: &mut Vec<f64>,
    ) -> f64 {
        let m = self.m;
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        let tol = 1e-12 * scale.max(1e-300);
        for i in 0..m {
            let (lo, hi) = (cell.iv[i].lo.x, cell.iv[i].hi.x);
            if dir[i].abs() <= 1e-14 {
                if z0[i] < lo - tol || z0[i] > hi + tol {
                    return 0.0;
                }
            } else {
                let (a, b) = ((lo - z0[i]) / dir[i], (hi - z0[i]) / dir[i]);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t0 > t1 || !t0.is_finite() || !t1.is_finite() {
            return 0.0;
        }
        ts.clear();
        fs.clear();
        ts.push(t0);
        ts.push(t1);
        for (a, b) in planes {
            let ad: f64 = (0..m).map(|i| a[i] * dir[i]).sum();
            if ad.abs() > 1e-14 {
                let t = (b - (0..m).map(|i| a[i] * z0[i]).sum::<f64>()) / ad;
                if t > t0 && t < t1 {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts.dedup();
        // quadratic coefficient of F along the line: -prod w_k(dir)
        let gamma = -self.vol(&dir[..m]);
        let point = |t: f64| -> [f64; MAXM] {
            let mut z = [0.0; MAXM];
            for i in 0..m {
                z[i] = z0[i] + t * dir[i];
            }
            z
        };
        let mut best = 0.0f64;
        for &t in ts.iter() {
            let f = self.f_in_cell(cell, &point(t));
            best = best.max(f.abs());
            fs.push(f);
        }
        if gamma != 0.0 {
            for w in 0..ts.len().saturating_sub(1) {
                let (ta, tb) = (ts[w], ts[w + 1]);
                if tb <= ta {
                    continue;
                }
                let beta = (fs[w + 1] - fs[w]) / (tb - ta) - gamma * (ta + tb);
                let tc = -beta / (2.0 * gamma);
                if tc > ta && tc < tb {
                    best = best.max(self.f_in_cell(cell, &point(tc)).abs());
                }
            }
        }
        best
    }
}

/// The candidates of a term on a cell, `(parameter, value at lo, value at
/// hi)` of `(z_k - p_k)/d_k` for `t_hi` (`d_k > 0`) and `t_lo` (`d_k < 0`),
/// and the parameters whose step fails at the cell's low end (a bit mask).
struct Cands {
    record: bool,
    /// Whether the `oblique` flag is needed (exact mode).
    need_oblique: bool,
    hc: [(usize, f64, f64); MAXV],
    lc: [(usize, f64, f64); MAXV],
    nh: usize,
    nl: usize,
    step_fail_lo: usize,
}

impl Cands {
    /// Empty candidates; `record` keeps them for the vertex bounds,
    /// `need_oblique` computes the `oblique` flag (exact mode).
    fn new(record: bool, need_oblique: bool) -> Self {
        Cands {
            record,
            need_oblique,
            hc: [(0, 0.0, 0.0); MAXV],
            lc: [(0, 0.0, 0.0); MAXV],
            nh: 0,
            nl: 0,
            step_fail_lo: 0,
        }
    }
}

/// Most parameters of the vertex bounds (`2^MAXV` vertices per cell).
const MAXV: usize = 6;

/// Most parameters of the exact mode (2D extreme).
const MAXM: usize = 4;

/// Kinked terms up to which an oblique-only cell is solved exactly.
const EXACT_TERMS: usize = 8;

/// The line through `m - 1` planes (`None` if they are dependent): a point
/// (the one nearest `center` along the direction) and the unit direction.
#[allow(clippy::needless_range_loop)]
fn line_through(
    planes: &[([f64; MAXM], f64)],
    comb: &[usize],
    center: &[f64; MAXM],
    m: usize,
) -> Option<([f64; MAXM], [f64; MAXM])> {
    let r = comb.len();
    // direction: cofactors of the r x m matrix
    let mut dir = [0.0; MAXM];
    for i in 0..m {
        let mut mat = [[0.0; MAXM + 1]; MAXM];
        for (row, &c) in comb.iter().enumerate() {
            let mut col = 0;
            for k in 0..m {
                if k != i {
                    mat[row][col] = planes[c].0[k];
                    col += 1;
                }
            }
        }
        let det = det(&mut mat, r);
        dir[i] = if i % 2 == 0 { det } else { -det };
    }
    let norm = dir[..m].iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm <= 1e-12 {
        return None;
    }
    for x in dir[..m].iter_mut() {
        *x /= norm;
    }
    let mut mat = [[0.0; MAXM + 1]; MAXM];
    for (row, &c) in comb.iter().enumerate() {
        mat[row][..m].copy_from_slice(&planes[c].0[..m]);
        mat[row][m] = planes[c].1;
    }
    mat[r][..m].copy_from_slice(&dir[..m]);
    mat[r][m] = (0..m).map(|i| dir[i] * center[i]).sum();
    let z0 = solve(&mut mat, m)?;
    Some((z0, dir))
}

/// Determinant of the leading `n x n` block by Gaussian elimination with
/// partial pivoting.
#[allow(clippy::needless_range_loop)]
fn det(a: &mut [[f64; MAXM + 1]; MAXM], n: usize) -> f64 {
    let mut det = 1.0;
    for c in 0..n {
        let mut p = c;
        for x in c..n {
            if a[x][c].abs() > a[p][c].abs() {
                p = x;
            }
        }
        if a[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            a.swap(p, c);
            det = -det;
        }
        det *= a[c][c];
        for rrow in (c + 1)..n {
            let f = a[rrow][c] / a[c][c];
            for k in c..n {
                let v = a[c][k];
                a[rrow][k] -= f * v;
            }
        }
    }
    det
}

/// Solve the augmented `n x (n+1)` system in place.
#[allow(clippy::needless_range_loop)]
fn solve(a: &mut [[f64; MAXM + 1]; MAXM], n: usize) -> Option<[f64; MAXM]> {
    for c in 0..n {
        let mut p = c;
        for x in c..n {
            if a[x][c].abs() > a[p][c].abs() {
                p = x;
            }
        }
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(p, c);
        for rrow in 0..n {
            if rrow != c {
                let f = a[rrow][c] / a[c][c];
                for k in c..=n {
                    let v = a[c][k];
                    a[rrow][k] -= f * v;
                }
            }
        }
    }
    let mut z = [0.0; MAXM];
    for i in 0..n {
        z[i] = a[i][n] / a[i][i];
    }
    Some(z)
}

/// Two evaluated children `(cell, attained, solved)`, or the upper bound
/// of a parent that cannot be split.
type Expanded = Result<[(Cell, f64, bool); 2], f64>;

/// Cells refined per batch (fixed, so results do not depend on the thread count).
const BATCH: usize = 256;

/// Best-first branch and bound: certified to `gap`, or exact (`exact`, 2D).
pub(super) fn branch_and_bound(
    model: &Model<'_>,
    gap: f64,
    exact: bool,
    options: &CurveOptions,
) -> Result<CurveBounds, DiscrepancyError> {
    let (budget, par) = (options.budget, options.par);
    // the deadline is checked between batches (a batch is milliseconds)
    let deadline = options.time_budget.map(|t| (t, Instant::now() + t));
    let m = model.m;
    let root = Cell {
        iv: vec![
            Iv {
                lo: Ext {
                    x: 0.0,
                    plus: false
                },
                hi: Ext { x: 1.0, plus: true },
            };
            m
        ],
        c0: DdSum::new(),
        g: vec![0.0; m],
        kinked: (0..model.terms() as u32).collect(),
        upper: f64::INFINITY,
        id: 0,
    };
    let thresh = if exact { EXACT_TOL } else { gap };
    let run = || -> Result<CurveBounds, DiscrepancyError> {
        let mut heap = BinaryHeap::new();
        let mut lower = 0.0f64;
        let mut evals = 0usize;
        let mut settled = 0.0f64;
        let mut next_id = 1u64;
        // the root, then the children of the popped parents, split and
        // evaluated in parallel (in a fixed order: thread-count invariant)
        let mut root = root;
        let (a, r) = model.eval(&mut root, exact, lower);
        let mut evaluated = vec![(root, a, r)];
        loop {
            evals += evaluated.len();
            for (_, a, _) in &evaluated {
                lower = lower.max(*a);
            }
            for (mut c, _, resolved) in evaluated {
                if resolved || c.upper <= lower + thresh {
                    settled = settled.max(c.upper);
                } else {
                    c.id = next_id;
                    next_id += 1;
                    heap.push(c);
                }
            }
            let top = heap.peek().map_or(lower, |c| c.upper);
            let upper = top.max(lower).max(settled);
            if heap.is_empty() || (!exact && upper - lower <= gap) {
                if exact {
                    // every cell was solved exactly or bounded by `lower` (up
                    // to the rounding tolerance)
                    let ok = upper <= lower + EXACT_TOL;
                    return Ok(CurveBounds {
                        lower,
                        upper: if ok { lower } else { upper },
                        exact: ok,
                        evaluations: evals,
                    });
                }
                return Ok(CurveBounds {
                    lower,
                    upper,
                    exact: false,
                    evaluations: evals,
                });
            }
            if evals >= budget {
                return Err(DiscrepancyError::BudgetExhausted {
                    budget,
                    lower,
                    upper,
                    gap_reached: upper - lower,
                    gap: if exact { 0.0 } else { gap },
                });
            }
            if let Some((t, end)) = deadline {
                if Instant::now() >= end {
                    return Err(DiscrepancyError::TimeBudgetBounds {
                        seconds: t.as_secs_f64(),
                        lower,
                        upper,
                        gap_reached: upper - lower,
                        gap: if exact { 0.0 } else { gap },
                    });
                }
            }
            let mut parents = Vec::with_capacity(BATCH);
            while parents.len() < BATCH {
                match heap.pop() {
                    Some(c) if c.upper > lower + thresh => parents.push(c),
                    Some(c) => settled = settled.max(c.upper),
                    None => break,
                }
            }
            let expand = |c: Cell| -> Expanded {
                let upper = c.upper;
                let (mut a, mut b) = model.split(c).ok_or(upper)?;
                let (fa, ra) = model.eval(&mut a, exact, lower);
                let (fb, rb) = model.eval(&mut b, exact, lower);
                Ok([(a, fa, ra), (b, fb, rb)])
            };
            let expanded: Vec<Expanded> = if par.is_parallel() {
                use rayon::prelude::*;
                parents.into_par_iter().map(expand).collect()
            } else {
                parents.into_iter().map(expand).collect()
            };
            evaluated = Vec::with_capacity(2 * expanded.len());
            for e in expanded {
                match e {
                    Ok(pair) => evaluated.extend(pair),
                    Err(upper) => settled = settled.max(upper),
                }
            }
        }
    };
    par.install(run)?
}

/// Pruning tolerance of the exact mode (rounding of the cell bounds).
const EXACT_TOL: f64 = 1e-14;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PointSet;

    /// A small deterministic generator (tests only).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn curve(rng: &mut Lcg, d: usize, n: usize, axis_parallel: bool) -> Polyline {
        let mut v = Vec::new();
        for i in 0..n * d {
            // some coordinates repeated: axis-parallel segments (steps)
            if axis_parallel && i >= d && rng.next() < 0.3 {
                let x = v[i - d];
                v.push(x);
            } else {
                v.push(rng.next());
            }
        }
        Polyline::from_vertices(&PointSet::new(v, d).unwrap()).unwrap()
    }

    fn random_cell(rng: &mut Lcg, model: &Model<'_>) -> Vec<Iv> {
        (0..model.m)
            .map(|_| {
                let (a, b) = (rng.next(), rng.next());
                let (a, b) = (a.min(b), a.max(b));
                // sometimes a thin cell
                let b = if rng.next() < 0.3 {
                    a + 0.05 * (b - a)
                } else {
                    b
                };
                Iv {
                    lo: Ext { x: a, plus: true },
                    hi: Ext { x: b, plus: true },
                }
            })
            .collect()
    }

    fn ml(vals: &[f64], iv: &[Iv], z: &[f64]) -> f64 {
        let m = iv.len();
        let mut out = 0.0;
        for (v, val) in vals.iter().enumerate().take(1 << m) {
            let mut wgt = 1.0;
            for i in 0..m {
                let s = (z[i] - iv[i].lo.x) / iv[i].width();
                wgt *= if (v >> i) & 1 == 1 { s } else { 1.0 - s };
            }
            out += wgt * val;
        }
        out
    }

    /// Every kinked term's multilinear bounds contain the term at random
    /// points of random cells, and its vertex values are the exact ones.
    fn term_bounds_contain<const NV: usize>(d: usize, extreme: bool, seed: u64) {
        let mut rng = Lcg(seed);
        let c = curve(&mut rng, d, 12, true);
        let model = Model::new(&c, extreme);
        assert_eq!(1 << model.m, NV);
        let mut checked = 0;
        for _ in 0..300 {
            let iv = random_cell(&mut rng, &model);
            for t in 0..model.terms() as u32 {
                let mut cands = Cands::new(true, true);
                if !matches!(model.classify(t, &iv, &mut cands), Class::Kinked { .. }) {
                    continue;
                }
                let (mut up, mut lo, mut ex) = ([0.0; NV], [0.0; NV], [0.0; NV]);
                model.kinked_vertices::<NV>(t, &cands, &mut up, &mut lo, &mut ex);
                for v in 0..NV {
                    let z: Vec<Ext> = (0..model.m)
                        .map(|i| {
                            if (v >> i) & 1 == 1 {
                                iv[i].hi
                            } else {
                                iv[i].lo
                            }
                        })
                        .collect();
                    let f = model.term_value(t, &z);
                    assert!((ex[v] - f).abs() <= 1e-15, "vertex {v}: {} vs {f}", ex[v]);
                    assert!(up[v] >= f - 1e-15 && lo[v] <= f + 1e-15);
                }
                for _ in 0..20 {
                    let zx: Vec<f64> = iv.iter().map(|v| v.lo.x + rng.next() * v.width()).collect();
                    let z: Vec<Ext> = zx.iter().map(|&x| Ext { x, plus: true }).collect();
                    let f = model.term_value(t, &z);
                    let (u, l) = (ml(&up, &iv, &zx), ml(&lo, &iv, &zx));
                    assert!(
                        u >= f - 1e-14,
                        "term {t}: upper {u} < {f} on {iv:?} at {zx:?}"
                    );
                    assert!(
                        l <= f + 1e-14,
                        "term {t}: lower {l} > {f} on {iv:?} at {zx:?}"
                    );
                }
                checked += 1;
            }
        }
        assert!(checked > 100, "only {checked} kinked terms checked");
    }

    #[test]
    fn kinked_bounds_contain_the_term() {
        term_bounds_contain::<8>(3, false, 1);
        term_bounds_contain::<8>(3, false, 2);
        term_bounds_contain::<4>(2, false, 3);
        term_bounds_contain::<16>(2, true, 4);
        term_bounds_contain::<64>(3, true, 5);
    }

    /// A cell's bound is above `|F|` at random points of the cell (brute
    /// force over every segment), and its attained value is `|F|` at a
    /// vertex.
    #[test]
    fn cell_bound_contains_brute_force() {
        for (d, extreme, seed) in [(3, false, 7u64), (2, true, 8), (3, true, 9)] {
            let mut rng = Lcg(seed);
            let c = curve(&mut rng, d, 10, true);
            let model = Model::new(&c, extreme);
            let all: Vec<u32> = (0..model.terms() as u32).collect();
            let f_brute = |z: &[Ext]| -> f64 {
                let zx: Vec<f64> = z.iter().map(|e| e.x).collect();
                all.iter().map(|&t| model.term_value(t, z)).sum::<f64>() - model.vol(&zx)
            };
            for _ in 0..200 {
                let iv = random_cell(&mut rng, &model);
                let mut cell = Cell {
                    iv: iv.clone(),
                    c0: DdSum::new(),
                    g: vec![0.0; model.m],
                    kinked: all.clone(),
                    upper: f64::INFINITY,
                    id: 0,
                };
                let (attained, _) = model.eval(&mut cell, false, 0.0);
                let mut vmax = 0.0f64;
                for v in 0..(1usize << model.m) {
                    let z: Vec<Ext> = (0..model.m)
                        .map(|i| {
                            if (v >> i) & 1 == 1 {
                                iv[i].hi
                            } else {
                                iv[i].lo
                            }
                        })
                        .collect();
                    vmax = vmax.max(f_brute(&z).abs());
                }
                assert!((attained - vmax).abs() <= 1e-13, "{attained} vs {vmax}");
                for _ in 0..50 {
                    let z: Vec<Ext> = iv
                        .iter()
                        .map(|v| Ext {
                            x: v.lo.x + rng.next() * v.width(),
                            plus: true,
                        })
                        .collect();
                    let f = f_brute(&z).abs();
                    assert!(cell.upper >= f - 1e-13, "bound {} < |F| {f}", cell.upper);
                }
            }
        }
    }
}
