//! Claims of the unit-cube section (paper section 3, Theorems 1-4, eq. 15).

use crate::report::Report;
use ldc_tests::{eq15_average_length, eq15_closed_form, random_boxes};
use ldcurves::boxes::worst_box_error;
use ldcurves::cube::{best_rational_approximations, Class, CubeCurve, Direction, Segment};
use ldcurves::prelude::Par;
use nalgebra::SVector;

fn segments<const D: usize>(c: &CubeCurve<D>, length: f64) -> Vec<Segment<D>> {
    c.polyline(length).expect("valid length").collect()
}

fn continuity<const D: usize>(r: &mut Report, length: f64) {
    let c = CubeCurve::<D>::class_c(Direction::golden()).expect("valid");
    let segs = segments(&c, length);
    let mut gap: f64 = 0.0;
    for w in segs.windows(2) {
        gap = gap.max((w[0].b - w[1].a).amax());
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &segs {
        for p in [s.a, s.b] {
            lo = lo.min(p.min());
            hi = hi.max(p.max());
        }
    }
    let mut buf = vec![SVector::<f64, D>::zeros(); 1 << 18];
    c.fill_samples(length / buf.len() as f64, 0, &mut buf)
        .expect("valid");
    for p in &buf {
        lo = lo.min(p.min());
        hi = hi.max(p.max());
    }
    r.claim(
        &format!("class C is continuous (d = {D}, L = {length:e}, {} segments): largest jump between segments", segs.len()),
        "section 3, Fig. 1, Theorem 2/3",
        format!("{gap:e}"),
        "= 0".into(),
        gap == 0.0,
    );
    r.claim(
        &format!(
            "class C stays in the cube (d = {D}): coordinate range over polyline and 2^18 samples"
        ),
        "section 3",
        format!("[{lo}, {hi}]"),
        "within [0, 1]".into(),
        lo >= 0.0 && hi <= 1.0,
    );
}

fn box_fractions<const D: usize>(r: &mut Report, lengths: &[f64]) {
    let boxes = random_boxes::<D>(1000, 2026);
    for class in [Class::A, Class::B, Class::C] {
        let c = CubeCurve::<D>::with_class(Direction::golden(), class).expect("valid");
        let mut errs = Vec::new();
        for &l in lengths {
            errs.push(worst_box_error(&segments(&c, l), &boxes, Par::Auto));
        }
        let shrinking = errs.windows(2).all(|w| w[1] < 0.6 * w[0]);
        let list = lengths
            .iter()
            .zip(&errs)
            .map(|(l, e)| format!("L={l:e}: {e:.2e}"))
            .collect::<Vec<_>>()
            .join("; ");
        let last = *errs.last().expect("lengths");
        let limit = 20.0 / lengths.last().expect("lengths");
        r.claim(
            &format!("class {class:?}, d = {D}: worst |l/L - vol| over 1000 random boxes is small"),
            "eq. 8, Theorems 1-3",
            format!("{last:.3e} at L = {:e}", lengths.last().expect("lengths")),
            format!("< 20/L = {limit:.1e}"),
            last < limit,
        );
        r.claim(
            &format!("class {class:?}, d = {D}: the worst box error shrinks as L grows (each step x10 in L cuts it by > 40%)"),
            "eq. 9-10",
            list,
            "ratio < 0.6 per decade".into(),
            shrinking,
        );
    }
}

fn theorem4(r: &mut Report, quick: bool) {
    let dir = Direction::<2>::golden();
    let approx = best_rational_approximations(&dir, if quick { 400 } else { 1000 }).expect("valid");
    let best = approx.last().expect("convergents");
    let rat = best.direction;
    let rules = *Class::A.rules::<2>().as_ref().expect("2D");
    let period = rat.closed_length(&rules);
    // A generic start point, so no two wall events coincide.
    let x0 = SVector::from([0.3, 0.2]);
    let rc = CubeCurve::class_a(rat.direction())
        .and_then(|c| c.with_start(x0))
        .expect("valid");
    let ic = CubeCurve::class_a(dir)
        .and_then(|c| c.with_start(x0))
        .expect("valid");
    // (i) The rational curve closes after exactly its computed length.
    let back = (rc.position(period) - rc.position(0.0))
        .abs()
        .map(|v| v.min(1.0 - v))
        .max();
    let events = rc.polyline(period).expect("valid").count() as u64 - 1;
    let expected: u64 = rat.wall_events(&rules).iter().sum();
    r.claim(
        &format!(
            "rational direction {:?} (convergent of the golden slope, q = {}) closes after its computed length {period:.6}: |C(T) - C(0)| and wall events in one period",
            rat.integers(),
            best.q
        ),
        "Theorem 4",
        format!("{back:.1e}; {events} events (expected T|n_1| + T|n_2| = {expected})"),
        "< 1e-9; equal".into(),
        back < 1e-9 && events == expected,
    );
    let boxes = random_boxes::<2>(1000, 7);
    let mut worst_ratio: f64 = 1.0;
    let mut list = Vec::new();
    for frac in [0.125, 0.25, 0.5, 0.75, 0.9] {
        let l = frac * period;
        let e_rat = worst_box_error(&segments(&rc, l), &boxes, Par::Auto);
        let e_irr = worst_box_error(&segments(&ic, l), &boxes, Par::Auto);
        let ratio = (e_rat / e_irr).max(e_irr / e_rat);
        worst_ratio = worst_ratio.max(ratio);
        list.push(format!("L={l:.0}: {e_rat:.2e} vs {e_irr:.2e}"));
    }
    r.claim(
        "up to its period the rational curve covers like the irrational one: worst box error, rational vs irrational",
        "Theorem 4, eq. 17",
        list.join("; "),
        "within 10% of each other".into(),
        worst_ratio <= 1.1,
    );
    let e1 = worst_box_error(&segments(&rc, period), &boxes, Par::Auto);
    let e1_irr = worst_box_error(&segments(&ic, period), &boxes, Par::Auto);
    r.claim(
        "at exactly one period the closed rational curve is at least as uniform as the irrational one",
        "Theorem 4",
        format!("{e1:.2e} vs {e1_irr:.2e}"),
        "rational <= irrational".into(),
        e1 <= e1_irr,
    );
    let e10 = worst_box_error(&segments(&rc, 10.0 * period), &boxes, Par::Auto);
    r.claim(
        "beyond its period the rational curve only retraces itself: worst box error at 10 periods equals the 1-period value",
        "Theorem 4 (N ~ q)",
        format!("{e10:.6e} vs {e1:.6e}"),
        "relative difference < 1e-6".into(),
        ((e10 - e1) / e1).abs() < 1e-6,
    );
}

/// Run the section.
pub fn run(r: &mut Report, quick: bool) {
    r.section("Curves in the unit cube (paper section 3)");
    let l = if quick { 1e3 } else { 1e5 };
    continuity::<2>(r, l);
    continuity::<3>(r, l);
    continuity::<8>(r, l / 10.0);
    let cases = [
        (0.5, 0.2, 0.5f64),
        (0.3, 0.7, 1.1),
        (0.9, 0.9, 0.2),
        (0.2, 0.05, 0.4),
        (0.6, 0.2, 0.5),
    ];
    let worst = cases
        .iter()
        .map(|&(a, b, phi)| (eq15_average_length(a, b, phi, 20_000) - a * b).abs())
        .fold(0.0, f64::max);
    r.claim(
        "lines of slope tan(phi) through [0,a]x[0,b] have average common length ab (5 boxes/angles, 2 x 20000 lines each)",
        "eq. 11-15",
        format!("max |measured - ab| = {worst:.1e}"),
        "< 1e-7".into(),
        worst < 1e-7,
    );
    let closed = (eq15_closed_form(0.6, 0.2, 0.5) - 0.12).abs();
    r.claim(
        "closed forms I1 sin(phi) + (I2 + I3) cos(phi) = ab (case b/a <= tan phi, b < 1 - tan phi)",
        "eq. 11-13, 15",
        format!("{closed:.1e}"),
        "< 1e-15".into(),
        closed < 1e-15,
    );
    let lengths: &[f64] = if quick {
        &[100.0, 1000.0]
    } else {
        &[100.0, 1000.0, 10000.0]
    };
    box_fractions::<2>(r, lengths);
    box_fractions::<3>(
        r,
        if quick {
            &[100.0, 1000.0]
        } else {
            &[100.0, 1000.0, 10000.0]
        },
    );
    theorem4(r, quick);
}
