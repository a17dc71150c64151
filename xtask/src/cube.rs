//! Claims of the unit-cube section (paper section 3, Theorems 1-4, eq. 15).

use crate::report::Report;
use ldc_tests::reference::{chord_integral_error, chord_integrals, fold_reference};
use ldc_tests::{eq15_average_length, random_boxes};
use ldcurves::boxes::to_polyline;
use ldcurves::boxes::{length_in_box, worst_box_error};
use ldcurves::cube::{
    best_rational_approximations, Boundary, Class, CubeCurve, Direction, Segment,
};
use ldcurves::discrepancy::curve::{curve_bounds, curve_star_exact_2d, CurveMeasure};
use ldcurves::discrepancy::{Budget, CurveOptions};
use ldcurves::fair::measure::Region;
use ldcurves::prelude::Par;
use nalgebra::SVector;

fn segments<const D: usize>(c: &CubeCurve<D>, length: f64) -> Vec<Segment<D>> {
    c.polyline(length).expect("valid length").collect()
}

/// Positions and polyline vertices of class C against an exact
/// fixed-point fold (docs/MATH.md section 1.4), which shares no code with
/// the curve: samples up to `s = 1e9`, and the vertices of the polyline of
/// length `length` (every one up to 20,000, evenly thinned beyond).
fn positions<const D: usize>(r: &mut Report, length: f64) {
    let c = CubeCurve::<D>::class_c(Direction::golden()).expect("valid");
    let a = c.direction().vector().as_slice().to_vec();
    let x0 = c.start().as_slice().to_vec();
    let reflect: Vec<bool> = c.rules().iter().map(|b| *b == Boundary::Reflect).collect();
    // worst error / the tolerance 1e-15 + 1e-24 s of docs/MATH.md 1.4
    let mut worst: f64 = 0.0;
    let cases: [(u64, f64); 5] = [
        (1, 0.37),
        (1000, 0.01),
        (1_000_000, 1.0),
        (123_456_789, 1.0),
        (999_999_937, 1.000_000_1),
    ];
    for &(n, ds) in &cases {
        let mut buf = [SVector::<f64, D>::zeros(); 16];
        c.fill_samples(ds, n, &mut buf).expect("valid");
        for (j, x) in buf.iter().enumerate() {
            let m = n + j as u64;
            let want = fold_reference(&a, &x0, &reflect, m, ds);
            let tol = 1e-15 + 1e-24 * m as f64 * ds;
            for i in 0..D {
                worst = worst.max((x[i] - want[i]).abs() / tol);
            }
        }
    }
    r.claim(
        &format!("class C positions (d = {D}, 80 samples at s up to 1e9) against an exact fixed-point fold (2^-256, big integers): worst error in units of the promised 1e-15 + 1e-24 s"),
        "section 3, docs/MATH.md sections 1.1, 1.4",
        format!("{worst:.2}"),
        "<= 1 (double-double phase: a few ulps plus s 2^-104)".into(),
        worst <= 1.0,
    );
    let segs = segments(&c, length);
    let every = segs.len().div_ceil(20_000).max(1);
    let (mut vworst, mut checked): (f64, usize) = (0.0, 0);
    for s in segs.iter().step_by(every) {
        for (p, at) in [(s.a, s.s0), (s.b, s.s1)] {
            let want = fold_reference(&a, &x0, &reflect, 1, at);
            // the vertex is where the fold of the f64 arc length `at` is,
            // up to the roundings of the event time behind `at` (a few
            // ulps, <= 4 eps s, times |u_i| <= 1)
            let tol = 1e-15 + 1e-24 * at + 4.0 * f64::EPSILON * at;
            for i in 0..D {
                vworst = vworst.max((p[i] - want[i]).abs() / tol);
            }
            checked += 1;
        }
    }
    r.claim(
        &format!("class C polyline (d = {D}, L = {length:e}, {} segments): {checked} vertices against the exact fold at their arc length (a wrong fold or a swapped reflection moves them by O(1))", segs.len()),
        "section 3, Fig. 1; docs/MATH.md sections 1.1-1.2",
        format!("worst {vworst:.2} of the tolerance"),
        "<= 1 (tolerance 1e-15 + 1e-24 s + 4 eps s)".into(),
        vworst <= 1.0,
    );
}

