//! `ldc curve`.
use super::CliError;
use std::io::Write;

/// Arguments of `ldc curve`.
#[derive(Debug, clap::Args)]
pub struct CurveArgs {}

/// Run `ldc curve`.
pub fn run(_args: CurveArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::usage("not yet"))
}
