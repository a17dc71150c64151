//! The exact extremes of the box local discrepancy on one cell of the 4D
//! grid of box parameters `p = (c1, r1, c2, r2)` (docs/floorplans.md,
//! "Discrepancy relative to the domain").
//!
//! By inclusion-exclusion `F(p) = Phi(r1, r2) - Phi(c1, r2) - Phi(r1, c2) +
//! Phi(c1, c2)`, each corner in its own cut cell, where `Phi` has the model
//! of the `model` module. So `F` is piecewise quadratic; its pieces are cut
//! by the *kink planes* (a corner on a segment crossing that corner's cell),
//! and its quadratic part is `Q(p) = sum over corners of +-f_k x_k y_k /
//! |Omega|`, bilinear between the x parameters `(c1, r1)` and the y
//! parameters `(c2, r2)`. Where are the extremes?
//!
//! * On a 4D piece, or a 3D face, `Q` restricted is indefinite or has a
//!   null direction along which `F` is affine (a bilinear form has zero
//!   diagonal entries except where a kink ties an x to a y parameter, and a
//!   semidefinite form with a zero diagonal entry has that direction in its
//!   kernel): no strict interior extremum; move to a lower face.
//! * On a 2D face made by kinks at two opposite corners (`(c1, c2)` and
//!   `(r1, r2)`, or `(c1, r2)` and `(r1, c2)`) the restricted form can be
//!   definite: e.g. `m1 c1^2 + m2 r1^2` when both corners slide on rising
//!   segments in free cells while the other two corners are in occupied
//!   cells. Its critical point on each piece is a candidate. Every other 2D
//!   face again has a zero diagonal entry.
//! * Along an edge (three independent planes: cell facets or kinks) `F` is
//!   piecewise quadratic: the breakpoints (vertices) and the critical point
//!   of each piece are candidates.
//!
//! So the extremes are among: the vertices and edge critical points of the
//! arrangement (every line through three planes, cut at the others), and
//! the critical points of the opposite-corner 2D faces, on each of their
//! pieces (the face is split by the other kinks into convex polygons; on
//! each, `F` with the hinges held on that polygon's branches is a quadratic
//! whose critical point is solved in closed form). Every candidate is
//! evaluated as `F` of an actual box, so extra candidates are harmless.

use crate::measure::cuts::Span;
use crate::measure::model::{Aff, CellModel};
use nalgebra::{Matrix4, Vector4};

/// The four corners: (x parameter, y parameter, sign) with parameters
/// `0 = c1, 1 = r1, 2 = c2, 3 = r2`.
pub(crate) const CORNERS: [(usize, usize, f64); 4] =
    [(1, 3, 1.0), (0, 3, -1.0), (1, 2, -1.0), (0, 2, 1.0)];

/// The largest and smallest `F` found, with where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LeafResult {
    pub max: (f64, [f64; 4]),
    pub min: (f64, [f64; 4]),
}

/// One 4D cell: the spans of the four parameters and the four corner models.
pub(crate) struct Leaf<'a> {
    pub spans: [Span; 4],
    pub models: [&'a CellModel; 4],
}

/// A plane `n . p = d`.
#[derive(Clone, Copy, Debug)]
struct Plane {
    n: [f64; 4],
    d: f64,
}

fn plane_of_kink(k: Aff, corner: usize) -> Plane {
    let (xi, yi, _) = CORNERS[corner];
    let mut n = [0.0; 4];
    n[xi] = k.ca;
    n[yi] = k.cb;
    Plane { n, d: -k.c }
}

fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// 3 x 3 determinant of rows `r` with columns `c`.
fn det3(r: &[[f64; 4]; 3], c: [usize; 3]) -> f64 {
    let m = |i: usize, j: usize| r[i][c[j]];
    m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1))
        - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0))
        + m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0))
}

