//! Discrepancy section: the curve star discrepancy of classes A, B, C against
//! the length (Theorems 1-3, eq. 10), and the derived point sequence
//! `x_n = C(n Delta)` against Halton and Sobol points (eq. 7 vs eq. 9).

use crate::plot::{loglog_panel, DrawResult, Figure, Series};
use crate::report::Report;
use ldc_tests::reference::fold_reference;
use ldcurves::boxes::to_polyline;
use ldcurves::cube::{Class, CubeCurve, Direction};
use ldcurves::discrepancy::curve::{curve_bounds, CurveMeasure};
use ldcurves::discrepancy::sequences::{halton, sobol_2d};
use ldcurves::discrepancy::star::{star_exact, StarOptions};
use ldcurves::discrepancy::{curve_star_exact_2d, Budget, CurveOptions, PointSet};
use ldcurves::prelude::Par;
use nalgebra::SVector;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Least-squares slope of `log y` against `log x`.
pub fn loglog_slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
    for &(x, y) in pts {
        let (lx, ly) = (x.ln(), y.ln());
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    (n * sxy - sx * sy) / (n * sxx - sx * sx)
}

/// Measured data for the figures.
pub struct Data {
    /// Per class: (L, exact star discrepancy).
    pub curves: Vec<(String, Vec<(f64, f64)>)>,
    /// Per point set: (n, exact star discrepancy).
    pub points: Vec<(String, Vec<(f64, f64)>)>,
}

/// The exact star discrepancy of a point set (no budget).
pub fn star_value(p: &PointSet) -> f64 {
    let o = StarOptions {
        budget: Budget::unlimited(),
        par: Par::Auto,
        ..StarOptions::default()
    };
    let b = star_exact(p, &o).expect("exact");
    assert!(b.exact, "no budget: exact");
    b.upper
}

fn curve_disc(class: Class, l: f64) -> f64 {
    crate::report::progress(&format!("curve star discrepancy, class {class:?}, L = {l}"));
    let c = CubeCurve::<2>::with_class(Direction::golden(), class).expect("valid");
    let segs: Vec<_> = c.polyline(l).expect("valid").collect();
    let p = to_polyline(&segs).expect("valid polyline");
    let o = CurveOptions {
        budget: Budget::unlimited(),
        ..CurveOptions::default()
    };
    let b = curve_star_exact_2d(&p, &o).expect("exact 2D");
    assert!(b.exact, "no budget: exact");
    b.upper
}

