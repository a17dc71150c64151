//! `ldc fairness` (not yet implemented: see issue 4).

use super::CliError;
use std::io::Write;

/// Arguments of `ldc fairness`.
#[derive(Debug, clap::Args)]
pub struct FairnessArgs {}

/// Run `ldc fairness`.
pub fn run(_args: FairnessArgs, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::usage("`ldc fairness` is not implemented yet"))
}
