//! Coverage of the room-aware path against the billiard and the
//! boustrophedon on floor plans: `P(tau)` at tau = 0.5, 1, 2, 3 and the
//! worst cell's time-share error, sensor radius one cell.
//!
//! `cargo run -p ldc-coverage --example floor_schedules --release -- MAP...`
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ldc_coverage::{baseline, coverage, BaselineOptions, CoverageOptions, Domain, Path, Pattern};
use ldc_floor::{
    cell_shares, rooms_path, Billiard, BilliardOptions, FloorMap, LoadOptions, RoomsOptions,
};

fn chord(v: &[[f64; 2]]) -> Path {
    let mut s = vec![0.0];
    for w in v.windows(2) {
        s.push(s[s.len() - 1] + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    Path::from_rows(&s, v).unwrap()
}

fn main() {
    let taus = [0.5, 1.0, 2.0, 2.999];
    let width: Option<f64> = std::env::var("W").ok().map(|v| v.parse().unwrap());
    for file in std::env::args().skip(1) {
        let map = FloorMap::load_with(std::path::Path::new(&file), &LoadOptions::default())
            .unwrap()
            .map;
        let r = map.cell();
        let l = 3.0 * map.area() / (2.0 * r);
        let dom = Domain::Floor(map.clone());
        let rp = rooms_path(
            &map,
            l,
            &RoomsOptions {
                width: width.map(|w| w * r),
                near: std::env::var("NEAR")
                    .ok()
                    .map(|v| v.parse::<f64>().unwrap() * r),
                direction: std::env::var("GOLDEN")
                    .ok()
                    .map(|_| [1.0, ldc_floor::GOLDEN_SLOPE]),
                ..Default::default()
            },
        )
        .unwrap();
        let rv: Vec<[f64; 2]> = rp.vertices.iter().map(|v| v.x).collect();
        if std::env::var("DEBUG").is_ok() {
            let mut per = vec![0.0; rp.rooms.regions.len()];
            for v in &rp.visits {
                per[v.region] += v.s[1] - v.s[0];
            }
            for (k, g) in rp.rooms.regions.iter().enumerate() {
                println!(
                    "region {k}: area {} bbox {:?} peak {} time share/area share {:.3} doors {}",
                    g.area,
                    g.bbox,
                    g.peak,
                    per[k] / l / (g.area / map.area()),
                    rp.rooms.doors_of(k).len()
                );
            }
            for v in rp.visits.iter().take(20) {
                println!("visit {:?}", v);
            }
            println!("length {} of {l}", rp.vertices.last().unwrap().s);
        }
        if std::env::var("CEIL").is_ok() {
            // the ceiling of any region schedule: every region's own billiard
            // (its matched slope, from its deepest cell) at the global tau
            let mut sum = vec![0.0; 4];
            for k in 0..rp.rooms.regions.len() {
                let g = rp.rooms.regions[k];
                let sub = rp.rooms.region_map(&map, k);
                let o = BilliardOptions {
                    direction: rp.directions[k],
                    start: Some(map.centre(g.deepest.0, g.deepest.1)),
                };
                let b = Billiard::new(&sub, &o).unwrap();
                let lk = 3.0 * g.area / (2.0 * r);
                let v: Vec<[f64; 2]> = b.polyline(lk).unwrap().map(|v| v.x).collect();
                let rep = coverage(
                    &chord(&v),
                    &Domain::Floor(sub.clone()),
                    &CoverageOptions {
                        radius: r,
                        taus: vec![0.5, 1.0, 2.0, 2.999],
                        ..Default::default()
                    },
                )
                .unwrap();
                for (t, c) in rep.coverage.iter().enumerate() {
                    sum[t] += c.fraction * g.area / map.area();
                }
            }
            println!("  ceiling (regions alone) P = {sum:.3?}");
        }
        if std::env::var("DEBUG").is_ok() {
            // where the length goes up to tau = 0.5, 1: per region, by visit
            for tau in [0.5, 1.0] {
                let lt = tau * map.area() / (2.0 * r);
                let mut per = vec![0.0; rp.rooms.regions.len()];
                let mut nv = 0;
                for v in &rp.visits {
                    let e = v.s[1].min(lt);
                    if e > v.s[0] {
                        per[v.region] += e - v.s[0];
                        nv += 1;
                    }
                }
                let local: Vec<String> = per
                    .iter()
                    .zip(&rp.rooms.regions)
                    .map(|(l, g)| format!("{:.2}", 2.0 * r * l / g.area))
                    .collect();
                println!("  tau {tau}: {nv} visits, local tau {}", local.join(" "));
            }
        }
        let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
        let bv: Vec<[f64; 2]> = b.polyline(l).unwrap().map(|v| v.x).collect();
        let plan = baseline(
            Pattern::Boustrophedon,
            &BaselineOptions {
                radius: r,
                ..Default::default()
            },
            &dom,
        )
        .unwrap();
        let bounce = baseline(
            Pattern::RandomBounce,
            &BaselineOptions {
                radius: r,
                length: l,
                seed: 1,
                ..Default::default()
            },
            &dom,
        )
        .unwrap();
        let l_plan = plan.length();
        println!(
            "{file}: {} regions, {} doors, {} visits",
            rp.rooms.regions.len(),
            rp.rooms.doors.len(),
            rp.visits.len()
        );
        for (name, path) in [
            ("rooms", chord(&rv)),
            ("billiard", chord(&bv)),
            ("boustrophedon", plan),
            ("random-bounce", bounce),
        ] {
            let tau_end = 2.0 * r * path.length() / map.area();
            let t: Vec<f64> = taus.iter().copied().filter(|&t| t <= tau_end).collect();
            let o = CoverageOptions {
                radius: r,
                taus: t,
                ..Default::default()
            };
            let rep = coverage(&path, &dom, &o).unwrap();
            // mean P at a uniform stop in [0, L_plan]: 1 - E[min(T, L)] / L
            let to_plan = coverage(
                &path,
                &dom,
                &CoverageOptions {
                    radius: r,
                    taus: vec![],
                    length: Some(l_plan.min(path.length())),
                    ..Default::default()
                },
            )
            .unwrap();
            let mean_p = 1.0 - to_plan.expected_detection_length / l_plan;
            let p: Vec<String> = rep
                .coverage
                .iter()
                .map(|c| format!("{:.3}", c.fraction))
                .collect();
            let pts: Vec<[f64; 2]> = path.points().to_vec();
            let w = cell_shares(&map, &pts).unwrap().worst_relative_error();
            println!(
                "  {name:14} P = {}  E[T] = {:.0}  mean P to plan end {mean_p:.3}  worst cell error {w:.3}",
                p.join(" "),
                rep.expected_detection_length
            );
        }
    }
}
