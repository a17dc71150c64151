//! Evaluating the map `u = T(y)` by inverting the conditional CDFs level by
//! level (docs/MATH.md section 7.1): safeguarded Newton on the cell
//! polynomial of `C_l(z_<l, .)`, whose derivative is the conditional density
//! (exact for the tables). A [`Walker`] keeps each level's last cell and
//! local coordinate, so the next sample of a curve starts Newton there.

use super::poly::{self, MAX_COEF};
use super::table::{coordinate, Tables};

/// Newton iterations beyond which a level gives up (the bracket has
/// shrunk to rounding long before).
const MAX_ITER: usize = 100;
/// A Newton step below this (in the local cell coordinate, `[-1, 1]`)
/// ends the iteration after it is applied: the next correction would be
/// `K step^2` with `K = C'' / (2 C') = (h/4) rho'/rho` in local units, below
/// 1e-15 for `K < 0.1` (cell width `h` times the log-derivative of the
/// density below 0.4: the tables refine cells until the density is smooth
/// on them), i.e. below rounding once mapped back to `z` (times `h/2`).
const STEP_TOL: f64 = 1e-7;

/// Solve `sum q_j s^j = target` for `s in [-1, 1]` (increasing polynomial
/// on the cell), from `s0`, by Newton safeguarded by bisection.
#[inline(always)]
pub(crate) fn newton_cell(q: &[f64], target: f64, s0: f64) -> f64 {
    // The default degree (6: eight coefficients) with the length known to
    // the compiler, so that Horner's loop unrolls; the others as a slice
    // (every variant is inlined into every walker's SIMD path, so each
    // costs build time).
    match <&[f64; 8]>::try_from(q) {
        Ok(c) => newton_slice(c, target, s0),
        Err(_) => newton_slice(q, target, s0),
    }
}

/// [`newton_cell`] on the coefficients `q`.
#[inline(always)]
fn newton_slice(q: &[f64], target: f64, s0: f64) -> f64 {
    let (mut lo, mut hi) = (-1.0_f64, 1.0_f64);
    let mut s = s0.clamp(-1.0, 1.0);
    for _ in 0..MAX_ITER {
        let (v, d, d2) = poly::horner3(q, s);
        let f = v - target;
        if f == 0.0 {
            return s;
        }
        if f < 0.0 {
            lo = s;
        } else {
            hi = s;
        }
        if d > 0.0 {
            let step = f / d;
            // Newton's error after this step is (p''/(2 p')) step^2 (up to
            // the variation of p'' over the step): accept it when that is
            // below rounding.
            if step.abs() < STEP_TOL || (d2 / d).abs() * step * step < 1e-16 {
                return (s - step).clamp(lo, hi);
            }
            let next = s - step;
            s = if next > lo && next < hi {
                next
            } else {
                0.5 * (lo + hi)
            };
        } else {
            s = 0.5 * (lo + hi);
        }
        if hi - lo < 4.0 * f64::EPSILON {
            return s;
        }
    }
    s
}

/// `(p(-1), p(1))` of `p = sum q_j s^j`.
#[inline(always)]
pub(crate) fn end_values(q: &[f64]) -> (f64, f64) {
    let (mut a, mut b) = (0.0, 0.0);
    for (k, &qk) in q.iter().enumerate() {
        b += qk;
        a += if k % 2 == 0 { qk } else { -qk };
    }
    (a, b)
}

/// The local coordinate where the cell's CDF piece `p = sum q_j s^j`
/// reaches `target`, by the line between its end values (Newton's first
/// guess on a cell entered anew).
#[inline(always)]
pub(crate) fn linear_guess(q: &[f64], target: f64) -> f64 {
    let (a, b) = end_values(q);
    if b > a {
        -1.0 + 2.0 * (target - a) / (b - a)
    } else {
        0.0
    }
}

/// Per-level state of a walk: the cell and local coordinate found last.
#[derive(Debug, Clone, Copy)]
struct LevelState {
    cell: usize,
    s: f64,
    /// `s` of the points before, when they were in the same cell.
    prev: f64,
    prev2: f64,
    /// How many of `s`, `prev` are valid (0, 1 or 2).
    known: u8,
}

