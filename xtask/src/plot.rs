//! Figures: each is drawn once by generic code and written as PNG and SVG.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// Result of drawing on a backend.
pub type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// A figure that can be drawn on any plotters backend.
pub trait Figure {
    /// File stem (`fig1_classes`).
    fn name(&self) -> &str;
    /// Pixel size.
    fn size(&self) -> (u32, u32) {
        (1200, 420)
    }
    /// Draw on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Write `fig` as `dir/NAME.png` and `dir/NAME.svg`; returns the PNG path.
pub fn render<F: Figure>(fig: &F, dir: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let png = dir.join(format!("{}.png", fig.name()));
    let svg = dir.join(format!("{}.svg", fig.name()));
    {
        let root = BitMapBackend::new(&png, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        fig.draw(&root)
            .map_err(|e| format!("{}: {e}", fig.name()))?;
        root.present().map_err(|e| e.to_string())?;
    }
    {
        let root = SVGBackend::new(&svg, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        fig.draw(&root)
            .map_err(|e| format!("{}: {e}", fig.name()))?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(png)
}

/// Colours used across figures.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(120, 120, 120),
];

/// A planar chart with `f64` axes.
pub type PlaneChart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A 2D chart over `xr x yr` with caption, labelled axes and a light mesh
/// (the frame every planar panel shares).
#[allow(clippy::too_many_arguments)]
pub fn plane_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    font_size: u32,
    xr: (f64, f64),
    yr: (f64, f64),
    xlabel: &str,
    ylabel: &str,
) -> Result<PlaneChart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", font_size))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .light_line_style(WHITE)
        .draw()?;
    Ok(chart)
}

/// Draw 2D line pieces in the unit square (or the given ranges) with a caption.
#[allow(clippy::too_many_arguments)]
pub fn pieces_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    xr: (f64, f64),
    yr: (f64, f64),
    xlabel: &str,
    ylabel: &str,
    pieces: &[[(f64, f64); 2]],
    color: RGBColor,
) -> DrawResult<DB> {
    let mut chart = plane_chart(area, caption, 20, xr, yr, xlabel, ylabel)?;
    chart.draw_series(
        pieces
            .iter()
            .map(|p| PathElement::new(vec![p[0], p[1]], color.stroke_width(1))),
    )?;
    Ok(())
}

/// One series of a log-log chart: name, points, dashed (a reference line).
pub type Series = (String, Vec<(f64, f64)>, bool);

/// A log-log chart of several series (points joined by lines), with legend.
#[allow(clippy::too_many_arguments)]
pub fn loglog_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
) -> DrawResult<DB> {
    let all: Vec<(f64, f64)> = series.iter().flat_map(|s| s.1.iter().copied()).collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in &all {
        if x > 0.0 && y > 0.0 {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (x0 / 1.5..x1 * 1.5).log_scale(),
            (y0 / 2.0..y1 * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .draw()?;
    for (k, (name, pts, dashed)) in series.iter().enumerate() {
        let c = PALETTE[k % PALETTE.len()];
        let pts: Vec<(f64, f64)> = pts
            .iter()
            .copied()
            .filter(|p| p.0 > 0.0 && p.1 > 0.0)
            .collect();
        if *dashed {
            chart
                .draw_series(DashedLineSeries::new(pts.clone(), 6, 4, c.stroke_width(2)))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        } else {
            chart
                .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}

/// A chart of several series on linear axes over `x` and `y` (points
/// joined by lines, dashed ones as references), with legend at `legend`.
pub fn lines_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    labels: [&str; 3],
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    series: &[Series],
    legend: SeriesLabelPosition,
) -> DrawResult<DB> {
    let [caption, xlabel, ylabel] = labels;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .draw()?;
    for (k, (name, pts, dashed)) in series.iter().enumerate() {
        let c = PALETTE[k % PALETTE.len()];
        let style = c.stroke_width(2);
        let legend = move |(x, y): (i32, i32)| PathElement::new(vec![(x, y), (x + 20, y)], style);
        if *dashed {
            chart
                .draw_series(DashedLineSeries::new(pts.clone(), 6, 4, style))?
                .label(name.as_str())
                .legend(legend);
        } else {
            chart
                .draw_series(LineSeries::new(pts.clone(), style))?
                .label(name.as_str())
                .legend(legend);
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(legend)
        .draw()?;
    Ok(())
}

/// Grey for reference lines.
pub const GREY: RGBColor = RGBColor(120, 120, 120);

/// One polyline of a 2D panel.
pub struct Path2 {
    pub pts: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub width: u32,
    pub dashed: bool,
    pub label: Option<String>,
}

impl Path2 {
    pub fn new(pts: Vec<(f64, f64)>, color: RGBColor, width: u32) -> Self {
        Path2 {
            pts,
            color,
            width,
            dashed: false,
            label: None,
        }
    }
    pub fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }
    pub fn label(mut self, l: impl Into<String>) -> Self {
        self.label = Some(l.into());
        self
    }
}

/// A 2D chart of polylines with an optional legend.
#[allow(clippy::too_many_arguments)]
pub fn plane_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    xr: (f64, f64),
    yr: (f64, f64),
    xlabel: &str,
    ylabel: &str,
    paths: &[Path2],
    legend: Option<SeriesLabelPosition>,
) -> DrawResult<DB> {
    let mut chart = plane_chart(area, caption, 18, xr, yr, xlabel, ylabel)?;
    for p in paths {
        let st = p.color.stroke_width(p.width);
        let c = p.color;
        let w = p.width;
        let ann = if p.dashed {
            chart.draw_series(DashedLineSeries::new(p.pts.iter().copied(), 6, 4, st))?
        } else {
            chart.draw_series(LineSeries::new(p.pts.iter().copied(), st))?
        };
        if let Some(l) = &p.label {
            ann.label(l.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(w.max(2)))
            });
        }
    }
    if let Some(pos) = legend {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(pos)
            .draw()?;
    }
    Ok(())
}

/// The occupied cells of a floor map as rectangles in map coordinates
/// (each row's runs merged), the frame of every floor panel.
pub fn occupied_rects(map: &ldcurves::floor::FloorMap) -> Vec<[(f64, f64); 2]> {
    let (nx, ny) = map.size();
    let mut out = Vec::new();
    for j in 0..ny {
        let mut i = 0;
        while i < nx {
            if map.is_free(i, j) {
                i += 1;
                continue;
            }
            let start = i;
            while i < nx && !map.is_free(i, j) {
                i += 1;
            }
            let a = map.grid_point(start as f64, j as f64);
            let b = map.grid_point(i as f64, j as f64 + 1.0);
            out.push([(a[0], a[1]), (b[0], b[1])]);
        }
    }
    out
}

/// A floor map (occupied cells grey, the map's edge a wall) with paths on
/// it, in map coordinates, both axes at the same scale.
pub fn floor_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    map: &ldcurves::floor::FloorMap,
    paths: &[Path2],
) -> DrawResult<DB> {
    let (lo, hi) = map.bbox();
    // margins that give both axes the same scale (the caption takes about
    // 30 pixels)
    let (w, h) = area.dim_in_pixel();
    let (aw, ah) = (f64::from(w) - 20.0, f64::from(h) - 50.0);
    let scale = (aw / (hi[0] - lo[0])).min(ah / (hi[1] - lo[1])).max(0.0);
    let mx = 10 + ((aw - scale * (hi[0] - lo[0])) / 2.0).max(0.0) as u32;
    let my = 10 + ((ah - scale * (hi[1] - lo[1])) / 2.0).max(0.0) as u32;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 18))
        .margin_left(mx)
        .margin_right(mx)
        .margin_top(my)
        .margin_bottom(my)
        .build_cartesian_2d(lo[0]..hi[0], lo[1]..hi[1])?;
    let wall = RGBColor(90, 90, 90);
    chart.draw_series(
        occupied_rects(map)
            .into_iter()
            .map(|r| Rectangle::new(r, wall.filled())),
    )?;
    for p in paths {
        chart.draw_series(LineSeries::new(
            p.pts.iter().copied(),
            p.color.stroke_width(p.width),
        ))?;
    }
    chart.draw_series(std::iter::once(Rectangle::new(
        [(lo[0], lo[1]), (hi[0], hi[1])],
        wall.stroke_width(2),
    )))?;
    Ok(())
}

