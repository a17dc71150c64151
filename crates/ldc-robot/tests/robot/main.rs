//! The integration tests of ldc-robot, one test binary with one module per
//! subject.

mod errors;
mod metric;
mod support;
