//! Claims for metrics that depend on several coordinates (docs/MATH.md
//! section 7): time-fair transport on the planar 3R arm, the spectral
//! length-fair solve on the pulled-back torus and on small terrain, the
//! star-convex annulus by its closed-form map, a target density's cells; and the data of the arm's figures.

use crate::report::{share_limit, Report, SHARE_LIMIT_TEXT};
use ldc_tests::SeveralTorus;
use ldcurves::dynamic::AnyMetric;
use ldcurves::fair::measure::{compare, sample_fractions, Comparison, Region, ShareOptions};
use ldcurves::fair::spectral::{discrete, SpectralOptions};
use ldcurves::fair::{DensityGrid, Reparam, SolveOptions, TransportOptions};
use ldcurves::fair::{FairCurve, Fairness};
use ldcurves::metric::{
    Arm3, Boundary, Dependence, Euclidean, Metric, StarAnnulus, Terrain, Torus,
};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// The torus pulled back by `Psi(u) = (u1, u2 + eps sin 2 pi u1)`
/// (docs/MATH.md section 7.2): depends on both coordinates, with the
/// torus's `q` and a known deformation.
#[derive(Debug, Clone)]
struct Pulled {
    torus: Torus,
    eps: f64,
}

impl Metric<2> for Pulled {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let x = 2.0 * PI * u[0];
        let mut p = SVector::from([u[0], u[1] + self.eps * x.sin()]);
        p[1] -= p[1].floor();
        let dpsi = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 2.0 * PI * self.eps * x.cos(), 1.0);
        dpsi.transpose() * self.torus.tensor(&p) * dpsi
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap; 2]
    }
    fn dependence(&self) -> Dependence {
        Dependence::Several
    }
    fn describe(&self) -> String {
        format!("pulled-back torus(eps={})", self.eps)
    }
}

/// Worst |time (or length) fraction - volume share| over `regions` for the
/// samples of each curve (`n` samples at steps `ds`). The shares are
/// computed once, to 1e-7 relative (the claims' thresholds are above 1e-4).
fn worst<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    curves: &[&FairCurve<AnyMetric<D>, D>],
    n: usize,
    ds: f64,
    regions: &[Region<D>],
) -> Result<Vec<f64>, String> {
    crate::report::progress(&format!(
        "{}: volume shares of {} regions",
        metric.describe(),
        regions.len()
    ));
    let opts = ShareOptions {
        rel_tol: 1e-7,
        ..ShareOptions::default()
    };
    let mut shares: Option<Vec<f64>> = None;
    let mut out = Vec::new();
    for c in curves {
        crate::report::progress(&format!(
            "{}: {n} samples of the {} curve",
            metric.describe(),
            c.solver_name()
        ));
        let samples = c.midpoint_samples(n, ds).map_err(|e| e.to_string())?;
        let cmp = match &shares {
            None => compare(metric, &samples, regions, &opts).map_err(|e| e.to_string())?,
            Some(sh) => Comparison::new(
                sh.clone(),
                sample_fractions(&samples, regions).map_err(|e| e.to_string())?,
            )
            .map_err(|e| e.to_string())?,
        };
        shares.get_or_insert_with(|| cmp.shares().to_vec());
        out.push(cmp.worst().error);
    }
    Ok(out)
}

/// Run the claims.
pub fn run(r: &mut Report, quick: bool) {
    r.section_beyond("Several coordinates: time-fair transport and spectral length-fair (docs/MATH.md section 7)");
    if let Err(e) = claims(r, quick) {
        r.claim(
            "several-coordinate claims ran",
            "docs/MATH.md section 7",
            e,
            "no error".into(),
            false,
        );
    }
}