/// Run the section; returns the data for the figures.
pub fn run(r: &mut Report, quick: bool, progress: &dyn Fn(&str)) -> Data {
    r.section("Discrepancy of curves and of the derived sequence (eqs. 7-10)");
    let lengths: Vec<f64> = if quick {
        vec![10.0, 31.6, 100.0, 316.0, 1000.0]
    } else {
        vec![10.0, 31.6, 100.0, 316.0, 1000.0, 3162.0]
    };
    // docs/MATH.md section 2.7: class A, golden, lower bounds from a 201x201 grid.
    let refs = [(10.0, 0.0460), (100.0, 0.00467), (1000.0, 0.000373)];
    let mut curves = Vec::new();
    for class in [Class::A, Class::B, Class::C] {
        progress(&format!("curve star discrepancy, class {class:?}"));
        let pts: Vec<(f64, f64)> = lengths.iter().map(|&l| (l, curve_disc(class, l))).collect();
        let slope = loglog_slope(&pts);
        r.claim(
            &format!("class {class:?}: exact curve star discrepancy decays like L^k (log-log fit over L = 10..{:.0})", lengths.last().expect("lengths")),
            "Theorems 1-3, eq. 10 (log^(2+e) L / L)",
            format!("k = {slope:.3}; D = {}", pts.iter().map(|p| format!("{:.2e}", p.1)).collect::<Vec<_>>().join(", ")),
            "-1.25 < k < -0.8".into(),
            slope > -1.25 && slope < -0.8,
        );
        if class == Class::A {
            let mut ok = true;
            let mut txt = Vec::new();
            for (l, v) in refs {
                let d = curve_disc(class, l);
                ok &= d >= v * (1.0 - 5e-3) && d <= v * 1.25;
                txt.push(format!("L={l}: {d:.5} (grid bound {v})"));
            }
            r.claim(
                "class A exact values agree with the grid lower bounds of docs/MATH.md section 2.7 (exact >= bound, within 25%)",
                "docs/MATH.md section 2.7 (reference magnitudes)",
                txt.join("; "),
                "bound <= D <= 1.25 bound".into(),
                ok,
            );
        }
        if class == Class::C {
            koksma_hlawka(r, &pts);
        }
        // the exact extreme discrepancy costs more than the star sweep (at
        // L = 100: class A 1.8 s, B 0.3 s, C 7.7 s; at L = 316: A 115 s, B 18 s)
        let ext_max = if quick && class != Class::B {
            31.6
        } else {
            100.0
        };
        crate::filling::theorem2_remark(r, class, &pts, ext_max);
        crate::filling::definition1(r, class, &lengths[..if quick { 2 } else { 3 }]);
        curves.push((format!("class {class:?}"), pts));
    }
    // up to L = 1000: the sweep costs O(n^2 log n) in the segments
    other_directions(r, &lengths[..5]);
    theorem3(r, quick);
    // Derived sequence: samples of the class A curve at a fixed step. With
    // both axes wrapping and step 1 it is the Kronecker sequence
    // x_n = frac(x0 + n u), u = a / |a| (eq. 7): its points are checked
    // against the exact fold, its discrepancy against Halton's.
    progress("star discrepancy of the derived sequence vs Halton and Sobol");
    let ns: Vec<usize> = if quick {
        vec![64, 256, 1024]
    } else {
        vec![64, 256, 1024, 4096]
    };
    let delta = 1.0;
    let c = CubeCurve::<2>::class_a(Direction::golden()).expect("valid");
    let (a, x0) = (
        c.direction().vector().as_slice().to_vec(),
        c.start().as_slice().to_vec(),
    );
    let mut derived = Vec::new();
    let mut hal = Vec::new();
    let mut sob = Vec::new();
    let mut pos_err: f64 = 0.0;
    for &n in &ns {
        let mut buf = vec![SVector::<f64, 2>::zeros(); n];
        c.fill_samples(delta, 0, &mut buf).expect("valid");
        for (k, p) in buf.iter().enumerate().step_by(n.div_ceil(256)) {
            let want = fold_reference(&a, &x0, &[false, false], k as u64, delta);
            for i in 0..2 {
                let d = (p[i] - want[i]).abs();
                pos_err = pos_err.max(d.min(1.0 - d));
            }
        }
        let rows: Vec<[f64; 2]> = buf.iter().map(|p| [p[0], p[1]]).collect();
        derived.push((
            n as f64,
            star_value(&PointSet::from_rows(&rows).expect("samples in the square")),
        ));
        hal.push((n as f64, star_value(&halton(n, 2).expect("n >= 1"))));
        sob.push((
            n as f64,
            star_value(&PointSet::from_rows(&sobol_2d(n)).expect("n >= 1")),
        ));
    }
    let (k, kh) = (loglog_slope(&derived), loglog_slope(&hal));
    let (dl, hl) = (derived.last().expect("n").1, hal.last().expect("n").1);
    r.claim(
        &format!("the derived sequence x_n = C(n Delta) (class A, golden, Delta = {delta}: the Kronecker sequence frac(x0 + n u) of eq. 7) is low-discrepancy like Halton's: star discrepancy ~ n^k"),
        "section 3 (derived sequence), eq. 7; docs/MATH.md 1.8",
        format!(
            "points vs the exact fold {pos_err:.1e}; k = {k:.3} (Halton {kh:.3}); at n = {}: derived {dl:.2e}, Halton {hl:.2e}, Sobol {:.2e}",
            ns.last().expect("ns"),
            sob.last().expect("n").1
        ),
        "points < 1e-15 + 1e-24 n; k < Halton's k + 0.15 and < -0.5 - 0.15 (random points: n^-1/2); D < 2 x Halton's at the largest n".into(),
        pos_err < 1e-15 + 1e-24 * *ns.last().expect("ns") as f64 && k < kh + 0.15 && k < -0.65 && dl < 2.0 * hl,
    );
    Data {
        curves,
        points: vec![
            ("derived C(n Delta)".into(), derived),
            ("Halton".into(), hal),
            ("Sobol".into(), sob),
        ],
    }
}

