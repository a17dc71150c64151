//! The exact solver of one 4D cell: its corner models, bounds, and the
//! enumeration of lines through three planes (module docs of `extreme2d`,
//! *Exact cells*).

use super::*;

/// A plane `n . z = c` of the 4D parameter space `z = (c1, r1, c2, r2)`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Plane {
    pub(super) n: [f64; 4],
    pub(super) c: f64,
}

/// Corners of a box: (x parameter, y parameter, sign in the inclusion-exclusion).
pub(super) const CORNERS: [(usize, usize, f64); 4] =
    [(1, 3, 1.0), (0, 3, -1.0), (1, 2, -1.0), (0, 2, 1.0)];

/// The exact solver of one 4D cell (module docs).
pub(super) struct Cell4<'a> {
    pub(super) curve: &'a Polyline,
    pub(super) iv: [Interval; 4],
    /// Per corner: affine part `(alpha, beta, gamma)` and the kinked segments.
    pub(super) aff: [(f64, f64, f64); 4],
    pub(super) kinked: [Vec<usize>; 4],
}

pub(super) const ORIGIN: Ext = Ext {
    x: 0.0,
    plus: false,
};

/// [`Cell4::model_bound`] from the affine parts and the sums `kmin, kmax`
/// (divided by `L`) of the ranges of the kinked terms.
pub(super) fn multilinear_bound(
    iv: &[Interval; 4],
    aff: &[(f64, f64, f64); 4],
    ltot: f64,
    kmin: f64,
    kmax: f64,
) -> f64 {
    // the affine parts summed to `k0 + c . z`, then the 16 vertices as
    // 4 x-choices times 4 y-choices of `(k0 + c.z) / L - w1 w2`
    let mut c = [0.0f64; 4];
    let mut k0 = 0.0f64;
    for (ci, &(i, j, sg)) in CORNERS.iter().enumerate() {
        let (al, be, ga) = aff[ci];
        k0 += sg * al;
        c[i] += sg * be;
        c[j] += sg * ga;
    }
    vertex_bound(iv, k0, c, ltot, kmin, kmax)
}

/// The bound of [`multilinear_bound`] from the summed affine part `k0 + c . z`.
pub(super) fn vertex_bound(
    iv: &[Interval; 4],
    k0: f64,
    c: [f64; 4],
    ltot: f64,
    kmin: f64,
    kmax: f64,
) -> f64 {
    let inv = 1.0 / ltot;
    let k0 = k0 * inv;
    let side = |p: usize| {
        let (l0, h0, l1, h1) = (iv[p].lo.x, iv[p].hi.x, iv[p + 1].lo.x, iv[p + 1].hi.x);
        [(l0, l1), (h0, l1), (l0, h1), (h0, h1)]
            .map(|(z0, z1)| ((c[p] * z0 + c[p + 1] * z1) * inv, z1 - z0))
    };
    let (sx, sy) = (side(0), side(2));
    let (mut mmax, mut mmin) = (f64::NEG_INFINITY, f64::INFINITY);
    for &(ax, w1) in &sx {
        for &(ay, w2) in &sy {
            let m = k0 + ax + ay - w1 * w2;
            mmax = mmax.max(m);
            mmin = mmin.min(m);
        }
    }
    // rounding of the affine fit and the sums
    let slack = 1e-14 * (1.0 + mmax.abs() + mmin.abs());
    ((mmax + kmax).max(-(mmin + kmin)) + slack).min(1.0)
}

impl<'a> Cell4<'a> {
    /// The model of a cell inside the grid cells of `grid` (one per corner):
    /// only the segments crossing a corner's grid cell are examined, those
    /// not crossing the corner's own cell join the affine part.
    pub(super) fn new(curve: &'a Polyline, iv: [Interval; 4], grid: [&Grid2; 4]) -> Self {
        let mut aff = [(0.0, 0.0, 0.0); 4];
        let mut kinked: [Vec<usize>; 4] = Default::default();
        for (ci, &(i, j, _)) in CORNERS.iter().enumerate() {
            let (ca, cb) = (iv[i], iv[j]);
            let g = grid[ci];
            let open = !same(ca.lo.x, ca.hi.x) && !same(cb.lo.x, cb.hi.x);
            let mut rest = Vec::new();
            for &s in &g.cross {
                if open && crosses(curve, s, ca, cb) {
                    kinked[ci].push(s);
                } else {
                    rest.push(s);
                }
            }
            let (al, be, ga) = g.aff;
            let sum = |a: Ext, b: Ext| {
                let mut acc = DdSum::new();
                acc.add(al);
                acc.add(be * a.x);
                acc.add(ga * b.x);
                for &s in &rest {
                    acc.add(seg_box(curve, s, [ORIGIN; 2], [a, b]));
                }
                acc.value().to_f64()
            };
            aff[ci] = fit(ca, cb, sum);
        }
        Cell4 {
            curve,
            iv,
            aff,
            kinked,
        }
    }

