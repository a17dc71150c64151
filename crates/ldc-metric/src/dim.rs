//! The one step from a run-time dimension to a compile-time one.
//!
//! Metrics, directions and curves are typed by their dimension
//! (`Metric<D>`, `SVector<f64, D>`), while a specification (`cube:d=6`, a
//! robot description with six joints, a Python metric's topology) gives it
//! at run time. [`with_dim!`](crate::with_dim) is that step, written once:
//! a `match` over the supported dimensions that binds a `const` and
//! evaluates an expression with it. Its caps are the constants below; a
//! dimension above the cap (or 0) is a [`DimError`].

use thiserror::Error;

/// Largest dimension [`with_dim!`](crate::with_dim) dispatches: the cube's
/// `d` (`cube:d=D`, [`crate::MAX_CUBE_DIM`]), the fairness report, and every
/// time-fair curve (a built-in space of a run-time dimension, such as an arm
/// read from a robot description with 6 or 7 joints, goes through it).
pub const MAX_DIM: usize = 16;

/// Cap of the small dispatch `with_dim!(d, D <= 4 => ...)`: for code whose
/// every instance is expensive to compile (a metric written in Python).
pub const MAX_SMALL_DIM: usize = 4;

/// Cap of the arm dispatch `with_dim!(d, D <= 7 => ...)`: the movable
/// joints of an arm read from a robot description (`urdf:FILE`), the
/// tensor-train transport's limit (docs/MATH.md section 7.4).
pub const MAX_ARM_DIM: usize = 7;

/// A run-time dimension the dispatch does not cover.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[error("dimension {d} is not supported: 1 to {max}")]
pub struct DimError {
    /// The dimension asked for.
    pub d: usize,
    /// The cap of the dispatch ([`MAX_DIM`] or [`MAX_SMALL_DIM`]).
    pub max: usize,
}

/// `with_dim!(d, D => expr)`: evaluate `expr` with `const D: usize = d` for
/// a run-time `d` in `1..=MAX_DIM`, giving `Ok(expr)`, or
/// `Err(DimError)` otherwise. `with_dim!(d, D <= 4 => expr)` caps at
/// [`MAX_SMALL_DIM`](crate::dim::MAX_SMALL_DIM), `with_dim!(d, D <= 7 =>
/// expr)` at [`MAX_ARM_DIM`](crate::dim::MAX_ARM_DIM).
///
/// ```
/// use ldc_metric::{with_dim, Euclidean, Metric, Boundary};
/// fn volume<const D: usize>() -> f64 {
///     let cube = Euclidean::<D>::new([Boundary::Wrap; D]);
///     cube.volume_density(&nalgebra::SVector::from([0.5; D]))
/// }
/// assert_eq!(with_dim!(7, D => volume::<D>() * D as f64), Ok(7.0));
/// assert_eq!(with_dim!(5, D <= 4 => D), Err(ldc_metric::DimError { d: 5, max: 4 }));
/// assert!(with_dim!(0, D => D).is_err());
/// ```
#[macro_export]
macro_rules! with_dim {
    ($d:expr, $D:ident <= 4 => $body:expr) => {
        $crate::with_dim!(@arms $d, $D, $body, $crate::dim::MAX_SMALL_DIM, 1 2 3 4)
    };
    ($d:expr, $D:ident <= 7 => $body:expr) => {
        $crate::with_dim!(@arms $d, $D, $body, $crate::dim::MAX_ARM_DIM, 1 2 3 4 5 6 7)
    };
    ($d:expr, $D:ident => $body:expr) => {
        $crate::with_dim!(@arms $d, $D, $body, $crate::dim::MAX_DIM,
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
    };
    (@arms $d:expr, $D:ident, $body:expr, $max:expr, $($n:literal)*) => {
        match $d {
            $($n => {
                const $D: usize = $n;
                Ok($body)
            })*
            d => Err($crate::DimError { d, max: $max }),
        }
    };
}

#[cfg(test)]
mod tests {
    /// The arms cover exactly `1..=cap`, in order (each binds its own value).
    #[test]
    fn every_dimension_up_to_the_cap_and_none_beyond() {
        for d in 0..=super::MAX_DIM + 2 {
            let got = with_dim!(d, D => D);
            let want = (1..=super::MAX_DIM).contains(&d).then_some(d);
            assert_eq!(got.ok(), want, "d = {d}");
            let small = with_dim!(d, D <= 4 => D);
            let want = (1..=super::MAX_SMALL_DIM).contains(&d).then_some(d);
            assert_eq!(small.ok(), want, "small d = {d}");
        }
    }
}
