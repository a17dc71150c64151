//! The one reader of point sets, polylines and paths: delimited text (comma,
//! tab or whitespace, as `numpy.savetxt` writes by default) or `.npy`, from a
//! file or standard input (`-`).
//!
//! Text rules:
//! * blank lines and lines starting with `#` are skipped (numpy's header
//!   comments);
//! * the delimiter is taken from the first row: a comma if it has one, else
//!   a tab, else runs of whitespace;
//! * the first row is a header unless every field of it is a number
//!   (`--header auto`, the default); `--header yes|no` decides instead;
//! * with a header, the columns `p1..pd` are the coordinates when present
//!   (so `ldc curve` output reads directly), otherwise every column whose
//!   first value is a number, except `s` (the arc length of the curve CSV
//!   contract, kept apart); without a header every column is a coordinate;
//!   the columns `t`, `v`, `heading` and `kappa` of a timed path (`ldc
//!   drive`) are kept apart like `s` ([`Table::column`]), and without
//!   `p1..pd` the columns `x1..xm` are the coordinates;
//!   paths on a floor plan are read with [`Coords::Embedded`]: the columns
//!   `x1..xm` (map coordinates) instead of `p1..pd`, and a header with `p1`
//!   but no `x1` is refused rather than read as map coordinates;
//! * every data row must have as many fields as the first one, and every
//!   coordinate must be a finite number: an error names the file, the line,
//!   the column and what would be valid. No row is ever skipped silently.
//!
//! `.npy` (recognised by its magic bytes, also on standard input): a 1-D
//! array is `n` points of dimension 1, a 2-D array `n x d`; little- or
//! big-endian `f64` or `f32`, C or Fortran order. Positions in its errors are
//! `row r, column c` (1-based).

use crate::CliError;
use ldcurves::Meter;
use std::io::BufRead;
use std::path::Path;

/// How to treat the first row of a text file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum HeaderArg {
    /// A header unless every field of the first row is a number.
    #[default]
    Auto,
    /// The first row is a header.
    Yes,
    /// The first row is data.
    No,
}

/// Which columns of a text file with a header are the coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Coords {
    /// `p1..pd`, the normalised parameters of the curve CSV contract.
    #[default]
    Normalised,
    /// `x1..xm`, the embedded point of the curve CSV contract (map
    /// coordinates on a floor plan).
    Embedded,
}

impl Coords {
    fn prefix(self) -> &'static str {
        match self {
            Coords::Normalised => "p",
            Coords::Embedded => "x",
        }
    }
}

/// A table of coordinates read from a file, with what is needed to name
/// the file position of any value in messages.
#[derive(Debug, Clone)]
pub struct Table {
    /// The file name as given (`<stdin>` for `-`).
    pub source: String,
    /// Coordinates per row.
    pub d: usize,
    /// Row-major coordinates, `n * d` values.
    pub data: Vec<f64>,
    /// The `s` column, when the file has one (text with a header only).
    pub s: Option<Vec<f64>>,
    /// The named columns of [`NAMED_COLUMNS`] the header has: name, 1-based
    /// file column, values.
    named: Vec<(String, usize, Vec<f64>)>,
    /// 1-based file column of each coordinate.
    columns: Vec<usize>,
    /// 1-based file column of `s`.
    s_column: Option<usize>,
    /// `(row, line)`: data row `row` is on line `line`, the rows after it on
    /// the following lines until the next entry.
    lines: Vec<(usize, usize)>,
    /// `.npy` input: positions are rows and columns, not lines.
    binary: bool,
}

/// Columns of a timed path kept apart from the coordinates, like `s`.
pub const NAMED_COLUMNS: [&str; 4] = ["t", "v", "heading", "kappa"];