/// One polyline of a 3D panel.
pub type Path3 = (Vec<(f64, f64, f64)>, RGBColor, Option<String>);

/// A 3D chart of coloured polylines (labelled ones go in the legend).
/// Points and ranges are `(x, y, z)` with `z` drawn upwards (plotters draws
/// its second coordinate upwards, so the last two are swapped here).
pub fn space_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    ranges: [(f64, f64); 3],
    paths: &[Path3],
    view: (f64, f64),
) -> DrawResult<DB> {
    let [(x0, x1), (y0, y1), (z0, z1)] = ranges;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .margin_top(25)
        .build_cartesian_3d(x0..x1, z0..z1, y0..y1)?;
    chart.with_projection(|mut p| {
        p.yaw = view.0;
        p.pitch = view.1;
        p.scale = 0.75;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .light_grid_style(BLACK.mix(0.08))
        .max_light_lines(3)
        .draw()?;
    let font = ("sans-serif", 18).into_font().color(&BLACK);
    chart.draw_series([
        Text::new("x", (x1 + 0.15 * (x1 - x0), z0, y0), font.clone()),
        Text::new("y", (x0, z0, y1 + 0.15 * (y1 - y0)), font.clone()),
        Text::new("z", (x0, z1 + 0.08 * (z1 - z0), y0), font),
    ])?;
    let mut any_label = false;
    for (pts, color, label) in paths {
        let c = *color;
        let ann = chart.draw_series(LineSeries::new(
            pts.iter().map(|p| (p.0, p.2, p.1)),
            c.mix(0.85).stroke_width(2),
        ))?;
        if let Some(l) = label {
            any_label = true;
            ann.label(l.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3))
            });
        }
    }
    if any_label {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
    }
    Ok(())
}

/// The twelve edges of the unit cube.
pub fn cube_edges() -> Vec<Vec<(f64, f64, f64)>> {
    let mut v = Vec::new();
    for a in [0.0, 1.0] {
        for b in [0.0, 1.0] {
            v.push(vec![(0.0, a, b), (1.0, a, b)]);
            v.push(vec![(a, 0.0, b), (a, 1.0, b)]);
            v.push(vec![(a, b, 0.0), (a, b, 1.0)]);
        }
    }
    v
}

/// A circle of radius `r` as a closed polyline.
pub fn circle(r: f64) -> Vec<(f64, f64)> {
    (0..=200)
        .map(|k| {
            let t = 2.0 * PI * k as f64 / 200.0;
            (r * t.cos(), r * t.sin())
        })
        .collect()
}
