//! Unit-cube curves given as polylines in boxes: the exact length of a
//! polyline inside a box (eq. 8's `l(R)`) and the worst `|l(R)/L - vol(R)|`
//! over a family of boxes, the cube's case of [`ldc_fair::measure`] (flat
//! metric, so lengths are exact by clipping).
//!
//! These belong with the polylines of `ldc-discrepancy`; they live here
//! until that crate's polyline API settles.
//!
//! ```
//! use ldcurves::boxes::{length_in_box, worst_box_error};
//! use ldcurves::cube::{CubeCurve, Direction};
//! use ldcurves::fair::measure::Region;
//! use ldcurves::prelude::Par;
//! let c = CubeCurve::<2>::class_c(Direction::golden()).unwrap();
//! let segs: Vec<_> = c.polyline(500.0).unwrap().collect();
//! let half = Region::band(0, 0.0, 0.5).unwrap();
//! assert!((length_in_box(&segs, &half) / 500.0 - 0.5).abs() < 0.01);
//! assert!(worst_box_error(&segs, &[half, Region::whole()], Par::Seq) < 0.01);
//! ```

use ldc_core::geom::segment_box_length;
use ldc_core::Par;
use ldc_cube::Segment;
use ldc_fair::measure::Region;

/// Length of a polyline inside a box (eq. 8's `l(R)`), exact by clipping.
pub fn length_in_box<const D: usize>(segments: &[Segment<D>], b: &Region<D>) -> f64 {
    segments
        .iter()
        .map(|s| segment_box_length(s.a.as_slice(), s.b.as_slice(), b.lo(), b.hi()))
        .sum()
}

/// `max over boxes |l(R)/L - vol(R)|` for a polyline of total length `L`
/// (the curve discrepancy of eq. 8 restricted to the given boxes: a lower
/// bound of the extreme discrepancy); NaN for a polyline of zero length.
/// Parallel over boxes; the result does not depend on the thread count (a
/// max is order-independent).
pub fn worst_box_error<const D: usize>(
    segments: &[Segment<D>],
    boxes: &[Region<D>],
    par: Par,
) -> f64 {
    let total: f64 = segments.iter().map(Segment::length).sum();
    if total <= 0.0 {
        return f64::NAN;
    }
    let err = |b: &Region<D>| (length_in_box(segments, b) / total - b.lebesgue()).abs();
    let run = || {
        ldc_core::par::map_range(true, boxes.len(), |i| err(&boxes[i]))
            .into_iter()
            .fold(0.0, f64::max)
    };
    if par.is_parallel() {
        par.install(run)
            .unwrap_or_else(|_| boxes.iter().map(err).fold(0.0, f64::max))
    } else {
        boxes.iter().map(err).fold(0.0, f64::max)
    }
}

/// The polyline of a cube curve as the discrepancy crate's input (wrap-around
/// jumps stay jumps: segments are pushed one by one).
pub fn to_polyline<const D: usize>(
    segments: &[Segment<D>],
) -> Result<ldc_discrepancy::Polyline, ldc_discrepancy::DiscrepancyError> {
    let mut p = ldc_discrepancy::Polyline::new(D)?;
    for (k, s) in segments.iter().enumerate() {
        if s.length() > 0.0 {
            p.push(s.a.as_slice(), s.b.as_slice(), k)?;
        }
    }
    Ok(p)
}
