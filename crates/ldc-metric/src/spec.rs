//! Space specifications `NAME[:KEY=VALUE,...]` and the catalogue of
//! built-in spaces (what `ldc spaces` prints).

use crate::spaces::{
    Annulus, Arm2, Arm3, Fourier, So3Zone, SphereZone, StarAnnulus, Terrain, Torus, MAX_HARMONIC,
};
use crate::MetricError;
use std::fmt;
use std::str::FromStr;

/// Largest cube dimension accepted by `cube:d=D`: the one limit of the
/// workspace (the command line dispatches cube curves up to it).
pub const MAX_CUBE_DIM: usize = 16;

/// One parameter of a built-in space.
#[derive(Debug, Clone, Copy)]
pub struct ParamInfo {
    /// Key in the specification.
    pub name: &'static str,
    /// Default value.
    pub default: f64,
    /// What it means and what is valid.
    pub meaning: &'static str,
}

/// A built-in space as listed by `ldc spaces`.
#[derive(Debug, Clone, Copy)]
pub struct SpaceInfo {
    /// Name in the specification.
    pub name: &'static str,
    /// Dimension (`"d"` for the cube).
    pub dim: &'static str,
    /// Parameters with defaults.
    pub params: &'static [ParamInfo],
    /// One-line description.
    pub about: &'static str,
    /// Normalised parametrisation `p1..pd`.
    pub parametrisation: &'static str,
    /// Embedding (the `x` columns of `ldc curve`).
    pub embedding: &'static str,
    /// Boundary rule per axis and the reparametrised axis.
    pub boundary: &'static str,
    /// The 0-based coordinates the metric depends on (empty: constant).
    pub depends: &'static [usize],
}

impl SpaceInfo {
    /// `depends` in words, e.g. `"p2"` or `"p2, p3"` or `"none (constant)"`.
    pub fn depends_text(&self) -> String {
        if self.depends.is_empty() {
            "none (constant)".to_string()
        } else {
            self.depends
                .iter()
                .map(|k| format!("p{}", k + 1))
                .collect::<Vec<_>>()
                .join(", ")
        }
    }
}

