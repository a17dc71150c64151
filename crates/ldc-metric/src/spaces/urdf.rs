//! Robot arms read from URDF files (crate `ldc-robot`): the normalised
//! kinetic-energy metric `g(p) = D M(q(p)) D` on `[0, 1]^N` (docs/MATH.md
//! section 7.5), the tip position as its embedding, and the `urdf:FILE`
//! space.

use crate::embed::{Embedding, Real};
use crate::metric::{detect_dependence, Dependence, Metric};
use crate::spec::{BuiltIn, SpaceInfo};
use crate::MetricError;
use ldc_core::Boundary;
use ldc_robot::{Chain, JointKind, Pose, UrdfOptions, MAX_JOINTS};
use nalgebra::{SMatrix, SVector};
use std::fmt;
use std::path::Path;
use std::sync::Arc;

/// An arm of `N` movable joints as a [`Metric`]: `p_i` in `[0, 1]` is
/// joint `i` at `q_i = lower_i + (upper_i - lower_i) p_i`; revolute and
/// prismatic axes reflect at their limits, continuous axes wrap
/// (`q = 2 pi p`). The embedding is the tip link's origin in the base
/// frame.
#[derive(Debug, Clone)]
pub struct RobotArm<const N: usize> {
    chain: Arc<Chain>,
    label: String,
    depends: Vec<usize>,
}

impl<const N: usize> RobotArm<N> {
    /// The arm of a chain of exactly `N` movable joints; `label` names it
    /// in messages (e.g. the file). Detects which joints the tensor
    /// depends on (by sampling, docs/MATH.md section 7.5; never the
    /// first).
    pub fn new(chain: Arc<Chain>, label: impl Into<String>) -> Result<Self, MetricError> {
        if chain.dof() != N {
            return Err(MetricError::Spec {
                spec: label.into(),
                reason: format!("the chain has {} movable joints, not {N}", chain.dof()),
            });
        }
        let mut arm = RobotArm {
            chain,
            label: label.into(),
            depends: Vec::new(),
        };
        let dep: [bool; N] =
            detect_dependence(|u: &SVector<f64, N>| arm.tensor(u).iter().copied().collect());
        arm.depends = (0..N).filter(|&i| dep[i]).collect();
        Ok(arm)
    }

    /// The chain.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The 0-based joints the tensor depends on (detected).
    pub fn depends(&self) -> &[usize] {
        &self.depends
    }

    /// The joint values at `p`.
    pub fn joint_values(&self, p: &SVector<f64, N>) -> [f64; N] {
        let q = self.chain.joint_values(p.as_slice());
        let mut out = [0.0; N];
        out.copy_from_slice(&q[..N]);
        out
    }

    /// The mass matrix `M(q)` at joint values `q` (CRBA).
    pub fn mass_matrix(&self, q: &[f64; N]) -> SMatrix<f64, N, N> {
        let mut m = [0.0; MAX_JOINTS * MAX_JOINTS];
        self.chain.mass_matrix(q, &mut m[..N * N]);
        SMatrix::from_row_slice(&m[..N * N])
    }
}

impl<const N: usize> Metric<N> for RobotArm<N> {
    fn tensor(&self, u: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        let q = self.joint_values(u);
        let m = self.mass_matrix(&q);
        let w: [f64; N] = std::array::from_fn(|i| self.chain.joints[i].width());
        SMatrix::from_fn(|i, j| w[i] * w[j] * m[(i, j)])
    }
    fn boundaries(&self) -> [Boundary; N] {
        std::array::from_fn(|i| match self.chain.joints[i].kind {
            JointKind::Continuous => Boundary::Wrap,
            _ => Boundary::Reflect,
        })
    }
    fn dependence(&self) -> Dependence {
        match self.depends.as_slice() {
            [] => Dependence::Constant,
            [k] => Dependence::One(*k),
            _ => Dependence::Several,
        }
    }
    fn describe(&self) -> String {
        format!(
            "urdf {} (robot {}, {} joints {} -> {})",
            self.label, self.chain.name, N, self.chain.base, self.chain.tip
        )
    }
}

/// `(R, p)` over a generic scalar.
type GenPose<T> = ([[T; 3]; 3], [T; 3]);

fn lift<T: Real>(x: &Pose) -> GenPose<T> {
    let k = |v: f64| <T as From<f64>>::from(v);
    (
        std::array::from_fn(|i| std::array::from_fn(|j| k(x.r[(i, j)]))),
        std::array::from_fn(|i| k(x.p[i])),
    )
}

#[allow(clippy::needless_range_loop)] // 3x3 products read clearer indexed
fn compose<T: Real>(a: &GenPose<T>, b: &GenPose<T>) -> GenPose<T> {
    let zero = <T as From<f64>>::from(0.0);
    let mut r = [[zero; 3]; 3];
    let mut p = a.1;
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                r[i][j] += a.0[i][k] * b.0[k][j];
            }
            p[i] += a.0[i][j] * b.1[j];
        }
    }
    (r, p)
}

