//! Figure of the planar 3R arm's time-fair curve (docs/MATH.md section 7.1):
//! its Riemannian speed against time, and the curve in the joint angles
//! `(q2, q3)` (normalised), which lingers where the volume is large.

use crate::plot::{plane_panel, DrawResult, Figure, Path2, PALETTE};
use crate::several::ArmData;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The figure (`fig_arm3_time_fair`).
pub struct FigArm<'a>(pub &'a ArmData);

/// Cut a path on the periodic square where it wraps (a jump of more than
/// half the square), so no segment crosses the picture.
fn split_at_wraps(pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for w in pts.windows(2) {
        if let Some(last) = out.last_mut() {
            last.push(w[0]);
        }
        if (w[1].0 - w[0].0).abs() > 0.5 || (w[1].1 - w[0].1).abs() > 0.5 {
            out.push(Vec::new());
        }
    }
    out
}

impl Figure for FigArm<'_> {
    fn name(&self) -> &str {
        "fig_arm3_time_fair"
    }

    fn size(&self) -> (u32, u32) {
        (1200, 520)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (left, right) = root.split_horizontally(640);
        let d = self.0;
        let vmax = d.speed.iter().fold(0.0_f64, |m, p| m.max(p.1));
        plane_panel(
            &left,
            &format!(
                "arm3 time-fair: speed (efficiency mean/max = {:.3})",
                d.efficiency
            ),
            (0.0, d.speed.last().map_or(1.0, |p| p.0)),
            (0.0, 1.1 * vmax),
            "time t",
            "Riemannian speed |DT y'|_g",
            &[Path2::new(d.speed.clone(), PALETTE[0], 1)],
            None,
        )?;
        let paths: Vec<Path2> = split_at_wraps(&d.path)
            .into_iter()
            .map(|p| Path2::new(p, PALETTE[1], 1))
            .collect();
        plane_panel(
            &right,
            "time-fair curve in (q2, q3), normalised",
            (0.0, 1.0),
            (0.0, 1.0),
            "p2 (q2 / 2 pi)",
            "p3 (q3 / 2 pi)",
            &paths,
            None,
        )
    }
}
