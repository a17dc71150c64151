//! Branch and bound over boxes with a linear model of `l` on every cell.
//!
//! Parameters: star, `z = r` (`m = d`); extreme, by inclusion-exclusion
//! `l([c, r]) = sum over corners of +-S(corner)` with `S(z) = l([0, z])`
//! the star length, so `F = sum +-S(corner)/L - prod (r_k - c_k)` over
//! `(c, r)` in `[0,1]^(2d)` with `c` and `r` unordered (`c_k > r_k` gives
//! `-F` of the box with the ends swapped), `m = 2d`.
//!
//! For one segment `p + t (q - p)` the clipped star length is
//! `|pq| (t_hi - t_lo)^+` with `t_hi = min(1, (z_k - p_k)/d_k : d_k > 0)`,
//! `t_lo = max(0, (z_k - p_k)/d_k : d_k < 0)` (and a step `[p_k <= z_k]` on
//! axes with `d_k = 0`): every candidate depends on one coordinate. On a
//! cell (a box of parameters) a term is *linear* when the same candidates
//! win everywhere and `t_hi >= t_lo` throughout, *zero* when `t_hi <= t_lo`
//! throughout, otherwise *kinked*. Linear terms are folded into an affine
//! function `lin` inherited by the children; only kinked terms are passed
//! down (a kd-tree of the segments that matter). On the cell
//! `F = lin - vol + K`, `lin - vol` multilinear (its extremes over the cell
//! are at vertices) and `K` the kinked terms, bracketed by monotonicity of
//! `S`: this gives a proven upper bound whose slack is the variation of the
//! kinked terms only, and the value at the best vertex is attained.
//!
//! Vertex bounds (`m <= 6`, so at most 64 vertices): `g = t_hi - t_lo` is
//! a min of affine functions minus a max of affine functions, so concave,
//! and a term is `len/L g^+` (times its steps). A multilinear function is
//! fixed by its vertex values and its extremes over the cell are at
//! vertices, so per kinked term we add to per-vertex sums the values of
//! multilinear `U >= S/L >= W` valid on the whole cell:
//! * exact `F` at every vertex (attained);
//! * `W`: the exact vertex values when `g >= 0` at every vertex (then
//!   everywhere, `S/L = len/L g` concave, above the multilinear
//!   interpolant of its vertex values by Jensen for the product weights);
//!   else the interpolant of `g` (`S/L >= g`) or the constant `S(lo)`;
//! * `U`: `max(P, 0)` for an affine `P = len/L (u_a - w_b) >= g` (one
//!   candidate of each side, or the constants 1 and 0; convex, so below
//!   its vertex interpolant), the one of least vertex sum, or the constant
//!   `S(hi)` (monotonicity).
//!
//! With the sign of the term, the plus side takes `U` or `W` and the minus
//! side the other: `sup F <= max_v (lin - vol + sum +-U|W)(v)` and likewise
//! for `-F`. For the star discrepancy the lower side is then exact on
//! concave terms (before, it carried the slack of an affine bound), which
//! cuts the cells of the 1402-segment 3D case from 432k to 70k. Larger `m`
//! keeps the affine bound and interval arithmetic.
//!
//! Parameter intervals live on the extended line where every `x` has two
//! copies `x^- < x^+` (`S(x^+)` counts the segments lying in the face
//! `z_k = x`, `S(x^-)` does not): the domain `[0^-, 1^+]` holds every limit
//! of closed, open and half-open boxes, and a cell split at `x` becomes
//! `[lo, x^-]` and `[x^+, hi]`.
//!
//! Exact mode (2D): once a cell's kinked terms only have oblique kinks (the
//! segment lines `ell = 0`; axis kinks at endpoint coordinates are removed
//! by splitting there), `F` is piecewise `linear - w1 w2` on the
//! arrangement of those lines and the cell facets. The quadratic part
//! `-w1 w2` (`w_k = r_k - c_k`) is negative semidefinite only on subspaces
//! whose image in `(w1, w2)` is at most one-dimensional, so a maximum of
//! `|F|` in the relative interior of a face of dimension `>= 2` can be
//! moved along a direction where `F` is constant to a lower face: the max
//! is attained at a vertex or at the critical point of `F` along an edge.
//! We enumerate every line through `m - 1` planes and evaluate `F` at its
//! ends in the cell, at its crossings with the other planes and at the
//! critical point of each quadratic piece: the cell's exact maximum.

mod eval;
mod exact;
mod model;
mod search;
mod split;

use super::CurveOptions;
use crate::Bounds;
use crate::{DiscrepancyError, Polyline};
use ldc_core::sum::DdSum;

