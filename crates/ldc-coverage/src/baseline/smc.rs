//! Spectral Multiscale Coverage (Mathew and Mezic, Physica D 240, 2011;
//! docs/MATH.md section 8, docs/coverage.md section SMC), first-order
//! kinematics at unit speed in a rectangle:
//!
//! `x' = -B / |B|`, `B = sum_k Lambda_k S_k(t) grad f_k(x)`,
//! `S_k(t) = int_0^t f_k(x(s)) ds - t mu_k`,
//!
//! with the cosine basis `f_k(x) = n_k cos(k_1 pi x~) cos(k_2 pi y~)` of the
//! normalised coordinates (`n_k = sqrt2^#{k_i > 0}`), the uniform target
//! (`mu_k = 0` for `k != 0`; `k = 0` drops out), the paper's weights
//! `Lambda_k = (1 + |k|^2)^(-3/2)` and `k_i in 0..K`.
//!
//! Time steps are fixed (`dt`); the heading is held over a step, so each
//! step is a straight run, reflected at the walls. `S_k` is integrated
//! exactly along the *unfolded* run: `cos(k pi y)` is even and 2-periodic,
//! so it takes the same values on the run and on its reflection. With the
//! run's midpoint `m~`, half phases `a = pi dt v~_x / 2`, `b = pi dt v~_y / 2`:
//!
//! `int_0^dt cos(k_1 pi x~) cos(k_2 pi y~) dt
//!   = dt/2 [cos(k_1 pi m~_x + k_2 pi m~_y) sinc(k_1 a + k_2 b)
//!         + cos(k_1 pi m~_x - k_2 pi m~_y) sinc(k_1 a - k_2 b)]`.
//!
//! Every cosine and sine of a multiple angle comes from one `sin_cos` per
//! axis by the angle-addition recurrence, so a step costs `O(K^2)` products
//! and no transcendental call per mode.

use super::builder::Builder;
use super::reflect::reflect_run;
use crate::domain::Rect;
use ldc_core::{Meter, Stop};
use std::f64::consts::PI;

/// `cos(k t)`, `sin(k t)` for `k in 0..n`, by angle addition.
fn multiples(t: f64, c: &mut [f64], s: &mut [f64]) {
    let (st, ct) = t.sin_cos();
    let (mut ck, mut sk) = (1.0, 0.0);
    for k in 0..c.len() {
        c[k] = ck;
        s[k] = sk;
        (ck, sk) = (ck * ct - sk * st, sk * ct + ck * st);
    }
}

/// `sin(x) / x` from `sin(x)`, with the series near 0.
#[inline(always)]
fn sinc(x: f64, sin_x: f64) -> f64 {
    if x.abs() < 1e-2 {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)))
    } else {
        sin_x / x
    }
}

/// The controller's state.
pub(crate) struct Smc {
    k: usize,
    /// `Lambda_k n_k^2` (0 for `k = 0`), index `k_1 K + k_2`.
    w: Vec<f64>,
    /// `S_k / n_k = int_0^t cos(k_1 pi x~) cos(k_2 pi y~) ds`.
    s: Vec<f64>,
    /// Time (= arc length) so far.
    t: f64,
    scratch: [Vec<f64>; 8],
}

impl Smc {
    pub fn new(k: usize) -> Self {
        let mut w = vec![0.0; k * k];
        for k1 in 0..k {
            for k2 in 0..k {
                if k1 + k2 > 0 {
                    let n2 = if k1 > 0 { 2.0 } else { 1.0 } * if k2 > 0 { 2.0 } else { 1.0 };
                    let lambda = (1.0 + (k1 * k1 + k2 * k2) as f64).powf(-1.5);
                    w[k1 * k + k2] = lambda * n2;
                }
            }
        }
        Smc {
            k,
            w,
            s: vec![0.0; k * k],
            t: 0.0,
            scratch: std::array::from_fn(|_| vec![0.0; k]),
        }
    }

    /// `Phi^2(t) = sum_k Lambda_k (S_k / t)^2` from the state.
    #[cfg(test)]
    pub fn metric(&self) -> f64 {
        let t2 = self.t * self.t;
        self.w
            .iter()
            .zip(&self.s)
            .map(|(w, s)| w * s * s)
            .sum::<f64>()
            / t2
    }

