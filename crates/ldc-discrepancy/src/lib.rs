//! # ldc-discrepancy: how uniform is a point set or a curve?
//!
//! Modules (filled by issues 5 and 6):
//! * L2 family of point sets (Warnock L2-star, centered, wrap-around, mixture);
//! * the ergodic metric of Mathew and Mezic, for points and polylines;
//! * star and extreme discrepancy of curves (paper eq. 8);
//! * the L-infinity star discrepancy of point sets (paper eq. 1), in `star`.
#![warn(missing_docs)]
pub mod star;
