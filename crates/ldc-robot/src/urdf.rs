//! Reading a URDF file into a [`Chain`] (docs/MATH.md section 7.5).
//!
//! The XML is checked for well-formedness first (so a malformed file is
//! reported as `file:line:column`), then read by `urdf-rs`, the Rust
//! robotics ecosystem's URDF reader. It keeps the `link`, `joint` and
//! `material` elements and ignores the rest, so the vendor extensions of
//! real files are tolerated: `gazebo`, `transmission`, `frame` and
//! `self_collision_checking` elements, namespaced elements and attributes
//! such as `drake:acceleration`, meshes named `package://...` (geometry is
//! not read at all).
//!
//! The chain runs from `base` (default: the root link) to `tip` (default:
//! where the one path through every movable joint ends, followed along
//! fixed joints while they do not branch). A branch that carries movable
//! joints on two sides needs `base=`/`tip=`. Links off the path move
//! rigidly with the body they hang from (their movable joints, if any, are
//! held at `q = 0`).

use crate::chain::{Body, Chain, Joint, JointKind, MAX_JOINTS};
use crate::pose::Pose;
use crate::RobotError;
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::path::Path;

/// Options of [`load`]: the spec's `base=`, `tip=` and `armature=`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct UrdfOptions {
    /// The chain's fixed link (default: the root link).
    pub base: Option<String>,
    /// The chain's last link (default: the end of the one movable path).
    pub tip: Option<String>,
    /// Rotor inertia added to every joint's diagonal entry of `M`
    /// (`>= 0`, default 0).
    pub armature: f64,
}

/// Read the chain of a URDF file.
pub fn load(path: &Path, opts: &UrdfOptions) -> Result<Chain, RobotError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| RobotError::Read {
        file: file.clone(),
        reason: e.to_string(),
    })?;
    parse(&text, &file, opts)
}

/// The chain of a URDF document; `file` names it in messages.
pub fn parse(text: &str, file: &str, opts: &UrdfOptions) -> Result<Chain, RobotError> {
    if !(opts.armature.is_finite() && opts.armature >= 0.0) {
        return Err(RobotError::Option {
            name: "armature".into(),
            reason: format!("{} is not valid: a finite number >= 0", opts.armature),
        });
    }
    check_xml(text, file)?;
    let kept = keep_kinematics(text, file)?;
    let robot = urdf_rs::read_from_string(&kept).map_err(|e| RobotError::Urdf {
        file: file.to_string(),
        reason: e.to_string(),
    })?;
    Tree::new(&robot, file)?.chain(opts)
}

/// Well-formedness, with the position of the first error.
fn check_xml(text: &str, file: &str) -> Result<(), RobotError> {
    let mut p = xml::Parser::new();
    p.feed_str(text);
    let mut depth = 0usize;
    let mut seen_root = false;
    for event in p {
        match event {
            Ok(xml::Event::ElementStart(_)) => {
                depth += 1;
                seen_root = true;
            }
            Ok(xml::Event::ElementEnd(_)) => depth = depth.saturating_sub(1),
            Ok(_) => {}
            Err(e) => {
                return Err(RobotError::Xml {
                    file: file.to_string(),
                    line: e.line as usize,
                    column: e.col as usize,
                    reason: e.msg.to_string(),
                });
            }
        }
    }
    if !seen_root || depth != 0 {
        let line = text.lines().count().max(1);
        return Err(RobotError::Xml {
            file: file.to_string(),
            line,
            column: 1,
            reason: if seen_root {
                "the document ends inside an element (a closing tag is missing)".into()
            } else {
                "no element: a URDF file is one <robot> element".into()
            },
        });
    }
    Ok(())
}

