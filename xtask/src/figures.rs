//! The paper's figures, drawn from the library's own output.

use crate::plot::{pieces_panel, DrawResult, Figure, PALETTE};
use ldc_tests::eq15_average_length;
use ldcurves::cube::{Class, CubeCurve, Direction};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Segments of a 2D cube curve as line pieces.
pub fn pieces2d(c: &CubeCurve<2>, length: f64) -> Vec<[(f64, f64); 2]> {
    c.polyline(length)
        .expect("valid length")
        .map(|s| [(s.a[0], s.a[1]), (s.b[0], s.b[1])])
        .collect()
}

/// Fig. 1: classes A, B, C in the unit square, same direction and length.
pub struct Fig1;

impl Figure for Fig1 {
    fn name(&self) -> &str {
        "fig1_classes"
    }
    fn size(&self) -> (u32, u32) {
        (1200, 430)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let panels = root.split_evenly((1, 3));
        let length = 9.0;
        for (k, (class, name)) in [
            (Class::A, "A: all edges wrap"),
            (Class::B, "B: top/bottom reflect"),
            (Class::C, "C: all edges reflect"),
        ]
        .into_iter()
        .enumerate()
        {
            let c = CubeCurve::<2>::with_class(Direction::golden(), class).expect("valid");
            pieces_panel(
                &panels[k],
                &format!("class {name}"),
                (0.0, 1.0),
                (0.0, 1.0),
                "p1",
                "p2",
                &pieces2d(&c, length),
                PALETTE[k],
            )?;
        }
        Ok(())
    }
}

/// Fig. 2 / eq. 15: lines of slope `tan phi` against the box `[0,a] x [0,b]`.
pub struct Fig2 {
    /// Box width.
    pub a: f64,
    /// Box height.
    pub b: f64,
    /// Angle of the lines.
    pub phi: f64,
}

impl Figure for Fig2 {
    fn name(&self) -> &str {
        "fig2_eq15"
    }
    fn size(&self) -> (u32, u32) {
        (620, 620)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let measured = eq15_average_length(self.a, self.b, self.phi, 20_000);
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!(
                    "eq. 15: slope tan {:.2}, box [0,{}]x[0,{}]: mean length {:.6} vs ab = {:.6}",
                    self.phi,
                    self.a,
                    self.b,
                    measured,
                    self.a * self.b
                ),
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..1.0, 0.0..1.0)?;
        chart
            .configure_mesh()
            .x_desc("x")
            .y_desc("y")
            .light_line_style(WHITE)
            .draw()?;
        chart.draw_series(std::iter::once(Rectangle::new(
            [(0.0, 0.0), (self.a, self.b)],
            PALETTE[4].mix(0.3).filled(),
        )))?;
        let (c, s) = (self.phi.cos(), self.phi.sin());
        let n = 24;
        let mut lines = Vec::new();
        for k in 0..n {
            let t = (k as f64 + 0.5) / n as f64;
            for p in [(t, 0.0), (0.0, t)] {
                let tx = (1.0 - p.0) / c;
                let ty = (1.0 - p.1) / s;
                let l = tx.min(ty);
                lines.push(vec![p, (p.0 + l * c, p.1 + l * s)]);
            }
        }
        chart.draw_series(
            lines
                .into_iter()
                .map(|l| PathElement::new(l, PALETTE[0].stroke_width(1))),
        )?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![
                (0.0, 0.0),
                (self.a, 0.0),
                (self.a, self.b),
                (0.0, self.b),
                (0.0, 0.0),
            ],
            PALETTE[1].stroke_width(2),
        )))?;
        Ok(())
    }
}
