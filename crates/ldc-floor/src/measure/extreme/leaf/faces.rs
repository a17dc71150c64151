//! The opposite-corner 2D faces of a 4D cell (module docs of `leaf`): two
//! corners each sliding on a segment, `p(u, v) = p0 + u g1 + v g2` with `u`,
//! `v` in `[0, 1]` the positions along the two chords.

use super::{Leaf, CORNERS};
use crate::measure::model::Hinge;

type Poly = Vec<[f64; 2]>;

/// Split convex polygons by the line `l[0] + l[1] u + l[2] v = 0`.
fn split(polys: Vec<Poly>, l: [f64; 3]) -> Vec<Poly> {
    let val = |p: &[f64; 2]| l[0] + l[1] * p[0] + l[2] * p[1];
    let mut out = Vec::with_capacity(polys.len() + 1);
    for poly in polys {
        let vals: Vec<f64> = poly.iter().map(val).collect();
        if vals.iter().all(|&v| v >= 0.0) || vals.iter().all(|&v| v <= 0.0) {
            out.push(poly);
            continue;
        }
        let (mut pos, mut neg) = (Vec::new(), Vec::new());
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let (va, vb) = (vals[k], vals[(k + 1) % poly.len()]);
            if va >= 0.0 {
                pos.push(a);
            }
            if va <= 0.0 {
                neg.push(a);
            }
            if (va > 0.0 && vb < 0.0) || (va < 0.0 && vb > 0.0) {
                let t = va / (va - vb);
                let c = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                pos.push(c);
                neg.push(c);
            }
        }
        for p in [pos, neg] {
            if p.len() >= 3 {
                out.push(p);
            }
        }
    }
    out
}

impl Leaf<'_> {
    /// Critical points on every opposite-corner face.
    pub(super) fn faces(&self, see: &mut impl FnMut([f64; 4], f64)) {
        for (ka, kb) in [(0, 3), (1, 2)] {
            for ha in &self.models[ka].hinges {
                for hb in &self.models[kb].hinges {
                    self.face((ka, ha), (kb, hb), see);
                }
            }
        }
    }

    fn face(&self, a: (usize, &Hinge), b: (usize, &Hinge), see: &mut impl FnMut([f64; 4], f64)) {
        let (mut p0, mut g1, mut g2) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        for ((k, h), g) in [(a, &mut g1), (b, &mut g2)] {
            let (xi, yi, _) = CORNERS[k];
            let [c0, c1] = h.chord;
            p0[xi] = c0[0];
            p0[yi] = c0[1];
            g[xi] = c1[0] - c0[0];
            g[yi] = c1[1] - c0[1];
        }
        let at =
            |u: f64, v: f64| -> [f64; 4] { std::array::from_fn(|i| p0[i] + u * g1[i] + v * g2[i]) };
        // Hessian of F in (u, v)
        let mut h = [[0.0f64; 2]; 2];
        for (&(xi, yi, s), m) in CORNERS.iter().zip(self.models) {
            let c = s * m.ab();
            let (gx, gy) = ([g1[xi], g2[xi]], [g1[yi], g2[yi]]);
            for i in 0..2 {
                for j in 0..2 {
                    h[i][j] += c * (gx[i] * gy[j] + gy[i] * gx[j]);
                }
            }
        }
        let det = h[0][0] * h[1][1] - h[0][1] * h[1][0];
        if det.is_nan() || det <= 1e-300 {
            return; // indefinite or degenerate: no interior extremum
        }
        // the other kinks, as lines in (u, v), where they cross the square
        let mut pieces: Vec<Poly> = vec![vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]];
        for (c, (&(xi, yi, _), m)) in CORNERS.iter().zip(self.models).enumerate() {
            for hk in &m.hinges {
                if (c == a.0 && std::ptr::eq(hk, a.1)) || (c == b.0 && std::ptr::eq(hk, b.1)) {
                    continue;
                }
                let k = hk.kink();
                let l = [
                    k.at(p0[xi], p0[yi]),
                    k.ca * g1[xi] + k.cb * g1[yi],
                    k.ca * g2[xi] + k.cb * g2[yi],
                ];
                pieces = split(pieces, l);
            }
        }
        for poly in &pieces {
            let n = poly.len() as f64;
            let w = [
                poly.iter().map(|p| p[0]).sum::<f64>() / n,
                poly.iter().map(|p| p[1]).sum::<f64>() / n,
            ];
            let pr = at(w[0], w[1]);
            let forced = |u: f64, v: f64| -> f64 {
                let p = at(u, v);
                CORNERS
                    .iter()
                    .zip(self.models)
                    .map(|(&(xi, yi, s), m)| s * m.phi_on_piece_of(p[xi], p[yi], [pr[xi], pr[yi]]))
                    .sum()
            };
            let c0 = forced(0.0, 0.0);
            let gu = forced(1.0, 0.0) - c0 - 0.5 * h[0][0];
            let gv = forced(0.0, 1.0) - c0 - 0.5 * h[1][1];
            let u = -(h[1][1] * gu - h[0][1] * gv) / det;
            let v = -(h[0][0] * gv - h[1][0] * gu) / det;
            if (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v) {
                let p = self.clamp(&at(u, v));
                see(p, self.f(&p));
            }
        }
    }
}