/// The document with only what the metric reads: the `link` elements
/// with their `inertial`, and the `joint` elements with their URDF
/// children. Everything else (geometry of any kind, vendor elements inside
/// links and joints, top-level extensions) is dropped before `urdf-rs`
/// reads it, so an extension it does not know cannot fail the file.
fn keep_kinematics(text: &str, file: &str) -> Result<String, RobotError> {
    const JOINT: [&str; 9] = [
        "origin",
        "parent",
        "child",
        "axis",
        "limit",
        "mimic",
        "dynamics",
        "calibration",
        "safety_controller",
    ];
    let mut root: xml::Element = text.parse().map_err(|e| RobotError::Urdf {
        file: file.to_string(),
        reason: format!("{e:?}"),
    })?;
    if root.name != "robot" {
        return Err(RobotError::Urdf {
            file: file.to_string(),
            reason: format!("the root element is <{}>, not <robot>", root.name),
        });
    }
    let keep = |x: &xml::Xml, names: &[&str]| matches!(x, xml::Xml::ElementNode(k) if names.contains(&k.name.as_str()));
    root.children.retain(|x| keep(x, &["link", "joint"]));
    for c in root.children.iter_mut() {
        if let xml::Xml::ElementNode(e) = c {
            if e.name == "link" {
                e.children.retain(|x| keep(x, &["inertial"]));
            } else {
                e.children.retain(|x| keep(x, &JOINT));
            }
        }
    }
    Ok(root.to_string())
}

/// The link tree of a robot.
struct Tree<'a> {
    file: &'a str,
    robot: &'a urdf_rs::Robot,
    /// Link name to index.
    index: HashMap<&'a str, usize>,
    /// The joint whose child each link is.
    parent: Vec<Option<usize>>,
    /// The joints whose parent each link is.
    children: Vec<Vec<usize>>,
}

fn is_movable(j: &urdf_rs::Joint) -> bool {
    !matches!(j.joint_type, urdf_rs::JointType::Fixed)
}

impl<'a> Tree<'a> {
    fn new(robot: &'a urdf_rs::Robot, file: &'a str) -> Result<Self, RobotError> {
        let err = |element: String, reason: String| RobotError::Element {
            file: file.to_string(),
            element,
            reason,
        };
        let mut index = HashMap::new();
        for (k, l) in robot.links.iter().enumerate() {
            if index.insert(l.name.as_str(), k).is_some() {
                return Err(err(
                    format!("link \"{}\"", l.name),
                    "defined twice: link names must be unique".into(),
                ));
            }
        }
        let mut parent = vec![None; robot.links.len()];
        let mut children = vec![Vec::new(); robot.links.len()];
        for (k, j) in robot.joints.iter().enumerate() {
            let find = |name: &str, role: &str| {
                index.get(name).copied().ok_or_else(|| {
                    err(
                        format!("joint \"{}\"", j.name),
                        format!("its {role} link \"{name}\" is not a <link> of the file"),
                    )
                })
            };
            let p = find(&j.parent.link, "parent")?;
            let c = find(&j.child.link, "child")?;
            if let Some(other) = parent[c] {
                let o: &urdf_rs::Joint = &robot.joints[other];
                return Err(err(
                    format!("link \"{}\"", j.child.link),
                    format!(
                        "is the child of two joints (\"{}\" and \"{}\"): a URDF is a tree, every link has at most one parent joint",
                        o.name, j.name
                    ),
                ));
            }
            parent[c] = Some(k);
            children[p].push(k);
        }
        Ok(Tree {
            file,
            robot,
            index,
            parent,
            children,
        })
    }

    fn link_name(&self, k: usize) -> &str {
        &self.robot.links[k].name
    }

    fn chain_err(&self, reason: String) -> RobotError {
        RobotError::Chain {
            file: self.file.to_string(),
            reason,
        }
    }

    fn lookup(&self, name: &str, role: &str) -> Result<usize, RobotError> {
        self.index.get(name).copied().ok_or_else(|| {
            let mut names: Vec<&str> = self.robot.links.iter().map(|l| l.name.as_str()).collect();
            names.truncate(40);
            self.chain_err(format!(
                "{role}={name}: no such link; the links are {}",
                names.join(", ")
            ))
        })
    }

