//! The time-optimal speed profile along a [`DrivePath`] (docs/missions.md
//! section 5) under `v <= vmax`, `|dv/dt| <= amax` and `v^2 |kappa| <= alat`,
//! starting and ending at rest.
//!
//! With `q = v^2` the acceleration bound reads `|dq/ds| <= 2 amax`, so the
//! fastest profile is the largest `2 amax`-Lipschitz function below the
//! limit curve `c(s) = min(vmax^2, alat / |kappa(s)|)` (and `0` at both
//! ends): `q(s) = min_s' c(s') + 2 amax |s - s'|` (eq. 5.2). It is the
//! minimum of a forward and a backward pass. On lines and arcs `c` is
//! constant; on a clothoid `|kappa|` is linear, `c = alat / |kappa|` is
//! convex, and the minimum over `s'` inside the piece is attained where
//! `c' = +-2 amax` or at `s' = s` (eq. 5.4). So on every piece `q` is the
//! lower envelope of a few closed-form laws: constants, ramps
//! `q0 +- 2 amax (s - s0)` and the limit `alat / |kappa(s)|`; the spans of
//! that envelope are found exactly (their crossings are roots of linear or
//! quadratic equations) and the time on each is integrated in closed form
//! (eq. 5.5). The result is exact for this path class, not a discretisation.

use crate::drive::DrivePath;
use crate::error::MissionError;
use serde::Serialize;

/// The vehicle's limits.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Top speed `vmax` (> 0).
    pub vmax: f64,
    /// Largest tangential acceleration and deceleration `amax` (> 0).
    pub amax: f64,
    /// Largest lateral acceleration `alat` (> 0): `v^2 |kappa| <= alat`.
    pub alat: f64,
}

impl Limits {
    /// Check that every limit is a finite number > 0.
    pub fn check(&self) -> Result<(), MissionError> {
        for (name, value) in [
            ("vmax", self.vmax),
            ("amax", self.amax),
            ("alat", self.alat),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(MissionError::InvalidOption {
                    name,
                    value,
                    valid: "must be a finite number > 0",
                });
            }
        }
        Ok(())
    }
}

/// `v^2` as a function of the offset `u` into a piece.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Law {
    /// `q = c`.
    Const(f64),
    /// `q = q0 + p (u - u0)`, `p = +-2 amax`.
    Ramp {
        /// Anchor offset.
        u0: f64,
        /// `q` at the anchor.
        q0: f64,
        /// Slope `dq/du`.
        p: f64,
    },
    /// `q = alat / (k0 + m u)`: the lateral limit on a clothoid or arc
    /// with `|kappa| = k0 + m u`.
    Limit {
        /// `|kappa|` at `u = 0`.
        k0: f64,
        /// `d|kappa|/du`.
        m: f64,
        /// The lateral acceleration limit.
        alat: f64,
    },
}

impl Law {
    /// `v^2` at `u`.
    pub fn q(&self, u: f64) -> f64 {
        match *self {
            Law::Const(c) => c,
            Law::Ramp { u0, q0, p } => (q0 + p * (u - u0)).max(0.0),
            Law::Limit { k0, m, alat } => alat / (k0 + m * u).max(0.0),
        }
    }

    /// `dv/dt = (1/2) dq/du` at `u`.
    pub fn accel(&self, u: f64) -> f64 {
        match *self {
            Law::Const(_) => 0.0,
            Law::Ramp { p, .. } => 0.5 * p,
            Law::Limit { k0, m, alat } => {
                let k = k0 + m * u;
                -0.5 * alat * m / (k * k)
            }
        }
    }

    /// Time to drive from `a` to `b` (eq. 5.5, in forms without
    /// cancellation).
    fn time(&self, a: f64, b: f64) -> f64 {
        let h = b - a;
        if h <= 0.0 {
            return 0.0;
        }
        match *self {
            Law::Const(c) => h / c.sqrt(),
            Law::Ramp { .. } => 2.0 * h / (self.q(a).sqrt() + self.q(b).sqrt()),
            Law::Limit { k0, m, alat } => {
                let (ka, kb) = ((k0 + m * a).max(0.0), (k0 + m * b).max(0.0));
                let (ra, rb) = (ka.sqrt(), kb.sqrt());
                h * (2.0 / 3.0) * (ka + ra * rb + kb) / ((ra + rb) * alat.sqrt())
            }
        }
    }

