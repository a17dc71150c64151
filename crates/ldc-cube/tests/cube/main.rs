//! The integration tests of ldc-cube, one test binary (one link of the
//! tree) with one module per subject.

mod polyline;
