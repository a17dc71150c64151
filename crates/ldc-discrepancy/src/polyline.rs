//! Polylines in the unit cube: the curves of the paper's eq. 8.

use crate::points::check_coordinate;
use crate::{DiscrepancyError, PointSet};

/// A set of straight segments in `[0,1]^d` (not necessarily joined: a
/// wrapping curve jumps between opposite faces). Zero-length segments are
/// dropped. Validated on construction (finite, inside the cube).
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    d: usize,
    /// Start points, row-major.
    a: Vec<f64>,
    /// End points, row-major.
    b: Vec<f64>,
    len: Vec<f64>,
    total: f64,
}

impl Polyline {
    /// An empty polyline in dimension `d`; add segments with [`Polyline::push`].
    pub fn new(d: usize) -> Result<Self, DiscrepancyError> {
        if d == 0 {
            return Err(DiscrepancyError::ZeroDimension);
        }
        Ok(Polyline {
            d,
            a: vec![],
            b: vec![],
            len: vec![],
            total: 0.0,
        })
    }

    /// Append the segment `a -> b`. `index` is reported in errors (the
    /// vertex number of `a` for the caller's bookkeeping).
    pub fn push(&mut self, a: &[f64], b: &[f64], index: usize) -> Result<(), DiscrepancyError> {
        for (p, x) in [(index, a), (index + 1, b)] {
            if x.len() != self.d {
                return Err(DiscrepancyError::DimensionMismatch {
                    point: p,
                    expected: self.d,
                    found: x.len(),
                });
            }
            for (k, &v) in x.iter().enumerate() {
                check_coordinate(v, p, k)?;
            }
        }
        let l = a
            .iter()
            .zip(b)
            .map(|(x, y)| (y - x) * (y - x))
            .sum::<f64>()
            .sqrt();
        if l > 0.0 {
            self.a.extend_from_slice(a);
            self.b.extend_from_slice(b);
            self.len.push(l);
            self.total += l;
        }
        Ok(())
    }

    /// The polyline of a curve's rows (row-major, `d` per row) in the
    /// curve-CSV contract ([`ldc_core::curve_jumps`]): consecutive rows
    /// joined by a segment, a repeated `s` a jump left open; without `s`
    /// every consecutive pair is joined. At least one segment of positive
    /// length.
    ///
    /// ```
    /// use ldc_discrepancy::Polyline;
    /// let rows = [0.0, 0.5, 0.5, 0.5, 0.0, 0.2, 0.0, 0.7];
    /// // a jump between the second and third rows: two segments of length 0.5
    /// let c = Polyline::from_rows(Some(&[0.0, 0.5, 0.5, 1.0]), &rows, 2).unwrap();
    /// assert_eq!(c.segments(), 2);
    /// assert!((c.length() - 1.0).abs() < 1e-15);
    /// ```
    pub fn from_rows(s: Option<&[f64]>, data: &[f64], d: usize) -> Result<Self, DiscrepancyError> {
        let mut p = Polyline::new(d)?;
        if !data.len().is_multiple_of(d) {
            return Err(DiscrepancyError::RaggedBuffer { len: data.len(), d });
        }
        let n = data.len() / d;
        let jumps = match s {
            Some(s) if s.len() != n => {
                return Err(DiscrepancyError::RowsMismatch {
                    s: s.len(),
                    rows: n,
                });
            }
            Some(s) => ldc_core::curve_jumps(s)?,
            None => Vec::new(),
        };
        let mut next_jump = jumps.iter().peekable();
        for i in 1..n {
            if next_jump.next_if_eq(&&i).is_some() {
                continue;
            }
            p.push(&data[(i - 1) * d..i * d], &data[i * d..(i + 1) * d], i - 1)?;
        }
        p.check_nonempty()?;
        Ok(p)
    }

    /// The polyline through the points in order (every consecutive pair joined).
    ///
    /// ```
    /// use ldc_discrepancy::{Polyline, PointSet};
    /// let v = PointSet::new(vec![0.0, 0.0, 1.0, 1.0], 2).unwrap();
    /// let c = Polyline::from_vertices(&v).unwrap();
    /// assert!((c.length() - 2f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn from_vertices(v: &PointSet) -> Result<Self, DiscrepancyError> {
        let mut p = Polyline::new(v.d())?;
        for i in 1..v.n() {
            p.push(v.point(i - 1), v.point(i), i - 1)?;
        }
        p.check_nonempty()?;
        Ok(p)
    }

    /// Error unless the polyline has positive length.
    pub fn check_nonempty(&self) -> Result<(), DiscrepancyError> {
        if self.len.is_empty() {
            return Err(DiscrepancyError::ZeroLength);
        }
        Ok(())
    }

    /// Dimension.
    pub fn d(&self) -> usize {
        self.d
    }

    /// Number of (positive-length) segments.
    pub fn segments(&self) -> usize {
        self.len.len()
    }

    /// Start of segment `i`.
    pub fn start(&self, i: usize) -> &[f64] {
        &self.a[i * self.d..(i + 1) * self.d]
    }

    /// End of segment `i`.
    pub fn end(&self, i: usize) -> &[f64] {
        &self.b[i * self.d..(i + 1) * self.d]
    }

    /// Length of segment `i`.
    pub fn segment_length(&self, i: usize) -> f64 {
        self.len[i]
    }

    /// Total length `L`.
    pub fn length(&self) -> f64 {
        self.total
    }

    /// The same polyline with two axes exchanged.
    pub fn swap_axes(&self, i: usize, j: usize) -> Polyline {
        let mut p = self.clone();
        for v in [&mut p.a, &mut p.b] {
            for row in v.chunks_exact_mut(self.d) {
                row.swap(i, j);
            }
        }
        p
    }
}