fn claims(r: &mut Report, quick: bool) -> Result<(), String> {
    // Samples: every claim's threshold is share_limit(L, d), so the length
    // L = n ds sets it; quick runs a quarter of the length. Sampling costs
    // little (the spectral map is tabulated, the transports are tables);
    // the volume shares (adaptive quadrature, once per region set) cost most.
    let n = if quick { 20_000 } else { 80_000 };
    let arm_step = 5.0;
    // arm3: time shares of 8 bands of joint 2 and of joint 3.
    let arm = Arm3::default();
    let bands: Vec<Region<3>> = Region::bands(1, 8)
        .and_then(|mut b| {
            b.extend(Region::bands(2, 8)?);
            Ok(b)
        })
        .map_err(|e| e.to_string())?;
    crate::report::progress(&format!(
        "arm3: time-fair transport, {n} samples of the fair and the naive curve"
    ));
    let fair = crate::spaces::builder(arm)
        .fairness(Fairness::Time)
        .build()
        .map_err(|e| e.to_string())?;
    let naive = crate::spaces::builder(arm)
        .fairness(Fairness::Time)
        .naive(true)
        .build()
        .map_err(|e| e.to_string())?;
    let w = worst(&arm, &[&fair, &naive], n, 0.02 * arm_step, &bands)?;
    let (wf, wn) = (w[0], w[1]);
    let t_arm = n as f64 * 0.02 * arm_step;
    let limit = share_limit(t_arm, 3);
    r.claim(
        "arm3: time share of 16 bands (joints 2, 3) against volume share (quadrature of sqrt det g); the naive curve's does not match",
        "docs/MATH.md section 7.1",
        format!("time-fair {wf:.1e}; naive {wn:.1e} (T = {t_arm})"),
        format!("time-fair < {limit:.1e} < naive ({SHARE_LIMIT_TEXT})"),
        wf < limit && wn > limit,
    );
    // The pulled-back torus: the torus's q and f = h(y2) - y2 - eps sin 2 pi y1.
    crate::report::progress("pulled-back torus: spectral collocation at N = 32");
    let torus = Torus::default();
    let a = SVector::from([1.0, (5f64.sqrt() - 1.0) / 2.0]);
    let rt = Reparam::solve(&AnyMetric::new(torus), &a, &SolveOptions::default())
        .map_err(|e| e.to_string())?;
    let eps = 0.1;
    let d = discrete(&Pulled { torus, eps }, &a, 32, &SpectralOptions::default())
        .map_err(|e| e.to_string())?;
    let known = |y: &SVector<f64, 2>| rt.h(y[1]) - y[1] - eps * (2.0 * PI * y[0]).sin();
    let y0 = SVector::from([0.0, 0.0]);
    let mut fe = 0.0_f64;
    for i in 0..20 {
        let y = SVector::from([(i as f64 * 0.37) % 1.0, (i as f64 * 0.61) % 1.0]);
        fe = fe.max(((d.f(&y) - d.f(&y0)) - (known(&y) - known(&y0))).abs());
    }
    let qe = (d.q_section4() - rt.q()).abs() / rt.q();
    r.claim(
        "pulled-back torus (eps = 0.1, N = 32): spectral q against the torus's one-coordinate q; deformation against h(y2) - y2 - eps sin 2 pi y1",
        "docs/MATH.md section 7.2",
        format!("q relative {qe:.1e}; f {fe:.1e}"),
        "q < 1e-9; f < 1e-7 (the N = 32 interpolant)".into(),
        qe < 1e-9 && fe < 1e-7,
    );
    // Small terrain: the certified spectral q against the second-order
    // perturbation expansion q = |a| + A^2 q2 + O(A^4) (h = A h1),
    // q2 = mean[(a . grad h1)^2] / (2|a|) - |a| mean|grad h1|^2 / 2.
    crate::report::progress("terrain: certified spectral solve (N = 32 and 64)");
    let amp = 0.01;
    let ter = Terrain::new(amp).map_err(|e| e.to_string())?;
    let c = crate::spaces::builder(ter)
        .build()
        .map_err(|e| e.to_string())?;
    let unit = Terrain::new(1.0).map_err(|e| e.to_string())?;
    let ga = c.cube_curve().direction().vector().normalize();
    let (mut s1, mut s2, m) = (0.0, 0.0, 64);
    for i in 0..m * m {
        let u = SVector::from([(i / m) as f64 / m as f64, (i % m) as f64 / m as f64]);
        let g = unit.gradient(&u);
        s1 += (ga[0] * g[0] + ga[1] * g[1]).powi(2);
        s2 += g[0] * g[0] + g[1] * g[1];
    }
    let q2 = s1 / (m * m) as f64 / 2.0 - s2 / (m * m) as f64 / 2.0;
    let (q, acc, nodes) = match c.spectral() {
        Some(sp) => (
            sp.q() / sp_norm(&c),
            sp.acceptance().residual,
            sp.table_nodes(),
        ),
        None => (f64::NAN, f64::NAN, None),
    };
    let dev = (q - (1.0 + amp * amp * q2)).abs();
    let bound = 0.05 * (amp * amp * q2).abs();
    r.claim(
        "terrain amp = 0.01: the certified spectral length-fair solve's q (per unit |a|) against the perturbation expansion 1 + A^2 q2",
        "docs/MATH.md section 7.2",
        format!("solver {}, residual {acc:.1e}, map table {}; |q - (1 + A^2 q2)| = {dev:.1e} (A^2 q2 = {:.2e})", c.solver_name(), nodes.map_or("none".into(), |n| format!("{n}^2")), amp * amp * q2),
        "spectral; < 0.05 A^2 |q2| (the O(A^4) remainder is A^2 = 1e-4 of the A^2 term)".into(),
        c.solver_name() == "spectral" && dev < bound,
    );
    spectral_torus(r, n)?;
    star_annulus(r, n)?;
    // A target density: each cell gets its mass.
    crate::report::progress(&format!("density grid: {n} samples of the time-fair curve"));
    let g = DensityGrid::new(vec![3, 2], vec![1.0, 4.0, 7.0, 0.0, 3.0, 6.0])
        .map_err(|e| e.to_string())?;
    let cube = Euclidean::<2>::new([Boundary::Wrap; 2]);
    let dc = crate::spaces::builder(cube)
        .fairness(Fairness::Time)
        .density(g.clone())
        .build()
        .map_err(|e| e.to_string())?;
    let samples = dc.midpoint_samples(n, 0.05).map_err(|e| e.to_string())?;
    let limit = share_limit(n as f64 * 0.05, 2);
    let total: f64 = g.values().iter().sum();
    let mut we = 0.0_f64;
    for (flat, &v) in g.values().iter().enumerate() {
        let (i, j) = (flat / 2, flat % 2);
        let k = samples
            .iter()
            .filter(|p| (p[0] * 3.0).floor() as usize == i && (p[1] * 2.0).floor() as usize == j)
            .count();
        we = we.max((k as f64 / n as f64 - v / total).abs());
    }
    r.claim(
        &format!("density grid 3 x 2 (one empty cell): time share of every cell against its mass (T = {})", n as f64 * 0.05),
        "docs/MATH.md section 7.1",
        format!("worst {we:.1e}"),
        format!("< {limit:.1e} ({SHARE_LIMIT_TEXT})"),
        we < limit,
    );
    Ok(())
}

