//! The exact star discrepancy relative to the domain: the largest `|Phi|`
//! over the cells of the cut grid, each solved exactly by its model (the
//! `model` module), row by row.

use super::model::Extremes;
use super::problem::Problem;
use ldc_core::{Meter, Par, Stop};

/// Extremes of `Phi` per cell (row-major by y cell), kept for the extreme
/// discrepancy's bounds.
#[derive(Clone, Debug)]
pub(crate) struct Grid2 {
    pub nxc: usize,
    pub nyc: usize,
    pub max: Vec<f64>,
    pub min: Vec<f64>,
}

/// The largest `|Phi|` found: its signed value, cell and point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Best {
    pub value: f64,
    pub cell: (usize, usize),
    pub at: [f64; 2],
}

impl Best {
    fn better(self, o: Best) -> Best {
        if o.value.abs() > self.value.abs() {
            o
        } else {
            self
        }
    }
}

/// Result of a pass: the best value, the grid if asked for, and why it
/// stopped early (if it did).
pub(crate) struct Pass {
    pub best: Best,
    pub grid: Option<Grid2>,
    pub stop: Option<Stop>,
}

fn row_best(cy: usize, ex: &[Extremes]) -> Best {
    let mut b = Best {
        value: 0.0,
        cell: (0, cy),
        at: [0.0, 0.0],
    };
    for (cx, e) in ex.iter().enumerate() {
        for (v, at) in [(e.max, e.at_max), (e.min, e.at_min)] {
            b = b.better(Best {
                value: v,
                cell: (cx, cy),
                at,
            });
        }
    }
    b
}

/// What one row gives: its best value and, if kept, its cells' extremes.
struct Row {
    best: Best,
    max: Vec<f64>,
    min: Vec<f64>,
}

/// Solve every cell; rows run in parallel, results in row order (the same
/// for every thread count). The meter is asked before each row, with the
/// cells of the rows before it as the work done (so a work limit stops at
/// the same row whatever the threads).
pub(crate) fn pass(problem: &Problem, keep: bool, par: Par, meter: &Meter) -> Pass {
    let (nxc, nyc) = (problem.xs.cells(), problem.ys.cells());
    let run = |cy: usize| -> Result<Row, Stop> {
        if let Some(stop) = meter.check((cy * nxc) as u64) {
            return Err(stop);
        }
        let ex: Vec<Extremes> = problem.row(cy).iter().map(|m| m.extremes()).collect();
        Ok(Row {
            best: row_best(cy, &ex),
            max: if keep {
                ex.iter().map(|e| e.max).collect()
            } else {
                Vec::new()
            },
            min: if keep {
                ex.iter().map(|e| e.min).collect()
            } else {
                Vec::new()
            },
        })
    };
    let rows: Vec<Result<Row, Stop>> = par.map((0..nyc).collect(), run);
    let mut best = Best {
        value: 0.0,
        cell: (0, 0),
        at: [0.0, 0.0],
    };
    let mut grid = keep.then(|| Grid2 {
        nxc,
        nyc,
        max: Vec::with_capacity(nxc * nyc),
        min: Vec::with_capacity(nxc * nyc),
    });
    let mut stop = None;
    for r in rows {
        match r {
            Ok(row) => {
                best = best.better(row.best);
                if let Some(g) = grid.as_mut() {
                    g.max.extend(row.max);
                    g.min.extend(row.min);
                }
            }
            Err(s) => {
                stop = stop.or(Some(s));
                if let Some(g) = grid.as_mut() {
                    // unknown rows: the trivial bounds |Phi| <= 1
                    g.max.extend(std::iter::repeat_n(1.0, nxc));
                    g.min.extend(std::iter::repeat_n(-1.0, nxc));
                }
            }
        }
    }
    Pass { best, grid, stop }
}
