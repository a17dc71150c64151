//! The generalised Hilbert curve ("gilbert": J. Červený, 2018, the
//! recursive up-right-down split of a rectangle that avoids odd halves):
//! a Hilbert-type order of the cells of any `w x h` grid, each cell next to
//! the previous one, except for at most one diagonal step when the larger
//! side is odd and the smaller even (no path can then join the two lower
//! corners with unit steps). For `2^k x 2^k` grids it is Hilbert's curve.

/// The cells `(i, j)` of a `w x h` grid in gilbert order, from `(0, 0)`.
pub(crate) fn gilbert(w: usize, h: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::with_capacity(w * h);
    let (w, h) = (w as i64, h as i64);
    if w >= h {
        generate(&mut out, (0, 0), (w, 0), (0, h));
    } else {
        generate(&mut out, (0, 0), (0, h), (w, 0));
    }
    out
}

/// Fill the parallelogram at `p` with major axis `a` and minor axis `b`.
fn generate(out: &mut Vec<(usize, usize)>, p: (i64, i64), a: (i64, i64), b: (i64, i64)) {
    let (x, y) = p;
    let (ax, ay) = a;
    let (bx, by) = b;
    let w = (ax + ay).abs();
    let h = (bx + by).abs();
    let (dax, day) = (ax.signum(), ay.signum());
    let (dbx, dby) = (bx.signum(), by.signum());
    if h == 1 {
        for i in 0..w {
            out.push(((x + i * dax) as usize, (y + i * day) as usize));
        }
        return;
    }
    if w == 1 {
        for i in 0..h {
            out.push(((x + i * dbx) as usize, (y + i * dby) as usize));
        }
        return;
    }
    // floor division, as the construction is written
    let (mut ax2, mut ay2) = (ax.div_euclid(2), ay.div_euclid(2));
    let (mut bx2, mut by2) = (bx.div_euclid(2), by.div_euclid(2));
    let w2 = (ax2 + ay2).abs();
    let h2 = (bx2 + by2).abs();
    if 2 * w > 3 * h {
        if w2 % 2 != 0 && w > 2 {
            // prefer even steps
            (ax2, ay2) = (ax2 + dax, ay2 + day);
        }
        // long case: split in two parts only
        generate(out, (x, y), (ax2, ay2), (bx, by));
        generate(out, (x + ax2, y + ay2), (ax - ax2, ay - ay2), (bx, by));
    } else {
        if h2 % 2 != 0 && h > 2 {
            (bx2, by2) = (bx2 + dbx, by2 + dby);
        }
        // standard case: one step up, one long horizontal, one step down
        generate(out, (x, y), (bx2, by2), (ax2, ay2));
        generate(out, (x + bx2, y + by2), (ax, ay), (bx - bx2, by - by2));
        generate(
            out,
            (x + (ax - dax) + (bx2 - dbx), y + (ay - day) + (by2 - dby)),
            (-bx2, -by2),
            (-(ax - ax2), -(ay - ay2)),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn visits_every_cell_once_with_unit_steps() {
        for (w, h) in [
            (1, 1),
            (1, 5),
            (2, 2),
            (3, 3),
            (4, 4),
            (5, 3),
            (7, 2),
            (8, 8),
            (13, 9),
            (10, 17),
            (15, 12),
            (16, 16),
            (31, 29),
        ] {
            let order = gilbert(w, h);
            assert_eq!(order.len(), w * h, "{w}x{h}");
            let mut seen = vec![false; w * h];
            for &(i, j) in &order {
                assert!(i < w && j < h && !seen[j * w + i], "{w}x{h}: ({i},{j})");
                seen[j * w + i] = true;
            }
            assert_eq!(order[0], (0, 0));
            let mut diagonal = 0;
            for s in order.windows(2) {
                let (dx, dy) = (s[1].0.abs_diff(s[0].0), s[1].1.abs_diff(s[0].1));
                assert!(dx <= 1 && dy <= 1 && dx + dy >= 1, "{w}x{h}: {s:?}");
                diagonal += usize::from(dx + dy == 2);
            }
            // one diagonal step when the larger side is odd and the smaller even
            let (big, small) = (w.max(h), w.min(h));
            let forced = big % 2 == 1 && small % 2 == 0;
            assert!(diagonal <= usize::from(forced), "{w}x{h}: {diagonal}");
            if (w, h) == (15, 12) {
                assert_eq!(diagonal, 1);
            }
        }
        // 2^k x 2^k: Hilbert's curve, ending at the other bottom corner
        let h = gilbert(8, 8);
        assert_eq!(h[63], (7, 0));
    }
}
