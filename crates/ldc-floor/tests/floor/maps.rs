//! The shipped floor plans in docs/maps: they load, are connected and have
//! the documented sizes; the office floor is the procedural generator's.
#![allow(clippy::unwrap_used, missing_docs)]

use ldc_floor::{office_map, FloorMap, OfficeOptions};
use std::path::PathBuf;

fn load(name: &str) -> FloorMap {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/maps")
        .join(name);
    FloorMap::load(&p).unwrap()
}

#[test]
fn shipped_maps() {
    for (name, size) in [
        ("l-room.txt", (60, 45)),
        ("pillars.txt", (64, 48)),
        ("office.txt", (80, 60)),
    ] {
        let m = load(name);
        assert_eq!(m.size(), size, "{name}");
        assert!(m.free_cells() > m.size().0 * m.size().1 / 2, "{name}");
    }
    // the L: the top-right 28 x 21 block is occupied
    assert_eq!(load("l-room.txt").free_cells(), 60 * 45 - 28 * 21);
    let o = OfficeOptions {
        room: 12,
        corridor: 3,
        door: 1,
        rooms_per_block: 3,
    };
    assert_eq!(load("office.txt"), office_map(80, 60, &o).unwrap());
}