    /// Exact `l` of the (extended) box at a point of the cell's closure.
    pub(super) fn length_at(&self, e: [Ext; 4]) -> f64 {
        let mut l = DdSum::new();
        for (ci, &(i, j, sg)) in CORNERS.iter().enumerate() {
            let (al, be, ga) = self.aff[ci];
            let mut s = DdSum::new();
            s.add(al);
            s.add(be * e[i].x);
            s.add(ga * e[j].x);
            for &k in &self.kinked[ci] {
                s.add(seg_box(self.curve, k, [ORIGIN; 2], [e[i], e[j]]));
            }
            l.add(sg * s.value().to_f64());
        }
        l.value().to_f64()
    }

    /// The bracket of the cell (monotonicity of `l` under inclusion): the
    /// outer box's length against the inner box's volume and conversely.
    pub(super) fn bracket(&self) -> f64 {
        let ltot = self.curve.length();
        let [c1, r1, c2, r2] = self.iv;
        let l_out = self.length_at([c1.lo, r1.hi, c2.lo, r2.hi]);
        let v_out = (r1.hi.x - c1.lo.x) * (r2.hi.x - c2.lo.x);
        let (l_in, v_in) = if c1.hi.le(r1.lo) && c2.hi.le(r2.lo) {
            (
                self.length_at([c1.hi, r1.lo, c2.hi, r2.lo]),
                (r1.lo.x - c1.hi.x) * (r2.lo.x - c2.hi.x),
            )
        } else {
            (0.0, 0.0)
        };
        let slack = 1e-14;
        ((l_out / ltot - v_in).max(v_out - l_in / ltot) + slack).min(1.0)
    }

    pub(super) fn kinks(&self) -> usize {
        self.kinked.iter().map(Vec::len).sum()
    }

    /// Extended coordinate of a value clamped into parameter `k`'s cell.
    pub(super) fn ext(&self, k: usize, z: f64) -> Ext {
        let c = self.iv[k];
        if z <= c.lo.x {
            c.lo
        } else if z >= c.hi.x {
            c.hi
        } else {
            Ext { x: z, plus: true }
        }
    }

    /// `|F|` of the inclusion-exclusion at a point (clamped into the cell).
    pub(super) fn value(&self, z: [f64; 4]) -> f64 {
        self.signed(z).abs()
    }

    /// Upper bound of `|F|` on the cell: the multilinear part (affine terms
    /// and `-w1 w2`) at the 16 vertices, plus the kinked terms bracketed by
    /// monotonicity of `S` (the slack is their variation only).
    pub(super) fn model_bound(&self) -> f64 {
        let ltot = self.curve.length();
        let (mut kmax, mut kmin) = (0.0f64, 0.0f64);
        for (ci, &(i, j, sg)) in CORNERS.iter().enumerate() {
            let (ci_, cj) = (self.iv[i], self.iv[j]);
            for &s in &self.kinked[ci] {
                let lo = seg_box(self.curve, s, [ORIGIN; 2], [ci_.lo, cj.lo]) / ltot;
                let hi = seg_box(self.curve, s, [ORIGIN; 2], [ci_.hi, cj.hi]) / ltot;
                let (a, b) = if sg > 0.0 { (lo, hi) } else { (-hi, -lo) };
                kmin += a;
                kmax += b;
            }
        }
        multilinear_bound(&self.iv, &self.aff, ltot, kmin, kmax)
    }

    pub(super) fn planes(&self) -> Vec<Plane> {
        let mut v = Vec::new();
        for k in 0..4 {
            let mut n = [0.0; 4];
            n[k] = 1.0;
            v.push(Plane {
                n,
                c: self.iv[k].lo.x,
            });
            if !same(self.iv[k].lo.x, self.iv[k].hi.x) {
                v.push(Plane {
                    n,
                    c: self.iv[k].hi.x,
                });
            }
        }
        for (ci, &(i, j, _)) in CORNERS.iter().enumerate() {
            for &s in &self.kinked[ci] {
                let (p, q) = (self.curve.start(s), self.curve.end(s));
                let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
                let mut n = [0.0; 4];
                n[i] = dy;
                n[j] = -dx;
                v.push(Plane {
                    n,
                    c: p[0] * dy - p[1] * dx,
                });
            }
        }
        v
    }

