//! Straight runs that reflect at the walls of a rectangle (a billiard,
//! docs/MATH.md section 9): each wall flips the velocity component normal
//! to it; a corner flips both.

use super::builder::Builder;
use crate::domain::Rect;

/// Run from the builder's current point in the unit direction `v` for
/// arc length `len`, reflecting at the walls of `rect`; every wall hit is a
/// vertex. Returns the direction after the last reflection.
pub(crate) fn reflect_run(b: &mut Builder, rect: &Rect, mut v: [f64; 2], mut len: f64) -> [f64; 2] {
    let (lo, hi) = (rect.lo(), rect.hi());
    let mut p = b.at();
    // a run crosses at most len |v_i| / size_i + 1 walls per axis
    let size = rect.size();
    let bound = 4 + (len / size[0].min(size[1])).ceil() as usize * 2;
    for _ in 0..bound {
        if len <= 0.0 || b.full() {
            break;
        }
        let wall_time = |i: usize| -> f64 {
            if v[i] > 0.0 {
                (hi[i] - p[i]) / v[i]
            } else if v[i] < 0.0 {
                (lo[i] - p[i]) / v[i]
            } else {
                f64::INFINITY
            }
        };
        let (tx, ty) = (wall_time(0).max(0.0), wall_time(1).max(0.0));
        let t = tx.min(ty);
        if t >= len {
            let q = [
                (p[0] + len * v[0]).clamp(lo[0], hi[0]),
                (p[1] + len * v[1]).clamp(lo[1], hi[1]),
            ];
            b.line_to(q);
            break;
        }
        let mut q = [p[0] + t * v[0], p[1] + t * v[1]];
        for i in 0..2 {
            if [tx, ty][i] <= t {
                q[i] = if v[i] > 0.0 { hi[i] } else { lo[i] };
                v[i] = -v[i];
            }
            q[i] = q[i].clamp(lo[i], hi[i]);
        }
        b.line_to(q);
        len -= t;
        p = q;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn folds_like_the_triangle_wave() {
        // closed form: x = tri(x0 + t v) with tri(y) = 1 - |1 - (y mod 2)|
        let tri = |y: f64| 1.0 - (1.0 - y.rem_euclid(2.0)).abs();
        let v = [0.6, 0.8];
        let rect = Rect::unit();
        let mut b = Builder::new([0.3, 0.1], f64::INFINITY);
        let w = reflect_run(&mut b, &rect, v, 7.3);
        let p = b.finish().unwrap();
        let end = p.points()[p.rows() - 1];
        assert_relative_eq!(end[0], tri(0.3 + 7.3 * 0.6), epsilon = 1e-12);
        assert_relative_eq!(end[1], tri(0.1 + 7.3 * 0.8), epsilon = 1e-12);
        assert_relative_eq!(p.length(), 7.3, max_relative = 1e-13);
        // the final direction's signs follow the number of wall hits
        let hits = |x0: f64, d: f64| ((x0 + 7.3 * d) / 1.0).floor() as i64;
        assert_eq!(w[0] > 0.0, hits(0.3, 0.6) % 2 == 0);
        assert_eq!(w[1] > 0.0, hits(0.1, 0.8) % 2 == 0);
        // every vertex lies in the square
        assert!(p.points().iter().all(|&q| rect.contains(q)));
    }
}
