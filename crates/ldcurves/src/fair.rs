//! Fair curves on spaces: a space (any [`Metric`], built-in or the
//! caller's own), its solved reparametrisation (paper Algorithm 1,
//! docs/MATH.md section 4) and a unit-cube curve with the space's boundary
//! rules, sampled at equal steps of *Riemannian* arc length and returned in
//! the original normalised parameters (and in the embedding, when the space
//! has one).
//!
//! ```
//! use ldcurves::fair::FairCurve;
//! use ldcurves::metric::Torus;
//! let c = FairCurve::builder(Torus::default()).build().unwrap();
//! let (p, x) = c.point(10.0).unwrap();
//! assert!(p.iter().all(|v| (0.0..=1.0).contains(v)));
//! assert!((x[2].abs()) <= 1.0 + 1e-12); // |b sin| <= b = 1
//! // The same space, drawn naively (no reparametrisation), from a start point.
//! let n = FairCurve::builder(Torus::default())
//!     .start(nalgebra::SVector::from([0.5, 0.25]))
//!     .naive(true)
//!     .build()
//!     .unwrap();
//! assert!(n.reparam().is_none());
//! ```

use ldc_cube::{CubeCurve, CubeError, Direction};
use ldc_fair::{FairError, FoldedArc, Reparam, SolveOptions};
use ldc_metric::metric::check_dependence;
use ldc_metric::{Dependence, Embedding, Metric, MetricError, RolledPoint, Roller};
use nalgebra::{SMatrix, SVector};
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
    /// The metric depends on several coordinates: the one-coordinate
    /// reparametrisation does not apply.
    #[error("{space}: the metric depends on several coordinates, so a length-fair curve by the one-coordinate reparametrisation (docs/MATH.md section 4) does not exist; use a metric that depends on one coordinate, the length-fair spectral solver for several coordinates (docs/MATH.md section 7.2), or a time-fair curve by transport (section 7.1)")]
    SeveralCoordinates {
        /// The space.
        space: String,
    },
}

/// How a curve's cube coordinates `y` map to the space's parameters `u`:
/// the seam where the constructions of docs/MATH.md section 7 slot in
/// (time-fair transport `u = T(y)`, the spectral length-fair map
/// `u = y + e_k f(y)`), each with its map, inverse and Jacobian.
trait CubeMap<const D: usize> {
    /// `u(y)`.
    fn to_original(&self, y: &SVector<f64, D>) -> SVector<f64, D>;
    /// `y(u)`, the inverse.
    fn to_cube(&self, u: &SVector<f64, D>) -> SVector<f64, D>;
    /// `du/dy` at `y`.
    fn jacobian(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D>;
    /// Riemannian speed `|J(y) v|_g(u(y))` of a cube velocity `v` at `y`.
    fn speed<M: Metric<D>>(&self, space: &M, y: &SVector<f64, D>, v: &SVector<f64, D>) -> f64 {
        space.speed(&self.to_original(y), &(self.jacobian(y) * v))
    }
}

/// The maps a [`FairCurve`] can use.
#[derive(Debug, Clone)]
enum Reparametrisation<M, const D: usize> {
    /// `u = y`: the naive curve.
    Identity,
    /// `u_k = h(y_k)` and the shear (docs/MATH.md sections 4, 5).
    OneCoordinate(Reparam<M, D>),
}

impl<M: Metric<D> + Clone, const D: usize> CubeMap<D> for Reparametrisation<M, D> {
    fn to_original(&self, y: &SVector<f64, D>) -> SVector<f64, D> {
        match self {
            Reparametrisation::Identity => *y,
            Reparametrisation::OneCoordinate(r) => r.to_original(y),
        }
    }

    fn to_cube(&self, u: &SVector<f64, D>) -> SVector<f64, D> {
        match self {
            Reparametrisation::Identity => *u,
            Reparametrisation::OneCoordinate(r) => r.from_original(u),
        }
    }

