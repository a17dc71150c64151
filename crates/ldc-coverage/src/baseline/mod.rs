//! Baseline coverage patterns (docs/MATH.md section 8, docs/coverage.md
//! section Baselines), each a [`Path`] at unit speed in the curve contract.
//!
//! The planned patterns (boustrophedon, spiral, Hilbert) are laid out for a
//! sensor of radius `R` and cover the rectangle at their natural end; the
//! random walk and SMC go on for ever and only approach coverage. Every
//! pattern stops at arc length `length` exactly (its last segment cut
//! there), or at its natural end if that comes first: the returned path's
//! [`Path::length`] says which.

mod bounce;
mod builder;
mod gilbert;
mod planned;
mod reflect;
mod smc;
mod walk;

use crate::domain::{Domain, Rect};
use crate::error::BaselineError;
use crate::path::Path;
use builder::Builder;
use ldc_core::{Budget, Stop};
use std::f64::consts::{FRAC_1_SQRT_2, SQRT_2};

/// A baseline pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pattern {
    /// Parallel passes `2R` apart along x, joined along the walls.
    Boustrophedon,
    /// A square spiral inwards with spacing
    /// [`BaselineOptions::spiral_spacing`]` * R`.
    Spiral,
    /// A generalised Hilbert curve through the centres of cells at most
    /// [`BaselineOptions::hilbert_cell`]` * R` wide.
    Hilbert,
    /// Exponential runs with uniform headings, reflecting at the walls.
    RandomWalk,
    /// Spectral Multiscale Coverage (Mathew and Mezic 2011).
    Smc,
    /// Straight until an obstacle, then a uniformly random heading into
    /// free space (the cheapest vacuum robots); floor plans and rectangles.
    RandomBounce,
}

impl Pattern {
    /// Every pattern.
    pub const ALL: [Pattern; 6] = [
        Pattern::Boustrophedon,
        Pattern::Spiral,
        Pattern::Hilbert,
        Pattern::RandomWalk,
        Pattern::Smc,
        Pattern::RandomBounce,
    ];

    /// The pattern's name: `boustrophedon`, `spiral`, `hilbert`,
    /// `random-walk`, `smc`.
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Boustrophedon => "boustrophedon",
            Pattern::Spiral => "spiral",
            Pattern::Hilbert => "hilbert",
            Pattern::RandomWalk => "random-walk",
            Pattern::Smc => "smc",
            Pattern::RandomBounce => "random-bounce",
        }
    }

    /// The pattern of a name (as [`Pattern::name`]).
    pub fn parse(name: &str) -> Option<Pattern> {
        Pattern::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Whether the pattern is planned for the radius and ends by itself.
    pub fn is_planned(self) -> bool {
        matches!(
            self,
            Pattern::Boustrophedon | Pattern::Spiral | Pattern::Hilbert
        )
    }
}

/// Options of [`baseline`].
#[derive(Clone, Debug)]
pub struct BaselineOptions {
    /// Sensor radius `R` the pattern is planned for (> 0); SMC's default
    /// step is `R / 4`.
    pub radius: f64,
    /// Stop at this arc length; `inf` (the default) means the natural end,
    /// which the random walk and SMC do not have.
    pub length: f64,
    /// Seed of the random walk.
    pub seed: u64,
    /// Mean run length of the random walk (default 0.1).
    pub run_mean: f64,
    /// SMC time step (default `R / 4`).
    pub smc_step: Option<f64>,
    /// SMC modes per axis `K` (`k_i in 0..K`, default 10).
    pub modes: usize,
    /// Hilbert cells are at most `hilbert_cell * R` wide (default `sqrt 2`:
    /// each cell then lies in its centre's footprint, so the curve covers;
    /// 2 gives the swath-wide grid, which leaves gaps at the turns).
    pub hilbert_cell: f64,
    /// Spiral rings are `spiral_spacing * R` apart (default `1 + 1/sqrt 2`:
    /// the largest spacing whose corners are covered; 2 gives the
    /// swath-wide spiral, which leaves gaps at the corners of the inner
    /// rings).
    pub spiral_spacing: f64,
    /// Limits; one unit of work is one run (random walk) or one step (SMC).
    pub budget: Budget,
}

impl Default for BaselineOptions {
    fn default() -> Self {
        BaselineOptions {
            radius: 0.05,
            length: f64::INFINITY,
            seed: 0,
            run_mean: 0.1,
            smc_step: None,
            modes: 10,
            hilbert_cell: SQRT_2,
            spiral_spacing: 1.0 + FRAC_1_SQRT_2,
            budget: Budget::default(),
        }
    }
}

