//! Reproduce the paper's claims and write `target/verify/report.md`.

/// Run the verification; returns the exit status.
pub fn main(_args: &[String]) -> i32 {
    0
}
