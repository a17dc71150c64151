//! Lower bounds by threshold accepting on the critical grid (Winker and
//! Fang 1997; Gnewuch, Wahlstrom and Winzen 2012).
//!
//! The search walks over corners whose coordinates lie on the grid of point
//! coordinates (plus 1). At each corner both kinds of box are scored: the
//! open box `[0, r)` as is, the closed box snapped down to the smallest
//! corner holding the same points (which can only raise `#/n - vol`). A move
//! changes one or two coordinates by a random number of grid steps, the
//! step range and the threshold shrink over the run, and a move is accepted
//! unless it worsens the score by more than the threshold. Every score is an
//! exact local discrepancy, so the result is a true lower bound.

use super::exact::make_box;
use super::input::{volume, Pts};
use super::rng::Rng;
use super::StarResult;
use crate::BoxKind;
use crate::DiscrepancyError;
use ldc_core::Meter;
use ldc_core::Par;

/// Options of the heuristic (from [`super::StarOptions`]).
#[derive(Clone, Debug)]
pub(crate) struct HeuristicOptions {
    /// Seed; equal seeds give equal results (unless the time budget cuts a
    /// run short).
    pub seed: u64,
    /// Iterations per restart.
    pub iterations: usize,
    /// Independent restarts, run in parallel; their number, not the thread
    /// count, fixes the result.
    pub restarts: usize,
    /// Threads.
    pub par: Par,
}

struct Search<'a> {
    p: &'a Pts,
    grids: Vec<Vec<f64>>,
    nf: f64,
}

#[derive(Clone)]
struct Scored {
    value: f64,
    corner: Vec<f64>,
    kind: BoxKind,
}

impl Search<'_> {
    /// Score of a corner on the grid: the better of the open box and the
    /// snapped closed box.
    fn score(&self, idx: &[usize], r: &mut [f64], snap: &mut [f64]) -> (f64, BoxKind) {
        let d = self.p.d;
        for k in 0..d {
            r[k] = self.grids[k][idx[k]];
            snap[k] = 0.0;
        }
        let mut open = 0usize;
        let mut closed = 0usize;
        for row in self.p.x.chunks_exact(d) {
            let mut lt = true;
            let mut le = true;
            for (&x, &c) in row.iter().zip(r.iter()) {
                lt &= x < c;
                le &= x <= c;
            }
            open += usize::from(lt);
            if le {
                closed += 1;
                for (s, &x) in snap.iter_mut().zip(row) {
                    if x > *s {
                        *s = x;
                    }
                }
            }
        }
        let o = volume(r) - open as f64 / self.nf;
        let c = if closed > 0 {
            closed as f64 / self.nf - volume(snap)
        } else {
            f64::NEG_INFINITY
        };
        if c > o {
            (c, BoxKind::Closed)
        } else {
            (o, BoxKind::Open)
        }
    }

    fn restart(&self, seed: u64, stream: u64, iters: usize, meter: &Meter) -> Scored {
        let d = self.p.d;
        let mut rng = Rng::new(seed, stream);
        let mut r = vec![0.0; d];
        let mut snap = vec![0.0; d];
        // start: coordinates u^(1/d) put the volume of the start box uniform
        let start = |rng: &mut Rng, idx: &mut Vec<usize>| {
            idx.clear();
            for g in &self.grids {
                let u = rng.uniform().powf(1.0 / d as f64);
                idx.push(g.partition_point(|&v| v < u).min(g.len() - 1));
            }
        };
        let mut idx = Vec::with_capacity(d);
        start(&mut rng, &mut idx);
        let mut best = Scored {
            value: f64::NEG_INFINITY,
            corner: vec![1.0; d],
            kind: BoxKind::Open,
        };
        let record = |v: f64, kind: BoxKind, r: &[f64], snap: &[f64], best: &mut Scored| {
            if v > best.value {
                best.value = v;
                best.kind = kind;
                best.corner.clear();
                best.corner
                    .extend_from_slice(if kind == BoxKind::Closed { snap } else { r });
            }
        };
        let (mut cur, kind) = self.score(&idx, &mut r, &mut snap);
        record(cur, kind, &r, &snap, &mut best);
        let kmax = self.grids.iter().map(Vec::len).max().unwrap_or(1);
        let k0 = (kmax / 8).max(1) as f64;
        // threshold scale from a few random moves
        let mut t0 = 0.0;
        let mut trial = idx.clone();
        for _ in 0..8 {
            trial.copy_from_slice(&idx);
            self.neighbour(&mut rng, &mut trial, k0 as usize);
            let (v, _) = self.score(&trial, &mut r, &mut snap);
            t0 += (v - cur).abs() / 8.0;
        }
        for it in 0..iters {
            if it % 64 == 0 && meter.interrupted().is_some() {
                break;
            }
            let frac = 1.0 - it as f64 / iters as f64;
            let k = ((k0 * frac).round() as usize).max(1);
            let thr = t0 * frac * frac * 0.5;
            trial.copy_from_slice(&idx);
            self.neighbour(&mut rng, &mut trial, k);
            let (v, kind) = self.score(&trial, &mut r, &mut snap);
            record(v, kind, &r, &snap, &mut best);
            if v >= cur - thr {
                cur = v;
                idx.copy_from_slice(&trial);
            }
            // occasional restart from a fresh corner in the first half
            if it % 1000 == 999 && frac > 0.5 && cur < best.value - 2.0 * thr {
                start(&mut rng, &mut idx);
                cur = self.score(&idx, &mut r, &mut snap).0;
            }
        }
        best
    }

    fn neighbour(&self, rng: &mut Rng, idx: &mut [usize], k: usize) {
        let d = idx.len();
        let moves = 1 + rng.below(d.min(2));
        for _ in 0..moves {
            let axis = rng.below(d);
            let len = self.grids[axis].len();
            let step = 1 + rng.below(k);
            let i = idx[axis];
            idx[axis] = if rng.below(2) == 0 {
                i.saturating_sub(step)
            } else {
                (i + step).min(len - 1)
            };
        }
    }
}

