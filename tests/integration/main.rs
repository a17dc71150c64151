//! Cross-crate integration tests (one binary, one module per area).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    missing_docs,
    clippy::float_cmp
)]

mod coverage;
mod cube_precision;
mod docs_refs;
mod dynamic_fair;
mod facade_fair;
mod fair_spaces;
mod spectral_fair;
mod star_annulus;
mod user_space;
