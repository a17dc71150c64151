//! A jerk-limited speed profile (docs/missions.md section 5.1): feasible for
//! `v <= vmax`, `|dv/dt| <= amax`, `v^2 |kappa| <= alat` and
//! `|d^2v/dt^2| <= J`, from rest to rest. It is a conservative construction,
//! not the time-optimal jerk-limited profile (which needs a third-order
//! state, beyond the forward-backward pass of eq. 5.2):
//!
//! 1. `v*`: the time-optimal acceleration-limited profile (eq. 5.3) with
//!    the pieces cut `delta = vmax tau` from their ends and every cut
//!    piece's limit replaced by the smallest limit within `delta` of it
//!    along the path (eq. 5.6, the eroded caps: every piece flat, so `v*`
//!    is piecewise linear in time, `a* in {-amax, 0, amax}`);
//! 2. `v(t) = (1/tau) int_{t-tau}^t v*(u) du` (eq. 5.7), the moving
//!    average over a window `tau`, on `[0, T* + tau]`.
//!
//! Then `|a| = |v*(t) - v*(t-tau)| / tau <= amax`, the jerk is
//! `(a*(t) - a*(t-tau)) / tau`, at most `amax / tau` when `a*` never takes
//! opposite signs `tau` apart and `2 amax / tau` always, and the position
//! `s(t)` is the window's mean of `s*`, within `delta` of every `s*(u)` in
//! the window, so `v^2 <= c(s)` follows from the eroded caps. `tau =
//! amax / J` is used when the first condition holds, else `2 amax / J`.

use crate::drive::DrivePath;
use crate::error::MissionError;
use crate::geom::Piece;
use crate::profile::{capped_profile, Law, Limits, Profile, Sample};
use std::collections::VecDeque;

/// A jerk-limited profile along a path (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct JerkProfile {
    /// `v*`: the acceleration-limited profile under the eroded caps, on the
    /// path's pieces cut at `delta` from their ends (its spans' `piece`
    /// index those sub-pieces).
    pub base: Profile,
    /// Arc length at the start of every sub-piece of `base`.
    pub starts: Vec<f64>,
    /// The averaging window `tau` (s).
    pub window: f64,
    /// The jerk limit `J`.
    pub jerk: f64,
    /// Time to drive the whole path: `base.total_time + window`.
    pub total_time: f64,
}

/// Kinematics of `v*` on one span: start time, end time, position, speed
/// and acceleration at its start.
#[derive(Clone, Copy, Debug)]
struct Kin {
    t0: f64,
    t1: f64,
    s0: f64,
    v0: f64,
    a: f64,
}

/// The jerk-limited profile of `path` under `limits` and `|d^2v/dt^2| <=
/// jerk` (docs/missions.md section 5.1).
pub fn jerk_profile(
    path: &DrivePath,
    limits: &Limits,
    jerk: f64,
) -> Result<JerkProfile, MissionError> {
    limits.check()?;
    if !(jerk.is_finite() && jerk > 0.0) {
        return Err(MissionError::InvalidOption {
            name: "jerk",
            value: jerk,
            valid: "must be a finite number > 0",
        });
    }
    let build = |tau: f64| {
        let (cut, caps) = eroded(path, limits, limits.vmax * tau);
        let base = capped_profile(&cut, limits, &caps);
        (base, cut.starts)
    };
    let narrow = limits.amax / jerk;
    let (base, starts) = build(narrow);
    let (window, (base, starts)) = if opposite_within(&base, narrow) {
        (2.0 * narrow, build(2.0 * narrow))
    } else {
        (narrow, (base, starts))
    };
    Ok(JerkProfile {
        total_time: base.total_time + window,
        base,
        starts,
        window,
        jerk,
    })
}

/// The path cut for the eroded caps (eq. 5.6): every piece longer than
/// `2 d` (`d` a hair above `delta`) split into its first `d`, its middle
/// and its last `d`, each sub-piece capped by the smallest constant limit
/// `min(vmax^2, alat / max |kappa|)` of the pieces within `delta` of it (a
/// sliding minimum: both ends of the window move forward). A middle's
/// window stays strictly inside its own piece, so it keeps its own cap.
fn eroded(path: &DrivePath, lim: &Limits, delta: f64) -> (DrivePath, Vec<f64>) {
    let n = path.pieces.len();
    let d = delta * (1.0 + 1e-9) + 1e-12 * (1.0 + path.length);
    let end = |k: usize| path.starts.get(k + 1).copied().unwrap_or(path.length);
    let cap = |k: usize| {
        let kmax = path.pieces[k].max_abs_kappa();
        let v2 = lim.vmax * lim.vmax;
        if kmax > 0.0 {
            v2.min(lim.alat / kmax)
        } else {
            v2
        }
    };
    let mut pieces = Vec::with_capacity(3 * n);
    let mut starts = Vec::with_capacity(3 * n);
    for (k, p) in path.pieces.iter().enumerate() {
        let cuts: &[f64] = if p.length > 2.0 * d {
            &[0.0, d, p.length - d]
        } else {
            &[0.0]
        };
        for (i, &u0) in cuts.iter().enumerate() {
            let u1 = cuts.get(i + 1).copied().unwrap_or(p.length);
            pieces.push(Piece {
                start: p.point_at(u0),
                heading: p.heading_at(u0),
                kappa: p.kappa_at(u0),
                sigma: p.sigma,
                length: u1 - u0,
            });
            starts.push(path.starts[k] + u0);
        }
    }
    let m = pieces.len();
    let mut caps = vec![0.0; m];
    let mut window: VecDeque<(usize, f64)> = VecDeque::new();
    let mut next = 0;
    for (i, c) in caps.iter_mut().enumerate() {
        let lo = starts[i] - delta;
        let hi = starts.get(i + 1).copied().unwrap_or(path.length) + delta;
        while next < n && path.starts[next] <= hi {
            let c = cap(next);
            while window.back().is_some_and(|&(_, b)| b >= c) {
                window.pop_back();
            }
            window.push_back((next, c));
            next += 1;
        }
        while window.front().is_some_and(|&(k, _)| end(k) < lo) {
            window.pop_front();
        }
        // the sub-piece's own piece is always in its window
        *c = window.front().map_or(lim.vmax * lim.vmax, |&(_, c)| c);
    }
    let cut = DrivePath {
        pieces,
        starts,
        length: path.length,
        corners: Vec::new(),
        shape: path.shape,
    };
    (cut, caps)
}

