//! `cargo xtask verify [--quick] [--only SECTIONS] [--update-readme-figures] [--out DIR]`:
//! reproduce the paper's claims and write `DIR/report.md` (default
//! `target/verify`). Exits non-zero if any claim fails. `--only cube,several`
//! runs those sections' claims (no figures). Every claim is printed as it
//! finishes, and a progress line whenever a task runs 8 s without output.

use crate::report::Report;
use std::path::PathBuf;
use std::time::Instant;

/// Run the verification; returns the exit status.
pub fn main(args: &[String]) -> i32 {
    let mut quick = false;
    let mut only: Option<String> = None;
    let mut update_readme = false;
    let mut out = PathBuf::from("target/verify");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--update-readme-figures" => update_readme = true,
            "--only" => match it.next() {
                Some(list) => only = Some(list.clone()),
                None => {
                    eprintln!(
                        "error: --only needs sections (comma-separated: {})",
                        SECTIONS.join(", ")
                    );
                    return 2;
                }
            },
            "--out" => match it.next() {
                Some(d) => out = PathBuf::from(d),
                None => {
                    eprintln!("error: --out needs a directory");
                    return 2;
                }
            },
            other => {
                eprintln!(
                    "error: unknown argument `{other}` (valid: --quick, --only SECTIONS, --update-readme-figures, --out DIR)"
                );
                return 2;
            }
        }
    }
    let only: Option<Vec<String>> = only.map(|o| o.split(',').map(str::to_string).collect());
    if let Some(bad) = only
        .iter()
        .flatten()
        .find(|n| !SECTIONS.contains(&n.as_str()))
    {
        eprintln!(
            "error: unknown section `{bad}` for --only (valid: {})",
            SECTIONS.join(", ")
        );
        return 2;
    }
    let run = |name: &str| only.as_ref().is_none_or(|o| o.iter().any(|n| n == name));
    let t0 = Instant::now();
    let mut r = Report::default();
    crate::report::start_heartbeat();
    let progress = |m: &str| crate::report::progress(m);
    let plain: [(&str, Section); 5] = [
        ("cube", crate::cube::run),
        ("spaces", crate::spaces::run),
        ("several", crate::several::run),
        ("arms", crate::arms::run),
        ("crosslib", crate::crosslib::run),
    ];
    for (name, section) in plain {
        if run(name) {
            guarded(&mut r, name, |r| {
                section(r, quick);
                Ok(())
            });
        }
    }
    let data = run("discrepancy")
        .then(|| {
            guarded(&mut r, "discrepancy", |r| {
                Ok(crate::discrepancy::run(r, quick, &progress))
            })
        })
        .flatten();
    let scatter = run("scatter")
        .then(|| guarded(&mut r, "scatter", |r| scatter_claims(r, quick)))
        .flatten();
    let floors = run("floors")
        .then(|| {
            guarded(&mut r, "floor plans", |r| {
                crate::floors::run(r, quick, &progress)
            })
        })
        .flatten();
    let cov = run("coverage")
        .then(|| {
            guarded(&mut r, "coverage benchmark", |r| {
                crate::coverage::run(r, quick, &progress)
            })
        })
        .flatten();
    r.end_section();
    let (Some(data), Some(scatter), Some(floors), Some(cov)) = (data, scatter, floors, cov) else {
        // a run of some sections only: no figures (they need every section's data)
        return finish(&r, &out, quick, t0);
    };
    r.section_beyond("Figures");
    progress("the planar 3R arm's figure data");
    let arm = crate::several::arm_data(quick);
    progress("rendering the figures");
    let fig_dir = out.join("figures");
    let figs: Vec<(Result<PathBuf, String>, &str)> = vec![
        (
            crate::plot::render(&crate::figures::Fig1, &fig_dir),
            "Fig. 1: classes A, B, C in the unit square (golden direction, length 9)",
        ),
        (
            crate::plot::render(
                &crate::figures::Fig2 {
                    a: 0.6,
                    b: 0.2,
                    phi: 0.5,
                },
                &fig_dir,
            ),
            "Fig. 2 / eq. 15: lines of slope tan(phi) against the box [0,a]x[0,b]; measured mean common length vs ab",
        ),
        (
            crate::plot::render(&crate::discrepancy::FigDiscrepancy(&data), &fig_dir),
            "Curve star discrepancy against L for classes A, B, C (log^2 L / L reference), and the derived sequence C(n Delta) against Halton and Sobol points",
        ),
    ];
    let space_captions = [
        "Fig. 3: the cube surface by rolling: the unrolled strip (squares coloured by the face in contact) and the curve on the cube",
        "Fig. 4: the annulus (radii 1, 2): fair curve beside the naive one, same direction and length",
        "Fig. 5: the fair curve on the torus (a = 2, b = 1) in 3D and the reparametrisation g = h",
        "Fig. 6: the sphere zone curve in 3D and its three axis-plane projections",
        "Length fraction against area/volume share for every space, fair (solved) against naive",
    ];
    let mut figs = figs;
    for (res, caption) in crate::figures_spaces::render_all(&fig_dir, quick, scatter)
        .into_iter()
        .zip(space_captions)
    {
        figs.push((res, caption));
    }
    figs.extend(crate::floors::render_all(&fig_dir, &floors));
    match &arm {
        Ok(a) => figs.push((
            crate::plot::render(&crate::figures_several::FigArm(a), &fig_dir),
            "The planar 3R arm's time-fair curve: Riemannian speed against time (left) and the curve in (q2, q3) (right)",
        )),
        Err(e) => figs.push((Err(e.clone()), "arm3 time-fair figure")),
    }
    figs.push((
        crate::figures_several::FigStar::new(if quick { 60.0 } else { 120.0 })
            .and_then(|f| crate::plot::render(&f, &fig_dir)),
        "The star-convex annulus (default radii): the time-fair curve by the closed-form map beside the naive one, same direction and time",
    ));
    figs.extend(crate::coverage_figs::render_all(&fig_dir, &cov.0, &cov.1));
    if let Err(e) = r.add_figures(figs) {
        eprintln!("error: figure failed: {e}");
        return 1;
    }
    r.end_section();
    if update_readme {
        let dst = PathBuf::from("docs/figures");
        if let Err(e) = std::fs::create_dir_all(&dst) {
            eprintln!("error: cannot create {}: {e}", dst.display());
            return 1;
        }
        for name in README_FIGURES {
            let src = fig_dir.join(name);
            if let Err(e) = std::fs::copy(&src, dst.join(name)) {
                eprintln!("error: cannot copy {} to docs/figures: {e}", src.display());
                return 1;
            }
        }
        eprintln!(
            "updated {} README figures in docs/figures",
            README_FIGURES.len()
        );
    }
    finish(&r, &out, quick, t0)
}

