//! A procedural office floor of any size: rows of square rooms along
//! horizontal corridors, vertical corridors every few rooms, one-cell walls,
//! and a door in every wall a room shares with a neighbour (room or
//! corridor), so that free space is connected by construction.
//!
//! Along x the columns repeat `room, wall, room, wall, ..., corridor, wall`
//! (`rooms_per_block` rooms, then a vertical corridor); along y the rows
//! repeat `room, wall, corridor, wall, room, wall`. Rooms are free where a
//! room column meets a room row; corridors are free across the whole map.
//! Doors are centred on the room side they open, `door` cells wide (fewer
//! if the side is shorter); every other room (by the parity of its column
//! block plus row block) gets doors one cell wider, so that doors of two
//! widths occur.

use super::FloorMap;
use crate::error::MapError;

/// Layout of [`office_map`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OfficeOptions {
    /// Room side in cells (default 20).
    pub room: usize,
    /// Corridor width in cells (default 3).
    pub corridor: usize,
    /// Door width in cells (default 1; every other room gets `door + 1`).
    pub door: usize,
    /// Rooms between two vertical corridors (default 4).
    pub rooms_per_block: usize,
}

impl Default for OfficeOptions {
    fn default() -> Self {
        OfficeOptions {
            room: 20,
            corridor: 3,
            door: 1,
            rooms_per_block: 4,
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    /// A room, with its index along the axis.
    Room(usize),
    Wall,
    Corridor,
}

/// Repeat `pattern` until `n` cells; each room run gets its index.
fn layout(n: usize, pattern: &[(Kind, usize)]) -> Vec<Kind> {
    let mut v = Vec::with_capacity(n);
    let mut rooms = 0;
    'outer: loop {
        for &(k, len) in pattern {
            let k = match k {
                Kind::Room(_) => {
                    rooms += 1;
                    Kind::Room(rooms - 1)
                }
                other => other,
            };
            for _ in 0..len {
                if v.len() == n {
                    break 'outer;
                }
                v.push(k);
            }
        }
    }
    v
}

/// The runs `(start, len)` of room `r` along an axis.
fn room_span(axis: &[Kind], r: usize) -> Option<(usize, usize)> {
    let start = axis.iter().position(|&k| k == Kind::Room(r))?;
    let len = axis[start..]
        .iter()
        .take_while(|&&k| k == Kind::Room(r))
        .count();
    Some((start, len))
}

/// An office floor of `nx x ny` unit cells (module docs).
///
/// ```
/// use ldc_floor::{office_map, OfficeOptions};
/// let m = office_map(120, 90, &OfficeOptions::default()).unwrap();
/// assert_eq!(m.size(), (120, 90));
/// assert!(m.free_cells() > 120 * 90 / 2); // rooms and corridors, connected
/// ```
pub fn office_map(nx: usize, ny: usize, o: &OfficeOptions) -> Result<FloorMap, MapError> {
    for (name, v) in [
        ("room", o.room),
        ("corridor", o.corridor),
        ("door", o.door),
        ("rooms_per_block", o.rooms_per_block),
    ] {
        if v == 0 {
            return Err(MapError::Parameter {
                name,
                value: "0".into(),
                valid: "office sizes must be at least 1 cell",
            });
        }
    }
    if nx.checked_mul(ny).is_none_or(|n| n > super::MAX_CELLS) {
        return Err(MapError::TooLarge {
            nx,
            ny,
            max: super::MAX_CELLS,
        });
    }
    let mut xp: Vec<(Kind, usize)> = Vec::new();
    for _ in 0..o.rooms_per_block {
        xp.push((Kind::Room(0), o.room));
        xp.push((Kind::Wall, 1));
    }
    xp.push((Kind::Corridor, o.corridor));
    xp.push((Kind::Wall, 1));
    let yp = [
        (Kind::Room(0), o.room),
        (Kind::Wall, 1),
        (Kind::Corridor, o.corridor),
        (Kind::Wall, 1),
        (Kind::Room(0), o.room),
        (Kind::Wall, 1),
    ];
    let cols = layout(nx, &xp);
    let rows = layout(ny, &yp);
    let mut free = vec![false; nx * ny];
    for j in 0..ny {
        for i in 0..nx {
            free[j * nx + i] = matches!(
                (cols[i], rows[j]),
                (Kind::Room(_), Kind::Room(_)) | (Kind::Corridor, _) | (_, Kind::Corridor)
            );
        }
    }
    let rooms_x = cols.iter().filter_map(|k| match k {
        Kind::Room(r) => Some(*r),
        _ => None,
    });
    let nrx = rooms_x.max().map_or(0, |r| r + 1);
    let nry = rows
        .iter()
        .filter_map(|k| match k {
            Kind::Room(r) => Some(*r + 1),
            _ => None,
        })
        .max()
        .unwrap_or(0);
    for rx in 0..nrx {
        for ry in 0..nry {
            let (Some((x0, w)), Some((y0, h))) = (room_span(&cols, rx), room_span(&rows, ry))
            else {
                continue;
            };
            let width = o.door + (rx / o.rooms_per_block + ry) % 2;
            doors(&mut free, nx, ny, (x0, w, y0, h), width);
        }
    }
    FloorMap::new([0.0, 0.0], 1.0, nx, ny, free)
}

/// Open a centred door in each of the four walls around the room
/// `x0..x0+w, y0..y0+h` that lead to another cell of the map.
fn doors(free: &mut [bool], nx: usize, ny: usize, room: (usize, usize, usize, usize), door: usize) {
    let (x0, w, y0, h) = room;
    let span = |start: usize, len: usize| {
        let d = door.min(len);
        let s = start + (len - d) / 2;
        s..s + d
    };
    // a wall at the map's edge leads nowhere: no door there
    for i in span(x0, w) {
        if y0 > 1 {
            free[(y0 - 1) * nx + i] = true;
        }
        if y0 + h + 1 < ny {
            free[(y0 + h) * nx + i] = true;
        }
    }
    for j in span(y0, h) {
        if x0 > 1 {
            free[j * nx + x0 - 1] = true;
        }
        if x0 + w + 1 < nx {
            free[j * nx + x0 + w] = true;
        }
    }
}
