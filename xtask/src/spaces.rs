//! Claims of sections 4-5 (fair curves on spaces): per space, Q before
//! (naive) and after (fair) the reparametrisation, the feasibility limit,
//! shooting against quadrature, and length-versus-area fractions of a
//! region for the fair and the naive curve.

use crate::report::Report;
use ldcurves::cube::Direction;
use ldcurves::fair::{FairCurve, RolledCurve};
use ldcurves::fairness::measure::{compare, sample_fraction, Comparison, Region, ShareOptions};
use ldcurves::fairness::{q_stats, Reparam, SolveOptions};
use ldcurves::metric::{Annulus, Arm2, Embedding, Metric, So3Zone, SphereZone, Torus};
use nalgebra::SVector;
use std::f64::consts::PI;

/// Length fraction of `region` (samples at equal Riemannian steps,
/// `ldc_fair::measure::sample_fraction`).
fn fraction<M, const D: usize, const E: usize>(
    space: &M,
    a: SVector<f64, D>,
    naive: bool,
    length: f64,
    region: &dyn Fn(&SVector<f64, E>) -> bool,
) -> f64
where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    let c = FairCurve::builder(space.clone())
        .direction(a)
        .naive(naive)
        .build()
        .expect("valid");
    let ds = 0.02;
    let samples = c
        .midpoint_samples((length / ds) as usize, ds)
        .expect("valid");
    sample_fraction(samples.iter().map(|p| space.embed(p)), region).expect("samples")
}

#[allow(clippy::too_many_arguments)]
fn space<M, const D: usize, const E: usize>(
    r: &mut Report,
    name: &str,
    s: M,
    a: SVector<f64, D>,
    region_name: &str,
    share: f64,
    region: &dyn Fn(&SVector<f64, E>) -> bool,
    length: f64,
) where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    r.section(&format!(
        "Fair curves: {name} (paper sections 4-5, docs/MATH.md sections 4-5)"
    ));
    let st = q_stats(&s, &a, if D >= 3 { 48 } else { 400 }).expect("valid");
    let rep = Reparam::solve(&s, &a, &SolveOptions::default()).expect("feasible");
    r.claim(
        &format!(
            "naive parametrisation is unfair: Q max/min over the grid, a = {:?}",
            a.as_slice()
        ),
        "eq. 27",
        format!("{:.6}", st.ratio),
        "> 1 (informative)".into(),
        st.ratio > 1.0,
    );
    let res = rep.residual_on(20_000);
    r.claim(
        "after solving, Q is constant: max |Q - q| / q on 20001 x 2 points (h' from the table)",
        "docs/MATH.md section 4, Algorithm 1",
        format!("{res:.1e} (q = {:.12})", rep.q()),
        "< 1e-9".into(),
        res < 1e-9,
    );
    let ws = [0.25, 0.5, 0.75];
    let shot = rep.shoot(&ws).expect("shooting");
    let dq = ((shot.q - rep.q()) / rep.q()).abs();
    let dh = ws
        .iter()
        .zip(&shot.h)
        .map(|(w, h)| (rep.h(*w) - h).abs())
        .fold(0.0, f64::max);
    r.claim(
        "shooting (DOP853, Brent) agrees with quadrature of the inverse map: q and h(0.25, 0.5, 0.75)",
        "docs/MATH.md section 4.3",
        format!("q: {dq:.1e} relative, h: {dh:.1e}"),
        "< 1e-10".into(),
        dq < 1e-10 && dh < 1e-10,
    );
    r.claim(
        &format!(
            "feasibility limit along axis {} (W(q_min) = {:.4}{})",
            rep.axis() + 1,
            rep.w_qmin(),
            if rep.sheared() { ", sheared" } else { "" }
        ),
        "docs/MATH.md section 4.4 (feasibility), section 5.1 (shear)",
        format!(
            "max feasible |a_k|/|a_others| = {:.10}",
            rep.max_feasible_ratio()
        ),
        "W(q_min) < 1".into(),
        rep.w_qmin() < 1.0,
    );
    let fair = fraction(&s, a, false, length, region);
    let naive = fraction(&s, a, true, length, region);
    r.claim(
        &format!("length fraction in {region_name} matches its area/volume share {share:.6} (L = {length})"),
        "sections 4-5",
        format!("fair {fair:.6} (err {:.1e}), naive {naive:.6} (err {:.1e})", fair - share, naive - share),
        "fair err < 3e-3 < naive err".into(),
        (fair - share).abs() < 3e-3 && (naive - share).abs() > 3e-3,
    );
}

