//! The curve-CSV contract, once: a curve is a table of rows `s, p1..pd`
//! (arc length, then the point); `s` is finite and never decreases;
//! consecutive rows are joined by a segment, except where `s` repeats
//! (bitwise): that is a jump (a wrapping curve leaving one face and
//! re-entering at the opposite one), no segment joins the two rows.
//! `ldc curve --polyline` writes such tables; the discrepancy, coverage,
//! floor-plan and mission readers (CLI and Python) read them through
//! [`curve_jumps`].

use thiserror::Error;

/// Why a column of arc lengths breaks the contract (rows 0-based; the
/// message leaves the position to the front-end, which knows the file).
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum ArcLengthError {
    /// A NaN or infinite arc length.
    #[error("s = {value} is not finite (arc lengths must be finite and non-decreasing)")]
    NonFinite {
        /// The row.
        row: usize,
        /// The value.
        value: f64,
    },
    /// An arc length below the previous row's.
    #[error(
        "s = {value} is smaller than the previous row's {previous} (arc lengths must be finite and non-decreasing; a repeated s marks a jump)"
    )]
    Decreasing {
        /// The row.
        row: usize,
        /// The previous row's value.
        previous: f64,
        /// The value.
        value: f64,
    },
}

/// The rows `i >= 1` that start a new piece of the curve (`s[i]` equal to
/// `s[i - 1]`, a jump), after checking the contract (see the module docs).
///
/// ```
/// use ldc_core::curve_jumps;
/// assert_eq!(curve_jumps(&[0.0, 0.5, 0.5, 1.0]).unwrap(), vec![2]);
/// assert!(curve_jumps(&[0.0, 1.0, 0.5]).is_err());
/// ```
pub fn curve_jumps(s: &[f64]) -> Result<Vec<usize>, ArcLengthError> {
    let mut jumps = Vec::new();
    for (row, &value) in s.iter().enumerate() {
        if !value.is_finite() {
            return Err(ArcLengthError::NonFinite { row, value });
        }
        if row > 0 {
            let previous = s[row - 1];
            if value < previous {
                return Err(ArcLengthError::Decreasing {
                    row,
                    previous,
                    value,
                });
            }
            if value.to_bits() == previous.to_bits() {
                jumps.push(row);
            }
        }
    }
    Ok(jumps)
}
