//! The capsule of a segment (the points within `rho` of it) and the first
//! arc length at which a moving disc reaches a point (docs/coverage.md,
//! section First hit).
//!
//! For a segment `a + t u`, `t in [0, len]`, and a point `q` with
//! `w = q - a`, `proj = w . u`, `perp = w x u`: the disc of radius `rho`
//! centred at `a + t u` contains `q` exactly for
//! `t in [proj - sqrt(rho^2 - perp^2), proj + sqrt(rho^2 - perp^2)]`
//! (when `perp^2 <= rho^2`), so the first hit is that interval's first point
//! in `[0, len]`, if it meets `[0, len]`.

use crate::path::Segment;

/// The first distance along `g` at which the disc of radius `sqrt(rho2)`
/// around the moving point contains `q`, as an arc length (`g.s0 + t`), or
/// `+inf` when it never does (the kernel inlines the same formula over a
/// row of pixels).
#[cfg(test)]
pub(crate) fn first_hit(g: &Segment, q: [f64; 2], rho2: f64) -> f64 {
    let (wx, wy) = (q[0] - g.a[0], q[1] - g.a[1]);
    let proj = wx * g.u[0] + wy * g.u[1];
    let perp = wx * g.u[1] - wy * g.u[0];
    hit_from(proj, perp * perp, rho2, g.len, g.s0)
}

/// The first hit for radius `sqrt(rho2)` from the projection and the
/// squared perpendicular distance, branch free (the raster's kernel runs
/// it on every pixel): `+inf` when the disc never reaches the point.
#[inline(always)]
pub(crate) fn hit_from(proj: f64, perp2: f64, rho2: f64, len: f64, s0: f64) -> f64 {
    let d = rho2 - perp2;
    let sq = d.max(0.0).sqrt();
    let first = proj - sq;
    let ok = (d >= 0.0) & (first <= len) & (proj + sq >= 0.0);
    if ok {
        s0 + first.max(0.0)
    } else {
        f64::INFINITY
    }
}

/// Hull of two optional intervals.
#[inline(always)]
fn hull(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> Option<(f64, f64)> {
    match (a, b) {
        (Some(x), Some(y)) => Some((x.0.min(y.0), x.1.max(y.1))),
        (x, None) => x,
        (None, y) => y,
    }
}

/// `{X : lo <= k X + c <= hi}` as an interval (the whole line when `k = 0`
/// and the constant fits, nothing when it does not).
#[inline(always)]
fn linear_range(k: f64, c: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
    if k.abs() > 0.0 {
        let (x0, x1) = ((lo - c) / k, (hi - c) / k);
        Some((x0.min(x1), x0.max(x1)))
    } else if lo <= c && c <= hi {
        Some((f64::NEG_INFINITY, f64::INFINITY))
    } else {
        None
    }
}

/// The capsule of radius `rho` around a segment, with what its horizontal
/// cuts need precomputed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Capsule {
    a: [f64; 2],
    b: [f64; 2],
    u: [f64; 2],
    len: f64,
    rho: f64,
    rho2: f64,
    /// `1 / u_x`, `1 / u_y` (0 where the component is 0).
    inv: [f64; 2],
    /// Widening of every range, against rounding (`1e-9 rho`).
    pad: f64,
}

impl Capsule {
    #[inline(always)]
    pub fn new(g: &Segment, rho: f64) -> Self {
        let inv = |v: f64| if v.abs() > 0.0 { 1.0 / v } else { 0.0 };
        Capsule {
            a: g.a,
            b: g.b,
            u: g.u,
            len: g.len,
            rho,
            rho2: rho * rho,
            inv: [inv(g.u[0]), inv(g.u[1])],
            pad: 1e-9 * rho,
        }
    }

    /// The capsule's y-range.
    #[inline(always)]
    pub fn y_range(&self) -> (f64, f64) {
        (
            self.a[1].min(self.b[1]) - self.rho,
            self.a[1].max(self.b[1]) + self.rho,
        )
    }

    /// The x-interval of the capsule on the horizontal line `y = c`: the
    /// union (an interval, the capsule being convex) of the two end discs
    /// and the band `0 <= proj <= len`, `|perp| <= rho`.
    #[inline(always)]
    pub fn line(&self, c: f64) -> Option<(f64, f64)> {
        let disc = |e: [f64; 2]| {
            let dy = c - e[1];
            (dy * dy <= self.rho2).then(|| {
                let w = (self.rho2 - dy * dy).max(0.0).sqrt();
                (e[0] - w, e[0] + w)
            })
        };
        let mut out = hull(disc(self.a), disc(self.b));
        if self.len > 0.0 {
            // X = x - a_x: proj = ux X + dy uy, perp = uy X - dy ux
            let dy = c - self.a[1];
            let (ux, uy) = (self.u[0], self.u[1]);
            let p = if self.inv[0].abs() > 0.0 {
                let (x0, x1) = (-dy * uy * self.inv[0], (self.len - dy * uy) * self.inv[0]);
                Some((x0.min(x1), x0.max(x1)))
            } else {
                linear_range(ux, dy * uy, 0.0, self.len)
            };
            let q = if self.inv[1].abs() > 0.0 {
                let (x0, x1) = (
                    (dy * ux - self.rho) * self.inv[1],
                    (dy * ux + self.rho) * self.inv[1],
                );
                Some((x0.min(x1), x0.max(x1)))
            } else {
                linear_range(uy, -dy * ux, -self.rho, self.rho)
            };
            if let (Some(p), Some(q)) = (p, q) {
                let (lo, hi) = (p.0.max(q.0), p.1.min(q.1));
                if lo <= hi {
                    out = hull(out, Some((self.a[0] + lo, self.a[0] + hi)));
                }
            }
        }
        out
    }

