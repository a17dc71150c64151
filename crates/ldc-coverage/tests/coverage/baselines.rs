//! The baselines: the planned ones cover the domain at their end, the
//! random walk and SMC only approach coverage (docs/coverage.md, section
//! Baselines).
#![allow(clippy::unwrap_used)]

use ldc_core::Par;
use ldc_coverage::*;

fn measure(path: &Path, d: &Domain, r: f64, pixel: Option<f64>, taus: Vec<f64>) -> CoverageReport {
    let o = CoverageOptions {
        radius: r,
        taus,
        pixel,
        par: Par::threads_n(2),
        ..Default::default()
    };
    coverage(path, d, &o).unwrap()
}

#[test]
fn planned_baselines_cover_the_domain() {
    let rooms = [
        Domain::UnitSquare,
        Domain::Rect(Rect::new([-1.0, 2.0], [0.5, 2.8]).unwrap()),
    ];
    for d in &rooms {
        for pattern in [Pattern::Boustrophedon, Pattern::Spiral, Pattern::Hilbert] {
            for r in [0.11, 0.06, 0.035] {
                let o = BaselineOptions {
                    radius: r,
                    ..Default::default()
                };
                let path = baseline(pattern, &o, d).unwrap();
                path.check_inside(d).unwrap();
                // every sample point is reached with the planning radius ...
                let rep = measure(&path, d, r, None, vec![]);
                let what = format!("{} r={r} in {d}", pattern.name());
                assert!(
                    rep.cover_length.is_some(),
                    "{what}: uncovered {}",
                    rep.uncovered
                );
                assert!(rep.cover_length.unwrap() <= path.length() + 1e-12);
                // ... and every point is certainly reached with 1.1 R (fine
                // pixels: the certificate needs r - D >= R)
                let rep = measure(&path, d, 1.1 * r, Some(0.02 * r), vec![]);
                assert!(
                    rep.accuracy.cover_length.upper.is_finite(),
                    "{what}: not certified"
                );
            }
        }
    }
}

#[test]
fn floor_plan_boustrophedon_covers_the_free_space() {
    // an office-like plan with a pillar and a wall stub; the plan comes from
    // ldc-floor's decomposition, measured here independently
    let o = ldc_floor::TextOptions {
        cell: 0.25,
        origin: [1.0, 0.0],
    };
    let map = FloorMap::from_text("......\n.##...\n.##.#.\n....#.\n......\n", &o).unwrap();
    let d = Domain::Floor(map);
    for r in [0.1, 0.06] {
        let b = BaselineOptions {
            radius: r,
            ..Default::default()
        };
        let path = baseline(Pattern::Boustrophedon, &b, &d).unwrap();
        path.check_inside(&d).unwrap();
        let rep = measure(&path, &d, r, None, vec![]);
        assert!(
            rep.cover_length.is_some(),
            "r={r}: uncovered {}",
            rep.uncovered
        );
        let rep = measure(&path, &d, 1.1 * r, Some(0.02 * r), vec![]);
        assert!(
            rep.accuracy.cover_length.upper.is_finite(),
            "r={r}: not certified"
        );
        // stopped at a length
        let short = BaselineOptions { length: 1.0, ..b };
        let p = baseline(Pattern::Boustrophedon, &short, &d).unwrap();
        assert!((p.length() - 1.0).abs() < 1e-9);
    }
    assert!(matches!(
        baseline(
            Pattern::Smc,
            &BaselineOptions {
                length: 1.0,
                ..Default::default()
            },
            &d
        ),
        Err(BaselineError::UnsupportedDomain { .. })
    ));
}

#[test]
fn swath_wide_spiral_and_hilbert_leave_gaps() {
    // rings / cells exactly 2R apart leave the outer quadrant of every
    // inner corner uncovered, (1 - pi/4) R^2 each
    let r = 0.05;
    let spiral = BaselineOptions {
        radius: r,
        spiral_spacing: 2.0,
        ..Default::default()
    };
    let hilbert = BaselineOptions {
        radius: r,
        hilbert_cell: 2.0,
        ..Default::default()
    };
    let corner = (1.0 - std::f64::consts::PI / 4.0) * r * r;
    for (o, p) in [(spiral, Pattern::Spiral), (hilbert, Pattern::Hilbert)] {
        let path = baseline(p, &o, &Domain::UnitSquare).unwrap();
        let rep = measure(&path, &Domain::UnitSquare, r, None, vec![]);
        assert_eq!(rep.cover_length, None, "{}", p.name());
        // several corners' worth, but far from the whole square
        assert!(
            rep.uncovered > 4.0 * corner && rep.uncovered < 0.05,
            "{}: {}",
            p.name(),
            rep.uncovered
        );
    }
}

