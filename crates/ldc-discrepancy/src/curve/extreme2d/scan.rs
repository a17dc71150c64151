//! Strip scans: the cells of the extended line cut at the vertex coordinates,
//! the breakpoints of `G` on a strip, and the max-difference scan of `phi`
//! (module docs of `extreme2d`, *Strips*).

use super::*;

/// Whether a segment lying in the line `coordinate = v` is inside `[c, r]`.
pub(super) fn incl(v: f64, c: Ext, r: Ext) -> bool {
    Interval { lo: c, hi: r }.holds(v)
}

pub(super) fn cells_of(cuts: &[f64]) -> Vec<Interval> {
    let mut v = vec![Interval {
        lo: Ext {
            x: 0.0,
            plus: false,
        },
        hi: Ext {
            x: 0.0,
            plus: false,
        },
    }];
    for w in cuts.windows(2) {
        v.push(Interval {
            lo: Ext {
                x: w[0],
                plus: true,
            },
            hi: Ext {
                x: w[1],
                plus: false,
            },
        });
    }
    v.push(Interval {
        lo: Ext { x: 1.0, plus: true },
        hi: Ext { x: 1.0, plus: true },
    });
    v
}

pub(super) fn cuts(curve: &Polyline, axis: usize) -> Vec<f64> {
    let n = curve.segments();
    let mut v: Vec<f64> = (0..n)
        .flat_map(|s| [curve.start(s)[axis], curve.end(s)[axis]])
        .chain([0.0, 1.0])
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| same(*a, *b));
    v
}

/// Length of segment `s` inside the extended box `[lo, hi]`.
pub(super) fn seg_box(curve: &Polyline, s: usize, lo: [Ext; 2], hi: [Ext; 2]) -> f64 {
    let (p, q) = (curve.start(s), curve.end(s));
    for k in 0..2 {
        if same(p[k], q[k]) && !incl(p[k], lo[k], hi[k]) {
            return 0.0;
        }
    }
    if lo[0].x > hi[0].x || lo[1].x > hi[1].x {
        return 0.0;
    }
    match clip_interval(p, q, &[lo[0].x, lo[1].x], &[hi[0].x, hi[1].x]) {
        Some((t0, t1)) => (t1 - t0) * curve.segment_length(s),
        None => 0.0,
    }
}

/// The breakpoints of `G` for the strip (`None`: empty): `(x, slope change,
/// step)`, unsorted.
pub(super) fn strip_events(
    curve: &Polyline,
    strip: Option<(Ext, Ext)>,
    ev: &mut Vec<(f64, f64, f64)>,
) {
    ev.clear();
    if let Some((c2, r2)) = strip {
        for s in 0..curve.segments() {
            let (p, q) = (curve.start(s), curve.end(s));
            if same(p[1], q[1]) {
                if incl(p[1], c2, r2) {
                    let (a, b) = (p[0].min(q[0]), p[0].max(q[0]));
                    let sl = curve.segment_length(s) / (b - a);
                    ev.push((a, sl, 0.0));
                    ev.push((b, -sl, 0.0));
                }
                continue;
            }
            if c2.x > r2.x {
                continue;
            }
            let Some((t0, t1)) = clip_interval(p, q, &[0.0, c2.x], &[1.0, r2.x]) else {
                continue;
            };
            let len = (t1 - t0) * curve.segment_length(s);
            if len <= 0.0 {
                continue;
            }
            let (x0, x1) = (p[0] + t0 * (q[0] - p[0]), p[0] + t1 * (q[0] - p[0]));
            let (a, b) = (x0.min(x1), x0.max(x1));
            if b > a {
                let sl = len / (b - a);
                ev.push((a, sl, 0.0));
                ev.push((b, -sl, 0.0));
            } else {
                ev.push((a, 0.0, len));
            }
        }
    }
}

/// A max tree over a slice, reporting every index of a suffix whose value
/// exceeds a threshold in `O((k + 1) log n)`.
pub(super) struct MaxTree {
    pub(super) size: usize,
    pub(super) t: Vec<f64>,
}

