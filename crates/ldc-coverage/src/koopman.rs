//! Koopman's reference curves (*Search and Screening*, 1946/1980; docs/MATH.md
//! section 8): the coverage fraction against the normalised length
//! `tau = 2 r L / |Omega|` of an exhaustive search (parallel sweeps that
//! never overlap: every unit of swath is new) and of a random search (the
//! swath lands independently of what was already covered).

/// Exhaustive search: `P = min(1, tau)` (negative `tau` gives 0).
///
/// ```
/// use ldc_coverage::koopman;
/// assert_eq!(koopman::exhaustive(0.25), 0.25);
/// assert_eq!(koopman::exhaustive(3.0), 1.0);
/// ```
pub fn exhaustive(tau: f64) -> f64 {
    tau.clamp(0.0, 1.0)
}

/// Random search: `P = 1 - exp(-tau)` (negative `tau` gives 0), computed as
/// `-expm1(-tau)` so that small `tau` keeps its digits.
///
/// ```
/// use ldc_coverage::koopman;
/// assert!((koopman::random(1.0) - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
/// assert!((koopman::random(1e-12) / 1e-12 - 1.0).abs() < 1e-11);
/// ```
pub fn random(tau: f64) -> f64 {
    -(-tau.max(0.0)).exp_m1()
}
