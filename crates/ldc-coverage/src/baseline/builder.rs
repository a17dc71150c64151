//! A path built vertex by vertex at unit speed, stopped at a given arc
//! length (the last segment cut there exactly).

use crate::error::BaselineError;
use crate::path::Path;
use ldc_core::sum::DdSum;

/// Rows of a path under construction.
pub(crate) struct Builder {
    s: Vec<f64>,
    pts: Vec<[f64; 2]>,
    acc: DdSum,
    limit: f64,
    full: bool,
}

impl Builder {
    /// A path starting at `start` that stops at arc length `limit`
    /// (`inf`: never).
    pub fn new(start: [f64; 2], limit: f64) -> Self {
        Builder {
            s: vec![0.0],
            pts: vec![start],
            acc: DdSum::new(),
            limit,
            full: false,
        }
    }

    /// The current point.
    pub fn at(&self) -> [f64; 2] {
        self.pts[self.pts.len() - 1]
    }

    /// Arc length so far.
    pub fn length(&self) -> f64 {
        self.acc.value().to_f64()
    }

    /// Arc length left before the limit.
    pub fn remaining(&self) -> f64 {
        self.limit - self.length()
    }

    /// Whether the limit is reached.
    pub fn full(&self) -> bool {
        self.full
    }

    /// Go straight to `p`; the segment is cut at the limit. Returns whether
    /// the path can go on. A limit closer than `1e-12` (relative) counts as
    /// reached, so that steps below the rounding of the coordinates cannot
    /// go on for ever.
    pub fn line_to(&mut self, p: [f64; 2]) -> bool {
        if self.full {
            return false;
        }
        let a = self.at();
        let s0 = self.length();
        let tol = if self.limit.is_finite() {
            1e-12 * self.limit.max(1.0)
        } else {
            0.0
        };
        let len = (p[0] - a[0]).hypot(p[1] - a[1]);
        if s0 + len >= self.limit - tol {
            self.full = true;
        }
        if len <= 0.0 {
            return !self.full;
        }
        let p = if self.full {
            let f = ((self.limit - s0) / len).clamp(0.0, 1.0);
            let cut = |i: usize| (a[i] + f * (p[i] - a[i])).clamp(a[i].min(p[i]), a[i].max(p[i]));
            [cut(0), cut(1)]
        } else {
            p
        };
        let len = (p[0] - a[0]).hypot(p[1] - a[1]);
        if len > 0.0 {
            self.acc.add(len);
            self.s.push(self.length());
            self.pts.push(p);
        }
        !self.full
    }

    /// The path (its rows are validated like any other).
    pub fn finish(self) -> Result<Path, BaselineError> {
        Ok(Path::from_rows(&self.s, &self.pts)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn stops_exactly_at_the_limit() {
        let mut b = Builder::new([0.0, 0.0], 1.5);
        assert!(b.line_to([1.0, 0.0]));
        assert!(b.line_to([1.0, 0.0])); // no length: nothing added
        assert!(!b.line_to([1.0, 1.0]));
        assert!(!b.line_to([0.0, 1.0]));
        let p = b.finish().unwrap();
        assert_eq!(p.rows(), 3);
        assert_relative_eq!(p.length(), 1.5, max_relative = 1e-15);
        assert_relative_eq!(p.points()[2][1], 0.5, max_relative = 1e-15);
    }
}
