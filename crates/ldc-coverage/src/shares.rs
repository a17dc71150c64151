//! On a floor plan, the worst cell's time-share error at every stop of a
//! report: the largest `|share * N - 1|` over the `N` free cells of the
//! path's first `L` of length (`ldc_floor::cell_shares_runs`, exact by
//! clipping), the plan's counterpart of the ergodic metric `Phi^2` of the
//! square (docs/coverage.md, "Floor plans").

use crate::path::Segment;
use ldc_floor::{cell_shares_runs, FloorMap};

/// The worst relative share error of the pieces `segs` cut at each length
/// of `stops`; 1 at a stop with no length yet (every cell still misses its
/// whole share). `segs` are the measured path's pieces in order; a piece
/// not `joined` to the one before starts a new run (a jump has no length).
pub(crate) fn share_errors(map: &FloorMap, segs: &[Segment], stops: &[f64]) -> Vec<f64> {
    stops
        .iter()
        .map(|&l| {
            let mut runs: Vec<Vec<[f64; 2]>> = Vec::new();
            for g in segs.iter().take_while(|g| g.s0 < l) {
                if g.len <= 0.0 {
                    continue;
                }
                let g = if g.s0 + g.len > l {
                    g.cut(l - g.s0)
                } else {
                    *g
                };
                match runs.last_mut() {
                    Some(run) if g.joined => run.push(g.b),
                    _ => runs.push(vec![g.a, g.b]),
                }
            }
            let views: Vec<&[[f64; 2]]> = runs.iter().map(Vec::as_slice).collect();
            // the path was checked inside the plan: an error is a stop
            // without length
            cell_shares_runs(map, &views).map_or(1.0, |s| s.worst_relative_error())
        })
        .collect()
}