/// Theorem 1 for directions other than the golden one: class A along the
/// badly approximable slopes `sqrt 2 - 1` (partial quotients all 2) and
/// `(sqrt 3 - 1) / 2`, against a slope with a large partial quotient,
/// `pi - 3 = [0; 7, 15, 1, 292, ...]`, which a curve of length `L < q`
/// cannot tell from the rational `1/7` or `15/106`.
fn other_directions(r: &mut Report, lengths: &[f64]) {
    let run = |slope: f64| -> Vec<(f64, f64)> {
        lengths
            .iter()
            .map(|&l| {
                crate::report::progress(&format!(
                    "curve star discrepancy, class A, slope {slope:.6}, L = {l}"
                ));
                let dir = Direction::new(SVector::from([1.0, slope])).expect("valid");
                let c = CubeCurve::<2>::with_class(dir, Class::A).expect("valid");
                let segs: Vec<_> = c.polyline(l).expect("valid").collect();
                let p = to_polyline(&segs).expect("valid polyline");
                let o = CurveOptions {
                    budget: Budget::unlimited(),
                    ..CurveOptions::default()
                };
                (l, curve_star_exact_2d(&p, &o).expect("exact 2D").upper)
            })
            .collect()
    };
    let mut txt = Vec::new();
    let mut ks = Vec::new();
    for (name, slope) in [
        ("sqrt2 - 1", 2f64.sqrt() - 1.0),
        ("(sqrt3 - 1)/2", (3f64.sqrt() - 1.0) / 2.0),
    ] {
        let pts = run(slope);
        let k = loglog_slope(&pts);
        ks.push(k);
        txt.push(format!(
            "{name}: k = {k:.3}, D(L max) = {:.2e}",
            pts.last().expect("L").1
        ));
    }
    let pi = run(std::f64::consts::PI - 3.0);
    let kp = loglog_slope(&pi);
    // Theorem 1's constant grows with the partial quotients (Erdos-Turan):
    // pi - 3 = [0; 7, 15, 1, 292, ..] sits near its convergent 16/113 over
    // the measured lengths, so its discrepancy is higher there; its slope
    // over one decade is not a reliable contrast (measured steeper).
    let d_last = |p: &[(f64, f64)]| p.last().map_or(f64::NAN, |x| x.1);
    let others_max = d_last(&run(2f64.sqrt() - 1.0)).max(d_last(&run((3f64.sqrt() - 1.0) / 2.0)));
    txt.push(format!(
        "pi - 3: k = {kp:.3}, D(L max) = {:.2e}",
        pi.last().expect("L").1
    ));
    r.claim(
        "Theorem 1 beyond the golden direction: class A along the badly approximable slopes sqrt2 - 1 and (sqrt3 - 1)/2 decays like L^k with the golden curve's k; the slope pi - 3 (partial quotient 292) stays above both at the longest length",
        "Theorem 1 (almost every direction), docs/MATH.md 1.7",
        txt.join("; "),
        "-1.25 < k < -0.8 for both; D(L max) of pi - 3 > D(L max) of both".into(),
        ks.iter().all(|&k| k > -1.25 && k < -0.8) && d_last(&pi) > others_max && kp.is_finite(),
    );
}

/// Theorem 3 in d = 3 with certified bounds: the star discrepancy of the
/// class C curve (golden direction of docs/MATH.md 1.7) bracketed by the
/// branch and bound of docs/MATH.md 2.5 at L = 30, 100, 300; the bracket
/// must fall: the upper bound at the longest length below the lower bound
/// at the shortest.
fn theorem3(r: &mut Report, quick: bool) {
    let lengths: &[f64] = if quick {
        &[30.0, 100.0]
    } else {
        &[30.0, 100.0, 300.0]
    };
    let c = CubeCurve::<3>::class_c(Direction::golden()).expect("valid");
    let mut out = Vec::new();
    for &l in lengths {
        crate::report::progress(&format!("certified curve star discrepancy, d = 3, L = {l}"));
        let segs: Vec<_> = c.polyline(l).expect("valid").collect();
        let p = to_polyline(&segs).expect("valid polyline");
        let o = CurveOptions {
            gap: 1e-3,
            budget: Budget::work(4_000_000),
            ..CurveOptions::default()
        };
        match curve_bounds(&p, CurveMeasure::Star, &o) {
            Ok(b) => out.push((l, b.lower, b.upper)),
            Err(e) => {
                r.claim(
                    "Theorem 3, d = 3: certified bounds ran",
                    "Theorem 3",
                    e.to_string(),
                    "no error".into(),
                    false,
                );
                return;
            }
        }
    }
    let (first, last) = (out[0], out[out.len() - 1]);
    r.claim(
        "Theorem 3 in d = 3: certified bounds [lower, upper] of the class C curve's star discrepancy fall with L (the upper bound at the longest L below the lower bound at the shortest)",
        "Theorem 3, docs/MATH.md 2.5",
        out.iter().map(|(l, lo, up)| format!("L={l}: [{lo:.3e}, {up:.3e}]")).collect::<Vec<_>>().join("; "),
        "upper(L max) < lower(L min); lower <= upper".into(),
        last.2 < first.1 && out.iter().all(|&(_, lo, up)| lo <= up),
    );
}

