//! Geometry shared by the curve and discrepancy crates.

/// Length of the part of the segment `a -> b` inside the closed box
/// `[lo, hi]` (Liang-Barsky clipping), in any dimension.
///
/// Used for the length fraction `l(R) / L` of the paper's curve discrepancy
/// (eq. 8). Degenerate boxes (`lo_i > hi_i`) contain nothing. A segment lying
/// in a face of the box counts as inside (the box is closed).
pub fn segment_box_length(a: &[f64], b: &[f64], lo: &[f64], hi: &[f64]) -> f64 {
    let (t0, t1) = match clip_interval(a, b, lo, hi) {
        Some(t) => t,
        None => return 0.0,
    };
    let len: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (y - x) * (y - x))
        .sum::<f64>()
        .sqrt();
    (t1 - t0) * len
}

#[allow(clippy::float_cmp)] // an exactly axis-parallel segment is a different case
/// Parameter interval `[t0, t1] ⊂ [0, 1]` of the segment `a + t (b - a)` that
/// lies in the closed box `[lo, hi]`, or `None` when it misses the box.
pub fn clip_interval(a: &[f64], b: &[f64], lo: &[f64], hi: &[f64]) -> Option<(f64, f64)> {
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for i in 0..a.len() {
        if lo[i] > hi[i] {
            return None;
        }
        let d = b[i] - a[i];
        if d == 0.0 {
            if a[i] < lo[i] || a[i] > hi[i] {
                return None;
            }
            continue;
        }
        let (mut ta, mut tb) = ((lo[i] - a[i]) / d, (hi[i] - a[i]) / d);
        if ta > tb {
            std::mem::swap(&mut ta, &mut tb);
        }
        t0 = t0.max(ta);
        t1 = t1.min(tb);
        if t0 > t1 {
            return None;
        }
    }
    Some((t0, t1))
}

/// `phi_k`: the positive root of `x^(k+1) = x + 1` (Roberts' generalised golden
/// ratio; `phi_1 = 1.618...`, `phi_2 = 1.3247...`). `phi_0` is taken as 1
/// (the 1-D direction is `(1)`).
pub fn generalised_golden(k: usize) -> f64 {
    if k == 0 {
        return 1.0;
    }
    // Fixed point x = (1 + x)^(1/(k+1)) converges monotonically from 2; finish with Newton.
    let n = (k + 1) as i32;
    let mut x = 2.0f64;
    for _ in 0..60 {
        x = (1.0 + x).powf(1.0 / f64::from(n));
    }
    for _ in 0..3 {
        let f = x.powi(n) - x - 1.0;
        let df = f64::from(n) * x.powi(n - 1) - 1.0;
        x -= f / df;
    }
    x
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn diagonal_in_boxes() {
        let (a, b) = ([0.0, 0.0], [1.0, 1.0]);
        assert_relative_eq!(
            segment_box_length(&a, &b, &[0.0, 0.0], &[0.5, 0.5]),
            0.5 * 2f64.sqrt(),
            epsilon = 1e-15
        );
        assert_relative_eq!(
            segment_box_length(&a, &b, &[0.0, 0.0], &[0.5, 0.25]),
            0.25 * 2f64.sqrt(),
            epsilon = 1e-15
        );
        assert_eq!(segment_box_length(&a, &b, &[0.6, 0.0], &[1.0, 0.5]), 0.0);
    }

    #[test]
    fn axis_parallel_on_face_counts() {
        let l = segment_box_length(&[0.0, 0.5], &[1.0, 0.5], &[0.0, 0.0], &[0.3, 0.5]);
        assert_relative_eq!(l, 0.3, epsilon = 1e-15);
        assert_eq!(
            segment_box_length(&[0.0, 0.5], &[1.0, 0.5], &[0.0, 0.0], &[0.3, 0.4]),
            0.0
        );
    }
}
