//! Figures of curves on spaces (paper figs. 3-6 and a new length-versus-area
//! scatter), drawn from the library's own output: [`FairCurve`] sampled at
//! equal steps of Riemannian arc length, [`RolledCurve`] for the cube
//! surface, and the solved reparametrisation's `h(w)`.
//!
//! `cargo xtask figures-spaces [--quick] [--out DIR]` renders them alone.

use crate::plot::{
    circle, cube_edges, plane_panel, render, space_panel, DrawResult, Figure, Path2, Path3, GREY,
    PALETTE,
};
use crate::spaces::{curve, fmt_dir, scatter_data, SpaceScatter, ANNULUS_ALPHA, SPHERE_ALPHA};
use ldcurves::dynamic::AnyMetric;
use ldcurves::fair::{FairCurve, RolledCurve};
use ldcurves::metric::{Annulus, Embedding, Metric, SphereZone, Torus};
use nalgebra::SVector;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Points of a fair (or naive) curve at Riemannian arc lengths `0, ds, ..`,
/// up to `length`: original normalised parameters and the embedding.
type Samples<const D: usize, const E: usize> = Vec<(SVector<f64, D>, SVector<f64, E>)>;

fn samples<M, const D: usize, const E: usize>(
    space: &M,
    c: &FairCurve<AnyMetric<D>, D>,
    length: f64,
    ds: f64,
    offset: f64,
) -> Result<Samples<D, E>, String>
where
    M: Metric<D> + Embedding<D, E>,
{
    let n = (length / ds) as usize;
    (0..n)
        .map(|i| {
            let p = c
                .params((i as f64 + offset) * ds)
                .map_err(|e| format!("sampling {}: {e}", space.describe()))?;
            Ok((p, space.embed(&p)))
        })
        .collect()
}

// ---------------------------------------------------------------- fig 3

/// Sampled rolled curve: (plane point, cell, face, point on the cube).
type RollSample = ((f64, f64), [i64; 2], usize, [f64; 3]);

/// Fig. 3: the cube surface by rolling (paper 5.1): the straight line in the
/// plane with the grid cells it crosses (coloured by the face the cube
/// stands on) and the curve on the cube in 3D.
pub struct Fig3 {
    rolled: Vec<RollSample>,
    dir: [f64; 2],
}

impl Fig3 {
    /// Roll along the golden direction from `(0.3, 0.2)` for `length`.
    pub fn new(length: f64) -> Result<Self, String> {
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let dir = [1.0, g];
        let start = [0.3, 0.2];
        let n = dir[0].hypot(dir[1]);
        let mut c = RolledCurve::builder()
            .direction(dir)
            .start(start)
            .build()
            .map_err(|e| e.to_string())?;
        let ds = 0.005;
        let steps = (length / ds) as usize;
        let mut rolled = Vec::with_capacity(steps + 1);
        for i in 0..=steps {
            let s = i as f64 * ds;
            let p = c.next_point(s).map_err(|e| e.to_string())?;
            let xy = (start[0] + s * dir[0] / n, start[1] + s * dir[1] / n);
            rolled.push((xy, p.cell, p.face, p.point));
        }
        Ok(Fig3 { rolled, dir })
    }
}

fn face_name(f: usize) -> &'static str {
    ["x=0", "x=1", "y=0", "y=1", "z=0", "z=1"][f % 6]
}