/// `log^2 L / L`, the rate of Theorems 1-3 (without the `e`).
fn envelope(l: f64) -> f64 {
    l.ln().powi(2) / l
}

/// A bound of the random boxes' worst error at length `l`: a box is a
/// signed sum of `2^d` anchored boxes, so its error is at most `2^d` times
/// the star discrepancy; in 2D the exact star discrepancy (the sweep of
/// docs/MATH.md 2.6), in 3D the certified upper bound of the branch and
/// bound (section 2.5; gap 1e-3, at most 4e6 cells: an inexact result's
/// upper bound is still an upper bound).
fn box_bound<const D: usize>(segs: &[Segment<D>]) -> Result<(f64, String), String> {
    let p = to_polyline(segs).map_err(|e| e.to_string())?;
    let (b, what) = if D == 2 {
        let o = CurveOptions {
            budget: Budget::unlimited(),
            ..CurveOptions::default()
        };
        (
            curve_star_exact_2d(&p, &o).map_err(|e| e.to_string())?,
            "exact star",
        )
    } else {
        let o = CurveOptions {
            gap: 1e-3,
            budget: Budget::work(4_000_000),
            ..CurveOptions::default()
        };
        (
            curve_bounds(&p, CurveMeasure::Star, &o).map_err(|e| e.to_string())?,
            "certified upper bound of the star",
        )
    };
    Ok((
        (1u32 << D) as f64 * b.upper,
        format!("2^{D} x {what} discrepancy {:.3e}", b.upper),
    ))
}