    /// Exact maximum of `|F|` over the cell.
    pub(super) fn solve(&self) -> f64 {
        let pl = self.planes();
        let mut best = 0.0f64;
        let mut ts: Vec<f64> = Vec::new();
        for a in 0..pl.len() {
            for b in a + 1..pl.len() {
                for c in b + 1..pl.len() {
                    let Some((p, d)) = line3(&pl[a], &pl[b], &pl[c]) else {
                        continue;
                    };
                    let Some((t0, t1)) = self.clip(&p, &d) else {
                        continue;
                    };
                    ts.clear();
                    ts.push(t0);
                    ts.push(t1);
                    for o in &pl {
                        let nd: f64 = (0..4).map(|k| o.n[k] * d[k]).sum();
                        let nn: f64 = o.n.iter().map(|x| x * x).sum::<f64>().sqrt();
                        if nd.abs() > 1e-12 * nn {
                            let np: f64 = (0..4).map(|k| o.n[k] * p[k]).sum();
                            let t = (o.c - np) / nd;
                            if t > t0 && t < t1 {
                                ts.push(t);
                            }
                        }
                    }
                    ts.sort_by(f64::total_cmp);
                    ts.dedup_by(|x, y| same(*x, *y));
                    let at = |t: f64| std::array::from_fn(|k| p[k] + t * d[k]);
                    let fsigned = |t: f64| self.signed(at(t));
                    let mut fa = fsigned(ts[0]);
                    best = best.max(fa.abs());
                    for w in ts.windows(2) {
                        let (ta, tb) = (w[0], w[1]);
                        let tm = 0.5 * (ta + tb);
                        let (fm, fb) = (fsigned(tm), fsigned(tb));
                        best = best.max(fm.abs()).max(fb.abs());
                        let curv = fa - 2.0 * fm + fb;
                        if curv.abs() > 0.0 {
                            // vertex of the parabola through the three points
                            let ts_ = tm - 0.25 * (tb - ta) * (fb - fa) / curv;
                            if ts_ > ta && ts_ < tb {
                                best = best.max(self.value(at(ts_)));
                            }
                        }
                        fa = fb;
                    }
                }
            }
        }
        best
    }

    pub(super) fn signed(&self, z: [f64; 4]) -> f64 {
        let e: [Ext; 4] = std::array::from_fn(|k| self.ext(k, z[k]));
        self.length_at(e) / self.curve.length() - (e[1].x - e[0].x) * (e[3].x - e[2].x)
    }

    /// Parameter range of the line `p + t d` inside the cell.
    pub(super) fn clip(&self, p: &[f64; 4], d: &[f64; 4]) -> Option<(f64, f64)> {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        let dn = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        for k in 0..4 {
            let (lo, hi) = (self.iv[k].lo.x, self.iv[k].hi.x);
            if d[k].abs() <= 1e-14 * dn {
                if p[k] < lo - 1e-12 || p[k] > hi + 1e-12 {
                    return None;
                }
            } else {
                let (mut a, mut b) = ((lo - p[k]) / d[k], (hi - p[k]) / d[k]);
                if a > b {
                    std::mem::swap(&mut a, &mut b);
                }
                t0 = t0.max(a);
                t1 = t1.min(b);
            }
        }
        if t0 > t1 || !t0.is_finite() || !t1.is_finite() {
            return None;
        }
        Some((t0, t1))
    }
}

pub(super) fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The line through three planes (`None` unless they are independent):
/// a point and a direction.
pub(super) fn line3(a: &Plane, b: &Plane, c: &Plane) -> Option<([f64; 4], [f64; 4])> {
    let rows = [a.n, b.n, c.n];
    let minor = |skip: usize| {
        let cols: Vec<usize> = (0..4).filter(|&k| k != skip).collect();
        det3(std::array::from_fn(|r| {
            std::array::from_fn(|cc| rows[r][cols[cc]])
        }))
    };
    let mut d = [0.0; 4];
    for (k, dk) in d.iter_mut().enumerate() {
        let s = if k % 2 == 0 { 1.0 } else { -1.0 };
        *dk = s * minor(k);
    }
    let scale: f64 = rows
        .iter()
        .map(|r| r.iter().map(|x| x * x).sum::<f64>().sqrt())
        .product();
    let dn = d.iter().map(|x| x * x).sum::<f64>().sqrt();
    if dn.is_nan() || dn <= 1e-12 * scale {
        return None;
    }
    // a point: solve with the coordinate of largest |d| set to 0
    let skip = (0..4)
        .max_by(|&i, &j| d[i].abs().total_cmp(&d[j].abs()))
        .unwrap_or(0);
    let cols: Vec<usize> = (0..4).filter(|&k| k != skip).collect();
    let m: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|cc| rows[r][cols[cc]]));
    let rhs = [a.c, b.c, c.c];
    let dm = det3(m);
    let mut p = [0.0; 4];
    for (cc, &col) in cols.iter().enumerate() {
        let mut mm = m;
        for r in 0..3 {
            mm[r][cc] = rhs[r];
        }
        p[col] = det3(mm) / dm;
    }
    let dd: [f64; 4] = std::array::from_fn(|k| d[k] / dn);
    Some((p, dd))
}
