//! Coverage benchmark (docs/MATH.md section 8, docs/coverage.md): the
//! golden class C billiard against the patterns robots use (lawnmower,
//! spiral, Hilbert, random walk, SMC) in the unit square, beside Koopman's
//! exhaustive and random search; two scenarios where the answer differs,
//! an **unknown sensor radius** and an **interrupted mission**; and the
//! billiard against the boustrophedon on the three plans of `docs/maps`.
//!
//! `cargo xtask coverage [--quick] [--out DIR]` runs this section alone.

use crate::discrepancy::loglog_slope;
use crate::report::Report;
use ldcurves::coverage::{
    baseline, coverage, koopman, BaselineOptions, CoverageOptions, CoverageReport, Domain, Path,
    Pattern,
};
use ldcurves::cube::{CubeCurve, Direction};
use ldcurves::discrepancy::{ergodic_polyline, ErgodicParams, Polyline};
use ldcurves::Par;
use std::fmt::Write as _;

const SOURCE: &str = "docs/MATH.md section 8";
/// The normalised lengths of the tables.
pub const TAUS: [f64; 4] = [0.5, 1.0, 2.0, 3.0];
/// Radii of the unknown-radius scenario, as multiples of the planned one.
pub const RADIUS_FACTORS: [f64; 4] = [0.2, 0.5, 1.0, 2.0];

/// The settings of a run, full or quick.
#[derive(Clone, Copy)]
pub struct Settings {
    /// Sensor radius the patterns are planned for.
    pub r: f64,
    /// Pixel side as a fraction of the radius measured (`None`: the
    /// library's automatic choice, accurate to 1e-3).
    pub pixel: Option<f64>,
    /// Stops of the interrupted mission.
    pub stops: usize,
    /// Points of the coverage figure.
    pub fig_points: usize,
}

impl Settings {
    /// `r = 0.01` with the library's accuracy, or `r = 0.05` on coarse pixels.
    pub fn new(quick: bool) -> Self {
        if quick {
            Settings {
                r: 0.05,
                pixel: Some(0.125),
                stops: 10,
                fig_points: 15,
            }
        } else {
            Settings {
                r: 0.01,
                pixel: None,
                stops: 20,
                fig_points: 30,
            }
        }
    }

    /// The longest length measured, `tau = 3` at `r`.
    pub fn l_max(&self, area: f64) -> f64 {
        3.0 * area / (2.0 * self.r)
    }
}

/// A pattern of the comparison.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Who {
    /// The golden class C billiard (`ldc curve`'s default).
    Curve,
    /// A baseline of `ldc-coverage`.
    Base(Pattern),
}

impl Who {
    /// Every pattern, the curve first.
    pub const ALL: [Who; 6] = [
        Who::Curve,
        Who::Base(Pattern::Boustrophedon),
        Who::Base(Pattern::Spiral),
        Who::Base(Pattern::Hilbert),
        Who::Base(Pattern::RandomWalk),
        Who::Base(Pattern::Smc),
    ];

    /// Name in tables and legends.
    pub fn name(self) -> &'static str {
        match self {
            Who::Curve => "golden billiard (class C)",
            Who::Base(Pattern::Boustrophedon) => "lawnmower",
            Who::Base(p) => p.name(),
        }
    }
}

/// The class C golden curve of the unit square up to `length`, its exact
/// polyline (reflections are vertices).
pub fn golden_curve(length: f64) -> Result<Path, String> {
    let c = CubeCurve::<2>::class_c(Direction::golden()).map_err(|e| e.to_string())?;
    let (mut s, mut pts) = (vec![], vec![]);
    for g in c.polyline(length).map_err(|e| e.to_string())? {
        if s.is_empty() {
            s.push(g.s0);
            pts.push([g.a[0], g.a[1]]);
        }
        s.push(g.s1);
        pts.push([g.b[0], g.b[1]]);
    }
    Path::from_rows(&s, &pts).map_err(|e| e.to_string())
}