/// Every built-in space.
pub const CATALOGUE: &[SpaceInfo] = &[
    SpaceInfo {
        name: "cube",
        dim: "d",
        params: &[ParamInfo { name: "d", default: 2.0, meaning: "dimension, integer 1..=16" }],
        about: "the unit cube [0,1]^d with the Euclidean metric (paper section 3, Theorem 3)",
        parametrisation: "p_i = x_i",
        embedding: "x_i = p_i (m = d)",
        boundary: "one rule per axis, chosen by the curve's class (A: wrap, B: axis 2 reflects, C: reflect); no reparametrisation",
        depends: &[],
    },
    SpaceInfo {
        name: "annulus",
        dim: "2",
        params: &[
            ParamInfo { name: "r0", default: 1.0, meaning: "inner radius, > 0" },
            ParamInfo { name: "r1", default: 2.0, meaning: "outer radius, > r0" },
        ],
        about: "planar annulus r0 <= r <= r1 (paper section 5.2, closed form eq. 31)",
        parametrisation: "p1: radius r = r0 + (r1 - r0) p1; p2: angle 2 pi p2",
        embedding: "(r cos 2 pi p2, r sin 2 pi p2) in R^2",
        boundary: "p1 reflects (reparametrised), p2 wraps",
        depends: &[0],
    },
    SpaceInfo {
        name: "torus",
        dim: "2",
        params: &[
            ParamInfo { name: "a", default: 2.0, meaning: "major radius, > b" },
            ParamInfo { name: "b", default: 1.0, meaning: "tube radius, > 0" },
        ],
        about: "torus of revolution (paper section 5.3, eq. 37)",
        parametrisation: "p1: angle 2 pi p1 around the main axis; p2: angle 2 pi p2 around the tube",
        embedding: "((a + b cos 2 pi p2) cos 2 pi p1, (a + b cos 2 pi p2) sin 2 pi p1, b sin 2 pi p2) in R^3",
        boundary: "both wrap; p2 reparametrised (h'(0) = h'(1), smooth across the seam)",
        depends: &[1],
    },
    SpaceInfo {
        name: "sphere-zone",
        dim: "2",
        params: &[
            ParamInfo { name: "v0", default: 0.2, meaning: "lower polar angle in units of pi, 0 < v0 < v1" },
            ParamInfo { name: "v1", default: 0.8, meaning: "upper polar angle in units of pi, v1 < 1" },
        ],
        about: "zone of the unit sphere between polar angles pi v0 and pi v1 (paper section 5.4, eq. 38)",
        parametrisation: "p1: azimuth 2 pi p1; p2: polar angle pi (v0 + (v1 - v0) p2)",
        embedding: "(sin th cos ph, sin th sin ph, cos th) in R^3",
        boundary: "p1 wraps, p2 reflects (reparametrised)",
        depends: &[1],
    },
    SpaceInfo {
        name: "cube-surface",
        dim: "2",
        params: &[],
        about: "surface of the unit cube, drawn by rolling the cube along a straight line (paper section 5.1)",
        parametrisation: "p1, p2: the point in the current face's own coordinates (the other two body coordinates in axis order)",
        embedding: "the point of [0,1]^3, plus a `face` column 0..5 (2*axis + side: 0 x=0, 1 x=1, 2 y=0, 3 y=1, 4 z=0, 5 z=1)",
        boundary: "none: the cube rolls over an edge whenever the line crosses a grid line; flat faces, no reparametrisation",
        depends: &[],
    },
    SpaceInfo {
        name: "so3-zone",
        dim: "3",
        params: &[
            ParamInfo { name: "b0", default: 0.3, meaning: "lower tilt (radians), 0 < b0 < b1" },
            ParamInfo { name: "b1", default: 2.8, meaning: "upper tilt (radians), b1 < pi" },
        ],
        about: "rotations, ZYZ Euler angles, tilt in a zone; bi-invariant metric, Haar volume (docs/MATH.md section 5.3)",
        parametrisation: "p1: alpha = 2 pi p1; p2: beta = b0 + (b1 - b0) p2; p3: gamma = 2 pi p3",
        embedding: "the rotation matrix Rz(alpha) Ry(beta) Rz(gamma), row-major in R^9",
        boundary: "p1, p3 wrap; p2 reflects (reparametrised; its cross term is between the two periodic axes only)",
        depends: &[1],
    },
    SpaceInfo {
        name: "arm2",
        dim: "2",
        params: &[
            ParamInfo { name: "l1", default: 1.0, meaning: "first link length, > 0" },
            ParamInfo { name: "l2", default: 0.7, meaning: "second link length, > 0" },
            ParamInfo { name: "t0", default: 0.3, meaning: "lower elbow angle (radians), 0 < t0 < t1" },
            ParamInfo { name: "t1", default: 2.8, meaning: "upper elbow angle (radians), t1 < pi" },
        ],
        about: "planar two-link arm, metric of end-effector motion J^T J, elbow zone (docs/MATH.md section 5.2)",
        parametrisation: "p1: shoulder angle 2 pi p1; p2: elbow angle t0 + (t1 - t0) p2",
        embedding: "end-effector position (l1 cos q1 + l2 cos(q1 + q2), l1 sin q1 + l2 sin(q1 + q2)) in R^2",
        boundary: "p1 wraps, p2 reflects (reparametrised, after the shear that removes the cross term)",
        depends: &[1],
    },
    SpaceInfo {
        name: "arm3",
        dim: "3",
        params: &[
            ParamInfo { name: "l1", default: 1.0, meaning: "first link length, > 0" },
            ParamInfo { name: "l2", default: 0.8, meaning: "second link length, > 0" },
            ParamInfo { name: "l3", default: 0.6, meaning: "third link length, > 0" },
            ParamInfo { name: "m1", default: 1.0, meaning: "mass at the end of link 1, > 0" },
            ParamInfo { name: "m2", default: 0.7, meaning: "mass at the end of link 2, > 0" },
            ParamInfo { name: "m3", default: 0.4, meaning: "mass at the end of link 3, > 0" },
        ],
        about: "planar three-link arm, revolute joints without limits (the torus T^3), kinetic-energy metric of point masses at the link ends (docs/MATH.md section 7.3)",
        parametrisation: "p_i: joint angle q_i = 2 pi p_i (relative to the previous link)",
        embedding: "end-effector position in R^2",
        boundary: "all wrap; the metric depends on p2 and p3, so the one-coordinate reparametrisation does not apply (docs/MATH.md section 7)",
        depends: &[1, 2],
    },
    SpaceInfo {
        name: "terrain",
        dim: "2",
        params: &[ParamInfo { name: "amp", default: 0.05, meaning: "amplitude A >= 0 (largest slope |grad h| = 12.95 A)" }],
        about: "periodic terrain z = h(x, y) = A (sin 2 pi x cos 2 pi y + 0.5 cos 2 pi (x + 2 y)) over the unit torus, metric I + grad h grad h^T (docs/MATH.md section 7.3)",
        parametrisation: "p1 = x, p2 = y",
        embedding: "(x, y, h(x, y)) in R^3",
        boundary: "both wrap; the metric depends on p1 and p2, so the one-coordinate reparametrisation does not apply (docs/MATH.md section 7)",
        depends: &[0, 1],
    },
    SpaceInfo {
        name: "star-annulus",
        dim: "2",
        params: &[
            ParamInfo { name: "r1", default: 1.0, meaning: "mean a0 of the inner radius R1(th) = a0 + sum_k (a_k cos k th + b_k sin k th); its harmonics are r1cK = a_K and r1sK = b_K, K = 1..=16 (default 0 except r1c3)" },
            ParamInfo { name: "r2", default: 2.0, meaning: "mean of the outer radius R2(th), harmonics r2cK, r2sK likewise (default 0 except r2s2); 0 < R1(th) < R2(th) at every angle" },
            ParamInfo { name: "r1c3", default: 0.2, meaning: "cos 3 th coefficient of R1" },
            ParamInfo { name: "r2s2", default: 0.3, meaning: "sin 2 th coefficient of R2" },
        ],
        about: "region between two star-convex curves R1(th) < r < R2(th) given by Fourier coefficients (paper section 6); time-fair coverage by its closed-form area-preserving map (docs/MATH.md section 7.1)",
        parametrisation: "p1: radius fraction, r = R1 + p1 (R2 - R1); p2: angle th = 2 pi p2",
        embedding: "(r cos th, r sin th) in R^2",
        boundary: "p1 reflects, p2 wraps; the metric depends on p1 and p2 (unless both radii are constant), so use --fairness time: the p1 axis is not periodic, so no spectral length-fair solve applies",
        depends: &[0, 1],
    },
];

