//! Equidistribution on every space: the fraction of a fair curve's length
//! inside a region of the embedding matches the region's share of the
//! area/volume (closed forms below), and the same test fails for the naive
//! curve where the naive curve is unfair.
//!
//! Length fractions are estimated from samples at equal Riemannian
//! arc-length steps `ds` (the fraction of samples in the region is a
//! Riemann sum of the length fraction; its error is at most about
//! `ds * crossings / L`, below 1e-4 here). The tolerance `TOL = 3e-3` is
//! an order of magnitude above the observed errors of the fair curves at
//! length 1000-2000 (1e-4 .. 1e-3, printed by the tests; a curve's
//! discrepancy decays like 1/L) and an order of magnitude below the naive
//! curves' errors (2e-2 .. 1e-1).
#![allow(clippy::float_cmp, clippy::panic)] // exact round-trip comparisons are intended in tests

use ldcurves::fair::measure::{compare, sample_fraction, Region, ShareOptions};
use ldcurves::fair::{FairCurve, RolledCurve};
use ldcurves::metric::{Annulus, Arm2, Embedding, Metric, So3Zone, SphereZone, Torus};
use nalgebra::SVector;
use std::f64::consts::PI;

const TOL: f64 = 3e-3;
const LEN_ARM: f64 = 6000.0;

fn curve<M: Metric<D> + Clone + Sync, const D: usize>(
    space: &M,
    alpha: SVector<f64, D>,
    naive: bool,
) -> FairCurve<M, D> {
    FairCurve::builder(space.clone())
        .direction(alpha)
        .naive(naive)
        .build()
        .unwrap()
}

/// Length fraction of a region of the embedding, from samples at equal
/// Riemannian steps `ds` (`ldc_fair::measure::sample_fraction`).
fn fraction<M, const D: usize, const E: usize>(
    space: &M,
    alpha: SVector<f64, D>,
    naive: bool,
    length: f64,
    ds: f64,
    region: impl Fn(&SVector<f64, E>) -> bool,
) -> f64
where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    let c = curve(space, alpha, naive);
    let samples = c.midpoint_samples((length / ds) as usize, ds).unwrap();
    sample_fraction(samples.iter().map(|p| space.embed(p)), region).unwrap()
}

fn check<M, const D: usize, const E: usize>(
    name: &str,
    space: M,
    alpha: SVector<f64, D>,
    length: f64,
    share: f64,
    region: impl Fn(&SVector<f64, E>) -> bool + Copy,
) where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    let fair = fraction(&space, alpha, false, length, 0.02, region);
    let naive = fraction(&space, alpha, true, length, 0.02, region);
    println!(
        "{name}: share {share:.5}, fair {fair:.5} (err {:.1e}), naive {naive:.5} (err {:.1e})",
        fair - share,
        naive - share
    );
    assert!(
        (fair - share).abs() < TOL,
        "{name}: fair fraction {fair} vs share {share}"
    );
    assert!(
        (naive - share).abs() > TOL,
        "{name}: the naive curve should be unfair: {naive} vs {share}"
    );
}

#[test]
fn torus_outer_half() {
    // Outer half x1^2 + x2^2 > a^2: share 1/2 + b / (pi a).
    let (a, b) = (2.0, 1.0);
    let t = Torus::new(a, b).unwrap();
    check(
        "torus",
        t,
        t.default_direction(),
        1500.0,
        0.5 + b / (PI * a),
        |x| x[0] * x[0] + x[1] * x[1] > a * a,
    );
}

#[test]
fn annulus_inner_ring() {
    // r < 1.5 in the annulus 1 <= r <= 2: share (1.5^2 - 1) / (2^2 - 1).
    // A steep radial direction so that the naive curve is visibly unfair.
    check(
        "annulus",
        Annulus::default(),
        // Irrational (a rational direction gives a closed curve that is not dense).
        SVector::from([5.0, (5f64.sqrt() - 1.0) / 2.0]),
        1500.0,
        1.25 / 3.0,
        |x| x[0].hypot(x[1]) < 1.5,
    );
}

#[test]
fn sphere_zone_cap() {
    // Polar angle < 0.3 pi inside the zone [0.2 pi, 0.8 pi]; a steep polar
    // direction (feasible up to 2.85) so that the naive curve is visibly
    // unfair (with the default direction it is nearly fair on this zone).
    let (c0, c1, cm) = ((0.2 * PI).cos(), (0.8 * PI).cos(), (0.3 * PI).cos());
    check(
        "sphere-zone",
        SphereZone::default(),
        SVector::from([1.0, 6f64.sqrt()]),
        1500.0,
        (c0 - cm) / (c0 - c1),
        move |x| x[2] > cm,
    );
}

