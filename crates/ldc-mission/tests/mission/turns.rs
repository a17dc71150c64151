//! Fillets, CC turns, standoffs and the refusals.

use super::golden_billiard;
use ldc_floor::{FloorMap, TextOptions};
use ldc_mission::*;

const PHI: f64 = 1.618_033_988_749_895;

/// Position and heading continuity, curvature bound and curvature rate of
/// every piece joint of `p`.
fn check_pieces(p: &DrivePath, r: f64, sigma: Option<f64>) {
    for w in p.pieces.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let e = a.end();
        let gap = (e[0] - b.start[0]).hypot(e[1] - b.start[1]);
        assert!(gap < 1e-12 * (1.0 + e[0].abs() + e[1].abs()), "gap {gap}");
        let dh = angle_diff(a.heading_at(a.length), b.heading);
        assert!(dh.abs() < 1e-12, "heading jump {dh}");
        if sigma.is_some() {
            let dk = a.kappa_at(a.length) - b.kappa;
            assert!(dk.abs() < 1e-9, "curvature jump {dk}");
        }
    }
    for q in &p.pieces {
        assert!(q.max_abs_kappa() <= 1.0 / r + 1e-12);
        if let Some(s) = sigma {
            assert!(q.sigma.abs() <= s * (1.0 + 1e-15));
        }
    }
}

#[test]
fn golden_standoffs_are_the_closed_forms() {
    // docs/missions.md eq. 4.1 with tan(beta/2) = 1/phi at vertical walls
    // and phi at horizontal ones
    let r = 0.01;
    let path = drive(
        &golden_billiard(40.0, 1.0),
        &TurnShape {
            radius: r,
            sigma: None,
        },
    )
    .unwrap();
    let fam = wall_families(&path, Some(0.005));
    assert_eq!(fam.len(), 2);
    let v = fam.iter().find(|f| f.name == "vertical walls").unwrap();
    let h = fam.iter().find(|f| f.name == "horizontal walls").unwrap();
    let sv = (1.0 + PHI * PHI).sqrt() - 1.0;
    let sh = (1.0 + 1.0 / (PHI * PHI)).sqrt() - 1.0;
    assert!((sv - 0.902_113_0).abs() < 1e-7 && (sh - 0.175_570_5).abs() < 1e-7);
    assert!((v.standoff / r - sv).abs() < 1e-9, "{}", v.standoff / r);
    assert!((v.standoff_max / r - sv).abs() < 1e-9);
    assert!((h.standoff / r - sh).abs() < 1e-9, "{}", h.standoff / r);
    assert!((v.uncovered_band.unwrap() - (sv * r - 0.005)).abs() < 1e-12);
    assert_eq!(h.uncovered_band, Some(0.0));
    // the apex of every fillet really is that far from its wall
    for c in &path.corners {
        let p = &path.pieces[c.first_piece];
        let apex = p.point_at(0.5 * p.length);
        let wall = if c.normal[0].abs() > 0.5 {
            apex[0].min(1.0 - apex[0])
        } else {
            apex[1].min(1.0 - apex[1])
        };
        assert!((wall - c.standoff).abs() < 1e-12, "{wall} {}", c.standoff);
    }
    check_pieces(&path, r, None);
}

#[test]
fn fillet_of_a_right_angle_is_a_quarter_circle() {
    let p = drive(
        &[[0.0, 0.0], [3.0, 0.0], [3.0, 3.0]],
        &TurnShape {
            radius: 1.0,
            sigma: None,
        },
    )
    .unwrap();
    let arc = &p.pieces[1];
    assert_eq!(arc.start, [2.0, 0.0]);
    let e = arc.end();
    assert!((e[0] - 3.0).abs() < 1e-15 && (e[1] - 1.0).abs() < 1e-15);
    // the arc keeps distance 1 from the centre (2, 1)
    for k in 0..=10 {
        let q = arc.point_at(arc.length * k as f64 / 10.0);
        assert!(((q[0] - 2.0).hypot(q[1] - 1.0) - 1.0).abs() < 1e-15);
    }
    // standoff R (sqrt 2 - 1)
    assert!((p.corners[0].standoff - (2f64.sqrt() - 1.0)).abs() < 1e-15);
    check_pieces(&p, 1.0, None);
}