    fn jacobian(&self, y: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        match self {
            Reparametrisation::Identity => SMatrix::identity(),
            Reparametrisation::OneCoordinate(r) => r.jacobian(y),
        }
    }
}

/// What the curve's parameter is. A length-fair curve is sampled by
/// Riemannian arc length; a time-fair one (docs/MATH.md section 7.1) would
/// be sampled by its cube arc length (the time) and carry a speed profile.
#[derive(Debug, Clone)]
enum Clock {
    /// Riemannian arc length, exact through the folded arc-length table
    /// (the speed depends on the reparametrised coordinate only).
    Riemannian(FoldedArc),
}

impl Clock {
    /// Cube arc length at the curve parameter `r`.
    fn cube_arc(&self, r: f64) -> Result<f64, FairError> {
        match self {
            Clock::Riemannian(arc) => arc.cube_arc(r),
        }
    }

    /// Riemannian length up to cube arc length `s`.
    fn length(&self, s: f64) -> f64 {
        match self {
            Clock::Riemannian(arc) => arc.length(s),
        }
    }
}

/// Builder of a [`FairCurve`] (see [`FairCurve::builder`]).
#[derive(Debug, Clone)]
pub struct FairCurveBuilder<M, const D: usize> {
    space: M,
    direction: Option<SVector<f64, D>>,
    start: Option<SVector<f64, D>>,
    naive: bool,
    solve: SolveOptions,
}

impl<M: Metric<D> + Clone, const D: usize> FairCurveBuilder<M, D> {
    /// The direction in normalised coordinates (default: the generalised
    /// golden direction [`Direction::golden`]; some spaces need a gentler
    /// slope along their reparametrised axis, see `default_direction` of the
    /// built-in spaces).
    pub fn direction(mut self, a: SVector<f64, D>) -> Self {
        self.direction = Some(a);
        self
    }

    /// The start point in the original normalised parameters (default: the
    /// origin).
    pub fn start(mut self, u: SVector<f64, D>) -> Self {
        self.start = Some(u);
        self
    }

    /// `true`: no reparametrisation (the cube curve drawn straight in the
    /// original parameters, to show the difference). Default `false`.
    pub fn naive(mut self, naive: bool) -> Self {
        self.naive = naive;
        self
    }

    /// Options of the fairness solve.
    pub fn solve_options(mut self, opts: SolveOptions) -> Self {
        self.solve = opts;
        self
    }

    /// Check the space and the direction, solve, and build the curve.
    pub fn build(self) -> Result<FairCurve<M, D>, FairCurveError> {
        let space = self.space;
        check_dependence(&space)?;
        let axis = match space.dependence() {
            Dependence::One(k) => k,
            Dependence::Constant => D - 1,
            Dependence::Several => {
                return Err(FairCurveError::SeveralCoordinates {
                    space: space.describe(),
                })
            }
        };
        let dir = match self.direction {
            Some(a) => Direction::new(a)?,
            None => Direction::golden(),
        };
        let a = *dir.vector();
        let rules = space.boundaries();
        let start = self.start.unwrap_or_else(SVector::zeros);
        ldc_metric::check_point(&start)?;
        let map = if self.naive {
            Reparametrisation::Identity
        } else {
            Reparametrisation::OneCoordinate(Reparam::solve(&space, &a, &self.solve)?)
        };
        let y0 = map.to_cube(&start);
        let curve = CubeCurve::new(dir, rules)?.with_start(y0)?;
        let unit = curve.unit_direction();
        // The Riemannian speed of the cube curve depends on y_k only
        // (docs/MATH.md section 4), so its arc length is a folded table.
        let rho = {
            let (map, space) = (map.clone(), space.clone());
            move |w: f64| {
                let mut y = SVector::<f64, D>::zeros();
                y[axis] = w.clamp(0.0, 1.0);
                map.speed(&space, &y, &unit)
            }
        };
        let clock = Clock::Riemannian(FoldedArc::new(rho, rules[axis], y0[axis], unit[axis])?);
        Ok(FairCurve {
            space,
            map,
            curve,
            clock,
            axis,
        })
    }
}

/// A curve on a space: fair (reparametrised) or naive, sampled by
/// Riemannian arc length.
///
/// Any [`Metric`] works, including the caller's own types; the embedding is
/// optional ([`FairCurve::point`] needs `M: Embedding<D, E>`,
/// [`FairCurve::params`] does not). The metric must depend on one
/// coordinate (or none); a [`Dependence::Several`] metric is a typed error.
#[derive(Debug, Clone)]
pub struct FairCurve<M, const D: usize> {
    space: M,
    map: Reparametrisation<M, D>,
    curve: CubeCurve<D>,
    clock: Clock,
    axis: usize,
}

impl<M: Metric<D> + Clone, const D: usize> FairCurve<M, D> {
    /// Start building a curve on `space` (golden direction, origin, fair).
    pub fn builder(space: M) -> FairCurveBuilder<M, D> {
        FairCurveBuilder {
            space,
            direction: None,
            start: None,
            naive: false,
            solve: SolveOptions::default(),
        }
    }