#[test]
fn arm2_workspace_disc() {
    // The end effector covers its annular workspace uniformly: reach < 1
    // has share (1 - r_min^2) / (r_max^2 - r_min^2), r(t)^2 = l1^2 + l2^2 + 2 l1 l2 cos t.
    let arm = Arm2::default();
    let (l1, l2) = arm.links();
    let (t0, t1) = arm.zone();
    let r2 = |t: f64| l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * t.cos();
    let share = (1.0 - r2(t1)) / (r2(t0) - r2(t1));
    check("arm2", arm, arm.default_direction(), LEN_ARM, share, |x| {
        x[0].hypot(x[1]) < 1.0
    });
}

#[test]
fn so3_zone_tilt_cap() {
    // Haar measure of tilt < 1 in the zone [0.3, 2.8]: (cos 0.3 - cos 1) / (cos 0.3 - cos 2.8);
    // R33 = cos(tilt).
    let (b0, b1) = (0.3_f64, 2.8_f64);
    let share = (b0.cos() - 1.0_f64.cos()) / (b0.cos() - b1.cos());
    let so3 = So3Zone::default();
    check(
        "so3-zone",
        so3,
        so3.default_direction(),
        2000.0,
        share,
        |x| x[8] > 1.0_f64.cos(),
    );
}

#[test]
fn cube_surface_faces() {
    let g = (5.0_f64.sqrt() - 1.0) / 2.0;
    let mut c = RolledCurve::builder()
        .direction([1.0, g])
        .start([0.0, 0.0])
        .build()
        .unwrap();
    let (len, ds) = (3000.0, 0.02);
    let n = (len / ds) as usize;
    let mut faces = [0usize; 6];
    let mut high = 0usize;
    for i in 0..n {
        let p = c.next_point((i as f64 + 0.5) * ds).unwrap();
        faces[p.face] += 1;
        high += usize::from(p.point[0] > 0.8);
    }
    // docs/MATH.md section 5.4: 0.1656 .. 0.1676 per face at length 3000.
    for f in faces {
        assert!((f as f64 / n as f64 - 1.0 / 6.0).abs() < TOL, "{faces:?}");
    }
    assert!((high as f64 / n as f64 - 0.3).abs() < TOL);
}

// Samples are at equal steps of Riemannian arc length: the embedded
// length between consecutive samples (a fine chord sum on the smooth torus
// curve, independent of the arc-length tables) is the step, to 1e-9.
#[test]
fn samples_are_equally_spaced_in_riemannian_length() {
    for naive in [false, true] {
        let c = FairCurve::builder(Torus::default())
            .naive(naive)
            .build()
            .unwrap();
        for r0 in [0.0, 37.0, 512.5] {
            let (p0, _) = c.point(r0).unwrap();
            let _ = p0;
            // cube arc lengths of r0 and r0 + 1
            let s0 = cube_arc_of(&c, r0);
            let s1 = cube_arc_of(&c, r0 + 1.0);
            let n = 20_000;
            let mut len = 0.0;
            let mut prev = emb(&c, s0);
            for i in 1..=n {
                let x = emb(&c, s0 + (s1 - s0) * i as f64 / n as f64);
                len += (x - prev).norm();
                prev = x;
            }
            assert!((len - 1.0).abs() < 1e-9, "naive {naive}, r0 {r0}: {len}");
        }
    }
}

fn cube_arc_of(c: &FairCurve<Torus, 2>, r: f64) -> f64 {
    // Bisection on the monotone length function (independent of its inverse).
    let (mut lo, mut hi) = (0.0, 1.0);
    while c.length_at_cube_arc(hi).unwrap() < r {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if c.length_at_cube_arc(m).unwrap() < r {
            lo = m;
        } else {
            hi = m;
        }
    }
    0.5 * (lo + hi)
}

fn emb(c: &FairCurve<Torus, 2>, s: f64) -> SVector<f64, 3> {
    c.space().embed(&c.params_at_cube_arc(s))
}

