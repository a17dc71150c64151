//! The exact local model of the star local discrepancy on one cell of the
//! cut grid (docs/floorplans.md, "Discrepancy relative to the domain").
//!
//! Let `Phi(a, b) = S(a, b)/L - A(a, b)/|Omega|` (cell units): `S` the
//! length of the path in `[0, a] x [0, b]`, `A` the free area there. On the
//! closure of a cut cell (no vertex coordinate and no grid line inside):
//!
//! * a segment that does not cross the open cell contributes an affine
//!   function of `(a, b)` to `S` (its clipped length is linear in `a`, in
//!   `b`, or constant there); all of them together are the affine part,
//!   fitted exactly from `S` at three corners of the cell;
//! * a segment that crosses the cell (a *hinge*) has clipped length
//!   `len * min(f1, f2)` or `len * max(f1, f2)` with `f1, f2` affine (the
//!   parameters where it leaves `x <= a` and `y <= b`): two affine pieces
//!   that meet along the segment;
//! * `A` is bilinear, `A = affine + f (a - x0)(b - y0)`, `f = 1` for a free
//!   grid cell and 0 otherwise (the `area` module).
//!
//! So `Phi` is piecewise `affine - f a b / |Omega|`. Its Hessian on a piece
//! is `[[0, -f], [-f, 0]] / |Omega|`, a saddle or zero: no interior
//! extremum. Along a cell edge `Phi` is piecewise linear; along a hinge's
//! chord it is piecewise quadratic (coefficient `-f dx dy / |Omega|` for the
//! chord `(dx, dy)`), with breaks where other chords cross it. The extremes
//! over the cell are therefore among: the corners, the chord ends, chord
//! crossings, and the critical point of each quadratic piece of a chord.

use super::area::Bilinear;
use super::cuts::{Ext, Span};
use super::path::Seg;
use ldc_core::geom::clip_interval;

/// `c + ca a + cb b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aff {
    pub c: f64,
    pub ca: f64,
    pub cb: f64,
}

impl Aff {
    #[inline]
    pub fn at(&self, a: f64, b: f64) -> f64 {
        self.c + self.ca * a + self.cb * b
    }

    fn sub(self, o: Aff) -> Aff {
        Aff {
            c: self.c - o.c,
            ca: self.ca - o.ca,
            cb: self.cb - o.cb,
        }
    }
}

/// The clipped length of a segment crossing the cell (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Hinge {
    /// `min(f[0], f[1])` if set, else `max`.
    min: bool,
    f: [Aff; 2],
    len: f64,
    /// The chord of the segment in the closed cell.
    pub chord: [[f64; 2]; 2],
}

impl Hinge {
    /// The hinge of a segment that crosses the open cell `lo..hi` (real
    /// bounds), or `None` if it is axis-parallel or misses the cell.
    pub fn new(s: &Seg, lo: [f64; 2], hi: [f64; 2]) -> Option<Hinge> {
        let (dx, dy) = (s.b[0] - s.a[0], s.b[1] - s.a[1]);
        if dx == 0.0 || dy == 0.0 {
            return None;
        }
        let (t0, t1) = clip_interval(&s.a, &s.b, &lo, &hi)?;
        if t1 <= t0 {
            return None;
        }
        let at = |t: f64| [s.a[0] + t * dx, s.a[1] + t * dy];
        let ta = Aff {
            c: -s.a[0] / dx,
            ca: 1.0 / dx,
            cb: 0.0,
        };
        let tb = Aff {
            c: -s.a[1] / dy,
            ca: 0.0,
            cb: 1.0 / dy,
        };
        let one_minus = |f: Aff| Aff {
            c: 1.0 - f.c,
            ca: -f.ca,
            cb: -f.cb,
        };
        let zero = Aff {
            c: 0.0,
            ca: 0.0,
            cb: 0.0,
        };
        let (min, f) = match (dx > 0.0, dy > 0.0) {
            (true, true) => (true, [ta, tb]),
            (false, false) => (true, [one_minus(ta), one_minus(tb)]),
            (true, false) => (false, [zero, ta.sub(tb)]),
            (false, true) => (false, [zero, tb.sub(ta)]),
        };
        Some(Hinge {
            min,
            f,
            len: s.len,
            chord: [at(t0), at(t1)],
        })
    }

    #[inline]
    pub fn eval(&self, a: f64, b: f64) -> f64 {
        let (u, v) = (self.f[0].at(a, b), self.f[1].at(a, b));
        self.len * if self.min { u.min(v) } else { u.max(v) }
    }

    /// The branch active at `(a, b)`.
    pub fn side(&self, a: f64, b: f64) -> usize {
        let (u, v) = (self.f[0].at(a, b), self.f[1].at(a, b));
        usize::from(if self.min { v < u } else { v > u })
    }

    /// The value of branch `side` (an affine function everywhere).
    #[inline]
    pub fn branch(&self, side: usize, a: f64, b: f64) -> f64 {
        self.len * self.f[side].at(a, b)
    }

    /// Zero on the segment's line (positive on one side).
    pub fn kink(&self) -> Aff {
        self.f[0].sub(self.f[1])
    }
}

