//! Two results of the paper about the unit-square curves that the verify
//! report had not reproduced: the remark opening the proof of Theorem 2
//! (Theorem 1 holds for every box `[c, a] x [d, b]`, not only the anchored
//! ones: the extreme discrepancy) and condition 1 of Definition 1 (the
//! curve is S-filling: its covering radius falls to 0); docs/MATH.md 2.8.

use crate::discrepancy::loglog_slope;
use crate::report::Report;
use ldcurves::boxes::to_polyline;
use ldcurves::cube::{Class, CubeCurve, Direction, Segment};
use ldcurves::discrepancy::curve::{curve_extreme_exact_2d, CurveOptions};
use ldcurves::discrepancy::dispersion::{dispersion, DispersionOptions};
use ldcurves::discrepancy::{Budget, PointSet};
use nalgebra::SVector;

fn segments(c: &CubeCurve<2>, l: f64) -> Vec<Segment<2>> {
    c.polyline(l).expect("valid length").collect()
}

/// Theorem 2's remark: the exact extreme discrepancy (eq. 8 over every
/// axis-parallel box) of one class at the lengths of `star` (pairs
/// `(L, exact star discrepancy)` from the star claims), against two bounds
/// that hold for every curve and are computed from other quantities:
///
/// * `D* <= D_ext <= 4 D*`: the anchored boxes are boxes, and the count
///   `l/L - vol` of `[c, a] x [d, b]` is the alternating sum of the four
///   anchored boxes at its corners (`2^d D*` in `d = 2`);
/// * `D_ext >= 1/(4L)`: a square of side `w` placed along a straight piece
///   of the curve holds a length of at least `w`, so `l/L - vol >= w/L - w^2`,
///   largest at `w = 1/(2L)` (every piece here is longer than `1/L`).
///
/// The rate is the star claim's: `-1.25 < k < -0.8` for the log-log slope
/// (eq. 10's `log^(3+e) L / L` is slower than `L^-1` by a power of `log L`;
/// a random curve's `L^-1/2` lies far outside).
pub fn theorem2_remark(r: &mut Report, class: Class, star: &[(f64, f64)], max_len: f64) {
    let c = CubeCurve::<2>::with_class(Direction::golden(), class).expect("valid");
    let mut pts = Vec::new();
    let mut ok = true;
    let mut txt = Vec::new();
    for &(l, dstar) in star.iter().filter(|p| p.0 <= max_len) {
        crate::report::progress(&format!(
            "curve extreme discrepancy, class {class:?}, L = {l}"
        ));
        let p = to_polyline(&segments(&c, l)).expect("valid polyline");
        let o = CurveOptions {
            budget: Budget::unlimited(),
            ..CurveOptions::default()
        };
        let b = curve_extreme_exact_2d(&p, &o).expect("exact 2D");
        let d = b.upper;
        ok &= b.exact && b.upper - b.lower <= 1e-15;
        let lower = dstar.max(0.25 / l);
        ok &= d >= lower * (1.0 - 1e-12) && d <= 4.0 * dstar * (1.0 + 1e-12);
        txt.push(format!(
            "L={l}: {d:.3e} in [{lower:.3e}, {:.3e}]",
            4.0 * dstar
        ));
        pts.push((l, d));
    }
    let k = loglog_slope(&pts);
    ok &= k > -1.25 && k < -0.8;
    r.claim(
        &format!("Theorem 2's remark, class {class:?}: the exact extreme discrepancy (every box [c, a] x [d, b]) decays like L^k as the star discrepancy does, and lies between the bounds every curve obeys"),
        "proof of Theorem 2 (the remark: Theorem 1 for generic rectangles), eqs. 8-10; docs/MATH.md 2.8",
        format!("k = {k:.3}; {}", txt.join("; ")),
        "max(D*, 1/(4L)) <= D_ext <= 4 D* (inclusion-exclusion over the 4 anchored corners); -1.25 < k < -0.8 (the star claim's rate)".into(),
        ok,
    );
}

