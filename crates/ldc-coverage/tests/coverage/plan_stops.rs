//! On floor plans, the worst cell's share error at every stop and the two
//! scenarios (interrupted mission, unknown radius), against independent
//! references: `ldc_floor::cell_shares` of the path cut by hand, and
//! closed forms in a one-cell-wide corridor.
#![allow(clippy::unwrap_used)]

use ldc_coverage::{coverage, scenarios, CoverageOptions, Domain, Path};
use ldc_floor::{cell_shares, Billiard, BilliardOptions, FloorMap, TextOptions};

/// The vertices of `v` up to arc length `l`, the last segment cut there.
fn cut(v: &[[f64; 2]], l: f64) -> Vec<[f64; 2]> {
    let mut out = vec![v[0]];
    let mut s = 0.0;
    for w in v.windows(2) {
        let d = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
        if s + d >= l {
            let t = (l - s) / d;
            out.push([
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            ]);
            return out;
        }
        out.push(w[1]);
        s += d;
    }
    out
}

#[test]
fn share_error_at_every_stop_is_that_of_the_path_cut_there() {
    let map = FloorMap::from_text(
        "..........\n..##......\n..##...#..\n.......#..\n..........\n",
        &TextOptions::default(),
    )
    .unwrap();
    let b = Billiard::new(&map, &BilliardOptions::default()).unwrap();
    let v: Vec<[f64; 2]> = b.polyline(400.0).unwrap().map(|p| p.x).collect();
    let mut s = vec![0.0];
    for w in v.windows(2) {
        s.push(s[s.len() - 1] + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    let path = Path::from_rows(&s, &v).unwrap();
    // tau = 2 r L / |Omega| = L / 44: up to L = 396
    let taus = [0.0, 0.3, 1.0, 4.0, 9.0];
    let o = CoverageOptions {
        radius: 0.5,
        taus: taus.to_vec(),
        ..Default::default()
    };
    let dom = Domain::Floor(map.clone());
    let rep = coverage(&path, &dom, &o).unwrap();
    assert_eq!(rep.coverage[0].share_error, Some(1.0), "nothing yet: 1");
    for c in &rep.coverage[1..] {
        let want = cell_shares(&map, &cut(&v, c.length))
            .unwrap()
            .worst_relative_error();
        let got = c.share_error.unwrap();
        assert!(
            (got - want).abs() <= 1e-9 * want.max(1.0),
            "tau {}: {got} vs {want}",
            c.tau
        );
    }
    // it falls as the path equidistributes
    assert!(rep.coverage[4].share_error < rep.coverage[2].share_error);
    // on the square there is none
    let sq = Path::from_rows(&[0.0, 1.0], &[[0.0, 0.5], [1.0, 0.5]]).unwrap();
    let r = coverage(
        &sq,
        &Domain::UnitSquare,
        &CoverageOptions {
            radius: 0.1,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(r.coverage.iter().all(|c| c.share_error.is_none()));
}

#[test]
fn a_jump_joins_no_cells() {
    // two cells: a unit in the first, a jump, 0.8 in the second (the jump
    // itself, 0.36 long into the second cell, must not count)
    let map = FloorMap::from_text("..\n", &TextOptions::default()).unwrap();
    let path = Path::from_rows(
        &[0.0, 1.0, 1.0, 1.8],
        &[[0.0, 0.5], [1.0, 0.5], [1.2, 0.2], [2.0, 0.2]],
    )
    .unwrap();
    let o = CoverageOptions {
        radius: 0.1,
        // tau = 2 r L / |Omega|: L = 1 and 1.8
        taus: vec![0.1, 0.18],
        ..Default::default()
    };
    let rep = coverage(&path, &Domain::Floor(map), &o).unwrap();
    // all of L = 1 in one of two cells: 1 * 2 - 1
    assert_eq!(rep.coverage[0].share_error, Some(1.0));
    // 1 and 0.8 of 1.8: |2 / 1.8 - 1| = 1/9
    let e = rep.coverage[1].share_error.unwrap();
    assert!((e - 1.0 / 9.0).abs() < 1e-12, "{e}");
}

#[test]
fn scenarios_in_a_corridor_match_their_closed_forms() {
    // a corridor one unit high and 40 long, swept once along its axis: with
    // radius r <= 1/2 the band is 2 r high, P(l) = 2 r l / 40 up to the caps
    let map = FloorMap::from_text(&".".repeat(40), &TextOptions::default()).unwrap();
    let path = Path::from_rows(&[0.0, 40.0], &[[0.0, 0.5], [40.0, 0.5]]).unwrap();
    let dom = Domain::Floor(map);
    let o = CoverageOptions {
        radius: 0.5,
        taus: vec![0.25, 0.5, 1.0],
        ..Default::default()
    };
    let rep = coverage(&path, &dom, &o).unwrap();
    let s = scenarios(&path, &dom, &o, &rep, &[0.5, 0.2]).unwrap();
    // the mean over a uniform stop: half the final coverage (1), plus the
    // half disc ahead, pi r^2 / 2 over 40, nearly all the way
    let cap = std::f64::consts::PI * 0.25 / 2.0 / 40.0;
    let want = 0.5 + cap * (1.0 - 0.5 / 40.0);
    assert!(
        (s.interrupted.mean_coverage - want).abs() < 3e-3,
        "{:?} vs {want}",
        s.interrupted
    );
    assert!((s.interrupted.horizon - 40.0).abs() < 1e-12);
    let worst = rep
        .coverage
        .iter()
        .filter_map(|c| c.share_error)
        .fold(0.0, f64::max);
    assert_eq!(s.interrupted.worst_share_error, Some(worst));
    // true radius F r: a band F high at the end
    for (p, f) in s.unknown_radius.iter().zip([0.5, 0.2]) {
        assert!((p.radius - f * 0.5).abs() < 1e-15);
        assert!((p.fraction - f).abs() < 3e-3, "{p:?}");
    }
    assert!(scenarios(&path, &dom, &o, &rep, &[1.5]).is_err());
    assert!(scenarios(&path, &dom, &o, &rep, &[0.0]).is_err());
}