impl Figure for Fig3 {
    fn name(&self) -> &str {
        "fig3_cube_surface"
    }
    fn size(&self) -> (u32, u32) {
        (1400, 620)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (left, right) = root.split_horizontally(820);
        let xmax = self
            .rolled
            .iter()
            .map(|r| r.0 .0)
            .fold(1.0, f64::max)
            .ceil();
        let ymax = self
            .rolled
            .iter()
            .map(|r| r.0 .1)
            .fold(1.0, f64::max)
            .ceil();
        let mut chart = ChartBuilder::on(&left)
            .caption(
                format!(
                    "unrolled: line of direction {} in the plane; cells by face on the ground",
                    fmt_dir(&self.dir)
                ),
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..xmax, 0.0..ymax.max(xmax * 0.55))?;
        chart
            .configure_mesh()
            .x_desc("plane x")
            .y_desc("plane y")
            .x_labels(xmax as usize + 1)
            .light_line_style(WHITE)
            .draw()?;
        let mut cells: Vec<([i64; 2], usize)> = Vec::new();
        for r in &self.rolled {
            if cells.last().map(|c| c.0) != Some(r.1) {
                cells.push((r.1, r.2));
            }
        }
        chart.draw_series(cells.iter().map(|(c, f)| {
            Rectangle::new(
                [
                    (c[0] as f64, c[1] as f64),
                    (c[0] as f64 + 1.0, c[1] as f64 + 1.0),
                ],
                PALETTE[*f].mix(0.3).filled(),
            )
        }))?;
        chart.draw_series(cells.iter().map(|(c, _)| {
            Rectangle::new(
                [
                    (c[0] as f64, c[1] as f64),
                    (c[0] as f64 + 1.0, c[1] as f64 + 1.0),
                ],
                BLACK.stroke_width(1),
            )
        }))?;
        chart.draw_series(cells.iter().map(|(c, f)| {
            Text::new(
                face_name(*f).to_string(),
                (c[0] as f64 + 0.08, c[1] as f64 + 0.9),
                ("sans-serif", 14).into_font().color(&BLACK),
            )
        }))?;
        chart.draw_series(LineSeries::new(
            self.rolled.iter().map(|r| r.0),
            BLACK.stroke_width(2),
        ))?;
        for (f, &c) in PALETTE.iter().enumerate().take(6) {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
                .label(format!("face {}", face_name(f)))
                .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], c.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()?;

        // 3D: the cube's edges and the curve, split where the face changes.
        let mut paths: Vec<Path3> = Vec::new();
        for e in cube_edges() {
            paths.push((e, GREY, None));
        }
        let mut seen = [false; 6];
        let mut cur: Vec<(f64, f64, f64)> = Vec::new();
        let mut face = self.rolled.first().map_or(0, |r| r.2);
        for r in &self.rolled {
            let p = (r.3[0], r.3[1], r.3[2]);
            if r.2 != face {
                cur.push(p);
                let label = (!seen[face]).then(|| format!("on face {}", face_name(face)));
                seen[face] = true;
                paths.push((std::mem::take(&mut cur), PALETTE[face], label));
                face = r.2;
            }
            cur.push(p);
        }
        let label = (!seen[face]).then(|| format!("on face {}", face_name(face)));
        paths.push((cur, PALETTE[face], label));
        let length = self.rolled.len().saturating_sub(1) as f64 * 0.005;
        space_panel(
            &right,
            &format!("the same curve on the cube [0,1]^3 (length {length:.0})"),
            [(0.0, 1.0), (0.0, 1.0), (0.0, 1.0)],
            &paths,
            (0.7, 0.45),
        )
    }
}

// ---------------------------------------------------------------- fig 4

/// Fig. 4: the annulus `1 <= r <= 2` (paper 5.2): the fair curve beside the
/// naive one (same direction and length), in the plane.
pub struct Fig4 {
    alpha: [f64; 2],
    length: f64,
    fair: Vec<(f64, f64)>,
    naive: Vec<(f64, f64)>,
    frac: (f64, f64),
}

impl Fig4 {
    /// Curves of Riemannian `length`; the inner-half fraction is measured on
    /// `frac_length`.
    pub fn new(length: f64, frac_length: f64) -> Result<Self, String> {
        let s = Annulus::default();
        let alpha = ANNULUS_ALPHA;
        let mut pts = Vec::new();
        let mut frac = Vec::new();
        for naive in [false, true] {
            let c = curve(&s, Some(alpha), naive)?;
            let xs = samples(&s, &c, length, 0.01, 0.0)?;
            pts.push(xs.iter().map(|(_, x)| (x[0], x[1])).collect::<Vec<_>>());
            let long = samples(&s, &c, frac_length, 0.02, 0.5)?;
            let inside = long.iter().filter(|(_, x)| x[0].hypot(x[1]) < 1.5).count();
            frac.push(inside as f64 / long.len().max(1) as f64);
        }
        let naive = pts.pop().unwrap_or_default();
        let fair = pts.pop().unwrap_or_default();
        Ok(Fig4 {
            alpha,
            length,
            fair,
            naive,
            frac: (frac[0], frac[1]),
        })
    }
}