impl Table {
    /// The values of a column of [`NAMED_COLUMNS`], when the header has it.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.named
            .iter()
            .find(|c| c.0 == name)
            .map(|c| c.2.as_slice())
    }

    /// Number of data rows.
    pub fn n(&self) -> usize {
        self.data.len() / self.d.max(1)
    }

    /// The file line of data row `row` (1-based; for `.npy` the row number).
    pub fn line_of(&self, row: usize) -> usize {
        if self.binary {
            return row + 1;
        }
        let k = self.lines.partition_point(|&(r, _)| r <= row);
        match k.checked_sub(1).map(|k| self.lines[k]) {
            Some((r, l)) => l + (row - r),
            None => row + 1,
        }
    }

    /// `file:line:column` of coordinate `coord` of data row `row`.
    pub fn locate(&self, row: usize, coord: usize) -> String {
        let col = self.columns.get(coord).copied().unwrap_or(coord + 1);
        self.position(row, col)
    }

    /// `file:line:column` of the `s` value of data row `row`.
    pub fn locate_s(&self, row: usize) -> String {
        self.position(row, self.s_column.unwrap_or(1))
    }

    /// `file:line` of data row `row`.
    pub fn locate_row(&self, row: usize) -> String {
        if self.binary {
            format!("{}: row {}", self.source, row + 1)
        } else {
            format!("{}:{}", self.source, self.line_of(row))
        }
    }

    fn position(&self, row: usize, col: usize) -> String {
        if self.binary {
            format!("{}: row {}, column {col}", self.source, row + 1)
        } else {
            format!("{}:{}:{col}", self.source, self.line_of(row))
        }
    }
}

/// Read `path` (`-` for standard input).
pub fn read_table(path: &Path, header: HeaderArg, meter: &Meter) -> Result<Table, CliError> {
    read_table_as(path, header, Coords::Normalised, meter)
}

/// [`read_table`] with the coordinate columns `coords` of a text header.
pub fn read_table_as(
    path: &Path,
    header: HeaderArg,
    coords: Coords,
    meter: &Meter,
) -> Result<Table, CliError> {
    let stdin = path.as_os_str() == "-";
    let source = if stdin {
        "<stdin>".to_string()
    } else {
        path.display().to_string()
    };
    let open_err = |e: std::io::Error| {
        CliError::usage(format!(
            "{source}: cannot read the input file: {e} (give a readable file, or - for standard input)"
        ))
    };
    let (reader, size): (Box<dyn BufRead>, Option<u64>) = if stdin {
        let r = std::io::BufReader::with_capacity(1 << 16, std::io::stdin());
        (Box::new(r), None)
    } else {
        let f = std::fs::File::open(path).map_err(open_err)?;
        // the size of a regular file only: a pipe or FIFO (`<(...)`) reports 0
        let size = f.metadata().ok().filter(|m| m.is_file()).map(|m| m.len());
        (
            Box::new(std::io::BufReader::with_capacity(1 << 16, f)),
            size,
        )
    };
    read_sized(reader, source, (header, coords), meter, size)
}

/// Read a table from any buffered reader (`source` names it in messages).
pub fn read_from(
    reader: Box<dyn BufRead>,
    source: String,
    header: HeaderArg,
    meter: &Meter,
) -> Result<Table, CliError> {
    read_sized(reader, source, (header, Coords::Normalised), meter, None)
}

/// [`read_from`] with the input's size in bytes when known, so that the
/// table is allocated once (memory stays near the size of the values).
fn read_sized(
    mut reader: Box<dyn BufRead>,
    source: String,
    header: (HeaderArg, Coords),
    meter: &Meter,
    size: Option<u64>,
) -> Result<Table, CliError> {
    let head = reader
        .fill_buf()
        .map_err(|e| CliError::usage(format!("{source}: cannot read the input: {e}")))?;
    if head.starts_with(b"\x93NUMPY") {
        return npy::read(reader, source, size);
    }
    text::read(reader, source, header, meter, size)
}

mod text {
    use super::*;

    #[derive(Clone, Copy)]
    enum Delim {
        Comma,
        Tab,
        Space,
    }

    fn split(line: &str, d: Delim) -> Vec<&str> {
        match d {
            Delim::Comma => line.split(',').map(str::trim).collect(),
            Delim::Tab => line.split('\t').map(str::trim).collect(),
            Delim::Space => line.split_whitespace().collect(),
        }
    }

    fn delimiter(line: &str) -> Delim {
        if line.contains(',') {
            Delim::Comma
        } else if line.contains('\t') {
            Delim::Tab
        } else {
            Delim::Space
        }
    }

