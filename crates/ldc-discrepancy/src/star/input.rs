//! Validated point sets for the star discrepancy (flat, row-major).
//!
//! Temporary private validation: replaced by the crate's shared input types
//! once they land (issue 5).

use super::StarError;

/// A validated point set: `n >= 1` points in `[0, 1]^d`, `d >= 1`, row-major.
#[derive(Clone, Debug)]
pub(crate) struct Pts {
    pub n: usize,
    pub d: usize,
    pub x: Vec<f64>,
}

impl Pts {
    /// Validate rows of equal length with coordinates in `[0, 1]`.
    pub fn from_rows<P: AsRef<[f64]>>(points: &[P]) -> Result<Self, StarError> {
        let n = points.len();
        if n == 0 {
            return Err(StarError::Empty);
        }
        let d = points[0].as_ref().len();
        if d == 0 {
            return Err(StarError::ZeroDimension);
        }
        if n > u32::MAX as usize {
            return Err(StarError::TooManyPoints { n });
        }
        let mut x = Vec::with_capacity(n * d);
        for (i, p) in points.iter().enumerate() {
            let p = p.as_ref();
            if p.len() != d {
                return Err(StarError::Ragged {
                    index: i,
                    len: p.len(),
                    expected: d,
                });
            }
            for (k, &v) in p.iter().enumerate() {
                if !(0.0..=1.0).contains(&v) {
                    return Err(StarError::OutsideUnitCube {
                        index: i,
                        axis: k,
                        value: v,
                    });
                }
                x.push(v);
            }
        }
        Ok(Pts { n, d, x })
    }

    /// Coordinate `k` of point `i`.
    #[inline]
    pub fn c(&self, i: usize, k: usize) -> f64 {
        self.x[i * self.d + k]
    }

    /// Point `i`.
    #[inline]
    pub fn row(&self, i: usize) -> &[f64] {
        &self.x[i * self.d..(i + 1) * self.d]
    }
}

/// Volume of the anchored box with upper corner `r`, multiplied left to right
/// (every routine in this module uses this order, so equal boxes give
/// bitwise-equal volumes).
#[inline]
pub(crate) fn volume(r: &[f64]) -> f64 {
    r.iter().fold(1.0, |v, &c| v * c)
}

/// Number of points in the open box `[0, r)` and in the closed box `[0, r]`.
pub(crate) fn counts(p: &Pts, r: &[f64]) -> (usize, usize) {
    let mut open = 0;
    let mut closed = 0;
    for i in 0..p.n {
        let row = p.row(i);
        let mut lt = true;
        let mut le = true;
        for (&x, &c) in row.iter().zip(r) {
            lt &= x < c;
            le &= x <= c;
        }
        open += usize::from(lt);
        closed += usize::from(le);
    }
    (open, closed)
}
