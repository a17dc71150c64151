//! The length of a path in each free cell against the fair share
//! `L / (number of free cells)` (docs/MATH.md section 9).

use super::path::{pieces, CellPath};
use crate::error::MeasureError;
use crate::FloorMap;

/// One free cell's share of the length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellShare {
    /// Column (from the left).
    pub column: usize,
    /// Row (from the bottom).
    pub row: usize,
    /// Length of the path inside the cell (map units).
    pub length: f64,
    /// `length / L`.
    pub share: f64,
    /// `share * (number of free cells) - 1`: 0 is a fair share.
    pub relative_error: f64,
}

/// Per-cell shares of a path (see [`cell_shares`]).
#[derive(Clone, Debug, PartialEq)]
pub struct CellShares {
    /// Total length `L` (map units).
    pub length: f64,
    /// Every free cell, row-major from the bottom row.
    pub cells: Vec<CellShare>,
    /// Index in `cells` of the cell with the largest `|relative_error|`.
    pub worst: usize,
}

impl CellShares {
    /// The largest `|relative_error|` over the free cells.
    pub fn worst_relative_error(&self) -> f64 {
        self.cells[self.worst].relative_error.abs()
    }
}

/// Length of the polyline through `vertices` (map coordinates) inside every
/// free cell, exact by clipping each segment to the cells it crosses (cost:
/// the cells crossed). A piece lying on a grid line between two free cells
/// is split evenly between them. Every segment must stay in the closed free
/// region.
///
/// ```
/// use ldc_floor::{cell_shares, FloorMap, TextOptions};
/// let m = FloorMap::from_text("..\n..\n", &TextOptions::default()).unwrap();
/// // the diagonal: half in each of the two cells it crosses
/// let s = cell_shares(&m, &[[0.0, 0.0], [2.0, 2.0]]).unwrap();
/// assert_eq!(s.cells[0].share, 0.5);
/// assert_eq!(s.cells[1].share, 0.0);
/// assert_eq!(s.worst_relative_error(), 1.0); // 0.5 * 4 - 1
/// ```
pub fn cell_shares(map: &FloorMap, vertices: &[[f64; 2]]) -> Result<CellShares, MeasureError> {
    cell_shares_runs(map, &[vertices])
}

/// [`cell_shares`] of a path with jumps: the polylines `runs`, one after
/// the other, their lengths added (a jump between two runs has no
/// length). Runs without length are skipped; all of them without length is
/// [`MeasureError::ZeroLength`].
///
/// ```
/// use ldc_floor::{cell_shares_runs, FloorMap, TextOptions};
/// let m = FloorMap::from_text("..\n", &TextOptions::default()).unwrap();
/// // a unit in each cell, with a jump between them: fair shares
/// let s = cell_shares_runs(&m, &[&[[0.0, 0.5], [1.0, 0.5]], &[[1.0, 0.2], [2.0, 0.2]]]).unwrap();
/// assert_eq!(s.worst_relative_error(), 0.0);
/// ```
pub fn cell_shares_runs(map: &FloorMap, runs: &[&[[f64; 2]]]) -> Result<CellShares, MeasureError> {
    let mut path = CellPath {
        segs: Vec::new(),
        total: 0.0,
    };
    for run in runs {
        match CellPath::new(map, run) {
            Ok(p) => {
                path.segs.extend(p.segs);
                path.total += p.total;
            }
            Err(MeasureError::ZeroLength) => {}
            Err(e) => return Err(e),
        }
    }
    if path.segs.is_empty() {
        return Err(MeasureError::ZeroLength);
    }
    let (nx, ny) = map.size();
    let mut acc = vec![(0.0f64, 0.0f64); nx * ny];
    let mut add = |c: (i64, i64), v: f64| {
        // Neumaier summation per cell
        let (s, comp) = &mut acc[c.1 as usize * nx + c.0 as usize];
        let t = *s + v;
        if s.abs() >= v.abs() {
            *comp += (*s - t) + v;
        } else {
            *comp += (v - t) + *s;
        }
        *s = t;
    };
    for seg in &path.segs {
        pieces(seg.a, seg.b, |p| {
            let len = (p.t1 - p.t0) * seg.len;
            let owners: Vec<(i64, i64)> = p
                .cells
                .iter()
                .take(if p.on_line { 2 } else { 1 })
                .copied()
                .filter(|c| map.is_free_at(c.0, c.1))
                .collect();
            let part = len / owners.len() as f64;
            for c in owners {
                add(c, part);
            }
        });
    }
    let n = map.free_cells() as f64;
    let mut cells = Vec::with_capacity(map.free_cells());
    let mut worst = 0;
    for j in 0..ny {
        for i in 0..nx {
            if !map.is_free(i, j) {
                continue;
            }
            let (s, c) = acc[j * nx + i];
            let l = s + c;
            let share = l / path.total;
            let e = share * n - 1.0;
            if e.abs()
                > cells
                    .get(worst)
                    .map_or(-1.0, |w: &CellShare| w.relative_error.abs())
            {
                worst = cells.len();
            }
            cells.push(CellShare {
                column: i,
                row: j,
                length: l * map.cell(),
                share,
                relative_error: e,
            });
        }
    }
    Ok(CellShares {
        length: path.total * map.cell(),
        cells,
        worst,
    })
}
