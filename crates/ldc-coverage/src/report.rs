//! [`coverage`]: every measure of docs/MATH.md section 8 for one path, from
//! one raster pass over its first-hit values (docs/coverage.md).

use crate::domain::Domain;
use crate::ergodic::ergodic;
use crate::error::CoverageError;
use crate::path::{Path, Segment};
use crate::raster::{Pass, Tally};
use crate::shares::share_errors;
use crate::turns::{turns, DEFAULT_TURN_THRESHOLD};
use ldc_core::{Budget, Meter, Par};
use serde::Serialize;

/// Total probability that any of the probabilistic error bounds of one
/// report fails (split evenly between the levels and the expected detection
/// length).
pub const FAILURE_PROBABILITY: f64 = 1e-6;

/// Largest number of pixels of one raster pass.
pub const MAX_PIXELS: u64 = 1 << 32;

/// Refinement passes at most (the first one included).
const MAX_PASSES: usize = 3;

/// Number of levels when no `taus` are given.
const AUTO_TAUS: usize = 20;

/// Options of [`coverage`].
#[derive(Clone, Debug)]
pub struct CoverageOptions {
    /// Sensor radius `r` (> 0).
    pub radius: f64,
    /// Normalised lengths `tau = 2 r L / |Omega|` at which to report the
    /// coverage fraction. Empty (the default): 20 evenly spaced values up to
    /// the measured length's `tau`.
    pub taus: Vec<f64>,
    /// Measure the path up to this arc length (default: all of it).
    pub length: Option<f64>,
    /// Modes per axis of the ergodic metric (`k_i in 0..modes`, default 10).
    pub modes: usize,
    /// Threads.
    pub par: Par,
    /// Limits; one unit of work is one pixel tested against one segment.
    pub budget: Budget,
    /// Target for the error of every coverage fraction (default `1e-3`):
    /// the raster is refined (at most twice) until the bound of every
    /// fraction is below it (docs/coverage.md, section Accuracy).
    pub accuracy: f64,
    /// Pixel side, instead of the automatic choice (no refinement then).
    pub pixel: Option<f64>,
    /// Seed of the sample points (one per pixel).
    pub seed: u64,
    /// Heading change above which a vertex is a turn, in radians
    /// (default [`DEFAULT_TURN_THRESHOLD`]).
    pub turn_threshold: f64,
}

impl Default for CoverageOptions {
    fn default() -> Self {
        CoverageOptions {
            radius: 0.01,
            taus: vec![],
            length: None,
            modes: 10,
            par: Par::default(),
            budget: Budget::default(),
            accuracy: 1e-3,
            pixel: None,
            seed: 0,
            turn_threshold: DEFAULT_TURN_THRESHOLD,
        }
    }
}

/// The coverage fraction at one normalised length.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CoveragePoint {
    /// `tau = 2 r L / |Omega|`.
    pub tau: f64,
    /// `L = tau |Omega| / (2 r)`.
    pub length: f64,
    /// `P(L)`.
    pub fraction: f64,
    /// On a floor plan, the worst cell's time-share error of the first `L`
    /// of the path: the largest `|share * N - 1|` over the `N` free cells
    /// (1 at `L = 0`; `None` on the square).
    pub share_error: Option<f64>,
}

/// Bounds on one estimated quantity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bound {
    /// Certified lower bound (up to floating-point rounding).
    pub lower: f64,
    /// Certified upper bound.
    pub upper: f64,
    /// Half-width of the interval around the estimate that holds with
    /// probability `1 - FAILURE_PROBABILITY` (with the others) over the
    /// sample points.
    pub half_width: f64,
    /// The error bound in force: the smaller of `half_width` and the largest
    /// distance from the estimate to a certified bound.
    pub error: f64,
}

/// Bounds on the cover length (`inf`: not certified / never).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CoverBounds {
    /// `T_cov >= lower` (`inf` when a sample point is never reached: the
    /// path certainly never covers the domain).
    pub lower: f64,
    /// `T_cov <= upper` (`inf` when some pixel is not certainly covered).
    pub upper: f64,
}