    /// The solved reparametrisation (`None` for the naive curve).
    pub fn reparam(&self) -> Option<&Reparam<M, D>> {
        match &self.map {
            Reparametrisation::OneCoordinate(r) => Some(r),
            Reparametrisation::Identity => None,
        }
    }

    /// The underlying unit-cube curve (in the reparametrised coordinates).
    pub fn cube_curve(&self) -> &CubeCurve<D> {
        &self.curve
    }

    /// The space.
    pub fn space(&self) -> &M {
        &self.space
    }

    /// 0-based axis whose coordinate the reparametrisation changes.
    pub fn axis(&self) -> usize {
        self.axis
    }

    /// Riemannian length up to cube arc length `s`.
    pub fn length_at_cube_arc(&self, s: f64) -> f64 {
        self.clock.length(s)
    }

    /// Riemannian speed per unit cube arc length at cube arc length `s`
    /// (`|J(y) y'|_g`, `y'` the cube curve's unit velocity).
    pub fn speed_at_cube_arc(&self, s: f64) -> f64 {
        let y = self.curve.position(s);
        self.map
            .speed(&self.space, &y, &self.curve.unit_direction())
    }

    /// Original normalised parameters at cube arc length `s`.
    pub fn params_at_cube_arc(&self, s: f64) -> SVector<f64, D> {
        self.map.to_original(&self.curve.position(s))
    }

    /// Original normalised parameters at Riemannian arc length `r >= 0`.
    pub fn params(&self, r: f64) -> Result<SVector<f64, D>, FairCurveError> {
        let s = self.clock.cube_arc(r)?;
        Ok(self.params_at_cube_arc(s))
    }

    /// Parameters at the midpoints `(i + 1/2) ds`, `i = 0..n`, of `n`
    /// equal steps of Riemannian arc length (the samples whose fraction in a
    /// region is a Riemann sum of the length fraction, see
    /// [`ldc_fair::measure`]).
    pub fn midpoint_samples(
        &self,
        n: usize,
        ds: f64,
    ) -> Result<Vec<SVector<f64, D>>, FairCurveError> {
        if !(ds > 0.0 && ds.is_finite()) {
            return Err(FairError::Argument {
                what: "sample step",
                value: ds,
                valid: "must be finite and > 0",
            }
            .into());
        }
        (0..n).map(|i| self.params((i as f64 + 0.5) * ds)).collect()
    }

