//! Piecewise-constant target densities on a regular grid (docs/MATH.md
//! section 7.1: an information map for ergodic search), and reading them
//! from cell-centre rows (the `p1..pd,density` CSV of the command line).
//!
//! The marginals of a piecewise-constant density are piecewise constant
//! and its CDFs piecewise linear, so the transport of a grid is exact: it is
//! the degree-0 case of the transport tables.

use super::error::GridError;
use super::table::Tables;

/// Centres along an axis must match `(k + 1/2) / n` to this (and two
/// centres closer than this are the same).
pub const CENTRE_TOL: f64 = 1e-6;

/// A piecewise-constant density: one non-negative value per cell of a
/// regular grid of `shape[0] x shape[1] x ...` cells over `[0,1]^d`, stored
/// row-major (last axis fastest).
#[derive(Debug, Clone, PartialEq)]
pub struct DensityGrid {
    shape: Vec<usize>,
    values: Vec<f64>,
}

fn unflatten(shape: &[usize], mut flat: usize) -> Vec<usize> {
    let mut idx = vec![0; shape.len()];
    for i in (0..shape.len()).rev() {
        idx[i] = flat % shape[i];
        flat /= shape[i];
    }
    idx
}

fn centre_of(shape: &[usize], idx: &[usize]) -> Vec<f64> {
    idx.iter()
        .zip(shape)
        .map(|(&k, &n)| (k as f64 + 0.5) / n as f64)
        .collect()
}

impl DensityGrid {
    /// A grid from its shape and row-major values, validated: at least one
    /// axis, no zero cell count, one value per cell, every value finite and
    /// `>= 0`, not all zero.
    pub fn new(shape: Vec<usize>, values: Vec<f64>) -> Result<Self, GridError> {
        if shape.is_empty() || shape.contains(&0) {
            return Err(GridError::Shape { shape });
        }
        let expected = shape
            .iter()
            .try_fold(1usize, |a, &n| a.checked_mul(n))
            .ok_or_else(|| GridError::Shape {
                shape: shape.clone(),
            })?;
        if values.len() != expected {
            return Err(GridError::Count {
                shape,
                expected,
                got: values.len(),
            });
        }
        for (flat, &v) in values.iter().enumerate() {
            if !v.is_finite() {
                return Err(GridError::NonFinite {
                    cell: unflatten(&shape, flat),
                    value: v,
                });
            }
            if v < 0.0 {
                return Err(GridError::Negative {
                    cell: unflatten(&shape, flat),
                    value: v,
                });
            }
        }
        if values.iter().all(|&v| v == 0.0) {
            return Err(GridError::AllZero);
        }
        Ok(DensityGrid { shape, values })
    }

    /// A grid from rows of cell centres and values in any order: per axis
    /// the sorted distinct centres must be `(k + 1/2) / n_i`, `k = 0..n_i`
    /// (to [`CENTRE_TOL`]), and every cell of the inferred grid must appear
    /// exactly once.
    pub fn from_centres<P: AsRef<[f64]>>(centres: &[P], values: &[f64]) -> Result<Self, GridError> {
        let first = centres.first().ok_or(GridError::Empty)?;
        let d = first.as_ref().len();
        if d == 0 {
            return Err(GridError::RowLength {
                row: 0,
                got: 0,
                expected: 1,
            });
        }
        if values.len() != centres.len() {
            return Err(GridError::Count {
                shape: vec![],
                expected: centres.len(),
                got: values.len(),
            });
        }
        for (row, c) in centres.iter().enumerate() {
            let c = c.as_ref();
            if c.len() != d {
                return Err(GridError::RowLength {
                    row,
                    got: c.len(),
                    expected: d,
                });
            }
            for (axis, &value) in c.iter().enumerate() {
                if !(value.is_finite() && value > 0.0 && value < 1.0) {
                    return Err(GridError::Centre { row, axis, value });
                }
            }
        }
        let shape = (0..d)
            .map(|axis| axis_cells(centres.iter().map(|c| c.as_ref()[axis]), axis))
            .collect::<Result<Vec<usize>, GridError>>()?;
        let total: usize = shape.iter().product();
        let mut slot: Vec<Option<usize>> = vec![None; total];
        for (row, c) in centres.iter().enumerate() {
            let mut flat = 0;
            for (&x, &n) in c.as_ref().iter().zip(&shape) {
                let k = ((x * n as f64 - 0.5).round().max(0.0) as usize).min(n - 1);
                flat = flat * n + k;
            }
            if let Some(first) = slot[flat] {
                let cell = unflatten(&shape, flat);
                return Err(GridError::Duplicate {
                    centre: centre_of(&shape, &cell),
                    cell,
                    first,
                    second: row,
                });
            }
            slot[flat] = Some(row);
        }
        let mut vals = Vec::with_capacity(total);
        for (flat, s) in slot.iter().enumerate() {
            match s {
                Some(row) => vals.push(values[*row]),
                None => {
                    let cell = unflatten(&shape, flat);
                    return Err(GridError::Missing {
                        centre: centre_of(&shape, &cell),
                        cell,
                        shape,
                    });
                }
            }
        }
        DensityGrid::new(shape, vals)
    }

    /// Number of axes.
    pub fn dim(&self) -> usize {
        self.shape.len()
    }

    /// Cells per axis.
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }

    /// The values, row-major.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The value of the cell holding `u` (cells closed below; `u_i = 1` is
    /// in the last cell).
    pub fn value_at(&self, u: &[f64]) -> f64 {
        let mut flat = 0;
        for (&x, &n) in u.iter().zip(&self.shape) {
            let k = ((x * n as f64).floor().max(0.0) as usize).min(n - 1);
            flat = flat * n + k;
        }
        self.values[flat]
    }

    /// Degree-0 tables over `axes` (in transport order; every axis not
    /// listed has one cell), and the mass.
    pub(crate) fn tables(&self, axes: &[usize]) -> (Tables, f64) {
        let ns: Vec<usize> = axes.iter().map(|&a| self.shape[a]).collect();
        let cells: usize = ns.iter().product();
        let mut full = vec![0.0; cells];
        for (flat, f) in full.iter_mut().enumerate() {
            // Level multi-index to the grid's row-major index.
            let lidx = unflatten(&ns, flat);
            let mut idx = vec![0; self.shape.len()];
            for (&a, &k) in axes.iter().zip(&lidx) {
                idx[a] = k;
            }
            let g = idx
                .iter()
                .zip(&self.shape)
                .fold(0, |acc, (&k, &n)| acc * n + k);
            *f = self.values[g];
        }
        Tables::from_coefficients(0, axes, &ns, full)
    }
}

/// Cells along one axis from its centre coordinates: distinct values
/// (closer than [`CENTRE_TOL`] are one) must be `(k + 1/2) / n`.
fn axis_cells(xs: impl Iterator<Item = f64>, axis: usize) -> Result<usize, GridError> {
    let mut v: Vec<f64> = xs.collect();
    v.sort_unstable_by(f64::total_cmp);
    let mut distinct: Vec<f64> = Vec::new();
    for x in v {
        match distinct.last() {
            Some(&last) if x - last < CENTRE_TOL => {}
            _ => distinct.push(x),
        }
    }
    let n = distinct.len();
    for (k, &value) in distinct.iter().enumerate() {
        let expected = (k as f64 + 0.5) / n as f64;
        if (value - expected).abs() > CENTRE_TOL {
            return Err(GridError::NotRegular {
                axis,
                n,
                value,
                expected,
                tol: CENTRE_TOL,
            });
        }
    }
    Ok(n)
}