    /// The offset reached `tau` after `a` (the inverse of [`Law::time`]).
    fn advance(&self, a: f64, tau: f64) -> f64 {
        match *self {
            Law::Const(c) => a + tau * c.sqrt(),
            Law::Ramp { p, .. } => a + self.q(a).sqrt() * tau + 0.25 * p * tau * tau,
            Law::Limit { k0, m, alat } => {
                let ka = (k0 + m * a).max(0.0);
                let k32 = ka * ka.sqrt() + 1.5 * m * alat.sqrt() * tau;
                (k32.max(0.0).powf(2.0 / 3.0) - k0) / m
            }
        }
    }
}

/// One span of the profile: one law on `[u0, u1]` of one piece.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// The piece of the path.
    pub piece: usize,
    /// Start offset into the piece.
    pub u0: f64,
    /// End offset into the piece.
    pub u1: f64,
    /// Time at the span's start.
    pub t0: f64,
    /// `v^2` on the span.
    pub law: Law,
}

/// A speed profile along a path.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The spans, in order along the path.
    pub spans: Vec<Span>,
    /// Time to drive the whole path.
    pub total_time: f64,
    /// The limits it respects.
    pub limits: Limits,
}

/// A candidate law with the offsets on which it constrains `q`.
#[derive(Clone, Copy)]
struct Cand {
    law: Law,
    lo: f64,
    hi: f64,
    /// A ramp tangent to the piece's limit curve (eq. 5.4): below it
    /// everywhere (the limit is convex), touching at one end of its domain,
    /// so their crossing is that end and is not solved for (a double root
    /// would come back only to `sqrt(eps)`).
    tangent: bool,
}

/// `|kappa| = k0 + m u` on piece `p` (curvature does not change sign within a piece).
fn abs_kappa(p: &crate::geom::Piece) -> (f64, f64) {
    if p.kappa + p.sigma * p.length >= 0.0 && p.kappa >= 0.0 {
        (p.kappa, p.sigma)
    } else {
        (-p.kappa, -p.sigma)
    }
}

/// The laws that bound `q` from inside piece `p`: the top speed, the
/// lateral limit and, on a clothoid, the ramp leaving the limit where
/// `c' = +2a` (`forward`) or `c' = -2a` (backward), eq. 5.4.
fn inner(p: &crate::geom::Piece, lim: &Limits, forward: bool, out: &mut Vec<Cand>) {
    let l = p.length;
    out.push(Cand {
        law: Law::Const(lim.vmax * lim.vmax),
        lo: 0.0,
        hi: l,
        tangent: false,
    });
    let (k0, m) = abs_kappa(p);
    if m == 0.0 {
        // a line (no lateral limit) or an arc (a constant one)
        if k0 > 0.0 {
            out.push(Cand {
                law: Law::Const(lim.alat / k0),
                lo: 0.0,
                hi: l,
                tangent: false,
            });
        }
        return;
    }
    let limit = Law::Limit {
        k0,
        m,
        alat: lim.alat,
    };
    out.push(Cand {
        law: limit,
        lo: 0.0,
        hi: l,
        tangent: false,
    });
    let two_a = 2.0 * lim.amax;
    let kr = (lim.alat * m.abs() / two_a).sqrt();
    if forward && m < 0.0 {
        let ur = ((kr - k0) / m).clamp(0.0, l);
        if ur < l {
            out.push(Cand {
                law: Law::Ramp {
                    u0: ur,
                    q0: limit.q(ur),
                    p: two_a,
                },
                lo: ur,
                hi: l,
                tangent: true,
            });
        }
    } else if !forward && m > 0.0 {
        let ur = ((kr - k0) / m).clamp(0.0, l);
        if ur > 0.0 {
            out.push(Cand {
                law: Law::Ramp {
                    u0: ur,
                    q0: limit.q(ur),
                    p: -two_a,
                },
                lo: 0.0,
                hi: ur,
                tangent: true,
            });
        }
    }
}