#[test]
fn cc_turns_have_continuous_curvature() {
    let v = golden_billiard(30.0, 20.0);
    for sigma in [0.5, 4.0] {
        let shape = TurnShape {
            radius: 0.4,
            sigma: Some(sigma),
        };
        let p = drive(&v, &shape).unwrap();
        check_pieces(&p, 0.4, Some(sigma));
        // every turn ends at the curvature it started with: zero
        for c in &p.corners {
            let last = &p.pieces[c.first_piece + c.pieces - 1];
            assert!(last.kappa_at(last.length).abs() < 1e-12);
        }
    }
    // the CC turn's standoff exceeds the fillet's: clothoids turn later
    let f = TurnShape {
        radius: 0.4,
        sigma: None,
    }
    .local(2.0);
    let cc = TurnShape {
        radius: 0.4,
        sigma: Some(4.0),
    }
    .local(2.0);
    assert!(cc.standoff > f.standoff && cc.tangent > f.tangent);
}

#[test]
fn a_turn_that_does_not_fit_names_its_corner_and_the_largest_radius() {
    // two right angles 0.5 apart: R tan(45) + R tan(45) <= 0.5, so R* = 0.25
    let zig = [[0.0, 0.0], [2.0, 0.0], [2.0, 0.5], [4.0, 0.5]];
    let shape = TurnShape {
        radius: 0.3,
        sigma: None,
    };
    match drive(&zig, &shape) {
        Err(MissionError::TurnDoesNotFit {
            row,
            largest_radius,
            ..
        }) => {
            assert_eq!(row, 1);
            assert!((largest_radius.unwrap() - 0.25).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    assert!(drive(
        &zig,
        &TurnShape {
            radius: 0.25,
            sigma: None
        }
    )
    .is_ok());
    // CC: the reported radius fits, a slightly larger one does not
    let cc = TurnShape {
        radius: 0.3,
        sigma: Some(200.0),
    };
    let Err(MissionError::TurnDoesNotFit {
        largest_radius: Some(r),
        ..
    }) = drive(&zig, &cc)
    else {
        panic!("expected a refusal");
    };
    assert!(drive(
        &zig,
        &TurnShape {
            radius: r,
            sigma: Some(200.0)
        }
    )
    .is_ok());
    assert!(drive(
        &zig,
        &TurnShape {
            radius: r * (1.0 + 1e-9),
            sigma: Some(200.0)
        }
    )
    .is_err());
    assert!(r < 0.25);
}

#[test]
fn reversals_and_bad_options_are_refused() {
    let back = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.0]];
    let e = drive(
        &back,
        &TurnShape {
            radius: 0.1,
            sigma: None,
        },
    )
    .unwrap_err();
    assert!(matches!(e, MissionError::Reversal { row: 1, .. }), "{e:?}");
    for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(drive(
            &[[0.0, 0.0], [1.0, 0.0]],
            &TurnShape {
                radius: r,
                sigma: None
            }
        )
        .is_err());
    }
    assert!(drive(
        &[[0.0, 0.0], [1.0, 0.0]],
        &TurnShape {
            radius: 1.0,
            sigma: Some(0.0)
        }
    )
    .is_err());
    assert!(matches!(
        drive(
            &[[1.0, 1.0], [1.0, 1.0]],
            &TurnShape {
                radius: 1.0,
                sigma: None
            }
        ),
        Err(MissionError::TooShort { distinct: 1 })
    ));
}