    /// What the first row decided: the columns used and their names.
    struct Layout {
        delim: Delim,
        fields: usize,
        coords: Vec<usize>,
        names: Vec<String>,
        s: Option<usize>,
        named: Vec<usize>,
        want: Coords,
    }

    fn layout(first: &str, (header, want): (HeaderArg, Coords)) -> Layout {
        let delim = delimiter(first);
        let fields = split(first, delim);
        let all_numbers = fields.iter().all(|f| f.parse::<f64>().is_ok());
        let is_header = match header {
            HeaderArg::Auto => !all_numbers,
            HeaderArg::Yes => true,
            HeaderArg::No => false,
        };
        let n = fields.len();
        if !is_header {
            return Layout {
                delim,
                fields: n,
                coords: (0..n).collect(),
                names: vec![],
                s: None,
                named: vec![],
                want,
            };
        }
        let names: Vec<String> = fields.iter().map(|c| c.to_string()).collect();
        let find = |prefix: &str| {
            let mut coords = vec![];
            for k in 1.. {
                match names.iter().position(|c| *c == format!("{prefix}{k}")) {
                    Some(i) => coords.push(i),
                    None => break,
                }
            }
            coords
        };
        let mut coords = find(want.prefix());
        if coords.is_empty() && want == Coords::Normalised {
            coords = find(Coords::Embedded.prefix());
        }
        let s = names.iter().position(|c| c == "s");
        let named = (0..n)
            .filter(|&i| NAMED_COLUMNS.contains(&names[i].as_str()))
            .collect();
        Layout {
            delim,
            fields: n,
            coords,
            names,
            s,
            named,
            want,
        }
    }

    fn parse_err(source: &str, line: usize, col: usize, field: &str, name: &str) -> CliError {
        let what = if field.is_empty() {
            "an empty field".to_string()
        } else {
            format!("`{field}`")
        };
        CliError::usage(format!(
            "{source}:{line}:{col}: {what} is not a number (column `{name}`; every value must be a finite number)"
        ))
    }

    fn number(
        source: &str,
        line: usize,
        col: usize,
        field: &str,
        name: &str,
    ) -> Result<f64, CliError> {
        let v: f64 = field
            .parse()
            .map_err(|_| parse_err(source, line, col, field, name))?;
        if !v.is_finite() {
            return Err(CliError::usage(format!(
                "{source}:{line}:{col}: non-finite value {v} (column `{name}`; every value must be a finite number)"
            )));
        }
        Ok(v)
    }

    /// Data rows read before the table's size is estimated from the input's.
    const SIZE_SAMPLE: usize = 1024;

