//! Claims for robot arms from URDF (docs/MATH.md sections 7.4, 7.5): the
//! shipped UR5e (6 joints) and Franka Panda (7 joints), whose kinetic-energy
//! volume depends on 5 and 6 joints, covered by the time-fair curve of the
//! tensor-train transport. Time shares of joint-space regions against
//! their volume shares by an independent quadrature (randomly shifted
//! Halton points, the density `sqrt(det g)` evaluated directly); the naive
//! curve's shares; the speed profile.

use crate::report::Report;
use ldcurves::fair::Fairness;
use ldcurves::metric::Metric;
use ldcurves::metric::RobotArm as Arm;
use ldcurves::robot::{load, UrdfOptions};
use ldcurves::Par;
use nalgebra::SVector;
use std::path::PathBuf;
use std::sync::Arc;

/// Quadrature points per random shift (2^17) and shifts.
const QUAD_POINTS: usize = 1 << 17;
const SHIFTS: usize = 4;

/// Run the claims.
pub fn run(r: &mut Report, quick: bool) {
    r.section(
        "Robot arms from URDF: time-fair joint-space coverage (docs/MATH.md sections 7.4, 7.5)",
    );
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../crates/ldc-robot/robots");
    let res = load_arm::<6>(&dir, "ur5e")
        .and_then(|a| claims(r, "UR5e", a, quick))
        .and_then(|()| load_arm::<7>(&dir, "panda"))
        .and_then(|a| claims(r, "Panda", a, quick));
    if let Err(e) = res {
        r.claim(
            "robot-arm claims ran",
            "docs/MATH.md section 7.5",
            e,
            "no error".into(),
            false,
        );
    }
}

fn load_arm<const N: usize>(dir: &std::path::Path, name: &str) -> Result<Arm<N>, String> {
    let path = dir.join(format!("{name}.urdf"));
    let c = load(&path, &UrdfOptions::default()).map_err(|e| e.to_string())?;
    Arm::<N>::new(Arc::new(c), format!("{name}.urdf")).map_err(|e| e.to_string())
}

/// Radical inverse of `k` in base `b`.
fn radical(mut k: u64, b: u64) -> f64 {
    let (mut x, mut f) = (0.0, 1.0 / b as f64);
    while k > 0 {
        x += (k % b) as f64 * f;
        k /= b;
        f /= b as f64;
    }
    x
}

/// Joint-space regions: four bands of every joint the density depends on,
/// and the four quadrants of the first two of them.
fn regions<const N: usize>(depends: &[usize]) -> Vec<([f64; N], [f64; N])> {
    let mut out = Vec::new();
    for &k in depends {
        for b in 0..4 {
            let (mut lo, mut hi) = ([0.0; N], [1.0; N]);
            lo[k] = b as f64 / 4.0;
            hi[k] = (b + 1) as f64 / 4.0;
            out.push((lo, hi));
        }
    }
    if let [i, j, ..] = depends {
        for q in 0..4 {
            let (mut lo, mut hi) = ([0.0; N], [1.0; N]);
            lo[*i] = 0.5 * (q / 2) as f64;
            hi[*i] = lo[*i] + 0.5;
            lo[*j] = 0.5 * (q % 2) as f64;
            hi[*j] = lo[*j] + 0.5;
            out.push((lo, hi));
        }
    }
    out
}

fn inside<const N: usize>(u: &SVector<f64, N>, (lo, hi): &([f64; N], [f64; N])) -> bool {
    (0..N).all(|i| u[i] >= lo[i] && u[i] < hi[i])
}

/// Volume shares by randomly shifted Halton quadrature of `sqrt(det g)`,
/// with the spread over the shifts (standard error of their mean).
fn volume_shares<const N: usize>(
    arm: &Arm<N>,
    regions: &[([f64; N], [f64; N])],
    points: usize,
) -> (Vec<f64>, f64) {
    const BASES: [u64; 7] = [2, 3, 5, 7, 11, 13, 17];
    let mut per_shift = Vec::new();
    for s in 0..SHIFTS {
        let shift: [f64; N] = std::array::from_fn(|i| {
            let a = (2.0_f64 + i as f64).sqrt().fract();
            (0.5 + (s + 1) as f64 * a * 7.31).fract()
        });
        let (mut total, mut inr) = (0.0, vec![0.0; regions.len()]);
        for k in 0..points {
            let u = SVector::<f64, N>::from_fn(|i, _| {
                (radical(k as u64 + 1, BASES[i]) + shift[i]).fract()
            });
            let rho = arm.volume_density(&u);
            total += rho;
            for (acc, reg) in inr.iter_mut().zip(regions) {
                if inside(&u, reg) {
                    *acc += rho;
                }
            }
        }
        per_shift.push(inr.iter().map(|v| v / total).collect::<Vec<f64>>());
    }
    let m = regions.len();
    let mean: Vec<f64> = (0..m)
        .map(|j| per_shift.iter().map(|p| p[j]).sum::<f64>() / SHIFTS as f64)
        .collect();
    let spread = (0..m)
        .map(|j| {
            let v = per_shift
                .iter()
                .map(|p| (p[j] - mean[j]).powi(2))
                .sum::<f64>()
                / (SHIFTS - 1) as f64;
            (v / SHIFTS as f64).sqrt()
        })
        .fold(0.0_f64, f64::max);
    (mean, spread)
}

