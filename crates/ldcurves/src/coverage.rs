//! Coverage measurements on curves: how well does the length of a curve in a
//! region track the region's volume? Used by `cargo xtask verify` and the
//! tests (one implementation for both).

use ldc_core::geom::segment_box_length;
use ldc_core::Par;
use ldc_cube::Segment;

/// A tiny deterministic generator (SplitMix64) for reproducible test boxes.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// Seeded generator.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// An axis-aligned box `[lo, hi]` in `[0,1]^D`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxD<const D: usize> {
    /// Lower corner.
    pub lo: [f64; D],
    /// Upper corner.
    pub hi: [f64; D],
}

impl<const D: usize> BoxD<D> {
    /// Volume.
    pub fn volume(&self) -> f64 {
        (0..D).map(|i| self.hi[i] - self.lo[i]).product()
    }
}

/// `n` random boxes, each corner pair drawn uniformly (any box, as in the
/// "extreme" discrepancy), reproducible from `seed`.
pub fn random_boxes<const D: usize>(n: usize, seed: u64) -> Vec<BoxD<D>> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let mut b = BoxD {
                lo: [0.0; D],
                hi: [0.0; D],
            };
            for i in 0..D {
                let (x, y) = (rng.next_f64(), rng.next_f64());
                b.lo[i] = x.min(y);
                b.hi[i] = x.max(y);
            }
            b
        })
        .collect()
}

/// Length of a polyline inside a box (eq. 8's `l(R)`), exact by clipping.
pub fn length_in_box<const D: usize>(segments: &[Segment<D>], b: &BoxD<D>) -> f64 {
    segments
        .iter()
        .map(|s| segment_box_length(s.a.as_slice(), s.b.as_slice(), &b.lo, &b.hi))
        .sum()
}

/// `max over boxes |l(R)/L - vol(R)|` for a polyline of total length `L`
/// (the curve discrepancy of eq. 8 restricted to the given boxes: a lower
/// bound of the extreme discrepancy). Parallel over boxes; the result does
/// not depend on the thread count (a max is order-independent).
pub fn worst_box_error<const D: usize>(
    segments: &[Segment<D>],
    boxes: &[BoxD<D>],
    par: Par,
) -> f64 {
    let total: f64 = segments.iter().map(Segment::length).sum();
    if total <= 0.0 {
        return f64::NAN;
    }
    let err = |b: &BoxD<D>| (length_in_box(segments, b) / total - b.volume()).abs();
    let run = || {
        use rayon::prelude::*;
        boxes.par_iter().map(err).reduce(|| 0.0, f64::max)
    };
    if par.is_parallel() {
        par.install(run)
            .unwrap_or_else(|_| boxes.iter().map(err).fold(0.0, f64::max))
    } else {
        boxes.iter().map(err).fold(0.0, f64::max)
    }
}

/// Eq. 15 measured: the average length that the lines of slope `tan phi`
/// through the unit square (a uniform family, entering through the bottom
/// edge with weight `sin phi` and the left edge with weight `cos phi`) have
/// in common with `[0,a] x [0,b]`, by the midpoint rule over `n` lines per
/// edge. The paper shows it equals `ab` exactly.
pub fn eq15_average_length(a: f64, b: f64, phi: f64, n: usize) -> f64 {
    let (c, s) = (phi.cos(), phi.sin());
    let lo = [0.0, 0.0];
    let hi = [a, b];
    let chord = |p: [f64; 2]| {
        // From p in direction (c, s) to the exit of the unit square.
        let tx = if c > 0.0 {
            (1.0 - p[0]) / c
        } else {
            f64::INFINITY
        };
        let ty = if s > 0.0 {
            (1.0 - p[1]) / s
        } else {
            f64::INFINITY
        };
        let t = tx.min(ty);
        let q = [p[0] + t * c, p[1] + t * s];
        segment_box_length(&p, &q, &lo, &hi)
    };
    let h = 1.0 / n as f64;
    let mut bottom = 0.0;
    let mut left = 0.0;
    for k in 0..n {
        let x = (k as f64 + 0.5) * h;
        bottom += chord([x, 0.0]);
        left += chord([0.0, x]);
    }
    (bottom * s + left * c) * h
}

/// The paper's closed forms (eqs. 11-13) for the case `b/a <= tan phi`,
/// `b < 1 - tan phi`: `I1 sin phi + (I2 + I3) cos phi` (eq. 15).
pub fn eq15_closed_form(a: f64, b: f64, phi: f64) -> f64 {
    let (c, s) = (phi.cos(), phi.sin());
    let i1 = a * b / s - b * b * c / (2.0 * s * s);
    let i2 = b * b / (2.0 * s);
    let i3 = 0.0;
    i1 * s + (i2 + i3) * c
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

pub use ldc_discrepancy::sequences::{halton, radical_inverse, sobol_2d};

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;

    #[test]
    fn eq15_measured_equals_area() {
        for &(a, b, phi) in &[
            (0.5, 0.2, 0.5f64),
            (0.3, 0.7, 1.1),
            (0.9, 0.9, 0.2),
            (0.2, 0.05, 0.4),
        ] {
            let m = eq15_average_length(a, b, phi, 20_000);
            assert!(
                (m - a * b).abs() < 1e-7,
                "a={a} b={b} phi={phi}: {m} vs {}",
                a * b
            );
        }
        // The paper's case: b/a <= tan phi and b < 1 - tan phi.
        let (a, b, phi) = (0.6f64, 0.2, 0.5f64);
        assert!(b / a <= phi.tan() && b < 1.0 - phi.tan());
        assert!((eq15_closed_form(a, b, phi) - a * b).abs() < 1e-15);
    }
}
