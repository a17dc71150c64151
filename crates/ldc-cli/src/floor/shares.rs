//! `ldc floor-shares`: how fairly a path shares its length among the free
//! cells of a floor plan (docs/MATH.md section 9): for every free cell the
//! length of the path inside it, its share of the total length and the
//! relative error `share * N - 1` against the fair share `1/N`, `N` the
//! number of free cells. Exact: each segment is clipped to the cells it
//! crosses; a piece lying on a grid line between two free cells is split
//! evenly between them.
//!
//! Output (`--format json`, the default): `{"domain", "n", "length",
//! "free_cells", "fair_share", "worst_relative_error", "worst",
//! "columns", "rows", "n_rows"}`, one row per free cell (row-major from
//! the bottom row) with the columns `column, row, x, y, length, share,
//! relative_error` (`x, y` the cell's centre in map coordinates); `worst`
//! is the row of the cell with the largest `|relative_error|`. `--format
//! csv` writes the rows alone.

use super::{load_map, map_json, path_error, read_path};
use crate::args::{DomainArg, DomainArgs};
use crate::input::HeaderArg;
use crate::output::{object, open_out, Format, RowWriter};
use crate::CliError;
use ldcurves::floor::{cell_shares, CellShare, FloorMap};
use ldcurves::Budget;
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `ldc floor-shares`.
#[derive(Debug, clap::Args)]
pub struct SharesArgs {
    /// The path: a file whose rows are its vertices in map coordinates
    /// (columns x1, x2, as `ldc curve --space grid:FILE` writes them; a
    /// file without a header has two columns); `-` reads standard input.
    #[arg(long)]
    pub input: PathBuf,
    /// Whether the first row of a text file is a header (auto: unless it is all numbers).
    #[arg(long, value_enum, default_value = "auto")]
    pub header: HeaderArg,
    /// The floor plan (`grid:FILE`; required).
    #[command(flatten)]
    pub domain: DomainArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: Format,
    /// Write to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// The columns of a row.
const COLUMNS: [&str; 7] = [
    "column",
    "row",
    "x",
    "y",
    "length",
    "share",
    "relative_error",
];

fn row(map: &FloorMap, c: &CellShare) -> [f64; 7] {
    let [x, y] = map.centre(c.column, c.row);
    [
        c.column as f64,
        c.row as f64,
        x,
        y,
        c.length,
        c.share,
        c.relative_error,
    ]
}

/// Run `ldc floor-shares`.
pub fn run(args: SharesArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let DomainArg::Grid(file) = &args.domain.domain else {
        return Err(CliError::usage(
            "--domain: floor-shares measures a path on a floor plan; give --domain grid:FILE",
        ));
    };
    let map = load_map("--domain", file, args.domain.cell)?;
    let path = read_path(&args.input, args.header, &Budget::unlimited().start())?;
    let s = cell_shares(&map, &path.vertices).map_err(|e| path_error(&path, &map, e))?;
    let worst = &s.cells[s.worst];
    let meta = object([
        ("domain", json!(args.domain.domain.to_string())),
        ("map", map_json(&map)),
        ("n", json!(path.vertices.len())),
        ("length", json!(s.length)),
        ("free_cells", json!(map.free_cells())),
        ("fair_share", json!(1.0 / map.free_cells() as f64)),
        ("worst_relative_error", json!(s.worst_relative_error())),
        ("worst", json!(row(&map, worst))),
    ]);
    let columns: Vec<String> = COLUMNS.iter().map(|c| c.to_string()).collect();
    let mut out = open_out(args.out.as_deref(), stdout)?;
    let mut w = RowWriter::begin(&mut *out, args.format, &columns, meta)?;
    for c in &s.cells {
        w.row(&row(&map, c))?;
    }
    w.finish()?;
    Ok(())
}