#[test]
fn turns_are_checked_against_the_floor_plan() {
    // an obstacle on [1,3] x [1,3]; the path passes 0.1 from its corner (3, 1)
    let map = FloorMap::from_text("....\n.##.\n.##.\n....\n", &TextOptions::default()).unwrap();
    let v = [[0.5, 0.9], [3.1, 0.9], [3.1, 3.5]];
    // R = 1: the fillet's centre is (2.1, 1.9); at 30 degrees it is at (2.6, 1.03), inside
    let big = drive(
        &v,
        &TurnShape {
            radius: 1.0,
            sigma: None,
        },
    )
    .unwrap();
    match check_free(&big, &map) {
        Err(MissionError::LeavesFreeSpace { row, .. }) => assert_eq!(row, 1),
        other => panic!("{other:?}"),
    }
    // R = 0.1: the fillet stays in the free corner below and right of (3, 1)
    let small = drive(
        &v,
        &TurnShape {
            radius: 0.1,
            sigma: None,
        },
    )
    .unwrap();
    check_free(&small, &map).unwrap();
    let cc = drive(
        &v,
        &TurnShape {
            radius: 0.1,
            sigma: Some(50.0),
        },
    )
    .unwrap();
    check_free(&cc, &map).unwrap();
}

/// The families of a survey path whose turns all have their own normals,
/// and of normals a fraction of the tolerance apart, against the
/// definition (each turn joins the first family within 1e-6 rad), by brute
/// force over all pairs.
#[test]
fn wall_families_match_the_pairwise_definition() {
    let g = 0.618_033_988_749_895_f64;
    // 200 turns of a random walk (every normal its own), then 200 among
    // five headings perturbed by up to 4e-7 rad (their normals merge into
    // a few families, some across a bin edge)
    let base = [0.0, 1.0, 2.0, 3.0, 4.0];
    let heading = |k: usize| -> f64 {
        if k < 200 {
            (k as f64 * g).fract() * 6.0
        } else {
            base[k % 5] + 8e-7 * ((k as f64 * g * g).fract() - 0.5)
        }
    };
    let mut v = vec![[0.0, 0.0]];
    for k in 1..400usize {
        let (p, h) = (v[k - 1], heading(k));
        v.push([p[0] + 3.0 * h.cos(), p[1] + 3.0 * h.sin()]);
    }
    let path = drive(
        &v,
        &TurnShape {
            radius: 0.01,
            sigma: None,
        },
    )
    .unwrap();
    let want = families_by_definition(&path);
    let merged = path.corners.len() - want.len();
    assert!(want.len() > 100 && merged > 150, "{} families", want.len());
    same_families(&wall_families(&path, None), &want);
    // normals jittered by up to 0.3e-6 rad around seven values 2.5e-6
    // apart: many turns fall in the bin beside their family's
    let mut jittered = path.clone();
    for (i, c) in jittered.corners.iter_mut().enumerate() {
        let a = 0.3 + (i % 7) as f64 * 2.5e-6 + 0.6e-6 * ((i as f64 * g).fract() - 0.5);
        c.normal = [a.cos(), a.sin()];
    }
    let want = families_by_definition(&jittered);
    assert_eq!(want.len(), 7);
    same_families(&wall_families(&jittered, None), &want);
}

/// (angle, turns, smallest standoff) of each family in order of first
/// appearance: each turn joins the first family within 1e-6 rad.
fn families_by_definition(path: &DrivePath) -> Vec<(f64, usize, f64)> {
    let mut want: Vec<(f64, usize, f64)> = Vec::new();
    for c in &path.corners {
        let mut a = c.normal[1]
            .atan2(c.normal[0])
            .rem_euclid(std::f64::consts::PI);
        if std::f64::consts::PI - a < 1e-6 {
            a = 0.0;
        }
        match want.iter_mut().find(|f| (f.0 - a).abs() < 1e-6) {
            Some(f) => {
                f.1 += 1;
                f.2 = f.2.min(c.standoff);
            }
            None => want.push((a, 1, c.standoff)),
        }
    }
    want
}

fn same_families(fam: &[WallFamily], want: &[(f64, usize, f64)]) {
    assert_eq!(fam.len(), want.len());
    for (f, w) in fam.iter().zip(want) {
        assert!((f.normal_degrees.to_radians() - w.0).abs() < 1e-12);
        assert_eq!((f.corners, f.standoff), (w.1, w.2));
    }
}
