//! Cross-crate integration tests (one binary, one module per area).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    missing_docs,
    clippy::float_cmp
)]

mod cli_curve;
mod cli_discrepancy_curve;
mod cli_fairness;
mod coverage;
mod fair_spaces;

/// Run `ldc ARGS...` in-process; returns (exit status, stdout, stderr).
pub fn run(args: &[&str]) -> (i32, String, String) {
    let mut out = Vec::new();
    let mut err = Vec::new();
    let mut all = vec!["ldc"];
    all.extend_from_slice(args);
    let code = ldcurves::cli::main_with(all, &mut out, &mut err);
    (
        code,
        String::from_utf8(out).unwrap(),
        String::from_utf8(err).unwrap(),
    )
}
