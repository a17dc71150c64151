//! The integration tests of ldc-fair, one test binary (one link of the
//! tree) with one module per subject.

mod spectral;
mod support;
mod transport;
mod tt;