#[test]
fn random_walk_and_smc_approach_coverage() {
    let r = 0.05;
    let taus = vec![1.0, 2.0, 4.0];
    for pattern in [Pattern::RandomWalk, Pattern::Smc] {
        let o = BaselineOptions {
            radius: r,
            length: 4.0 / (2.0 * r),
            ..Default::default()
        };
        let path = baseline(pattern, &o, &Domain::UnitSquare).unwrap();
        assert!((path.length() - o.length).abs() < 1e-9);
        let rep = measure(&path, &Domain::UnitSquare, r, None, taus.clone());
        let p: Vec<f64> = rep.coverage.iter().map(|c| c.fraction).collect();
        assert!(
            p[0] < p[1] && p[1] < p[2] && p[2] < 1.0,
            "{}: {p:?}",
            pattern.name()
        );
        assert_eq!(rep.cover_length, None, "{}", pattern.name());
        assert!(rep.uncovered > 0.0);
        // SMC beats Koopman's random search, the walk (runs of 0.1, twice
        // the radius, overlapping themselves) does not
        let random = koopman::random(2.0);
        match pattern {
            Pattern::Smc => assert!(p[1] > random && p[2] > 0.99, "{p:?}"),
            _ => assert!(p[1] < random && p[2] > 0.6, "{p:?}"),
        }
    }
}

#[test]
fn stop_at_the_length_and_follow_the_seed() {
    let o = BaselineOptions {
        radius: 0.05,
        length: 3.3,
        ..Default::default()
    };
    for p in Pattern::ALL {
        let path = baseline(p, &o, &Domain::UnitSquare).unwrap();
        assert!(
            (path.length() - 3.3).abs() < 1e-9,
            "{}: {}",
            p.name(),
            path.length()
        );
        assert!((path.s()[path.rows() - 1] - 3.3).abs() < 1e-9);
    }
    let a = baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).unwrap();
    let b = baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).unwrap();
    assert_eq!(a, b);
    let c = baseline(
        Pattern::RandomWalk,
        &BaselineOptions {
            seed: 1,
            ..o.clone()
        },
        &Domain::UnitSquare,
    )
    .unwrap();
    assert_ne!(a, c);
    // the natural end comes first: the plan's own length
    let long = BaselineOptions {
        radius: 0.05,
        length: 1e3,
        ..Default::default()
    };
    let b = baseline(Pattern::Boustrophedon, &long, &Domain::UnitSquare).unwrap();
    assert!((b.length() - 10.9).abs() < 1e-12);
}

#[test]
fn random_walk_runs_have_the_documented_mean() {
    // With walls far away (a 1000 x 1000 room) every vertex but the last ends
    // a run: the mean segment length is the run mean (Exp(1/m), statistical
    // tolerance 5 sigma = 5 m / sqrt(n)).
    let d = Domain::Rect(Rect::new([0.0, 0.0], [1000.0, 1000.0]).unwrap());
    let m = 0.3;
    let o = BaselineOptions {
        radius: 0.05,
        length: 3000.0,
        run_mean: m,
        seed: 8,
        ..Default::default()
    };
    let path = baseline(Pattern::RandomWalk, &o, &d).unwrap();
    let n = (path.rows() - 2) as f64;
    let mean = path.s()[path.rows() - 2] / n;
    assert!((mean - m).abs() < 5.0 * m / n.sqrt(), "{mean} ({n} runs)");
    // uniform headings: the mean direction is near zero
    let pts = path.points();
    let (mut cx, mut cy) = (0.0, 0.0);
    for w in pts.windows(2) {
        let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
        let l = dx.hypot(dy);
        cx += dx / l;
        cy += dy / l;
    }
    assert!(cx.hypot(cy) / n < 5.0 / n.sqrt(), "{cx} {cy}");
}
