//! Independent references that the tests and `cargo xtask verify` compare
//! the library against: they share no code with it.
//!
//! - [`fold_reference`]: a position of a cube curve by an exact fixed-point
//!   fold (big integers, `2^-256` resolution) from the very `f64` inputs the
//!   curve gets (docs/MATH.md section 1.4).
//! - [`chord_integrals`]: the two integrals of eq. 15 (docs/MATH.md section
//!   1.5) by the midpoint rule over clipped chords, to compare with eqs. 11
//!   and 12 separately.
//! - [`OneCoordinate`]: `q`, `h(w)` and the largest feasible ratio of the
//!   paper's three examples (annulus, torus, sphere zone) by plain quadrature
//!   of the closed forms of docs/MATH.md section 4.6; the generator of the
//!   reference values of section 4.8.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{ToPrimitive, Zero};
use std::f64::consts::PI;

/// Fixed-point scale `2^F` of [`fold_reference`].
const F: u32 = 256;

/// `x * 2^F` exactly (`x` a finite `f64` with exponent `>= -F`).
fn fixed(x: f64) -> BigInt {
    if x == 0.0 {
        return BigInt::zero();
    }
    let (m, e, sign) = num_traits::float::FloatCore::integer_decode(x);
    let mut v = BigInt::from(m);
    let sh = i64::from(e) + i64::from(F);
    assert!(sh >= 0, "value too small for the reference");
    v <<= sh as usize;
    if sign < 0 {
        -v
    } else {
        v
    }
}

/// The position at arc length `s = n * ds` of the folded line from `x0`
/// along `a` (docs/MATH.md section 1.1: axis `i` wraps, or reflects if
/// `reflect[i]`), by exact fixed-point arithmetic: `u = a / |a|` to
/// `2^-256`, the product `s u_i` exact, the fold on integers; rounded to
/// `f64` once at the end.
pub fn fold_reference(a: &[f64], x0: &[f64], reflect: &[bool], n: u64, ds: f64) -> Vec<f64> {
    let one = BigInt::from(1) << F as usize;
    let av: Vec<BigInt> = a.iter().map(|&v| fixed(v)).collect();
    let n2: BigInt = av.iter().map(|v| v * v).sum();
    let norm = n2.sqrt(); // scale 2^F, error < 2^-F
    let s = fixed(ds) * BigInt::from(n); // scale 2^F
    (0..a.len())
        .map(|i| {
            let u = (&av[i] << F as usize) / &norm; // scale 2^F
            let y = fixed(x0[i]) + ((&s * &u) >> F as usize);
            let r = if reflect[i] {
                let two = &one << 1;
                let r = y.mod_floor(&two);
                if r > one {
                    two - r
                } else {
                    r
                }
            } else {
                y.mod_floor(&one)
            };
            // r / 2^F as f64 (r < 2^(F+1)): shift down to 64 bits first
            let top = (&r >> (F as usize - 60)).to_f64().unwrap_or(f64::NAN);
            top / 2f64.powi(60)
        })
        .collect()
}

/// Length of the segment `p + t (c, s)`, `0 <= t <= t1`, inside the box
/// `[0,a] x [0,b]` (slab clipping, written here so that it shares nothing
/// with the library's clipping).
fn clipped(p: [f64; 2], dir: [f64; 2], t1: f64, hi: [f64; 2]) -> f64 {
    let (mut lo_t, mut hi_t) = (0.0_f64, t1);
    for i in 0..2 {
        let (t_a, t_b) = ((0.0 - p[i]) / dir[i], (hi[i] - p[i]) / dir[i]);
        lo_t = lo_t.max(t_a.min(t_b));
        hi_t = hi_t.min(t_a.max(t_b));
    }
    (hi_t - lo_t).max(0.0)
}

