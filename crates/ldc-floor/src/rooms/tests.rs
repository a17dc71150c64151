#![allow(clippy::unwrap_used, clippy::float_cmp)]

use super::*;
use crate::{cell_shares, office_map, Billiard, BilliardOptions, OfficeOptions, TextOptions};

fn office() -> FloorMap {
    let o = OfficeOptions {
        room: 12,
        corridor: 3,
        door: 1,
        rooms_per_block: 3,
    };
    office_map(80, 60, &o).unwrap()
}

#[test]
fn two_rooms_and_their_door() {
    // 5 x 5 rooms joined at the middle row through column 5
    let m = FloorMap::from_text(
        ".....#.....\n.....#.....\n...........\n.....#.....\n.....#.....\n",
        &TextOptions::default(),
    )
    .unwrap();
    let r = rooms(&m, &RoomOptions::default());
    assert_eq!(r.regions.len(), 2);
    let d = r.doors[0];
    // the door edge is at the door cell (5, 2) (the cells at a wall all
    // have clearance 0, so any edge beside it is as good)
    let dx = (d.point[0] - 5.5).abs().max((d.point[1] - 2.5).abs());
    assert!(dx <= 1.0, "{:?}", d.point);
    let sizes: Vec<usize> = r.regions.iter().map(|g| g.cells).collect();
    assert_eq!(sizes.iter().sum::<usize>(), 51);
    assert!(sizes.iter().all(|&c| c >= 24), "{sizes:?}");
    // an open room is one region whatever its size
    let open = FloorMap::new([0.0, 0.0], 1.0, 30, 20, vec![true; 600]).unwrap();
    assert_eq!(rooms(&open, &RoomOptions::default()).regions.len(), 1);
}

#[test]
fn office_regions_partition_free_space_into_connected_rooms() {
    let m = office();
    let r = rooms(&m, &RoomOptions::default());
    // the generator's rooms: at least one region per room block row, and
    // every region connected (FloorMap::new checks 4-connectivity)
    assert!(r.regions.len() >= 10, "{}", r.regions.len());
    let total: usize = r.regions.iter().map(|g| g.cells).sum();
    assert_eq!(total, m.free_cells());
    for k in 0..r.regions.len() {
        let sub = r.region_map(&m, k);
        FloorMap::new(
            sub.origin(),
            sub.cell(),
            sub.size().0,
            sub.size().1,
            sub.mask().to_vec(),
        )
        .unwrap();
        assert_eq!(sub.free_cells(), r.regions[k].cells);
    }
    // every door joins two 4-adjacent cells of the two regions it names
    for d in &r.doors {
        let [(ai, aj), (bi, bj)] = d.cells;
        assert_eq!(ai.abs_diff(bi) + aj.abs_diff(bj), 1);
        assert_eq!(r.region_of(ai, aj), Some(d.regions[0]));
        assert_eq!(r.region_of(bi, bj), Some(d.regions[1]));
    }
}

/// The length of a path in each region (by clipping, independent of the
/// schedule's own booking).
fn region_lengths(m: &FloorMap, r: &Rooms, x: &[[f64; 2]]) -> Vec<f64> {
    let s = cell_shares(m, x).unwrap();
    let mut out = vec![0.0; r.regions.len()];
    for c in &s.cells {
        out[r.region_of(c.column, c.row).unwrap()] += c.length;
    }
    out
}

#[test]
fn the_rooms_path_stays_in_free_space_and_tracks_the_areas() {
    let m = office();
    let l = 1.5 * m.area();
    let p = rooms_path(&m, l, &RoomsOptions::default()).unwrap();
    assert!((p.vertices.last().unwrap().s - l).abs() < 1e-9 * l);
    let x: Vec<[f64; 2]> = p.vertices.iter().map(|v| v.x).collect();
    // every segment in free space, checked exactly (cell_shares refuses a
    // segment that leaves it), and the arc lengths are the chord lengths
    for w in p.vertices.windows(2) {
        let d = (w[1].x[0] - w[0].x[0]).hypot(w[1].x[1] - w[0].x[1]);
        assert!((w[1].s - w[0].s - d).abs() < 1e-9);
        assert!(crate::segment_in_free(&m, w[0].x, w[1].x));
    }
    let rooms = &p.rooms;
    let share = |lens: &[f64]| -> f64 {
        let total: f64 = lens.iter().sum();
        lens.iter()
            .zip(&rooms.regions)
            .map(|(l, g)| (l / total - g.area / m.area()).abs() / (g.area / m.area()))
            .fold(0.0, f64::max)
    };
    let ours = share(&region_lengths(&m, rooms, &x));
    // the plain billiard of the same length, measured on the same regions
    let b = Billiard::new(&m, &BilliardOptions::default()).unwrap();
    let bx: Vec<[f64; 2]> = b.polyline(l).unwrap().map(|v| v.x).collect();
    let theirs = share(&region_lengths(&m, rooms, &bx));
    assert!(ours < theirs / 2.0, "rooms {ours:.3}, billiard {theirs:.3}");
}

#[test]
fn rotor_router_visits_stay_within_a_constant_of_the_degrees() {
    // Holroyd and Propp: visits to v after t moves are t deg(v) / 2|E|
    // up to a constant of the graph; a random walk's error grows like
    // sqrt(t). Check the rotor walk's error stays below the number of
    // edges at every prefix, on a path twice as long as its first.
    let m = office();
    let p = rooms_path(&m, 4.0 * m.area(), &RoomsOptions::default()).unwrap();
    let r = &p.rooms;
    let e = r.doors.len() as f64;
    let deg: Vec<f64> = (0..r.regions.len())
        .map(|k| r.doors_of(k).len() as f64)
        .collect();
    let mut count = vec![0.0; deg.len()];
    let mut worst: f64 = 0.0;
    for (t, v) in p.visits.iter().enumerate() {
        count[v.region] += 1.0;
        let t = (t + 1) as f64;
        for k in 0..deg.len() {
            worst = worst.max((count[k] - t * deg[k] / (2.0 * e)).abs());
        }
    }
    assert!(
        p.visits.len() as f64 > 10.0 * e,
        "{} visits",
        p.visits.len()
    );
    assert!(worst <= e, "worst visit error {worst} with {e} edges");
}

#[test]
fn matched_slopes_and_partial_quotients() {
    // golden: all ones; sqrt 2 - 1: all twos; e - 2 = [0; 1, 2, 1, 1, 4, 1, 1, 6]
    assert_eq!(max_partial_quotient(crate::GOLDEN_SLOPE, 8), 1);
    assert_eq!(max_partial_quotient(2f64.sqrt() - 1.0, 8), 2);
    assert_eq!(max_partial_quotient(std::f64::consts::E - 2.0, 8), 6);
    assert_eq!(max_partial_quotient(0.5, 8), u64::MAX);
    // matched to a w x h rectangle, the torus slope is golden
    let d = direction_for(60, 24);
    assert!((d[1] / d[0] * 60.0 / 24.0 - crate::GOLDEN_SLOPE).abs() < 1e-15);
    // a square room: the golden slope itself
    let sq = FloorMap::new([0.0, 0.0], 1.0, 10, 10, vec![true; 100]).unwrap();
    assert_eq!(auto_direction(&sq), [1.0, crate::GOLDEN_SLOPE]);
}
