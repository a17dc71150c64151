//! The model of the cell engine: points of the extended line, parameter
//! intervals, cells with their affine part, and the classification of a
//! segment's term on a cell (linear, zero or kinked) with its candidates.

use super::*;

pub(crate) use ldc_core::search::{same, Ext, Interval};

/// `min` without NaN handling (one instruction; the operands are numbers).
#[inline(always)]
pub(super) fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `max` without NaN handling.
#[inline(always)]
pub(super) fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// Whether a step at `p` (a segment in the hyperplane `z_k = p`) counts at `z`.
#[inline]
pub(super) fn incl(p: f64, z: Ext) -> bool {
    z.holds_below(p)
}

/// The problem: segments, parameter layout, measure.
pub(crate) struct Model<'a> {
    pub(super) curve: &'a Polyline,
    pub(super) d: usize,
    pub(super) m: usize,
    pub(super) extreme: bool,
    pub(super) ncorner: usize,
    /// `log2(ncorner)`: terms are `segment << shift | corner`.
    pub(super) shift: u32,
    /// Per segment, contiguous (one record per term read): `p`, `q`,
    /// `q - p`, `1 / (q - p)` (`d` values each) and `|pq| / L`.
    pub(super) rec: Vec<f64>,
}

pub(super) enum Class {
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

pub(super) const NONE: usize = usize::MAX;

/// A cell: parameter intervals, the affine model of the linear terms
/// (normalised by `1/L`, signed), the kinked terms.
#[derive(Clone, Debug)]
pub(crate) struct Cell {
    pub(super) iv: Vec<Interval>,
    pub(super) c0: DdSum,
    pub(super) g: Vec<f64>,
    pub(super) kinked: Vec<u32>,
    pub(super) upper: f64,
}

impl Cell {
    /// Folds a term that is linear on the cell, `c + a.1 z_(a.0) + b.1
    /// z_(b.0)` (`NONE` for an absent parameter), into the affine model.
    pub(super) fn fold_linear(&mut self, c: f64, a: (usize, f64), b: (usize, f64)) {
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
    pub(crate) fn new(curve: &'a Polyline, extreme: bool) -> Self {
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
    pub(super) fn seg(&self, s: usize) -> (&[f64], &[f64], &[f64], f64) {
        let d = self.d;
        let st = 4 * d + 1;
        let r = &self.rec[s * st..(s + 1) * st];
        (&r[..d], &r[d..2 * d], &r[2 * d..3 * d], r[4 * d])
    }

    /// `1 / (q - p)` of segment `s` (infinite on axes with `q_k = p_k`, and
    /// possibly where `|q_k - p_k|` is subnormal: callers divide there).
    #[inline(always)]
    pub(super) fn inv_dir(&self, s: usize) -> &[f64] {
        let d = self.d;
        let st = 4 * d + 1;
        &self.rec[s * st + 3 * d..s * st + 4 * d]
    }

    pub(super) fn terms(&self) -> usize {
        self.curve.segments() * self.ncorner
    }

    #[inline]
    pub(super) fn param(&self, k: usize, corner: usize) -> usize {
        if self.extreme {
            2 * k + ((corner >> k) & 1)
        } else {
            k
        }
    }

    #[inline]
    pub(super) fn sign(&self, corner: usize) -> f64 {
        if self.extreme && (self.d - corner.count_ones() as usize) % 2 == 1 {
            -1.0
        } else {
            1.0
        }
    }

    #[inline]
    pub(super) fn split_term(&self, t: u32) -> (usize, usize) {
        let t = t as usize;
        (t >> self.shift, t & (self.ncorner - 1))
    }

    /// `vol` at a parameter point: `prod z_k` (star), `prod (z_2k+1 - z_2k)`.
    pub(super) fn vol(&self, z: &[f64]) -> f64 {
        if self.extreme {
            (0..self.d).map(|k| z[2 * k + 1] - z[2 * k]).product()
        } else {
            z.iter().product()
        }
    }

    /// Signed, normalised value `+-S(corner)/L` of a term at a parameter point.
    pub(super) fn term_value(&self, t: u32, z: &[Ext]) -> f64 {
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
    pub(super) fn classify(&self, t: u32, iv: &[Interval], out: &mut Cands) -> Class {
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
    pub(super) fn affine_bound(
        &self,
        t: u32,
        iv: &[Interval],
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

    pub(super) fn lin(&self, cell: &Cell, z: &[f64]) -> f64 {
        cell.c0.value().to_f64() + cell.g.iter().zip(z).map(|(g, z)| g * z).sum::<f64>()
    }

    /// `F` at a parameter point of the cell (every coordinate in its interval).
    pub(super) fn f_at(&self, cell: &Cell, z: &[Ext], zx: &[f64]) -> f64 {
        let k: f64 = cell.kinked.iter().map(|&t| self.term_value(t, z)).sum();
        self.lin(cell, zx) + k - self.vol(zx)
    }
}

/// The candidates of a term on a cell, `(parameter, value at lo, value at
/// hi)` of `(z_k - p_k)/d_k` for `t_hi` (`d_k > 0`) and `t_lo` (`d_k < 0`),
/// and the parameters whose step fails at the cell's low end (a bit mask).
pub(super) struct Cands {
    pub(super) record: bool,
    /// Whether the `oblique` flag is needed (exact mode).
    pub(super) need_oblique: bool,
    pub(super) hc: [(usize, f64, f64); MAXV],
    pub(super) lc: [(usize, f64, f64); MAXV],
    pub(super) nh: usize,
    pub(super) nl: usize,
    pub(super) step_fail_lo: usize,
}

impl Cands {
    /// Empty candidates; `record` keeps them for the vertex bounds,
    /// `need_oblique` computes the `oblique` flag (exact mode).
    pub(super) fn new(record: bool, need_oblique: bool) -> Self {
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
pub(super) const MAXV: usize = 6;

/// Most parameters of the exact mode (2D extreme).
pub(super) const MAXM: usize = 4;

/// Kinked terms up to which an oblique-only cell is solved exactly.
pub(super) const EXACT_TERMS: usize = 8;