/// The motion of a joint at a generic `q` (Rodrigues).
#[allow(clippy::needless_range_loop)] // 3x3 entries read clearer indexed
fn motion<T: Real>(j: &ldc_robot::Joint, q: T) -> GenPose<T> {
    let k = |v: f64| <T as From<f64>>::from(v);
    let a = [j.axis[0], j.axis[1], j.axis[2]];
    let mut r = [[k(0.0); 3]; 3];
    let mut p = [k(0.0); 3];
    match j.kind {
        JointKind::Prismatic => {
            for i in 0..3 {
                r[i][i] = k(1.0);
                p[i] = q * a[i];
            }
        }
        _ => {
            let (s, c) = (q.sin(), q.cos());
            let one_c = k(1.0) - c;
            let kx = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
            for i in 0..3 {
                for jj in 0..3 {
                    let kk: f64 = (0..3).map(|m| kx[i][m] * kx[m][jj]).sum();
                    let id = if i == jj { 1.0 } else { 0.0 };
                    r[i][jj] = k(id) + s * kx[i][jj] + one_c * kk;
                }
            }
        }
    }
    (r, p)
}

impl<const N: usize> Embedding<N, 3> for RobotArm<N> {
    fn embed_generic<T: Real>(&self, u: &SVector<T, N>) -> SVector<T, 3> {
        let mut x: GenPose<T> = lift(&Pose::identity());
        for (i, j) in self.chain.joints.iter().enumerate() {
            let q = u[i] * j.width() + j.lower;
            x = compose(&compose(&x, &lift(&j.origin)), &motion(j, q));
        }
        let x = compose(&x, &lift(&self.chain.tip_pose));
        SVector::from(x.1)
    }
}

/// The `urdf:FILE[,base=LINK,tip=LINK,armature=A]` space: the file, the
/// options and the chain read from it (docs/robots.md). Its dimension is
/// the chain's number of movable joints; [`UrdfArm::typed`] makes the
/// [`RobotArm`] of that dimension.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfArm {
    file: String,
    options: UrdfOptions,
    chain: Arc<Chain>,
}

impl UrdfArm {
    /// Read the chain of `file`.
    pub fn load(file: &str, options: UrdfOptions) -> Result<Self, MetricError> {
        let chain = ldc_robot::load(Path::new(file), &options).map_err(MetricError::from)?;
        Ok(UrdfArm {
            file: file.to_string(),
            options,
            chain: Arc::new(chain),
        })
    }

    /// The `urdf:...` specification after the colon: `FILE[,KEY=VALUE...]`.
    pub fn parse(rest: &str) -> Result<Self, MetricError> {
        let spec = || format!("urdf:{rest}");
        let mut parts = rest.split(',');
        let file = parts.next().unwrap_or("").trim();
        if file.is_empty() {
            return Err(MetricError::Spec {
                spec: spec(),
                reason: "urdf needs a file: urdf:FILE[,base=LINK,tip=LINK,armature=A]".into(),
            });
        }
        let mut options = UrdfOptions::default();
        for kv in parts.filter(|s| !s.trim().is_empty()) {
            let (key, val) = kv.split_once('=').ok_or_else(|| MetricError::Spec {
                spec: spec(),
                reason: format!("`{kv}` is not KEY=VALUE (keys: base, tip, armature)"),
            })?;
            let val = val.trim();
            match key.trim().to_ascii_lowercase().as_str() {
                "base" => options.base = Some(val.to_string()),
                "tip" => options.tip = Some(val.to_string()),
                "armature" => {
                    options.armature = val.parse().map_err(|_| MetricError::Spec {
                        spec: spec(),
                        reason: format!("armature `{val}` is not a number (a rotor inertia >= 0 added to every joint)"),
                    })?
                }
                other => {
                    return Err(MetricError::UnknownParameter {
                        space: "urdf",
                        name: other.to_string(),
                        valid: "base, tip, armature".into(),
                    })
                }
            }
        }
        UrdfArm::load(file, options)
    }

    /// The file.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The chain.
    pub fn chain(&self) -> &Arc<Chain> {
        &self.chain
    }

    /// Number of movable joints (the dimension).
    pub fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// The arm as a metric on `[0,1]^D`, `D` the number of joints (a
    /// different `D` is an error).
    pub fn typed<const D: usize>(&self) -> Result<RobotArm<D>, MetricError> {
        RobotArm::new(self.chain.clone(), self.file.clone())
    }

    /// The specification that parses back to this space.
    pub fn spec(&self) -> String {
        let mut s = format!("urdf:{}", self.file);
        if let Some(b) = &self.options.base {
            s += &format!(",base={b}");
        }
        if let Some(t) = &self.options.tip {
            s += &format!(",tip={t}");
        }
        if self.options.armature != 0.0 {
            s += &format!(",armature={}", self.options.armature);
        }
        s
    }
}

impl BuiltIn for UrdfArm {
    const INFO: SpaceInfo = SpaceInfo {
        name: "urdf",
        dim: "n",
        params: &[],
        about: "a robot arm read from a URDF file: urdf:FILE[,base=LINK,tip=LINK,armature=A]; its joint-space kinetic-energy metric M(q) by the composite-rigid-body algorithm (docs/MATH.md section 7.5, docs/robots.md); 1 to 7 movable joints",
        parametrisation: "p_i: joint i at q_i = lower_i + (upper_i - lower_i) p_i (continuous joints: q_i = 2 pi p_i)",
        embedding: "the tip link's origin in the base frame, in R^3",
        boundary: "revolute and prismatic joints reflect at their limits, continuous joints wrap; the metric never depends on joint 1 (the joints it depends on are detected: ldc fairness --space urdf:FILE reports them); use --fairness time",
        depends: &[],
    };

    fn from_params(_values: &[f64], _extra: &[(String, f64)]) -> Result<Self, MetricError> {
        Err(MetricError::Spec {
            spec: "urdf".into(),
            reason: "urdf needs a file: urdf:FILE[,base=LINK,tip=LINK,armature=A]".into(),
        })
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.spec())
    }
}
