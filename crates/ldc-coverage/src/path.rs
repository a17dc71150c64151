//! Paths in the workspace's curve contract (docs/MATH.md section 1.2, the
//! `ldc curve --polyline` CSV): rows `s, x, y`; consecutive rows are joined
//! by a straight segment, except where `s` repeats, which marks a jump that
//! no segment joins (a wrapping curve leaving through one wall and entering
//! through the opposite one).
//!
//! The path moves at unit speed in the flat domain: the measures use the
//! Euclidean length of the segments, accumulated along the path (the `s`
//! column only decides where the jumps are; for the curves the workspace
//! writes, it is that same length).

use crate::domain::Domain;
use crate::error::PathError;
use ldc_core::sum::DdSum;
use ldc_core::{curve_jumps, ArcLengthError};

/// One straight piece of a path, with its place along it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Segment {
    /// Start.
    pub a: [f64; 2],
    /// End.
    pub b: [f64; 2],
    /// Unit direction (`(1, 0)` for a point).
    pub u: [f64; 2],
    /// Length (0 for an isolated point between two jumps).
    pub len: f64,
    /// Arc length at `a`.
    pub s0: f64,
    /// Whether it continues the previous positive-length segment without a
    /// jump in between (where a turn can happen).
    pub joined: bool,
    /// The row of `a`.
    pub row: usize,
}

impl Segment {
    /// The point at distance `t` from `a` (clamped to the segment, so that
    /// rounding never leaves the segment's bounding box).
    pub fn at(&self, t: f64) -> [f64; 2] {
        if self.len <= 0.0 {
            return self.a;
        }
        let f = (t / self.len).clamp(0.0, 1.0);
        let mut p = [0.0; 2];
        for (i, v) in p.iter_mut().enumerate() {
            let (lo, hi) = (self.a[i].min(self.b[i]), self.a[i].max(self.b[i]));
            *v = (self.a[i] + f * (self.b[i] - self.a[i])).clamp(lo, hi);
        }
        p
    }

    /// The same segment cut at distance `t <= len` from `a`.
    pub fn cut(&self, t: f64) -> Segment {
        let t = t.clamp(0.0, self.len);
        Segment {
            b: self.at(t),
            len: t,
            ..*self
        }
    }
}

/// A validated path: rows `(s, point)` with `s` non-decreasing.
///
/// ```
/// use ldc_coverage::Path;
/// // Two joined segments, a jump (s repeats), one more segment.
/// let p = Path::from_rows(
///     &[0.0, 0.5, 1.0, 1.0, 1.5],
///     &[[0.0, 0.5], [0.5, 0.5], [0.5, 1.0], [0.5, 0.0], [1.0, 0.0]],
/// ).unwrap();
/// assert!((p.length() - 1.5).abs() < 1e-15);
/// assert_eq!(p.rows(), 5);
/// // s must not decrease: the error names the row (0-based) and column 0.
/// let e = Path::from_rows(&[0.0, 1.0, 0.5], &[[0.0, 0.0], [1.0, 0.0], [1.0, 0.5]]);
/// assert!(e.unwrap_err().to_string().starts_with("row 2, column 0"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    s: Vec<f64>,
    points: Vec<[f64; 2]>,
    segs: Vec<Segment>,
    length: f64,
}

impl Path {
    /// The path through `points` with arc lengths `s` (one per point).
    ///
    /// Errors: fewer than two rows, different lengths, a non-finite value
    /// (with its row and column: 0 = s, 1 = x, 2 = y), a decreasing `s`, or
    /// zero total length.
    pub fn from_rows(s: &[f64], points: &[[f64; 2]]) -> Result<Self, PathError> {
        if s.len() != points.len() {
            return Err(PathError::LengthMismatch {
                s: s.len(),
                points: points.len(),
            });
        }
        if s.len() < 2 {
            return Err(PathError::TooFewRows { rows: s.len() });
        }
        // the curve-CSV contract, once (ldc_core::curve_jumps)
        let jumps = curve_jumps(s).map_err(|e| match e {
            ArcLengthError::NonFinite { row, value } => PathError::NonFinite {
                row,
                column: 0,
                value,
            },
            ArcLengthError::Decreasing {
                row,
                previous,
                value,
            } => PathError::Decreasing {
                row,
                previous,
                value,
            },
        })?;
        for (row, p) in points.iter().enumerate() {
            for (column, value) in [(1, p[0]), (2, p[1])] {
                if !value.is_finite() {
                    return Err(PathError::NonFinite { row, column, value });
                }
            }
        }
        let (segs, length) = build_segments(points, &jumps);
        if length <= 0.0 {
            return Err(PathError::ZeroLength);
        }
        Ok(Path {
            s: s.to_vec(),
            points: points.to_vec(),
            segs,
            length,
        })
    }

    /// The same from a row-major table of `d` coordinates per row (what a
    /// CSV reader holds); `d` must be 2.
    pub fn from_table(s: &[f64], coords: &[f64], d: usize) -> Result<Self, PathError> {
        if d != 2 || coords.len() != 2 * s.len() {
            return Err(PathError::Dimension {
                row: 0,
                found: if s.is_empty() {
                    d
                } else {
                    coords.len() / s.len().max(1)
                },
            });
        }
        let points: Vec<[f64; 2]> = coords.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
        Path::from_rows(s, &points)
    }

