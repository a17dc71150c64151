//! Claims of sections 4-5 (fair curves on spaces): per space, Q before
//! (naive) and after (fair) the reparametrisation, the feasibility limit,
//! shooting against quadrature, and length-versus-area fractions of a
//! region for the fair and the naive curve.

use crate::report::{share_limit, Report, SHARE_LIMIT_TEXT};
use ldc_tests::reference::{annulus_closed_form, annulus_max_ratio, OneCoordinate};
use ldcurves::cube::Direction;
use ldcurves::dynamic::AnyMetric;
use ldcurves::fair::measure::{compare, sample_fraction, Comparison, Region, ShareOptions};
use ldcurves::fair::{q_stats, Reparam, SolveOptions};
use ldcurves::fair::{FairCurve, FairCurveBuilder, RolledCurve};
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
    M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static,
{
    let c = builder(space.clone())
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

/// What a space's claims compare against (independent of the solver).
struct Refs {
    /// The naive `Q max / Q min` over the grid in closed form (docs/MATH.md
    /// section 4.6), if there is one (eq. 27 from the embedding's `J^T J`
    /// is always compared).
    naive_ratio: Option<f64>,
    /// The largest feasible ratio in closed form or by plain quadrature
    /// (docs/MATH.md sections 4.6, 5.2), or `None`: checked by solving just
    /// inside and just outside it.
    max_ratio: Option<(f64, &'static str)>,
    /// `q` and `h(0.25, 0.5, 0.75)` in closed form or by quadrature.
    solution: Option<(f64, [f64; 3], &'static str)>,
    /// One of the paper's examples (else beyond the paper).
    paper: bool,
}

/// `Q(u)` of eq. 27 from the embedding: `g = J^T J`, `J = d f / d u` by
/// fourth-order central differences (step `2.5e-4`: truncation
/// `h^4 |f^(5)| / 30`, below `1e-10` for the built-in embeddings and maps,
/// whose derivatives grow like `(2 pi)^k` and, through `h(w)`, faster near
/// a wall; rounding `eps / h`, `1e-12`).
fn q_embedded<const D: usize, const E: usize>(
    f: &dyn Fn(&SVector<f64, D>) -> SVector<f64, E>,
    u: &SVector<f64, D>,
    a: &SVector<f64, D>,
) -> f64 {
    let h = 2.5e-4;
    let mut j = nalgebra::SMatrix::<f64, E, D>::zeros();
    for k in 0..D {
        let at = |t: f64| {
            let mut v = *u;
            v[k] += t * h;
            f(&v)
        };
        let d = (at(-2.0) - 8.0 * at(-1.0) + 8.0 * at(1.0) - at(2.0)) / (12.0 * h);
        j.set_column(k, &d);
    }
    let g = j.transpose() * j;
    let prod: f64 = a.iter().map(|x| x.abs()).product();
    (a.transpose() * g * a)[(0, 0)].sqrt()
        / (ldcurves::metric::metric::determinant(&g).sqrt() * prod)
}

/// `max Q / min Q` of [`q_embedded`] over the grid `(i / n)^D`,
/// `i = 0..=n` (as `q_stats`), or over the interior grid
/// `((i + 1/2) / n)^D`, `i < n`, where the stencil stays inside the box.
fn q_ratio_embedded<const D: usize, const E: usize>(
    f: &dyn Fn(&SVector<f64, D>) -> SVector<f64, E>,
    a: &SVector<f64, D>,
    n: usize,
    interior: bool,
) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    let (count, shift) = if interior { (n, 0.5) } else { (n + 1, 0.0) };
    for flat in 0..count.pow(D as u32) {
        let mut rest = flat;
        let u = SVector::<f64, D>::from_fn(|_, _| {
            let i = rest % count;
            rest /= count;
            (i as f64 + shift) / n as f64
        });
        let q = q_embedded(f, &u, a);
        lo = lo.min(q);
        hi = hi.max(q);
    }
    hi / lo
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
    refs: &Refs,
) where
    M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static,
{
    // the solves through the erased metric (the facade's instances)
    let erased = AnyMetric::new(s.clone());
    if refs.paper {
        r.section(&format!(
            "Fair curves: {name} (paper sections 4-5, docs/MATH.md sections 4-5)"
        ));
    } else {
        r.section_beyond(&format!(
            "Fair curves: {name} (docs/MATH.md section 5, beyond the paper's examples)"
        ));
    }
    let grid = if D >= 3 { 48 } else { 400 };
    let st = q_stats(&s, &a, grid).expect("valid");
    let rep = Reparam::solve(&erased, &a, &SolveOptions::default()).expect("feasible");
    let n_emb = if D >= 3 { 12 } else { 40 };
    // the embedding's Q on the same grid (the stencil reaches 5e-4 past the
    // walls, where the embeddings' formulas still hold)
    let emb = q_ratio_embedded(&|u| s.embed(u), &a, grid, false);
    let e_emb = ((st.ratio - emb) / emb).abs();
    let (closed, e_closed) = match refs.naive_ratio {
        Some(x) => (format!("; closed form {x:.12}"), ((st.ratio - x) / x).abs()),
        None => (String::new(), 0.0),
    };
    r.claim(
        &format!(
            "naive parametrisation: Q max/min over the grid {grid}^{D} (a = {:?}) against eq. 27 from the embedding's J^T J{}",
            a.as_slice(),
            if refs.naive_ratio.is_some() { " and the closed form of docs/MATH.md 4.6" } else { "" }
        ),
        "eq. 27",
        format!("{:.12} vs embedding {emb:.12}{closed}", st.ratio),
        "relative < 1e-8 (differencing) and < 1e-12 (closed form)".into(),
        e_emb < 1e-8 && e_closed < 1e-12,
    );
    // Q of the solved map from the embedding (not from the solver's Q code)
    let fair = q_ratio_embedded(&|y| s.embed(&rep.to_original(y)), &a, n_emb, true);
    r.claim(
        &format!("after solving, Q is constant: max/min of eq. 27 for the embedding composed with the solved map, on the interior grid {n_emb}^{D} (J by differences)"),
        "docs/MATH.md section 4, Algorithm 1",
        format!("max/min - 1 = {:.1e}", fair - 1.0),
        "< 1e-7 (differencing 1e-10, the map's table 1e-10; a wrong h or metric is O(1e-2))".into(),
        fair - 1.0 < 1e-7,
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
        "< 1e-10 (DOP853 at rtol 1e-13; docs/MATH.md 4.3 observes 1e-13)".into(),
        dq < 1e-10 && dh < 1e-10,
    );
    if let Some((q, hs, how)) = refs.solution {
        let eq = ((rep.q() - q) / q).abs();
        let eh = ws
            .iter()
            .zip(&hs)
            .map(|(w, h)| (rep.h(*w) - h).abs())
            .fold(0.0, f64::max);
        r.claim(
            &format!("the solution against the {how}: q and h(0.25, 0.5, 0.75)"),
            "docs/MATH.md sections 4.6, 4.8",
            format!("q {rep_q:.13} vs {q:.13} ({eq:.1e} relative); h {eh:.1e}", rep_q = rep.q()),
            "< 1e-10 (the reference by bisection to 1e-15 with 1600-point Gauss-Legendre; the solver's table to about 1e-12)".into(),
            eq < 1e-10 && eh < 1e-10,
        );
    }
    let ratio = rep.max_feasible_ratio();
    let (measured, threshold, ok) = match refs.max_ratio {
        Some((want, how)) => {
            let e = ((ratio - want) / want).abs();
            (
                format!("{ratio:.10} vs {want:.10} ({how}): {e:.1e} relative"),
                "< 1e-9 (quadrature at a square-root end point, docs/MATH.md 4.4)".to_string(),
                e < 1e-9,
            )
        }
        None => {
            // scale a_k to just inside and just outside the limit
            let k = rep.axis();
            let others = (0..D)
                .filter(|&i| i != k)
                .map(|i| a[i] * a[i])
                .sum::<f64>()
                .sqrt();
            let at = |f: f64| {
                let mut b = a;
                b[k] = a[k].signum() * f * ratio * others;
                Reparam::solve(&erased, &b, &SolveOptions::default()).is_ok()
            };
            let (inside, outside) = (at(1.0 - 1e-4), at(1.0 + 1e-4));
            (
                format!(
                    "ratio {ratio:.8}: x(1 - 1e-4) solves: {inside}; x(1 + 1e-4) solves: {outside}"
                ),
                "inside solves, outside is refused".to_string(),
                inside && !outside,
            )
        }
    };
    r.claim(
        &format!(
            "largest feasible |a_k|/|a_others| along axis {} (W(q_min) = {:.4}{})",
            rep.axis() + 1,
            rep.w_qmin(),
            if rep.sheared() { ", sheared" } else { "" }
        ),
        "docs/MATH.md section 4.4 (feasibility), section 5.1 (shear)",
        measured,
        threshold,
        ok,
    );
    let fair = fraction(&s, a, false, length, region);
    let naive = fraction(&s, a, true, length, region);
    let limit = share_limit(length, D as i32);
    r.claim(
        &format!("length fraction in {region_name} matches its area/volume share {share:.6} (L = {length})"),
        "sections 4-5",
        format!("fair {fair:.6} (err {:.1e}), naive {naive:.6} (err {:.1e})", fair - share, naive - share),
        format!("fair err < {limit:.1e} < naive err ({SHARE_LIMIT_TEXT})"),
        (fair - share).abs() < limit && (naive - share).abs() > limit,
    );
}

/// Run the sections.
pub fn run(r: &mut Report, quick: bool) {
    let l = if quick { 1000.0 } else { 4000.0 };
    let ws = [0.25, 0.5, 0.75];
    let solved = |oc: &OneCoordinate| {
        let q = oc.q();
        (q, ws.map(|w| oc.h(q, w)))
    };
    let (a, b) = (2.0, 1.0);
    let torus = Torus::new(a, b).expect("valid");
    let ta = torus.default_direction();
    let tref = OneCoordinate::torus(a, b, ta[0], ta[1]);
    let (tq, th) = solved(&tref);
    let q_of_r = |rr: f64| (ta[0] * ta[0] + b * b * ta[1] * ta[1] / (rr * rr)).sqrt();
    space(
        r,
        "torus a=2, b=1",
        torus,
        ta,
        "the outer half x1^2 + x2^2 > a^2",
        0.5 + b / (PI * a),
        &|x: &SVector<f64, 3>| x[0] * x[0] + x[1] * x[1] > a * a,
        l,
        &Refs {
            naive_ratio: Some(q_of_r(a - b) / q_of_r(a + b)),
            max_ratio: Some((
                tref.max_feasible_ratio(),
                "1 / int b sqrt(R^2/(a-b)^2 - 1) / R by quadrature; docs: 1.3476623123626543",
            )),
            solution: Some((
                tq,
                th,
                "plain quadrature of dw/dh (docs/MATH.md 4.6, eq. 37)",
            )),
            paper: true,
        },
    );
    // cube arc lengths of Definition 1's covering radius on the surfaces
    let filling: &[f64] = if quick {
        &[10.0, 31.6]
    } else {
        &[10.0, 31.6, 100.0]
    };
    crate::filling::definition1_fair(
        r,
        "torus",
        &Torus::new(a, b).expect("valid"),
        [ta[0], ta[1]],
        filling,
    );
    // the second torus row of docs/MATH.md 4.8, and h' at the seam
    let a2 = SVector::from([1.0, 2f64.sqrt() - 1.0]);
    let tor = Reparam::solve(
        &AnyMetric::new(Torus::default()),
        &a2,
        &SolveOptions::default(),
    )
    .expect("feasible");
    let t2 = OneCoordinate::torus(a, b, a2[0], a2[1]);
    let q2 = t2.q();
    let e = ((tor.q() - q2) / q2)
        .abs()
        .max((tor.h(0.25) - t2.h(q2, 0.25)).abs());
    // h'(0) = 1 / (dw/dh at h = 0), h'(1) = 1 / (dw/dh at h = 1): the seam
    let hp = 1.0 / t2.dwdh(0.0, q2);
    let e_seam = (tor.h_prime(0.0) - hp)
        .abs()
        .max((tor.h_prime(1.0) - hp).abs());
    r.claim(
        "torus, a = (1, sqrt2 - 1): q, h(0.25) and h'(0), h'(1) (the smooth seam of paper 5.3) against plain quadrature of docs/MATH.md 4.6",
        "docs/MATH.md sections 4.5, 4.8, paper 5.3",
        format!("q, h: {e:.1e}; h'(0), h'(1) vs 1/(dw/dh)(0) = {hp:.13}: {e_seam:.1e}"),
        "< 1e-10 (reference bisection 1e-15; the solver's table about 1e-12)".into(),
        e < 1e-10 && e_seam < 1e-10,
    );
    let an = Annulus::default();
    let (r0, r1) = (an.r0(), an.r1());
    let aa = SVector::from(ANNULUS_ALPHA);
    let (aq, ah) = annulus_closed_form(r0, r1, aa[0], aa[1], &ws);
    let (ka, kb) = (
        (r1 - r0).powi(2) * aa[0] * aa[0],
        4.0 * PI * PI * aa[1] * aa[1],
    );
    space(
        r,
        "annulus r0=1, r1=2",
        an,
        // Irrational, so the curve is dense (a rational direction closes);
        // steep enough that the naive curve is visibly unfair.
        aa,
        "r < 1.5",
        1.25 / 3.0,
        &|x: &SVector<f64, 2>| x[0].hypot(x[1]) < 1.5,
        l,
        &Refs {
            naive_ratio: Some((ka / (r0 * r0) + kb).sqrt() / (ka / (r1 * r1) + kb).sqrt()),
            max_ratio: Some((
                annulus_max_ratio(r0, r1),
                "2 pi / (sqrt 3 - pi/3), docs/MATH.md 4.6",
            )),
            solution: Some((
                aq,
                [ah[0], ah[1], ah[2]],
                "closed form w(r) = a1/(2 pi a2) [sigma - arctan sigma] (eqs. 31-33)",
            )),
            paper: true,
        },
    );
    let (c0, c1, cm) = ((0.2 * PI).cos(), (0.8 * PI).cos(), (0.3 * PI).cos());
    let sz = SphereZone::default();
    let sa = SVector::from(SPHERE_ALPHA);
    let sref = OneCoordinate::sphere_zone(sz.v0(), sz.v1(), sa[0], sa[1]);
    let (sq, sh) = solved(&sref);
    let dv = sz.v1() - sz.v0();
    let q_of_sin = |sn: f64| (4.0 * sa[0] * sa[0] + dv * dv * sa[1] * sa[1] / (sn * sn)).sqrt();
    space(
        r,
        "sphere zone v0=0.2, v1=0.8",
        sz,
        sa,
        "polar angle < 0.3 pi",
        (c0 - cm) / (c0 - c1),
        &move |x: &SVector<f64, 3>| x[2] > cm,
        l,
        &Refs {
            naive_ratio: Some(
                q_of_sin((PI * sz.v0()).sin().min((PI * sz.v1()).sin())) / q_of_sin(1.0),
            ),
            max_ratio: Some((
                sref.max_feasible_ratio(),
                "quadrature of eq. 39 at q_min; docs: 2.85184",
            )),
            solution: Some((
                sq,
                sh,
                "plain quadrature of dw/dh (docs/MATH.md 4.6, eq. 39)",
            )),
            paper: true,
        },
    );
    crate::filling::definition1_fair(r, "sphere zone", &sz, SPHERE_ALPHA, filling);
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
        &Refs {
            naive_ratio: None,
            max_ratio: Some((
                annulus_max_ratio(r2(t1).sqrt(), r2(t0).sqrt()),
                "the annulus between the reaches (docs/MATH.md 5.2)",
            )),
            solution: None,
            paper: false,
        },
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
        &Refs {
            naive_ratio: None,
            max_ratio: None,
            solution: None,
            paper: false,
        },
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

/// A fair-curve builder on `space` with its type erased ([`AnyMetric`],
/// which forwards every `Metric` method): the fair-curve machinery is then
/// the facade's, compiled once per dimension, not again in xtask for every
/// space type (the same numbers, `tests/integration/dynamic_fair.rs`).
pub(crate) fn builder<M, const D: usize>(space: M) -> FairCurveBuilder<AnyMetric<D>, D>
where
    M: Metric<D> + Send + Sync + 'static,
{
    FairCurve::builder(AnyMetric::new(space))
}

/// The curve on `space` along `alpha` (default: the golden direction).
pub(crate) fn curve<M, const D: usize>(
    space: &M,
    alpha: Option<[f64; D]>,
    naive: bool,
) -> Result<FairCurve<AnyMetric<D>, D>, String>
where
    M: Metric<D> + Clone + Send + Sync + 'static,
{
    let a = alpha.map_or_else(|| *Direction::<D>::golden().vector(), SVector::from);
    builder(space.clone())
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
fn band_scatter<M: Metric<D> + Clone + Send + Sync + 'static, const D: usize>(
    name: &str,
    space: &M,
    alpha: Option<[f64; D]>,
    axis: usize,
    other: usize,
    cdf: &dyn Fn(f64) -> f64,
    nb: usize,
    length: f64,
) -> Result<SpaceScatter, String> {
    let err = |e: ldcurves::fair::FairError| format!("{name}: {e}");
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
