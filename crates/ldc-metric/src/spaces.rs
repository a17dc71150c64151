//! The built-in spaces, in normalised coordinates `p in [0,1]^D` (the
//! paper's parameter order, each parameter mapped affinely to `[0,1]`).
//!
//! Every space gives its metric in closed form (the [`Metric`] impl) and an
//! embedding (the [`Embedding`] impl); the tests check the closed form
//! against `J^T J` of the embedding by automatic differentiation.

use crate::embed::{Axes, Embedding, Real};
use crate::metric::{Dependence, Metric, Topology};
use crate::MetricError;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

const TAU: f64 = 2.0 * PI;

fn k<T: Real>(x: f64) -> T {
    <T as From<f64>>::from(x)
}

fn param(
    space: &'static str,
    name: &'static str,
    value: f64,
    ok: bool,
    valid: &str,
) -> Result<(), MetricError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(MetricError::Parameter {
            space,
            name,
            value,
            valid: valid.to_string(),
        })
    }
}

/// What every built-in space offers beyond its metric and embedding.
pub trait BuiltIn<const D: usize, const M: usize>: Metric<D> + Embedding<D, M> {
    /// A direction (normalised coordinates) that is feasible for the
    /// default parameters, so a curve can be drawn without choosing one.
    fn default_direction(&self) -> SVector<f64, D>;
}

/// Golden direction `(1, (sqrt5-1)/2)`.
fn golden2() -> SVector<f64, 2> {
    SVector::from([1.0, (5.0_f64.sqrt() - 1.0) / 2.0])
}

// ---------------------------------------------------------------- torus

/// Torus of revolution, major radius `a`, tube radius `b < a` (paper 5.3).
///
/// `p1` goes around the main axis (angle `2 pi p1`), `p2` around the tube
/// (angle `2 pi p2`, the reparametrised axis). Embedding
/// `((a + b cos 2 pi p2) cos 2 pi p1, (a + b cos 2 pi p2) sin 2 pi p1, b sin 2 pi p2)`,
/// metric `diag(4 pi^2 (a + b cos 2 pi p2)^2, 4 pi^2 b^2)`. Both axes wrap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torus {
    a: f64,
    b: f64,
}

impl Torus {
    /// A torus with `0 < b < a`.
    pub fn new(a: f64, b: f64) -> Result<Self, MetricError> {
        param("torus", "b", b, b > 0.0, "tube radius b must be > 0")?;
        param(
            "torus",
            "a",
            a,
            a > b,
            &format!("major radius a must exceed the tube radius b = {b}"),
        )?;
        Ok(Torus { a, b })
    }
    /// Major radius.
    pub fn a(&self) -> f64 {
        self.a
    }
    /// Tube radius.
    pub fn b(&self) -> f64 {
        self.b
    }
}

impl Default for Torus {
    fn default() -> Self {
        Torus { a: 2.0, b: 1.0 }
    }
}

impl Metric<2> for Torus {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let r = self.a + self.b * (TAU * u[1]).cos();
        SMatrix::<f64, 2, 2>::new(TAU * TAU * r * r, 0.0, 0.0, TAU * TAU * self.b * self.b)
    }
    fn topology(&self) -> [Topology; 2] {
        [Topology::Periodic, Topology::Periodic]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("torus(a={}, b={})", self.a, self.b)
    }
}

impl Axes<2> for Torus {
    fn axes(&self) -> [Topology; 2] {
        self.topology()
    }
}

impl Embedding<2, 3> for Torus {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        let phi = u[0] * TAU;
        let th = u[1] * TAU;
        let r = th.cos() * self.b + k::<T>(self.a);
        SVector::from([r * phi.cos(), r * phi.sin(), th.sin() * self.b])
    }
}

impl BuiltIn<2, 3> for Torus {
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

// ---------------------------------------------------------------- annulus

/// Planar annulus `r0 <= r <= r1` (paper 5.2).
///
/// `p1` is the radius (`r = r0 + (r1 - r0) p1`, reparametrised, reflects),
/// `p2` the angle (`2 pi p2`, wraps). Embedding `(r cos, r sin)`, metric
/// `diag((r1 - r0)^2, 4 pi^2 r^2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Annulus {
    r0: f64,
    r1: f64,
}

