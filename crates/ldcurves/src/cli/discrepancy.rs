//! `ldc discrepancy` (not yet implemented: see issue 5).

use super::CliError;
use std::io::Write;

/// Arguments of `ldc discrepancy`.
#[derive(Debug, clap::Args)]
pub struct DiscrepancyArgs {}

/// Run `ldc discrepancy`.
pub fn run(_args: DiscrepancyArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::usage("`ldc discrepancy` is not implemented yet"))
}
