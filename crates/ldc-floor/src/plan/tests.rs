#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests

use super::*;
use crate::{office_map, OfficeOptions, TextOptions};

fn map(s: &str) -> FloorMap {
    FloorMap::from_text(s, &TextOptions::default()).unwrap()
}

/// A small room with pillars and an L-shaped room with a nook.
fn rooms() -> Vec<FloorMap> {
    let mut pillars = String::new();
    for j in (0..18).rev() {
        for i in 0..24 {
            let p = ((i % 7 == 3 || i % 7 == 4) && j % 6 == 2) || (i == 11 && (8..12).contains(&j));
            pillars.push(if p { '#' } else { '.' });
        }
        pillars.push('\n');
    }
    let mut l = String::new();
    for j in (0..15).rev() {
        for i in 0..20 {
            let occ = (i >= 12 && j >= 8) || (i == 5 && j < 3);
            l.push(if occ { '#' } else { '.' });
        }
        l.push('\n');
    }
    let office = office_map(
        31,
        23,
        &OfficeOptions {
            room: 6,
            corridor: 2,
            door: 1,
            rooms_per_block: 2,
        },
    )
    .unwrap();
    vec![map(&pillars), map(&l), office]
}

#[test]
fn decomposition_tiles_free_space() {
    for m in rooms() {
        for rows in [true, false] {
            let rects = decompose::decompose(&m, rows);
            let (nx, ny) = m.size();
            let mut count = vec![0u32; nx * ny];
            for r in &rects {
                for j in r.j0..r.j1 {
                    for i in r.i0..r.i1 {
                        assert!(m.is_free(i, j));
                        count[j * nx + i] += 1;
                    }
                }
            }
            for j in 0..ny {
                for i in 0..nx {
                    assert_eq!(
                        count[j * nx + i],
                        u32::from(m.is_free(i, j)),
                        "cell ({i}, {j})"
                    );
                }
            }
            // maximal along the runs: no rectangle can grow along its runs
            for r in &rects {
                if rows {
                    assert!(r.i0 == 0 || (r.j0..r.j1).any(|j| !m.is_free(r.i0 - 1, j)));
                    assert!(r.i1 == nx || (r.j0..r.j1).any(|j| !m.is_free(r.i1, j)));
                }
            }
        }
    }
}

/// Independent check: every point of a raster (a quarter cell apart, cell
/// edges and corners included) is within `r` of the path.
fn raster_covered(m: &FloorMap, v: &[[f64; 2]], r: f64) -> Result<(), [f64; 2]> {
    // segments bucketed by cell, over the cells within r of their box
    let (nx, ny) = m.size();
    let h = m.cell();
    let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); nx * ny];
    for (k, w) in v.windows(2).enumerate() {
        let (a, b) = (m.to_cell_units(w[0]), m.to_cell_units(w[1]));
        let rr = r / h;
        let i0 = ((a[0].min(b[0]) - rr).floor().max(0.0)) as usize;
        let i1 = ((a[0].max(b[0]) + rr).floor() as usize).min(nx - 1);
        let j0 = ((a[1].min(b[1]) - rr).floor().max(0.0)) as usize;
        let j1 = ((a[1].max(b[1]) + rr).floor() as usize).min(ny - 1);
        for j in j0..=j1 {
            for i in i0..=i1 {
                buckets[j * nx + i].push(k);
            }
        }
    }
    let seg_dist = |p: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        let d = [b[0] - a[0], b[1] - a[1]];
        let l2 = d[0] * d[0] + d[1] * d[1];
        let t = if l2 > 0.0 {
            (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
    };
    for j in 0..ny {
        for i in 0..nx {
            if !m.is_free(i, j) {
                continue;
            }
            for a in 0..=4 {
                for b in 0..=4 {
                    let p = m.grid_point(i as f64 + a as f64 / 4.0, j as f64 + b as f64 / 4.0);
                    let near = buckets[j * nx + i]
                        .iter()
                        .any(|&k| seg_dist(p, v[k], v[k + 1]) <= r * (1.0 + 1e-12));
                    if !near {
                        return Err(p);
                    }
                }
            }
        }
    }
    Ok(())
}

