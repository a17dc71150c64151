//! Cellular decomposition of a polysquare region into rectangles of free
//! cells (docs/floorplans.md, "The boustrophedon").
//!
//! Sweep the rows from the bottom. In each row the free cells form maximal
//! runs `[a, b)`. A run that repeats exactly the run of a rectangle that
//! reached the row below extends that rectangle; any other run starts a new
//! one. This is the trapezoidal (boustrophedon-style) decomposition of a
//! polysquare: a rectangle ends where the free space beside it changes (a
//! wall appears, disappears or moves), so every rectangle can be swept by a
//! lawnmower of straight passes from wall to wall. Along columns instead of
//! rows for vertical sweeps (the map transposed).

use crate::FloorMap;

/// A rectangle of free cells: columns `i0..i1`, rows `j0..j1` (half-open).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CellRect {
    /// First column.
    pub i0: usize,
    /// One past the last column.
    pub i1: usize,
    /// First row.
    pub j0: usize,
    /// One past the last row.
    pub j1: usize,
}

impl CellRect {
    /// Columns.
    pub fn width(&self) -> usize {
        self.i1 - self.i0
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.j1 - self.j0
    }
}

/// Decompose free space into rectangles by row runs (`rows = true`) or by
/// column runs. Every free cell is in exactly one rectangle.
pub(crate) fn decompose(map: &FloorMap, rows: bool) -> Vec<CellRect> {
    let (nx, ny) = map.size();
    // along the sweep: `lines` lines of `len` cells
    let (lines, len) = if rows { (ny, nx) } else { (nx, ny) };
    let free = |line: usize, k: usize| {
        if rows {
            map.is_free(k, line)
        } else {
            map.is_free(line, k)
        }
    };
    let mut done: Vec<CellRect> = Vec::new();
    // open rectangles: (run start, run end, first line)
    let mut open: Vec<(usize, usize, usize)> = Vec::new();
    for line in 0..lines {
        let mut runs = Vec::new();
        let mut k = 0;
        while k < len {
            if free(line, k) {
                let a = k;
                while k < len && free(line, k) {
                    k += 1;
                }
                runs.push((a, k));
            } else {
                k += 1;
            }
        }
        let mut next = Vec::with_capacity(runs.len());
        for &(a, b) in &runs {
            match open.iter().position(|&(oa, ob, _)| oa == a && ob == b) {
                Some(p) => next.push(open.swap_remove(p)),
                None => next.push((a, b, line)),
            }
        }
        for (a, b, l0) in open.drain(..) {
            done.push(rect(rows, a, b, l0, line));
        }
        open = next;
    }
    for (a, b, l0) in open {
        done.push(rect(rows, a, b, l0, lines));
    }
    done.sort_by_key(|r| (r.j0, r.i0, r.j1, r.i1));
    done
}

fn rect(rows: bool, a: usize, b: usize, l0: usize, l1: usize) -> CellRect {
    if rows {
        CellRect {
            i0: a,
            i1: b,
            j0: l0,
            j1: l1,
        }
    } else {
        CellRect {
            i0: l0,
            i1: l1,
            j0: a,
            j1: b,
        }
    }
}
