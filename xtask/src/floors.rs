//! Floor plans (docs/MATH.md section 9): on the three plans of `docs/maps`
//! the golden billiard stays in free space and reflects by the law, its
//! per-cell length shares converge (the worst relative error, measured at
//! growing lengths and checked against plain clipping), its exact star and
//! extreme discrepancy relative to the domain fall with the length, and
//! the boustrophedon covers every free point within its sensor radius
//! (an independent raster). The figures show both paths on each plan and
//! the convergence.
//!
//! `cargo xtask floors [--quick] [--out DIR]` runs this section alone.

use crate::discrepancy::loglog_slope;
use crate::plot::{floor_panel, loglog_panel, render, DrawResult, Figure, Path2, Series, PALETTE};
use crate::report::Report;
use ldc_tests::floor::{clipped_cell_lengths, points_outside, uncovered};
use ldcurves::floor::{
    boustrophedon, cell_shares, domain_discrepancy, Billiard, BilliardOptions, CurveMeasure,
    DiscrepancyOptions, FloorMap, PlanOptions,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// The shipped plans.
pub const MAPS: [&str; 3] = ["l-room", "pillars", "office"];
/// Sensor radius of the boustrophedon (cell units = map units here).
pub const RADIUS: f64 = 1.0;
/// Length of the billiard drawn in the figure.
const FIG_LENGTH: f64 = 1500.0;
/// Where the claims cite their mathematics.
const SOURCE: &str = "docs/MATH.md section 9";

/// What one plan gave: the paths for the figure and the measured series.
pub struct PlanRun {
    /// The plan's file stem.
    pub name: String,
    /// The map.
    pub map: FloorMap,
    /// The billiard of length [`FIG_LENGTH`] (vertices).
    pub billiard: Vec<[f64; 2]>,
    /// The boustrophedon for [`RADIUS`] (vertices).
    pub plan: Vec<[f64; 2]>,
    /// `(L, worst relative cell-share error)`.
    pub shares: Vec<(f64, f64)>,
    /// `(L, exact star discrepancy relative to the domain)`.
    pub star: Vec<(f64, f64)>,
}

/// The lengths measured, short or full.
struct Lengths {
    shares: Vec<f64>,
    star: Vec<f64>,
    extreme: Vec<f64>,
    free: f64,
}

impl Lengths {
    fn new(quick: bool) -> Self {
        let mut shares = vec![1e3, 3e3, 1e4];
        if !quick {
            shares.extend([3e4, 1e5, 3e5]);
        }
        Lengths {
            shares,
            star: if quick {
                vec![1e2, 1e3, 1e4]
            } else {
                vec![1e2, 3e2, 1e3, 3e3, 1e4, 3e4]
            },
            extreme: if quick {
                vec![1e3, 1e4]
            } else {
                vec![1e3, 1e4, 3e4]
            },
            free: if quick { 1e4 } else { 1e5 },
        }
    }
}

pub fn load(name: &str) -> Result<FloorMap, String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../docs/maps")
        .join(format!("{name}.txt"));
    FloorMap::load(&path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The golden billiard from the library's default start, its vertices.
pub fn billiard(map: &FloorMap, length: f64) -> Result<Vec<[f64; 2]>, String> {
    let b = Billiard::new(map, &BilliardOptions::default()).map_err(|e| e.to_string())?;
    Ok(b.polyline(length)
        .map_err(|e| e.to_string())?
        .map(|v| v.x)
        .collect())
}

/// The largest deviation of `|dx|/len` and `|dy|/len` from the start's.
fn speed_drift(map: &FloorMap, v: &[[f64; 2]]) -> Result<f64, String> {
    let b = Billiard::new(map, &BilliardOptions::default()).map_err(|e| e.to_string())?;
    let u = b.direction();
    let mut worst: f64 = 0.0;
    for w in v.windows(2) {
        let d = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
        let l = d[0].hypot(d[1]);
        if l > 1e-9 {
            for k in 0..2 {
                worst = worst.max((d[k].abs() / l - u[k].abs()).abs());
            }
        }
    }
    Ok(worst)
}

fn fmt_series(s: &[(f64, f64)]) -> String {
    s.iter()
        .map(|(l, v)| format!("{l:.0e}: {v:.3}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The billiard stays in free space with constant speed components.
fn claim_free(r: &mut Report, name: &str, map: &FloorMap, length: f64) -> Result<(), String> {
    let v = billiard(map, length)?;
    let outside = points_outside(map, &v, map.cell() / 16.0);
    let drift = speed_drift(map, &v)?;
    r.claim(
        &format!("{name}: the golden billiard of length {length:.0e} ({} reflections) stays in free space (sampled every 1/16 cell) and keeps |v_x|, |v_y| (the reflection law)", v.len() - 2),
        SOURCE,
        format!("{} points outside; speed components drift {drift:.1e}", outside.len()),
        "0 outside; drift < 1e-9".into(),
        outside.is_empty() && drift < 1e-9,
    );
    Ok(())
}

/// Worst relative share error at each length; the last also by clipping.
fn claim_shares(
    r: &mut Report,
    name: &str,
    map: &FloorMap,
    lengths: &[f64],
) -> Result<Vec<(f64, f64)>, String> {
    let mut out = Vec::new();
    let mut clip_diff: f64 = 0.0;
    for (k, &l) in lengths.iter().enumerate() {
        let v = billiard(map, l)?;
        let s = cell_shares(map, &v).map_err(|e| e.to_string())?;
        out.push((l, s.worst_relative_error()));
        if k + 1 == lengths.len() {
            let clip = clipped_cell_lengths(map, &v);
            let nx = map.size().0;
            for c in &s.cells {
                clip_diff = clip_diff.max((c.length - clip[c.row * nx + c.column]).abs());
            }
        }
    }
    let (first, last) = (out[0], out[out.len() - 1]);
    let slope = loglog_slope(&out);
    r.claim(
        &format!("{name}: per-cell length shares converge: worst |share * N - 1| over the {} free cells falls from L = {:.0e} to {:.0e} (log-log fit L^k); exact shares equal plain clipping", map.free_cells(), first.0, last.0),
        SOURCE,
        format!("{}; k = {slope:.2}; clipping differs by {clip_diff:.1e}", fmt_series(&out)),
        "last < first; k < -0.3; clipping within 1e-9".into(),
        last.1 < first.1 && slope < -0.3 && clip_diff < 1e-9,
    );
    Ok(out)
}

/// Exact star (and extreme) discrepancy relative to the domain.
fn claim_discrepancy(
    r: &mut Report,
    name: &str,
    map: &FloorMap,
    lengths: &Lengths,
) -> Result<Vec<(f64, f64)>, String> {
    let o = DiscrepancyOptions::default();
    let mut exact = true;
    let mut measure = |l: f64, m: CurveMeasure| -> Result<f64, String> {
        crate::report::progress(&format!("{name}: {m:?} discrepancy at L = {l}"));
        let v = billiard(map, l)?;
        let d = domain_discrepancy(map, &v, m, &o).map_err(|e| e.to_string())?;
        exact &= d.bounds.exact;
        Ok(d.bounds.upper)
    };
    let mut star = Vec::new();
    for &l in &lengths.star {
        star.push((l, measure(l, CurveMeasure::Star)?));
    }
    let mut extreme = Vec::new();
    for &l in &lengths.extreme {
        extreme.push((l, measure(l, CurveMeasure::Extreme)?));
    }
    // extreme boxes include the anchored ones: extreme >= star at equal L
    let consistent = extreme.iter().all(|&(l, e)| {
        star.iter()
            .find(|s| s.0.to_bits() == l.to_bits())
            .is_none_or(|&(_, s)| e >= s - 1e-12)
    });
    // from L = 1e3 on (the shorter paths are for the figure)
    let falls = |s: &[(f64, f64)]| {
        let s: Vec<_> = s.iter().filter(|p| p.0 >= 1e3).collect();
        s.len() < 2 || s[s.len() - 1].1 < s[0].1
    };
    r.claim(
        &format!("{name}: exact discrepancy of the billiard relative to the free area (sup over boxes of |l(C ∩ B)/L - |Omega ∩ B|/|Omega||) is lower at the longest L than at L = 1e3 (first against last only: the series need not fall monotonically{}); extreme >= star", if monotone(&star) { ", and here it does" } else { ", and here it does not" }),
        SOURCE,
        format!("star {}; extreme {}", fmt_series(&star), fmt_series(&extreme)),
        "exact; last < first; extreme >= star".into(),
        exact && falls(&star) && falls(&extreme) && consistent,
    );
    Ok(star)
}

/// Whether a series falls at every step.
fn monotone(s: &[(f64, f64)]) -> bool {
    s.windows(2).all(|w| w[1].1 < w[0].1)
}

/// The boustrophedon covers every free point within the radius.
fn claim_plan(r: &mut Report, name: &str, map: &FloorMap) -> Result<Vec<[f64; 2]>, String> {
    let o = PlanOptions {
        radius: RADIUS,
        ..PlanOptions::default()
    };
    let p = boustrophedon(map, &o).map_err(|e| e.to_string())?;
    let gaps = uncovered(map, &p.vertices, RADIUS, 4);
    let outside = points_outside(map, &p.vertices, map.cell() / 64.0);
    let least = map.area() / (2.0 * RADIUS);
    r.claim(
        &format!("{name}: the boustrophedon (R = {RADIUS}, {} rectangles) covers free space: every point of a raster 1/4 cell apart within R of the path, the path in free space", p.cells.len()),
        "docs/MATH.md sections 8-9",
        format!(
            "{} raster points uncovered, {} path points outside; length {:.1} (joins {:.1}) = {:.2} |Omega|/2R",
            gaps.len(),
            outside.len(),
            p.length,
            p.join_length,
            p.length / least
        ),
        "0 uncovered, 0 outside".into(),
        gaps.is_empty() && outside.is_empty(),
    );
    Ok(p.vertices)
}

/// Run the section on every plan; the data feed the figures.
pub fn run(r: &mut Report, quick: bool, progress: &dyn Fn(&str)) -> Result<Vec<PlanRun>, String> {
    r.section_beyond("Floor plans: billiards, cell shares, discrepancy relative to the domain, boustrophedon (docs/MATH.md section 9)");
    let lengths = Lengths::new(quick);
    let mut runs = Vec::new();
    for name in MAPS {
        progress(&format!("floor plan {name}"));
        let map = load(name)?;
        claim_free(r, name, &map, lengths.free)?;
        let shares = claim_shares(r, name, &map, &lengths.shares)?;
        let star = claim_discrepancy(r, name, &map, &lengths)?;
        let plan = claim_plan(r, name, &map)?;
        runs.push(PlanRun {
            name: name.to_string(),
            billiard: billiard(&map, FIG_LENGTH)?,
            map,
            plan,
            shares,
            star,
        });
    }
    Ok(runs)
}

/// Both paths on every plan: the billiard above, the boustrophedon below.
pub struct FigPlans<'a>(pub &'a [PlanRun]);

impl Figure for FigPlans<'_> {
    fn name(&self) -> &str {
        "fig_floor_plans"
    }
    fn size(&self) -> (u32, u32) {
        (1500, 820)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let panels = root.split_evenly((2, self.0.len()));
        let n = self.0.len();
        for (k, run) in self.0.iter().enumerate() {
            let pts = |v: &[[f64; 2]]| v.iter().map(|p| (p[0], p[1])).collect();
            let caption = format!("{}: golden billiard, L = {FIG_LENGTH}", run.name);
            let path = Path2::new(pts(&run.billiard), PALETTE[0], 1);
            floor_panel(&panels[k], &caption, &run.map, &[path])?;
            let len: f64 = run
                .plan
                .windows(2)
                .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
                .sum();
            let caption = format!("{}: boustrophedon, R = {RADIUS}, L = {len:.0}", run.name);
            let path = Path2::new(pts(&run.plan), PALETTE[1], 1);
            floor_panel(&panels[n + k], &caption, &run.map, &[path])?;
        }
        Ok(())
    }
}

/// Convergence: worst cell-share error and star discrepancy against L.
pub struct FigConvergence<'a>(pub &'a [PlanRun]);

impl Figure for FigConvergence<'_> {
    fn name(&self) -> &str {
        "fig_floor_convergence"
    }
    fn size(&self) -> (u32, u32) {
        (1200, 500)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let panels = root.split_evenly((1, 2));
        let mut s: Vec<Series> = self
            .0
            .iter()
            .map(|r| {
                let k = loglog_slope(&r.shares);
                (
                    format!("{} (fit L^{k:.2})", r.name),
                    r.shares.clone(),
                    false,
                )
            })
            .collect();
        if let Some(first) = self.0.first().and_then(|r| r.shares.first()) {
            let refl = self.0[0]
                .shares
                .iter()
                .map(|&(l, _)| (l, first.1 * (l / first.0).powf(-0.45)))
                .collect();
            s.push(("L^-0.45 (reference)".into(), refl, true));
        }
        loglog_panel(
            &panels[0],
            "worst relative cell-share error vs length",
            "length L",
            "max |share N - 1|",
            &s,
        )?;
        let s: Vec<Series> = self
            .0
            .iter()
            .map(|r| (r.name.clone(), r.star.clone(), false))
            .collect();
        loglog_panel(
            &panels[1],
            "exact star discrepancy relative to the free area",
            "length L",
            "D*_Omega",
            &s,
        )
    }
}

/// Render both figures into `dir`, with their captions.
pub fn render_all(dir: &Path, runs: &[PlanRun]) -> Vec<(Result<PathBuf, String>, &'static str)> {
    vec![
        (
            render(&FigPlans(runs), dir),
            "Floor plans (docs/maps): the golden billiard (length 1500) and the boustrophedon (sensor radius 1) in the L-shaped room, the hall with pillars and the office",
        ),
        (
            render(&FigConvergence(runs), dir),
            "Floor plans: worst relative cell-share error (L^-0.45 reference) and exact star discrepancy relative to the free area, against the billiard's length",
        ),
    ]
}

/// `cargo xtask floors [--quick] [--out DIR]`: this section alone, with its
/// report and figures (default `target/verify-floors`).
pub fn main(args: &[String]) -> i32 {
    let quick = args.iter().any(|a| a == "--quick");
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map_or_else(|| PathBuf::from("target/verify-floors"), PathBuf::from);
    let mut r = Report::default();
    let runs = match run(&mut r, quick, &|m| eprintln!("   {m}")) {
        Ok(runs) => runs,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    if let Err(e) = r.add_figures(render_all(&out.join("figures"), &runs)) {
        eprintln!("error: figure failed: {e}");
        return 1;
    }
    if let Err(e) = r.write(&out, "ldcurves: floor plans", &[]) {
        eprintln!("error: cannot write the report to {}: {e}", out.display());
        return 1;
    }
    eprintln!(
        "{} of {} claims pass; report: {}",
        r.claims.len() - r.failures(),
        r.claims.len(),
        out.join("report.md").display()
    );
    i32::from(r.failures() > 0)
}