impl MaxTree {
    pub(super) fn new(v: &[f64]) -> Self {
        let size = v.len().next_power_of_two().max(1);
        let mut t = vec![f64::NEG_INFINITY; 2 * size];
        t[size..size + v.len()].copy_from_slice(v);
        for k in (1..size).rev() {
            t[k] = t[2 * k].max(t[2 * k + 1]);
        }
        MaxTree { size, t }
    }

    /// Push every index `>= from` with value `> thr` onto `out`, ascending.
    pub(super) fn report(&self, from: usize, thr: f64, out: &mut Vec<usize>) {
        self.rec(1, 0, self.size, from, thr, out);
    }

    pub(super) fn rec(
        &self,
        k: usize,
        lo: usize,
        hi: usize,
        from: usize,
        thr: f64,
        out: &mut Vec<usize>,
    ) {
        if hi <= from || self.t[k] <= thr {
            return;
        }
        if hi - lo == 1 {
            out.push(lo);
            return;
        }
        let mid = (lo + hi) / 2;
        self.rec(2 * k, lo, mid, from, thr, out);
        self.rec(2 * k + 1, mid, hi, from, thr, out);
    }
}

/// Scan of the strip `c2 <= y <= r2` (extended; `None`: the empty strip):
/// `(max, min)` over `c1 <= r1` (extended) of `(G(r1) - G(c1))/L - h (r1 - c1)`.
pub(super) fn scan(
    curve: &Polyline,
    strip: Option<(Ext, Ext)>,
    h: f64,
    ev: &mut Vec<(f64, f64, f64)>,
) -> (f64, f64) {
    scan_rec(curve, strip, h, ev, None)
}

/// Cuts of the x axis and the per-cell `(min, max)` of `phi`.
pub(super) type Recorder<'a> = (&'a [f64], &'a mut Vec<(f64, f64)>);

/// [`scan()`], also recording the range `(min, max)` of `phi` on every cell of
/// `rec.0` (the cuts of the x axis) into `rec.1`.
pub(super) fn scan_rec(
    curve: &Polyline,
    strip: Option<(Ext, Ext)>,
    h: f64,
    ev: &mut Vec<(f64, f64, f64)>,
    mut rec: Option<Recorder<'_>>,
) -> (f64, f64) {
    let ltot = curve.length();
    strip_events(curve, strip, ev);
    ev.push((0.0, 0.0, 0.0));
    ev.push((1.0, 0.0, 0.0));
    if let Some((cuts, r)) = rec.as_mut() {
        ev.extend(cuts.iter().map(|&x| (x, 0.0, 0.0)));
        r.clear();
        r.resize(cuts.len() + 1, (f64::INFINITY, f64::NEG_INFINITY));
    }
    ev.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let (mut best_max, mut best_min) = (0.0f64, 0.0f64);
    let (mut lo_phi, mut hi_phi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut g = DdSum::new();
    let (mut slope, mut x) = (Dd::ZERO, 0.0f64);
    let mut i = 0;
    while i < ev.len() {
        let at = ev[i].0;
        g.add(ramp(slope, at - x));
        x = at;
        // cells of x^- and x^+ (cell k = (cuts[k-1], cuts[k]), 0 = {0^-})
        let cells_at = rec.as_ref().map(|(cuts, _)| {
            let k = cuts.partition_point(|&c| c < x);
            if k < cuts.len() && same(cuts[k], x) {
                (k, k + 1)
            } else {
                (k, k)
            }
        });
        let mut side = 0;
        // x^-: before the steps at x
        let mut visit = |gv: f64| {
            let phi = gv / ltot - h * x;
            if let (Some((cm, cp)), Some((_, r))) = (cells_at, rec.as_mut()) {
                let c = if side == 0 { cm } else { cp };
                r[c].0 = r[c].0.min(phi);
                r[c].1 = r[c].1.max(phi);
            }
            side += 1;
            lo_phi = lo_phi.min(phi);
            hi_phi = hi_phi.max(phi);
            best_max = best_max.max(phi - lo_phi);
            best_min = best_min.min(phi - hi_phi);
        };
        visit(g.value().to_f64());
        while i < ev.len() && same(ev[i].0, at) {
            slope = slope.add_f64(ev[i].1);
            g.add(ev[i].2);
            i += 1;
        }
        visit(g.value().to_f64());
    }
    (best_max, best_min)
}
