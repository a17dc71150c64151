//! The planned patterns for a sensor of radius `R` in a rectangle
//! (docs/coverage.md, section Baselines): boustrophedon and square spiral.
//! Both follow their plan to its natural end, or stop at the length limit
//! first.

use super::builder::Builder;
use crate::domain::Rect;
use std::f64::consts::SQRT_2;

/// Heights of the boustrophedon passes above the bottom wall: `R, 3R, ...`,
/// the last one moved down to `H - R` when `R + 2R(n - 1)` would pass it
/// (so the last pass is at most `R` from the top wall); one pass at `H / 2`
/// when `H <= 2R`.
pub(crate) fn pass_heights(h: f64, r: f64) -> Vec<f64> {
    if h <= 2.0 * r {
        return vec![0.5 * h];
    }
    let n = (h / (2.0 * r)).ceil() as usize;
    (0..n)
        .map(|i| (r + 2.0 * r * i as f64).min(h - r))
        .collect()
}

/// Boustrophedon: start at `(lo_x, lo_y + R)`, passes from wall to wall
/// along x, alternately rightwards and leftwards, joined by a step up along
/// the wall.
pub(crate) fn boustrophedon(b: &mut Builder, rect: &Rect, r: f64) {
    let (lo, hi) = (rect.lo(), rect.hi());
    for (i, y) in pass_heights(rect.size()[1], r).into_iter().enumerate() {
        let y = lo[1] + y;
        let (from, to) = if i % 2 == 0 {
            (lo[0], hi[0])
        } else {
            (hi[0], lo[0])
        };
        if !(b.line_to([from, y]) && b.line_to([to, y])) {
            return;
        }
    }
}

/// Square spiral inwards with spacing `d`: the outer ring `R / sqrt 2` from
/// the walls (so its corners come within `R` of the rectangle's corners),
/// then rings `d` further in, leg lengths `a, b, a, b - d, a - d, b - 2d,
/// a - 2d, ...` (`a = W - 2c`, `b = H - 2c`, `c = R / sqrt 2`) until a leg
/// would have no length. Starts `d` above the lower-left corner of the
/// outer ring (where the outer ring ends) and goes down to that corner
/// first, so that the wall beside the step between the outer two rings is
/// seen. With `d <= (1 + 1/sqrt 2) R` the corners of the inner rings are
/// covered too (docs/coverage.md, section Baselines).
pub(crate) fn spiral(b: &mut Builder, rect: &Rect, r: f64, d: f64) {
    let c = r / SQRT_2;
    let [w, h] = rect.size();
    let (a0, b0) = (w - 2.0 * c, h - 2.0 * c);
    if !b.line_to([rect.lo()[0] + c, rect.lo()[1] + c]) {
        return;
    }
    // directions right, up, left, down
    const DIRS: [[f64; 2]; 4] = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]];
    for n in 0usize.. {
        let len = match n {
            0 => a0,
            _ if n % 2 == 0 => a0 - ((n - 2) / 2) as f64 * d,
            _ => b0 - ((n - 1) / 2) as f64 * d,
        };
        if len <= 0.0 {
            return;
        }
        let p = b.at();
        let dir = DIRS[n % 4];
        let q = [p[0] + len * dir[0], p[1] + len * dir[1]];
        let (lo, hi) = (rect.lo(), rect.hi());
        if !b.line_to([q[0].clamp(lo[0], hi[0]), q[1].clamp(lo[1], hi[1])]) {
            return;
        }
    }
}

/// The start of [`spiral`] with spacing `d`.
pub(crate) fn spiral_start(rect: &Rect, r: f64, d: f64) -> [f64; 2] {
    let c = r / SQRT_2;
    let b0 = rect.size()[1] - 2.0 * c;
    [rect.lo()[0] + c, rect.lo()[1] + c + d.min(b0)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn passes_and_rings() {
        let p = pass_heights(1.0, 0.05);
        assert_eq!(p.len(), 10);
        assert_relative_eq!(p[9], 0.95, max_relative = 1e-14);
        // 1 / (2R) not whole: the last pass moves down to H - R
        let p = pass_heights(1.0, 0.07);
        assert_eq!(p.len(), 8);
        assert_relative_eq!(p[7], 0.93, max_relative = 1e-14);
        assert!(p[7] - p[6] <= 0.14 + 1e-12);
        assert_eq!(pass_heights(0.1, 0.2), vec![0.05]);
        // the spiral's legs: 2R apart, inside the square
        let rect = Rect::unit();
        let mut b = Builder::new(spiral_start(&rect, 0.1, 0.2), f64::INFINITY);
        spiral(&mut b, &rect, 0.1, 0.2);
        let path = b.finish().unwrap();
        let pts = path.points();
        assert!(pts.iter().all(|&q| rect.contains(q)));
        let c = 0.1 / SQRT_2;
        assert_relative_eq!(pts[0][1], c + 0.2, max_relative = 1e-14);
        assert_relative_eq!(pts[2][0], 1.0 - c, max_relative = 1e-14);
        // the outer ring ends where the path started
        assert_relative_eq!(pts[5][0], pts[0][0], max_relative = 1e-14);
        assert_relative_eq!(pts[5][1], pts[0][1], max_relative = 1e-14);
    }
}
