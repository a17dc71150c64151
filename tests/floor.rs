//! Checks of paths on floor plans that use nothing of the floor crate's
//! algorithms, only the occupancy of the cells: plain clipping of each
//! segment against each cell's square, sampling along the path, and a
//! raster of free space against the distance to the path. The command-line
//! tests and `cargo xtask verify` check the billiard, the cell shares and
//! the boustrophedon against them (docs/MATH.md section 9).

use ldcurves::floor::FloorMap;
use ldcurves::segment_box_length;

/// Distance under which a point counts as on a grid line.
const ON_LINE: f64 = 1e-9;

/// The cells (in cell units) whose closure holds the coordinate `v`.
fn around(v: f64) -> [i64; 2] {
    let r = v.round();
    if (v - r).abs() <= ON_LINE {
        [r as i64 - 1, r as i64]
    } else {
        [v.floor() as i64; 2]
    }
}

/// Whether the map point `p` is in the closed free region.
pub fn in_free(map: &FloorMap, p: [f64; 2]) -> bool {
    let u = map.to_cell_units(p);
    let (ci, cj) = (around(u[0]), around(u[1]));
    ci.iter().any(|&i| cj.iter().any(|&j| map.is_free_at(i, j)))
}

/// The length of the path inside each cell (`j * nx + i`, map units), by
/// clipping every segment to the closed square of every cell its bounding
/// box meets. A piece lying on a grid line counts in the cells on both
/// sides (paths used with this have none).
pub fn clipped_cell_lengths(map: &FloorMap, path: &[[f64; 2]]) -> Vec<f64> {
    let (nx, ny) = map.size();
    let h = map.cell();
    let mut out = vec![0.0; nx * ny];
    for w in path.windows(2) {
        let (a, b) = (map.to_cell_units(w[0]), map.to_cell_units(w[1]));
        let lo = |k: usize| (a[k].min(b[k]).floor() as i64 - 1).max(0) as usize;
        let hi = |k: usize, n: usize| ((a[k].max(b[k]).ceil() as i64 + 1).max(0) as usize).min(n);
        for j in lo(1)..hi(1, ny) {
            for i in lo(0)..hi(0, nx) {
                let l = segment_box_length(
                    &a,
                    &b,
                    &[i as f64, j as f64],
                    &[i as f64 + 1.0, j as f64 + 1.0],
                );
                out[j * nx + i] += l * h;
            }
        }
    }
    out
}

/// The points of the path, taken every `step` of arc length along each
/// segment and at every vertex, that are outside the closed free region.
pub fn points_outside(map: &FloorMap, path: &[[f64; 2]], step: f64) -> Vec<[f64; 2]> {
    let mut bad = Vec::new();
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = (len / step).ceil().max(1.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            if !in_free(map, p) {
                bad.push(p);
            }
        }
    }
    bad
}

fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l2 = d[0] * d[0] + d[1] * d[1];
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
}

/// The points of a raster of free space, `1/k` of a cell apart (cell edges
/// and corners included), farther than `radius` (map units) from the path.
pub fn uncovered(map: &FloorMap, path: &[[f64; 2]], radius: f64, k: usize) -> Vec<[f64; 2]> {
    let (nx, ny) = map.size();
    let (w, hgt) = (nx * k + 1, ny * k + 1);
    let point = |x: usize, y: usize| map.grid_point(x as f64 / k as f64, y as f64 / k as f64);
    let mut covered = vec![false; w * hgt];
    let reach = radius / map.cell() * k as f64;
    for s in path.windows(2) {
        let (a, b) = (map.to_cell_units(s[0]), map.to_cell_units(s[1]));
        let range = |c: usize, n: usize| {
            let lo = (a[c].min(b[c]) * k as f64 - reach).floor().max(0.0) as usize;
            let hi = ((a[c].max(b[c]) * k as f64 + reach).ceil().max(0.0) as usize).min(n - 1);
            lo..=hi
        };
        for y in range(1, hgt) {
            for x in range(0, w) {
                let c = &mut covered[y * w + x];
                if !*c && distance_to_segment(point(x, y), s[0], s[1]) <= radius * (1.0 + 1e-12) {
                    *c = true;
                }
            }
        }
    }
    let mut out = Vec::new();
    for y in 0..hgt {
        for x in 0..w {
            let p = point(x, y);
            if !covered[y * w + x] && in_free(map, p) {
                out.push(p);
            }
        }
    }
    out
}
