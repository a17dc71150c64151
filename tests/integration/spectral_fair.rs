//! The spectral length-fair curve end to end (docs/MATH.md section 7.2):
//! the torus posed as a metric of several coordinates, through
//! `FairCurve::builder` (solve, refinement checks, tabulated map, odometer,
//! samples at equal Riemannian steps), against the closed-form area shares
//! of bands of the tube angle; the naive curve is the control that fails.

use ldc_tests::SeveralTorus;
use ldcurves::fair::measure::{compare, Region, ShareOptions};
use ldcurves::fair::spectral::SpectralOptions;
use ldcurves::fair::FairCurve;
use ldcurves::metric::Torus;
use nalgebra::SVector;
use std::f64::consts::PI;

/// Worst |length fraction - area share| over 6 bands of the tube angle for
/// 20,000 samples at equal Riemannian steps 0.05 (length 1000). The share
/// of `{v < p}` on the torus `a = 2, b = 1` is `p + b/(2 pi a) sin 2 pi p`
/// (closed form, compared with the quadrature of the shares too).
fn worst(naive: bool) -> (f64, &'static str) {
    let space = SeveralTorus(Torus::default());
    let c = FairCurve::builder(space.clone())
        .direction(SVector::from([1.0, (5f64.sqrt() - 1.0) / 2.0]))
        .naive(naive)
        // h' is sharply peaked: N = 64 (and 128 for the check) as the
        // solver's torus test, a 1D grid (the metric depends on v only)
        .spectral_options(SpectralOptions {
            grid: 64,
            ..SpectralOptions::default()
        })
        .build()
        .unwrap();
    let xs = c.midpoint_samples(20_000, 0.05).unwrap();
    let bands = Region::<2>::bands(1, 6).unwrap();
    let cmp = compare(&space, &xs, &bands, &ShareOptions::default()).unwrap();
    let cdf = |p: f64| p + 1.0 / (2.0 * PI * 2.0) * (2.0 * PI * p).sin();
    for (k, s) in cmp.shares().iter().enumerate() {
        let want = cdf((k + 1) as f64 / 6.0) - cdf(k as f64 / 6.0);
        assert!((s - want).abs() < 1e-9, "band {k}: share {s} vs {want}");
    }
    (cmp.worst().error, c.solver_name())
}

#[test]
fn spectral_length_fair_curve_tracks_area_and_the_naive_one_does_not() {
    // A low-discrepancy curve of length L misses a band's share by about
    // its discrepancy, 2^2 x 0.4 / L (docs/MATH.md section 2.7) = 1.6e-3 at
    // L = 1000; allow 3 times that. The naive curve spends its length by
    // the tube angle, not the area: off by ~b/(2 pi a) ~ 0.08 in a band.
    let limit = 3.0 * 4.0 * 0.4 / 1000.0;
    let (fair, solver) = worst(false);
    assert_eq!(solver, "spectral");
    assert!(fair < limit, "spectral fair curve: {fair:e} >= {limit:e}");
    let (naive, _) = worst(true);
    assert!(naive > limit, "the naive control passes too: {naive:e}");
}