fn min_at(c: &[Cand], u: f64) -> f64 {
    c.iter()
        .filter(|c| c.lo <= u && u <= c.hi)
        .map(|c| c.law.q(u))
        .fold(f64::INFINITY, f64::min)
}

/// The time-optimal profile of `path` under `limits`, from rest to rest.
///
/// ```
/// use ldc_mission::{drive, speed_profile, Limits, TurnShape};
/// // a straight 10 m: accelerate at 0.5 to 1 m/s (1 m), cruise 8 m, brake 1 m
/// let p = drive(&[[0.0, 0.0], [10.0, 0.0]], &TurnShape { radius: 1.0, sigma: None }).unwrap();
/// let prof = speed_profile(&p, &Limits { vmax: 1.0, amax: 0.5, alat: 0.5 }).unwrap();
/// assert!((prof.total_time - (2.0 + 8.0 + 2.0)).abs() < 1e-12);
/// ```
pub fn speed_profile(path: &DrivePath, limits: &Limits) -> Result<Profile, MissionError> {
    limits.check()?;
    Ok(profile_with(path, limits, |_, p| flat_cap(p, limits)))
}

/// The time-optimal profile of `path` from rest to rest under the
/// acceleration limit and the speed cap `caps[j]` (`v^2`) on piece `j`
/// in place of its own limit curve (every piece flat; `caps[j]` must not
/// exceed `vmax^2`): the base of the jerk-limited profile
/// (docs/missions.md section 5.1).
pub(crate) fn capped_profile(path: &DrivePath, limits: &Limits, caps: &[f64]) -> Profile {
    profile_with(path, limits, |j, _| Some(caps[j]))
}

/// The forward-backward construction (eq. 5.3) with `cap_of(j, piece)` the
/// constant limit of a flat piece (`None`: a clothoid with its own limit).
fn profile_with(
    path: &DrivePath,
    limits: &Limits,
    cap_of: impl Fn(usize, &crate::geom::Piece) -> Option<f64>,
) -> Profile {
    let n = path.pieces.len();
    let two_a = 2.0 * limits.amax;
    // forward pass: q at the start of every piece (eq. 5.3)
    let mut fwd = vec![0.0; n + 1];
    let mut c = Vec::with_capacity(6);
    for (j, p) in path.pieces.iter().enumerate() {
        if let Some(cap) = cap_of(j, p) {
            fwd[j + 1] = (fwd[j] + two_a * p.length).min(cap);
            continue;
        }
        c.clear();
        inner(p, limits, true, &mut c);
        c.push(Cand {
            law: Law::Ramp {
                u0: 0.0,
                q0: fwd[j],
                p: two_a,
            },
            lo: 0.0,
            hi: p.length,
            tangent: false,
        });
        fwd[j + 1] = min_at(&c, p.length);
    }
    fwd[n] = 0.0;
    let mut bwd = vec![0.0; n + 1];
    for (j, p) in path.pieces.iter().enumerate().rev() {
        if let Some(cap) = cap_of(j, p) {
            bwd[j] = (bwd[j + 1] + two_a * p.length).min(cap).min(fwd[j]);
            continue;
        }
        c.clear();
        inner(p, limits, false, &mut c);
        c.push(Cand {
            law: Law::Ramp {
                u0: p.length,
                q0: bwd[j + 1],
                p: -two_a,
            },
            lo: 0.0,
            hi: p.length,
            tangent: false,
        });
        bwd[j] = min_at(&c, 0.0).min(fwd[j]);
    }
    let mut spans = Vec::with_capacity(2 * n);
    let mut t = 0.0;
    for (j, p) in path.pieces.iter().enumerate() {
        let l = p.length;
        let (qs, qe) = (fwd[j].min(bwd[j]), bwd[j + 1].min(fwd[j + 1]));
        if let Some(cap) = cap_of(j, p) {
            flat(j, l, cap, (qs, qe), two_a, &mut t, &mut spans);
            continue;
        }
        c.clear();
        inner(p, limits, true, &mut c);
        inner(p, limits, false, &mut c);
        c.push(Cand {
            law: Law::Ramp {
                u0: 0.0,
                q0: fwd[j].min(bwd[j]),
                p: two_a,
            },
            lo: 0.0,
            hi: l,
            tangent: false,
        });
        c.push(Cand {
            law: Law::Ramp {
                u0: l,
                q0: bwd[j + 1].min(fwd[j + 1]),
                p: -two_a,
            },
            lo: 0.0,
            hi: l,
            tangent: false,
        });
        envelope(&c, j, l, &mut t, &mut spans);
    }
    Profile {
        spans,
        total_time: t,
        limits: *limits,
    }
}

