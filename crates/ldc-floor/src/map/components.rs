//! Connected components of free space through shared cell edges
//! (4-connectivity): cells touching only at a corner are not neighbours,
//! since the billiard cannot pass through a point.

use super::FloorMap;
use crate::error::Component;

/// A component and its label in the label grid.
pub(super) struct Labelled {
    pub component: Component,
    pub label: u32,
}

/// The label of every cell (`u32::MAX` for occupied ones) and every
/// component, largest first (ties: the one whose first cell comes first in
/// row-major order from the bottom); each names its first cell.
pub(super) fn components(map: &FloorMap) -> (Vec<u32>, Vec<Labelled>) {
    let (nx, ny) = (map.nx, map.ny);
    let mut label = vec![u32::MAX; nx * ny];
    let mut out = Vec::new();
    let mut stack = Vec::new();
    for start in 0..nx * ny {
        if !map.free[start] || label[start] != u32::MAX {
            continue;
        }
        let id = out.len() as u32;
        label[start] = id;
        stack.push(start);
        let mut count = 0usize;
        while let Some(c) = stack.pop() {
            count += 1;
            let (i, j) = (c % nx, c / nx);
            let mut visit = |n: usize| {
                if map.free[n] && label[n] == u32::MAX {
                    label[n] = id;
                    stack.push(n);
                }
            };
            if i > 0 {
                visit(c - 1);
            }
            if i + 1 < nx {
                visit(c + 1);
            }
            if j > 0 {
                visit(c - nx);
            }
            if j + 1 < ny {
                visit(c + nx);
            }
        }
        let (i, j) = (start % nx, start / nx);
        out.push(Labelled {
            component: Component {
                cells: count,
                column: i,
                row: j,
                centre: map.centre(i, j),
                at: map.fmt_point(map.centre(i, j)),
            },
            label: id,
        });
    }
    // stable: equal sizes keep their row-major order
    out.sort_by_key(|c| std::cmp::Reverse(c.component.cells));
    (label, out)
}