/// A parsed, validated built-in space.
#[derive(Debug, Clone, PartialEq)]
pub enum Space {
    /// `cube:d=D`.
    Cube {
        /// Dimension.
        d: usize,
    },
    /// `annulus:r0=..,r1=..`.
    Annulus(Annulus),
    /// `torus:a=..,b=..`.
    Torus(Torus),
    /// `sphere-zone:v0=..,v1=..`.
    SphereZone(SphereZone),
    /// `cube-surface`.
    CubeSurface,
    /// `so3-zone:b0=..,b1=..`.
    So3Zone(So3Zone),
    /// `arm2:l1=..,l2=..,t0=..,t1=..`.
    Arm2(Arm2),
    /// `arm3:l1=..,l2=..,l3=..,m1=..,m2=..,m3=..`.
    Arm3(Arm3),
    /// `terrain:amp=..`.
    Terrain(Terrain),
    /// `star-annulus:r1=..,r2=..,r1cK=..,r1sK=..,r2cK=..,r2sK=..`.
    StarAnnulus(StarAnnulus),
}

impl Space {
    /// The catalogue entry.
    pub fn info(&self) -> &'static SpaceInfo {
        let name = match self {
            Space::Cube { .. } => "cube",
            Space::Annulus(_) => "annulus",
            Space::Torus(_) => "torus",
            Space::SphereZone(_) => "sphere-zone",
            Space::CubeSurface => "cube-surface",
            Space::So3Zone(_) => "so3-zone",
            Space::Arm2(_) => "arm2",
            Space::Arm3(_) => "arm3",
            Space::Terrain(_) => "terrain",
            Space::StarAnnulus(_) => "star-annulus",
        };
        CATALOGUE
            .iter()
            .find(|i| i.name == name)
            .unwrap_or(&CATALOGUE[0])
    }

    /// Dimension of the parameter box.
    pub fn dim(&self) -> usize {
        match self {
            Space::Cube { d } => *d,
            Space::So3Zone(_) | Space::Arm3(_) => 3,
            _ => 2,
        }
    }

    /// Dimension of the embedding (without the cube surface's face column).
    pub fn embedding_dim(&self) -> usize {
        match self {
            Space::Cube { d } => *d,
            Space::Annulus(_) | Space::Arm2(_) | Space::Arm3(_) | Space::StarAnnulus(_) => 2,
            Space::Torus(_) | Space::SphereZone(_) | Space::CubeSurface | Space::Terrain(_) => 3,
            Space::So3Zone(_) => 9,
        }
    }
}