/// The constant limit `c` of a line or an arc (`None` for a clothoid).
fn flat_cap(p: &crate::geom::Piece, lim: &Limits) -> Option<f64> {
    (p.sigma == 0.0).then(|| {
        let v2 = lim.vmax * lim.vmax;
        if p.kappa == 0.0 {
            v2
        } else {
            v2.min(lim.alat / p.kappa.abs())
        }
    })
}

/// The envelope `min(c, qs + 2a u, qe + 2a (l - u))` of a line or an arc
/// in closed form: accelerate, cruise, brake (or accelerate, brake).
fn flat(
    j: usize,
    l: f64,
    c: f64,
    (qs, qe): (f64, f64),
    two_a: f64,
    t: &mut f64,
    spans: &mut Vec<Span>,
) {
    let up = Law::Ramp {
        u0: 0.0,
        q0: qs,
        p: two_a,
    };
    let down = Law::Ramp {
        u0: l,
        q0: qe,
        p: -two_a,
    };
    let u1 = ((c - qs) / two_a).clamp(0.0, l);
    let u2 = (l - (c - qe) / two_a).clamp(0.0, l);
    let parts = if u1 <= u2 {
        [(0.0, u1, up), (u1, u2, Law::Const(c)), (u2, l, down)]
    } else {
        let ux = ((qe - qs + two_a * l) / (2.0 * two_a)).clamp(0.0, l);
        [(0.0, ux, up), (ux, l, down), (l, l, down)]
    };
    for (a, b, law) in parts {
        if b > a {
            spans.push(Span {
                piece: j,
                u0: a,
                u1: b,
                t0: *t,
                law,
            });
            *t += law.time(a, b);
        }
    }
}

/// Offsets in `(0, l)` where two candidate laws cross.
fn crossings(a: &Law, b: &Law, out: &mut Vec<f64>) {
    use Law::*;
    match (*a, *b) {
        (Const(c), Ramp { u0, q0, p }) | (Ramp { u0, q0, p }, Const(c)) => {
            out.push(u0 + (c - q0) / p)
        }
        (Const(c), Limit { k0, m, alat }) | (Limit { k0, m, alat }, Const(c)) if m != 0.0 => {
            out.push((alat / c - k0) / m)
        }
        (
            Ramp {
                u0: u1,
                q0: q1,
                p: p1,
            },
            Ramp {
                u0: u2,
                q0: q2,
                p: p2,
            },
        ) if p1.total_cmp(&p2).is_ne() => out.push((q2 - q1 + p1 * u1 - p2 * u2) / (p1 - p2)),
        (Ramp { u0, q0, p }, Limit { k0, m, alat })
        | (Limit { k0, m, alat }, Ramp { u0, q0, p }) => {
            // (A + p u)(k0 + m u) = alat, A = q0 - p u0
            let a0 = q0 - p * u0;
            let (qa, qb, qc) = (p * m, a0 * m + p * k0, a0 * k0 - alat);
            if qa == 0.0 {
                if qb != 0.0 {
                    out.push(-qc / qb);
                }
            } else {
                let disc = qb * qb - 4.0 * qa * qc;
                if disc >= 0.0 {
                    let r = -0.5 * (qb + qb.signum() * disc.sqrt());
                    if r != 0.0 {
                        out.push(r / qa);
                        out.push(qc / r);
                    }
                }
            }
        }
        _ => {}
    }
}