    /// Error unless every row and every segment lies in the closed domain.
    pub fn check_inside(&self, domain: &Domain) -> Result<(), PathError> {
        for (row, &p) in self.points.iter().enumerate() {
            if let Some(column) = domain.outside_column(p) {
                return Err(PathError::Outside {
                    row,
                    column,
                    x: p[0],
                    y: p[1],
                    domain: domain.to_string(),
                });
            }
        }
        if let Domain::Floor(_) = domain {
            for g in &self.segs {
                if !domain.contains_segment(g.a, g.b) {
                    return Err(PathError::SegmentOutside {
                        row: g.row,
                        a: g.a,
                        b: g.b,
                        domain: domain.to_string(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Total Euclidean length.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.s.len()
    }

    /// The `s` column as given.
    pub fn s(&self) -> &[f64] {
        &self.s
    }

    /// The points as given.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// The pieces of the path up to arc length `l` (the last one cut at
    /// `l`); `l >= length` gives every piece.
    pub(crate) fn prefix(&self, l: f64) -> Vec<Segment> {
        self.segs
            .iter()
            .take_while(|g| g.s0 <= l)
            .map(|g| {
                if g.s0 + g.len > l {
                    g.cut(l - g.s0)
                } else {
                    *g
                }
            })
            .collect()
    }
}

/// The pieces of the rows: positive-length segments, and a point for every
/// run of rows between jumps that has no length (a sensor that stands still
/// still covers its disc). Arc length is accumulated in double-double.
fn build_segments(points: &[[f64; 2]], jumps: &[usize]) -> (Vec<Segment>, f64) {
    let mut next_jump = jumps.iter().peekable();
    let mut segs = Vec::with_capacity(points.len());
    let mut acc = DdSum::new();
    let (mut joined, mut run_has_length, mut run_start) = (false, false, 0usize);
    let point = |row: usize, s0: f64| Segment {
        a: points[row],
        b: points[row],
        u: [1.0, 0.0],
        len: 0.0,
        s0,
        joined: false,
        row,
    };
    for i in 1..points.len() {
        if next_jump.next_if_eq(&&i).is_some() {
            // a jump
            if !run_has_length {
                segs.push(point(run_start, acc.value().to_f64()));
            }
            (joined, run_has_length, run_start) = (false, false, i);
            continue;
        }
        let (a, b) = (points[i - 1], points[i]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        if len > 0.0 {
            segs.push(Segment {
                a,
                b,
                u: [dx / len, dy / len],
                len,
                s0: acc.value().to_f64(),
                joined,
                row: i - 1,
            });
            acc.add(len);
            (joined, run_has_length) = (true, true);
        }
    }
    if !run_has_length {
        segs.push(point(run_start, acc.value().to_f64()));
    }
    (segs, acc.value().to_f64())
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // points copied from the rows must be the same bits
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn validation_names_row_and_column() {
        let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]];
        assert_eq!(
            Path::from_rows(&[0.0], &pts[..1]),
            Err(PathError::TooFewRows { rows: 1 })
        );
        assert!(matches!(
            Path::from_rows(&[0.0, 1.0], &pts),
            Err(PathError::LengthMismatch { .. })
        ));
        assert!(matches!(
            Path::from_rows(&[0.0, 1.0, f64::NAN], &pts),
            Err(PathError::NonFinite {
                row: 2,
                column: 0,
                ..
            })
        ));
        match Path::from_rows(
            &[0.0, 1.0, 2.0],
            &[[0.0, 0.0], [1.0, f64::INFINITY], [1.0, 1.0]],
        ) {
            Err(PathError::NonFinite {
                row: 1, column: 2, ..
            }) => {}
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            Path::from_rows(&[0.0, 0.0], &[[0.5, 0.5], [0.5, 0.5]]),
            Err(PathError::ZeroLength)
        ));
        let p = Path::from_rows(&[0.0, 1.0, 2.0], &pts).unwrap();
        assert!(p.check_inside(&Domain::UnitSquare).is_ok());
        let far = Path::from_rows(&[0.0, 1.0], &[[0.0, 0.0], [0.5, 1.5]]).unwrap();
        match far.check_inside(&Domain::UnitSquare) {
            Err(PathError::Outside {
                row: 1, column: 2, ..
            }) => {}
            other => panic!("{other:?}"),
        }
        assert!(Path::from_table(&[0.0, 1.0], &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0], 3).is_err());
        assert!(Path::from_table(&[0.0, 1.0], &[0.0, 0.0, 0.0, 1.0], 2).is_ok());
    }

    #[test]
    fn jumps_points_and_prefix() {
        // segment, jump to an isolated point, jump, segment
        let p = Path::from_rows(
            &[0.0, 1.0, 1.0, 1.0, 2.0],
            &[[0.0, 0.0], [1.0, 0.0], [0.5, 0.5], [0.0, 1.0], [1.0, 1.0]],
        )
        .unwrap();
        let segs = p.prefix(f64::INFINITY);
        assert_eq!(segs.len(), 3);
        assert_relative_eq!(segs[1].len, 0.0);
        assert_eq!(segs[1].a, [0.5, 0.5]);
        assert_relative_eq!(segs[1].s0, 1.0);
        assert!(!segs[2].joined);
        assert_relative_eq!(p.length(), 2.0);
        let half = p.prefix(1.5);
        assert_eq!(half.len(), 3);
        assert_relative_eq!(half[2].len, 0.5);
        assert_eq!(half[2].b, [0.5, 1.0]);
        assert_eq!(p.prefix(0.25).len(), 1);
    }
}
