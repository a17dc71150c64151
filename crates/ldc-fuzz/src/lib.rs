//! # ldc-fuzz: property-based fuzzing of everything a user can type or feed
//!
//! Three targets, each a generator of inputs (a proptest [`Strategy`]) and a
//! check that states what must hold for *every* input:
//!
//! * [`Target::Reader`]: random bytes and random tables of awkward numbers
//!   (NaN, infinities, subnormals, huge values, negative zero, empty fields,
//!   words) with random delimiters and headers, through
//!   [`ldc_cli::input::read_bytes`]: either a table whose every value is
//!   finite, with as many rows as the text has data lines, or a usage error
//!   of one line;
//! * [`Target::Spec`]: random space specifications through the one parser,
//!   [`ldcurves::metric::Space`]: either a space whose canonical text parses
//!   back to the same space, or an error with a message;
//! * [`Target::Cli`]: random argument lists for `ldc` (subcommands, flags and
//!   values from a vocabulary that includes bad ones, small random input
//!   files), through [`ldc_cli::main_with`] with an output that refuses more
//!   than [`OUTPUT_CAP`] bytes (as a closed pipe does) and a watchdog: exit 0
//!   with valid output, or exit 1 or 2 with one line on stderr and nothing
//!   on stdout; never a panic, never a hang.
//!
//! `cargo test -p ldc-fuzz` runs a bounded number of cases per target;
//! `cargo xtask fuzz --minutes N` runs [`run_for`] for longer.
//!
//! ```
//! use ldc_fuzz::{check_spec, check_reader};
//! assert!(check_spec("torus:a=2,b=1").is_ok());
//! assert!(check_spec("torus:a=1,b=2").is_ok()); // an error with a message is fine
//! assert!(check_reader(b"0.1,0.2\n0.3,0.4\n", ldc_cli::input::HeaderArg::Auto).is_ok());
//! ```
#![warn(missing_docs)]

mod cli;
mod reader;
mod spec;

pub use cli::{check_cli, check_cli_code, check_run, cli_case, CliCase, OUTPUT_CAP};
pub use reader::{check_read_error, check_reader, check_table, reader_case, ReaderCase};
pub use spec::{check_spec, spec_text};

use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, TestRng, TestRunner};
use std::time::{Duration, Instant};

/// What is fuzzed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The input reader.
    Reader,
    /// The space-spec parser.
    Spec,
    /// The `ldc` entry point.
    Cli,
}

/// The numbers users and files produce, good and bad.
pub const AWKWARD_NUMBERS: &[&str] = &[
    "0",
    "1",
    "0.5",
    "0.25",
    "-0",
    "-0.0",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "Infinity",
    "4.9e-324",
    "2.2250738585072014e-308",
    "1e-300",
    "-1e-300",
    "1e308",
    "1.7976931348623157e308",
    "-1",
    "2",
    "1.0000000000000002",
    "0.9999999999999999",
    "1e",
    "abc",
    "",
    " 0.75 ",
    ".5",
    "5.",
    "+0.5",
    "0x10",
    "1_0",
    "3",
    "100",
    "1e9",
    "0.001",
    "12",
];

/// What a long run found.
#[derive(Debug, Default, Clone)]
pub struct RunReport {
    /// Cases run per target: reader, spec, cli.
    pub cases: [u64; 3],
    /// Command lines that passed, by exit status 0, 1, 2.
    pub cli_exit: [u64; 3],
    /// Descriptions of the failing cases (input and what went wrong).
    pub failures: Vec<String>,
}

/// Run every target in turn for `duration`, from `seed`; `progress` is
/// called now and then with the report so far.
pub fn run_for(duration: Duration, seed: u64, mut progress: impl FnMut(&RunReport)) -> RunReport {
    let mut seed_bytes = [0u8; 32];
    seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let rng = TestRng::from_seed(proptest::test_runner::RngAlgorithm::ChaCha, &seed_bytes);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    let (reader, spec, cli) = (reader_case(), spec_text(), cli_case());
    let start = Instant::now();
    let mut report = RunReport::default();
    let mut last = Instant::now();
    let mut exits = [0u64; 3];
    while start.elapsed() < duration {
        for target in [Target::Reader, Target::Spec, Target::Cli] {
            let outcome = match target {
                Target::Reader => one(&mut runner, &reader, |c| check_reader(&c.bytes, c.header)),
                Target::Spec => one(&mut runner, &spec, |s| check_spec(&s)),
                Target::Cli => one(&mut runner, &cli, |c| {
                    let code = check_cli_code(&c)?;
                    exits[code.clamp(0, 2) as usize] += 1;
                    Ok(())
                }),
            };
            report.cases[target as usize] += 1;
            report.cli_exit = exits;
            if let Err(e) = outcome {
                report.failures.push(format!("{target:?}: {e}"));
            }
        }
        if last.elapsed() > Duration::from_secs(5) {
            progress(&report);
            last = Instant::now();
        }
    }
    report
}

fn one<S: Strategy>(
    runner: &mut TestRunner,
    s: &S,
    check: impl FnOnce(S::Value) -> Result<(), String>,
) -> Result<(), String>
where
    S::Value: std::fmt::Debug,
{
    let tree = s
        .new_tree(runner)
        .map_err(|e| format!("generator failed: {e}"))?;
    let value = tree.current();
    let shown = format!("{value:?}");
    check(value).map_err(|e| format!("{e}\n    input: {shown}"))
}