    /// The x-range over the strip `y0 <= y <= y1` from the cuts at its two
    /// lines: the capsule's part in the strip is convex, so its extreme x is
    /// on one of the lines or at a point with a vertical tangent,
    /// `e +- (rho, 0)` for an endpoint `e` inside the strip. Widened by
    /// `pad` against rounding.
    #[inline(always)]
    pub fn strip(
        &self,
        lower: Option<(f64, f64)>,
        upper: Option<(f64, f64)>,
        y0: f64,
        y1: f64,
    ) -> Option<(f64, f64)> {
        let mut out = hull(lower, upper);
        for e in [self.a, self.b] {
            if y0 <= e[1] && e[1] <= y1 {
                out = hull(out, Some((e[0] - self.rho, e[0] + self.rho)));
            }
        }
        out.map(|(lo, hi)| (lo - self.pad, hi + self.pad))
    }
}

/// The x-range of the capsule of radius `rho` around `g` over the strip
/// `y0 <= y <= y1` ([`Capsule::strip`]), or `None` when it misses the strip.
#[inline(always)]
pub(crate) fn strip_x_range(g: &Segment, rho: f64, y0: f64, y1: f64) -> Option<(f64, f64)> {
    let c = Capsule::new(g, rho);
    let (ylo, yhi) = c.y_range();
    if yhi < y0 || ylo > y1 {
        return None;
    }
    c.strip(c.line(y0), c.line(y1), y0, y1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn seg(a: [f64; 2], b: [f64; 2], s0: f64) -> Segment {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        let u = if len > 0.0 {
            [dx / len, dy / len]
        } else {
            [1.0, 0.0]
        };
        Segment {
            a,
            b,
            u,
            len,
            s0,
            joined: false,
            row: 0,
        }
    }

    fn dist(g: &Segment, q: [f64; 2]) -> f64 {
        let t = if g.len > 0.0 {
            ((q[0] - g.a[0]) * g.u[0] + (q[1] - g.a[1]) * g.u[1]).clamp(0.0, g.len)
        } else {
            0.0
        };
        (q[0] - g.a[0] - t * g.u[0]).hypot(q[1] - g.a[1] - t * g.u[1])
    }

    #[test]
    fn first_hit_against_bisection() {
        // First hit by bisection on the distance to the prefix a -> a + t u
        // (decreasing in t), an independent computation.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..2000 {
            let a = [rng.r#gen::<f64>(), rng.r#gen::<f64>()];
            let b = [rng.r#gen::<f64>(), rng.r#gen::<f64>()];
            let g = seg(a, b, 2.0);
            let q = [rng.r#gen::<f64>(), rng.r#gen::<f64>()];
            let rho = 0.3 * rng.r#gen::<f64>();
            let got = first_hit(&g, q, rho * rho);
            if dist(&g, q) > rho {
                assert!(got.is_infinite(), "{got}");
                continue;
            }
            let (mut lo, mut hi) = (0.0, g.len);
            for _ in 0..80 {
                let m = 0.5 * (lo + hi);
                if dist(&g.cut(m), q) <= rho {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            assert!((got - (2.0 + hi)).abs() < 1e-9, "{got} vs {}", 2.0 + hi);
        }
    }

    #[test]
    fn strip_range_contains_every_capsule_point_and_is_tight() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for _ in 0..300 {
            let a = [rng.r#gen::<f64>(), rng.r#gen::<f64>()];
            let b = if rng.r#gen::<f64>() < 0.1 {
                a
            } else {
                [rng.r#gen::<f64>(), rng.r#gen::<f64>()]
            };
            let g = seg(a, b, 0.0);
            let rho = 0.05 + 0.1 * rng.r#gen::<f64>();
            let y0 = rng.r#gen::<f64>() * 1.2 - 0.1;
            let y1 = y0 + 0.05 * rng.r#gen::<f64>();
            let range = strip_x_range(&g, rho, y0, y1);
            // sample the strip finely: every capsule point is in the range,
            // and the extreme sampled points come close to its ends
            let (mut mn, mut mx) = (f64::INFINITY, f64::NEG_INFINITY);
            for iy in 0..=40 {
                let y = y0 + (y1 - y0) * iy as f64 / 40.0;
                for ix in 0..=4000 {
                    let x = -0.3 + 1.6 * ix as f64 / 4000.0;
                    if dist(&g, [x, y]) <= rho {
                        mn = mn.min(x);
                        mx = mx.max(x);
                    }
                }
            }
            match range {
                None => assert!(mn.is_infinite(), "missed points at {mn}"),
                Some((lo, hi)) => {
                    if mn.is_finite() {
                        assert!(lo <= mn + 1e-12 && mx <= hi + 1e-12);
                        assert!(mn - lo < 2e-3 && hi - mx < 2e-3, "{lo} {mn} {mx} {hi}");
                    }
                }
            }
        }
    }
}
