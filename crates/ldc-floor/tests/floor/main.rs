//! The integration tests of ldc-floor, one test binary (one link of the
//! tree) with one module per subject.

mod maps;
mod measure;