    /// Original normalised parameters and the embedding at Riemannian arc
    /// length `r >= 0`.
    pub fn point<const E: usize>(
        &self,
        r: f64,
    ) -> Result<(SVector<f64, D>, SVector<f64, E>), FairCurveError>
    where
        M: Embedding<D, E>,
    {
        let p = self.params(r)?;
        Ok((p, self.space.embed(&p)))
    }
}

/// A geodesic on the surface of the unit cube by rolling (paper 5.1):
/// surface arc length equals plane arc length.
///
/// ```
/// use ldcurves::fair::RolledCurve;
/// let mut c = RolledCurve::builder().direction([1.0, 0.5]).start([0.2, 0.1]).build().unwrap();
/// // Before the first edge the cube stands on face 4 (z = 0) and the
/// // contact point is the plane point.
/// let p = c.next_point(0.5).unwrap();
/// let u = 0.5 / 1.25_f64.sqrt();
/// assert!((p.point[0] - (0.2 + u)).abs() < 1e-12 && (p.point[1] - (0.1 + 0.5 * u)).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct RolledCurve {
    roller: Roller,
}

/// Builder of a [`RolledCurve`]: named direction and start, so the two
/// `[f64; 2]` values cannot be swapped.
#[derive(Debug, Clone, Copy)]
pub struct RolledCurveBuilder {
    direction: Option<[f64; 2]>,
    start: [f64; 2],
}

impl RolledCurveBuilder {
    /// The direction of the line in the plane (default: golden, `(1, (sqrt5 - 1)/2)`).
    pub fn direction(mut self, a: [f64; 2]) -> Self {
        self.direction = Some(a);
        self
    }

    /// The start point in `[0,1]^2` of face 4 (`z = 0`; default the origin).
    pub fn start(mut self, x: [f64; 2]) -> Self {
        self.start = x;
        self
    }

    /// Check and build.
    pub fn build(self) -> Result<RolledCurve, FairCurveError> {
        let a = self
            .direction
            .unwrap_or_else(|| [1.0, Direction::<2>::golden().vector()[1]]);
        Ok(RolledCurve {
            roller: Roller::new(self.start, a)?,
        })
    }
}

impl RolledCurve {
    /// Start building (golden direction from the origin).
    pub fn builder() -> RolledCurveBuilder {
        RolledCurveBuilder {
            direction: None,
            start: [0.0, 0.0],
        }
    }

