//! The integration tests of ldc-ode, one test binary (one link of the
//! tree) with one module per subject.

mod bvp;
mod core_cases;