/// How accurate a [`CoverageReport`] is (docs/coverage.md, section
/// Accuracy).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Accuracy {
    /// Pixel sides `(hx, hy)` of the pass reported.
    pub pixel: [f64; 2],
    /// Pixels of the domain (one sample point each).
    pub pixels: u64,
    /// Raster passes run.
    pub passes: usize,
    /// The requested error of the fractions.
    pub target: f64,
    /// Whether every fraction's error bound is within the target.
    pub met: bool,
    /// One bound per entry of [`CoverageReport::coverage`].
    pub coverage: Vec<Bound>,
    /// Bound on the uncovered fraction.
    pub uncovered: Bound,
    /// Bound on the expected detection length.
    pub expected_detection_length: Bound,
    /// Bounds on the cover length.
    pub cover_length: CoverBounds,
    /// Work units of the pass reported.
    pub work: u64,
}

/// Every measure of docs/MATH.md section 8 for one path. Serialised (JSON)
/// with exactly these key names; [`CoverageReport::accuracy`] is not
/// serialised with them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CoverageReport {
    /// Length `L` of the measured path.
    pub length: f64,
    /// Sensor radius `r`.
    pub radius: f64,
    /// `|Omega|`.
    pub area: f64,
    /// `P(L)` at each requested `tau`, in the order given.
    pub coverage: Vec<CoveragePoint>,
    /// `int_0^L (1 - P(l)) dl = E[min(T, L)]`: the mean first detection
    /// length of a uniform target, a target never detected counting `L`.
    /// It is `E[T]` when `uncovered` is 0.
    pub expected_detection_length: f64,
    /// `1 - P(L)`: the fraction of the domain never detected.
    pub uncovered: f64,
    /// `T_cov = min {l : P(l) = 1}`, `None` when the path never covers the
    /// domain (as estimated: see [`Accuracy::cover_length`]).
    pub cover_length: Option<f64>,
    /// `Phi^2` of the path (docs/MATH.md section 2.3); `None` on grid domains.
    pub ergodic: Option<f64>,
    /// Heading changes above the threshold.
    pub turns: usize,
    /// Sum of all heading changes, in radians.
    pub turning_angle: f64,
    /// Error bounds (not serialised with the report).
    #[serde(skip)]
    pub accuracy: Accuracy,
}

fn invalid(name: &'static str, value: impl ToString, valid: &str) -> CoverageError {
    CoverageError::InvalidOption {
        name,
        value: value.to_string(),
        valid: valid.to_string(),
    }
}

/// Validated options: the measured length and the sorted levels.
struct Plan {
    l_end: f64,
    /// `(tau, length)` in the order given.
    points: Vec<(f64, f64)>,
    /// Distinct lengths, ascending, the last one `l_end`.
    levels: Vec<f64>,
}

fn plan(path: &Path, domain: &Domain, o: &CoverageOptions) -> Result<Plan, CoverageError> {
    let r = o.radius;
    if !(r.is_finite() && r > 0.0) {
        return Err(invalid("radius", r, "a finite sensor radius > 0"));
    }
    if !(o.accuracy.is_finite() && o.accuracy > 0.0) {
        return Err(invalid("accuracy", o.accuracy, "a finite error target > 0"));
    }
    if let Some(h) = o.pixel
        && !(h.is_finite() && h > 0.0)
    {
        return Err(invalid("pixel", h, "a finite pixel side > 0"));
    }
    if !(o.turn_threshold.is_finite() && o.turn_threshold >= 0.0) {
        return Err(invalid(
            "turn_threshold",
            o.turn_threshold,
            "an angle >= 0 in radians",
        ));
    }
    let l_end = match o.length {
        None => path.length(),
        Some(l) if !(l.is_finite() && l > 0.0) => {
            return Err(invalid("length", l, "a finite arc length > 0"));
        }
        Some(l) if l > path.length() => {
            return Err(crate::PathError::BeyondEnd {
                requested: l,
                available: path.length(),
            }
            .into());
        }
        Some(l) => l,
    };
    let area = domain.area();
    let tau_end = 2.0 * r * l_end / area;
    let taus: Vec<f64> = if o.taus.is_empty() {
        (1..=AUTO_TAUS)
            .map(|j| tau_end * j as f64 / AUTO_TAUS as f64)
            .collect()
    } else {
        o.taus.clone()
    };
    let mut points = Vec::with_capacity(taus.len());
    for &tau in &taus {
        if !(tau.is_finite() && tau >= 0.0) {
            return Err(invalid("tau", tau, "finite normalised lengths >= 0"));
        }
        let l = tau * area / (2.0 * r);
        // rounding of tau_end * j / n and back: a relative 1e-12 is the end
        if l > l_end * (1.0 + 1e-12) {
            return Err(CoverageError::TauBeyondEnd {
                tau,
                length: l,
                available: l_end,
                max_tau: tau_end,
            });
        }
        points.push((tau, l.min(l_end)));
    }
    let mut levels: Vec<f64> = points.iter().map(|p| p.1).collect();
    levels.push(l_end);
    levels.sort_by(f64::total_cmp);
    levels.dedup_by(|a, b| a <= b);
    Ok(Plan {
        l_end,
        points,
        levels,
    })
}