/// A reusable evaluator of the transport map along a path of nearby points:
/// each level starts its cell search and Newton iteration from where the
/// previous point ended (docs/MATH.md section 7.1). Results agree with a cold
/// start to rounding.
#[derive(Debug, Clone)]
pub struct Walker<'a> {
    tables: &'a Tables,
    state: Vec<LevelState>,
    /// Earlier-axis weights per level, `(p + 1)^l` each.
    weights: Vec<Vec<f64>>,
    t: [f64; MAX_COEF],
}

impl<'a> Walker<'a> {
    pub(crate) fn new(tables: &'a Tables) -> Self {
        let pp = tables.p + 1;
        let m = tables.levels.len();
        let mut weights: Vec<Vec<f64>> = (0..m).map(|l| vec![0.0; pp.pow(l as u32)]).collect();
        if let Some(w) = weights.first_mut() {
            w[0] = 1.0;
        }
        Walker {
            tables,
            state: vec![
                LevelState {
                    cell: 0,
                    s: 0.0,
                    prev: 0.0,
                    prev2: 0.0,
                    known: 0,
                };
                m
            ],
            weights,
            t: [0.0; MAX_COEF],
        }
    }

    /// Forget the previous point (the next evaluation starts cold).
    pub fn reset(&mut self) {
        for s in &mut self.state {
            s.known = 0;
        }
    }

    /// Level coordinates `z` from CDF values `y` (both in level order).
    #[inline(always)]
    pub(crate) fn map_levels(&mut self, y: &[f64], z: &mut [f64]) {
        let tabs = self.tables;
        let m = tabs.levels.len();
        let pp = tabs.p + 1;
        let mut e = 0usize;
        for l in 0..m {
            let lv = &tabs.levels[l];
            let n = lv.n;
            let yl = y[l];
            let st = self.state[l];
            let (c, s) = if yl <= 0.0 {
                (0, -1.0)
            } else if yl >= 1.0 {
                (n - 1, 1.0)
            } else {
                let w = &self.weights[l];
                let total = lv.start(e, n, w);
                let target = yl * total;
                let nk = lv.nk;
                let mut q = [0.0; MAX_COEF];
                // Try the previous cell first: its end values come from the
                // contracted coefficients (p(-1), p(1)) at no extra cost.
                let mut c = st.cell.min(n - 1);
                lv.contract(e, c, w, &mut q);
                let (a, b) = end_values(&q[..nk]);
                if !(target >= a && target <= b) {
                    c = lv.find_cell(e, w, target, c);
                    lv.contract(e, c, w, &mut q);
                }
                let s0 = if st.known > 0 && st.cell == c {
                    // Extrapolation from the last points (the curve is
                    // sampled at equal steps): quadratic, linear, constant.
                    if st.known > 2 {
                        3.0 * (st.s - st.prev) + st.prev2
                    } else if st.known > 1 {
                        2.0 * st.s - st.prev
                    } else {
                        st.s
                    }
                } else {
                    linear_guess(&q[..nk], target)
                };
                (c, newton_cell(&q[..nk], target, s0))
            };
            let same = st.known > 0 && st.cell == c;
            self.state[l] = LevelState {
                cell: c,
                s,
                prev: st.s,
                prev2: st.prev,
                known: if same { (st.known + 1).min(3) } else { 1 },
            };
            z[l] = coordinate(n, c, s);
            if l + 1 < m {
                poly::t_values(s, &mut self.t[..pp]);
                let (done, rest) = self.weights.split_at_mut(l + 1);
                let (w, next) = (&done[l], &mut rest[0]);
                for (i, &wi) in w.iter().enumerate() {
                    for (k, &tk) in self.t[..pp].iter().enumerate() {
                        next[i * pp + k] = wi * tk;
                    }
                }
                e = e * n + c;
            }
        }
    }
}
