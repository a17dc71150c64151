//! The scalar trait: nalgebra's `RealField` plus two conversions.

use nalgebra::RealField;

/// A real scalar usable by every solver of this crate (`f64`, `f32`).
///
/// It is nalgebra's [`RealField`] (so `SVector<T, N>` arithmetic works) plus
/// `Copy` and conversions to and from `f64` used for method coefficients
/// and error reports.
pub trait Real: RealField + Copy + Send + Sync {
    /// Converts an `f64` constant (a method coefficient, a tolerance).
    fn c(x: f64) -> Self;
    /// Converts to `f64` (for error reports and statistics).
    fn to_f64(self) -> f64;
}

impl Real for f64 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
}

impl Real for f32 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
}
