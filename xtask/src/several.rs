//! Claims for metrics that depend on several coordinates (docs/MATH.md
//! section 7): time-fair transport on the planar 3R arm, the spectral
//! length-fair solve on the pulled-back torus and on small terrain, the
//! star-convex annulus by its closed-form map, a target density's cells; and the data of the arm's figures.

use crate::report::Report;
use ldcurves::fair::{FairCurve, Fairness};
use ldcurves::fairness::measure::{compare, Region, ShareOptions};
use ldcurves::fairness::spectral::{discrete, SpectralOptions};
use ldcurves::fairness::{DensityGrid, Reparam, SolveOptions, TransportOptions};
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
/// samples of `curve`.
fn worst<M: Metric<D> + Clone + Sync, const D: usize>(
    metric: &M,
    curve: &FairCurve<M, D>,
    n: usize,
    ds: f64,
    regions: &[Region<D>],
    quick: bool,
) -> Result<f64, String> {
    let samples = curve.midpoint_samples(n, ds).map_err(|e| e.to_string())?;
    // quick: volume shares to 1e-7 (the claims' thresholds are 5e-3)
    let opts = ShareOptions {
        rel_tol: if quick { 1e-7 } else { 1e-10 },
        ..ShareOptions::default()
    };
    let c = compare(metric, &samples, regions, &opts).map_err(|e| e.to_string())?;
    Ok(c.worst().error)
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
    // Quick: fewer samples; arm3 keeps its length in longer steps (its
    // transport is cheap), terrain and density run a fifth of it (the
    // spectral map's odometer costs ~ length).
    let (n, arm_step) = if quick { (4_000, 5.0) } else { (200_000, 1.0) };
    let step = 1.0;
    // arm3: time shares of 8 bands of joint 2 and of joint 3.
    let arm = Arm3::default();
    let bands: Vec<Region<3>> = Region::bands(1, 8)
        .and_then(|mut b| {
            b.extend(Region::bands(2, 8)?);
            Ok(b)
        })
        .map_err(|e| e.to_string())?;
    let fair = FairCurve::builder(arm)
        .fairness(Fairness::Time)
        .build()
        .map_err(|e| e.to_string())?;
    let naive = FairCurve::builder(arm)
        .fairness(Fairness::Time)
        .naive(true)
        .build()
        .map_err(|e| e.to_string())?;
    let (wf, wn) = (
        worst(&arm, &fair, n, 0.02 * arm_step, &bands, quick)?,
        worst(&arm, &naive, n, 0.02 * arm_step, &bands, quick)?,
    );
    let limit = if quick { 5e-3 } else { 1e-3 };
    r.claim(
        "arm3: time share of 16 bands (joints 2, 3) against volume share (quadrature of sqrt det g); the naive curve's does not match",
        "docs/MATH.md section 7.1",
        format!("time-fair {wf:.1e}; naive {wn:.1e} (T = {})", n as f64 * 0.02 * arm_step),
        format!("time-fair < {limit:.0e} and naive > 1e-2"),
        wf < limit && wn > 1e-2,
    );
    // The pulled-back torus: the torus's q and f = h(y2) - y2 - eps sin 2 pi y1.
    let torus = Torus::default();
    let a = SVector::from([1.0, (5f64.sqrt() - 1.0) / 2.0]);
    let rt = Reparam::solve(&torus, &a, &SolveOptions::default()).map_err(|e| e.to_string())?;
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
    // Small terrain: length-fair by the spectral solver, length shares = area shares.
    let ter = Terrain::new(0.01).map_err(|e| e.to_string())?;
    let c = FairCurve::builder(ter).build().map_err(|e| e.to_string())?;
    let acc = c
        .spectral()
        .map(|s| s.acceptance().residual)
        .unwrap_or(f64::NAN);
    let tb: Vec<Region<2>> = Region::bands(0, 4)
        .and_then(|mut b| {
            b.extend(Region::bands(1, 4)?);
            Ok(b)
        })
        .map_err(|e| e.to_string())?;
    let wt = worst(&ter, &c, n / 2, 0.02 * step, &tb, quick)?;
    r.claim(
        "terrain amp = 0.01: certified spectral length-fair solve; length share of 8 bands against area share",
        "docs/MATH.md section 7.2",
        format!("solver {}, residual {acc:.1e}; worst share error {wt:.1e}", c.solver_name()),
        "spectral, residual < 1e-9, share error < 5e-3".into(),
        c.solver_name() == "spectral" && acc < 1e-9 && wt < 5e-3,
    );
    star_annulus(r, n, quick)?;
    // A target density: each cell gets its mass.
    let g = DensityGrid::new(vec![3, 2], vec![1.0, 4.0, 7.0, 0.0, 3.0, 6.0])
        .map_err(|e| e.to_string())?;
    let cube = Euclidean::<2>::new([Boundary::Wrap; 2]);
    let dc = FairCurve::builder(cube)
        .fairness(Fairness::Time)
        .density(g.clone())
        .build()
        .map_err(|e| e.to_string())?;
    let samples = dc
        .midpoint_samples(n, 0.05 * step)
        .map_err(|e| e.to_string())?;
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
        "density grid 3 x 2 (one empty cell): time share of every cell against its mass",
        "docs/MATH.md section 7.1",
        format!("worst {we:.1e}"),
        "< 5e-3".into(),
        we < 5e-3,
    );
    Ok(())
}

/// The star-convex annulus (paper section 6): the time-fair curve by the
/// closed-form map, its time shares of 8 bands against volume shares, and
/// its agreement with the tabulated transport in the same axis order.
fn star_annulus(r: &mut Report, n: usize, quick: bool) -> Result<(), String> {
    let star = StarAnnulus::default();
    let build = |closed: bool, naive: bool| {
        let order = TransportOptions {
            order: Some(vec![1, 0]),
            ..TransportOptions::default()
        };
        FairCurve::builder(star.clone())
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
    let (wf, wn) = (
        worst(&star, &closed, n, 0.1, &bands, quick)?,
        worst(&star, &naive, n, 0.1, &bands, quick)?,
    );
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
        "docs/MATH.md section 7.1 (paper section 6)",
        format!(
            "solver {}; time-fair {wf:.1e}, naive {wn:.1e}; closed vs tabulated {gap:.1e}",
            closed.solver_name()
        ),
        "closed-form; < 5e-3, naive > 1e-2; < 1e-7".into(),
        closed.solver_name() == "closed-form" && wf < 5e-3 && wn > 1e-2 && gap < 1e-7,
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
    let c = FairCurve::builder(arm)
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