    /// Whether the subtree below joint `j` (including it) has a movable joint.
    fn moves(&self, j: usize) -> bool {
        let jt = &self.robot.joints[j];
        if is_movable(jt) {
            return true;
        }
        let c = self.index[jt.child.link.as_str()];
        self.children[c].iter().any(|&k| self.moves(k))
    }

    /// The default base: the one root link.
    fn root(&self) -> Result<usize, RobotError> {
        let roots: Vec<usize> = (0..self.parent.len())
            .filter(|&k| self.parent[k].is_none())
            .collect();
        match roots.as_slice() {
            [r] => Ok(*r),
            [] => {
                Err(self.chain_err("no root link (every link is a child): a URDF is a tree".into()))
            }
            many => Err(self.chain_err(format!(
                "{} root links ({}): the links are not one tree; give base=LINK,tip=LINK",
                many.len(),
                many.iter()
                    .map(|&k| self.link_name(k))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))),
        }
    }

    /// The default tip below `base`.
    fn auto_tip(&self, base: usize) -> Result<usize, RobotError> {
        let mut at = base;
        loop {
            let moving: Vec<usize> = self.children[at]
                .iter()
                .copied()
                .filter(|&j| self.moves(j))
                .collect();
            match moving.as_slice() {
                [j] => at = self.index[self.robot.joints[*j].child.link.as_str()],
                [] => break,
                many => {
                    let names: Vec<String> = many
                        .iter()
                        .map(|&j| {
                            let jt = &self.robot.joints[j];
                            format!("\"{}\" (joint \"{}\")", jt.child.link, jt.name)
                        })
                        .collect();
                    return Err(self.chain_err(format!(
                        "the tree branches at link \"{}\" into links {}, each with movable joints below: choose the chain with base=LINK,tip=LINK",
                        self.link_name(at),
                        names.join(" and ")
                    )));
                }
            }
        }
        // along fixed joints while they do not branch
        while let [j] = self.children[at].as_slice() {
            at = self.index[self.robot.joints[*j].child.link.as_str()];
        }
        Ok(at)
    }

    /// The joints from `base` down to `tip`, in order.
    fn path(&self, base: usize, tip: usize) -> Result<Vec<usize>, RobotError> {
        let mut path = Vec::new();
        let mut at = tip;
        while at != base {
            match self.parent[at] {
                Some(j) => {
                    path.push(j);
                    at = self.index[self.robot.joints[j].parent.link.as_str()];
                }
                None => {
                    return Err(self.chain_err(format!(
                        "tip link \"{}\" is not below base link \"{}\": the chain runs from base down to tip",
                        self.link_name(tip),
                        self.link_name(base)
                    )))
                }
            }
        }
        path.reverse();
        Ok(path)
    }

    fn chain(&self, opts: &UrdfOptions) -> Result<Chain, RobotError> {
        let base = match &opts.base {
            Some(b) => self.lookup(b, "base")?,
            None => self.root()?,
        };
        let tip = match &opts.tip {
            Some(t) => self.lookup(t, "tip")?,
            None => self.auto_tip(base)?,
        };
        let path = self.path(base, tip)?;
        let mut on_path = vec![None; self.robot.joints.len()];
        let mut joints = Vec::new();
        for &j in &path {
            let jt = &self.robot.joints[j];
            if let Some(kind) = self.joint_kind(jt)? {
                on_path[j] = Some(joints.len());
                joints.push(self.joint(jt, kind)?);
            }
        }
        if joints.is_empty() {
            return Err(self.chain_err(format!(
                "no movable joint between base link \"{}\" and tip link \"{}\": an arm needs at least one revolute, continuous or prismatic joint",
                self.link_name(base),
                self.link_name(tip)
            )));
        }
        if joints.len() > MAX_JOINTS {
            return Err(self.chain_err(format!(
                "{} movable joints between \"{}\" and \"{}\": at most {MAX_JOINTS} (the time-fair transport's limit); choose a shorter chain with base=LINK,tip=LINK",
                joints.len(),
                self.link_name(base),
                self.link_name(tip)
            )));
        }
        let mut bodies = vec![Body::empty(); joints.len()];
        let mut tip_pose = Pose::identity();
        // Depth first from the base: (link, body it moves with, its pose there).
        let mut stack = vec![(base, None::<usize>, Pose::identity())];
        while let Some((link, body, pose)) = stack.pop() {
            if link == tip {
                tip_pose = pose;
            }
            if let Some(b) = body {
                // only links that move with the chain carry mass into M(q):
                // their inertials are checked, the others' are not read
                let l = &self.robot.links[link];
                check_inertial(l, self.file)?;
                bodies[b] = bodies[b].merge(&link_body(l).moved(&pose));
            }
            for &j in &self.children[link] {
                let jt = &self.robot.joints[j];
                let child = self.index[jt.child.link.as_str()];
                let origin = pose.then(&origin_pose(&jt.origin));
                match on_path[j] {
                    Some(k) => {
                        joints[k].origin = origin;
                        stack.push((child, Some(k), Pose::identity()));
                    }
                    // fixed joints, and movable joints off the path held at 0
                    None => stack.push((child, body, origin)),
                }
            }
        }
        let chain = Chain {
            name: self.robot.name.clone(),
            base: self.link_name(base).to_string(),
            tip: self.link_name(tip).to_string(),
            joints,
            bodies,
            tip_pose,
            armature: opts.armature,
        };
        check_mass(&chain, self.file)?;
        Ok(chain)
    }