/// The path of `who` planned for radius `r`, of length `length` (the
/// planned patterns stop at their natural end if it comes first).
pub fn path_of(who: Who, r: f64, length: f64) -> Result<Path, String> {
    match who {
        Who::Curve => golden_curve(length),
        Who::Base(p) => {
            let o = BaselineOptions {
                radius: r,
                length,
                seed: 1,
                ..BaselineOptions::default()
            };
            baseline(p, &o, &Domain::UnitSquare).map_err(|e| format!("{}: {e}", p.name()))
        }
    }
}

/// Coverage of `path` with radius `r` in `domain` at the normalised
/// lengths `taus` (those beyond the path's end take its final fraction:
/// the robot has stopped). Returns `(tau, P)` and the report of the whole
/// path.
pub fn measure(
    path: &Path,
    domain: &Domain,
    r: f64,
    taus: &[f64],
    s: &Settings,
) -> Result<(Vec<(f64, f64)>, CoverageReport), String> {
    let tau_end = 2.0 * r * path.length() / domain.area();
    let inside: Vec<f64> = taus.iter().copied().filter(|&t| t <= tau_end).collect();
    let o = CoverageOptions {
        radius: r,
        taus: inside,
        pixel: s.pixel.map(|f| f * r),
        par: Par::Auto,
        ..CoverageOptions::default()
    };
    let rep = coverage(path, domain, &o).map_err(|e| e.to_string())?;
    let end = 1.0 - rep.uncovered;
    let mut it = rep.coverage.iter();
    let pts = taus
        .iter()
        .map(|&t| {
            if t <= tau_end {
                (t, it.next().map_or(end, |c| c.fraction))
            } else {
                (t, end)
            }
        })
        .collect();
    Ok((pts, rep))
}

