#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests

use super::cuts::Ext;
use super::problem::Problem;
use crate::{Billiard, BilliardOptions, FloorMap, TextOptions};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn problem(map: &str, vertices: &[[f64; 2]]) -> Problem {
    let m = FloorMap::from_text(map, &TextOptions::default()).unwrap();
    Problem::new(&m, vertices).unwrap()
}

/// A path with axis-parallel pieces on grid lines and generic pieces.
fn mixed() -> (&'static str, Vec<[f64; 2]>) {
    let map = "......\n..#...\n......\n...#..\n......\n";
    let v = vec![
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 3.0],
        [0.3, 4.7],
        [5.5, 4.1],
        [5.5, 1.0],
        [4.0, 1.0],
        [4.0, 2.0],
        [0.0, 2.0],
    ];
    (map, v)
}

#[test]
fn cell_models_agree_with_direct_evaluation() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (map, v) = mixed();
    let golden_map = "..........\n..##......\n..##...#..\n.......#..\n#.........\n";
    let m = FloorMap::from_text(golden_map, &TextOptions::default()).unwrap();
    let b = Billiard::new(&m, &BilliardOptions::default()).unwrap();
    let bv: Vec<[f64; 2]> = b.polyline(60.0).unwrap().map(|p| p.x).collect();
    for p in [problem(map, &v), Problem::new(&m, &bv).unwrap()] {
        for cy in 0..p.ys.cells() {
            let row = p.row(cy);
            for (cx, rm) in row.iter().enumerate() {
                let dm = p.model(cx, cy);
                assert_eq!(rm.hinges.len(), dm.hinges.len(), "cell ({cx}, {cy})");
                let (sx, sy) = (p.xs.span(cx), p.ys.span(cy));
                for _ in 0..4 {
                    let a = sx.lo.x + rng.r#gen::<f64>() * (sx.hi.x - sx.lo.x);
                    let bb = sy.lo.x + rng.r#gen::<f64>() * (sy.hi.x - sy.lo.x);
                    // interior points: the one-sided flag does not matter
                    let e = |x: f64, s: super::cuts::Span| {
                        if x == s.lo.x {
                            s.lo
                        } else if x == s.hi.x {
                            s.hi
                        } else {
                            Ext { x, plus: true }
                        }
                    };
                    let want = p.phi_direct(e(a, sx), e(bb, sy));
                    assert!(
                        (rm.phi(a, bb) - want).abs() < 1e-13,
                        "row model ({cx}, {cy})"
                    );
                    assert!(
                        (dm.phi(a, bb) - want).abs() < 1e-13,
                        "direct model ({cx}, {cy})"
                    );
                }
                // the corners of the closure, with their one-sided values
                for (ea, eb) in [
                    (sx.lo, sy.lo),
                    (sx.hi, sy.lo),
                    (sx.lo, sy.hi),
                    (sx.hi, sy.hi),
                ] {
                    let want = p.phi_direct(ea, eb);
                    assert!(
                        (rm.phi(ea.x, eb.x) - want).abs() < 1e-13,
                        "corner of ({cx}, {cy})"
                    );
                }
            }
        }
    }
}

#[test]
fn cell_extremes_bound_dense_samples() {
    let (map, v) = mixed();
    let p = problem(map, &v);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for cy in 0..p.ys.cells() {
        for (cx, m) in p.row(cy).iter().enumerate() {
            let e = m.extremes();
            let (sx, sy) = (p.xs.span(cx), p.ys.span(cy));
            assert!((m.phi(e.at_max[0], e.at_max[1]) - e.max).abs() < 1e-15);
            for _ in 0..200 {
                let a = sx.lo.x + rng.r#gen::<f64>() * (sx.hi.x - sx.lo.x);
                let b = sy.lo.x + rng.r#gen::<f64>() * (sy.hi.x - sy.lo.x);
                let f = m.phi(a, b);
                assert!(
                    f <= e.max + 1e-14 && f >= e.min - 1e-14,
                    "({cx}, {cy}): {f} vs {e:?}"
                );
            }
        }
    }
}
