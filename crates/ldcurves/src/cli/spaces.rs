//! `ldc spaces` (not yet implemented: see issue 4).

use super::CliError;
use std::io::Write;

/// Arguments of `ldc spaces`.
#[derive(Debug, clap::Args)]
pub struct SpacesArgs {}

/// Run `ldc spaces`.
pub fn run(_args: SpacesArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::usage("`ldc spaces` is not implemented yet"))
}