/// The warm start of the bounds and of the exact decomposition: 8
/// restarts of `iterations` each, seeded by `opts.seed`, on `opts.par`.
pub(crate) fn warm_start(
    p: &Pts,
    opts: &super::StarOptions,
    iterations: usize,
    meter: &Meter,
) -> Result<StarResult, DiscrepancyError> {
    let h = HeuristicOptions {
        seed: opts.seed,
        iterations,
        restarts: 8,
        par: opts.par,
    };
    run(p, &h, meter)
}

pub(crate) fn run(
    p: &Pts,
    opts: &HeuristicOptions,
    meter: &Meter,
) -> Result<StarResult, DiscrepancyError> {
    let grids: Vec<Vec<f64>> = (0..p.d)
        .map(|k| {
            let mut g: Vec<f64> = (0..p.n).map(|i| p.c(i, k)).collect();
            g.push(1.0);
            g.sort_unstable_by(f64::total_cmp);
            g.dedup();
            g
        })
        .collect();
    let s = Search {
        p,
        grids,
        nf: p.n as f64,
    };
    let restarts = opts.restarts.max(1);
    let iters = opts.iterations.max(1);
    let go = |i: usize| s.restart(opts.seed, i as u64, iters, meter);
    let results: Vec<Scored> = opts
        .par
        .install(|| opts.par.map((0..restarts).collect(), go))?;
    let mut best: Option<Scored> = None;
    for r in results {
        if best.as_ref().is_none_or(|b| r.value > b.value) {
            best = Some(r);
        }
    }
    let b = best.ok_or(DiscrepancyError::Internal("no restart ran"))?;
    let boxed = make_box(p, b.corner, b.kind);
    Ok(StarResult {
        value: boxed.local,
        attained: boxed,
    })
}