// Bands of the parameter box (and their halves) on every space with a
// metric: shares by quadrature (`ldc_fair::measure`, checked against the
// closed forms of the band shares), fractions of the fair curve's samples
// within TOL, the naive curve's beyond it somewhere.
#[test]
fn parameter_bands_on_every_space() {
    fn bands<M: Metric<D> + Clone + Sync, const D: usize>(
        name: &str,
        space: M,
        alpha: SVector<f64, D>,
        axis: usize,
        cdf: impl Fn(f64) -> f64,
    ) {
        let other = if axis == 0 { 1 } else { 0 };
        let mut regions = Region::<D>::bands(axis, 5).unwrap();
        let half = Region::band(other, 0.0, 0.5).unwrap();
        let halves: Vec<_> = regions.iter().filter_map(|r| r.intersect(&half)).collect();
        regions.extend(halves);
        let (l, ds) = (3000.0, 0.02);
        let n = (l / ds) as usize;
        let o = ShareOptions::default();
        let fair = curve(&space, alpha, false).midpoint_samples(n, ds).unwrap();
        let fair = compare(&space, &fair, &regions, &o).unwrap();
        let naive = curve(&space, alpha, true).midpoint_samples(n, ds).unwrap();
        let naive = compare(&space, &naive, &regions, &o).unwrap();
        for k in 0..5 {
            let want = cdf((k + 1) as f64 / 5.0) - cdf(k as f64 / 5.0);
            assert!((fair.shares()[k] - want).abs() < 1e-10, "{name} band {k}");
            assert!(
                (fair.shares()[5 + k] - 0.5 * want).abs() < 1e-10,
                "{name} half {k}"
            );
        }
        let (wf, wn) = (fair.worst(), naive.worst());
        println!(
            "{name}: worst fair {:.1e} (region {}), naive {:.1e}",
            wf.error, wf.index, wn.error
        );
        assert!(wf.error < TOL, "{name}: {wf:?}");
        assert!(
            wn.error > TOL,
            "{name}: the naive curve should be unfair: {wn:?}"
        );
    }
    let t = Torus::default();
    bands("torus", t, t.default_direction(), 1, |p| {
        p + 1.0 / (4.0 * PI) * (2.0 * PI * p).sin()
    });
    let an = Annulus::default();
    bands(
        "annulus",
        an,
        SVector::from([5.0, (5f64.sqrt() - 1.0) / 2.0]),
        0,
        |p| {
            let r = an.radius(p);
            (r * r - 1.0) / 3.0
        },
    );
    let sz = SphereZone::default();
    let (c0, c1) = ((PI * sz.v0()).cos(), (PI * sz.v1()).cos());
    bands(
        "sphere-zone",
        sz,
        SVector::from([1.0, 6f64.sqrt()]),
        1,
        |p| (c0 - sz.polar(p).cos()) / (c0 - c1),
    );
}

/// The generator of the reference values of docs/MATH.md section 4.8 (the
/// literals the tests of ldc-fair, the CLI and Python compare with): plain
/// quadrature of the closed forms of section 4.6 and the annulus's
/// explicit solution (`ldc_tests::reference`), which share no code with
/// the solver.
#[test]
fn reference_values_regenerate() {
    use ldc_tests::reference::{annulus_closed_form, annulus_max_ratio, OneCoordinate};
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let near = |x: f64, want: f64, what: &str| {
        assert!(
            (x - want).abs() < 1e-12 * want.abs().max(1.0),
            "{what}: {x} vs {want}"
        );
    };
    let t = OneCoordinate::torus(2.0, 1.0, 1.0, g);
    let q = t.q();
    near(q, 0.2762017631668548, "torus q");
    near(t.h(q, 0.25), 0.238_969_114_013_122_68, "torus h(0.25)");
    near(1.0 / t.dwdh(0.0, q), 0.950_044_772_391_893_4, "torus h'(0)");
    near(1.0 / t.dwdh(1.0, q), 0.950_044_772_391_893_4, "torus h'(1)");
    let t2 = OneCoordinate::torus(2.0, 1.0, 1.0, 2f64.sqrt() - 1.0);
    let q2 = t2.q();
    near(q2, 0.3968402868055655, "torus (1, sqrt2 - 1) q");
    near(
        t2.h(q2, 0.25),
        0.245_004_125_915_844_08,
        "torus (1, sqrt2 - 1) h(0.25)",
    );
    near(
        t.max_feasible_ratio(),
        1.347_662_312_362_654_3,
        "torus largest slope",
    );
    let a = OneCoordinate::annulus(1.0, 2.0, 0.3, 0.1);
    let qa = a.q();
    near(qa, 3.519_055_296_206_180_7, "annulus q (quadrature)");
    near(
        a.h(qa, 0.5),
        0.509_470_680_760_970_9,
        "annulus h(0.5) (quadrature)",
    );
    let (qc, hc) = annulus_closed_form(1.0, 2.0, 0.3, 0.1, &[0.5]);
    near(qc, 3.519_055_296_206_180_7, "annulus q (closed form)");
    near(
        hc[0],
        0.509_470_680_760_970_9,
        "annulus h(0.5) (closed form)",
    );
    near(
        annulus_max_ratio(1.0, 2.0),
        2.0 * PI / (3f64.sqrt() - PI / 3.0),
        "annulus limit",
    );
    assert!((a.max_feasible_ratio() - annulus_max_ratio(1.0, 2.0)).abs() < 1e-9);
    assert!((annulus_max_ratio(1.0, 2.0) - 9.1745).abs() < 5e-5);
    let s = OneCoordinate::sphere_zone(0.2, 0.8, 1.0, 1.0);
    let qs = s.q();
    near(qs, 0.5644342861310907, "sphere q");
    near(s.h(qs, 0.25), 0.254_251_755_340_729_14, "sphere h(0.25)");
    assert!(
        (s.max_feasible_ratio() - 2.85184).abs() < 5e-6,
        "sphere limit {}",
        s.max_feasible_ratio()
    );
}
