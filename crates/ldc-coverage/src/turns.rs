//! Turns of a path (docs/MATH.md section 8): the heading changes where two
//! segments meet without a jump. The angle at a vertex is the absolute
//! heading change `|atan2(u x v, u . v)|` in `[0, pi]`; the total turning
//! angle adds every vertex's angle, the number of turns counts the vertices
//! whose angle exceeds a threshold (so that the rounding noise of points
//! sampled along a straight line, about `1e-14` rad, is not a turn).
//! A jump is not a turn and breaks the heading: the angle between the
//! segments before and after it is not counted.

use crate::path::Segment;

/// Default turn threshold: `1e-3` rad (0.057 degrees).
pub const DEFAULT_TURN_THRESHOLD: f64 = 1e-3;

/// `(number of turns above threshold, total turning angle)` of the pieces.
pub(crate) fn turns(segs: &[Segment], threshold: f64) -> (usize, f64) {
    let mut prev: Option<[f64; 2]> = None;
    let (mut count, mut total) = (0usize, 0.0f64);
    for g in segs.iter().filter(|g| g.len > 0.0) {
        if let (true, Some(u)) = (g.joined, prev) {
            let v = g.u;
            let angle = (u[0] * v[1] - u[1] * v[0])
                .atan2(u[0] * v[0] + u[1] * v[1])
                .abs();
            total += angle;
            if angle > threshold {
                count += 1;
            }
        }
        prev = Some(g.u);
    }
    (count, total)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Path;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    #[test]
    fn square_loop_zigzag_and_jump() {
        // a closed square: three left turns of 90 degrees
        let sq = Path::from_rows(
            &[0.0, 1.0, 2.0, 3.0, 4.0],
            &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]],
        )
        .unwrap();
        let (n, a) = turns(&sq.prefix(f64::INFINITY), 1e-3);
        assert_eq!(n, 3);
        assert_relative_eq!(a, 1.5 * PI, max_relative = 1e-15);
        // a reversal is a turn of pi; collinear points are not turns
        let back = Path::from_rows(
            &[0.0, 0.5, 1.0, 1.5],
            &[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [0.2, 0.0]],
        )
        .unwrap();
        let (n, a) = turns(&back.prefix(f64::INFINITY), 1e-3);
        assert_eq!(n, 1);
        assert_relative_eq!(a, PI, max_relative = 1e-15);
        // a jump between two perpendicular segments is not a turn
        let jump = Path::from_rows(
            &[0.0, 1.0, 1.0, 2.0],
            &[[0.0, 0.0], [1.0, 0.0], [0.5, 0.0], [0.5, 1.0]],
        )
        .unwrap();
        assert_eq!(turns(&jump.prefix(f64::INFINITY), 1e-3), (0, 0.0));
        // below the threshold: counted in the angle, not as a turn
        let tiny =
            Path::from_rows(&[0.0, 1.0, 2.0], &[[0.0, 0.0], [1.0, 0.0], [2.0, 1e-4]]).unwrap();
        let (n, a) = turns(&tiny.prefix(f64::INFINITY), 1e-3);
        assert_eq!(n, 0);
        assert_relative_eq!(a, 1e-4, max_relative = 1e-6);
    }
}