fn claims<const N: usize>(
    r: &mut Report,
    name: &str,
    arm: Arm<N>,
    quick: bool,
) -> Result<(), String> {
    let depends = arm.depends().to_vec();
    let regs = regions::<N>(&depends);
    let (shares, spread) = volume_shares(
        &arm,
        &regs,
        if quick { QUAD_POINTS / 4 } else { QUAD_POINTS },
    );
    let fair = crate::spaces::builder(arm.clone())
        .fairness(Fairness::Time)
        .build()
        .map_err(|e| e.to_string())?;
    let t = fair.transport().ok_or("no transport")?;
    let rep = t.tt_report().ok_or("the transport is not a tensor train")?;
    r.claim(
        &format!("{name}: the kinetic-energy density depends on {} joints; its tensor train holds at 4096 held-back random points", depends.len()),
        "docs/MATH.md section 7.4",
        format!(
            "joints {:?}, ranks {:?}, {} cells, max error {:.1e}, share error {:.1e}",
            depends.iter().map(|k| k + 1).collect::<Vec<_>>(),
            rep.ranks,
            rep.cells,
            rep.max_error,
            rep.share_error
        ),
        // the build's stopping rule: the relative error at the held-back
        // points within the tolerance asked (TtOptions::tol, default 1e-3)
        format!("max error <= tol = {:.0e}", ldcurves::fair::TtOptions::default().tol),
        rep.max_error <= ldcurves::fair::TtOptions::default().tol,
    );
    // time shares of the curve: samples at equal time steps
    let (n, ds) = if quick {
        (1 << 18, 0.05)
    } else {
        (1 << 21, 0.05)
    };
    let mut out = vec![SVector::<f64, N>::zeros(); n];
    t.map_curve(fair.cube_curve(), ds, 0, &mut out, Par::Seq)
        .map_err(|e| e.to_string())?;
    let naive_curve = fair.cube_curve();
    let mut ys = vec![SVector::<f64, N>::zeros(); n];
    naive_curve
        .fill_samples(ds, 0, &mut ys)
        .map_err(|e| e.to_string())?;
    let frac = |pts: &[SVector<f64, N>], reg| {
        pts.iter().filter(|u| inside(u, reg)).count() as f64 / n as f64
    };
    let (mut wf, mut wn) = (0.0_f64, 0.0_f64);
    for (reg, share) in regs.iter().zip(&shares) {
        wf = wf.max((frac(&out, reg) - share).abs());
        wn = wn.max((frac(&ys, reg) - share).abs());
    }
    let limit = if quick { 5e-3 } else { 2e-3 };
    r.claim(
        &format!("{name}: time share of {} joint-space regions (4 bands of every joint the density depends on, 4 quadrants) against their volume share; the naive curve's shares are off", regs.len()),
        "docs/MATH.md sections 7.1, 7.5",
        format!(
            "time-fair {wf:.1e}, naive {wn:.1e} (T = {:.0}, {n} samples; quadrature {} Halton points x {SHIFTS} shifts, spread {spread:.1e})",
            n as f64 * ds,
            if quick { QUAD_POINTS / 4 } else { QUAD_POINTS }
        ),
        format!("time-fair < {limit:.0e}, naive > 2e-2"),
        wf < limit && wn > 2e-2,
    );
    let speed = fair
        .fairness_report(200.0, if quick { 2_000 } else { 20_000 })
        .map_err(|e| e.to_string())?
        .speed;
    r.claim(
        &format!("{name}: speed profile of the time-fair curve (kinetic-energy norm of the joint velocity per unit time)"),
        "docs/MATH.md section 7.1",
        format!(
            "mean {:.3}, max {:.3}, min {:.3}, efficiency {:.3}",
            speed.mean, speed.max, speed.min, speed.efficiency
        ),
        "0 < efficiency <= 1".into(),
        speed.efficiency > 0.0 && speed.efficiency <= 1.0,
    );
    Ok(())
}