impl fmt::Display for Space {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Space::Cube { d } => write!(f, "cube:d={d}"),
            Space::Annulus(s) => write!(f, "annulus:r0={},r1={}", s.r0(), s.r1()),
            Space::Torus(s) => write!(f, "torus:a={},b={}", s.a(), s.b()),
            Space::SphereZone(s) => write!(f, "sphere-zone:v0={},v1={}", s.v0(), s.v1()),
            Space::CubeSurface => write!(f, "cube-surface"),
            Space::So3Zone(s) => write!(f, "so3-zone:b0={},b1={}", s.b0(), s.b1()),
            Space::Arm2(s) => {
                let (l1, l2) = s.links();
                let (t0, t1) = s.zone();
                write!(f, "arm2:l1={l1},l2={l2},t0={t0},t1={t1}")
            }
            Space::Arm3(s) => {
                let ([l1, l2, l3], [m1, m2, m3]) = (s.lengths(), s.masses());
                write!(f, "arm3:l1={l1},l2={l2},l3={l3},m1={m1},m2={m2},m3={m3}")
            }
            Space::Terrain(s) => write!(f, "terrain:amp={}", s.amp()),
            Space::StarAnnulus(s) => f.write_str(&s.spec()),
        }
    }
}

/// The names of the catalogue, comma-separated (for messages).
fn known_names() -> String {
    CATALOGUE
        .iter()
        .map(|i| i.name)
        .collect::<Vec<_>>()
        .join(", ")
}

impl FromStr for Space {
    type Err = MetricError;

    /// `NAME[:KEY=VALUE,...]` with the names and keys of [`CATALOGUE`], in
    /// any case (`Torus`, `CUBE:D=3`); missing keys take their defaults.
    fn from_str(spec: &str) -> Result<Self, MetricError> {
        let spec = spec.trim();
        let (name, rest) = match spec.split_once(':') {
            Some((n, r)) => (n.trim(), Some(r)),
            None => (spec, None),
        };
        let info = CATALOGUE
            .iter()
            .find(|i| i.name.eq_ignore_ascii_case(name))
            .ok_or_else(|| MetricError::UnknownSpace {
                name: name.to_string(),
                known: known_names(),
            })?;
        let mut values: Vec<f64> = info.params.iter().map(|p| p.default).collect();
        let mut seen = vec![false; values.len()];
        let mut harmonics: Vec<(Harmonic, f64)> = Vec::new();
        for kv in rest
            .iter()
            .flat_map(|r| r.split(','))
            .filter(|s| !s.trim().is_empty())
        {
            let (key, val) = kv.split_once('=').ok_or_else(|| MetricError::Spec {
                spec: spec.to_string(),
                reason: format!("`{kv}` is not KEY=VALUE"),
            })?;
            let key = key.trim();
            let harmonic = (info.name == "star-annulus")
                .then(|| Harmonic::parse(key))
                .flatten();
            let canonical = harmonic.map_or_else(|| key.to_string(), |h| h.key());
            let idx = info
                .params
                .iter()
                .position(|p| p.name.eq_ignore_ascii_case(&canonical));
            let (name, meaning) = match (idx, harmonic) {
                (Some(i), _) => (info.params[i].name.to_string(), info.params[i].meaning),
                (None, Some(h)) => (h.key(), "a harmonic coefficient of a radius function"),
                (None, None) => return Err(unknown_parameter(info, key)),
            };
            let repeated = match idx {
                Some(i) => std::mem::replace(&mut seen[i], true),
                None => harmonics.iter().any(|(h, _)| Some(*h) == harmonic),
            };
            if repeated {
                return Err(MetricError::Spec {
                    spec: spec.to_string(),
                    reason: format!("parameter `{name}` given twice"),
                });
            }
            let v: f64 = val.trim().parse().map_err(|_| MetricError::Spec {
                spec: spec.to_string(),
                reason: format!(
                    "`{}` is not a number (parameter `{name}`: {meaning})",
                    val.trim()
                ),
            })?;
            match (idx, harmonic) {
                (Some(i), _) => values[i] = v,
                (None, Some(h)) => harmonics.push((h, v)),
                (None, None) => unreachable!("rejected above"),
            }
        }
        Ok(match info.name {
            "cube" => {
                let d = values[0];
                let ok = d.fract() == 0.0 && (1.0..=MAX_CUBE_DIM as f64).contains(&d);
                if !ok {
                    return Err(MetricError::Parameter {
                        space: "cube",
                        name: "d",
                        value: d,
                        valid: format!("dimension d must be an integer in 1..={MAX_CUBE_DIM}"),
                    });
                }
                Space::Cube { d: d as usize }
            }
            "annulus" => Space::Annulus(Annulus::new(values[0], values[1])?),
            "torus" => Space::Torus(Torus::new(values[0], values[1])?),
            "sphere-zone" => Space::SphereZone(SphereZone::new(values[0], values[1])?),
            "cube-surface" => Space::CubeSurface,
            "so3-zone" => Space::So3Zone(So3Zone::new(values[0], values[1])?),
            "arm2" => Space::Arm2(Arm2::new(values[0], values[1], values[2], values[3])?),
            "arm3" => Space::Arm3(Arm3::new(
                [values[0], values[1], values[2]],
                [values[3], values[4], values[5]],
            )?),
            "terrain" => Space::Terrain(Terrain::new(values[0])?),
            "star-annulus" => {
                // the two harmonics the catalogue lists (values[2], values[3])
                let listed = [(false, true, 3), (true, false, 2)];
                for ((outer, cos, k), v) in listed.into_iter().zip(&values[2..]) {
                    harmonics.push((Harmonic { outer, cos, k }, *v));
                }
                let (inner, outer) = Harmonic::radii(values[0], values[1], &harmonics);
                Space::StarAnnulus(StarAnnulus::new(inner, outer)?)
            }
            other => {
                return Err(MetricError::UnknownSpace {
                    name: other.to_string(),
                    known: known_names(),
                })
            }
        })
    }
}

