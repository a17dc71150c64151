//! Distances to walls (docs/floorplans.md, "Inflation and rooms"): the
//! exact squared Euclidean distance transform of Felzenszwalb and
//! Huttenlocher (lower envelope of parabolas, one pass per axis, linear
//! time), and from it the *clearance* of every cell: the distance between
//! the closed cell and the nearest occupied closed cell (the outside of the
//! map is occupied).
//!
//! The clearance is a distance between squares, `sqrt(g(di)^2 + g(dj)^2)`
//! with `g(d) = max(0, |d| - 1)` for index offsets `di, dj`. Since
//! `g(d)^2 = min over e in {-1, 0, 1} of (d - e)^2`, it is the plain
//! distance transform of the occupied cells grown by one cell in the
//! 3 x 3 neighbourhood, which is what is computed.

/// Squared distance in cells, exact (an integer below `2^53`).
pub(crate) type Dist2 = f64;

const FAR: f64 = 1e30;

/// One axis of the transform, in place: `f[q] <- min_p (q - p)^2 + f[p]`.
fn edt_1d(f: &mut [f64], v: &mut Vec<usize>, z: &mut Vec<f64>, out: &mut Vec<f64>) {
    let n = f.len();
    v.clear();
    z.clear();
    out.clear();
    v.push(0);
    z.push(f64::NEG_INFINITY);
    for q in 1..n {
        loop {
            let p = v[v.len() - 1];
            let s = ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q - p) as f64);
            if s <= z[z.len() - 1] && v.len() > 1 {
                v.pop();
                z.pop();
            } else {
                v.push(q);
                z.push(s);
                break;
            }
        }
    }
    let mut k = 0;
    for q in 0..n {
        while k + 1 < v.len() && z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        let d = q as f64 - p as f64;
        out.push(d * d + f[p]);
    }
    f.copy_from_slice(out);
}

/// Squared distance transform of a grid `nx x ny` (row-major from the
/// bottom) to the cells where `site` is true; `FAR` (1e30) without sites.
pub(crate) fn edt(nx: usize, ny: usize, site: &[bool]) -> Vec<Dist2> {
    let mut g: Vec<f64> = site.iter().map(|&s| if s { 0.0 } else { FAR }).collect();
    let (mut v, mut z, mut out) = (Vec::new(), Vec::new(), Vec::new());
    let mut col = vec![0.0; ny];
    for i in 0..nx {
        for j in 0..ny {
            col[j] = g[j * nx + i];
        }
        edt_1d(&mut col, &mut v, &mut z, &mut out);
        for j in 0..ny {
            g[j * nx + i] = col[j].min(FAR);
        }
    }
    for row in g.chunks_exact_mut(nx) {
        edt_1d(row, &mut v, &mut z, &mut out);
    }
    for x in &mut g {
        *x = x.min(FAR);
    }
    g
}

/// The squared clearance of every cell of a mask (module docs): 0 for an
/// occupied cell and for a free cell touching a wall or the map's edge.
pub(crate) fn clearance2(nx: usize, ny: usize, free: &[bool]) -> Vec<Dist2> {
    // padded by one ring of occupied cells, grown by the 3 x 3 neighbourhood
    let (px, py) = (nx + 2, ny + 2);
    let occ =
        |i: usize, j: usize| i == 0 || j == 0 || i > nx || j > ny || !free[(j - 1) * nx + i - 1];
    let mut grown = vec![false; px * py];
    for j in 0..py {
        for i in 0..px {
            if occ(i, j) {
                for dj in j.saturating_sub(1)..(j + 2).min(py) {
                    for di in i.saturating_sub(1)..(i + 2).min(px) {
                        grown[dj * px + di] = true;
                    }
                }
            }
        }
    }
    let d = edt(px, py, &grown);
    let mut out = vec![0.0; nx * ny];
    for j in 0..ny {
        for i in 0..nx {
            out[j * nx + i] = if free[j * nx + i] {
                d[(j + 1) * px + i + 1]
            } else {
                0.0
            };
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: the distance between closed squares.
    fn brute(nx: usize, ny: usize, free: &[bool]) -> Vec<f64> {
        let g = |d: i64| (d.abs() - 1).max(0) as f64;
        let mut out = vec![0.0; nx * ny];
        for j in 0..ny as i64 {
            for i in 0..nx as i64 {
                if !free[j as usize * nx + i as usize] {
                    continue;
                }
                let mut best = f64::INFINITY;
                for oj in -1..=ny as i64 {
                    for oi in -1..=nx as i64 {
                        let inside = oi >= 0 && oj >= 0 && oi < nx as i64 && oj < ny as i64;
                        if inside && free[oj as usize * nx + oi as usize] {
                            continue;
                        }
                        best = best.min(g(i - oi).powi(2) + g(j - oj).powi(2));
                    }
                }
                out[j as usize * nx + i as usize] = best;
            }
        }
        out
    }

    #[test]
    fn clearance_is_the_distance_between_squares() {
        // a pseudo-random mask (a fixed LCG), several sizes
        let mut x: u64 = 12345;
        for (nx, ny) in [(1, 1), (7, 3), (13, 11), (20, 9)] {
            let free: Vec<bool> = (0..nx * ny)
                .map(|_| {
                    x = x
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    !(x >> 33).is_multiple_of(7)
                })
                .collect();
            assert_eq!(
                clearance2(nx, ny, &free),
                brute(nx, ny, &free),
                "{nx} x {ny}"
            );
        }
    }
}
