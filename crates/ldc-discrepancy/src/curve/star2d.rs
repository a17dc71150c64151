//! Exact star discrepancy of 2D polylines by sweeps (module docs of
//! [`crate::curve`]).

use super::{check_2d, same, total_order};
use crate::{Bounds, DiscrepancyError, Polyline};
use ldc_core::geom::clip_interval;
use ldc_core::sum::DdSum;
use ldc_core::Dd;
use ldc_core::Par;
use ldc_core::{Meter, Stop};
use std::sync::atomic::{AtomicBool, Ordering as AtomicOrdering};

/// Length of segment `s` inside the box `[lo, hi]`, closed or open (the open
/// box excludes axis-parallel pieces lying in its boundary).
fn seg_len(curve: &Polyline, s: usize, lo: &[f64], hi: &[f64], open: bool) -> f64 {
    let (a, b) = (curve.start(s), curve.end(s));
    if open {
        for i in 0..a.len() {
            if same(a[i], b[i]) && (a[i] <= lo[i] || a[i] >= hi[i]) {
                return 0.0;
            }
            if lo[i] >= hi[i] {
                return 0.0;
            }
        }
    }
    match clip_interval(a, b, lo, hi) {
        Some((t0, t1)) => (t1 - t0) * curve.segment_length(s),
        None => 0.0,
    }
}

/// Exact star discrepancy of a 2D polyline (see the module docs), with
/// `meter` checked before each line or segment sweep: once it stops, the
/// best attained value is the lower bound and 1 the upper bound.
pub(super) fn star_exact_2d(
    curve: &Polyline,
    par: Par,
    meter: &Meter,
) -> Result<Bounds, DiscrepancyError> {
    const NAME: &str = "sweep";
    check_2d(
        curve,
        "the exact curve star discrepancy",
        "exact only in d = 2; use the certified bounds (curve_bounds) elsewhere",
    )?;
    let swapped = curve.swap_axes(0, 1);
    let clock = Clock {
        meter,
        expired: AtomicBool::new(false),
    };
    let v = par.install(|| {
        let a = line_sweeps(curve, par, &clock);
        let b = line_sweeps(&swapped, par, &clock);
        let c = segment_sweeps(curve, par, &clock);
        a.max(b).max(c)
    })?;
    if clock.expired.load(AtomicOrdering::Relaxed) {
        let stop = meter.interrupted().unwrap_or(Stop::Time);
        return Ok(Bounds::stopped(v, 1.0, stop, NAME));
    }
    Ok(Bounds::exact(v, NAME))
}

/// The budget of a sweep; once it has run out, the remaining sweeps are
/// skipped (every value found so far is attained, so their max stays a lower
/// bound).
struct Clock<'a> {
    meter: &'a Meter,
    expired: AtomicBool,
}

impl Clock<'_> {
    fn out_of_time(&self) -> bool {
        if self.expired.load(AtomicOrdering::Relaxed) {
            return true;
        }
        let out = self.meter.interrupted().is_some();
        if out {
            self.expired.store(true, AtomicOrdering::Relaxed);
        }
        out
    }
}

fn par_max(n: usize, par: Par, clock: &Clock<'_>, f: impl Fn(usize) -> f64 + Sync + Send) -> f64 {
    let g = |i: usize| if clock.out_of_time() { 0.0 } else { f(i) };
    par.map((0..n).collect(), g).into_iter().fold(0.0, f64::max)
}

/// Sweep every vertical line `x = a` (`a` a vertex abscissa, 0 or 1): for
/// fixed `a`, `l(a, b)` is piecewise linear in `b` with breakpoints where a
/// clipped segment starts or stops; evaluate `|F|` at every breakpoint, for
/// closed and open boxes in both variables.
fn line_sweeps(curve: &Polyline, par: Par, clock: &Clock<'_>) -> f64 {
    let n = curve.segments();
    let mut xs: Vec<f64> = (0..n)
        .flat_map(|s| [curve.start(s)[0], curve.end(s)[0]])
        .chain([0.0, 1.0])
        .collect();
    xs.sort_by(total_order);
    xs.dedup();
    let has_vertical =
        |a: f64| (0..n).any(|s| same(curve.start(s)[0], a) && same(curve.end(s)[0], a));
    par_max(xs.len(), par, clock, |ia| {
        let a = xs[ia];
        let mut best = sweep_b(curve, a, false);
        if has_vertical(a) {
            best = best.max(sweep_b(curve, a, true));
        }
        best
    })
}

/// Event of a sweep in `b`: slope change or step.
#[derive(Clone, Copy)]
struct Event {
    at: f64,
    dslope: f64,
    step: f64,
}

