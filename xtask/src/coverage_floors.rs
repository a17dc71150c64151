//! The coverage comparison on the floor plans of `docs/maps` (docs/MATH.md
//! sections 8-9): the golden billiard against the boustrophedon of the
//! cellular decomposition, both for the sensor radius of the floor-plan
//! section (one cell). The other baselines are not defined on floor plans
//! (docs/coverage.md, section Baselines).

use crate::coverage::{measure, Settings, TAUS};
use crate::floors::{billiard, load, MAPS, RADIUS};
use crate::report::Report;
use ldcurves::coverage::{
    baseline, koopman, BaselineOptions, CoverageReport, Domain, Path, Pattern,
};
use std::fmt::Write as _;

/// One path on one plan.
pub struct FloorRun {
    /// The plan's name.
    pub map: &'static str,
    /// `billiard` or `boustrophedon`.
    pub pattern: &'static str,
    /// `P` at [`TAUS`].
    pub p: Vec<f64>,
    /// `(tau, P)` for the figure.
    pub curve: Vec<(f64, f64)>,
    /// The report of the whole path.
    pub rep: CoverageReport,
    /// The path's length.
    pub length: f64,
}

fn chord_path(v: &[[f64; 2]]) -> Result<Path, String> {
    let mut s = vec![0.0];
    for w in v.windows(2) {
        s.push(s[s.len() - 1] + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    Path::from_rows(&s, v).map_err(|e| e.to_string())
}

/// Measure both paths on every plan.
pub fn run(s: &Settings, progress: &dyn Fn(&str)) -> Result<Vec<FloorRun>, String> {
    let mut out = vec![];
    let fig: Vec<f64> = (1..=s.fig_points)
        .map(|j| 3.0 * j as f64 / s.fig_points as f64)
        .collect();
    let taus: Vec<f64> = TAUS.iter().chain(&fig).copied().collect();
    let s = Settings { r: RADIUS, ..*s };
    for name in MAPS {
        progress(&format!("coverage on floor plan {name}"));
        let map = load(name)?;
        let l_max = 3.0 * map.area() / (2.0 * RADIUS);
        let bill = chord_path(&billiard(&map, l_max)?)?;
        let o = BaselineOptions {
            radius: RADIUS,
            ..BaselineOptions::default()
        };
        let domain = Domain::Floor(map);
        let plan = baseline(Pattern::Boustrophedon, &o, &domain).map_err(|e| e.to_string())?;
        for (pattern, path) in [("billiard", bill), ("boustrophedon", plan)] {
            let (pts, rep) = measure(&path, &domain, RADIUS, &taus, &s)?;
            out.push(FloorRun {
                map: name,
                pattern,
                p: pts[..TAUS.len()].iter().map(|p| p.1).collect(),
                curve: pts[TAUS.len()..].to_vec(),
                rep,
                length: path.length(),
            });
        }
    }
    Ok(out)
}

/// The claims on the plans: the boustrophedon covers and wins full-sweep
/// time; the billiard beats random search on the open plans.
pub fn claims(r: &mut Report, runs: &[FloorRun]) {
    for pair in runs.chunks(2) {
        let [bill, plan] = pair else { continue };
        let t_plan = plan.rep.cover_length.unwrap_or(f64::INFINITY);
        r.claim(
            &format!(
                "{}: the boustrophedon (R = {RADIUS}) covers the plan and sweeps it first",
                plan.map
            ),
            "docs/MATH.md sections 8-9",
            format!(
                "uncovered {:.1e}; T_cov {t_plan:.0} vs billiard {}",
                plan.rep.uncovered,
                bill.rep
                    .cover_length
                    .map_or("never".into(), |t| format!("{t:.0}"))
            ),
            "uncovered < 1e-3; T_cov(boustrophedon) < T_cov(billiard)".into(),
            plan.rep.uncovered < 1e-3 && bill.rep.cover_length.is_none_or(|t| t > t_plan),
        );
    }
    let beats = |f: &FloorRun| {
        TAUS[..2]
            .iter()
            .zip(&f.p)
            .all(|(&t, &p)| p > koopman::random(t))
    };
    let bills: Vec<&FloorRun> = runs.iter().filter(|f| f.pattern == "billiard").collect();
    let show: Vec<String> = bills
        .iter()
        .map(|f| {
            let v: Vec<String> = TAUS
                .iter()
                .zip(&f.p)
                .map(|(&t, p)| format!("{p:.3} vs {:.3} at tau {t}", koopman::random(t)))
                .collect();
            format!("{}: {}", f.map, v.join(", "))
        })
        .collect();
    r.claim(
        "the billiard's coverage beats random search at tau = 0.5 and 1 on the open plans (l-room, pillars); it does not at every tau: the l-room falls behind at tau = 2 and 3, and the office, whose rooms open through doors one or two cells wide, loses at every tau (all four taus shown: where the curve loses)",
        "docs/MATH.md sections 8-9",
        show.join("; "),
        "P > 1 - exp(-tau) at tau 0.5, 1 on l-room and pillars (tau 2, 3 and the office: reported, not required)".into(),
        bills.iter().filter(|f| f.map != "office").all(|f| beats(f)),
    );
}

/// The Markdown table of the plans.
pub fn table(runs: &[FloorRun]) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Floor plans of docs/maps (unit cells), sensor radius {RADIUS} cell, tau = 2 r L / |Omega| (the billiard runs to tau = 3; the boustrophedon stops at its end). The ergodic metric is not defined on a plan (docs/coverage.md).\n"
    );
    let _ = writeln!(
        t,
        "| plan | pattern | P(0.5) | P(1) | P(2) | P(3) | E[T] | T_cov | turns | L |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|---|---|---|");
    for f in runs {
        let _ = writeln!(
            t,
            "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.0} | {} | {} | {:.0} |",
            f.map,
            f.pattern,
            f.p[0],
            f.p[1],
            f.p[2],
            f.p[3],
            f.rep.expected_detection_length,
            f.rep.cover_length.map_or_else(
                || format!("> {:.0} (never)", f.length),
                |t| format!("{t:.0}")
            ),
            f.rep.turns,
            f.length
        );
    }
    t
}