/// `Phi^2` with 10 modes per axis (docs/MATH.md section 2.3) of the unit-square
/// path up to arc length `l` (its whole length if shorter).
pub fn ergodic_at(path: &Path, l: f64) -> Result<f64, String> {
    let (s, p) = (path.s(), path.points());
    let mut poly = Polyline::new(2).map_err(|e| e.to_string())?;
    let mut arc = 0.0;
    for k in 1..p.len() {
        if s[k] <= s[k - 1] {
            continue; // a jump
        }
        let (a, b) = (p[k - 1], p[k]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        if len <= 0.0 {
            continue;
        }
        let t = ((l - arc) / len).min(1.0);
        let end = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        poly.push(&a, &end, k - 1).map_err(|e| e.to_string())?;
        arc += len;
        if arc >= l {
            break;
        }
    }
    ergodic_polyline(&poly, ErgodicParams { modes: 10 }, Par::Auto).map_err(|e| e.to_string())
}

/// One pattern in the unit square: the table row and the figure data.
pub struct Run {
    /// The pattern.
    pub who: Who,
    /// Its path (planned for `r`, at most `l_max` long).
    pub path: Path,
    /// `P` at [`TAUS`].
    pub p: Vec<f64>,
    /// `(tau, P)` for the figure.
    pub curve: Vec<(f64, f64)>,
    /// `P` at the stops of the interrupted mission.
    pub stops: Vec<(f64, f64)>,
    /// The report of the whole path.
    pub rep: CoverageReport,
    /// `Phi^2` at `tau = 0.5` and 2 (or the path's end, the flag set).
    pub ergodic: [(f64, bool); 2],
}

/// Everything measured in the unit square.
pub struct Square {
    /// The settings.
    pub s: Settings,
    /// One run per pattern, in [`Who::ALL`] order.
    pub runs: Vec<Run>,
    /// The lawnmower's cover length (the interrupted mission's horizon).
    pub t_lawn: f64,
    /// The unknown-radius scenario: per pattern, per radius, `P` at the
    /// lawnmower's length and at the path's end, and the cover length.
    pub radius: Vec<Vec<RadiusCell>>,
    /// The interrupted mission: per pattern `(L, Phi^2(L))` at the stops.
    pub ergodic_stops: Vec<Vec<(f64, f64)>>,
    /// SMC's `(L, Phi^2)` for the decay fit.
    pub smc_decay: Vec<(f64, f64)>,
}

fn run_one(who: Who, s: &Settings, stop_taus: &[f64]) -> Result<Run, String> {
    let l_max = s.l_max(1.0);
    let path = path_of(who, s.r, l_max)?;
    let fig: Vec<f64> = (1..=s.fig_points)
        .map(|j| 3.0 * j as f64 / s.fig_points as f64)
        .collect();
    let taus: Vec<f64> = TAUS.iter().chain(&fig).chain(stop_taus).copied().collect();
    let (pts, rep) = measure(&path, &Domain::UnitSquare, s.r, &taus, s)?;
    let (a, rest) = pts.split_at(TAUS.len());
    let (b, c) = rest.split_at(fig.len());
    let mut erg = [(0.0, false); 2];
    for (k, tau) in [0.5, 2.0].into_iter().enumerate() {
        let l = tau / (2.0 * s.r);
        erg[k] = (ergodic_at(&path, l)?, l > path.length());
    }
    Ok(Run {
        who,
        p: a.iter().map(|p| p.1).collect(),
        curve: b.to_vec(),
        stops: c.to_vec(),
        path,
        rep,
        ergodic: erg,
    })
}

/// One pattern measured with one true radius.
#[derive(Clone, Copy, Debug)]
pub struct RadiusCell {
    /// `P` at the lawnmower's length.
    pub at_lawn: f64,
    /// `P` at the path's end.
    pub at_end: f64,
    /// The cover length.
    pub cover: Option<f64>,
}

/// The unknown radius: `P` at length `l` and at the end, and the cover
/// length, at each radius of [`RADIUS_FACTORS`].
fn radius_row(run: &Run, l: f64, s: &Settings) -> Result<Vec<RadiusCell>, String> {
    RADIUS_FACTORS
        .iter()
        .map(|&f| {
            let r = f * s.r;
            let tau = 2.0 * r * l.min(run.path.length());
            let (p, rep) = measure(&run.path, &Domain::UnitSquare, r, &[tau], s)?;
            Ok(RadiusCell {
                at_lawn: p[0].1,
                at_end: 1.0 - rep.uncovered,
                cover: rep.cover_length,
            })
        })
        .collect()
}

/// Measure everything in the unit square.
pub fn square(s: Settings, progress: &dyn Fn(&str)) -> Result<Square, String> {
    progress("coverage: the lawnmower's horizon");
    let lawn = path_of(Who::Base(Pattern::Boustrophedon), s.r, f64::INFINITY)?;
    let t_lawn = lawn.length();
    let stop_taus: Vec<f64> = (1..=s.stops)
        .map(|j| 2.0 * s.r * t_lawn * j as f64 / s.stops as f64)
        .collect();
    let mut runs = vec![];
    for who in Who::ALL {
        progress(&format!("coverage: {}", who.name()));
        runs.push(run_one(who, &s, &stop_taus)?);
    }
    let mut radius = vec![];
    let mut ergodic_stops = vec![];
    for run in &runs {
        progress(&format!("coverage scenarios: {}", run.who.name()));
        radius.push(radius_row(run, t_lawn, &s)?);
        let e: Result<Vec<(f64, f64)>, String> = (1..=s.stops)
            .map(|j| {
                let l = t_lawn * j as f64 / s.stops as f64;
                Ok((l, ergodic_at(&run.path, l)?))
            })
            .collect();
        ergodic_stops.push(e?);
    }
    progress("coverage: SMC decay");
    let smc = path_of(Who::Base(Pattern::Smc), s.r, 160.0)?;
    let smc_decay = [10.0, 20.0, 40.0, 80.0, 160.0]
        .into_iter()
        .map(|l| Ok((l, ergodic_at(&smc, l)?)))
        .collect::<Result<Vec<_>, String>>()?;
    Ok(Square {
        s,
        runs,
        t_lawn,
        radius,
        ergodic_stops,
        smc_decay,
    })
}

/// Mean over a uniform stop in `[0, T]` (trapezoid over the stops, `P(0) =
/// 0`) and the worst ratio `P / min(1, tau)` against an exhaustive search.
pub fn interrupted_coverage(stops: &[(f64, f64)]) -> (f64, f64) {
    let n = stops.len() as f64;
    let sum: f64 = stops.iter().map(|p| p.1).sum::<f64>() - 0.5 * stops[stops.len() - 1].1;
    let worst = stops
        .iter()
        .map(|&(tau, p)| p / koopman::exhaustive(tau))
        .fold(f64::INFINITY, f64::min);
    (sum / n, worst)
}

/// Mean and worst `Phi^2` over the stops.
pub fn interrupted_ergodic(e: &[(f64, f64)]) -> (f64, f64) {
    let mean = e.iter().map(|p| p.1).sum::<f64>() / e.len() as f64;
    (mean, e.iter().map(|p| p.1).fold(0.0, f64::max))
}

fn fmt_len(v: Option<f64>, beyond: f64) -> String {
    v.map_or_else(|| format!("> {beyond:.0} (never)"), |t| format!("{t:.1}"))
}

/// The unit-square claims.
pub fn claims(r: &mut Report, q: &Square) {
    let s = &q.s;
    let l_max = s.l_max(1.0);
    let by = |w: Who| q.runs.iter().position(|x| x.who == w).unwrap_or(0);
    for w in [Pattern::Boustrophedon, Pattern::Spiral, Pattern::Hilbert] {
        let run = &q.runs[by(Who::Base(w))];
        r.claim(
            &format!(
                "{}: planned for r = {}, it covers the unit square at its end (L = {:.2})",
                Who::Base(w).name(),
                s.r,
                run.path.length()
            ),
            "docs/coverage.md, section Baselines",
            format!(
                "uncovered {:.1e}, T_cov {}",
                run.rep.uncovered,
                fmt_len(run.rep.cover_length, run.path.length())
            ),
            "uncovered < 1e-3, T_cov found".into(),
            run.rep.uncovered < 1e-3 && run.rep.cover_length.is_some(),
        );
    }
    let curve = &q.runs[by(Who::Curve)];
    let beats: Vec<String> = TAUS[..3]
        .iter()
        .zip(&curve.p)
        .map(|(&t, p)| format!("tau {t}: {p:.3} vs {:.3}", koopman::random(t)))
        .collect();
    r.claim(
        &format!("the golden billiard's coverage beats random search (1 - exp(-tau)) at tau = 0.5, 1, 2 (r = {})", s.r),
        SOURCE,
        beats.join("; "),
        "P > 1 - exp(-tau) at each".into(),
        TAUS[..3].iter().zip(&curve.p).all(|(&t, &p)| p > koopman::random(t)),
    );
    let lawn = &q.runs[by(Who::Base(Pattern::Boustrophedon))];
    let others: Vec<(Who, Option<f64>)> = q
        .runs
        .iter()
        .filter(|x| x.who != lawn.who)
        .map(|x| (x.who, x.rep.cover_length))
        .collect();
    let t_lawn = lawn.rep.cover_length.unwrap_or(f64::INFINITY);
    r.claim(
        "the lawnmower wins full-sweep time at the known radius: its T_cov is the shortest (where the curve loses)",
        SOURCE,
        format!(
            "lawnmower {t_lawn:.1}; {}",
            others
                .iter()
                .map(|(w, t)| format!("{} {}", w.name(), fmt_len(*t, l_max)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        "T_cov(lawnmower) < every other".into(),
        others.iter().all(|(_, t)| t.is_none_or(|t| t > t_lawn)),
    );
    let slope = loglog_slope(&q.smc_decay);
    r.claim(
        "SMC's ergodic metric Phi^2 falls like 1/L^2 (log-log fit over L = 10 .. 160)",
        "docs/coverage.md, section Baselines (Mathew and Mezic 2011)",
        format!("slope {slope:.2}"),
        "in [-2.5, -1.5]".into(),
        (-2.5..=-1.5).contains(&slope),
    );
    let worst = |w: Who| interrupted_ergodic(&q.ergodic_stops[by(w)]).1;
    let (wc, wl) = (worst(Who::Curve), worst(Who::Base(Pattern::Boustrophedon)));
    r.claim(
        "interrupted mission: the billiard's worst ergodic metric over the stops in [0, T_cov of the lawnmower] is below the lawnmower's (uniform at every moment: where the curve wins)",
        SOURCE,
        format!("curve {wc:.2e}, lawnmower {wl:.2e}"),
        "curve < lawnmower".into(),
        wc < wl,
    );
    let curve_r = &q.radius[by(Who::Curve)];
    let lawn_r = &q.radius[by(Who::Base(Pattern::Boustrophedon))];
    let smaller: Vec<String> = RADIUS_FACTORS[..2]
        .iter()
        .zip(curve_r.iter().zip(lawn_r))
        .map(|(f, (c, l))| {
            format!(
                "r = {:.3}: at the lawnmower's length {:.0} curve {:.3} vs lawnmower {:.3}; curve at L = {l_max:.0} {:.3} (lawnmower T_cov {})",
                f * s.r,
                q.t_lawn,
                c.at_lawn,
                l.at_end,
                c.at_end,
                fmt_len(l.cover, q.t_lawn)
            )
        })
        .collect();
    r.claim(
        &format!("unknown radius: with a true radius below the planned {} (r = {:.3}, {:.3}) the lawnmower never covers and ends near P = r / r0; the billiard, planned for no radius, keeps covering and passes the lawnmower's final P, but only by running longer (to L = {l_max:.0}): at equal length the lawnmower is ahead (where the curve loses)", s.r, RADIUS_FACTORS[0] * s.r, RADIUS_FACTORS[1] * s.r),
        SOURCE,
        smaller.join("; "),
        "lawnmower never covers; curve P(L max) > lawnmower P(end); equal-length values reported".into(),
        curve_r[..2]
            .iter()
            .zip(&lawn_r[..2])
            .all(|(c, l)| l.cover.is_none() && c.at_end > l.at_end),
    );
}

/// The Markdown tables of the unit square.
pub fn tables(q: &Square) -> String {
    let s = &q.s;
    let l_max = s.l_max(1.0);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Unit square, sensor radius r = {} (tau = 2 r L; patterns planned for r; the random walk, SMC and the curve run to L = {l_max:.0}, tau = 3; a planned pattern stops at its end and keeps its final P). E[T] is E[min(T, L)] over a uniform target, a target never seen counting the path's length L.\n",
        s.r
    );
    let _ = writeln!(
        t,
        "| pattern | P(0.5) | P(1) | P(2) | P(3) | E[T] | T_cov | Phi^2(tau 0.5) | Phi^2(tau 2) | turns | L |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|---|---|---|---|");
    for run in &q.runs {
        let e = |k: usize| {
            let (v, end) = run.ergodic[k];
            format!("{v:.2e}{}", if end { " (end)" } else { "" })
        };
        let _ = writeln!(
            t,
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.1} | {} | {} | {} | {} | {:.1} |",
            run.who.name(),
            run.p[0],
            run.p[1],
            run.p[2],
            run.p[3],
            run.rep.expected_detection_length,
            fmt_len(run.rep.cover_length, run.path.length()),
            e(0),
            e(1),
            run.rep.turns,
            run.path.length()
        );
    }
    let a = 1.0 / (2.0 * s.r);
    let p = |f: fn(f64) -> f64| TAUS.map(|x| format!("{:.3}", f(x))).join(" | ");
    let _ = writeln!(
        t,
        "| Koopman exhaustive, min(1, tau) | {} | {:.1} | {a:.1} | | | | |",
        p(koopman::exhaustive),
        a / 2.0
    );
    let _ = writeln!(
        t,
        "| Koopman random, 1 - exp(-tau) | {} | {a:.1} | never | | | | |",
        p(koopman::random)
    );
    let _ = writeln!(
        t,
        "\n**Unknown sensor radius**: every pattern planned for r0 = {}, measured with the true radius r: coverage at the lawnmower's full length L = {:.1}, and the cover length (over the path's length).\n",
        s.r, q.t_lawn
    );
    let radii: Vec<String> = RADIUS_FACTORS
        .iter()
        .map(|f| format!("r = {}", f * s.r))
        .collect();
    let _ = writeln!(t, "| pattern | {} |", radii.join(" | "));
    let _ = writeln!(t, "|---|{}", "---|".repeat(radii.len()));
    for (run, row) in q.runs.iter().zip(&q.radius) {
        let cells: Vec<String> = row
            .iter()
            .map(|c| {
                format!(
                    "P {:.3} / {:.3}, T_cov {}",
                    c.at_lawn,
                    c.at_end,
                    fmt_len(c.cover, run.path.length())
                )
            })
            .collect();
        let _ = writeln!(t, "| {} | {} |", run.who.name(), cells.join(" | "));
    }
    let _ = writeln!(
        t,
        "\n**Interrupted mission**: the robot stops at a uniformly random length in [0, {:.1}] (the lawnmower's full sweep at r = {}); over {} equally spaced stops: mean coverage, worst ratio P / min(1, tau) against an exhaustive search, mean and worst ergodic metric Phi^2.\n",
        q.t_lawn, s.r, s.stops
    );
    let _ = writeln!(
        t,
        "| pattern | mean P | worst P / min(1, tau) | mean Phi^2 | worst Phi^2 |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|");
    for (run, e) in q.runs.iter().zip(&q.ergodic_stops) {
        let (mp, wp) = interrupted_coverage(&run.stops);
        let (me, we) = interrupted_ergodic(e);
        let _ = writeln!(
            t,
            "| {} | {mp:.3} | {wp:.3} | {me:.2e} | {we:.2e} |",
            run.who.name()
        );
    }
    t
}

/// Run the section: measure, check the claims, keep the tables; the data
/// feed the figures.
pub fn run(
    r: &mut Report,
    quick: bool,
    progress: &dyn Fn(&str),
) -> Result<(Square, Vec<crate::coverage_floors::FloorRun>), String> {
    r.section_beyond("Coverage benchmark: the golden billiard against lawnmower, spiral, Hilbert, random walk and SMC (docs/MATH.md section 8)");
    let s = Settings::new(quick);
    let q = square(s, progress)?;
    claims(r, &q);
    let floors = crate::coverage_floors::run(&s, progress)?;
    crate::coverage_floors::claims(r, &floors);
    r.tables.push(("Coverage benchmark".into(), tables(&q)));
    r.tables.push((
        "Coverage benchmark on floor plans".into(),
        crate::coverage_floors::table(&floors),
    ));
    Ok((q, floors))
}

/// `cargo xtask coverage [--quick] [--out DIR]`: this section alone, with
/// its report, tables and figures (default `target/verify-coverage`).
pub fn main(args: &[String]) -> i32 {
    let quick = args.iter().any(|a| a == "--quick");
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map_or_else(
            || std::path::PathBuf::from("target/verify-coverage"),
            std::path::PathBuf::from,
        );
    let mut r = Report::default();
    let t0 = std::time::Instant::now();
    let (q, floors) = match run(&mut r, quick, &|m| eprintln!("   {m}")) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return 1;
        }
    };
    if let Err(e) = r.add_figures(crate::coverage_figs::render_all(
        &out.join("figures"),
        &q,
        &floors,
    )) {
        eprintln!("error: figure failed: {e}");
        return 1;
    }
    let notes = vec![format!(
        "Generated by `cargo xtask coverage{}` in {:.1} s.",
        if quick { " --quick" } else { "" },
        t0.elapsed().as_secs_f64()
    )];
    if let Err(e) = r.write(&out, "ldcurves: coverage benchmark", &notes) {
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
