//! Text grids: one line per row of cells, the first line the top row;
//! `.` is a free cell, `#` an occupied one.

use super::FloorMap;
use crate::error::MapError;

/// Cell size and placement of a text grid (the file holds only the cells).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextOptions {
    /// Cell side `h` (default 1: unit cells).
    pub cell: f64,
    /// Map coordinates of the lower-left corner (default `(0, 0)`).
    pub origin: [f64; 2],
}

impl Default for TextOptions {
    fn default() -> Self {
        TextOptions {
            cell: 1.0,
            origin: [0.0, 0.0],
        }
    }
}

impl FloorMap {
    /// Parse a text grid. Lines end with `\n` or `\r\n`; empty lines at the
    /// end of the text are ignored, anywhere else they are ragged lines.
    /// Ragged lines and characters other than `.` and `#` are errors that
    /// name the line and column (1-based).
    ///
    /// ```
    /// use ldc_floor::{FloorMap, TextOptions};
    /// // An L-shaped room of three cells; the first line is the top row.
    /// let m = FloorMap::from_text("#.\n..\n", &TextOptions::default()).unwrap();
    /// assert!(m.is_free(1, 1) && !m.is_free(0, 1) && m.is_free(0, 0));
    /// let e = FloorMap::from_text("..\n.x\n", &TextOptions::default()).unwrap_err();
    /// assert_eq!(
    ///     e.to_string(),
    ///     "text grid line 2, column 2: unexpected character 'x' (use '.' for a free cell and '#' for an occupied one)"
    /// );
    /// ```
    pub fn from_text(text: &str, options: &TextOptions) -> Result<Self, MapError> {
        let (nx, ny, free) = parse(text)?;
        FloorMap::new(options.origin, options.cell, nx, ny, free)
    }

    /// The map as a text grid (the inverse of [`FloorMap::from_text`]).
    pub fn to_text(&self) -> String {
        let mut s = String::with_capacity((self.nx + 1) * self.ny);
        for j in (0..self.ny).rev() {
            for i in 0..self.nx {
                s.push(if self.is_free(i, j) { '.' } else { '#' });
            }
            s.push('\n');
        }
        s
    }
}

/// The size and free mask (row-major from the bottom) of a text grid.
pub(super) fn parse(text: &str) -> Result<(usize, usize, Vec<bool>), MapError> {
    let mut lines: Vec<&str> = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect();
    while lines.last().is_some_and(|l| l.is_empty()) {
        lines.pop();
    }
    let ny = lines.len();
    let nx = lines.first().map_or(0, |l| l.chars().count());
    if nx == 0 || ny == 0 {
        return Err(MapError::Empty);
    }
    if nx.checked_mul(ny).is_none_or(|n| n > super::MAX_CELLS) {
        return Err(MapError::TooLarge {
            nx,
            ny,
            max: super::MAX_CELLS,
        });
    }
    let mut free = vec![false; nx * ny];
    for (r, line) in lines.iter().enumerate() {
        let j = ny - 1 - r;
        let mut width = 0;
        for (i, ch) in line.chars().enumerate() {
            width += 1;
            let f = match ch {
                '.' => true,
                '#' => false,
                other => {
                    return Err(MapError::Character {
                        line: r + 1,
                        column: i + 1,
                        found: other,
                    });
                }
            };
            if i < nx {
                free[j * nx + i] = f;
            }
        }
        if width != nx {
            return Err(MapError::Ragged {
                line: r + 1,
                expected: nx,
                found: width,
            });
        }
    }
    Ok((nx, ny, free))
}