fn box_fractions<const D: usize>(r: &mut Report, lengths: &[f64], bound_at: f64) {
    let boxes = random_boxes::<D>(1000, 2026);
    for class in [Class::A, Class::B, Class::C] {
        let c = CubeCurve::<D>::with_class(Direction::golden(), class).expect("valid");
        let mut errs = Vec::new();
        for &l in lengths {
            errs.push(worst_box_error(&segments(&c, l), &boxes, Par::Auto));
        }
        let list = lengths
            .iter()
            .zip(&errs)
            .map(|(l, e)| format!("L={l:e}: {e:.2e}"))
            .collect::<Vec<_>>()
            .join("; ");
        let k = lengths
            .iter()
            .position(|&l| l.to_bits() == bound_at.to_bits())
            .unwrap_or(0);
        match box_bound(&segments(&c, bound_at)) {
            Ok((bound, what)) => r.claim(
                &format!("class {class:?}, d = {D}: worst |l/L - vol| over 1000 random boxes at L = {bound_at:e} is within 2^d times the curve's star discrepancy (every box is a signed sum of 2^d anchored ones)"),
                "eq. 8, Theorems 1-3",
                format!("{:.3e}", errs[k]),
                format!("<= {bound:.3e} ({what})"),
                errs[k] <= bound,
            ),
            Err(e) => r.claim(
                &format!("class {class:?}, d = {D}: the discrepancy bound ran"),
                "eq. 8",
                e,
                "no error".into(),
                false,
            ),
        }
        // from the shortest to the longest length the error must fall at
        // least as fast as the theorems' bound log^2 L / L (an O-bound: a
        // single step of the worst of 1000 boxes may fall more slowly)
        let (e0, e1) = (errs[0], errs[errs.len() - 1]);
        let (l0, l1) = (lengths[0], lengths[lengths.len() - 1]);
        let (got, allowed) = (e1 / e0, envelope(l1) / envelope(l0));
        let shrinking = got < allowed;
        r.claim(
            &format!("class {class:?}, d = {D}: the worst box error falls at least as fast as log^2 L / L from L = {l0} to {l1}"),
            "Theorems 1-3 (rate O(log^(2+e) L / L)), eq. 10",
            format!("{list}; ratio {got:.4}"),
            format!("ratio < {allowed:.4} (log^2 L / L over the same range)"),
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
    // Both curves start at x0 and fold (1-Lipschitz per axis) lines whose
    // unit directions differ by du: at arc length s <= l they are within
    // eps = l |du|_inf (torus distance). Where the irrational curve is
    // farther than eps from a box's boundary, both are on the same side, so
    // |l_rat(B) - l_irr(B)| <= the irrational curve's length in the eps-band
    // around the boundary: the difference of the two worst errors is at
    // most the largest band length / l (a bound measured, not assumed).
    let du = (rc.unit_direction() - ic.unit_direction()).amax();
    let mut ok = true;
    let mut list = Vec::new();
    for frac in [0.125, 0.25, 0.5, 0.75, 0.9] {
        let l = frac * period;
        let irr = segments(&ic, l);
        let e_rat = worst_box_error(&segments(&rc, l), &boxes, Par::Auto);
        let e_irr = worst_box_error(&irr, &boxes, Par::Auto);
        let eps = l * du + 1e-12;
        let band = boxes
            .iter()
            .map(|b| band_length(&irr, b, eps) / l)
            .fold(0.0, f64::max);
        ok &= (e_rat - e_irr).abs() <= band;
        list.push(format!(
            "L={l:.0}: {e_rat:.4e} vs {e_irr:.4e} (|diff| {:.1e} <= {band:.1e})",
            (e_rat - e_irr).abs()
        ));
    }
    r.claim(
        &format!("up to its period the rational curve covers like the irrational one: worst box error, rational vs irrational (|du| = {du:.1e})"),
        "Theorem 4, eq. 17",
        list.join("; "),
        "|diff| <= the irrational curve's length fraction within l |du| of a box boundary (largest over the boxes)".into(),
        ok,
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
    // A coarser convergent retraces itself after its shorter period: at the
    // fine one's period it has run several periods and stopped improving.
    let coarse = approx
        .iter()
        .rev()
        .find(|c| 3 * c.q <= best.q)
        .unwrap_or(&approx[0]);
    let cperiod = coarse.direction.closed_length(&rules);
    let cc = CubeCurve::class_a(coarse.direction.direction())
        .and_then(|c| c.with_start(x0))
        .expect("valid");
    let e_coarse = worst_box_error(&segments(&cc, period), &boxes, Par::Auto);
    let factor = (period / cperiod).sqrt();
    r.claim(
        &format!("beyond its period a rational curve stops improving: the coarser convergent q = {} (period {cperiod:.1}) run to the q = {} period {period:.1} ({:.1} of its periods) against the q = {} curve there", coarse.q, best.q, period / cperiod, best.q),
        "Theorem 4 (N ~ q)",
        format!("coarse {e_coarse:.3e} vs fine {e1:.3e} (ratio {:.1})", e_coarse / e1),
        format!("ratio > sqrt(T_fine / T_coarse) = {factor:.2} (the closed curves' errors fall at least like T^-1/2 from period to period)"),
        e_coarse > factor * e1,
    );
}

/// Length of the polyline within `eps` (per axis, on the torus: both axes
/// wrap) of the boundary of box `b`: the length in `b` enlarged by `eps`
/// (wrapped) minus the length in `b` shrunk by `eps`.
fn band_length(segs: &[Segment<2>], b: &Region<2>, eps: f64) -> f64 {
    let (lo, hi) = (b.lo(), b.hi());
    // the enlarged interval per axis, as at most two pieces of [0, 1]
    let pieces = |i: usize| -> Vec<(f64, f64)> {
        let (a, z) = (lo[i] - eps, hi[i] + eps);
        if z - a >= 1.0 {
            vec![(0.0, 1.0)]
        } else if a < 0.0 {
            vec![(0.0, z), (1.0 + a, 1.0)]
        } else if z > 1.0 {
            vec![(a, 1.0), (0.0, z - 1.0)]
        } else {
            vec![(a, z)]
        }
    };
    let mut outer = 0.0;
    for &(x0, x1) in &pieces(0) {
        for &(y0, y1) in &pieces(1) {
            if let Ok(piece) = Region::new([x0, y0], [x1, y1]) {
                outer += length_in_box(segs, &piece);
            }
        }
    }
    let inner = if hi[0] - lo[0] > 2.0 * eps && hi[1] - lo[1] > 2.0 * eps {
        Region::new([lo[0] + eps, lo[1] + eps], [hi[0] - eps, hi[1] - eps])
            .map_or(0.0, |piece| length_in_box(segs, &piece))
    } else {
        0.0
    };
    outer - inner
}

/// Run the section.
pub fn run(r: &mut Report, quick: bool) {
    r.section("Curves in the unit cube (paper section 3)");
    let l = if quick { 1e3 } else { 1e5 };
    positions::<2>(r, l);
    positions::<3>(r, l);
    positions::<8>(r, l / 10.0);
    let cases = [
        (0.5, 0.2, 0.5f64),
        (0.3, 0.7, 1.1),
        (0.9, 0.9, 0.2),
        (0.2, 0.05, 0.4),
        (0.6, 0.2, 0.5),
    ];
    // midpoint rule over n lines: the measured average misses ab by at most
    // (sin + cos) h^2 / (sin cos) (chord_integral_error per edge)
    let n = 20_000;
    let (mut worst, mut limit) = (0.0_f64, f64::INFINITY);
    for &(a, b, phi) in &cases {
        let e = (eq15_average_length(a, b, phi, n) - a * b).abs();
        let bound = (phi.sin() + phi.cos()) * chord_integral_error(phi, n) + 1e-14;
        worst = worst.max(e / bound);
        limit = limit.min(bound);
    }
    r.claim(
        "lines of slope tan(phi) through [0,a]x[0,b] have average common length ab (5 boxes/angles, 2 x 20000 lines each, clipped by the library)",
        "eq. 15",
        format!("worst |measured - ab| = {worst:.2} of the midpoint-rule bound"),
        format!("<= 1 (bound (sin + cos) h^2 / (sin cos) + 1e-14, at least {limit:.1e})"),
        worst <= 1.0,
    );
    // eqs. 11 and 12 separately against the chord integrals (the case
    // b/a <= tan phi, b < 1 - tan phi), clipped without the library
    let mut txt = Vec::new();
    let mut ok = [true; 2];
    for &(a, b, phi) in &[(0.6, 0.2, 0.5f64), (0.5, 0.2, 0.5), (0.9, 0.1, 0.3)] {
        let (sn, cs) = (phi.sin(), phi.cos());
        assert!(
            b / a <= phi.tan() && b < 1.0 - phi.tan(),
            "the paper's case"
        );
        let (i1, i2) = chord_integrals(a, b, phi, n);
        let (e1, e2) = (
            (i1 - (a * b / sn - b * b * cs / (2.0 * sn * sn))).abs(),
            (i2 - b * b / (2.0 * sn)).abs(),
        );
        let tol = chord_integral_error(phi, n) + 1e-14;
        ok[0] &= e1 <= tol;
        ok[1] &= e2 <= tol;
        txt.push(format!(
            "({a}, {b}, {phi}): I1 {e1:.1e}, I2 {e2:.1e} (bound {tol:.1e})"
        ));
    }
    r.claim(
        "eq. 11: int_0^1 l_bottom(x) dx = ab / sin phi - b^2 cos phi / (2 sin^2 phi), against the midpoint rule over 20000 clipped chords",
        "eq. 11 (Fig. 2)",
        txt.join("; "),
        "<= h^2 / (sin phi cos phi) + 1e-14 (4 kinks, slope <= 1/(sin cos))".into(),
        ok[0],
    );
    r.claim(
        "eq. 12: int_0^1 l_left(y) dy = b^2 / (2 sin phi), against the same chords from the left edge",
        "eq. 12 (Fig. 2)",
        "the same runs (above)".into(),
        "<= h^2 / (sin phi cos phi) + 1e-14".into(),
        ok[1],
    );
    let lengths: &[f64] = if quick {
        &[100.0, 1000.0]
    } else {
        &[100.0, 1000.0, 10000.0]
    };
    // the discrepancy bound at L = 1000 in 2D, 100 in 3D (the certified
    // bounds grow fast with the segment count)
    box_fractions::<2>(r, lengths, 1000.0);
    box_fractions::<3>(r, lengths, 100.0);
    theorem4(r, quick);
}
