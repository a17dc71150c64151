//! Validated point sets in the unit cube `[0,1]^d`.

use crate::DiscrepancyError;
use std::borrow::Cow;

/// `n` points in `[0,1]^d`, stored row-major (point `i` is
/// `data[i*d..(i+1)*d]`), validated once on construction: non-empty, `d >= 1`,
/// every coordinate finite and in the closed cube `[0, 1]`.
///
/// The buffer is owned ([`PointSet::new`], a `PointSet<'static>`) or
/// borrowed from the caller ([`PointSet::borrowed`], e.g. a numpy array read
/// in place); validation reads it and never copies.
#[derive(Clone, Debug, PartialEq)]
pub struct PointSet<'a> {
    data: Cow<'a, [f64]>,
    n: usize,
    d: usize,
}

impl PointSet<'static> {
    /// Take ownership of a row-major buffer of `n * d` coordinates.
    ///
    /// ```
    /// use ldc_discrepancy::PointSet;
    /// let p = PointSet::new(vec![0.1, 0.2, 0.7, 0.9], 2).unwrap();
    /// assert_eq!((p.n(), p.d()), (2, 2));
    /// assert_eq!(p.point(1), &[0.7, 0.9]);
    /// assert!(PointSet::new(vec![0.1, 1.5], 2).is_err());
    /// ```
    pub fn new(data: Vec<f64>, d: usize) -> Result<Self, DiscrepancyError> {
        PointSet::from_cow(Cow::Owned(data), d)
    }

    /// Copy a row-major slice of `n * d` coordinates.
    pub fn from_slice(data: &[f64], d: usize) -> Result<Self, DiscrepancyError> {
        Self::new(data.to_vec(), d)
    }

    /// Build from rows (each row one point; all rows must have the same length).
    pub fn from_rows<R: AsRef<[f64]>>(rows: &[R]) -> Result<Self, DiscrepancyError> {
        let first = rows.first().ok_or(DiscrepancyError::Empty)?;
        let d = first.as_ref().len();
        if d == 0 {
            return Err(DiscrepancyError::ZeroDimension);
        }
        let mut data = Vec::with_capacity(rows.len() * d);
        for (point, r) in rows.iter().enumerate() {
            let r = r.as_ref();
            if r.len() != d {
                return Err(DiscrepancyError::DimensionMismatch {
                    point,
                    expected: d,
                    found: r.len(),
                });
            }
            data.extend_from_slice(r);
        }
        Self::new(data, d)
    }
}

impl<'a> PointSet<'a> {
    /// Borrow a row-major slice of `n * d` coordinates (validated, not
    /// copied).
    ///
    /// ```
    /// use ldc_discrepancy::PointSet;
    /// let buf = [0.1, 0.2, 0.7, 0.9];
    /// let p = PointSet::borrowed(&buf, 2).unwrap();
    /// assert_eq!(p.point(1), &[0.7, 0.9]);
    /// assert_eq!(p, PointSet::new(buf.to_vec(), 2).unwrap());
    /// ```
    pub fn borrowed(data: &'a [f64], d: usize) -> Result<Self, DiscrepancyError> {
        PointSet::from_cow(Cow::Borrowed(data), d)
    }

    /// An owned or borrowed buffer ([`PointSet::new`], [`PointSet::borrowed`]).
    pub fn from_cow(data: Cow<'a, [f64]>, d: usize) -> Result<Self, DiscrepancyError> {
        if d == 0 {
            return Err(DiscrepancyError::ZeroDimension);
        }
        if data.is_empty() {
            return Err(DiscrepancyError::Empty);
        }
        if !data.len().is_multiple_of(d) {
            return Err(DiscrepancyError::RaggedBuffer { len: data.len(), d });
        }
        for (k, &value) in data.iter().enumerate() {
            check_coordinate(value, k / d, k % d)?;
        }
        let n = data.len() / d;
        Ok(PointSet { data, n, d })
    }