    /// The kind of a joint on the chain (`None`: fixed), or why not.
    fn joint_kind(&self, jt: &urdf_rs::Joint) -> Result<Option<JointKind>, RobotError> {
        use urdf_rs::JointType as T;
        let refuse = |kind: &str, reason: &str| RobotError::JointType {
            file: self.file.to_string(),
            joint: jt.name.clone(),
            kind: kind.to_string(),
            reason: reason.to_string(),
        };
        let kind = match jt.joint_type {
            T::Fixed => return Ok(None),
            T::Revolute => JointKind::Revolute,
            T::Continuous => JointKind::Continuous,
            T::Prismatic => JointKind::Prismatic,
            T::Floating => {
                return Err(refuse(
                    "floating",
                    "a free body has no joint-space box; valid on the chain: revolute, continuous, prismatic, fixed",
                ));
            }
            T::Planar => {
                return Err(refuse(
                    "planar",
                    "a planar joint has three coordinates without a box; valid on the chain: revolute, continuous, prismatic, fixed (model it as two prismatic and one revolute joint)",
                ));
            }
            T::Spherical => {
                return Err(refuse(
                    "spherical",
                    "valid on the chain: revolute, continuous, prismatic, fixed (model it as three revolute joints)",
                ));
            }
        };
        if let Some(m) = &jt.mimic {
            return Err(refuse(
                "a mimic joint",
                &format!(
                    "it follows joint \"{}\", so it is not a coordinate of its own; valid on the chain: independent revolute, continuous, prismatic or fixed joints (choose a chain without it with base=LINK,tip=LINK)",
                    m.joint
                ),
            ));
        }
        Ok(Some(kind))
    }

    fn joint(&self, jt: &urdf_rs::Joint, kind: JointKind) -> Result<Joint, RobotError> {
        let err = |reason: String| RobotError::Element {
            file: self.file.to_string(),
            element: format!("joint \"{}\"", jt.name),
            reason,
        };
        let axis = Vector3::from(*jt.axis.xyz);
        let norm = axis.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(err(format!(
                "axis xyz=\"{} {} {}\" is not valid: a finite non-zero vector",
                axis[0], axis[1], axis[2]
            )));
        }
        let (lower, upper) = match kind {
            JointKind::Continuous => (0.0, TAU),
            _ => {
                let (lo, hi) = (jt.limit.lower, jt.limit.upper);
                if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                    return Err(err(format!(
                        "{} joint with limit lower=\"{lo}\" upper=\"{hi}\": the range has zero width (or is missing); valid is <limit lower=\"L\" upper=\"U\"/> with U > L (a revolute joint without limits is type=\"continuous\")",
                        kind.name()
                    )));
                }
                (lo, hi)
            }
        };
        Ok(Joint {
            name: jt.name.clone(),
            kind,
            lower,
            upper,
            axis: axis / norm,
            origin: Pose::identity(),
        })
    }
}

