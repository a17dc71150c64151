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
fn the_tour_is_a_closed_depth_first_walk_through_every_region() {
    let m = office();
    let r = rooms(&m, &RoomOptions::default());
    let n = r.regions.len();
    let t = tour(
        &r,
        0,
        m.centre(r.regions[0].deepest.0, r.regions[0].deepest.1),
    );
    // a spanning tree's edges, each once each way
    assert_eq!(t.len(), 2 * (n - 1));
    let mut seen = vec![false; n];
    let mut used = std::collections::BTreeMap::<usize, usize>::new();
    for (k, st) in t.iter().enumerate() {
        seen[st.region] = true;
        *used.entry(st.door).or_default() += 1;
        // the door leaves the step's region into the next step's region
        let d = r.doors[st.door];
        assert!(d.regions.contains(&st.region));
        let into = d.regions[0] + d.regions[1] - st.region;
        assert_eq!(into, t[(k + 1) % t.len()].region, "step {k}");
    }
    assert!(seen.iter().all(|&v| v), "every region is visited");
    assert_eq!(used.len(), n - 1);
    assert!(used.values().all(|&c| c == 2));
}

#[test]
fn no_region_falls_behind_its_share_by_more_than_a_visit() {
    // after each visit, a region's length (by clipping, independent of the
    // schedule's booking) is at least its area share of the length so far
    // less one round's quota (area / width) and a walk in and out, each at
    // most the region's bounding-box half-perimeter (a monotone staircase
    // path inside an orthogonally convex room: the office's rooms are
    // rectangles with nooks).
    let m = office();
    let h = m.cell();
    let w = 3.0 * h;
    let l = 2.0 * m.area();
    let p = rooms_path(&m, l, &RoomsOptions::default()).unwrap();
    let r = &p.rooms;
    let x: Vec<[f64; 2]> = p.vertices.iter().map(|v| v.x).collect();
    let mut k = 0;
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for v in &p.visits {
        while k + 1 < p.vertices.len() && p.vertices[k + 1].s <= v.s[1] {
            k += 1;
        }
        if k < 1 {
            continue;
        }
        checked += 1;
        let lens = region_lengths(&m, r, &x[..=k]);
        let s = p.vertices[k].s;
        for (g, len) in r.regions.iter().zip(&lens) {
            let walk = (g.bbox.width() + g.bbox.height()) as f64 * h;
            let slack = g.area / w + 2.0 * walk;
            worst = worst.max((s * g.area / m.area() - len) / slack);
        }
    }
    assert!(checked > 2 * r.regions.len(), "{checked} visits");
    assert!(worst <= 1.0, "worst shortfall / bound {worst:.3}");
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

#[test]
fn arc_length_strictly_increases_so_no_vertex_reads_as_a_jump() {
    // at s ~ 1.4e5 on the office a transit ended one rounding away from
    // where the region's billiard resumed: the same s at two points, which
    // the curve contract reads as a jump (`ldc floor-shares` refused it)
    let m = office();
    let p = rooms_path(&m, 140_000.0, &RoomsOptions::default()).unwrap();
    for w in p.vertices.windows(2) {
        assert!(w[1].s > w[0].s, "s repeats at {:?} and {:?}", w[0], w[1]);
    }
    assert!((p.vertices.last().unwrap().s - 140_000.0).abs() < 1e-6);
}