    /// Number of points.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Dimension.
    pub fn d(&self) -> usize {
        self.d
    }

    /// Point `i` (panics if `i >= n`, like slice indexing).
    pub fn point(&self, i: usize) -> &[f64] {
        &self.data[i * self.d..(i + 1) * self.d]
    }

    /// The row-major buffer.
    pub fn data(&self) -> &[f64] {
        &self.data
    }

    /// Iterate over the points.
    pub fn iter(&self) -> std::slice::ChunksExact<'_, f64> {
        self.data.chunks_exact(self.d)
    }

    /// Coordinate `k` of every point, as a contiguous column.
    pub fn column(&self, k: usize) -> Vec<f64> {
        self.iter().map(|p| p[k]).collect()
    }

    /// The same points, borrowing this set's buffer.
    pub(crate) fn view(&self) -> PointSet<'_> {
        PointSet {
            data: Cow::Borrowed(&self.data),
            n: self.n,
            d: self.d,
        }
    }

    /// The row-major buffer, to reorder rows (a copy first if it was
    /// borrowed). Reordering keeps every row in the cube.
    pub(crate) fn rows_mut(&mut self) -> &mut [f64] {
        self.data.to_mut()
    }

    /// Give the buffer back (a copy if it was borrowed).
    pub fn into_data(self) -> Vec<f64> {
        self.data.into_owned()
    }

    /// The same points owning their buffer (a copy if it was borrowed), for
    /// work that outlives the borrow (another thread).
    pub fn into_owned(self) -> PointSet<'static> {
        PointSet {
            data: Cow::Owned(self.data.into_owned()),
            n: self.n,
            d: self.d,
        }
    }
}

/// Check one coordinate: finite and in `[0, 1]`.
pub(crate) fn check_coordinate(
    value: f64,
    point: usize,
    coord: usize,
) -> Result<(), DiscrepancyError> {
    if !value.is_finite() {
        return Err(DiscrepancyError::NonFinite {
            point,
            coord,
            value,
        });
    }
    if !(0.0..=1.0).contains(&value) {
        return Err(DiscrepancyError::OutsideCube {
            point,
            coord,
            value,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation() {
        assert!(matches!(
            PointSet::new(vec![], 2),
            Err(DiscrepancyError::Empty)
        ));
        assert!(matches!(
            PointSet::new(vec![0.1], 0),
            Err(DiscrepancyError::ZeroDimension)
        ));
        assert!(matches!(
            PointSet::new(vec![0.1, 0.2, 0.3], 2),
            Err(DiscrepancyError::RaggedBuffer { len: 3, d: 2 })
        ));
        assert!(matches!(
            PointSet::new(vec![0.1, 0.2, 0.3, f64::NAN], 2),
            Err(DiscrepancyError::NonFinite {
                point: 1,
                coord: 1,
                ..
            })
        ));
        assert!(matches!(
            PointSet::new(vec![0.1, -0.2], 2),
            Err(DiscrepancyError::OutsideCube {
                point: 0,
                coord: 1,
                ..
            })
        ));
        assert!(matches!(
            PointSet::from_rows(&[vec![0.1, 0.2], vec![0.3]]),
            Err(DiscrepancyError::DimensionMismatch {
                point: 1,
                expected: 2,
                found: 1
            })
        ));
        let p = PointSet::from_rows(&[[0.0, 1.0], [0.5, 0.25]]).unwrap();
        assert_eq!(p.column(1), vec![1.0, 0.25]);
        // a borrowed buffer is validated the same way
        assert!(matches!(
            PointSet::borrowed(&[0.1, 2.0], 2),
            Err(DiscrepancyError::OutsideCube {
                point: 0,
                coord: 1,
                ..
            })
        ));
        assert!(matches!(
            PointSet::borrowed(&[0.1, 0.2, 0.3], 2),
            Err(DiscrepancyError::RaggedBuffer { len: 3, d: 2 })
        ));
    }
}