/// `Phi` on the closure of one cut cell.
#[derive(Clone, Debug)]
pub(crate) struct CellModel {
    pub lo: [Ext; 2],
    pub hi: [Ext; 2],
    s0: f64,
    gx: f64,
    gy: f64,
    pub hinges: Vec<Hinge>,
    area: Bilinear,
    inv_l: f64,
    inv_n: f64,
}

/// Largest and smallest `Phi` over a cell, with where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Extremes {
    pub max: f64,
    pub at_max: [f64; 2],
    pub min: f64,
    pub at_min: [f64; 2],
}

impl CellModel {
    /// `corners`: `S` at `(lo, lo)`, `(hi, lo)`, `(lo, hi)` (one-sided
    /// values of the closure); `hinges`: the segments crossing the cell.
    pub fn new(
        sx: Span,
        sy: Span,
        corners: [f64; 3],
        hinges: Vec<Hinge>,
        area: Bilinear,
        scale: (f64, f64),
    ) -> Self {
        let (lo, hi) = ([sx.lo.x, sy.lo.x], [sx.hi.x, sy.hi.x]);
        let nc = |k: usize, p: [f64; 2]| {
            corners[k] - hinges.iter().map(|h| h.eval(p[0], p[1])).sum::<f64>()
        };
        let s0 = nc(0, lo);
        let gx = if hi[0] > lo[0] {
            (nc(1, [hi[0], lo[1]]) - s0) / (hi[0] - lo[0])
        } else {
            0.0
        };
        let gy = if hi[1] > lo[1] {
            (nc(2, [lo[0], hi[1]]) - s0) / (hi[1] - lo[1])
        } else {
            0.0
        };
        CellModel {
            lo: [sx.lo, sy.lo],
            hi: [sx.hi, sy.hi],
            s0,
            gx,
            gy,
            hinges,
            area,
            inv_l: scale.0,
            inv_n: scale.1,
        }
    }

    /// The affine part of `S` plus the area term, without the hinges.
    #[inline]
    fn base(&self, a: f64, b: f64) -> f64 {
        let s = self.s0 + self.gx * (a - self.lo[0].x) + self.gy * (b - self.lo[1].x);
        s * self.inv_l - self.area.eval(a, b) * self.inv_n
    }

    /// `Phi(a, b)` for `(a, b)` in the cell's closure.
    #[inline]
    pub fn phi(&self, a: f64, b: f64) -> f64 {
        let h: f64 = self.hinges.iter().map(|h| h.eval(a, b)).sum();
        self.base(a, b) + h * self.inv_l
    }

    /// `Phi` with every hinge held on the branch it has at `reference`: the
    /// quadratic function of the piece holding `reference`, everywhere.
    pub fn phi_on_piece_of(&self, a: f64, b: f64, reference: [f64; 2]) -> f64 {
        let h: f64 = self
            .hinges
            .iter()
            .map(|h| h.branch(h.side(reference[0], reference[1]), a, b))
            .sum();
        self.base(a, b) + h * self.inv_l
    }

    /// The coefficient of `a b` in `Phi` (`-f / |Omega|`).
    pub fn ab(&self) -> f64 {
        -self.area.pxy * self.inv_n
    }

    /// Exact extremes of `Phi` over the closure (module docs).
    pub fn extremes(&self) -> Extremes {
        let (lo, hi) = ([self.lo[0].x, self.lo[1].x], [self.hi[0].x, self.hi[1].x]);
        let mut e = Extremes {
            max: f64::NEG_INFINITY,
            at_max: lo,
            min: f64::INFINITY,
            at_min: lo,
        };
        let mut see = |p: [f64; 2], v: f64| {
            if v > e.max {
                e.max = v;
                e.at_max = p;
            }
            if v < e.min {
                e.min = v;
                e.at_min = p;
            }
        };
        for p in [lo, [hi[0], lo[1]], [lo[0], hi[1]], hi] {
            see(p, self.phi(p[0], p[1]));
        }
        let mut us: Vec<f64> = Vec::new();
        for (k, h) in self.hinges.iter().enumerate() {
            let [c0, c1] = h.chord;
            let d = [c1[0] - c0[0], c1[1] - c0[1]];
            let at = |u: f64| [c0[0] + u * d[0], c0[1] + u * d[1]];
            us.clear();
            us.extend([0.0, 1.0]);
            for (m, g) in self.hinges.iter().enumerate() {
                if m == k {
                    continue;
                }
                let kk = g.kink();
                let (k0, k1) = (kk.at(c0[0], c0[1]), kk.at(c1[0], c1[1]));
                if (k0 < 0.0) != (k1 < 0.0) {
                    us.push((k0 / (k0 - k1)).clamp(0.0, 1.0));
                }
            }
            us.sort_by(f64::total_cmp);
            // quadratic coefficient of Phi along the chord
            let q = self.ab() * d[0] * d[1];
            let mut prev: Option<(f64, f64)> = None;
            for &u in us.iter() {
                let p = at(u);
                let v = self.phi(p[0], p[1]);
                see(p, v);
                if let Some((u0, v0)) = prev
                    && u > u0
                    && q != 0.0
                {
                    let b = (v - v0) / (u - u0) - q * (u0 + u);
                    let uc = -b / (2.0 * q);
                    if uc > u0 && uc < u {
                        let pc = at(uc);
                        see(pc, self.phi(pc[0], pc[1]));
                    }
                }
                prev = Some((u, v));
            }
        }
        e
    }
}