fn unknown_parameter(info: &SpaceInfo, key: &str) -> MetricError {
    let mut valid = if info.params.is_empty() {
        "none".to_string()
    } else {
        info.params
            .iter()
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", ")
    };
    if info.name == "star-annulus" {
        valid += &format!(", and r1cK, r1sK, r2cK, r2sK for K = 1..={MAX_HARMONIC}");
    }
    MetricError::UnknownParameter {
        space: info.name,
        name: key.to_string(),
        valid,
    }
}

/// A harmonic key of `star-annulus`: `r1cK`, `r1sK`, `r2cK` or `r2sK`, the
/// cosine or sine coefficient of frequency `K` of the inner (`r1`) or
/// outer (`r2`) radius.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Harmonic {
    outer: bool,
    cos: bool,
    k: usize,
}

impl Harmonic {
    /// The key, in any case, with `1 <= K <= MAX_HARMONIC`.
    fn parse(key: &str) -> Option<Harmonic> {
        let key = key.to_ascii_lowercase();
        let (outer, rest) = match key.get(..2)? {
            "r1" => (false, &key[2..]),
            "r2" => (true, &key[2..]),
            _ => return None,
        };
        let cos = match rest.get(..1)? {
            "c" => true,
            "s" => false,
            _ => return None,
        };
        let k: usize = rest[1..].parse().ok()?;
        (1..=MAX_HARMONIC)
            .contains(&k)
            .then_some(Harmonic { outer, cos, k })
    }

    fn key(&self) -> String {
        let r = if self.outer { "r2" } else { "r1" };
        let c = if self.cos { "c" } else { "s" };
        format!("{r}{c}{}", self.k)
    }

    /// The two radius functions with means `r1`, `r2` and these harmonics.
    fn radii(r1: f64, r2: f64, harmonics: &[(Harmonic, f64)]) -> (Fourier, Fourier) {
        let mut f = [Fourier::constant(r1), Fourier::constant(r2)];
        for (h, v) in harmonics {
            let g = &mut f[usize::from(h.outer)];
            let n = g.degree().max(h.k);
            g.a.resize(n, 0.0);
            g.b.resize(n, 0.0);
            let c = if h.cos { &mut g.a } else { &mut g.b };
            c[h.k - 1] = *v;
        }
        let [inner, outer] = f;
        (inner, outer)
    }
}