/// A section without figure data.
type Section = fn(&mut Report, bool);

/// Run one section: an error or a panic (a library assertion, say) becomes
/// a failed claim and the other sections still run, so that the report
/// says which claims a fault breaks (`xtask/mutants.sh`). `None` when the
/// section did not finish (its figures are then skipped).
fn guarded<T>(
    r: &mut Report,
    name: &str,
    f: impl FnOnce(&mut Report) -> Result<T, String>,
) -> Option<T> {
    let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(&mut *r)));
    let why = match out {
        Ok(Ok(v)) => return Some(v),
        Ok(Err(e)) => e,
        Err(p) => {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "a panic".into());
            format!("panicked: {msg}")
        }
    };
    r.claim(
        &format!("the {name} section runs to its end"),
        "verify itself",
        why,
        "no error and no panic".into(),
        false,
    );
    None
}

/// Write the report (with the time of every section), print the summary,
/// return the exit status.
fn finish(r: &Report, out: &std::path::Path, quick: bool, t0: Instant) -> i32 {
    let times = r
        .timings
        .iter()
        .map(|(name, secs)| format!("{name}: {secs:.1} s"))
        .collect::<Vec<_>>()
        .join("; ");
    let notes = vec![
        format!(
            "Generated by `cargo xtask verify{}` in {:.1} s.",
            if quick { " --quick" } else { "" },
            t0.elapsed().as_secs_f64()
        ),
        format!("Time per section: {times}."),
    ];
    if let Err(e) = r.write(out, "ldcurves: verification of the paper's claims", &notes) {
        eprintln!("error: cannot write the report to {}: {e}", out.display());
        return 1;
    }
    let f = r.failures();
    eprintln!(
        "{} of {} claims pass{} in {:.1} s; report: {} (and report.html)",
        r.claims.len() - f,
        r.claims.len(),
        if f > 0 {
            format!(", {f} FAIL")
        } else {
            String::new()
        },
        t0.elapsed().as_secs_f64(),
        out.join("report.md").display()
    );
    i32::from(f > 0)
}

/// The sections `--only` selects (comma-separated).
pub const SECTIONS: &[&str] = &[
    "cube",
    "spaces",
    "several",
    "arms",
    "crosslib",
    "discrepancy",
    "scatter",
    "floors",
    "coverage",
];

/// The length-fraction claims of every space (the scatter figure's data).
fn scatter_claims(r: &mut Report, quick: bool) -> Result<Vec<crate::spaces::SpaceScatter>, String> {
    r.section_beyond("Length fraction against area share, every space (figure data)");
    let data = crate::spaces::scatter_data(quick)?;
    for sp in &data {
        let (wf, wn) = (sp.worst_fair(), sp.worst_naive());
        let limit = if quick { 1e-2 } else { 3e-3 };
        let naive = if wn.is_nan() {
            "no naive curve (flat faces)".to_string()
        } else {
            format!("naive {wn:.1e}")
        };
        let shares = if sp.naive.is_empty() {
            "shares in closed form: areas on the faces of the unit cube".to_string()
        } else {
            format!(
                "shares by quadrature, within {:.0e} of their closed forms",
                sp.share_check.max(1e-16)
            )
        };
        r.claim(
            &format!(
                "{}: worst |length fraction - share| over {} regions ({shares})",
                sp.name,
                sp.share.len(),
            ),
            "sections 4-5 (Q constant => length tracks area)",
            format!("fair {wf:.1e}; {naive}"),
            format!("fair < {limit:.0e}; shares within 1e-9"),
            wf < limit && sp.share_check < 1e-9,
        );
    }
    Ok(data)
}

/// Figures the README shows (committed under `docs/figures`, refreshed by
/// `cargo xtask verify --update-readme-figures`).
pub const README_FIGURES: &[&str] = &[
    "fig1_classes.png",
    "fig_discrepancy.png",
    "fig4_annulus.png",
    "fig5_torus.png",
    "fig_floor_plans.png",
    "fig_star_annulus.png",
    "fig_coverage.png",
    "fig_coverage_floors.png",
];