impl Figure for Fig4 {
    fn name(&self) -> &str {
        "fig4_annulus"
    }
    fn size(&self) -> (u32, u32) {
        (1200, 640)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (title, body) = root.split_vertically(40);
        title.titled(
            &format!(
                "annulus 1 <= r <= 2, direction {} (radius, angle), length {}: area share of r < 1.5 is {:.4}",
                fmt_dir(&self.alpha),
                self.length,
                1.25 / 3.0
            ),
            ("sans-serif", 18),
        )?;
        let panels = body.split_evenly((1, 2));
        for (k, (pts, name, frac)) in [
            (&self.fair, "fair (solved)", self.frac.0),
            (&self.naive, "naive (not reparametrised)", self.frac.1),
        ]
        .into_iter()
        .enumerate()
        {
            let paths = vec![
                Path2::new(pts.clone(), PALETTE[k], 1),
                Path2::new(circle(1.0), BLACK, 2),
                Path2::new(circle(2.0), BLACK, 2),
                Path2::new(circle(1.5), GREY, 2).dashed().label("r = 1.5"),
            ];
            plane_panel(
                &panels[k],
                &format!("{name}: length fraction in r < 1.5 = {frac:.4}"),
                (-2.1, 2.1),
                (-2.1, 2.1),
                "x",
                "y",
                &paths,
                Some(SeriesLabelPosition::UpperRight),
            )?;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------- fig 5

/// Fig. 5: the torus `a = 2, b = 1` (paper 5.3): the fair curve in 3D and
/// the solved `g = h` (tube angle `u2 = h(w)`) with `h'`.
pub struct Fig5 {
    path: Vec<(f64, f64, f64)>,
    h: Vec<(f64, f64)>,
    hp: Vec<(f64, f64)>,
    q: f64,
    length: f64,
}

impl Fig5 {
    /// The fair curve of Riemannian `length`.
    pub fn new(length: f64) -> Result<Self, String> {
        let s = Torus::new(2.0, 1.0).map_err(|e| e.to_string())?;
        let c = curve(&s, None, false)?;
        let path = samples(&s, &c, length, 0.02, 0.0)?
            .iter()
            .map(|(_, x)| (x[0], x[1], x[2]))
            .collect();
        let r = c.reparam().ok_or("torus: no reparametrisation")?;
        let ws: Vec<f64> = (0..=400).map(|i| i as f64 / 400.0).collect();
        Ok(Fig5 {
            path,
            h: ws.iter().map(|&w| (w, r.h(w))).collect(),
            hp: ws.iter().map(|&w| (w, r.h_prime(w))).collect(),
            q: r.q(),
            length,
        })
    }
}

impl Figure for Fig5 {
    fn name(&self) -> &str {
        "fig5_torus"
    }
    fn size(&self) -> (u32, u32) {
        (1300, 600)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (left, right) = root.split_horizontally(700);
        space_panel(
            &left,
            &format!(
                "(a) fair curve on the torus a = 2, b = 1 (length {})",
                self.length
            ),
            [(-3.0, 3.0), (-3.0, 3.0), (-3.0, 3.0)],
            &[(self.path.clone(), PALETTE[0], None)],
            (0.6, 0.6),
        )?;
        let (top, bottom) = right.split_vertically(300);
        plane_panel(
            &top,
            &format!("(b) g = h: tube angle u2 = h(w), q = {:.6}", self.q),
            (0.0, 1.0),
            (0.0, 1.0),
            "w (reparametrised tube coordinate)",
            "u2 = h(w)",
            &[
                Path2::new(self.h.clone(), PALETTE[0], 2).label("h(w) (fair)"),
                Path2::new(vec![(0.0, 0.0), (1.0, 1.0)], GREY, 2)
                    .dashed()
                    .label("identity (naive)"),
            ],
            Some(SeriesLabelPosition::UpperLeft),
        )?;
        let dev: Vec<(f64, f64)> = self.h.iter().map(|&(w, h)| (w, h - w)).collect();
        let dp: Vec<(f64, f64)> = self.hp.iter().map(|&(w, d)| (w, d - 1.0)).collect();
        let lo = dev.iter().chain(&dp).map(|p| p.1).fold(0.0, f64::min) * 1.15;
        let hi = dev.iter().chain(&dp).map(|p| p.1).fold(0.0, f64::max) * 1.15;
        plane_panel(
            &bottom,
            "(c) departure from the naive identity",
            (0.0, 1.0),
            (lo, hi),
            "w",
            "difference",
            &[
                Path2::new(dev, PALETTE[0], 2).label("h(w) - w"),
                Path2::new(dp, PALETTE[1], 2).label("h'(w) - 1"),
                Path2::new(vec![(0.0, 0.0), (1.0, 0.0)], GREY, 1).dashed(),
            ],
            Some(SeriesLabelPosition::UpperLeft),
        )
    }
}

// ---------------------------------------------------------------- fig 6

/// Fig. 6: the sphere zone `0.2 pi <= theta <= 0.8 pi` (paper 5.4): the fair
/// curve in 3D and its three axis-plane projections.
pub struct Fig6 {
    alpha: [f64; 2],
    path: Vec<(f64, f64, f64)>,
    length: f64,
}

impl Fig6 {
    /// The fair curve of Riemannian `length`.
    pub fn new(length: f64) -> Result<Self, String> {
        let s = SphereZone::default();
        let alpha = SPHERE_ALPHA;
        let c = curve(&s, Some(alpha), false)?;
        let path = samples(&s, &c, length, 0.01, 0.0)?
            .iter()
            .map(|(_, x)| (x[0], x[1], x[2]))
            .collect();
        Ok(Fig6 {
            alpha,
            path,
            length,
        })
    }
}

impl Figure for Fig6 {
    fn name(&self) -> &str {
        "fig6_sphere_zone"
    }
    fn size(&self) -> (u32, u32) {
        (1100, 1000)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (title, body) = root.split_vertically(40);
        title.titled(
            &format!(
                "fair curve on the sphere zone 0.2 pi <= theta <= 0.8 pi, direction {} (azimuth, polar), length {}",
                fmt_dir(&self.alpha),
                self.length
            ),
            ("sans-serif", 18),
        )?;
        let panels = body.split_evenly((2, 2));
        space_panel(
            &panels[0],
            "(a) on the sphere (3D)",
            [(-1.0, 1.0), (-1.0, 1.0), (-1.0, 1.0)],
            &[(self.path.clone(), PALETTE[0], None)],
            (0.6, 0.35),
        )?;
        for (k, (i, j, xl, yl)) in [(0, 1, "x", "y"), (0, 2, "x", "z"), (1, 2, "y", "z")]
            .into_iter()
            .enumerate()
        {
            let pick = |p: &(f64, f64, f64)| {
                let v = [p.0, p.1, p.2];
                (v[i], v[j])
            };
            let pts: Vec<(f64, f64)> = self.path.iter().map(pick).collect();
            plane_panel(
                &panels[k + 1],
                &format!("({}) projection on the {xl}-{yl} plane", ["b", "c", "d"][k]),
                (-1.05, 1.05),
                (-1.05, 1.05),
                xl,
                yl,
                &[Path2::new(pts, PALETTE[k + 1], 1)],
                None,
            )?;
        }
        Ok(())
    }
}

/// The scatter of length fraction against area share, one panel per space.
pub struct FigScatter {
    data: Vec<SpaceScatter>,
    length: f64,
}

impl Figure for FigScatter {
    fn name(&self) -> &str {
        "fig_fraction_scatter"
    }
    fn size(&self) -> (u32, u32) {
        (1500, 1000)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (title, body) = root.split_vertically(40);
        title.titled(
            &format!(
                "length fraction of the curve in a region against the region's true area/volume share (length {}; bands along the reparametrised axis, and their halves)",
                self.length
            ),
            ("sans-serif", 17),
        )?;
        let panels = body.split_evenly((2, 3));
        for (s, area) in self.data.iter().zip(panels.iter()) {
            let all = s.share.iter().chain(&s.fair).chain(&s.naive);
            let hi = all.fold(0.0f64, |m, v| m.max(*v)) * 1.1;
            let mut chart = ChartBuilder::on(area)
                .caption(&s.name, ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..hi, 0.0..hi)?;
            chart
                .configure_mesh()
                .x_desc("true area share")
                .y_desc("length fraction")
                .light_line_style(WHITE)
                .draw()?;
            chart
                .draw_series(DashedLineSeries::new(
                    [(0.0, 0.0), (hi, hi)],
                    6,
                    4,
                    GREY.stroke_width(1),
                ))?
                .label("fraction = share")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY));
            let fair = PALETTE[0];
            chart
                .draw_series(
                    s.share
                        .iter()
                        .zip(&s.fair)
                        .map(|(&x, &y)| Circle::new((x, y), 5, fair.filled())),
                )?
                .label(format!("fair: worst err {:.1e}", s.worst_fair()))
                .legend(move |(x, y)| Circle::new((x + 10, y), 5, fair.filled()));
            if !s.naive.is_empty() {
                let naive = PALETTE[1];
                chart
                    .draw_series(
                        s.share
                            .iter()
                            .zip(&s.naive)
                            .map(|(&x, &y)| Cross::new((x, y), 6, naive.stroke_width(2))),
                    )?
                    .label(format!("naive: worst err {:.1e}", s.worst_naive()))
                    .legend(move |(x, y)| Cross::new((x + 10, y), 6, naive.stroke_width(2)));
            } else {
                chart
                    .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
                    .label("(rolling: no naive curve)")
                    .legend(|(x, y)| Circle::new((x + 10, y), 0, WHITE));
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.9))
                .border_style(BLACK)
                .position(SeriesLabelPosition::UpperLeft)
                .draw()?;
        }
        Ok(())
    }
}

