//! Planar arms: the two-link arm's end-effector metric on an elbow zone
//! (docs/MATH.md section 5.2) and the three-link arm's kinetic-energy metric
//! on the torus T^3 (docs/MATH.md section 7.3).

use super::{golden2, k, param, TAU};
use crate::embed::{Embedding, Real};
use crate::metric::{Dependence, Metric};
use crate::spec::{BuiltIn, ParamInfo, SpaceInfo};
use crate::MetricError;
use ldc_core::Boundary;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;
use std::fmt;

// ---------------------------------------------------------------- arm2

/// Planar two-link arm, link lengths `l1, l2`, joint angles `(t1, t2)` with
/// the elbow `t2` in a zone `[t0, t1z]` inside `(0, pi)`, and the metric of
/// end-effector motion `J^T J` (docs/MATH.md section 5.2):
/// `g11 = l1^2 + l2^2 + 2 l1 l2 cos t2`, `g12 = l2^2 + l1 l2 cos t2`,
/// `g22 = l2^2`, `det = l1^2 l2^2 sin^2 t2`, scaled to normalised
/// coordinates `t1 = 2 pi p1` (wraps), `t2 = t0 + (t1z - t0) p2`
/// (reparametrised, reflects; its cross term needs the shear of docs/MATH.md section 5.1).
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