/// The distance from `p` to the segment `s`.
fn seg_dist(p: &SVector<f64, 2>, s: &Segment<2>) -> f64 {
    let ab = s.b - s.a;
    let t = ((p - s.a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (s.a + t * ab)).norm()
}

/// `[lower, upper]` of the covering radius of `segs` from a grid of
/// `g x g` cell centres, each with its distance to every segment (brute
/// force): the largest is a lower bound, plus the half-diagonal `h/sqrt 2`
/// an upper bound (the distance to a set is 1-Lipschitz).
fn grid_bracket(segs: &[Segment<2>], g: usize) -> (f64, f64) {
    let h = 1.0 / g as f64;
    let mut gmax: f64 = 0.0;
    for i in 0..g {
        for j in 0..g {
            let p = SVector::<f64, 2>::new((i as f64 + 0.5) * h, (j as f64 + 0.5) * h);
            let d = segs
                .iter()
                .map(|s| seg_dist(&p, s))
                .fold(f64::INFINITY, f64::min);
            gmax = gmax.max(d);
        }
    }
    (gmax, gmax + h * std::f64::consts::FRAC_1_SQRT_2)
}

/// The exact (Voronoi) dispersion of points of the unit square, and the
/// point attaining it.
fn exact_dispersion(rows: &[[f64; 2]]) -> (f64, [f64; 2]) {
    let o = DispersionOptions {
        budget: Budget::unlimited(),
        ..DispersionOptions::default()
    };
    let disp = dispersion(&PointSet::from_rows(rows).expect("in the square"), &o).expect("2D");
    (disp.bounds.upper, [disp.point[0], disp.point[1]])
}

/// `[lower, upper]` of the covering radius of the curve `c` of length `l`
/// from samples every `ds` along it: their exact dispersion is an upper
/// bound (the samples lie on the curve), less `ds` a lower bound (every
/// curve point is within `ds` of a sample: `ds / 2` along the curve, but a
/// point just before a wrap has its other neighbour across the square),
/// and so is the distance from its witness point to the segments (brute
/// force).
fn sample_bracket(c: &CubeCurve<2>, l: f64, ds: f64, segs: &[Segment<2>]) -> (f64, f64) {
    let n = (l / ds).floor() as usize + 1;
    let mut buf = vec![SVector::<f64, 2>::zeros(); n];
    c.fill_samples(ds, 0, &mut buf).expect("valid step");
    let rows: Vec<[f64; 2]> = buf.iter().map(|p| [p[0], p[1]]).collect();
    let (rs, x) = exact_dispersion(&rows);
    let w = SVector::<f64, 2>::from(x);
    let dw = segs
        .iter()
        .map(|s| seg_dist(&w, s))
        .fold(f64::INFINITY, f64::min);
    (dw.max(rs - ds), rs)
}

/// Definition 1, condition 1 (`C` is S-filling) for the unit-square
/// curves every fair surface curve is the image of: the covering radius
/// `r(L) = sup_x dist(x, C_L)` certified from two sides by two independent
/// computations, which must overlap: the samples' exact dispersion
/// ([`sample_bracket`]) and a brute-force grid ([`grid_bracket`]).
///
/// The thresholds: `r >= ((L^2 + pi)^(1/2) - L) / pi` (the `r`-neighbourhood
/// of a polyline of length `L` has area at most `2 r L + pi r^2` and must
/// cover the unit square), and the radius must fall like `L^-1/2` at least
/// (`r(L_max) / r(L_min) < (L_min / L_max)^(1/2)`): halfway in the exponent
/// between a curve that stops filling (`L^0`, the control: a rational
/// direction closes after a finite length) and the fastest any curve can
/// fill (`L^-1`, the area bound); for the golden direction the
/// three-distance theorem gives `L^-1` in the limit (the strands' spacing
/// stays within `phi^2 = 2.62` of its mean), and at the lengths measured
/// `r L` lies between 0.8 and 2.1.
pub fn definition1(r: &mut Report, class: Class, lengths: &[f64]) {
    let c = CubeCurve::<2>::with_class(Direction::golden(), class).expect("valid");
    let (mut ok, mut txt, mut rs) = (true, Vec::new(), Vec::new());
    for &l in lengths {
        crate::report::progress(&format!("covering radius, class {class:?}, L = {l}"));
        let segs = segments(&c, l);
        // ds at most 10 % of the area bound ~ 1/(2L); the grid's h / sqrt 2 about 1/(57 L^(1/2))
        let s = sample_bracket(&c, l, 0.05 / l, &segs);
        let g = grid_bracket(&segs, (40.0 * l.sqrt()).ceil() as usize);
        let (lo, up) = (s.0.max(g.0), s.1.min(g.1));
        let area = ((l * l + std::f64::consts::PI).sqrt() - l) / std::f64::consts::PI;
        ok &= lo <= up * (1.0 + 1e-12) && lo >= area;
        txt.push(format!(
            "L={l}: r in [{lo:.3e}, {up:.3e}] (r L = {:.2}; area bound {area:.2e})",
            up * l
        ));
        rs.push((lo, up));
    }
    let (l0, l1) = (lengths[0], lengths[lengths.len() - 1]);
    let fall = rs[rs.len() - 1].1 / rs[0].0;
    let need = (l0 / l1).sqrt();
    ok &= fall < need;
    // the control: slope 1/2 closes after length sqrt 5 (class A) or 2 sqrt 5
    let rational = Direction::new(SVector::from([1.0, 0.5])).expect("valid");
    let cc = CubeCurve::<2>::with_class(rational, class).expect("valid");
    // its radius stays near 0.1: the grid alone brackets it to 0.002
    let (c0, c1) = (
        grid_bracket(&segments(&cc, l0), 400),
        grid_bracket(&segments(&cc, l1), 400),
    );
    let control = c1.0 / c0.1;
    r.claim(
        &format!("Definition 1 (1), class {class:?}: the curve is S-filling, its covering radius r falls with L at the area bound's rate (r L of order 1; r certified by two independent computations); a rational direction stops filling"),
        "Definition 1, condition 1; docs/MATH.md 2.8",
        format!("{}; r(L max) / r(L min) <= {fall:.3} (control slope 1/2: >= {control:.3})", txt.join("; ")),
        format!("the two brackets overlap; r >= the area bound; r(L max)/r(L min) < (L min/L max)^(1/2) = {need:.3}"),
        ok && control >= need,
    );
}

/// `[lower, upper]` of the covering radius, in the surface's normalised
/// parameters `[0, 1]^2`, of the fair curve `c` up to cube arc length `t`
/// (the set of points does not depend on the parametrisation), from `n`
/// samples at equal steps of cube arc: their exact dispersion is an upper
/// bound, less `delta` (the largest step between consecutive samples,
/// each coordinate taken modulo 1 across a seam) a lower bound. Also the
/// witness point of the dispersion.
fn fair_bracket(c: &Fair, t: f64, n: usize) -> ((f64, f64), [f64; 2]) {
    let (rows, delta) = fair_samples(c, t, n);
    let (up, x) = exact_dispersion(&rows);
    ((up - delta, up), x)
}

type Fair = ldcurves::fair::FairCurve<ldcurves::dynamic::AnyMetric<2>, 2>;

/// `n + 1` samples of `c` at equal steps of cube arc up to `t`, and the
/// largest step between consecutive ones (each coordinate modulo 1).
fn fair_samples(c: &Fair, t: f64, n: usize) -> (Vec<[f64; 2]>, f64) {
    let rows: Vec<[f64; 2]> = (0..=n)
        .map(|k| {
            let p = c.params_at_cube_arc(t * k as f64 / n as f64);
            [p[0], p[1]]
        })
        .collect();
    let wrap = |d: f64| d.abs().min(1.0 - d.abs());
    let delta = rows
        .windows(2)
        .map(|w| wrap(w[1][0] - w[0][0]).hypot(wrap(w[1][1] - w[0][1])))
        .fold(0.0, f64::max);
    (rows, delta)
}

/// Definition 1, condition 1, on a surface: the fair (length-fair) curve
/// of `space` along `ta` (the torus `a = 2, b = 1`, the sphere zone) fills it. Its covering radius in the
/// normalised parameters `(u, v)` ([`fair_bracket`]) must fall at least
/// like `L^-1/2` (the rule of [`definition1`]); the parametrisation is a
/// diffeomorphism of the closed square onto the surface, bi-Lipschitz, so
/// the covering radius on the surface falls at the same rate. The
/// control: the same surface along the rational direction `(1, 1/2)`,
/// whose cube curve closes, stops filling.
pub fn definition1_fair<M>(r: &mut Report, name: &str, space: &M, ta: [f64; 2], lengths: &[f64])
where
    M: ldcurves::metric::Metric<2> + Clone + Send + Sync + 'static,
{
    // lengths in cube arc (the fair curve's Riemannian speed is constant,
    // so its length is proportional); the Riemannian length reported
    let build =
        |alpha: [f64; 2]| crate::spaces::curve(space, Some(alpha), false).expect("feasible");
    let c = build([ta[0], ta[1]]);
    // the radius in (u, v) is about 1 / t here: 20 t^2 samples keep delta near 5 % of it
    let fair: Vec<((f64, f64), f64)> = lengths
        .iter()
        .map(|&t| {
            crate::report::progress(&format!(
                "covering radius of the {name}'s fair curve, t = {t}"
            ));
            let l = c.length_at_cube_arc(t).expect("valid");
            (fair_bracket(&c, t, (20.0 * t * t) as usize).0, l)
        })
        .collect();
    let (l0, l1) = (lengths[0], lengths[lengths.len() - 1]);
    let fall = fair[fair.len() - 1].0 .1 / fair[0].0 .0;
    let need = (l0 / l1).sqrt();
    // the control closes after a cube arc of about 2.2: its radius at t0 (the
    // samples' dispersion, witness x0) against a lower bound at t1, the
    // distance from x0 to the samples up to t1 less their step
    let cc = build([1.0, 0.5]);
    let ((_, c0), x0) = fair_bracket(&cc, l0, 2000);
    let (rows, delta) = fair_samples(&cc, l1, 20_000);
    let c1 = rows
        .iter()
        .map(|p| (p[0] - x0[0]).hypot(p[1] - x0[1]))
        .fold(f64::INFINITY, f64::min)
        - delta;
    let control = c1 / c0;
    let txt: Vec<String> = lengths
        .iter()
        .zip(&fair)
        .map(|(t, ((lo, up), l))| {
            format!(
                "t={t} (L = {l:.1}): r in [{lo:.3e}, {up:.3e}] (r t = {:.2})",
                up * t
            )
        })
        .collect();
    r.claim(
        &format!("Definition 1 (1) on a surface: the {name}'s fair curve fills it; its covering radius in the normalised parameters (u, v) falls with the cube arc t (Riemannian length L proportional), the rational direction (1, 1/2) stops filling"),
        "Definition 1, condition 1; docs/MATH.md 2.8",
        format!("{}; r(t max) / r(t min) <= {fall:.3} (control: >= {control:.3})", txt.join("; ")),
        format!("0 < lower <= upper at every t; r(t max)/r(t min) < (t min/t max)^(1/2) = {need:.3}; the control's ratio >= that"),
        fair.iter().all(|&((lo, up), _)| lo > 0.0 && lo <= up) && fall < need && control >= need,
    );
}