    pub(super) fn read(
        mut reader: Box<dyn BufRead>,
        source: String,
        header: (HeaderArg, Coords),
        meter: &Meter,
        size: Option<u64>,
    ) -> Result<Table, CliError> {
        let mut consumed = 0u64;
        let mut data_bytes = 0u64;
        let mut buf = String::new();
        let mut line_no = 0usize;
        let mut lay: Option<Layout> = None;
        let mut t = Table {
            source: source.clone(),
            d: 0,
            data: vec![],
            s: None,
            named: vec![],
            columns: vec![],
            s_column: None,
            lines: vec![],
            binary: false,
        };
        let mut expected_line = 0usize;
        loop {
            buf.clear();
            let read = reader.read_line(&mut buf).map_err(|e| {
                CliError::usage(format!(
                    "{source}:{}: cannot read: {e} (text must be UTF-8)",
                    line_no + 1
                ))
            })?;
            if read == 0 {
                break;
            }
            consumed += read as u64;
            line_no += 1;
            if line_no.is_multiple_of(4096) && meter.interrupted().is_some() {
                return Err(CliError::failure(format!(
                    "{source}: the time budget ran out while reading (at line {line_no}); raise --budget"
                )));
            }
            let line = buf.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let l = match &lay {
                Some(l) => l,
                None => {
                    let l = layout(line, header);
                    let is_header = !l.names.is_empty();
                    lay = Some(l);
                    if is_header {
                        continue;
                    }
                    lay.as_ref()
                        .ok_or_else(|| CliError::failure("internal: layout"))?
                }
            };
            let fields = split(line, l.delim);
            if fields.len() != l.fields {
                let what = if l.names.is_empty() {
                    "the first row"
                } else {
                    "the header"
                };
                return Err(CliError::usage(format!(
                    "{source}:{line_no}: {} fields, {what} has {} (every row needs one value per column)",
                    fields.len(),
                    l.fields
                )));
            }
            if t.d == 0 {
                choose_columns(&mut t, l, &fields, &source, line_no)?;
            }
            let row = t.data.len() / t.d;
            data_bytes += read as u64;
            if row == SIZE_SAMPLE {
                reserve(&mut t, size, consumed, data_bytes, row);
            }
            if line_no != expected_line {
                t.lines.push((row, line_no));
            }
            expected_line = line_no + 1;
            let name = |c: usize| {
                l.names
                    .get(c)
                    .cloned()
                    .unwrap_or_else(|| format!("c{}", c + 1))
            };
            for &c in &t.columns {
                let v = number(&source, line_no, c, fields[c - 1], &name(c - 1))?;
                t.data.push(v);
            }
            if let (Some(sv), Some(sc)) = (t.s.as_mut(), t.s_column) {
                sv.push(number(&source, line_no, sc, fields[sc - 1], "s")?);
            }
            for (name, c, v) in &mut t.named {
                v.push(number(&source, line_no, *c, fields[*c - 1], name)?);
            }
        }
        t.data.shrink_to_fit();
        if let Some(s) = t.s.as_mut() {
            s.shrink_to_fit();
        }
        if t.data.is_empty() {
            let why = if lay.is_some() {
                "no data rows after the header"
            } else {
                "empty input"
            };
            return Err(CliError::usage(format!(
                "{source}: {why} (at least one row of numbers is needed)"
            )));
        }
        Ok(t)
    }

    /// Reserve room for the rows still to come, estimated from the bytes per
    /// row so far and the bytes left of the input.
    fn reserve(t: &mut Table, size: Option<u64>, consumed: u64, data_bytes: u64, rows: usize) {
        let Some(size) = size else { return };
        let per_row = (data_bytes as f64 / rows as f64).max(1.0);
        let more = (size.saturating_sub(consumed) as f64 / per_row * 1.02) as usize + 16;
        t.data.reserve(more.saturating_mul(t.d));
        if let Some(s) = t.s.as_mut() {
            s.reserve(more);
        }
    }

    /// On the first data row: which columns are coordinates, and `s`.
    fn choose_columns(
        t: &mut Table,
        l: &Layout,
        first: &[&str],
        source: &str,
        line: usize,
    ) -> Result<(), CliError> {
        let mut cols = l.coords.clone();
        if cols.is_empty() && l.want == Coords::Embedded && l.names.iter().any(|c| c == "p1") {
            return Err(CliError::usage(format!(
                "{source}: the header has columns p1.. but no x1..: p are normalised to the bounding box; give the map coordinates x1, x2 (as `ldc curve --space grid:FILE` writes them)"
            )));
        }
        if cols.is_empty() {
            cols = (0..l.fields)
                .filter(|&i| {
                    Some(i) != l.s && !l.named.contains(&i) && first[i].parse::<f64>().is_ok()
                })
                .collect();
        }
        if cols.is_empty() {
            return Err(CliError::usage(format!(
                "{source}:{line}: no numeric columns (expected columns p1..pd, or numbers)"
            )));
        }
        t.columns = cols.iter().map(|c| c + 1).collect();
        t.d = cols.len();
        t.s_column = l.s.map(|c| c + 1);
        t.s = l.s.map(|_| Vec::new());
        t.named = l
            .named
            .iter()
            .map(|&i| (l.names[i].clone(), i + 1, Vec::new()))
            .collect();
        Ok(())
    }
}

mod npy;

/// Read everything from a reader (for tests and in-memory input).
pub fn read_bytes(
    bytes: Vec<u8>,
    source: &str,
    header: HeaderArg,
    meter: &Meter,
) -> Result<Table, CliError> {
    let r: Box<dyn BufRead> = Box::new(std::io::Cursor::new(bytes));
    read_from(r, source.to_string(), header, meter)
}