impl BuiltIn for Arm2 {
    const INFO: SpaceInfo = SpaceInfo {
        name: "arm2",
        dim: "2",
        params: &[
            ParamInfo {
                name: "l1",
                default: 1.0,
                meaning: "first link length, > 0",
            },
            ParamInfo {
                name: "l2",
                default: 0.7,
                meaning: "second link length, > 0",
            },
            ParamInfo {
                name: "t0",
                default: 0.3,
                meaning: "lower elbow angle (radians), 0 < t0 < t1",
            },
            ParamInfo {
                name: "t1",
                default: 2.8,
                meaning: "upper elbow angle (radians), t1 < pi",
            },
        ],
        about: "planar two-link arm, metric of end-effector motion J^T J, elbow zone (docs/MATH.md section 5.2)",
        parametrisation: "p1: shoulder angle 2 pi p1; p2: elbow angle t0 + (t1 - t0) p2",
        embedding: "end-effector position (l1 cos q1 + l2 cos(q1 + q2), l1 sin q1 + l2 sin(q1 + q2)) in R^2",
        boundary: "p1 wraps, p2 reflects (reparametrised, after the shear that removes the cross term)",
        depends: &[1],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Arm2::new(v[0], v[1], v[2], v[3])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (l1, l2) = self.links();
        let (t0, t1) = self.zone();
        write!(f, "arm2:l1={l1},l2={l2},t0={t0},t1={t1}")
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
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap, Boundary::Reflect]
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
    /// A direction (normalised coordinates) that is feasible for the
    /// default parameters, so a curve can be drawn without choosing one.
    fn default_direction(&self) -> SVector<f64, 2> {
        golden2()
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

// ---------------------------------------------------------------- kinetic metric

/// The kinetic-energy metric `M(q) = sum_i m_i J_i^T J_i` of a planar arm
/// of `N` revolute joints with point masses `m_i` at the link ends
/// (docs/MATH.md section 7.3): link end `i` is
/// `p_i = sum_{a <= i} l_a e(Theta_a)`, `Theta_a = q_1 + ... + q_a`,
/// `e(t) = (cos t, sin t)`, and `J_i = dp_i/dq`.
///
/// In closed form, with `mu_t = m_t + ... + m_N` the mass carried by link
/// `t` (indices 1-based),
/// `M_jk = sum_{a >= j} sum_{b >= k} mu_max(a,b) l_a l_b cos(Theta_a - Theta_b)`,
/// so `M` depends on `q_2 .. q_N` only (never on the base angle `q_1`).
/// Positive definite when every `l_i` and `m_i` is positive.
pub fn planar_arm_kinetic_metric<const N: usize>(
    lengths: &[f64; N],
    masses: &[f64; N],
    q: &[f64; N],
) -> SMatrix<f64, N, N> {
    let mut theta = [0.0; N];
    let mut acc = 0.0;
    for (t, qi) in theta.iter_mut().zip(q) {
        acc += qi;
        *t = acc;
    }
    let mut mu = [0.0; N];
    let mut carried = 0.0;
    for t in (0..N).rev() {
        carried += masses[t];
        mu[t] = carried;
    }
    // c[a][b] = mu_max(a,b) l_a l_b cos(Theta_a - Theta_b); the differences
    // are sums of q_2..q_N, so compute them without q_1.
    let mut c = SMatrix::<f64, N, N>::zeros();
    for a in 0..N {
        for b in 0..=a {
            let rel: f64 = q[b + 1..=a].iter().sum();
            let v = mu[a] * lengths[a] * lengths[b] * rel.cos();
            c[(a, b)] = v;
            c[(b, a)] = v;
        }
    }
    // M_jk = sum of c over the block a >= j, b >= k (suffix sums).
    let mut m = SMatrix::<f64, N, N>::zeros();
    for j in (0..N).rev() {
        for k in (0..N).rev() {
            let mut v = c[(j, k)];
            if j + 1 < N {
                v += m[(j + 1, k)];
            }
            if k + 1 < N {
                v += m[(j, k + 1)];
            }
            if j + 1 < N && k + 1 < N {
                v -= m[(j + 1, k + 1)];
            }
            m[(j, k)] = v;
        }
    }
    m
}

// ---------------------------------------------------------------- arm3

/// Planar three-link arm with revolute joints without limits: the
/// configuration space is the torus `T^3`, with the kinetic-energy metric
/// of point masses `m_i` at the link ends (docs/MATH.md section 7.3, see
/// [`planar_arm_kinetic_metric`]).
///
/// Normalised coordinates `u = q / 2 pi` (every axis wraps), so
/// `g(u) = 4 pi^2 M(2 pi u)`. The metric depends on the elbow angles `u2`,
/// `u3` (several coordinates: the one-coordinate reparametrisation does not
/// apply; see docs/MATH.md section 7). The embedding is the end-effector
/// position in `R^2` (whose `J^T J` is not this metric); the mass-weighted
/// link ends [`Arm3::links`] embed it isometrically in `R^6`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm3 {
    l: [f64; 3],
    m: [f64; 3],
}

impl Arm3 {
    /// An arm with link lengths `l_i > 0` and end masses `m_i > 0`.
    pub fn new(lengths: [f64; 3], masses: [f64; 3]) -> Result<Self, MetricError> {
        const L: [&str; 3] = ["l1", "l2", "l3"];
        const M: [&str; 3] = ["m1", "m2", "m3"];
        for i in 0..3 {
            param(
                "arm3",
                L[i],
                lengths[i],
                lengths[i] > 0.0,
                "link lengths must be > 0",
            )?;
            param(
                "arm3",
                M[i],
                masses[i],
                masses[i] > 0.0,
                "masses must be > 0 (a massless link end makes the metric degenerate)",
            )?;
        }
        Ok(Arm3 {
            l: lengths,
            m: masses,
        })
    }

    /// Link lengths `(l1, l2, l3)`.
    pub fn lengths(&self) -> [f64; 3] {
        self.l
    }

    /// Masses at the link ends `(m1, m2, m3)`.
    pub fn masses(&self) -> [f64; 3] {
        self.m
    }

    /// Joint angles `q = 2 pi u` (radians).
    pub fn joint_angles(&self, u: &SVector<f64, 3>) -> [f64; 3] {
        [TAU * u[0], TAU * u[1], TAU * u[2]]
    }

    /// The link ends weighted by `sqrt(m_i)`, an embedding in `R^6` whose
    /// induced metric `J^T J` is exactly this arm's metric.
    pub fn links(&self) -> Arm3Links {
        Arm3Links(*self)
    }