/// Run the sections.
pub fn run(r: &mut Report, quick: bool) {
    let l = if quick { 1000.0 } else { 4000.0 };
    let (a, b) = (2.0, 1.0);
    let torus = Torus::new(a, b).expect("valid");
    space(
        r,
        "torus a=2, b=1",
        torus,
        torus.default_direction(),
        "the outer half x1^2 + x2^2 > a^2",
        0.5 + b / (PI * a),
        &|x: &SVector<f64, 3>| x[0] * x[0] + x[1] * x[1] > a * a,
        l,
    );
    let tor = Reparam::solve(
        &Torus::default(),
        &SVector::from([1.0, (5f64.sqrt() - 1.0) / 2.0]),
        &SolveOptions::default(),
    )
    .expect("feasible");
    let e = (tor.q() - 0.2762017631668548)
        .abs()
        .max((tor.h(0.25) - 0.23896911401312268).abs());
    r.claim(
        "torus reference values q, h(0.25); h'(0) = h'(1) (smooth seam)",
        "docs/MATH.md section 4.8, paper 5.3",
        format!(
            "max error {e:.1e}; h'(0) - h'(1) = {:.1e}",
            tor.h_prime(0.0) - tor.h_prime(1.0)
        ),
        "< 1e-12".into(),
        e < 1e-12 && (tor.h_prime(0.0) - tor.h_prime(1.0)).abs() < 1e-12,
    );
    space(
        r,
        "annulus r0=1, r1=2",
        Annulus::default(),
        // Irrational, so the curve is dense (a rational direction closes);
        // steep enough that the naive curve is visibly unfair.
        SVector::from([5.0, (5f64.sqrt() - 1.0) / 2.0]),
        "r < 1.5",
        1.25 / 3.0,
        &|x: &SVector<f64, 2>| x[0].hypot(x[1]) < 1.5,
        l,
    );
    let (c0, c1, cm) = ((0.2 * PI).cos(), (0.8 * PI).cos(), (0.3 * PI).cos());
    space(
        r,
        "sphere zone v0=0.2, v1=0.8",
        SphereZone::default(),
        SVector::from([1.0, 6f64.sqrt()]),
        "polar angle < 0.3 pi",
        (c0 - cm) / (c0 - c1),
        &move |x: &SVector<f64, 3>| x[2] > cm,
        l,
    );
    let arm = Arm2::default();
    let (l1, l2) = arm.links();
    let (t0, t1) = arm.zone();
    let r2 = |t: f64| l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * t.cos();
    space(
        r,
        "arm2 l1=1, l2=0.7, elbow zone [0.3, 2.8]",
        arm,
        arm.default_direction(),
        "end-effector reach < 1",
        (1.0 - r2(t1)) / (r2(t0) - r2(t1)),
        &|x: &SVector<f64, 2>| x[0].hypot(x[1]) < 1.0,
        l,
    );
    space(
        r,
        "so3 zone, tilt in [0.3, 2.8]",
        So3Zone::default(),
        So3Zone::default().default_direction(),
        "tilt < 1 (R33 > cos 1)",
        (0.3f64.cos() - 1f64.cos()) / (0.3f64.cos() - 2.8f64.cos()),
        &|x: &SVector<f64, 9>| x[8] > 1f64.cos(),
        l,
    );
    r.section("Fair curves: cube surface by rolling (paper 5.1, docs/MATH.md section 5.4)");
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = RolledCurve::builder()
        .direction([1.0, g])
        .start([0.0, 0.0])
        .build()
        .expect("valid");
    let len = if quick { 3000.0 } else { 30_000.0 };
    let n = (len / 0.02) as usize;
    let mut faces = [0usize; 6];
    let mut high = 0usize;
    for i in 0..n {
        let p = c.next_point((i as f64 + 0.5) * 0.02).expect("valid");
        faces[p.face] += 1;
        high += usize::from(p.point[0] > 0.8);
    }
    let worst = faces
        .iter()
        .map(|f| (*f as f64 / n as f64 - 1.0 / 6.0).abs())
        .fold(0.0, f64::max);
    r.claim(
        &format!("each face gets 1/6 of the length (L = {len})"),
        "docs/MATH.md section 5.4",
        format!("max |fraction - 1/6| = {worst:.1e}"),
        "< 3e-3".into(),
        worst < 3e-3,
    );
    let hx = high as f64 / n as f64;
    r.claim(
        "region x > 0.8 of the cube [0,1]^3 gets 0.3 of the length",
        "docs/MATH.md section 5.4",
        format!("{hx:.5}"),
        "|err| < 3e-3".into(),
        (hx - 0.3).abs() < 3e-3,
    );
}