/// Independent check: points every 1/64 cell along every segment lie in the
/// closed free region.
fn stays_free(m: &FloorMap, v: &[[f64; 2]]) -> Result<(), [f64; 2]> {
    for w in v.windows(2) {
        let len = ((w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]) / m.cell() * 64.0).ceil() as usize;
        for k in 0..=len.max(1) {
            let t = k as f64 / len.max(1) as f64;
            let p = [
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            ];
            let u = m.to_cell_units(p);
            let cand = |x: f64| {
                let r = x.round();
                if (x - r).abs() < 1e-9 {
                    vec![r as i64 - 1, r as i64]
                } else {
                    vec![x.floor() as i64]
                }
            };
            let ok = cand(u[0])
                .iter()
                .any(|&i| cand(u[1]).iter().any(|&j| m.is_free_at(i, j)));
            if !ok {
                return Err(p);
            }
        }
    }
    Ok(())
}

#[test]
fn plans_cover_and_stay_in_free_space() {
    for m in rooms() {
        for radius in [0.35, 1.0, 2.3] {
            for sweep in [Sweep::Horizontal, Sweep::Vertical, Sweep::Longest] {
                let o = PlanOptions {
                    radius,
                    sweep,
                    ..Default::default()
                };
                let p = boustrophedon(&m, &o).unwrap();
                assert_eq!(
                    raster_covered(&m, &p.vertices, radius),
                    Ok(()),
                    "R = {radius}, {sweep:?}"
                );
                assert_eq!(
                    stays_free(&m, &p.vertices),
                    Ok(()),
                    "R = {radius}, {sweep:?}"
                );
                for w in p.vertices.windows(2) {
                    assert!(segment_in_free(&m, w[0], w[1]));
                }
                // every rectangle swept once
                let mut cells = p.cells.clone();
                cells.sort_by_key(|r| (r.j0, r.i0));
                cells.dedup();
                assert_eq!(cells.len(), p.cells.len());
                let last = p.points().last().unwrap();
                assert!((last.0 - p.length).abs() < 1e-9);
                assert!(p.join_length < p.length);
            }
        }
    }
}

#[test]
fn a_full_rectangle_is_one_lawnmower() {
    // 10 x 4 map units (cells of 0.5): passes ceil(4 / 2R) wide apart, each
    // 10 long, joined along the walls: L = k W + H (k - 1) / k
    let m = FloorMap::from_text(
        &"....................\n".repeat(8),
        &TextOptions {
            cell: 0.5,
            origin: [2.0, 1.0],
        },
    )
    .unwrap();
    for (radius, k) in [(0.5, 4.0), (0.3, 7.0), (5.0, 1.0)] {
        let o = PlanOptions {
            radius,
            sweep: Sweep::Horizontal,
            ..Default::default()
        };
        let p = boustrophedon(&m, &o).unwrap();
        assert_eq!(p.cells.len(), 1);
        let want = k * 10.0 + 4.0 * (k - 1.0) / k;
        assert!(
            (p.length - want).abs() < 1e-12,
            "R = {radius}: {} vs {want}",
            p.length
        );
        assert_eq!(p.join_length, 0.0);
        assert_eq!(p.vertices[0], [2.0, 1.0 + 2.0 / k]);
    }
}

#[test]
fn plan_errors() {
    let m = map("...\n...\n");
    for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let o = PlanOptions {
            radius: r,
            ..Default::default()
        };
        assert!(matches!(
            boustrophedon(&m, &o),
            Err(PlanError::Radius { .. })
        ));
    }
    let o = PlanOptions {
        radius: 1e-9,
        ..Default::default()
    };
    assert!(matches!(
        boustrophedon(&m, &o),
        Err(PlanError::TooManyPasses { .. })
    ));
    let o = PlanOptions {
        budget: Budget::work(0),
        ..Default::default()
    };
    let big = office_map(60, 40, &OfficeOptions::default()).unwrap();
    assert!(matches!(
        boustrophedon(&big, &o),
        Err(PlanError::Budget { .. })
    ));
}

