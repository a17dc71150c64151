//! The integration tests of ldc-discrepancy, one test binary (one link of
//! the tree) with one module per subject.

mod borrowed;
mod common;
mod curve;
mod exact_l2;
mod properties;
mod qmc_kernels;
mod qmc_partials;
mod scipy_fixtures;
mod star_large;
mod threads;