/// Render figs. 3-6 and the scatter of `scatter` (from [`scatter_data`],
/// computed once by the caller) into `dir`; the PNG paths in order (fig3,
/// fig4, fig5, fig6, scatter).
pub fn render_all(
    dir: &Path,
    quick: bool,
    scatter: Vec<SpaceScatter>,
) -> Vec<Result<PathBuf, String>> {
    let q = |full: f64, short: f64| if quick { short } else { full };
    vec![
        Fig3::new(q(16.0, 16.0)).and_then(|f| render(&f, dir)),
        Fig4::new(q(260.0, 260.0), q(2000.0, 500.0)).and_then(|f| render(&f, dir)),
        Fig5::new(q(200.0, 150.0)).and_then(|f| render(&f, dir)),
        Fig6::new(q(100.0, 100.0)).and_then(|f| render(&f, dir)),
        render(
            &FigScatter {
                data: scatter,
                length: q(3000.0, 600.0),
            },
            dir,
        ),
    ]
}

/// `cargo xtask figures-spaces [--quick] [--out DIR]`: render these figures
/// alone (default `target/verify/figures`) and print the worst errors.
pub fn main(args: &[String]) -> i32 {
    let quick = args.iter().any(|a| a == "--quick");
    let dir = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map_or_else(|| PathBuf::from("target/verify/figures"), PathBuf::from);
    let t0 = std::time::Instant::now();
    let data = match scatter_data(quick) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: scatter data failed: {e}");
            return 1;
        }
    };
    for sp in &data {
        println!(
            "{}: worst fair {:.2e}, naive {:.2e}",
            sp.name,
            sp.worst_fair(),
            sp.worst_naive()
        );
    }
    let mut code = 0;
    for r in render_all(&dir, quick, data) {
        match r {
            Ok(p) => println!("{}", p.display()),
            Err(e) => {
                eprintln!("error: {e}");
                code = 1;
            }
        }
    }
    println!("figures: {:.2} s", t0.elapsed().as_secs_f64());
    code
}