/// Every permutation of `0..n` (Heap's algorithm), for the brute force.
fn permutations(n: usize) -> Vec<Vec<usize>> {
    fn heap(k: usize, a: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if k <= 1 {
            out.push(a.clone());
            return;
        }
        for i in 0..k {
            heap(k - 1, a, out);
            let j = if k.is_multiple_of(2) { i } else { 0 };
            a.swap(j, k - 1);
        }
    }
    let mut out = Vec::new();
    heap(n, &mut (0..n).collect(), &mut out);
    out
}

/// The skip order is a permutation whose steps are all at least `m`; for
/// `2 <= n < 2m` a brute force over every permutation finds none (so the
/// plain order there is no loss).
#[test]
fn skip_order_steps_at_least_m() {
    let steps_ok = |o: &[usize], m: usize| o.windows(2).all(|w| w[0].abs_diff(w[1]) >= m);
    for m in 1..7 {
        for n in 0..50 {
            let o = skip_order(n, m);
            let mut sorted = o.clone();
            sorted.sort_unstable();
            assert_eq!(sorted, (0..n).collect::<Vec<_>>(), "n {n} m {m}");
            if m == 1 || n >= 2 * m {
                assert!(steps_ok(&o, m), "n {n} m {m}: {o:?}");
            }
        }
    }
    for m in 2..5 {
        for n in 2..(2 * m).min(8) {
            assert!(
                !permutations(n).iter().any(|p| steps_ok(p, m)),
                "n {n} m {m}"
            );
        }
    }
    // the documented example: blocks of 2m = 4 by residue classes
    assert_eq!(skip_order(8, 2), [1, 3, 0, 2, 5, 7, 4, 6]);
    // the last block takes the rest
    assert_eq!(skip_order(7, 2), [1, 3, 5, 0, 2, 4, 6]);
}

/// With a turning radius the passes of a rectangle are the same lines in
/// another order, consecutive ones at least `2 rho` apart; the length
/// grows only by the longer steps along the walls.
#[test]
fn turn_radius_orders_the_passes() {
    let m = map(&"....................\n".repeat(20));
    let pass_y = |p: &Plan| -> Vec<f64> { p.vertices.iter().step_by(2).map(|v| v[1]).collect() };
    let plain = boustrophedon(
        &m,
        &PlanOptions {
            radius: 0.5,
            sweep: Sweep::Horizontal,
            ..Default::default()
        },
    )
    .unwrap();
    for rho in [0.0, 0.4, 0.5, 1.0, 1.3, 2.5] {
        let o = PlanOptions {
            radius: 0.5,
            sweep: Sweep::Horizontal,
            turn_radius: rho,
            ..Default::default()
        };
        let p = boustrophedon(&m, &o).unwrap();
        let ys = pass_y(&p);
        assert_eq!(ys.len(), 20, "rho {rho}");
        for w in ys.windows(2) {
            assert!(
                (w[0] - w[1]).abs() >= (2.0 * rho).max(1.0) - 1e-12,
                "rho {rho}: {ys:?}"
            );
        }
        let (mut a, mut b) = (ys.clone(), pass_y(&plain));
        a.sort_by(f64::total_cmp);
        b.sort_by(f64::total_cmp);
        assert_eq!(a, b, "rho {rho}");
        // 20 passes of 20, and the steps between them along the walls
        let steps: f64 = ys.windows(2).map(|w| (w[0] - w[1]).abs()).sum();
        assert!((p.length - (400.0 + steps)).abs() < 1e-9, "rho {rho}");
    }
    let o = PlanOptions {
        turn_radius: f64::NAN,
        ..Default::default()
    };
    assert!(matches!(
        boustrophedon(&m, &o),
        Err(PlanError::TurnRadius { .. })
    ));
}
