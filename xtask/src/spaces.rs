//! Claims of sections 4-5 (fair curves on spaces): per space, Q before
//! (naive) and after (fair) the reparametrisation, the feasibility limit,
//! shooting against quadrature, and length-versus-area fractions of a
//! region for the fair and the naive curve.

use crate::report::Report;
use ldcurves::fair::{FairCurve, RolledCurve};
use ldcurves::fairness::{q_stats, Reparam, SolveOptions};
use ldcurves::metric::{Annulus, Arm2, BuiltIn, So3Zone, SphereZone, Torus};
use nalgebra::SVector;
use std::f64::consts::PI;

/// Length fraction of `region` (samples at equal Riemannian steps).
fn fraction<M: BuiltIn<D, E> + Clone, const D: usize, const E: usize>(
    space: &M,
    alpha: Option<SVector<f64, D>>,
    naive: bool,
    length: f64,
    region: &dyn Fn(&SVector<f64, E>) -> bool,
) -> f64 {
    let c = FairCurve::<M, D, E>::new(space.clone(), alpha, None, naive).expect("valid");
    let ds = 0.02;
    let n = (length / ds) as usize;
    let inside = (0..n)
        .filter(|i| region(&c.point((*i as f64 + 0.5) * ds).expect("valid").1))
        .count();
    inside as f64 / n as f64
}

#[allow(clippy::too_many_arguments)]
fn space<M: BuiltIn<D, E> + Clone, const D: usize, const E: usize>(
    r: &mut Report,
    name: &str,
    s: M,
    alpha: Option<SVector<f64, D>>,
    region_name: &str,
    share: f64,
    region: &dyn Fn(&SVector<f64, E>) -> bool,
    length: f64,
) {
    r.section(&format!(
        "Fair curves: {name} (paper sections 4-5, MATH.md 4-5)"
    ));
    let a = alpha.unwrap_or_else(|| s.default_direction());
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
        "MATH.md 4, Algorithm 1",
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
        "MATH.md 4",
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
        "MATH.md 4 (feasibility), 5 (shear)",
        format!(
            "max feasible |a_k|/|a_others| = {:.10}",
            rep.max_feasible_ratio()
        ),
        "W(q_min) < 1".into(),
        rep.w_qmin() < 1.0,
    );
    let fair = fraction(&s, Some(a), false, length, region);
    let naive = fraction(&s, Some(a), true, length, region);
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
    space(
        r,
        "torus a=2, b=1",
        Torus::new(a, b).expect("valid"),
        None,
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
        "MATH.md 4, paper 5.3",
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
        Some(SVector::from([5.0, (5f64.sqrt() - 1.0) / 2.0])),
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
        Some(SVector::from([1.0, 6f64.sqrt()])),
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
        None,
        "end-effector reach < 1",
        (1.0 - r2(t1)) / (r2(t0) - r2(t1)),
        &|x: &SVector<f64, 2>| x[0].hypot(x[1]) < 1.0,
        l,
    );
    space(
        r,
        "so3 zone, tilt in [0.3, 2.8]",
        So3Zone::default(),
        None,
        "tilt < 1 (R33 > cos 1)",
        (0.3f64.cos() - 1f64.cos()) / (0.3f64.cos() - 2.8f64.cos()),
        &|x: &SVector<f64, 9>| x[8] > 1f64.cos(),
        l,
    );
    r.section("Fair curves: cube surface by rolling (paper 5.1, MATH.md 5)");
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = RolledCurve::new([1.0, g], [0.0, 0.0]).expect("valid");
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
        "MATH.md 5",
        format!("max |fraction - 1/6| = {worst:.1e}"),
        "< 3e-3".into(),
        worst < 3e-3,
    );
    let hx = high as f64 / n as f64;
    r.claim(
        "region x > 0.8 of the cube [0,1]^3 gets 0.3 of the length",
        "MATH.md 5",
        format!("{hx:.5}"),
        "|err| < 3e-3".into(),
        (hx - 0.3).abs() < 3e-3,
    );
}