/// The star-convex annulus (docs/MATH.md 7.1): the time-fair curve by the
/// closed-form map, its time shares of 8 bands against volume shares, and
/// its agreement with the tabulated transport in the same axis order.
fn star_annulus(r: &mut Report, n: usize) -> Result<(), String> {
    crate::report::progress(&format!(
        "star-convex annulus: {n} samples, closed-form and naive"
    ));
    let star = StarAnnulus::default();
    let build = |closed: bool, naive: bool| {
        let order = TransportOptions {
            order: Some(vec![1, 0]),
            ..TransportOptions::default()
        };
        crate::spaces::builder(star.clone())
            .fairness(Fairness::Time)
            .naive(naive)
            .closed_form(closed)
            .transport_options(order)
            .build()
            .map_err(|e| e.to_string())
    };
    let (closed, table, naive) = (
        build(true, false)?,
        build(false, false)?,
        build(true, true)?,
    );
    let bands: Vec<Region<2>> = Region::bands(0, 4)
        .and_then(|mut b| {
            b.extend(Region::bands(1, 4)?);
            Ok(b)
        })
        .map_err(|e| e.to_string())?;
    let n = n / 2;
    let w = worst(&star, &[&closed, &naive], n, 0.1, &bands)?;
    let (wf, wn) = (w[0], w[1]);
    let limit = share_limit(n as f64 * 0.1, 2);
    let mut gap = 0.0_f64;
    for k in 0..200 {
        let t = 0.77 * k as f64;
        let (p, q) = (
            closed.params(t).map_err(|e| e.to_string())?,
            table.params(t).map_err(|e| e.to_string())?,
        );
        let d2 = (p[1] - q[1]).abs();
        gap = gap.max((p[0] - q[0]).abs()).max(d2.min(1.0 - d2));
    }
    r.claim(
        "star-convex annulus (R1 = 1 + 0.2 cos 3th, R2 = 2 + 0.3 sin 2th): the closed-form time-fair curve's share of 8 bands against volume share; the same curve by the tabulated transport",
        "docs/MATH.md section 7.1 (a time-fair map: the paper's section 6 poses a length-fair PDE instead)",
        format!(
            "solver {}; time-fair {wf:.1e}, naive {wn:.1e}; closed vs tabulated {gap:.1e}",
            closed.solver_name()
        ),
        format!("closed-form; time-fair < {limit:.1e} < naive ({SHARE_LIMIT_TEXT}); < 1e-7 (the tables' interpolation)"),
        closed.solver_name() == "closed-form" && wf < limit && wn > limit && gap < 1e-7,
    );
    Ok(())
}

