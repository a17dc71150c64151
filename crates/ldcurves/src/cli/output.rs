//! Row output shared by the subcommands: CSV (the contract other tools rely
//! on: a header line, then one row per point, full round-trip precision) or
//! JSON, streamed row by row.

use std::io::Write;

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated values with a header line.
    Csv,
    /// A JSON object `{"columns": [...], "rows": [[...], ...], ...}`.
    Json,
}

/// Streams rows of numbers in a [`Format`].
pub struct RowWriter<'a> {
    out: &'a mut dyn Write,
    format: Format,
    rows: u64,
    meta: Vec<(String, String)>,
}

impl<'a> RowWriter<'a> {
    /// Start the output with its column names. `meta` are extra JSON fields
    /// (already JSON-encoded values), ignored for CSV.
    pub fn begin(
        out: &'a mut dyn Write,
        format: Format,
        columns: &[String],
        meta: Vec<(String, String)>,
    ) -> std::io::Result<Self> {
        match format {
            Format::Csv => writeln!(out, "{}", columns.join(","))?,
            Format::Json => {
                write!(out, "{{")?;
                for (k, v) in &meta {
                    write!(out, "{}: {v}, ", json_string(k))?;
                }
                let cols: Vec<String> = columns.iter().map(|c| json_string(c)).collect();
                write!(out, "\"columns\": [{}], \"rows\": [", cols.join(", "))?;
            }
        }
        Ok(RowWriter {
            out,
            format,
            rows: 0,
            meta,
        })
    }

    /// Write one row.
    #[inline]
    pub fn row(&mut self, values: &[f64]) -> std::io::Result<()> {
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
                self.out.write_all(b"\n[")?;
                for (k, v) in values.iter().enumerate() {
                    if k > 0 {
                        self.out.write_all(b", ")?;
                    }
                    write!(self.out, "{}", json_number(*v))?;
                }
                self.out.write_all(b"]")?;
            }
        }
        self.rows += 1;
        Ok(())
    }

    /// Finish the output.
    pub fn finish(self) -> std::io::Result<u64> {
        if self.format == Format::Json {
            writeln!(self.out, "\n], \"n_rows\": {}}}", self.rows)?;
        }
        let _ = &self.meta;
        self.out.flush()?;
        Ok(self.rows)
    }
}

/// A JSON string literal.
pub fn json_string(s: &str) -> String {
    let mut o = String::with_capacity(s.len() + 2);
    o.push('"');
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// A JSON number with round-trip precision (`null` for non-finite values,
/// which valid results never contain).
pub fn json_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:?}")
    } else {
        "null".to_string()
    }
}

/// Open `--out FILE` or use stdout.
pub fn open_out<'a>(
    path: Option<&std::path::Path>,
    stdout: &'a mut dyn Write,
) -> Result<Box<dyn Write + 'a>, super::CliError> {
    match path {
        None => Ok(Box::new(stdout)),
        Some(p) => {
            let f = std::fs::File::create(p).map_err(|e| {
                super::CliError::usage(format!(
                    "--out {}: cannot create the file: {e}",
                    p.display()
                ))
            })?;
            Ok(Box::new(std::io::BufWriter::with_capacity(1 << 16, f)))
        }
    }
}