    /// `B` at the normalised point `x` for a `size` rectangle, in physical
    /// units.
    fn feedback(&mut self, x: [f64; 2], size: [f64; 2]) -> [f64; 2] {
        let k = self.k;
        let [cx, sx, cy, sy, ..] = &mut self.scratch;
        multiples(PI * x[0], cx, sx);
        multiples(PI * x[1], cy, sy);
        let (mut bx, mut by) = (0.0, 0.0);
        for k1 in 0..k {
            let (mut row, mut row2) = (0.0, 0.0);
            for k2 in 0..k {
                let ws = self.w[k1 * k + k2] * self.s[k1 * k + k2];
                row += ws * cy[k2];
                row2 += ws * k2 as f64 * sy[k2];
            }
            bx -= k1 as f64 * sx[k1] * row;
            by -= cx[k1] * row2;
        }
        [PI * bx / size[0], PI * by / size[1]]
    }

    /// Add the exact integral of the basis along the unfolded run from the
    /// normalised point `x` with normalised velocity `v` for time `dt`.
    fn integrate(&mut self, x: [f64; 2], v: [f64; 2], dt: f64) {
        let k = self.k;
        let [cmx, smx, cmy, smy, ca, sa, cb, sb] = &mut self.scratch;
        multiples(PI * (x[0] + 0.5 * dt * v[0]), cmx, smx);
        multiples(PI * (x[1] + 0.5 * dt * v[1]), cmy, smy);
        let (a, b) = (0.5 * PI * dt * v[0], 0.5 * PI * dt * v[1]);
        multiples(a, ca, sa);
        multiples(b, cb, sb);
        for k1 in 0..k {
            for k2 in 0..k {
                let cc = cmx[k1] * cmy[k2];
                let ss = smx[k1] * smy[k2];
                let (p, m) = (k1 as f64 * a + k2 as f64 * b, k1 as f64 * a - k2 as f64 * b);
                let sin_p = sa[k1] * cb[k2] + ca[k1] * sb[k2];
                let sin_m = sa[k1] * cb[k2] - ca[k1] * sb[k2];
                self.s[k1 * k + k2] +=
                    0.5 * dt * ((cc - ss) * sinc(p, sin_p) + (cc + ss) * sinc(m, sin_m));
            }
        }
        self.t += dt;
    }
}

