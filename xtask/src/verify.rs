//! `cargo xtask verify [--quick] [--update-readme-figures] [--out DIR]`: reproduce the paper's claims and
//! write `DIR/report.md` (default `target/verify`). Exits non-zero if any
//! claim fails.

use crate::report::Report;
use std::path::PathBuf;
use std::time::Instant;

/// Run the verification; returns the exit status.
pub fn main(args: &[String]) -> i32 {
    let mut quick = false;
    let mut update_readme = false;
    let mut out = PathBuf::from("target/verify");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--update-readme-figures" => update_readme = true,
            "--out" => match it.next() {
                Some(d) => out = PathBuf::from(d),
                None => {
                    eprintln!("error: --out needs a directory");
                    return 2;
                }
            },
            other => {
                eprintln!("error: unknown argument `{other}` (valid: --quick, --update-readme-figures, --out DIR)");
                return 2;
            }
        }
    }
    let t0 = Instant::now();
    let mut r = Report::default();
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.set_style(
        indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    spinner.enable_steady_tick(std::time::Duration::from_millis(120));
    let progress = |m: &str| spinner.set_message(m.to_string());
    progress("unit-cube curves");
    crate::cube::run(&mut r, quick);
    progress("fair curves on spaces");
    crate::spaces::run(&mut r, quick);
    progress("several coordinates: transport and spectral");
    crate::several::run(&mut r, quick);
    progress("robot arms from URDF");
    crate::arms::run(&mut r, quick);
    let arm = crate::several::arm_data(quick);
    let data = crate::discrepancy::run(&mut r, quick, &progress);
    progress("length fraction against area share, every space");
    r.section("Length fraction against area share, every space (figure data)");
    let scatter = match crate::spaces::scatter_data(quick) {
        Ok(data) => {
            for sp in &data {
                let (wf, wn) = (sp.worst_fair(), sp.worst_naive());
                let limit = if quick { 1e-2 } else { 3e-3 };
                let naive = if wn.is_nan() {
                    "no naive curve (flat faces)".to_string()
                } else {
                    format!("naive {wn:.1e}")
                };
                r.claim(
                    &format!(
                        "{}: worst |length fraction - share| over {} regions (shares by quadrature, within {:.0e} of their closed forms)",
                        sp.name,
                        sp.share.len(),
                        sp.share_check.max(1e-16)
                    ),
                    "sections 4-5 (Q constant => length tracks area)",
                    format!("fair {wf:.1e}; {naive}"),
                    format!("fair < {limit:.0e}; shares within 1e-9"),
                    wf < limit && sp.share_check < 1e-9,
                );
            }
            data
        }
        Err(e) => {
            spinner.finish_and_clear();
            eprintln!("error: scatter data failed: {e}");
            return 1;
        }
    };
    let floors = match crate::floors::run(&mut r, quick, &progress) {
        Ok(f) => f,
        Err(e) => {
            spinner.finish_and_clear();
            eprintln!("error: floor plans failed: {e}");
            return 1;
        }
    };
    let cov = match crate::coverage::run(&mut r, quick, &progress) {
        Ok(c) => c,
        Err(e) => {
            spinner.finish_and_clear();
            eprintln!("error: coverage benchmark failed: {e}");
            return 1;
        }
    };
    progress("figures");
    let t_fig = Instant::now();
    let fig_dir = out.join("figures");
    let figs: Vec<(Result<PathBuf, String>, &str)> = vec![
        (
            crate::plot::render(&crate::figures::Fig1, &fig_dir),
            "Fig. 1: classes A, B, C in the unit square (golden direction, length 9)",
        ),
        (
            crate::plot::render(&crate::figures::Fig2 { a: 0.6, b: 0.2, phi: 0.5 }, &fig_dir),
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
        spinner.finish_and_clear();
        eprintln!("error: figure failed: {e}");
        return 1;
    }
    spinner.finish_and_clear();
    eprintln!("== figures ({:.1} s)", t_fig.elapsed().as_secs_f64());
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
    let notes = vec![format!(
        "Generated by `cargo xtask verify{}` in {:.1} s.",
        if quick { " --quick" } else { "" },
        t0.elapsed().as_secs_f64()
    )];
    if let Err(e) = r.write(&out, "ldcurves: verification of the paper's claims", &notes) {
        eprintln!("error: cannot write the report to {}: {e}", out.display());
        return 1;
    }
    let f = r.failures();
    eprintln!(
        "{} of {} claims pass{}; report: {} (and report.html)",
        r.claims.len() - f,
        r.claims.len(),
        if f > 0 {
            format!(", {f} FAIL")
        } else {
            String::new()
        },
        out.join("report.md").display()
    );
    i32::from(f > 0)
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