/// The kinematics of span `k` of a flat profile on sub-pieces starting at
/// `starts`.
fn kin(p: &Profile, starts: &[f64], k: usize) -> Kin {
    let sp = &p.spans[k];
    let t1 = p.spans.get(k + 1).map_or(p.total_time, |n| n.t0);
    Kin {
        t0: sp.t0,
        t1,
        s0: starts[sp.piece] + sp.u0,
        v0: sp.law.q(sp.u0).sqrt(),
        a: match sp.law {
            Law::Ramp { p, .. } => 0.5 * p,
            _ => 0.0,
        },
    }
}

/// Whether `a*` takes opposite signs less than `tau` apart (a conservative
/// test: the end of the last span of the other sign is compared with the
/// start of this one).
fn opposite_within(p: &Profile, tau: f64) -> bool {
    let mut last_end = [f64::NEG_INFINITY; 2];
    for (k, sp) in p.spans.iter().enumerate() {
        let Law::Ramp { p: slope, .. } = sp.law else {
            continue;
        };
        let sign = usize::from(slope < 0.0);
        if last_end[1 - sign] > sp.t0 - tau {
            return true;
        }
        last_end[sign] = p.spans.get(k + 1).map_or(p.total_time, |n| n.t0);
    }
    false
}

impl JerkProfile {
    /// The span of `v*` holding time `t` (clamped to the profile).
    fn span_at(&self, t: f64) -> usize {
        self.base
            .spans
            .partition_point(|s| s.t0 <= t)
            .saturating_sub(1)
    }

    /// `(s*, v*, a*)` at time `t` (rest before 0 and after `T*`).
    fn star(&self, path: &DrivePath, t: f64) -> (f64, f64, f64) {
        if t <= 0.0 || self.base.spans.is_empty() {
            return (0.0, 0.0, 0.0);
        }
        if t >= self.base.total_time {
            return (path.length, 0.0, 0.0);
        }
        let k = kin(&self.base, &self.starts, self.span_at(t));
        let x = t - k.t0;
        (
            k.s0 + k.v0 * x + 0.5 * k.a * x * x,
            (k.v0 + k.a * x).max(0.0),
            k.a,
        )
    }

    /// `(D, I)` over the window `[t - tau, t]`: `D = s*(t) - s*(t - tau)`
    /// and `I = int (s*(u) - s*(t - tau)) du`, summed span by span in local
    /// offsets (no cancellation of the large positions).
    fn window_sums(&self, t: f64) -> (f64, f64) {
        let tau = self.window;
        let total = self.base.total_time;
        let a = (t - tau).max(0.0);
        let b = t.min(total);
        let (mut d, mut i) = (0.0, 0.0);
        if b > a {
            let mut k = self.span_at(a);
            while k < self.base.spans.len() {
                let kn = kin(&self.base, &self.starts, k);
                if kn.t0 >= b {
                    break;
                }
                let (lo, hi) = (a.max(kn.t0) - kn.t0, b.min(kn.t1) - kn.t0);
                if hi > lo {
                    let h = hi - lo;
                    let v = kn.v0 + kn.a * lo;
                    i += d * h + v * h * h / 2.0 + kn.a * h * h * h / 6.0;
                    d += v * h + 0.5 * kn.a * h * h;
                }
                k += 1;
            }
        }
        // after the end, at rest
        if t > total {
            i += d * (t - total.max(t - tau));
        }
        (d, i)
    }

    /// Position, speed, acceleration and jerk (right limits) at time `t`
    /// (eq. 5.7).
    pub fn state(&self, path: &DrivePath, t: f64) -> (f64, f64, f64, f64) {
        let t = t.clamp(0.0, self.total_time);
        let tau = self.window;
        let (d, i) = self.window_sums(t);
        let (s_a, v_a, a_a) = self.star(path, t - tau);
        let (_, v_b, a_b) = self.star(path, t);
        let s = (s_a + i / tau).clamp(0.0, path.length);
        let v = if t >= self.total_time { 0.0 } else { d / tau };
        (s, v.max(0.0), (v_b - v_a) / tau, (a_b - a_a) / tau)
    }

    /// The row at time `t` (clamped to `[0, total_time]`).
    pub fn at_time(&self, path: &DrivePath, t: f64) -> Sample {
        let t = t.clamp(0.0, self.total_time);
        let (s, v, _, _) = self.state(path, t);
        let (x, heading, kappa) = path.pose(s);
        Sample {
            t,
            s,
            x,
            heading,
            v,
            kappa,
        }
    }

    /// Rows at equal time steps `dt` (the last at the total time).
    pub fn rows_by_time(&self, path: &DrivePath, dt: f64) -> Vec<Sample> {
        let n = (self.total_time / dt).ceil().max(1.0) as usize;
        (0..=n)
            .map(|i| self.at_time(path, (i as f64 * dt).min(self.total_time)))
            .collect()
    }
}
