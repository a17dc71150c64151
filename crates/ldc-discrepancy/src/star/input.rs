//! Validated point sets for the star discrepancy (flat, row-major).

use crate::{DiscrepancyError, PointSet};

/// A validated point set: `n >= 1` points in `[0, 1]^d`, `d >= 1`, row-major.
#[derive(Clone, Debug)]
pub(crate) struct Pts {
    pub n: usize,
    pub d: usize,
    pub x: Vec<f64>,
}

impl Pts {
    /// The validated [`PointSet`] (copied), at most `u32::MAX` points.
    pub fn from_set(s: &PointSet) -> Result<Self, DiscrepancyError> {
        if s.n() > u32::MAX as usize {
            return Err(DiscrepancyError::InvalidParameter {
                name: "number of points",
                value: s.n().to_string(),
                valid: "at most 4294967295 points for the star discrepancy",
            });
        }
        Ok(Pts {
            n: s.n(),
            d: s.d(),
            x: s.data().to_vec(),
        })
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
