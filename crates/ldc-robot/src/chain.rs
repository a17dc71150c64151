//! A serial chain of rigid bodies and its joint-space mass matrix `M(q)`
//! (docs/MATH.md section 7.5).
//!
//! Body `i` is everything rigidly attached after movable joint `i` (the
//! links joined to its child link by fixed joints, composed into one
//! inertia); the base (before joint 1) does not move. `M(q)` comes from the
//! composite-rigid-body algorithm ([`Chain::mass_matrix`], docs/MATH.md
//! section 7.5) and, independently, from the sum over bodies of
//! `m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i`
//! ([`Chain::mass_matrix_by_jacobians`], section 7.5), which the tests
//! compare.

use crate::pose::{axis_angle, Pose};
use nalgebra::{DMatrix, Matrix3, Vector3};

/// Most movable joints of a chain (the time-fair transport's limit,
/// docs/MATH.md section 7.4).
pub const MAX_JOINTS: usize = 7;

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis within `[lower, upper]`.
    Revolute,
    /// Rotation about the axis without limits (normalised over `[0, 2 pi]`).
    Continuous,
    /// Translation along the axis within `[lower, upper]`.
    Prismatic,
}

impl JointKind {
    /// `revolute`, `continuous` or `prismatic` (the URDF names).
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
        }
    }
}

/// A movable joint of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The URDF name.
    pub name: String,
    /// Its type.
    pub kind: JointKind,
    /// Lower end of the range (radians or metres; 0 for continuous).
    pub lower: f64,
    /// Upper end of the range (`2 pi` for continuous).
    pub upper: f64,
    /// Unit axis in the joint frame.
    pub axis: Vector3<f64>,
    /// From the previous body's frame to this joint's frame at `q = 0`
    /// (the joint's `origin`, with the fixed joints before it composed in).
    pub origin: Pose,
}

impl Joint {
    /// `upper - lower`: the scale `D_ii` of the normalised coordinate.
    pub fn width(&self) -> f64 {
        self.upper - self.lower
    }

    /// The motion of the joint at `q`.
    pub fn motion(&self, q: f64) -> Pose {
        match self.kind {
            JointKind::Prismatic => Pose {
                r: Matrix3::identity(),
                p: self.axis * q,
            },
            _ => Pose {
                r: axis_angle(&self.axis, q),
                p: Vector3::zeros(),
            },
        }
    }
}

/// The rigid body moved by one joint (links joined by fixed joints merged).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass (kg), `>= 0`.
    pub mass: f64,
    /// Centre of mass in the body frame (the joint's child link frame).
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass, body frame axes.
    pub inertia: Matrix3<f64>,
}

impl Body {
    /// No mass.
    pub fn empty() -> Self {
        Body {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// The union of two bodies given in the same frame (parallel-axis
    /// theorem: `I = sum I_k + m_k (|d_k|^2 1 - d_k d_k^T)`, `d_k` from the
    /// joint centre of mass).
    pub fn merge(&self, other: &Body) -> Body {
        let mass = self.mass + other.mass;
        if mass <= 0.0 {
            return Body::empty();
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shift = |b: &Body| {
            let d = b.com - com;
            b.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * b.mass
        };
        Body {
            mass,
            com,
            inertia: shift(self) + shift(other),
        }
    }

    /// This body seen from a frame in which its own frame has pose `x`.
    pub fn moved(&self, x: &Pose) -> Body {
        Body {
            mass: self.mass,
            com: x.apply(&self.com),
            inertia: x.r * self.inertia * x.r.transpose(),
        }
    }
}

/// A serial chain: movable joints `1..n` from the base link to the tip
/// link, the body each moves, and the tip link's pose in the last body's
/// frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// The robot's name.
    pub name: String,
    /// The base link (fixed).
    pub base: String,
    /// The tip link (its origin is the embedding).
    pub tip: String,
    /// Movable joints, base to tip.
    pub joints: Vec<Joint>,
    /// `bodies[i]` moves with joint `i`.
    pub bodies: Vec<Body>,
    /// The tip link's frame in the last body's frame.
    pub tip_pose: Pose,
    /// Rotor inertia added to every diagonal entry of `M` (MuJoCo's joint
    /// armature), `>= 0`.
    pub armature: f64,
}

/// World (base-frame) kinematics at one configuration.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frames {
    /// Joint axes in the base frame.
    pub z: [Vector3<f64>; MAX_JOINTS],
    /// Points on the joint axes (the joint frames' origins).
    pub o: [Vector3<f64>; MAX_JOINTS],
    /// Body poses.
    pub body: [Pose; MAX_JOINTS],
}

impl Chain {
    /// Number of movable joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The joint values of a point `p` of the unit box:
    /// `q_i = lower_i + (upper_i - lower_i) p_i`.
    pub fn joint_values(&self, p: &[f64]) -> [f64; MAX_JOINTS] {
        let mut q = [0.0; MAX_JOINTS];
        for ((qi, j), pi) in q.iter_mut().zip(&self.joints).zip(p) {
            *qi = j.lower + j.width() * pi;
        }
        q
    }