impl Annulus {
    /// An annulus with `0 < r0 < r1`.
    pub fn new(r0: f64, r1: f64) -> Result<Self, MetricError> {
        param("annulus", "r0", r0, r0 > 0.0, "inner radius r0 must be > 0")?;
        param(
            "annulus",
            "r1",
            r1,
            r1 > r0,
            &format!("outer radius r1 must exceed r0 = {r0}"),
        )?;
        Ok(Annulus { r0, r1 })
    }
    /// Inner radius.
    pub fn r0(&self) -> f64 {
        self.r0
    }
    /// Outer radius.
    pub fn r1(&self) -> f64 {
        self.r1
    }
    /// Radius at normalised `p1`.
    pub fn radius(&self, p1: f64) -> f64 {
        self.r0 + (self.r1 - self.r0) * p1
    }
}

impl Default for Annulus {
    fn default() -> Self {
        Annulus { r0: 1.0, r1: 2.0 }
    }
}

impl Metric<2> for Annulus {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let r = self.radius(u[0]);
        let dr = self.r1 - self.r0;
        SMatrix::<f64, 2, 2>::new(dr * dr, 0.0, 0.0, TAU * TAU * r * r)
    }
    fn topology(&self) -> [Topology; 2] {
        [Topology::Bounded, Topology::Periodic]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(0)
    }
    fn describe(&self) -> String {
        format!("annulus(r0={}, r1={})", self.r0, self.r1)
    }
}

impl Axes<2> for Annulus {
    fn axes(&self) -> [Topology; 2] {
        self.topology()
    }
}

impl Embedding<2, 2> for Annulus {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 2> {
        let r = u[0] * (self.r1 - self.r0) + k::<T>(self.r0);
        let th = u[1] * TAU;
        SVector::from([r * th.cos(), r * th.sin()])
    }
}

impl BuiltIn<2, 2> for Annulus {
    fn default_direction(&self) -> SVector<f64, 2> {
        // Radial component small: the radial axis is the reparametrised one
        // and steep radial directions are infeasible (MATH.md section 4).
        SVector::from([(5.0_f64.sqrt() - 1.0) / 2.0, 1.0])
    }
}

// ---------------------------------------------------------------- sphere zone

/// Zone of the unit sphere between polar angles `pi v0` and `pi v1`
/// (paper 5.4, eq. 38).
///
/// `p1` azimuth (`2 pi p1`, wraps), `p2` polar angle
/// (`theta = pi (v0 + (v1 - v0) p2)`, reparametrised, reflects). Embedding
/// `(sin theta cos phi, sin theta sin phi, cos theta)`, metric
/// `diag(4 pi^2 sin^2 theta, pi^2 (v1 - v0)^2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereZone {
    v0: f64,
    v1: f64,
}

impl SphereZone {
    /// A zone with `0 < v0 < v1 < 1`.
    pub fn new(v0: f64, v1: f64) -> Result<Self, MetricError> {
        param(
            "sphere-zone",
            "v0",
            v0,
            v0 > 0.0 && v0 < 1.0,
            "v0 must satisfy 0 < v0 < v1 < 1",
        )?;
        param(
            "sphere-zone",
            "v1",
            v1,
            v1 > v0 && v1 < 1.0,
            &format!("v1 must satisfy v0 = {v0} < v1 < 1"),
        )?;
        Ok(SphereZone { v0, v1 })
    }
    /// Lower polar bound (in units of pi).
    pub fn v0(&self) -> f64 {
        self.v0
    }
    /// Upper polar bound (in units of pi).
    pub fn v1(&self) -> f64 {
        self.v1
    }
    /// Polar angle (radians) at normalised `p2`.
    pub fn polar(&self, p2: f64) -> f64 {
        PI * (self.v0 + (self.v1 - self.v0) * p2)
    }
}

impl Default for SphereZone {
    fn default() -> Self {
        SphereZone { v0: 0.2, v1: 0.8 }
    }
}

impl Metric<2> for SphereZone {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let s = self.polar(u[1]).sin();
        let dv = PI * (self.v1 - self.v0);
        SMatrix::<f64, 2, 2>::new(TAU * TAU * s * s, 0.0, 0.0, dv * dv)
    }
    fn topology(&self) -> [Topology; 2] {
        [Topology::Periodic, Topology::Bounded]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("sphere-zone(v0={}, v1={})", self.v0, self.v1)
    }
}

impl Axes<2> for SphereZone {
    fn axes(&self) -> [Topology; 2] {
        self.topology()
    }
}

impl Embedding<2, 3> for SphereZone {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 3> {
        let phi = u[0] * TAU;
        let th = u[1] * (PI * (self.v1 - self.v0)) + k::<T>(PI * self.v0);
        SVector::from([th.sin() * phi.cos(), th.sin() * phi.sin(), th.cos()])
    }
}