/// The lower envelope of `c` on `[0, l]` as spans of piece `j`, appended to
/// `spans` with their times.
fn envelope(c: &[Cand], j: usize, l: f64, t: &mut f64, spans: &mut Vec<Span>) {
    let mut cuts = vec![0.0, l];
    for (i, a) in c.iter().enumerate() {
        cuts.push(a.lo);
        cuts.push(a.hi);
        for b in &c[i + 1..] {
            let limit = |x: &Cand| matches!(x.law, Law::Limit { .. });
            if !((a.tangent && limit(b)) || (b.tangent && limit(a))) {
                crossings(&a.law, &b.law, &mut cuts);
            }
        }
    }
    cuts.retain(|u| u.is_finite() && *u >= 0.0 && *u <= l);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b <= a {
            continue;
        }
        let mid = 0.5 * (a + b);
        let Some(best) = c
            .iter()
            .filter(|c| c.lo <= mid && mid <= c.hi)
            .min_by(|x, y| x.law.q(mid).total_cmp(&y.law.q(mid)))
        else {
            continue;
        };
        match spans.last_mut() {
            Some(last)
                if last.piece == j && last.law == best.law && last.u1.total_cmp(&a).is_eq() =>
            {
                last.u1 = b;
            }
            _ => spans.push(Span {
                piece: j,
                u0: a,
                u1: b,
                t0: *t,
                law: best.law,
            }),
        }
        *t += best.law.time(a, b);
    }
}

/// One row of a timed path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// Time.
    pub t: f64,
    /// Arc length.
    pub s: f64,
    /// Position.
    pub x: [f64; 2],
    /// Heading (radians).
    pub heading: f64,
    /// Speed.
    pub v: f64,
    /// Signed curvature.
    pub kappa: f64,
}

impl Profile {
    fn sample(&self, path: &DrivePath, k: usize, u: f64, t: f64) -> Sample {
        let sp = &self.spans[k];
        let p = &path.pieces[sp.piece];
        Sample {
            t,
            s: path.starts[sp.piece] + u,
            x: p.point_at(u),
            heading: p.heading_at(u),
            v: sp.law.q(u).sqrt(),
            kappa: p.kappa_at(u),
        }
    }

    /// Tangential acceleration on span `k` at offset `u`.
    pub fn accel(&self, k: usize, u: f64) -> f64 {
        self.spans[k].law.accel(u)
    }

    /// Rows at every span boundary, and in between every `ds` of arc
    /// length at most (`None`: boundaries only; curved pieces are always
    /// cut into steps of heading change at most `dpsi` so that the rows
    /// follow the turns).
    pub fn rows_by_length(&self, path: &DrivePath, ds: Option<f64>, dpsi: f64) -> Vec<Sample> {
        let mut out = Vec::with_capacity(self.spans.len() + 1);
        for (k, sp) in self.spans.iter().enumerate() {
            let p = &path.pieces[sp.piece];
            let len = sp.u1 - sp.u0;
            let mut n = ds.map_or(1, |d| (len / d).ceil() as usize).max(1);
            let turn = p.max_abs_kappa() * len;
            if turn > 0.0 {
                n = n.max((turn / dpsi).ceil() as usize);
            }
            for i in 0..n {
                let u = sp.u0 + len * i as f64 / n as f64;
                let t = sp.t0 + sp.law.time(sp.u0, u);
                out.push(self.sample(path, k, u, t));
            }
        }
        if let Some(k) = self.spans.len().checked_sub(1) {
            out.push(self.sample(path, k, self.spans[k].u1, self.total_time));
        }
        out
    }

    /// The row at time `t` (clamped to `[0, total_time]`).
    pub fn at_time(&self, path: &DrivePath, t: f64) -> Sample {
        let t = t.clamp(0.0, self.total_time);
        let k = self.spans.partition_point(|s| s.t0 <= t).saturating_sub(1);
        let sp = &self.spans[k];
        let u = sp.law.advance(sp.u0, t - sp.t0).clamp(sp.u0, sp.u1);
        self.sample(path, k, u, t)
    }

    /// Rows at equal time steps `dt` (the last at the total time).
    pub fn rows_by_time(&self, path: &DrivePath, dt: f64) -> Vec<Sample> {
        let n = (self.total_time / dt).ceil().max(1.0) as usize;
        (0..=n)
            .map(|i| self.at_time(path, (i as f64 * dt).min(self.total_time)))
            .collect()
    }
}