/// Run SMC with `K = modes` and step `dt` until the builder is full. The
/// heading at a step is `-B/|B|`; where `B = 0` (at the start, where every
/// `S_k` is 0) the previous heading is kept, the first one being `+x`. One
/// unit of work is one step. Returns the controller for its metric.
pub(crate) fn smc(
    b: &mut Builder,
    rect: &Rect,
    modes: usize,
    dt: f64,
    meter: &Meter,
) -> Result<Smc, Stop> {
    let (lo, size) = (rect.lo(), rect.size());
    let mut c = Smc::new(modes);
    let mut heading = [1.0, 0.0];
    let mut steps = 0u64;
    while !b.full() {
        let p = b.at();
        let x = [(p[0] - lo[0]) / size[0], (p[1] - lo[1]) / size[1]];
        let bv = c.feedback(x, size);
        let norm = bv[0].hypot(bv[1]);
        if norm > 0.0 && norm.is_finite() {
            heading = [-bv[0] / norm, -bv[1] / norm];
        }
        // the last step is cut at the length limit
        let step = dt.min(b.remaining());
        reflect_run(b, rect, heading, step);
        c.integrate(x, [heading[0] / size[0], heading[1] / size[1]], step);
        steps += 1;
        if steps.is_multiple_of(1024)
            && let Some(s) = meter.check(steps)
        {
            return Err(s);
        }
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Domain, Path};
    use ldc_core::{Budget, Par};
    use ldc_discrepancy::{ergodic_polyline, ErgodicParams, Polyline};

    fn run(rect: &Rect, modes: usize, dt: f64, length: f64) -> (Path, Smc) {
        let mut b = Builder::new(
            [
                rect.lo()[0] + 0.5 * rect.size()[0],
                rect.lo()[1] + 0.5 * rect.size()[1],
            ],
            length,
        );
        let c = smc(&mut b, rect, modes, dt, &Budget::default().start()).unwrap();
        (b.finish().unwrap(), c)
    }

    fn metric_of(path: &Path, modes: usize) -> f64 {
        let mut poly = Polyline::new(2).unwrap();
        for g in path.prefix(f64::INFINITY) {
            poly.push(&g.a, &g.b, g.row).unwrap();
        }
        ergodic_polyline(&poly, ErgodicParams { modes }, Par::Seq).unwrap()
    }

    #[test]
    fn state_integrals_are_the_exact_metric_of_the_path() {
        // The controller's S_k, integrated along the unfolded steps, give
        // the same Phi^2 as ldc-discrepancy's exact per-segment metric of
        // the reflected polyline it wrote: the integration and the folding
        // are both exact.
        for (modes, dt, length) in [(10, 0.0125, 20.0), (6, 0.05, 7.3), (10, 0.3, 40.0)] {
            let (path, c) = run(&Rect::unit(), modes, dt, length);
            let (a, b) = (c.metric(), metric_of(&path, modes));
            assert!((a - b).abs() <= 1e-9 * b, "{modes} {dt}: {a} vs {b}");
            assert!((c.t - length).abs() < 1e-9);
        }
    }

    #[test]
    fn metric_decays_like_one_over_length_squared() {
        // Phi^2 (the squared metric, Mathew and Mezic's Phi) against t on a
        // log-log fit over t = 10 .. 640: slope about -2 (S_k stays
        // bounded), far steeper than a random path's -1.
        let (path, _) = run(&Rect::unit(), 10, 0.0125, 640.0);
        let ts: Vec<f64> = (0..7).map(|i| 10.0 * 2f64.powi(i)).collect();
        let mut pts = vec![];
        for &t in &ts {
            let mut poly = Polyline::new(2).unwrap();
            for g in path.prefix(t) {
                if g.len > 0.0 {
                    poly.push(&g.a, &g.b, g.row).unwrap();
                }
            }
            let m = ergodic_polyline(&poly, ErgodicParams { modes: 10 }, Par::Seq).unwrap();
            pts.push((t.ln(), m.ln()));
        }
        let n = pts.len() as f64;
        let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
        let (mx, my) = (sx / n, sy / n);
        let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
            / pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum::<f64>();
        eprintln!("SMC Phi^2 slope {slope}: {pts:?}");
        assert!((-2.4..=-1.6).contains(&slope), "slope {slope}");
    }

    #[test]
    fn rooms_use_normalised_coordinates() {
        // In a square room of side 2 the state's metric (time average by
        // physical arc length, basis of the normalised coordinates) equals
        // the exact metric of the path mapped to the unit square: the
        // scaling of the gradient and of the steps is right.
        let rect = Rect::new([1.0, -1.0], [3.0, 1.0]).unwrap();
        let (path, c) = run(&rect, 8, 0.02, 15.0);
        path.check_inside(&Domain::Rect(rect)).unwrap();
        let norm: Vec<[f64; 2]> = path
            .points()
            .iter()
            .map(|p| [(p[0] - 1.0) / 2.0, (p[1] + 1.0) / 2.0])
            .collect();
        let s: Vec<f64> = path.s().iter().map(|s| s / 2.0).collect();
        let m = metric_of(&Path::from_rows(&s, &norm).unwrap(), 8);
        assert!((c.metric() - m).abs() <= 1e-9 * m, "{} vs {m}", c.metric());
        // a long flat room: the path stays inside and the metric falls
        let flat = Rect::new([0.0, 0.0], [2.0, 0.5]).unwrap();
        let (p1, c1) = run(&flat, 8, 0.02, 5.0);
        let (p2, c2) = run(&flat, 8, 0.02, 50.0);
        p2.check_inside(&Domain::Rect(flat)).unwrap();
        assert!(
            c2.metric() < 0.1 * c1.metric(),
            "{} {}",
            c1.metric(),
            c2.metric()
        );
        assert!(p1.length() < p2.length());
    }
}
