//! # ldc-cli: the `ldc` command line
//!
//! Curves, discrepancy, fairness, floor plans and the catalogue of spaces from a shell,
//! built on the [`ldcurves`] facade. One module per subcommand; argument
//! pieces shared by several subcommands live in [`args`], the input reader
//! in [`input`], the row writer in [`output`].
//!
//! Conventions shared by every subcommand:
//! * bad arguments or bad input data: a one-line message on stderr naming the
//!   argument (or file, line and column) and what would be valid, exit
//!   status 2, nothing on stdout (everything is validated before the first
//!   byte of output);
//! * a computation that fails: a one-line message, exit status 1;
//! * output goes to stdout or `--out FILE`, streamed (never held in memory);
//!   a reader that closes the pipe (`ldc curve ... | head`) ends the program
//!   quietly with status 0.
//!
//! ```
//! let mut out = Vec::new();
//! let mut err = Vec::new();
//! let code = ldc_cli::main_with(
//!     ["ldc", "curve", "--space", "cube:d=2", "--length", "1", "--samples", "3"],
//!     &mut out,
//!     &mut err,
//! );
//! assert_eq!(code, 0);
//! let text = String::from_utf8(out).unwrap();
//! assert!(text.starts_with("s,p1,p2,x1,x2\n"));
//! assert_eq!(text.lines().count(), 4); // the header and three rows
//! ```
#![warn(missing_docs)]

use clap::{Parser, Subcommand};
use std::io::Write;

pub mod args;
pub mod baseline;
pub mod coverage;
pub mod curve;
pub mod discrepancy;
pub mod drive;
mod error;
pub mod export;
pub mod fairness;
pub mod floor;
pub mod input;
pub mod output;
pub mod progress;
pub mod spaces;
pub mod split;

pub use error::{CliError, EXIT_FAILURE, EXIT_USAGE};

/// Low-discrepancy curves from the command line.
#[derive(Debug, Parser)]
#[command(name = "ldc", version, about, long_about = None)]
pub struct Cli {
    /// No progress bars (they are drawn on stderr only when it is a
    /// terminal and the work takes more than a second).
    #[arg(long, global = true)]
    pub quiet: bool,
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
    /// Measure the discrepancy of a point set or a polyline read from a file.
    Discrepancy(discrepancy::DiscrepancyArgs),
    /// Merge the exact L2 partials of `ldc discrepancy --block I,J --blocks B --partial-out P` into the value.
    Combine(discrepancy::combine::CombineArgs),
    /// Solve the fairness reparametrisation of a space for a direction.
    Fairness(fairness::FairnessArgs),
    /// List the built-in spaces, their parameters and defaults.
    Spaces(spaces::SpacesArgs),
    /// Length share of every free cell of a floor plan along a path.
    FloorShares(floor::shares::SharesArgs),
    /// A classical coverage path (boustrophedon, spiral, Hilbert, random walk, SMC) to compare the curves with.
    Baseline(baseline::BaselineArgs),
    /// How well a path covers the unit square or a floor plan with a sensor of radius R.
    Coverage(coverage::CoverageArgs),
    /// Make a path drivable: turns of a minimum radius, the time-optimal speed profile.
    Drive(drive::DriveArgs),
    /// Write a path in a format robots load (nav_msgs/Path, GeoJSON, QGroundControl plan, WPL).
    Export(export::ExportArgs),
    /// Share a path among robots (arc offsets) or battery sorties.
    Split(split::SplitArgs),
}

/// Run a parsed command line, writing results to `out`.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<(), CliError> {
    let show = progress::enabled(cli.quiet);
    match cli.command {
        Command::Curve(a) => curve::run(a, show, out),
        Command::Discrepancy(a) => discrepancy::run(a, show, out),
        Command::Combine(a) => discrepancy::combine::run(a, out),
        Command::Fairness(a) => fairness::run(a, out),
        Command::Spaces(a) => spaces::run(a, out),
        Command::FloorShares(a) => floor::shares::run(a, out),
        Command::Baseline(a) => baseline::run(a, out),
        Command::Coverage(a) => coverage::run(a, out),
        Command::Drive(a) => drive::run(a, out),
        Command::Export(a) => export::run(a, out),
        Command::Split(a) => split::run(a, out),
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
        Err(e) => return clap_error(&e, out, err),
    };
    let result = run(cli, out).and_then(|()| out.flush().map_err(CliError::from));
    match result {
        Ok(()) => 0,
        Err(e) if e.is_quiet() => e.code,
        Err(e) => {
            let _ = writeln!(err, "error: {}", e.message);
            e.code
        }
    }
}

/// Print clap's answer: `--help` and `--version` on stdout (status 0),
/// errors folded into one line on stderr (status 2).
fn clap_error(e: &clap::Error, out: &mut dyn Write, err: &mut dyn Write) -> i32 {
    if !e.use_stderr() {
        let _ = write!(out, "{e}");
        return 0;
    }
    // clap's message is multi-line: fold the part before the usage section.
    let text = e.to_string();
    let msg: Vec<&str> = text
        .lines()
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    let _ = writeln!(err, "{} (see `ldc --help`)", msg.join(" "));
    EXIT_USAGE
}

/// Entry point of the `ldc` binary: real arguments, buffered stdout, stderr.
pub fn main_from_env() -> i32 {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
    let mut err = std::io::stderr();
    main_with(std::env::args_os(), &mut out, &mut err)
}