// ---------------------------------------------------------------- figure and claim data

/// Golden ratio conjugate `(sqrt 5 - 1) / 2`.
pub(crate) const G: f64 = 0.618_033_988_749_894_9;

/// Annulus direction (radius, angle): mostly radial, so the naive curve is
/// visibly unfair; irrational, so the curve is dense.
pub(crate) const ANNULUS_ALPHA: [f64; 2] = [5.0, G];

/// Sphere-zone direction (azimuth, polar): `(1, sqrt 6)`, steep in the
/// polar angle so the naive curve is visibly unfair; irrational.
pub(crate) const SPHERE_ALPHA: [f64; 2] = [1.0, 2.449_489_742_783_178];

/// The curve on `space` along `alpha` (default: the golden direction).
pub(crate) fn curve<M: Metric<D> + Clone + Sync, const D: usize>(
    space: &M,
    alpha: Option<[f64; D]>,
    naive: bool,
) -> Result<FairCurve<M, D>, String> {
    let a = alpha.map_or_else(|| *Direction::<D>::golden().vector(), SVector::from);
    FairCurve::builder(space.clone())
        .direction(a)
        .naive(naive)
        .build()
        .map_err(|e| format!("{}: {e}", space.describe()))
}

/// A direction for labels: `(1.000, 0.618)`.
pub(crate) fn fmt_dir(a: &[f64]) -> String {
    let parts: Vec<String> = a.iter().map(|x| format!("{x:.3}")).collect();
    format!("({})", parts.join(", "))
}

/// Length fraction against area share of several regions on one space.
#[derive(Debug, Clone)]
pub struct SpaceScatter {
    /// Space and direction.
    pub name: String,
    /// True area/volume share of each region.
    pub share: Vec<f64>,
    /// Length fraction of the fair curve in each region.
    pub fair: Vec<f64>,
    /// Length fraction of the naive curve (empty if there is none).
    pub naive: Vec<f64>,
    /// Largest difference between the shares by quadrature and their
    /// closed forms (0 where the shares are the closed forms).
    pub share_check: f64,
}

impl SpaceScatter {
    fn worst(v: &[f64], share: &[f64]) -> f64 {
        Comparison::new(share.to_vec(), v.to_vec()).map_or(f64::NAN, |c| c.worst().error)
    }
    /// Worst `|fraction - share|` of the fair curve.
    pub fn worst_fair(&self) -> f64 {
        Self::worst(&self.fair, &self.share)
    }
    /// Worst `|fraction - share|` of the naive curve (NaN if none).
    pub fn worst_naive(&self) -> f64 {
        Self::worst(&self.naive, &self.share)
    }
}

/// Regions: `nb` bands along parameter `axis` (the reparametrised one), and
/// each band intersected with `p[other] < 1/2`. Shares and fractions by
/// `ldc_fair::measure` (quadrature of the volume density, samples at equal
/// Riemannian steps); `cdf(p)`, the closed-form share of `{p[axis] < p}`,
/// checks the quadrature (the volume element does not depend on `p[other]`,
/// so the half-band's share is half the band's).
#[allow(clippy::too_many_arguments)]
fn band_scatter<M: Metric<D> + Clone + Sync, const D: usize>(
    name: &str,
    space: &M,
    alpha: Option<[f64; D]>,
    axis: usize,
    other: usize,
    cdf: &dyn Fn(f64) -> f64,
    nb: usize,
    length: f64,
) -> Result<SpaceScatter, String> {
    let err = |e: ldcurves::fairness::FairError| format!("{name}: {e}");
    let mut regions = Region::<D>::bands(axis, nb).map_err(err)?;
    let half = Region::band(other, 0.0, 0.5).map_err(err)?;
    let halves: Vec<_> = regions.iter().filter_map(|r| r.intersect(&half)).collect();
    regions.extend(halves);
    let ds = 0.02;
    let n = (length / ds) as usize;
    let mut cmp = Vec::new();
    for naive in [false, true] {
        let c = curve(space, alpha, naive)?;
        let xs = c.midpoint_samples(n, ds).map_err(|e| e.to_string())?;
        cmp.push(compare(space, &xs, &regions, &ShareOptions::default()).map_err(err)?);
    }
    let share = cmp[0].shares().to_vec();
    let mut share_check: f64 = 0.0;
    for k in 0..nb {
        let want = cdf((k + 1) as f64 / nb as f64) - cdf(k as f64 / nb as f64);
        share_check = share_check
            .max((share[k] - want).abs())
            .max((share[nb + k] - 0.5 * want).abs());
    }
    let a = alpha.map_or_else(|| *Direction::<D>::golden().vector(), SVector::from);
    Ok(SpaceScatter {
        name: format!("{name}, a = {}", fmt_dir(a.as_slice())),
        share,
        fair: cmp[0].fractions().to_vec(),
        naive: cmp[1].fractions().to_vec(),
        share_check,
    })
}

