//! Output shared by the subcommands: rows of numbers as CSV (the contract
//! other tools rely on: a header line, then one row per point, full
//! round-trip precision) or JSON, streamed row by row; and single JSON
//! reports.

use crate::CliError;
use serde::Serialize;
use serde_json::{Map, Value};
use std::io::Write;

/// Output format of row-producing subcommands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated values with a header line.
    Csv,
    /// A JSON object `{..., "columns": [...], "rows": [[...], ...], "n_rows": N}`.
    Json,
}

/// Streams rows of numbers in a [`Format`].
pub struct RowWriter<'a> {
    out: &'a mut dyn Write,
    format: Format,
    rows: u64,
}

impl<'a> RowWriter<'a> {
    /// Start the output with its column names. `meta` are extra JSON fields
    /// (written before the rows), ignored for CSV.
    pub fn begin(
        out: &'a mut dyn Write,
        format: Format,
        columns: &[String],
        meta: Map<String, Value>,
    ) -> Result<Self, CliError> {
        match format {
            Format::Csv => writeln!(out, "{}", columns.join(","))?,
            Format::Json => {
                write!(out, "{{")?;
                for (k, v) in &meta {
                    serde_json::to_writer(&mut *out, k)?;
                    write!(out, ": ")?;
                    serde_json::to_writer(&mut *out, v)?;
                    write!(out, ", ")?;
                }
                write!(out, "\"columns\": ")?;
                serde_json::to_writer(&mut *out, columns)?;
                write!(out, ", \"rows\": [")?;
            }
        }
        Ok(RowWriter {
            out,
            format,
            rows: 0,
        })
    }

    /// Write one row.
    #[inline]
    pub fn row(&mut self, values: &[f64]) -> Result<(), CliError> {
        match self.format {
            Format::Csv => {
                for (k, v) in values.iter().enumerate() {
                    if k > 0 {
                        self.out.write_all(b",")?;
                    }
                    write!(self.out, "{v:?}")?;
                }
                self.out.write_all(b"\n")?;
            }
            Format::Json => {
                if self.rows > 0 {
                    self.out.write_all(b",")?;
                }
                self.out.write_all(b"\n")?;
                serde_json::to_writer(&mut *self.out, values)?;
            }
        }
        self.rows += 1;
        Ok(())
    }

    /// Finish the output; returns the number of rows written.
    pub fn finish(self) -> Result<u64, CliError> {
        if self.format == Format::Json {
            writeln!(self.out, "\n], \"n_rows\": {}}}", self.rows)?;
        }
        self.out.flush()?;
        Ok(self.rows)
    }
}

/// Write one JSON report (one line).
pub fn write_json<T: Serialize>(out: &mut dyn Write, report: &T) -> Result<(), CliError> {
    serde_json::to_writer(&mut *out, report)?;
    writeln!(out)?;
    Ok(())
}

/// A JSON object from `(key, value)` pairs, in order.
pub fn object<K: Into<String>>(pairs: impl IntoIterator<Item = (K, Value)>) -> Map<String, Value> {
    pairs.into_iter().map(|(k, v)| (k.into(), v)).collect()
}

/// Open `--out FILE` or use stdout.
pub fn open_out<'a>(
    path: Option<&std::path::Path>,
    stdout: &'a mut dyn Write,
) -> Result<Box<dyn Write + 'a>, CliError> {
    match path {
        None => Ok(Box::new(stdout)),
        Some(p) => {
            let f = std::fs::File::create(p).map_err(|e| {
                CliError::usage(format!(
                    "--out {}: cannot create the file: {e}",
                    p.display()
                ))
            })?;
            Ok(Box::new(std::io::BufWriter::with_capacity(1 << 16, f)))
        }
    }
}