/// `|a|` of the curve's direction (the spectral `q` is `|v|_g / (mu J)`,
/// `|a|` for the flat metric).
fn sp_norm<M: Metric<2> + Clone + Sync>(c: &FairCurve<M, 2>) -> f64 {
    c.cube_curve().direction().vector().norm()
}

/// The torus posed as a metric of several coordinates (its one-coordinate
/// structure hidden), length-fair by the spectral solver through the
/// builder (solve, refinement checks, tabulated map, odometer): length
/// shares of 6 bands of the tube angle against their closed form
/// `p + b/(2 pi a) sin 2 pi p`, the naive curve as the control.
fn spectral_torus(r: &mut Report, n: usize) -> Result<(), String> {
    crate::report::progress(&format!(
        "torus posed as several coordinates: spectral solve, {n} samples"
    ));
    let space = SeveralTorus(Torus::default());
    let build = |naive: bool| {
        crate::spaces::builder(space.clone())
            .direction(SVector::from([1.0, (5f64.sqrt() - 1.0) / 2.0]))
            .naive(naive)
            .spectral_options(SpectralOptions {
                grid: 64,
                ..SpectralOptions::default()
            })
            .build()
            .map_err(|e| e.to_string())
    };
    let (fair, naive) = (build(false)?, build(true)?);
    let bands = Region::bands(1, 6).map_err(|e| e.to_string())?;
    let ds = 0.05;
    let w = worst(&space, &[&fair, &naive], n, ds, &bands)?;
    let (wf, wn) = (w[0], w[1]);
    let length = n as f64 * ds;
    let limit = share_limit(length, 2);
    r.claim(
        &format!("torus posed as several coordinates (a = 2, b = 1): the spectral length-fair curve's length share of 6 bands against area share (L = {length}); the naive curve's does not match"),
        "docs/MATH.md section 7.2",
        format!("solver {}; fair {wf:.1e}; naive {wn:.1e}", fair.solver_name()),
        format!("spectral; fair < {limit:.1e} < naive ({})", SHARE_LIMIT_TEXT),
        fair.solver_name() == "spectral" && wf < limit && wn > limit,
    );
    Ok(())
}

/// The arm's figure data: speed along the time-fair curve over `[0, t_max]`
/// and the curve in `(p2, p3)`.
pub struct ArmData {
    /// `(t, speed)`.
    pub speed: Vec<(f64, f64)>,
    /// `(p2, p3)` at equal time steps.
    pub path: Vec<(f64, f64)>,
    /// Mean speed / max speed over the samples.
    pub efficiency: f64,
}

/// Compute [`ArmData`].
pub fn arm_data(quick: bool) -> Result<ArmData, String> {
    let arm = Arm3::default();
    let c = crate::spaces::builder(arm)
        .fairness(Fairness::Time)
        .build()
        .map_err(|e| e.to_string())?;
    let t_max = 20.0;
    let speed: Vec<(f64, f64)> = (0..=2000)
        .map(|i| {
            let t = t_max * i as f64 / 2000.0;
            (t, c.speed_at_cube_arc(t))
        })
        .collect();
    let len = if quick { 60.0 } else { 200.0 };
    let path = (0..=(len * 100.0) as usize)
        .map(|i| {
            let p = c.params_at_cube_arc(i as f64 * 0.01);
            (p[1], p[2])
        })
        .collect();
    let rep = c
        .fairness_report(200.0, 20_000)
        .map_err(|e| e.to_string())?;
    Ok(ArmData {
        speed,
        path,
        efficiency: rep.speed.efficiency,
    })
}