fn origin_pose(p: &urdf_rs::Pose) -> Pose {
    Pose::from_xyz_rpy(*p.xyz, *p.rpy)
}

/// A link's inertial as a body in the link frame.
fn link_body(l: &urdf_rs::Link) -> Body {
    let i = &l.inertial;
    let t = &i.inertia;
    let at = origin_pose(&i.origin);
    let local = Matrix3::new(
        t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
    );
    Body {
        mass: i.mass.value,
        com: Vector3::zeros(),
        inertia: local,
    }
    .moved(&at)
}

/// Mass `>= 0`, a finite origin, an inertia tensor that is positive
/// semi-definite (all zero: a point mass; one zero moment: a rod). Checked for the links that move
/// with the chain only: a base link's or another branch's inertial never
/// enters `M(q)` (real files carry placeholder tensors there).
fn check_inertial(l: &urdf_rs::Link, file: &str) -> Result<(), RobotError> {
    let err = |reason: String| RobotError::Element {
        file: file.to_string(),
        element: format!("link \"{}\" inertial", l.name),
        reason,
    };
    let i = &l.inertial;
    let m = i.mass.value;
    if !(m.is_finite() && m >= 0.0) {
        return Err(err(format!(
            "mass value=\"{m}\" is not valid: a finite mass >= 0 (kg)"
        )));
    }
    let o = i.origin.xyz.iter().chain(i.origin.rpy.iter());
    if o.into_iter().any(|v| !v.is_finite()) {
        return Err(err("origin has a non-finite number".into()));
    }
    let t = &i.inertia;
    let v = [t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz];
    if v.iter().any(|x| !x.is_finite()) {
        return Err(err("inertia has a non-finite entry".into()));
    }
    if v.iter().all(|&x| x == 0.0) {
        return Ok(());
    }
    let tensor = Matrix3::new(
        t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
    );
    let eig = tensor.symmetric_eigenvalues();
    // a zero principal moment is a slender rod or a thin disc idealised (real
    // files have them): allowed, M(q) is checked as a whole below; a negative
    // one beyond rounding is no body
    if eig.min() < -1e-12 * eig.max().abs() {
        return Err(err(format!(
            "inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\" is not positive semi-definite (principal moments {:.6e}, {:.6e}, {:.6e}); valid is a symmetric tensor with principal moments >= 0 (kg m^2), or all six zero for a point mass",
            t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz, eig[0], eig[1], eig[2]
        )));
    }
    Ok(())
}

/// Every joint must move some mass (`M_ii > 0`), and `M` must be
/// positive definite, at a few configurations spread over the box.
fn check_mass(chain: &Chain, file: &str) -> Result<(), RobotError> {
    let n = chain.dof();
    let mut m = vec![0.0; n * n];
    for base in [0.5, 0.137, 0.771] {
        let p: Vec<f64> = (0..n).map(|i| (base + 0.293 * i as f64).fract()).collect();
        let q = chain.joint_values(&p);
        chain.mass_matrix(&q[..n], &mut m);
        let scale = (0..n).map(|i| m[i * n + i]).fold(0.0_f64, f64::max);
        for (i, j) in chain.joints.iter().enumerate() {
            let d = m[i * n + i];
            // below rounding of the largest entry: no mass moves
            if d.is_nan() || d <= 1e-13 * scale {
                return Err(RobotError::NoMass {
                    file: file.to_string(),
                    joint: j.name.clone(),
                    diagonal: d,
                });
            }
        }
        let mm = nalgebra::DMatrix::from_row_slice(n, n, &m);
        let eig = mm.clone().symmetric_eigenvalues();
        if eig.min() <= 1e-12 * scale {
            return Err(RobotError::Singular {
                file: file.to_string(),
                q: q[..n].to_vec(),
                joints: chain
                    .joints
                    .iter()
                    .map(|j| j.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
    }
    Ok(())
}
