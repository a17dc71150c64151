//! Coverage against time for a timed path (docs/missions.md section 8):
//! a robot that slows in its turns sees less by a given time than its
//! length suggests. The path's rows carry the time `t` (and the speed `v`,
//! when known) at every arc length `s`; the arc length reached at a time
//! is interpolated between rows (cubic Hermite in `t` with `ds/dt = v`,
//! exact on the constant-acceleration spans of a time-optimal profile;
//! linear without speeds), and the footprint coverage `P` is measured at
//! those lengths.

use crate::error::CoverageError;
use crate::report::{coverage, CoverageOptions, CoverageReport};
use crate::{Domain, Path};
use serde::Serialize;

/// The coverage at one time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TimePoint {
    /// Time.
    pub time: f64,
    /// Arc length reached by then.
    pub length: f64,
    /// `P` at that length.
    pub fraction: f64,
}

/// Times, arc lengths and (optionally) speeds of a path's rows.
#[derive(Clone, Copy, Debug)]
pub struct Timing<'a> {
    /// Time of every row (non-decreasing).
    pub t: &'a [f64],
    /// Arc length of every row (non-decreasing).
    pub s: &'a [f64],
    /// Speed of every row, if known.
    pub v: Option<&'a [f64]>,
}

impl Timing<'_> {
    fn check(&self) -> Result<(), CoverageError> {
        let bad = |valid: &str| CoverageError::InvalidOption {
            name: "time",
            value: format!("{} rows", self.t.len()),
            valid: valid.into(),
        };
        if self.t.len() != self.s.len() || self.v.is_some_and(|v| v.len() != self.t.len()) {
            return Err(bad("t, s and v need one value per row"));
        }
        if self.t.is_empty() || self.t.windows(2).any(|w| w[1] < w[0] || w[1].is_nan()) {
            return Err(bad("times must be finite and not decrease"));
        }
        Ok(())
    }

    /// Total time.
    pub fn total(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// Arc length at time `time` (clamped to the path's times).
    pub fn length_at(&self, time: f64) -> f64 {
        let (t, s) = (self.t, self.s);
        let k = t
            .partition_point(|&x| x <= time)
            .clamp(1, t.len().max(2) - 1);
        if t.len() < 2 {
            return s[0];
        }
        let (t0, t1) = (t[k - 1], t[k]);
        let h = t1 - t0;
        if h <= 0.0 {
            return s[k];
        }
        let f = ((time - t0) / h).clamp(0.0, 1.0);
        match self.v {
            None => s[k - 1] + f * (s[k] - s[k - 1]),
            Some(v) => {
                // cubic Hermite basis
                let (f2, f3) = (f * f, f * f * f);
                let h00 = 2.0 * f3 - 3.0 * f2 + 1.0;
                let h10 = f3 - 2.0 * f2 + f;
                let h01 = -2.0 * f3 + 3.0 * f2;
                let h11 = f3 - f2;
                (h00 * s[k - 1] + h10 * h * v[k - 1] + h01 * s[k] + h11 * h * v[k])
                    .clamp(s[k - 1], s[k])
            }
        }
    }
}

/// The coverage report of `path` with `P` also at the times `times`
/// (default: 20 evenly spaced up to the total time).
pub fn coverage_by_time(
    path: &Path,
    domain: &Domain,
    timing: &Timing<'_>,
    times: &[f64],
    options: &CoverageOptions,
) -> Result<(CoverageReport, Vec<TimePoint>), CoverageError> {
    timing.check()?;
    let total = timing.total();
    let times: Vec<f64> = if times.is_empty() {
        (1..=20).map(|k| total * k as f64 / 20.0).collect()
    } else {
        times.to_vec()
    };
    if let Some(&bad) = times.iter().find(|&&x| !(x.is_finite() && x >= 0.0)) {
        return Err(CoverageError::InvalidOption {
            name: "time",
            value: bad.to_string(),
            valid: "times must be finite and >= 0".into(),
        });
    }
    // the rows' `s` is the arc length of the driven curve, the path's own
    // length that of the chords through its rows (shorter in turns by
    // about dpsi^2 / 24): the last time maps to the path's end
    let scale_s = path.length() / timing.s[timing.s.len() - 1].max(f64::MIN_POSITIVE);
    let lengths: Vec<f64> = times
        .iter()
        .map(|&x| (timing.length_at(x) * scale_s).min(path.length()))
        .collect();
    let scale = 2.0 * options.radius / domain.area();
    let o = CoverageOptions {
        taus: lengths.iter().map(|l| l * scale).collect(),
        ..options.clone()
    };
    let rep = coverage(path, domain, &o)?;
    let points = times
        .iter()
        .zip(&lengths)
        .zip(&rep.coverage)
        .map(|((&time, &length), c)| TimePoint {
            time,
            length,
            fraction: c.fraction,
        })
        .collect();
    Ok((rep, points))
}
