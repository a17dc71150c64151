//! Fleets and batteries (docs/missions.md section 6): `N` robots started
//! together at arc offsets `k L / N` along one polyline, each driving the
//! next `L / N` at unit speed, with the exact closest approach of any two
//! of them over the mission; and consecutive sorties of length at most
//! `B` (a battery), each starting where the previous one ended.

use crate::error::MissionError;
use serde::Serialize;

/// A polyline by arc length.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    /// Arc length at every vertex (cumulative chord length).
    pub s: Vec<f64>,
    /// The vertices.
    pub x: Vec<[f64; 2]>,
}

impl Polyline {
    /// The polyline through `x` (at least two distinct vertices).
    pub fn new(x: Vec<[f64; 2]>) -> Result<Self, MissionError> {
        let mut s = Vec::with_capacity(x.len());
        let mut acc = 0.0;
        for (k, p) in x.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(MissionError::NonFinite {
                    row: k,
                    value: if p[0].is_finite() { p[1] } else { p[0] },
                });
            }
            if k > 0 {
                acc += (p[0] - x[k - 1][0]).hypot(p[1] - x[k - 1][1]);
            }
            s.push(acc);
        }
        if x.len() < 2 || acc <= 0.0 {
            return Err(MissionError::TooShort {
                distinct: usize::from(!x.is_empty()) + usize::from(acc > 0.0),
            });
        }
        Ok(Polyline { s, x })
    }

    /// Total length.
    pub fn length(&self) -> f64 {
        self.s[self.s.len() - 1]
    }

    /// The point at arc length `s` (clamped).
    pub fn point_at(&self, s: f64) -> [f64; 2] {
        let s = s.clamp(0.0, self.length());
        let k = self
            .s
            .partition_point(|&a| a <= s)
            .clamp(1, self.s.len() - 1);
        let (a, b) = (self.x[k - 1], self.x[k]);
        let h = self.s[k] - self.s[k - 1];
        let f = if h > 0.0 {
            (s - self.s[k - 1]) / h
        } else {
            0.0
        };
        [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
    }

    /// The piece `[a, b]` of arc length as its own vertices (ends
    /// interpolated, every vertex strictly inside kept).
    pub fn cut(&self, a: f64, b: f64) -> Vec<[f64; 2]> {
        let mut out = vec![self.point_at(a)];
        let i = self.s.partition_point(|&v| v <= a);
        let j = self.s.partition_point(|&v| v < b);
        out.extend_from_slice(&self.x[i..j.max(i)]);
        out.push(self.point_at(b));
        out
    }
}

/// The closest approach of two robots.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Separation {
    /// The smallest distance between any two robots at one moment.
    pub distance: f64,
    /// When (arc length driven by each robot, = time at unit speed).
    pub time: f64,
    /// The two robots (0-based).
    pub robots: [usize; 2],
}

/// Start offsets `k L / N` of `n` robots on a curve of length `len`.
pub fn offsets(len: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| len * k as f64 / n as f64).collect()
}

/// Smallest distance over `tau` in `[0, duration]` between robot `i` at
/// `p(a + tau)` and robot `j` at `p(b + tau)`: on every interval where both
/// are on one segment their difference is linear in `tau`, and its least
/// norm is a closed form (eq. 6.1).
fn pair_min(p: &Polyline, a: f64, b: f64, duration: f64) -> (f64, f64) {
    let mut cuts: Vec<f64> = vec![0.0, duration];
    for off in [a, b] {
        let lo = p.s.partition_point(|&v| v <= off);
        let hi = p.s.partition_point(|&v| v < off + duration);
        cuts.extend(p.s[lo..hi.max(lo)].iter().map(|v| v - off));
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let diff = |t: f64| {
        let (x, y) = (p.point_at(a + t), p.point_at(b + t));
        [y[0] - x[0], y[1] - x[1]]
    };
    let mut best = (f64::INFINITY, 0.0);
    for w in cuts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        let (d0, d1) = (diff(t0), diff(t1));
        let e = [d1[0] - d0[0], d1[1] - d0[1]];
        let ee = e[0] * e[0] + e[1] * e[1];
        let f = if ee > 0.0 {
            (-(d0[0] * e[0] + d0[1] * e[1]) / ee).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let d = (d0[0] + f * e[0]).hypot(d0[1] + f * e[1]);
        if d < best.0 {
            best = (d, t0 + f * (t1 - t0));
        }
    }
    best
}

/// The closest approach of `starts.len()` robots on `p`, each driving
/// `duration` from its start at unit speed, all starting together.
pub fn min_separation(p: &Polyline, starts: &[f64], duration: f64) -> Option<Separation> {
    let mut best: Option<Separation> = None;
    for i in 0..starts.len() {
        for j in i + 1..starts.len() {
            let (d, t) = pair_min(p, starts[i], starts[j], duration);
            if best.is_none_or(|b| d < b.distance) {
                best = Some(Separation {
                    distance: d,
                    time: t,
                    robots: [i, j],
                });
            }
        }
    }
    best
}

/// Consecutive sorties `[k B, min((k+1) B, L)]` of a path of length `len`.
pub fn sorties(len: f64, battery: f64) -> Result<Vec<(f64, f64)>, MissionError> {
    if !(battery.is_finite() && battery > 0.0) {
        return Err(MissionError::InvalidOption {
            name: "battery",
            value: battery,
            valid: "the sortie length must be a finite length > 0",
        });
    }
    let n = (len / battery).ceil().max(1.0) as usize;
    if n > 100_000 {
        return Err(MissionError::InvalidOption {
            name: "battery",
            value: battery,
            valid: "gives more than 100000 sorties; a longer battery range",
        });
    }
    Ok((0..n)
        .map(|k| (k as f64 * battery, ((k + 1) as f64 * battery).min(len)))
        .collect())
}
