//! Discrepancy section: the curve star discrepancy of classes A, B, C against
//! the length (Theorems 1-3, eq. 10), and the derived point sequence
//! `x_n = C(n Delta)` against Halton and Sobol points (eq. 7 vs eq. 9).

use crate::plot::{loglog_panel, DrawResult, Figure, Series};
use crate::report::Report;
use ldcurves::boxes::to_polyline;
use ldcurves::cube::{Class, CubeCurve, Direction};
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
fn star_value(p: &PointSet) -> f64 {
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
    let t = std::time::Instant::now();
    let c = CubeCurve::<2>::with_class(Direction::golden(), class).expect("valid");
    let segs: Vec<_> = c.polyline(l).expect("valid").collect();
    let p = to_polyline(&segs).expect("valid polyline");
    let o = CurveOptions {
        budget: Budget::unlimited(),
        ..CurveOptions::default()
    };
    let b = curve_star_exact_2d(&p, &o).expect("exact 2D");
    assert!(b.exact, "no budget: exact");
    let v = b.upper;
    if std::env::var_os("LDC_VERIFY_TIMING").is_some() {
        eprintln!(
            "   curve star {class:?} L={l}: {:.2} s",
            t.elapsed().as_secs_f64()
        );
    }
    v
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
        curves.push((format!("class {class:?}"), pts));
    }
    // Derived sequence: samples of the class C curve at a fixed step.
    progress("star discrepancy of the derived sequence vs Halton and Sobol");
    let ns: Vec<usize> = if quick {
        vec![64, 256, 1024]
    } else {
        vec![64, 256, 1024, 4096]
    };
    let delta = 1.0;
    let c = CubeCurve::<2>::class_a(Direction::golden()).expect("valid");
    let mut derived = Vec::new();
    let mut hal = Vec::new();
    let mut sob = Vec::new();
    for &n in &ns {
        let mut buf = vec![SVector::<f64, 2>::zeros(); n];
        c.fill_samples(delta, 0, &mut buf).expect("valid");
        let rows: Vec<[f64; 2]> = buf.iter().map(|p| [p[0], p[1]]).collect();
        let t = std::time::Instant::now();
        derived.push((
            n as f64,
            star_value(&PointSet::from_rows(&rows).expect("samples in the square")),
        ));
        if std::env::var_os("LDC_VERIFY_TIMING").is_some() {
            eprintln!("   star exact n={n}: {:.2} s", t.elapsed().as_secs_f64());
        }
        hal.push((n as f64, star_value(&halton(n, 2).expect("n >= 1"))));
        sob.push((
            n as f64,
            star_value(&PointSet::from_rows(&sobol_2d(n)).expect("n >= 1")),
        ));
    }
    let k = loglog_slope(&derived);
    r.claim(
        &format!("the derived sequence x_n = C(n Delta) (class A, golden, Delta = {delta}) is low-discrepancy: star discrepancy ~ n^k"),
        "section 3 (derived sequence), eq. 7",
        format!(
            "k = {k:.3}; at n = {}: derived {:.2e}, Halton {:.2e}, Sobol {:.2e}",
            ns.last().expect("ns"),
            derived.last().expect("n").1,
            hal.last().expect("n").1,
            sob.last().expect("n").1
        ),
        "k < -0.7 (random points: -0.5)".into(),
        k < -0.7,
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