    /// Every joint frame and body pose in the base frame at `q`.
    pub(crate) fn frames(&self, q: &[f64]) -> Frames {
        let mut f = Frames {
            z: [Vector3::zeros(); MAX_JOINTS],
            o: [Vector3::zeros(); MAX_JOINTS],
            body: [Pose::identity(); MAX_JOINTS],
        };
        let mut x = Pose::identity();
        for (i, j) in self.joints.iter().enumerate() {
            let at = x.then(&j.origin);
            f.z[i] = at.r * j.axis;
            f.o[i] = at.p;
            x = at.then(&j.motion(q[i]));
            f.body[i] = x;
        }
        f
    }

    /// The tip link's pose in the base frame at `q`.
    pub fn tip(&self, q: &[f64]) -> Pose {
        let n = self.dof();
        let f = self.frames(q);
        match n {
            0 => self.tip_pose,
            _ => f.body[n - 1].then(&self.tip_pose),
        }
    }

    /// `M(q)` by the composite-rigid-body algorithm in base coordinates
    /// (docs/MATH.md section 7.5): the spatial inertias of bodies
    /// `i..n`, summed from the tip, give `M_ij = S_i . (I^c_i S_j)` for
    /// `j <= i`. `out` is `n x n`, row-major.
    pub fn mass_matrix(&self, q: &[f64], out: &mut [f64]) {
        let n = self.dof();
        let f = self.frames(q);
        // Motion subspaces S_i = (w, v) at the base origin.
        let mut s = [(Vector3::zeros(), Vector3::zeros()); MAX_JOINTS];
        for (i, (si, j)) in s.iter_mut().zip(&self.joints).enumerate() {
            *si = match j.kind {
                JointKind::Prismatic => (Vector3::zeros(), f.z[i]),
                _ => (f.z[i], f.o[i].cross(&f.z[i])),
            };
        }
        // Composite spatial inertia about the base origin: mass, first
        // moment h = m c, rotational inertia I_O.
        let (mut m, mut h, mut io) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for i in (0..n).rev() {
            let b = self.bodies[i].moved(&f.body[i]);
            m += b.mass;
            h += b.com * b.mass;
            io += b.inertia
                + (Matrix3::identity() * b.com.norm_squared() - b.com * b.com.transpose()) * b.mass;
            // force of the composite moving with S_i: f = I^c S_i
            let (w, v) = s[i];
            let fa = io * w + h.cross(&v);
            let fl = v * m - h.cross(&w);
            for j in 0..=i {
                let (wj, vj) = s[j];
                let hij = wj.dot(&fa) + vj.dot(&fl);
                out[i * n + j] = hij;
                out[j * n + i] = hij;
            }
            out[i * n + i] += self.armature;
        }
    }

    /// `M(q)` as `sum_i m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i`, the
    /// Jacobians of each body's centre of mass and angular velocity
    /// (docs/MATH.md section 7.5): the reference the tests hold
    /// [`Chain::mass_matrix`] to.
    pub fn mass_matrix_by_jacobians(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let f = self.frames(q);
        let mut out = DMatrix::<f64>::identity(n, n) * self.armature;
        for i in 0..n {
            let body = &self.bodies[i];
            let c = f.body[i].apply(&body.com);
            let mut jv = DMatrix::<f64>::zeros(3, n);
            let mut jw = DMatrix::<f64>::zeros(3, n);
            for j in 0..=i {
                let (v, w) = match self.joints[j].kind {
                    JointKind::Prismatic => (f.z[j], Vector3::zeros()),
                    _ => (f.z[j].cross(&(c - f.o[j])), f.z[j]),
                };
                jv.fixed_view_mut::<3, 1>(0, j).copy_from(&v);
                jw.fixed_view_mut::<3, 1>(0, j).copy_from(&w);
            }
            let r = f.body[i].r;
            let iw = r * body.inertia * r.transpose();
            let iw = DMatrix::from_column_slice(3, 3, iw.as_slice());
            out += jv.transpose() * &jv * body.mass + jw.transpose() * iw * &jw;
        }
        out
    }
}