/// The cube surface by rolling: each face (share 1/6), and the surface
/// parts with `x > 0.8` (0.3), `y < 0.3` (2.2/6) and `0.2 < z < 0.5` (0.2).
fn cube_scatter(length: f64) -> Result<SpaceScatter, String> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = RolledCurve::builder()
        .direction([1.0, g])
        .start([0.0, 0.0])
        .build()
        .map_err(|e| e.to_string())?;
    let ds = 0.02;
    let n = (length / ds) as usize;
    let mut counts = [0usize; 9];
    for i in 0..n {
        let p = c
            .next_point((i as f64 + 0.5) * ds)
            .map_err(|e| e.to_string())?;
        counts[p.face] += 1;
        counts[6] += usize::from(p.point[0] > 0.8);
        counts[7] += usize::from(p.point[1] < 0.3);
        counts[8] += usize::from(p.point[2] > 0.2 && p.point[2] < 0.5);
    }
    let mut share = vec![1.0 / 6.0; 6];
    share.extend([1.8 / 6.0, 2.2 / 6.0, 1.2 / 6.0]);
    Ok(SpaceScatter {
        name: format!("cube surface (rolling), a = {}", fmt_dir(&[1.0, g])),
        share,
        fair: counts.iter().map(|&k| k as f64 / n.max(1) as f64).collect(),
        naive: Vec::new(),
        share_check: 0.0,
    })
}

/// Length fractions against area shares on every space, fair and naive.
pub fn scatter_data(quick: bool) -> Result<Vec<SpaceScatter>, String> {
    let l = if quick { 600.0 } else { 3000.0 };
    let (ta, tb) = (2.0, 1.0);
    let torus = Torus::new(ta, tb).map_err(|e| e.to_string())?;
    let sz = SphereZone::default();
    let (c0, c1) = ((PI * sz.v0()).cos(), (PI * sz.v1()).cos());
    let so3 = So3Zone::default();
    let (b0, b1) = (so3.b0().cos(), so3.b1().cos());
    let arm = Arm2::default();
    let (t0, t1) = arm.zone();
    let (e0, e1) = (t0.cos(), t1.cos());
    let an = Annulus::default();
    let (r0, r1) = (an.r0(), an.r1());
    Ok(vec![
        band_scatter(
            "torus a=2, b=1",
            &torus,
            None,
            1,
            0,
            &|p| p + tb / (2.0 * PI * ta) * (2.0 * PI * p).sin(),
            6,
            l,
        )?,
        band_scatter(
            "annulus r in [1, 2]",
            &an,
            Some(ANNULUS_ALPHA),
            0,
            1,
            &|p| {
                let r = an.radius(p);
                (r * r - r0 * r0) / (r1 * r1 - r0 * r0)
            },
            5,
            l,
        )?,
        band_scatter(
            "sphere zone [0.2 pi, 0.8 pi]",
            &sz,
            Some(SPHERE_ALPHA),
            1,
            0,
            &|p| (c0 - sz.polar(p).cos()) / (c0 - c1),
            5,
            l,
        )?,
        band_scatter(
            "so3 zone, tilt [0.3, 2.8]",
            &so3,
            None,
            1,
            0,
            &|p| (b0 - so3.tilt(p).cos()) / (b0 - b1),
            5,
            l,
        )?,
        band_scatter(
            "arm2, elbow [0.3, 2.8]",
            &arm,
            None,
            1,
            0,
            &|p| (e0 - arm.elbow(p).cos()) / (e0 - e1),
            5,
            l,
        )?,
        cube_scatter(l * 3.0)?,
    ])
}