pub(crate) use model::*;
pub(crate) use search::*;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PointSet;

    /// A small deterministic generator (tests only).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn curve(rng: &mut Lcg, d: usize, n: usize, axis_parallel: bool) -> Polyline {
        let mut v = Vec::new();
        for i in 0..n * d {
            // some coordinates repeated: axis-parallel segments (steps)
            if axis_parallel && i >= d && rng.next() < 0.3 {
                let x = v[i - d];
                v.push(x);
            } else {
                v.push(rng.next());
            }
        }
        Polyline::from_vertices(&PointSet::new(v, d).unwrap()).unwrap()
    }

    fn random_cell(rng: &mut Lcg, model: &Model<'_>) -> Vec<Interval> {
        (0..model.m)
            .map(|_| {
                let (a, b) = (rng.next(), rng.next());
                let (a, b) = (a.min(b), a.max(b));
                // sometimes a thin cell
                let b = if rng.next() < 0.3 {
                    a + 0.05 * (b - a)
                } else {
                    b
                };
                Interval {
                    lo: Ext { x: a, plus: true },
                    hi: Ext { x: b, plus: true },
                }
            })
            .collect()
    }

    fn ml(vals: &[f64], iv: &[Interval], z: &[f64]) -> f64 {
        let m = iv.len();
        let mut out = 0.0;
        for (v, val) in vals.iter().enumerate().take(1 << m) {
            let mut wgt = 1.0;
            for i in 0..m {
                let s = (z[i] - iv[i].lo.x) / iv[i].width();
                wgt *= if (v >> i) & 1 == 1 { s } else { 1.0 - s };
            }
            out += wgt * val;
        }
        out
    }

    /// Every kinked term's multilinear bounds contain the term at random
    /// points of random cells, and its vertex values are the exact ones.
    fn term_bounds_contain<const NV: usize>(d: usize, extreme: bool, seed: u64) {
        let mut rng = Lcg(seed);
        let c = curve(&mut rng, d, 12, true);
        let model = Model::new(&c, extreme);
        assert_eq!(1 << model.m, NV);
        let mut checked = 0;
        for _ in 0..300 {
            let iv = random_cell(&mut rng, &model);
            for t in 0..model.terms() as u32 {
                let mut cands = Cands::new(true, true);
                if !matches!(model.classify(t, &iv, &mut cands), Class::Kinked { .. }) {
                    continue;
                }
                let (mut up, mut lo, mut ex) = ([0.0; NV], [0.0; NV], [0.0; NV]);
                model.kinked_vertices::<NV>(t, &cands, &mut up, &mut lo, &mut ex);
                for v in 0..NV {
                    let z: Vec<Ext> = (0..model.m)
                        .map(|i| {
                            if (v >> i) & 1 == 1 {
                                iv[i].hi
                            } else {
                                iv[i].lo
                            }
                        })
                        .collect();
                    let f = model.term_value(t, &z);
                    assert!((ex[v] - f).abs() <= 1e-15, "vertex {v}: {} vs {f}", ex[v]);
                    assert!(up[v] >= f - 1e-15 && lo[v] <= f + 1e-15);
                }
                for _ in 0..20 {
                    let zx: Vec<f64> = iv.iter().map(|v| v.lo.x + rng.next() * v.width()).collect();
                    let z: Vec<Ext> = zx.iter().map(|&x| Ext { x, plus: true }).collect();
                    let f = model.term_value(t, &z);
                    let (u, l) = (ml(&up, &iv, &zx), ml(&lo, &iv, &zx));
                    assert!(
                        u >= f - 1e-14,
                        "term {t}: upper {u} < {f} on {iv:?} at {zx:?}"
                    );
                    assert!(
                        l <= f + 1e-14,
                        "term {t}: lower {l} > {f} on {iv:?} at {zx:?}"
                    );
                }
                checked += 1;
            }
        }
        assert!(checked > 100, "only {checked} kinked terms checked");
    }

    #[test]
    fn kinked_bounds_contain_the_term() {
        term_bounds_contain::<8>(3, false, 1);
        term_bounds_contain::<8>(3, false, 2);
        term_bounds_contain::<4>(2, false, 3);
        term_bounds_contain::<16>(2, true, 4);
        term_bounds_contain::<64>(3, true, 5);
    }

    /// A cell's bound is above `|F|` at random points of the cell (brute
    /// force over every segment), and its attained value is `|F|` at a
    /// vertex.
    #[test]
    fn cell_bound_contains_brute_force() {
        for (d, extreme, seed) in [(3, false, 7u64), (2, true, 8), (3, true, 9)] {
            let mut rng = Lcg(seed);
            let c = curve(&mut rng, d, 10, true);
            let model = Model::new(&c, extreme);
            let all: Vec<u32> = (0..model.terms() as u32).collect();
            let f_brute = |z: &[Ext]| -> f64 {
                let zx: Vec<f64> = z.iter().map(|e| e.x).collect();
                all.iter().map(|&t| model.term_value(t, z)).sum::<f64>() - model.vol(&zx)
            };
            for _ in 0..200 {
                let iv = random_cell(&mut rng, &model);
                let mut cell = Cell {
                    iv: iv.clone(),
                    c0: DdSum::new(),
                    g: vec![0.0; model.m],
                    kinked: all.clone(),
                    upper: f64::INFINITY,
                };
                let (attained, _) = model.eval(&mut cell, false, 0.0);
                let mut vmax = 0.0f64;
                for v in 0..(1usize << model.m) {
                    let z: Vec<Ext> = (0..model.m)
                        .map(|i| {
                            if (v >> i) & 1 == 1 {
                                iv[i].hi
                            } else {
                                iv[i].lo
                            }
                        })
                        .collect();
                    vmax = vmax.max(f_brute(&z).abs());
                }
                assert!((attained - vmax).abs() <= 1e-13, "{attained} vs {vmax}");
                for _ in 0..50 {
                    let z: Vec<Ext> = iv
                        .iter()
                        .map(|v| Ext {
                            x: v.lo.x + rng.next() * v.width(),
                            plus: true,
                        })
                        .collect();
                    let f = f_brute(&z).abs();
                    assert!(cell.upper >= f - 1e-13, "bound {} < |F| {f}", cell.upper);
                }
            }
        }
    }
}
