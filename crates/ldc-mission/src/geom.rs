//! Pieces of a curvature-bounded path: lines, circular arcs and clothoids,
//! all one form (docs/missions.md section 1): a start pose, a curvature
//! `kappa(u) = kappa0 + sigma u` linear in the arc length `u` from the
//! piece's start, and a length. A line has `kappa0 = sigma = 0`, an arc
//! `sigma = 0`, a clothoid (Euler spiral) `sigma != 0`.

use serde::{Deserialize, Serialize};

/// One piece of a path with curvature linear in arc length.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Piece {
    /// Start point.
    pub start: [f64; 2],
    /// Heading at the start (radians, counter-clockwise from the x1 axis).
    pub heading: f64,
    /// Signed curvature at the start (positive: turning left).
    pub kappa: f64,
    /// Curvature rate `d kappa / d u` (zero for lines and arcs).
    pub sigma: f64,
    /// Arc length of the piece (> 0).
    pub length: f64,
}

/// Gauss-Legendre nodes and weights on `[-1, 1]`, 10 points (exact for
/// polynomials of degree 19; docs/missions.md section 1 bounds the error
/// for a clothoid sub-interval of heading variation at most 1 rad).
const GL_X: [f64; 5] = [
    0.148_874_338_981_631_2,
    0.433_395_394_129_247_2,
    0.679_409_568_299_024_4,
    0.865_063_366_688_984_5,
    0.973_906_528_517_171_7,
];
const GL_W: [f64; 5] = [
    0.295_524_224_714_752_9,
    0.269_266_719_309_996_4,
    0.219_086_362_515_982,
    0.149_451_349_150_580_6,
    0.066_671_344_308_688_1,
];

/// `sin(x) / x`, exact at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

impl Piece {
    /// A straight line from `start` along `heading`.
    pub fn line(start: [f64; 2], heading: f64, length: f64) -> Self {
        Piece {
            start,
            heading,
            kappa: 0.0,
            sigma: 0.0,
            length,
        }
    }

    /// Signed curvature at `u` in `[0, length]`.
    pub fn kappa_at(&self, u: f64) -> f64 {
        self.kappa + self.sigma * u
    }

    /// Heading at `u`: `psi0 + kappa0 u + sigma u^2 / 2`.
    pub fn heading_at(&self, u: f64) -> f64 {
        self.heading + u * (self.kappa + 0.5 * self.sigma * u)
    }

    /// The end point.
    pub fn end(&self) -> [f64; 2] {
        self.point_at(self.length)
    }

    /// Point at arc length `u` from the start: closed form for lines and
    /// arcs (the chord `2 sin(kappa u / 2) / kappa` along the mean heading,
    /// stable as `kappa -> 0`), Gauss-Legendre quadrature of
    /// `(cos psi, sin psi)` for clothoids (docs/missions.md section 1).
    pub fn point_at(&self, u: f64) -> [f64; 2] {
        let [x0, y0] = self.start;
        if self.sigma == 0.0 {
            let half = 0.5 * self.kappa * u;
            let chord = u * sinc(half);
            let mid = self.heading + half;
            return [x0 + chord * mid.cos(), y0 + chord * mid.sin()];
        }
        // heading variation over [0, u] bounds the sub-intervals needed
        let dpsi = (self.heading_at(u) - self.heading).abs()
            + (self.kappa.abs() + self.sigma.abs() * u) * u;
        let n = (dpsi.ceil() as usize).clamp(1, 64);
        let h = u / n as f64;
        let (mut x, mut y) = (0.0, 0.0);
        for k in 0..n {
            let c = (k as f64 + 0.5) * h;
            for (xi, wi) in GL_X.iter().zip(GL_W) {
                for v in [c - 0.5 * h * xi, c + 0.5 * h * xi] {
                    let p = self.heading_at(v);
                    x += wi * p.cos();
                    y += wi * p.sin();
                }
            }
        }
        [x0 + 0.5 * h * x, y0 + 0.5 * h * y]
    }

    /// The largest `|kappa|` on the piece (curvature is linear, so at an end).
    pub fn max_abs_kappa(&self) -> f64 {
        self.kappa.abs().max(self.kappa_at(self.length).abs())
    }
}

/// Whether two points are the same (bit for bit, as a repeated row is).
pub(crate) fn same(a: [f64; 2], b: [f64; 2]) -> bool {
    a[0].total_cmp(&b[0]).is_eq() && a[1].total_cmp(&b[1]).is_eq()
}

/// Heading difference `b - a` folded into `(-pi, pi]`.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_closed_form_and_clothoid_quadrature_agree_with_fresnel_limits() {
        // a quarter circle of radius 2 from the origin heading +x ends at (2, 2)
        let arc = Piece {
            start: [0.0, 0.0],
            heading: 0.0,
            kappa: 0.5,
            sigma: 0.0,
            length: std::f64::consts::PI,
        };
        let e = arc.end();
        assert!((e[0] - 2.0).abs() < 1e-14 && (e[1] - 2.0).abs() < 1e-14);
        // the Euler spiral kappa = u (sigma = 1) to heading pi, against a
        // composite Simpson rule of (cos(u^2/2), sin(u^2/2)) with 20000
        // intervals (error ~ h^4 max|f^(4)| L / 180 < 1e-13)
        let cl = Piece {
            start: [0.0, 0.0],
            heading: 0.0,
            kappa: 0.0,
            sigma: 1.0,
            length: (std::f64::consts::TAU).sqrt(),
        };
        let e = cl.end();
        let n = 20_000;
        let h = cl.length / n as f64;
        let (mut sx, mut sy) = (0.0, 0.0);
        for k in 0..=n {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let u = k as f64 * h;
            sx += w * (0.5 * u * u).cos();
            sy += w * (0.5 * u * u).sin();
        }
        assert!(
            (e[0] - sx * h / 3.0).abs() < 1e-12,
            "{} {}",
            e[0],
            sx * h / 3.0
        );
        assert!(
            (e[1] - sy * h / 3.0).abs() < 1e-12,
            "{} {}",
            e[1],
            sy * h / 3.0
        );
        // and the quadrature matches the arc's closed form when sigma -> tiny
        let near = Piece {
            sigma: 1e-300,
            ..arc
        };
        let (a, b) = (arc.point_at(2.0), near.point_at(2.0));
        assert!((a[0] - b[0]).abs() < 1e-14 && (a[1] - b[1]).abs() < 1e-14);
    }

    #[test]
    fn angle_diff_folds() {
        assert!((angle_diff(3.0, -3.0) - (std::f64::consts::TAU - 6.0)).abs() < 1e-15);
        assert!((angle_diff(0.0, 1.0) - 1.0).abs() < 1e-15);
    }
}