    /// Link ends `p_1, p_2, p_3` (generic scalar, for the embeddings).
    fn ends<T: Real>(&self, u: &SVector<T, 3>) -> [[T; 2]; 3] {
        let t1 = u[0] * TAU;
        let t2 = t1 + u[1] * TAU;
        let t3 = t2 + u[2] * TAU;
        let p1 = [t1.cos() * self.l[0], t1.sin() * self.l[0]];
        let p2 = [p1[0] + t2.cos() * self.l[1], p1[1] + t2.sin() * self.l[1]];
        let p3 = [p2[0] + t3.cos() * self.l[2], p2[1] + t3.sin() * self.l[2]];
        [p1, p2, p3]
    }
}

impl Default for Arm3 {
    fn default() -> Self {
        Arm3 {
            l: [1.0, 0.8, 0.6],
            m: [1.0, 0.7, 0.4],
        }
    }
}

impl BuiltIn for Arm3 {
    const INFO: SpaceInfo = SpaceInfo {
        name: "arm3",
        dim: "3",
        params: &[
            ParamInfo {
                name: "l1",
                default: 1.0,
                meaning: "first link length, > 0",
            },
            ParamInfo {
                name: "l2",
                default: 0.8,
                meaning: "second link length, > 0",
            },
            ParamInfo {
                name: "l3",
                default: 0.6,
                meaning: "third link length, > 0",
            },
            ParamInfo {
                name: "m1",
                default: 1.0,
                meaning: "mass at the end of link 1, > 0",
            },
            ParamInfo {
                name: "m2",
                default: 0.7,
                meaning: "mass at the end of link 2, > 0",
            },
            ParamInfo {
                name: "m3",
                default: 0.4,
                meaning: "mass at the end of link 3, > 0",
            },
        ],
        about: "planar three-link arm, revolute joints without limits (the torus T^3), kinetic-energy metric of point masses at the link ends (docs/MATH.md section 7.3)",
        parametrisation: "p_i: joint angle q_i = 2 pi p_i (relative to the previous link)",
        embedding: "end-effector position in R^2",
        boundary: "all wrap; the metric depends on p2 and p3, so the one-coordinate reparametrisation does not apply (docs/MATH.md section 7)",
        depends: &[1, 2],
    };

    fn from_params(v: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Arm3::new([v[0], v[1], v[2]], [v[3], v[4], v[5]])
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ([l1, l2, l3], [m1, m2, m3]) = (self.lengths(), self.masses());
        write!(f, "arm3:l1={l1},l2={l2},l3={l3},m1={m1},m2={m2},m3={m3}")
    }
}

impl Metric<3> for Arm3 {
    fn tensor(&self, u: &SVector<f64, 3>) -> SMatrix<f64, 3, 3> {
        planar_arm_kinetic_metric(&self.l, &self.m, &self.joint_angles(u)) * (TAU * TAU)
    }
    fn boundaries(&self) -> [Boundary; 3] {
        [Boundary::Wrap; 3]
    }
    fn dependence(&self) -> Dependence {
        Dependence::Several
    }
    fn describe(&self) -> String {
        format!(
            "arm3(l1={}, l2={}, l3={}, m1={}, m2={}, m3={})",
            self.l[0], self.l[1], self.l[2], self.m[0], self.m[1], self.m[2]
        )
    }
    /// The generalised golden direction `(1, phi^-1, phi^-2)` (plastic number).
    fn default_direction(&self) -> SVector<f64, 3> {
        let phi2 = 1.324_717_957_244_746_f64;
        SVector::from([1.0, 1.0 / phi2, 1.0 / (phi2 * phi2)])
    }
}

impl Embedding<3, 2> for Arm3 {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 3>) -> SVector<T, 2> {
        let [_, _, p3] = self.ends(u);
        SVector::from(p3)
    }
}

/// The link ends of an [`Arm3`] weighted by `sqrt(m_i)`, in `R^6`: an
/// isometric embedding of the arm's kinetic-energy metric
/// (`J^T J = sum_i m_i J_i^T J_i`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm3Links(Arm3);

impl Embedding<3, 6> for Arm3Links {
    fn embed_generic<T: Real>(&self, u: &SVector<T, 3>) -> SVector<T, 6> {
        let ends = self.0.ends(u);
        let w = self.0.m.map(f64::sqrt);
        SVector::from([
            ends[0][0] * w[0],
            ends[0][1] * w[0],
            ends[1][0] * w[1],
            ends[1][1] * w[1],
            ends[2][0] * w[2],
            ends[2][1] * w[2],
        ])
    }
}
