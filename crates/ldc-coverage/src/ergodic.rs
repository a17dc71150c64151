//! The ergodic metric of the measured path (docs/MATH.md section 2.3), by
//! `ldc-discrepancy`'s exact per-segment integration, so that it is the very
//! number `ldc discrepancy --measure ergodic` gives for the same polyline.
//!
//! The metric lives on the unit square; a rectangle is mapped onto it by
//! `(x - lo) / (hi - lo)` per axis and the path's time average is taken by
//! arc length in those coordinates (the same as the physical arc length
//! when the rectangle is a square). A grid domain would need the
//! coefficients of the uniform target on its free cells, which the metric
//! does not take: there it is not reported.

use crate::domain::Domain;
use crate::error::CoverageError;
use crate::path::Segment;
use ldc_core::Par;
use ldc_discrepancy::{ergodic_polyline, ErgodicParams, Polyline};

/// `Phi^2 = sum_k Lambda_k (c_k - mu_k)^2` of the pieces with `modes` modes
/// per axis, or `None` on a grid domain.
pub(crate) fn ergodic(
    segs: &[Segment],
    domain: &Domain,
    modes: usize,
    par: Par,
) -> Result<Option<f64>, CoverageError> {
    let Some(rect) = domain.as_rect() else {
        return Ok(None);
    };
    let (lo, [w, h]) = (rect.lo(), rect.size());
    let norm = |p: [f64; 2]| {
        [
            ((p[0] - lo[0]) / w).clamp(0.0, 1.0),
            ((p[1] - lo[1]) / h).clamp(0.0, 1.0),
        ]
    };
    let mut poly = Polyline::new(2)?;
    for g in segs.iter().filter(|g| g.len > 0.0) {
        poly.push(&norm(g.a), &norm(g.b), g.row)?;
    }
    if poly.segments() == 0 {
        return Ok(None);
    }
    Ok(Some(ergodic_polyline(&poly, ErgodicParams { modes }, par)?))
}