/// The automatic first pixel side: `r / 3` (so the pixel diagonal is about
/// `0.47 r`), and at least `2^21` pixels in the domain.
fn auto_pixel(r: f64, domain: &Domain) -> f64 {
    (r / 3.0).min((domain.area() / f64::from(1u32 << 21)).sqrt())
}

/// Measure `path` in `domain` with a sensor of radius `options.radius`
/// (docs/MATH.md section 8, docs/coverage.md).
///
/// ```
/// use ldc_coverage::{coverage, CoverageOptions, Domain, Path};
/// // One horizontal pass across the unit square at mid-height.
/// let path = Path::from_rows(&[0.0, 1.0], &[[0.0, 0.5], [1.0, 0.5]]).unwrap();
/// let opts = CoverageOptions { radius: 0.05, taus: vec![0.05, 0.1], ..Default::default() };
/// let rep = coverage(&path, &Domain::UnitSquare, &opts).unwrap();
/// // tau = 0.1 is the whole pass: a band 0.1 high, 2 r L = 0.1 (the end
/// // caps fall outside the square)
/// assert!((rep.coverage[1].fraction - 0.1).abs() < 1e-3);
/// assert!((rep.uncovered - 0.9).abs() < 1e-3);
/// assert_eq!(rep.cover_length, None);
/// assert_eq!(rep.turns, 0);
/// ```
pub fn coverage(
    path: &Path,
    domain: &Domain,
    options: &CoverageOptions,
) -> Result<CoverageReport, CoverageError> {
    path.check_inside(domain)?;
    let plan = plan(path, domain, options)?;
    let segs = path.prefix(plan.l_end);
    let meter = options.budget.start();
    let par = options.par;
    let (tally, acc) = par.install(|| refine(&segs, domain, options, &plan, &meter, par))??;
    let (n_turns, turning_angle) = turns(&segs, options.turn_threshold);
    let stops: Vec<f64> = plan.points.iter().map(|p| p.1).collect();
    let shape = Shape {
        ergodic: ergodic(&segs, domain, options.modes, par)?,
        turns: n_turns,
        turning_angle,
        share_errors: match domain {
            Domain::Floor(map) => share_errors(map, &segs, &stops)
                .into_iter()
                .map(Some)
                .collect(),
            _ => vec![None; stops.len()],
        },
    };
    Ok(assemble(domain, options, &plan, &tally, acc, shape))
}

/// The raster passes: the first at the automatic (or given) pixel, then
/// finer ones while the error bound exceeds the target and the budget
/// lasts.
fn refine(
    segs: &[Segment],
    domain: &Domain,
    o: &CoverageOptions,
    plan: &Plan,
    meter: &Meter,
    par: Par,
) -> Result<(Tally, Accuracy), CoverageError> {
    let mut h = o.pixel.unwrap_or_else(|| auto_pixel(o.radius, domain));
    let one = |h: f64, pass: usize| -> Result<(Tally, Accuracy), CoverageError> {
        let pixels = domain.pixel_count(h);
        if pixels > MAX_PIXELS as u128 {
            return Err(CoverageError::TooManyPixels {
                pixels,
                pixel: h,
                max: MAX_PIXELS,
            });
        }
        let grid = domain.pixel_grid(h);
        let pass_run = Pass {
            segs,
            grid,
            radius: o.radius,
            levels: &plan.levels,
            seed: o.seed,
        };
        let (tally, work) =
            pass_run
                .run(par.is_parallel(), meter)
                .map_err(|i| CoverageError::Budget {
                    stop: i.stop,
                    done: i.done,
                    total: i.total,
                })?;
        let acc = accuracy(&tally, plan, o.accuracy, grid.pixel, pass, work);
        Ok((tally, acc))
    };
    // the first pass must finish; a later one that cannot keeps the last
    let mut best = one(h, 1)?;
    for pass in 2..=MAX_PASSES {
        if best.1.met || o.pixel.is_some() {
            break;
        }
        let worst = best
            .1
            .coverage
            .iter()
            .chain([&best.1.uncovered])
            .map(|b| b.error)
            .fold(0.0, f64::max);
        // the probabilistic bound scales like h^(3/2), the certified one
        // like h: aim at the target with the slower rate
        h *= (0.9 * o.accuracy / worst).clamp(0.3, 0.7);
        match one(h, pass) {
            Ok(next) => best = next,
            Err(_) => break,
        }
    }
    Ok(best)
}