impl BuiltIn<2, 3> for SphereZone {
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

// ---------------------------------------------------------------- SO(3) zone

/// Rotations with ZYZ Euler angles `(alpha, beta, gamma)` and the tilt
/// `beta` in a zone `[b0, b1]` inside `(0, pi)` (MATH.md section 5).
///
/// Normalised: `alpha = 2 pi p1` (wraps), `beta = b0 + (b1 - b0) p2`
/// (reparametrised, reflects), `gamma = 2 pi p3` (wraps). The bi-invariant
/// metric `ds^2 = dal^2 + dbe^2 + dga^2 + 2 cos(be) dal dga` (Haar volume
/// `sin be`), scaled to normalised coordinates. The embedding is the
/// rotation matrix `Rz(al) Ry(be) Rz(ga)`, row-major in `R^9`; its induced
/// metric is exactly twice this one (`|dR|_F^2 = 2 |omega|^2`), which
/// changes neither Q's constancy nor any length fraction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct So3Zone {
    b0: f64,
    b1: f64,
}

impl So3Zone {
    /// A zone with `0 < b0 < b1 < pi` (radians).
    pub fn new(b0: f64, b1: f64) -> Result<Self, MetricError> {
        param(
            "so3-zone",
            "b0",
            b0,
            b0 > 0.0 && b0 < PI,
            "b0 must satisfy 0 < b0 < b1 < pi (radians)",
        )?;
        param(
            "so3-zone",
            "b1",
            b1,
            b1 > b0 && b1 < PI,
            &format!("b1 must satisfy b0 = {b0} < b1 < pi (radians)"),
        )?;
        Ok(So3Zone { b0, b1 })
    }
    /// Lower tilt bound (radians).
    pub fn b0(&self) -> f64 {
        self.b0
    }
    /// Upper tilt bound (radians).
    pub fn b1(&self) -> f64 {
        self.b1
    }
    /// Tilt (radians) at normalised `p2`.
    pub fn tilt(&self, p2: f64) -> f64 {
        self.b0 + (self.b1 - self.b0) * p2
    }
}

impl Default for So3Zone {
    fn default() -> Self {
        So3Zone { b0: 0.3, b1: 2.8 }
    }
}

impl Metric<3> for So3Zone {
    fn tensor(&self, u: &SVector<f64, 3>) -> SMatrix<f64, 3, 3> {
        let c = self.tilt(u[1]).cos();
        let db = self.b1 - self.b0;
        SMatrix::<f64, 3, 3>::new(
            TAU * TAU,
            0.0,
            TAU * TAU * c,
            0.0,
            db * db,
            0.0,
            TAU * TAU * c,
            0.0,
            TAU * TAU,
        )
    }
    fn topology(&self) -> [Topology; 3] {
        [Topology::Periodic, Topology::Bounded, Topology::Periodic]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!("so3-zone(b0={}, b1={})", self.b0, self.b1)
    }
}

impl Axes<3> for So3Zone {
    fn axes(&self) -> [Topology; 3] {
        self.topology()
    }
}

impl Embedding<3, 9> for So3Zone {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 3>) -> SVector<T, 9> {
        let al = u[0] * TAU;
        let be = u[1] * (self.b1 - self.b0) + k::<T>(self.b0);
        let ga = u[2] * TAU;
        let (sa, ca) = (al.sin(), al.cos());
        let (sb, cb) = (be.sin(), be.cos());
        let (sg, cg) = (ga.sin(), ga.cos());
        SVector::from([
            ca * cb * cg - sa * sg,
            -(ca * cb * sg) - sa * cg,
            ca * sb,
            sa * cb * cg + ca * sg,
            -(sa * cb * sg) + ca * cg,
            sa * sb,
            -(sb * cg),
            sb * sg,
            cb,
        ])
    }
}

impl BuiltIn<3, 9> for So3Zone {
    fn default_direction(&self) -> SVector<f64, 3> {
        // (1, 1/phi_2, 1/phi_2^2), phi_2 the plastic number (MATH.md 1, 5).
        let phi2 = 1.324_717_957_244_746_f64;
        SVector::from([1.0, 1.0 / phi2, 1.0 / (phi2 * phi2)])
    }
}

// ---------------------------------------------------------------- arm2

/// Planar two-link arm, link lengths `l1, l2`, joint angles `(t1, t2)` with
/// the elbow `t2` in a zone `[t0, t1z]` inside `(0, pi)`, and the metric of
/// end-effector motion `J^T J` (MATH.md section 5):
/// `g11 = l1^2 + l2^2 + 2 l1 l2 cos t2`, `g12 = l2^2 + l1 l2 cos t2`,
/// `g22 = l2^2`, `det = l1^2 l2^2 sin^2 t2`, scaled to normalised
/// coordinates `t1 = 2 pi p1` (wraps), `t2 = t0 + (t1z - t0) p2`
/// (reparametrised, reflects; its cross term needs the shear of MATH.md 5).
/// Embedding: the end-effector position in `R^2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm2 {
    l1: f64,
    l2: f64,
    t0: f64,
    t1: f64,
}