fn sweep_b(curve: &Polyline, a: f64, open_a: bool) -> f64 {
    let n = curve.segments();
    let ltot = curve.length();
    let mut ev: Vec<Event> = Vec::with_capacity(2 * n);
    for s in 0..n {
        let (p, q) = (curve.start(s), curve.end(s));
        if open_a && same(p[0], a) && same(q[0], a) {
            continue;
        }
        let Some((t0, t1)) = clip_interval(p, q, &[0.0, 0.0], &[a, 1.0]) else {
            continue;
        };
        let len = (t1 - t0) * curve.segment_length(s);
        let y0 = p[1] + t0 * (q[1] - p[1]);
        let y1 = p[1] + t1 * (q[1] - p[1]);
        let (ylo, yhi) = if y0 <= y1 { (y0, y1) } else { (y1, y0) };
        if yhi > ylo {
            let slope = len / (yhi - ylo);
            ev.push(Event {
                at: ylo,
                dslope: slope,
                step: 0.0,
            });
            ev.push(Event {
                at: yhi,
                dslope: -slope,
                step: 0.0,
            });
        } else if len > 0.0 {
            ev.push(Event {
                at: ylo,
                dslope: 0.0,
                step: len,
            });
        }
    }
    ev.push(Event {
        at: 1.0,
        dslope: 0.0,
        step: 0.0,
    });
    ev.sort_by(|x, y| total_order(&x.at, &y.at));
    let mut best = 0.0f64;
    let mut l = DdSum::new();
    // the running slope in double-double: a nearly horizontal segment's
    // ramp (length over a tiny height) adds a huge slope and removes it at
    // its end; in f64 the other ramps' slopes would be lost to it
    let mut slope = Dd::ZERO;
    let mut b = 0.0;
    let mut i = 0;
    // F at b = 0 (closed, before any ramp)
    while i < ev.len() {
        let at = ev[i].at;
        l.add_dd(slope.scale(at - b));
        b = at;
        let open_val = l.value().to_f64();
        let mut j = i;
        while j < ev.len() && ev[j].at.total_cmp(&at).is_eq() {
            slope = slope.add_f64(ev[j].dslope);
            l.add(ev[j].step);
            j += 1;
        }
        let closed_val = l.value().to_f64();
        let vol = a * b;
        best = best
            .max((open_val / ltot - vol).abs())
            .max((closed_val / ltot - vol).abs());
        i = j;
    }
    best
}

/// Sweep along every oblique segment: the corner `c(t) = p + t (q - p)`
/// crosses the kink lines of every other segment at known `t`; between them
/// `l` is linear and `F` quadratic. Evaluate `|F|` at every breakpoint and at
/// the critical point of each quadratic piece.
fn segment_sweeps(curve: &Polyline, par: Par, clock: &Clock<'_>) -> f64 {
    let n = curve.segments();
    let ltot = curve.length();
    par_max(n, par, clock, |s| {
        let (p, q) = (curve.start(s), curve.end(s));
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        if dx == 0.0 || dy == 0.0 {
            return 0.0; // on a grid line: covered by the line sweeps
        }
        let corner = |t: f64| [p[0] + t * dx, p[1] + t * dy];
        let (cmax, cmin) = (
            [p[0].max(q[0]), p[1].max(q[1])],
            [p[0].min(q[0]), p[1].min(q[1])],
        );
        let mut base = DdSum::new();
        let mut ev: Vec<(f64, f64)> = Vec::new(); // (t, slope change)
        let mut slope0 = 0.0;
        let mut ts: Vec<f64> = Vec::with_capacity(8);
        for o in 0..n {
            let (u, v) = (curve.start(o), curve.end(o));
            let omin = [u[0].min(v[0]), u[1].min(v[1])];
            let omax = [u[0].max(v[0]), u[1].max(v[1])];
            if omin[0] > cmax[0] || omin[1] > cmax[1] {
                continue; // never inside a box with corner on this segment
            }
            if omax[0] <= cmin[0] && omax[1] <= cmin[1] {
                base.add(curve.segment_length(o)); // always entirely inside
                continue;
            }
            ts.clear();
            ts.push(0.0);
            ts.push(1.0);
            for x in [u[0], v[0]] {
                ts.push((x - p[0]) / dx);
            }
            for y in [u[1], v[1]] {
                ts.push((y - p[1]) / dy);
            }
            // intersection of the supporting lines
            let (ex, ey) = (v[0] - u[0], v[1] - u[1]);
            let den = dx * ey - dy * ex;
            if den != 0.0 {
                ts.push(((u[0] - p[0]) * ey - (u[1] - p[1]) * ex) / den);
            }
            ts.retain(|t| (0.0..=1.0).contains(t));
            ts.sort_by(total_order);
            ts.dedup();
            let h = |t: f64| {
                let c = corner(t);
                seg_len(curve, o, &[0.0, 0.0], &c, false)
            };
            let mut prev_t = ts[0];
            let mut prev_h = h(prev_t);
            base.add(prev_h);
            let mut prev_slope = 0.0;
            for (k, &t) in ts.iter().enumerate().skip(1) {
                let ht = h(t);
                let sl = if t > prev_t {
                    (ht - prev_h) / (t - prev_t)
                } else {
                    0.0
                };
                if k == 1 {
                    slope0 += sl;
                } else {
                    ev.push((prev_t, sl - prev_slope));
                }
                prev_slope = sl;
                prev_t = t;
                prev_h = ht;
            }
        }
        ev.push((1.0, 0.0));
        ev.sort_by(|a, b| total_order(&a.0, &b.0));
        let mut best = 0.0f64;
        let mut l = base;
        // double-double, as in `sweep_b`: huge slopes of nearly degenerate
        // pieces come and go
        let mut slope = Dd::from(slope0);
        let mut t = 0.0;
        let f = |t: f64, lt: f64| {
            let c = corner(t);
            (lt / ltot - c[0] * c[1]).abs()
        };
        best = best.max(f(0.0, l.value().to_f64()));
        let mut i = 0;
        while i < ev.len() {
            let at = ev[i].0;
            // critical point of F on (t, at): d/dt [l/L - cx cy] = 0
            if at > t {
                let l0 = l.value();
                let tc = (slope.to_f64() / ltot - dx * p[1] - dy * p[0]) / (2.0 * dx * dy);
                if tc > t && tc < at {
                    best = best.max(f(tc, (l0 + slope.scale(tc - t)).to_f64()));
                }
            }
            l.add_dd(slope.scale(at - t));
            t = at;
            while i < ev.len() && ev[i].0.total_cmp(&at).is_eq() {
                slope = slope.add_f64(ev[i].1);
                i += 1;
            }
            best = best.max(f(t, l.value().to_f64()));
        }
        best
    })
}