/// `ln(2 / alpha)` for one of `quantities` bounds sharing the failure
/// probability.
fn log_term(quantities: usize) -> f64 {
    (2.0 * quantities as f64 / FAILURE_PROBABILITY).ln()
}

/// The bounds of a pass (docs/coverage.md, section Accuracy).
fn accuracy(
    t: &Tally,
    plan: &Plan,
    target: f64,
    pixel: [f64; 2],
    passes: usize,
    work: u64,
) -> Accuracy {
    let n = t.pixels as f64;
    let quantities = plan.levels.len() + 1;
    let lg = log_term(quantities);
    let level = |j: usize| -> (f64, Bound) {
        let est = Tally::reached(&t.est, j) as f64 / n;
        let (sure, maybe) = (Tally::reached(&t.hi, j), Tally::reached(&t.lo, j));
        let (lower, upper) = (sure as f64 / n, maybe as f64 / n);
        let half_width = ((maybe - sure) as f64 * lg / 2.0).sqrt() / n;
        let span = (est - lower).max(upper - est);
        (
            est,
            Bound {
                lower,
                upper,
                half_width,
                error: half_width.min(span),
            },
        )
    };
    let index = |l: f64| plan.levels.partition_point(|&x| x < l);
    let coverage: Vec<Bound> = plan
        .points
        .iter()
        .map(|&(_, l)| level(index(l)).1)
        .collect();
    let b_end = level(plan.levels.len() - 1).1;
    let uncovered = Bound {
        lower: 1.0 - b_end.upper,
        upper: 1.0 - b_end.lower,
        ..b_end
    };
    let e_est = t.sum_est.value().to_f64() / n;
    let (e_lo, e_hi) = (t.sum_lo.value().to_f64() / n, t.sum_hi.value().to_f64() / n);
    let e_hw = (t.sum_range2.value().to_f64() * lg / 2.0).sqrt() / n;
    let expected_detection_length = Bound {
        lower: e_lo,
        upper: e_hi,
        half_width: e_hw,
        error: e_hw.min((e_est - e_lo).max(e_hi - e_est)),
    };
    let met = coverage
        .iter()
        .chain([&uncovered])
        .all(|b| b.error <= target);
    Accuracy {
        pixel,
        pixels: t.pixels,
        passes,
        target,
        met,
        coverage,
        uncovered,
        expected_detection_length,
        cover_length: CoverBounds {
            lower: t.max_est,
            upper: t.max_hi,
        },
        work,
    }
}

/// The measures that do not come from the raster.
struct Shape {
    ergodic: Option<f64>,
    turns: usize,
    turning_angle: f64,
    /// At each of the plan's points, in order.
    share_errors: Vec<Option<f64>>,
}

fn assemble(
    domain: &Domain,
    o: &CoverageOptions,
    plan: &Plan,
    t: &Tally,
    accuracy: Accuracy,
    shape: Shape,
) -> CoverageReport {
    let n = t.pixels as f64;
    let index = |l: f64| plan.levels.partition_point(|&x| x < l);
    let coverage = plan
        .points
        .iter()
        .zip(&shape.share_errors)
        .map(|(&(tau, length), &share_error)| CoveragePoint {
            tau,
            length,
            fraction: Tally::reached(&t.est, index(length)) as f64 / n,
            share_error,
        })
        .collect();
    let reached_end = Tally::reached(&t.est, plan.levels.len() - 1);
    CoverageReport {
        length: plan.l_end,
        radius: o.radius,
        area: domain.area(),
        coverage,
        expected_detection_length: t.sum_est.value().to_f64() / n,
        uncovered: (t.pixels - reached_end) as f64 / n,
        cover_length: t.max_est.is_finite().then_some(t.max_est),
        ergodic: shape.ergodic,
        turns: shape.turns,
        turning_angle: shape.turning_angle,
        accuracy,
    }
}