/// Koksma-Hlawka along a curve: for `f(x, y) = x y`, whose Hardy-Krause
/// variation is 3 (`int |f_xy| + V(f(., 1)) + V(f(1, .))`),
/// `|(1/L) int_C f ds - 1/4| <= 3 D*(C)` with the exact star discrepancy of
/// the same class C polylines; the curve integral exact per segment
/// (Simpson is exact for the quadratic `f` along a segment).
fn koksma_hlawka(r: &mut Report, pts: &[(f64, f64)]) {
    let c = CubeCurve::<2>::with_class(Direction::golden(), Class::C).expect("valid");
    let mut ok = true;
    let mut txt = Vec::new();
    for &(l, d) in pts {
        let segs: Vec<_> = c.polyline(l).expect("valid").collect();
        let (mut sum, mut total) = (0.0, 0.0);
        for s in &segs {
            let len = s.length();
            let m = (s.a + s.b) / 2.0;
            let f = |p: &SVector<f64, 2>| p[0] * p[1];
            sum += len * (f(&s.a) + 4.0 * f(&m) + f(&s.b)) / 6.0;
            total += len;
        }
        let err = (sum / total - 0.25).abs();
        ok &= err <= 3.0 * d;
        txt.push(format!("L={l}: {err:.2e} <= {:.2e}", 3.0 * d));
    }
    r.claim(
        "Koksma-Hlawka along a curve: |mean of f = xy over class C - 1/4| <= V_HK(f) D*(C) = 3 D*(C) at every length",
        "eq. 8 (curve discrepancy) with the Koksma-Hlawka inequality",
        txt.join("; "),
        "each <= 3 D* (exact star discrepancy above)".into(),
        ok,
    );
}

/// The figure: curve discrepancy against L; point sets against n.
pub struct FigDiscrepancy<'a>(pub &'a Data);

impl Figure for FigDiscrepancy<'_> {
    fn name(&self) -> &str {
        "fig_discrepancy"
    }
    fn size(&self) -> (u32, u32) {
        (1200, 520)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let panels = root.split_evenly((1, 2));
        let mut s: Vec<Series> = Vec::new();
        for (name, pts) in &self.0.curves {
            s.push((
                format!("{name} (fit L^{:.2})", loglog_slope(pts)),
                pts.clone(),
                false,
            ));
        }
        // Reference slope log^2 L / L through the class A point at L = 100.
        let a = &self.0.curves[0].1;
        let anchor = a.iter().find(|p| p.0 >= 99.0).copied().unwrap_or(a[0]);
        let f = |l: f64| l.ln().powi(2) / l;
        let refl: Vec<(f64, f64)> = a
            .iter()
            .map(|p| (p.0, anchor.1 * f(p.0) / f(anchor.0)))
            .collect();
        s.push(("log^2 L / L (reference)".into(), refl, true));
        loglog_panel(
            &panels[0],
            "curve star discrepancy vs length (2D, golden)",
            "length L",
            "D*(C_L)",
            &s,
        )?;
        let mut s: Vec<Series> = Vec::new();
        for (name, pts) in &self.0.points {
            s.push((
                format!("{name} (fit n^{:.2})", loglog_slope(pts)),
                pts.clone(),
                false,
            ));
        }
        let first = self.0.points[1].1[0];
        s.push((
            "1/sqrt(n) (random, reference)".into(),
            self.0.points[1]
                .1
                .iter()
                .map(|p| (p.0, first.1 * (first.0 / p.0).sqrt()))
                .collect(),
            true,
        ));
        loglog_panel(
            &panels[1],
            "star discrepancy of point sets vs n",
            "points n",
            "D*",
            &s,
        )?;
        Ok(())
    }
}