impl Leaf<'_> {
    fn lo(&self, i: usize) -> f64 {
        self.spans[i].lo.x
    }

    fn hi(&self, i: usize) -> f64 {
        self.spans[i].hi.x
    }

    /// `F(p)`, `p` clamped into the cell.
    pub fn f(&self, p: &[f64; 4]) -> f64 {
        let q = self.clamp(p);
        CORNERS
            .iter()
            .zip(self.models)
            .map(|(&(xi, yi, s), m)| s * m.phi(q[xi], q[yi]))
            .sum()
    }

    fn clamp(&self, p: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| p[i].clamp(self.lo(i), self.hi(i)))
    }

    /// The quadratic coefficient of `F` along the direction `d`.
    fn curvature(&self, d: &[f64; 4]) -> f64 {
        CORNERS
            .iter()
            .zip(self.models)
            .map(|(&(xi, yi, s), m)| s * m.ab() * d[xi] * d[yi])
            .sum()
    }

    /// Exact extremes of `F` over the cell (module docs).
    pub fn solve(&self) -> LeafResult {
        let mut r = LeafResult {
            max: (f64::NEG_INFINITY, [0.0; 4]),
            min: (f64::INFINITY, [0.0; 4]),
        };
        let mut see = |p: [f64; 4], v: f64| {
            if v > r.max.0 {
                r.max = (v, p);
            }
            if v < r.min.0 {
                r.min = (v, p);
            }
        };
        let fixed: Vec<usize> = (0..4).filter(|&i| self.hi(i) <= self.lo(i)).collect();
        let mandatory: Vec<Plane> = fixed
            .iter()
            .map(|&i| {
                let mut n = [0.0; 4];
                n[i] = 1.0;
                Plane { n, d: self.lo(i) }
            })
            .collect();
        if mandatory.len() >= 4 {
            let p = std::array::from_fn(|i| self.lo(i));
            see(p, self.f(&p));
            return r;
        }
        let mut optional: Vec<Plane> = Vec::new();
        for i in (0..4).filter(|i| !fixed.contains(i)) {
            for v in [self.lo(i), self.hi(i)] {
                let mut n = [0.0; 4];
                n[i] = 1.0;
                optional.push(Plane { n, d: v });
            }
        }
        let kinks: Vec<Plane> = self
            .models
            .iter()
            .enumerate()
            .flat_map(|(c, m)| m.hinges.iter().map(move |h| plane_of_kink(h.kink(), c)))
            .collect();
        optional.extend(kinks.iter().copied());
        let need = 3 - mandatory.len();
        let mut pick = vec![0usize; need];
        let mut choose = |idx: &[usize]| {
            let mut rows = mandatory.clone();
            rows.extend(idx.iter().map(|&k| optional[k]));
            self.line(&rows, &kinks, &mut see);
        };
        combinations(optional.len(), need, &mut pick, 0, 0, &mut choose);
        if fixed.is_empty() {
            self.faces(&mut see);
        }
        r
    }

    /// Extremes along the line through three planes, cut at the kinks.
    fn line(&self, rows: &[Plane], kinks: &[Plane], see: &mut impl FnMut([f64; 4], f64)) {
        if let Some((p0, d, t0, t1)) = self.line_through(rows) {
            self.scan(p0, d, (t0, t1), kinks, see);
        }
    }

    /// The line through three planes as `p0 + t d` (`|d| = 1`) and its
    /// parameter range inside the cell; `None` if the planes are dependent
    /// or the line misses the cell.
    fn line_through(&self, rows: &[Plane]) -> Option<([f64; 4], [f64; 4], f64, f64)> {
        let r: [[f64; 4]; 3] = [rows[0].n, rows[1].n, rows[2].n];
        // direction: the generalised cross product (null vector of r)
        let mut d = [
            det3(&r, [1, 2, 3]),
            -det3(&r, [0, 2, 3]),
            det3(&r, [0, 1, 3]),
            -det3(&r, [0, 1, 2]),
        ];
        let norm = dot(&d, &d).sqrt();
        let scale: f64 = r.iter().map(|n| dot(n, n).sqrt()).product();
        if norm.is_nan() || norm <= 1e-12 * scale {
            return None;
        }
        d.iter_mut().for_each(|v| *v /= norm);
        let centre: [f64; 4] = std::array::from_fn(|i| 0.5 * (self.lo(i) + self.hi(i)));
        let m = Matrix4::new(
            r[0][0], r[0][1], r[0][2], r[0][3], r[1][0], r[1][1], r[1][2], r[1][3], r[2][0],
            r[2][1], r[2][2], r[2][3], d[0], d[1], d[2], d[3],
        );
        let rhs = Vector4::new(rows[0].d, rows[1].d, rows[2].d, dot(&d, &centre));
        let p0 = m.lu().solve(&rhs)?;
        let p0 = [p0[0], p0[1], p0[2], p0[3]];
        if p0.iter().any(|v| !v.is_finite()) {
            return None;
        }
        // clip to the cell
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for i in 0..4 {
            let (lo, hi) = (self.lo(i), self.hi(i));
            let tol = 1e-12 * (1.0 + lo.abs().max(hi.abs()));
            if d[i].abs() <= 1e-14 {
                if p0[i] < lo - tol || p0[i] > hi + tol {
                    return None;
                }
                continue;
            }
            let (a, b) = ((lo - p0[i]) / d[i], (hi - p0[i]) / d[i]);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
        (t0 <= t1).then_some((p0, d, t0, t1))
    }

    /// `F` along `p0 + t d`, `t` in `range`: the breakpoints at the kinks
    /// and the critical point of each quadratic piece.
    fn scan(
        &self,
        p0: [f64; 4],
        d: [f64; 4],
        (t0, t1): (f64, f64),
        kinks: &[Plane],
        see: &mut impl FnMut([f64; 4], f64),
    ) {
        let at = |t: f64| -> [f64; 4] { std::array::from_fn(|i| p0[i] + t * d[i]) };
        let mut ts = vec![t0, t1];
        for k in kinks {
            let den = dot(&k.n, &d);
            if den.abs() > 1e-14 * dot(&k.n, &k.n).sqrt() {
                let t = (k.d - dot(&k.n, &p0)) / den;
                if t > t0 && t < t1 {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        let q = self.curvature(&d);
        let mut prev: Option<(f64, f64)> = None;
        for &t in &ts {
            let p = self.clamp(&at(t));
            let v = self.f(&p);
            see(p, v);
            if let Some((ta, va)) = prev
                && t > ta
                && q != 0.0
            {
                let b = (v - va) / (t - ta) - q * (ta + t);
                let tc = -b / (2.0 * q);
                if tc > ta && tc < t {
                    let pc = self.clamp(&at(tc));
                    see(pc, self.f(&pc));
                }
            }
            prev = Some((t, v));
        }
    }
}

/// Call `f` with every `k`-subset of `0..n` (in lexicographic order).
fn combinations(
    n: usize,
    k: usize,
    buf: &mut [usize],
    start: usize,
    depth: usize,
    f: &mut impl FnMut(&[usize]),
) {
    if depth == k {
        f(buf);
        return;
    }
    for i in start..n {
        buf[depth] = i;
        combinations(n, k, buf, i + 1, depth + 1, f);
    }
}

mod faces;