/// The integrals of eq. 15 by the midpoint rule over `n` chords per edge:
/// `(int_0^1 l_bottom(x) dx, int_0^1 l_left(y) dy)`, where `l(.)` is the
/// length inside `[0,a] x [0,b]` of the chord of slope `tan phi`
/// (`0 < phi < pi/2`) from that foot to the exit of the unit square
/// (docs/MATH.md section 1.5). The paper's closed forms for
/// `b/a <= tan phi`, `b < 1 - tan phi` are eq. 11
/// (`a b / sin phi - b^2 cos phi / (2 sin^2 phi)`) and eq. 12
/// (`b^2 / (2 sin phi)`).
///
/// Accuracy: `l` is piecewise linear in the foot with at most 4 kinks and
/// slope at most `1 / (sin phi cos phi)`, so the midpoint rule is exact on
/// every cell without a kink and errs by at most `h^2 / (4 sin phi cos phi)`
/// on each of the others: in all `h^2 / (sin phi cos phi)`, `h = 1/n`
/// ([`chord_integral_error`]).
pub fn chord_integrals(a: f64, b: f64, phi: f64, n: usize) -> (f64, f64) {
    let dir = [phi.cos(), phi.sin()];
    let chord = |p: [f64; 2]| {
        let t1 = ((1.0 - p[0]) / dir[0]).min((1.0 - p[1]) / dir[1]);
        clipped(p, dir, t1, [a, b])
    };
    let h = 1.0 / n as f64;
    let (mut bottom, mut left) = (0.0, 0.0);
    for k in 0..n {
        let x = (k as f64 + 0.5) * h;
        bottom += chord([x, 0.0]);
        left += chord([0.0, x]);
    }
    (bottom * h, left * h)
}

/// The error bound of [`chord_integrals`] with `n` chords per edge.
pub fn chord_integral_error(phi: f64, n: usize) -> f64 {
    let h = 1.0 / n as f64;
    h * h / (phi.sin() * phi.cos())
}

/// 8-point Gauss-Legendre nodes and weights on `[-1, 1]`.
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// `int_lo^hi f` by composite Gauss-Legendre (200 panels of 8 points)
/// after the substitution `x = lo + (hi - lo) (1 - cos pi t) / 2`, which
/// turns square-root end point singularities (the feasibility limit) into
/// smooth integrands.
fn integrate(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    const PANELS: usize = 200;
    let mut sum = 0.0;
    for p in 0..PANELS {
        let (t0, t1) = (p as f64 / PANELS as f64, (p + 1) as f64 / PANELS as f64);
        let (m, r) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
        for &(x, w) in &GL8 {
            let t = m + r * x;
            let u = lo + (hi - lo) * 0.5 * (1.0 - (PI * t).cos());
            let du = (hi - lo) * 0.5 * PI * (PI * t).sin();
            sum += r * w * f(u) * du;
        }
    }
    sum
}

/// One of the paper's examples with one reparametrised coordinate:
/// `dw/dh (h; q)` in closed form (docs/MATH.md section 4.6), its `q_min`
/// and where `K(h; q_min)` vanishes (the integrand's kink).
pub struct OneCoordinate {
    dwdh: Box<dyn Fn(f64, f64) -> f64>,
    q_min: f64,
    kinks: Vec<f64>,
    /// `|a_k| / |a_others|` of the direction (for the feasible ratio).
    ratio: f64,
}

impl OneCoordinate {
    /// The annulus `r in [r0, r1]` (paper section 5.2), direction
    /// `(a1, a2)` (radius, angle): `dw/dh = sqrt(K/A)` with
    /// `K/A = (r1 - r0)^2 a1^2 (c^2 r^2 - 1) / (4 pi^2 a2^2 r^2)`,
    /// `c = 2 pi q a2`; `q_min = 1 / (2 pi a2 r0)`.
    pub fn annulus(r0: f64, r1: f64, a1: f64, a2: f64) -> Self {
        OneCoordinate {
            dwdh: Box::new(move |h, q| {
                let r = r0 + (r1 - r0) * h;
                let c = 2.0 * PI * q * a2;
                (r1 - r0) * a1 * (c * c * r * r - 1.0).max(0.0).sqrt() / (2.0 * PI * a2 * r)
            }),
            q_min: 1.0 / (2.0 * PI * a2 * r0),
            kinks: vec![],
            ratio: (a1 / a2).abs(),
        }
    }

    /// The torus, radii `a > b` (paper section 5.3), direction `(a1, a2)`
    /// (around, tube): `dw/dh = (b a2 / a1) sqrt(4 pi^2 q^2 a1^2 R^2 - 1) / R`,
    /// `R = a + b cos 2 pi h`, `q_min = 1 / (2 pi a1 (a - b))` (at `h = 1/2`).
    pub fn torus(a: f64, b: f64, a1: f64, a2: f64) -> Self {
        OneCoordinate {
            dwdh: Box::new(move |h, q| {
                let r = a + b * (2.0 * PI * h).cos();
                let c = 2.0 * PI * q * a1 * r;
                b * a2 / a1 * (c * c - 1.0).max(0.0).sqrt() / r
            }),
            q_min: 1.0 / (2.0 * PI * a1 * (a - b)),
            kinks: vec![0.5],
            ratio: (a2 / a1).abs(),
        }
    }