fn invalid(name: &'static str, value: impl ToString, valid: &str) -> BaselineError {
    BaselineError::InvalidOption {
        name,
        value: value.to_string(),
        valid: valid.to_string(),
    }
}

fn positive(name: &'static str, v: f64) -> Result<f64, BaselineError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(invalid(name, v, "a finite value > 0"))
    }
}

/// The baseline `pattern` in `domain` (rectangles and the unit square;
/// floor plans for the boustrophedon; docs/coverage.md, section Baselines,
/// says where each one starts).
///
/// ```
/// use ldc_coverage::{baseline, BaselineOptions, Domain, Pattern};
/// let o = BaselineOptions { radius: 0.05, ..Default::default() };
/// // ten passes of length 1 and nine steps of 0.1 along the walls
/// let b = baseline(Pattern::Boustrophedon, &o, &Domain::UnitSquare).unwrap();
/// assert!((b.length() - 10.9).abs() < 1e-12);
/// // the random walk needs a length
/// assert!(baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).is_err());
/// let o = BaselineOptions { length: 3.0, ..o };
/// let w = baseline(Pattern::RandomWalk, &o, &Domain::UnitSquare).unwrap();
/// assert!((w.length() - 3.0).abs() < 1e-12);
/// ```
pub fn baseline(
    pattern: Pattern,
    options: &BaselineOptions,
    domain: &Domain,
) -> Result<Path, BaselineError> {
    let o = options;
    let r = positive("radius", o.radius)?;
    if o.length.is_nan() || o.length <= 0.0 {
        return Err(invalid(
            "length",
            o.length,
            "an arc length > 0 (inf: the natural end)",
        ));
    }
    if !pattern.is_planned() && o.length.is_infinite() {
        return Err(invalid(
            "length",
            o.length,
            "a finite arc length (the random walk and SMC have no natural end)",
        ));
    }
    if let (Pattern::Boustrophedon, Domain::Floor(map)) = (pattern, domain) {
        return floor_boustrophedon(map, r, o);
    }
    if pattern == Pattern::RandomBounce {
        return random_bounce(domain, o);
    }
    let Some(rect) = domain.as_rect() else {
        return Err(BaselineError::UnsupportedDomain {
            pattern: pattern.name(),
            domain: domain.to_string(),
        });
    };
    let meter = o.budget.start();
    let stopped = |stop: Stop, b: &Builder| BaselineError::Budget {
        pattern: pattern.name(),
        stop,
        reached: b.length(),
        length: o.length,
    };
    let (lo, [w, h]) = (rect.lo(), rect.size());
    let centre = [lo[0] + 0.5 * w, lo[1] + 0.5 * h];
    match pattern {
        Pattern::Boustrophedon => {
            let mut b = Builder::new([lo[0], lo[1] + planned::pass_heights(h, r)[0]], o.length);
            planned::boustrophedon(&mut b, &rect, r);
            b.finish()
        }
        Pattern::Spiral => {
            if 2.0 * r / SQRT_2 >= w.min(h) {
                return Err(invalid(
                    "radius",
                    r,
                    &format!("R < min(W, H) / sqrt2 = {} for a spiral", w.min(h) / SQRT_2),
                ));
            }
            let d = positive("spiral_spacing", o.spiral_spacing)? * r;
            let mut b = Builder::new(planned::spiral_start(&rect, r, d), o.length);
            planned::spiral(&mut b, &rect, r, d);
            b.finish()
        }
        Pattern::Hilbert => hilbert(&rect, r, o),
        Pattern::RandomWalk => {
            let mean = positive("run_mean", o.run_mean)?;
            let mut b = Builder::new(centre, o.length);
            walk::random_walk(&mut b, &rect, mean, o.seed, &meter).map_err(|s| stopped(s, &b))?;
            b.finish()
        }
        Pattern::Smc => {
            let dt = positive("smc_step", o.smc_step.unwrap_or(0.25 * r))?;
            if o.modes == 0 || o.modes > 64 {
                return Err(invalid("modes", o.modes, "1 to 64 modes per axis"));
            }
            let mut b = Builder::new(centre, o.length);
            smc::smc(&mut b, &rect, o.modes, dt, &meter).map_err(|s| stopped(s, &b))?;
            b.finish()
        }
        Pattern::RandomBounce => random_bounce(domain, o),
    }
}

