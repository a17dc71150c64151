//! Fair curves on spaces: a built-in space, its solved reparametrisation
//! (paper Algorithm 1, MATH.md section 4) and a unit-cube curve with the
//! space's boundary rules, sampled at equal steps of *Riemannian* arc
//! length and returned in the original normalised parameters and in the
//! embedding.
//!
//! ```
//! use ldcurves::fair::FairCurve;
//! use ldcurves::metric::Torus;
//! let c = FairCurve::new(Torus::default(), None, None, false).unwrap();
//! let (p, x) = c.point(10.0).unwrap();
//! assert!(p.iter().all(|v| (0.0..=1.0).contains(v)));
//! assert!((x[2].abs()) <= 1.0 + 1e-12); // |b sin| <= b = 1
//! ```

use ldc_cube::{Boundary, CubeCurve, CubeError, Direction};
use ldc_fair::{FairError, FoldedArc, Reparam, SolveOptions};
use ldc_metric::{BuiltIn, MetricError, RolledPoint, Roller, Topology};
use nalgebra::SVector;
use thiserror::Error;

/// What can go wrong building or sampling a fair curve.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FairCurveError {
    /// The fairness solve failed (e.g. infeasible direction).
    #[error(transparent)]
    Fair(#[from] FairError),
    /// The unit-cube curve could not be built.
    #[error(transparent)]
    Cube(#[from] CubeError),
    /// The space or a point is invalid.
    #[error(transparent)]
    Metric(#[from] MetricError),
}

/// The boundary rule of a curve on an axis of the given topology.
pub fn rule_of(t: Topology) -> Boundary {
    match t {
        Topology::Periodic => Boundary::Wrap,
        Topology::Bounded => Boundary::Reflect,
    }
}

/// A curve on a built-in space: fair (reparametrised) or naive.
#[derive(Debug, Clone)]
pub struct FairCurve<M, const D: usize, const E: usize> {
    space: M,
    reparam: Option<Reparam<M, D>>,
    curve: CubeCurve<D>,
    arc: FoldedArc,
    axis: usize,
}

impl<M: BuiltIn<D, E> + Clone, const D: usize, const E: usize> FairCurve<M, D, E> {
    /// Build on `space` with direction `alpha` (default: the space's
    /// default direction) starting at `start` in original normalised
    /// parameters (default: the origin). `naive`: no reparametrisation (the
    /// cube curve drawn straight in the original parameters, to show the
    /// difference).
    pub fn new(
        space: M,
        alpha: Option<SVector<f64, D>>,
        start: Option<SVector<f64, D>>,
        naive: bool,
    ) -> Result<Self, FairCurveError> {
        let a = alpha.unwrap_or_else(|| space.default_direction());
        let dir = Direction::new(a)?;
        let rules = space.topology().map(rule_of);
        let axis = match space.dependence() {
            ldc_metric::Dependence::One(k) => k,
            _ => D - 1,
        };
        let start = start.unwrap_or_else(SVector::zeros);
        ldc_metric::check_point(&start)?;
        let (reparam, y0) = if naive {
            (None, start)
        } else {
            let r = Reparam::solve(&space, &a, &SolveOptions::default())?;
            let y0 = r.from_original(&start);
            (Some(r), y0)
        };
        let curve = CubeCurve::new(dir, rules)?.with_start(y0)?;
        let unit = curve.unit_direction();
        let arc = match &reparam {
            Some(r) => {
                let r = r.clone();
                FoldedArc::new(
                    move |w| r.speed(w, &unit),
                    rules_topology(rules[axis]),
                    y0[axis],
                    unit[axis],
                )?
            }
            None => {
                let sp = space.clone();
                FoldedArc::new(
                    move |w| {
                        let mut u = SVector::<f64, D>::zeros();
                        u[axis] = w.clamp(0.0, 1.0);
                        sp.speed(&u, &unit)
                    },
                    rules_topology(rules[axis]),
                    y0[axis],
                    unit[axis],
                )?
            }
        };
        Ok(FairCurve {
            space,
            reparam,
            curve,
            arc,
            axis,
        })
    }

    /// The solved reparametrisation (`None` for the naive curve).
    pub fn reparam(&self) -> Option<&Reparam<M, D>> {
        self.reparam.as_ref()
    }

    /// The underlying unit-cube curve (in the reparametrised coordinates).
    pub fn cube_curve(&self) -> &CubeCurve<D> {
        &self.curve
    }

    /// The space.
    pub fn space(&self) -> &M {
        &self.space
    }

    /// 0-based reparametrised axis.
    pub fn axis(&self) -> usize {
        self.axis
    }

    /// Riemannian length up to cube arc length `s`.
    pub fn length_at_cube_arc(&self, s: f64) -> f64 {
        self.arc.length(s)
    }

    /// Original normalised parameters at cube arc length `s`.
    pub fn params_at_cube_arc(&self, s: f64) -> SVector<f64, D> {
        let y = self.curve.position(s);
        match &self.reparam {
            Some(r) => r.to_original(&y),
            None => y,
        }
    }

    /// The point at Riemannian arc length `r`: original normalised
    /// parameters and the embedding.
    pub fn point(&self, r: f64) -> Result<(SVector<f64, D>, SVector<f64, E>), FairCurveError> {
        let s = self.arc.cube_arc(r)?;
        let p = self.params_at_cube_arc(s);
        Ok((p, self.space.embed(&p)))
    }
}

fn rules_topology(b: Boundary) -> Topology {
    match b {
        Boundary::Wrap => Topology::Periodic,
        Boundary::Reflect => Topology::Bounded,
    }
}

/// A geodesic on the surface of the unit cube by rolling (paper 5.1):
/// surface arc length equals plane arc length.
#[derive(Debug, Clone)]
pub struct RolledCurve {
    roller: Roller,
}

impl RolledCurve {
    /// Start at `start` in `[0,1]^2` on face 4 (`z = 0`) with direction `alpha`.
    pub fn new(alpha: [f64; 2], start: [f64; 2]) -> Result<Self, FairCurveError> {
        Ok(RolledCurve {
            roller: Roller::new(start, alpha)?,
        })
    }

    /// The point at arc length `s` (non-decreasing between calls).
    pub fn next_point(&mut self, s: f64) -> Result<RolledPoint, FairCurveError> {
        Ok(self.roller.at(s)?)
    }
}