    /// The point at arc length `s` (non-decreasing between calls).
    pub fn next_point(&mut self, s: f64) -> Result<RolledPoint, FairCurveError> {
        Ok(self.roller.at(s)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ldc_metric::{Arm3, Boundary, Terrain, Torus};

    // The rolled curve takes a direction and a start by name. Before the
    // first grid line the cube stands on face 4 and the contact point is the
    // plane point start + s unit(direction) (computed here independently);
    // with start and direction swapped the curve is a different one.
    #[test]
    fn rolled_curve_direction_and_start_are_not_swapped() {
        let (start, dir): ([f64; 2], [f64; 2]) = ([0.1, 0.7], [1.0, 0.2]);
        let n = dir[0].hypot(dir[1]);
        let mut c = RolledCurve::builder()
            .direction(dir)
            .start(start)
            .build()
            .unwrap();
        for s in [0.0, 0.2, 0.5, 0.8] {
            let p = c.next_point(s).unwrap();
            assert_eq!((p.face, p.cell), (4, [0, 0]));
            let want = [start[0] + s * dir[0] / n, start[1] + s * dir[1] / n, 0.0];
            for i in 0..3 {
                assert!(
                    (p.point[i] - want[i]).abs() < 1e-12,
                    "s {s}: {p:?} vs {want:?}"
                );
            }
        }
        // After the first crossing (x = 1 at s = 0.9 n) the cube has rolled
        // over the edge x = 1 onto face 1 (x = 1 of the body).
        let p = c.next_point(0.95 * n).unwrap();
        assert_eq!((p.face, p.cell), (1, [1, 0]));
        // Swapped, the start (1, 0.2) lies on the edge and the curve differs.
        let mut w = RolledCurve::builder()
            .direction(start)
            .start(dir)
            .build()
            .unwrap();
        let q = w.next_point(0.5).unwrap();
        let mut c = RolledCurve::builder()
            .direction(dir)
            .start(start)
            .build()
            .unwrap();
        assert!((c.next_point(0.5).unwrap().point[0] - q.point[0]).abs() > 0.1);
        assert!(RolledCurve::builder().start([1.5, 0.0]).build().is_err());
        assert!(RolledCurve::builder()
            .direction([0.0, 0.0])
            .build()
            .is_err());
    }

    // The builder's defaults and options: golden direction, origin, fair;
    // a start point is honoured; naive skips the solve.
    #[test]
    fn builder_defaults_and_options() {
        let c = FairCurve::builder(Torus::default()).build().unwrap();
        assert_eq!(
            c.cube_curve().direction().vector(),
            Direction::<2>::golden().vector()
        );
        assert!(c.reparam().is_some() && c.axis() == 1);
        assert_eq!(c.cube_curve().rules(), &[Boundary::Wrap; 2]);
        let p = c.params(0.0).unwrap();
        assert!(p.norm() < 1e-12, "{p}");
        let start = SVector::from([0.3, 0.6]);
        let c = FairCurve::builder(Torus::default())
            .direction(SVector::from([1.0, 0.3]))
            .start(start)
            .build()
            .unwrap();
        assert!((c.params(0.0).unwrap() - start).norm() < 1e-12);
        let n = FairCurve::builder(Torus::default())
            .start(start)
            .naive(true)
            .build()
            .unwrap();
        assert!(n.reparam().is_none());
        assert!((n.params_at_cube_arc(0.0) - start).norm() < 1e-15);
        // too steep along the reparametrised axis: the solve's typed error
        let e = FairCurve::builder(Torus::default())
            .direction(SVector::from([1.0, 1.5]))
            .build()
            .unwrap_err();
        assert!(
            matches!(e, FairCurveError::Fair(FairError::Infeasible { .. })),
            "{e}"
        );
        assert!(FairCurve::builder(Torus::default())
            .start(SVector::from([0.3, 1.2]))
            .build()
            .is_err());
        assert!(c.midpoint_samples(3, 0.0).is_err());
        assert_eq!(c.midpoint_samples(3, 0.1).unwrap().len(), 3);
    }

    // The speed along the curve: the derivative of the Riemannian length
    // (central differences of the exact length table) and, for the naive
    // curve, the closed form sqrt(a^T g a) of the unit direction.
    #[test]
    fn speed_is_the_derivative_of_the_length() {
        for naive in [false, true] {
            let c = FairCurve::builder(Torus::default())
                .naive(naive)
                .build()
                .unwrap();
            for s in [0.3, 7.1, 123.4] {
                let h = 1e-5;
                let fd = (c.length_at_cube_arc(s + h) - c.length_at_cube_arc(s - h)) / (2.0 * h);
                let v = c.speed_at_cube_arc(s);
                assert!(
                    (v - fd).abs() < 1e-6 * v,
                    "naive {naive}, s {s}: {v} vs {fd}"
                );
                if naive {
                    let u = c.cube_curve().unit_direction();
                    let want = c.space().speed(&c.params_at_cube_arc(s), &u);
                    assert!((v - want).abs() < 1e-12 * want);
                }
            }
        }
    }

    // Metrics that depend on several coordinates are accepted as spaces but
    // have no one-coordinate fair curve: a typed error that says so.
    #[test]
    fn several_coordinates_are_a_typed_error() {
        let e = FairCurve::builder(Arm3::default()).build().unwrap_err();
        assert!(
            matches!(e, FairCurveError::SeveralCoordinates { .. }),
            "{e}"
        );
        let msg = e.to_string();
        assert!(
            msg.contains("arm3") && msg.contains("7.2") && msg.contains("7.1"),
            "{msg}"
        );
        let e = FairCurve::builder(Terrain::default())
            .naive(true)
            .build()
            .unwrap_err();
        assert!(
            matches!(e, FairCurveError::SeveralCoordinates { .. }),
            "{e}"
        );
        // a flat terrain is constant: the curve exists
        assert!(FairCurve::builder(Terrain::new(0.0).unwrap())
            .build()
            .is_ok());
    }
}