    /// The sphere zone, polar angle `pi (v0 + (v1 - v0) h)` (paper section
    /// 5.4, eq. 38), direction `(a1, a2)` (azimuth, polar):
    /// `dw/dh = (v1 - v0) a2 sqrt(4 pi^2 q^2 a1^2 sin^2 th - 1) / (2 a1 sin th)`,
    /// `q_min = 1 / (2 pi a1 min(sin pi v0, sin pi v1))`.
    pub fn sphere_zone(v0: f64, v1: f64, a1: f64, a2: f64) -> Self {
        let smin = (PI * v0).sin().min((PI * v1).sin());
        // sin has no interior minimum: K(h; q_min) vanishes at an end
        OneCoordinate {
            dwdh: Box::new(move |h, q| {
                let s = (PI * (v0 + (v1 - v0) * h)).sin();
                let c = 2.0 * PI * q * a1 * s;
                (v1 - v0) * a2 * (c * c - 1.0).max(0.0).sqrt() / (2.0 * a1 * s)
            }),
            q_min: 1.0 / (2.0 * PI * a1 * smin),
            kinks: vec![],
            ratio: (a2 / a1).abs(),
        }
    }

    /// `dw/dh (h; q)`.
    pub fn dwdh(&self, h: f64, q: f64) -> f64 {
        (self.dwdh)(h, q)
    }

    /// `w(h) = int_0^h dw/dh (.; q)`.
    pub fn w(&self, h: f64, q: f64) -> f64 {
        let f = |x: f64| (self.dwdh)(x, q);
        let mut cuts = vec![0.0];
        cuts.extend(self.kinks.iter().copied().filter(|&k| k > 0.0 && k < h));
        cuts.push(h);
        cuts.windows(2).map(|p| integrate(&f, p[0], p[1])).sum()
    }

    /// `W(q_min) = w(1; q_min)`: a solution exists iff it is below 1
    /// (docs/MATH.md section 4.4).
    pub fn w_qmin(&self) -> f64 {
        self.w(1.0, self.q_min)
    }

    /// The largest feasible `|a_k| / |a_others|`: `ratio / W(q_min)`.
    pub fn max_feasible_ratio(&self) -> f64 {
        self.ratio / self.w_qmin()
    }

    /// `q` with `W(q) = 1`, by bisection (`W` increases with `q`).
    pub fn q(&self) -> f64 {
        let (mut lo, mut hi) = (self.q_min, 2.0 * self.q_min);
        while self.w(1.0, hi) < 1.0 {
            lo = hi;
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.w(1.0, mid) < 1.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// `h(w)` at the solution `q`: `w(h) = w` by bisection on `h`.
    pub fn h(&self, q: f64, w: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.w(mid, q) < w {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// The annulus of docs/MATH.md section 4.6 in closed form (eq. 31):
/// `w(r) = a1 / (2 pi a2) [sigma - arctan sigma]_{r0}^{r}`,
/// `sigma = sqrt(c^2 r^2 - 1)`, `c = 2 pi q a2`. Returns `q` (solving
/// `w(r1) = 1` by bisection in `c`) and `h(w)` at the given `w` (radius
/// fraction `(r - r0) / (r1 - r0)`, by bisection in `r`).
pub fn annulus_closed_form(r0: f64, r1: f64, a1: f64, a2: f64, ws: &[f64]) -> (f64, Vec<f64>) {
    let k = a1 / (2.0 * PI * a2);
    let prim = |c: f64, r: f64| {
        let s = (c * c * r * r - 1.0).max(0.0).sqrt();
        s - s.atan()
    };
    let w = |c: f64, r: f64| k * (prim(c, r) - prim(c, r0));
    let bisect = |f: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64| {
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if f(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let c_min = 1.0 / r0;
    let mut c_hi = 2.0 * c_min;
    while w(c_hi, r1) < 1.0 {
        c_hi *= 2.0;
    }
    let c = bisect(&|c| w(c, r1) - 1.0, c_min, c_hi);
    let hs = ws
        .iter()
        .map(|&wt| (bisect(&|r| w(c, r) - wt, r0, r1) - r0) / (r1 - r0))
        .collect();
    (c / (2.0 * PI * a2), hs)
}

/// The annulus's largest feasible `a1/a2` in closed form (docs/MATH.md
/// section 4.6): `2 pi / (sigma1 - arctan sigma1)`,
/// `sigma1 = sqrt(r1^2 / r0^2 - 1)`; `2 pi / (sqrt 3 - pi/3)` for radii 1, 2.
pub fn annulus_max_ratio(r0: f64, r1: f64) -> f64 {
    let s = (r1 * r1 / (r0 * r0) - 1.0).sqrt();
    2.0 * PI / (s - s.atan())
}
