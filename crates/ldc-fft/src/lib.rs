//! FFT plans for the pseudo-spectral solver of `ldc-fair` (docs/MATH.md
//! section 7.2): rustfft's planner behind one non-generic function.
//!
//! rustfft's planner is generic over the scalar; the crate that calls it
//! compiles every algorithm it may choose (the butterflies of every small
//! prime, the mixed-radix kernels, Bluestein and Rader), more than half
//! of the generated code of `ldc-fair`, and a library with unit tests is
//! compiled twice. Here it is compiled once; callers hold the plans as
//! `Arc<dyn Fft<f64>>` and run them through the trait object.

pub use rustfft::num_complex::Complex64;
pub use rustfft::Fft;
use std::sync::Arc;

/// The forward and the inverse (unnormalised) FFT of length `n`, as
/// rustfft plans them (its scalar algorithms: the workspace builds rustfft
/// without its SIMD sets, see the workspace `Cargo.toml`).
pub fn plans(n: usize) -> (Arc<dyn Fft<f64>>, Arc<dyn Fft<f64>>) {
    let mut planner = rustfft::FftPlanner::new();
    (planner.plan_fft_forward(n), planner.plan_fft_inverse(n))
}
