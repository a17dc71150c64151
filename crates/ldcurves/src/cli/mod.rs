//! The `ldc` command line: argument parsing and one module per subcommand.
//!
//! Conventions shared by every subcommand:
//! * bad arguments or bad input data: a one-line message on stderr naming the
//!   argument (or file, line and column) and what would be valid, exit status 2,
//!   nothing on stdout;
//! * output goes to stdout or `--out FILE`, streamed (never held in memory).

use clap::{Parser, Subcommand};
use std::io::Write;

pub mod curve;
pub mod discrepancy;
pub mod fairness;
pub mod output;
pub mod spaces;
pub mod spec;

/// Low-discrepancy curves from the command line.
#[derive(Debug, Parser)]
#[command(name = "ldc", version, about, long_about = None)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands of `ldc`.
#[derive(Debug, Subcommand)]
#[allow(clippy::large_enum_variant)] // parsed once per process
pub enum Command {
    /// Generate a curve: samples at equal arc-length steps, or its exact polyline.
    Curve(curve::CurveArgs),
    /// Measure the discrepancy of a point set or a polyline read from CSV.
    Discrepancy(discrepancy::DiscrepancyArgs),
    /// Solve the fairness reparametrisation of a space for a direction.
    Fairness(fairness::FairnessArgs),
    /// List the built-in spaces, their parameters and defaults.
    Spaces(spaces::SpacesArgs),
}

/// An error that ends the program with a message and an exit status.
#[derive(Debug)]
pub struct CliError {
    /// One-line message (printed after `error: `).
    pub message: String,
    /// Exit status: 2 for bad arguments or bad input, 1 for failures of the computation.
    pub code: i32,
}

impl CliError {
    /// Bad argument or input (exit status 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: 2,
        }
    }

    /// The computation or the output failed (exit status 1).
    pub fn failure(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            code: 1,
        }
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::failure(format!("I/O error: {e}"))
    }
}

/// Run a parsed command line, writing results to `out`.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<(), CliError> {
    match cli.command {
        Command::Curve(a) => curve::run(a, out),
        Command::Discrepancy(a) => discrepancy::run(a, out),
        Command::Fairness(a) => fairness::run(a, out),
        Command::Spaces(a) => spaces::run(a, out),
    }
}

/// Parse `args` (including the program name) and run; returns the exit status.
/// Errors are printed to `err` as one line.
pub fn main_with<I, S>(args: I, out: &mut dyn Write, err: &mut dyn Write) -> i32
where
    I: IntoIterator<Item = S>,
    S: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            if code == 0 {
                let _ = write!(out, "{e}");
            } else {
                // clap's message is multi-line: fold the part before the
                // usage section into one line.
                let text = e.to_string();
                let msg: Vec<&str> = text
                    .lines()
                    .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more"))
                    .map(str::trim)
                    .filter(|l| !l.is_empty())
                    .collect();
                let _ = writeln!(err, "{} (see `ldc --help`)", msg.join(" "));
            }
            return code;
        }
    };
    match run(cli, out) {
        Ok(()) => match out.flush() {
            Ok(()) => 0,
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                1
            }
        },
        Err(e) => {
            let _ = writeln!(err, "error: {}", e.message);
            e.code
        }
    }
}

/// Entry point of the `ldc` binary: real arguments, buffered stdout, stderr.
pub fn main_from_env() -> i32 {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
    let mut err = std::io::stderr();
    main_with(std::env::args_os(), &mut out, &mut err)
}