impl Arm2 {
    /// An arm with `l1, l2 > 0` and elbow zone `0 < t0 < t1 < pi`.
    pub fn new(l1: f64, l2: f64, t0: f64, t1: f64) -> Result<Self, MetricError> {
        param("arm2", "l1", l1, l1 > 0.0, "link length l1 must be > 0")?;
        param("arm2", "l2", l2, l2 > 0.0, "link length l2 must be > 0")?;
        param(
            "arm2",
            "t0",
            t0,
            t0 > 0.0 && t0 < PI,
            "t0 must satisfy 0 < t0 < t1 < pi (radians)",
        )?;
        param(
            "arm2",
            "t1",
            t1,
            t1 > t0 && t1 < PI,
            &format!("t1 must satisfy t0 = {t0} < t1 < pi (radians)"),
        )?;
        Ok(Arm2 { l1, l2, t0, t1 })
    }
    /// Link lengths `(l1, l2)`.
    pub fn links(&self) -> (f64, f64) {
        (self.l1, self.l2)
    }
    /// Elbow zone `(t0, t1)` in radians.
    pub fn zone(&self) -> (f64, f64) {
        (self.t0, self.t1)
    }
    /// Elbow angle (radians) at normalised `p2`.
    pub fn elbow(&self, p2: f64) -> f64 {
        self.t0 + (self.t1 - self.t0) * p2
    }
}

impl Default for Arm2 {
    fn default() -> Self {
        Arm2 {
            l1: 1.0,
            l2: 0.7,
            t0: 0.3,
            t1: 2.8,
        }
    }
}

impl Metric<2> for Arm2 {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let c = self.elbow(u[1]).cos();
        let (l1, l2) = (self.l1, self.l2);
        let dt = self.t1 - self.t0;
        let g11 = l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * c;
        let g12 = l2 * l2 + l1 * l2 * c;
        let g22 = l2 * l2;
        SMatrix::<f64, 2, 2>::new(
            TAU * TAU * g11,
            TAU * dt * g12,
            TAU * dt * g12,
            dt * dt * g22,
        )
    }
    fn topology(&self) -> [Topology; 2] {
        [Topology::Periodic, Topology::Bounded]
    }
    fn dependence(&self) -> Dependence {
        Dependence::One(1)
    }
    fn describe(&self) -> String {
        format!(
            "arm2(l1={}, l2={}, t0={}, t1={})",
            self.l1, self.l2, self.t0, self.t1
        )
    }
}

impl Axes<2> for Arm2 {
    fn axes(&self) -> [Topology; 2] {
        self.topology()
    }
}

impl Embedding<2, 2> for Arm2 {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 2>) -> SVector<T, 2> {
        let a1 = u[0] * TAU;
        let a2 = a1 + u[1] * (self.t1 - self.t0) + k::<T>(self.t0);
        SVector::from([
            a1.cos() * self.l1 + a2.cos() * self.l2,
            a1.sin() * self.l1 + a2.sin() * self.l2,
        ])
    }
}

impl BuiltIn<2, 2> for Arm2 {
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
    }
}

// ---------------------------------------------------------------- cube

/// The unit cube `[0,1]^D` with the Euclidean metric; one boundary rule per
/// axis (the paper's classes A, B, C and their d-dimensional extension).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Euclidean<const D: usize> {
    axes: [Topology; D],
}

impl<const D: usize> Euclidean<D> {
    /// The cube with the given topology per axis.
    pub fn new(axes: [Topology; D]) -> Self {
        Euclidean { axes }
    }
}

impl<const D: usize> Metric<D> for Euclidean<D> {
    fn tensor(&self, _u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
        SMatrix::identity()
    }
    fn topology(&self) -> [Topology; D] {
        self.axes
    }
    fn dependence(&self) -> Dependence {
        Dependence::Constant
    }
    fn describe(&self) -> String {
        format!("cube(d={D})")
    }
}

impl<const D: usize> Axes<D> for Euclidean<D> {
    fn axes(&self) -> [Topology; D] {
        self.axes
    }
}

impl<const D: usize> Embedding<D, D> for Euclidean<D> {
    fn embed_generic<T: Real>(&self, u: &SVector<T, D>) -> SVector<T, D> {
        *u
    }
}
