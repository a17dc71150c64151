//! Figures of several-coordinate spaces (docs/MATH.md section 7.1): the
//! planar 3R arm's time-fair curve (its Riemannian speed against time, and
//! the curve in the joint angles `(q2, q3)`, which lingers where the volume
//! is large), and the star-convex annulus's time-fair curve in the plane.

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

/// The star-convex annulus's time-fair curve by its closed-form map (left)
/// beside the naive curve (right), same direction and time, in the plane
/// (`fig_star_annulus`; docs/MATH.md section 7.1, the paper's section 6).
pub struct FigStar {
    spec: String,
    time: f64,
    fair: Vec<(f64, f64)>,
    naive: Vec<(f64, f64)>,
    inner: Vec<(f64, f64)>,
    outer: Vec<(f64, f64)>,
}

impl FigStar {
    /// Both curves on the default `star-annulus` over the time `[0, time]`.
    pub fn new(time: f64) -> Result<Self, String> {
        use ldcurves::fair::Fairness;
        use ldcurves::metric::StarAnnulus;
        let star = StarAnnulus::default();
        let mut paths = Vec::new();
        for naive in [false, true] {
            let c = crate::spaces::builder(star.clone())
                .fairness(Fairness::Time)
                .naive(naive)
                .build()
                .map_err(|e| e.to_string())?;
            let pts = c
                .samples(0.01, time)
                .map_err(|e| e.to_string())?
                .map(|s| s.map(|s| star.point(&s.p)).map(|x| (x[0], x[1])))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| e.to_string())?;
            paths.push(pts);
        }
        let boundary = |f: &ldcurves::metric::Fourier| {
            (0..=720)
                .map(|i| {
                    let th = std::f64::consts::TAU * i as f64 / 720.0;
                    let r = f.eval(th);
                    (r * th.cos(), r * th.sin())
                })
                .collect()
        };
        let naive = paths.pop().unwrap_or_default();
        let fair = paths.pop().unwrap_or_default();
        Ok(FigStar {
            spec: star.spec(),
            time,
            fair,
            naive,
            inner: boundary(star.inner()),
            outer: boundary(star.outer()),
        })
    }
}

impl Figure for FigStar {
    fn name(&self) -> &str {
        "fig_star_annulus"
    }

    fn size(&self) -> (u32, u32) {
        (1200, 640)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (title, body) = root.split_vertically(40);
        title.titled(
            &format!(
                "{} (R1 = 1 + 0.2 cos 3th, R2 = 2 + 0.3 sin 2th), direction golden, time {}",
                self.spec, self.time
            ),
            ("sans-serif", 18),
        )?;
        let panels = body.split_evenly((1, 2));
        for (k, (pts, name)) in [
            (&self.fair, "time-fair (closed-form map)"),
            (&self.naive, "naive (straight in radius fraction, angle)"),
        ]
        .into_iter()
        .enumerate()
        {
            let paths = vec![
                Path2::new(pts.clone(), PALETTE[k], 1),
                Path2::new(self.inner.clone(), BLACK, 2),
                Path2::new(self.outer.clone(), BLACK, 2),
            ];
            plane_panel(
                &panels[k],
                name,
                (-2.4, 2.4),
                (-2.4, 2.4),
                "x",
                "y",
                &paths,
                None,
            )?;
        }
        Ok(())
    }
}
