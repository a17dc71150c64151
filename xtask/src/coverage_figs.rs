//! Figures of the coverage benchmark: coverage against `tau` beside
//! Koopman's curves, the unknown-radius and interrupted-mission scenarios
//! in the unit square, and coverage on the floor plans.

use crate::coverage::{Square, RADIUS_FACTORS};
use crate::coverage_floors::FloorRun;
use crate::plot::{lines_panel, loglog_panel, render, DrawResult, Figure, Series};
use ldcurves::coverage::koopman;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Koopman's two references on `[0, 3]`, dashed.
fn koopman_series() -> Vec<Series> {
    let grid: Vec<f64> = (0..=60).map(|k| k as f64 * 0.05).collect();
    let f = |g: fn(f64) -> f64| grid.iter().map(|&t| (t, g(t))).collect();
    vec![
        (
            "exhaustive min(1, tau)".into(),
            f(koopman::exhaustive),
            true,
        ),
        ("random 1 - exp(-tau)".into(), f(koopman::random), true),
    ]
}

/// The unit square: `P(tau)`, `P` against the true radius, `Phi^2` at the
/// stops of an interrupted mission.
pub struct FigSquare<'a>(pub &'a Square);

impl Figure for FigSquare<'_> {
    fn name(&self) -> &str {
        "fig_coverage"
    }
    fn size(&self) -> (u32, u32) {
        (1800, 560)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let q = self.0;
        let panels = root.split_evenly((1, 3));
        let with_origin = |c: &[(f64, f64)]| [&[(0.0, 0.0)], c].concat();
        let mut s: Vec<Series> = q
            .runs
            .iter()
            .map(|r| (r.who.name().to_string(), with_origin(&r.curve), false))
            .collect();
        s.extend(koopman_series());
        let cap = format!("coverage P vs tau = 2 r L, r = {}", q.s.r);
        lines_panel(
            &panels[0],
            [&cap, "tau", "P"],
            0.0..3.0,
            0.0..1.02,
            &s,
            SeriesLabelPosition::LowerRight,
        )?;
        let s: Vec<Series> = q
            .runs
            .iter()
            .zip(&q.radius)
            .map(|(r, row)| {
                let pts = RADIUS_FACTORS
                    .iter()
                    .zip(row)
                    .map(|(f, c)| (f * q.s.r, c.at_lawn));
                (r.who.name().to_string(), pts.collect(), false)
            })
            .collect();
        let cap = format!(
            "unknown radius: planned for {}, P at L = {:.0}",
            q.s.r, q.t_lawn
        );
        lines_panel(
            &panels[1],
            [&cap, "true sensor radius r", "P"],
            0.0..2.05 * q.s.r,
            0.0..1.02,
            &s,
            SeriesLabelPosition::LowerRight,
        )?;
        let s: Vec<Series> = q
            .runs
            .iter()
            .zip(&q.ergodic_stops)
            .map(|(r, e)| (r.who.name().to_string(), e.clone(), false))
            .collect();
        let cap = format!(
            "interrupted mission: Phi^2 at a stop in [0, {:.0}]",
            q.t_lawn
        );
        loglog_panel(&panels[2], &cap, "stopping length L", "Phi^2", &s)
    }
}

/// `P(tau)` of the billiard and the boustrophedon on each plan.
pub struct FigFloors<'a>(pub &'a [FloorRun]);

impl Figure for FigFloors<'_> {
    fn name(&self) -> &str {
        "fig_coverage_floors"
    }
    fn size(&self) -> (u32, u32) {
        (1800, 520)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let pairs: Vec<&[FloorRun]> = self.0.chunks(2).collect();
        let panels = root.split_evenly((1, pairs.len().max(1)));
        for (panel, pair) in panels.iter().zip(pairs) {
            let mut s: Vec<Series> = pair
                .iter()
                .map(|f| {
                    let pts = [&[(0.0, 0.0)], &f.curve[..]].concat();
                    (f.pattern.to_string(), pts, false)
                })
                .collect();
            s.extend(koopman_series());
            let cap = format!("{}: P vs tau, r = 1 cell", pair[0].map);
            lines_panel(
                panel,
                [&cap, "tau", "P"],
                0.0..3.0,
                0.0..1.02,
                &s,
                SeriesLabelPosition::LowerRight,
            )?;
        }
        Ok(())
    }
}

/// Render both figures into `dir`, with their captions.
pub fn render_all(
    dir: &Path,
    q: &Square,
    floors: &[FloorRun],
) -> Vec<(Result<PathBuf, String>, &'static str)> {
    vec![
        (
            render(&FigSquare(q), dir),
            "Coverage benchmark, unit square: coverage against tau beside Koopman's exhaustive and random search; coverage at the lawnmower's length when the true sensor radius differs from the planned one; the ergodic metric at the stops of an interrupted mission",
        ),
        (
            render(&FigFloors(floors), dir),
            "Coverage benchmark on the floor plans: the golden billiard against the boustrophedon of the cellular decomposition (sensor radius 1 cell)",
        ),
    ]
}