/// The random bounce (module `bounce`) on a floor plan, or on a rectangle
/// as a one-cell map.
fn random_bounce(domain: &Domain, o: &BaselineOptions) -> Result<Path, BaselineError> {
    let map = match domain {
        Domain::Floor(m) => m.clone(),
        d => {
            let r = d.bbox();
            let [w, h] = r.size();
            // a square is a one-cell map; other rectangles have no exact
            // grid of square cells
            if (w - h).abs() > 1e-12 * w.max(h) {
                return Err(BaselineError::UnsupportedDomain {
                    pattern: Pattern::RandomBounce.name(),
                    domain: d.to_string(),
                });
            }
            ldc_floor::FloorMap::new(r.lo(), w, 1, 1, vec![true]).map_err(|e| {
                BaselineError::UnsupportedDomain {
                    pattern: Pattern::RandomBounce.name(),
                    domain: e.to_string(),
                }
            })?
        }
    };
    let (i, j) = map.first_free_cell();
    let meter = o.budget.start();
    let mut b = Builder::new(map.centre(i, j), o.length);
    bounce::random_bounce(&mut b, &map, o.seed, &meter).map_err(|stop| BaselineError::Budget {
        pattern: Pattern::RandomBounce.name(),
        stop,
        reached: b.length(),
        length: o.length,
    })?;
    b.finish()
}

/// The boustrophedon of a floor plan: `ldc_floor::boustrophedon` (free
/// space cut into rectangles of free cells, each swept by wall-to-wall
/// passes at most `2R` apart, joined by shortest paths in free space),
/// stopped at the length.
fn floor_boustrophedon(
    map: &ldc_floor::FloorMap,
    r: f64,
    o: &BaselineOptions,
) -> Result<Path, BaselineError> {
    let plan = ldc_floor::boustrophedon(
        map,
        &ldc_floor::PlanOptions {
            radius: r,
            budget: o.budget.clone(),
            ..Default::default()
        },
    )?;
    let mut b = Builder::new(plan.vertices[0], o.length);
    for &v in &plan.vertices[1..] {
        if !b.line_to(v) {
            break;
        }
    }
    b.finish()
}

/// The Hilbert baseline: a `ceil(W / (f R)) x ceil(H / (f R))` grid (at
/// least two cells), the path through the cell centres in gilbert order,
/// from the lower-left cell.
fn hilbert(rect: &Rect, r: f64, o: &BaselineOptions) -> Result<Path, BaselineError> {
    let f = positive("hilbert_cell", o.hilbert_cell)?;
    let (lo, [w, h]) = (rect.lo(), rect.size());
    let cells = |side: f64| (side / (f * r)).ceil().max(1.0);
    let (mut nx, ny) = (cells(w), cells(h));
    if nx * ny > 1e8 {
        return Err(invalid(
            "radius",
            r,
            "a radius giving at most 1e8 Hilbert cells",
        ));
    }
    if nx * ny < 2.0 {
        nx = 2.0;
    }
    let (nx, ny) = (nx as usize, ny as usize);
    let (cw, ch) = (w / nx as f64, h / ny as f64);
    let centre =
        |(i, j): (usize, usize)| [lo[0] + (i as f64 + 0.5) * cw, lo[1] + (j as f64 + 0.5) * ch];
    let order = gilbert::gilbert(nx, ny);
    let mut b = Builder::new(centre(order[0]), o.length);
    for &c in &order[1..] {
        if !b.line_to(centre(c)) {
            break;
        }
    }
    b.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_errors() {
        for p in Pattern::ALL {
            assert_eq!(Pattern::parse(p.name()), Some(p));
        }
        assert_eq!(Pattern::parse("lawnmower"), None);
        let o = BaselineOptions::default();
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = baseline(
                Pattern::Boustrophedon,
                &BaselineOptions {
                    radius: bad,
                    ..o.clone()
                },
                &Domain::UnitSquare,
            );
            assert!(
                matches!(e, Err(BaselineError::InvalidOption { name: "radius", .. })),
                "{bad}"
            );
        }
        let map = ldc_floor::FloorMap::from_text("..\n", &Default::default()).unwrap();
        assert!(matches!(
            baseline(Pattern::Spiral, &o, &Domain::Floor(map)),
            Err(BaselineError::UnsupportedDomain { .. })
        ));
        let smc = BaselineOptions {
            length: 1.0,
            modes: 0,
            ..o.clone()
        };
        assert!(baseline(Pattern::Smc, &smc, &Domain::UnitSquare).is_err());
        // a work budget of 1 stops the walk at its 1024th run
        let w = BaselineOptions {
            length: 1e6,
            budget: Budget::work(1),
            ..o
        };
        assert!(matches!(
            baseline(Pattern::RandomWalk, &w, &Domain::UnitSquare),
            Err(BaselineError::Budget {
                stop: Stop::Work,
                ..
            })
        ));
    }
}
