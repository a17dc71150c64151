//! Space specifications `NAME[:KEY=VALUE,...]` and the catalogue of
//! built-in spaces (what `ldc spaces` prints).

use crate::rolling::CubeSurface;
// every space type the catalogue below names (adding a space adds its line
// there, not an import here)
use crate::spaces::*;
use crate::{with_dim, DimError, Embedding, Metric, MetricError};
use ldc_core::Boundary;
use std::fmt;
use std::str::FromStr;

/// Largest cube dimension accepted by `cube:d=D`: the cap of the one
/// dimension dispatch ([`crate::dim::MAX_DIM`]).
pub const MAX_CUBE_DIM: usize = crate::dim::MAX_DIM;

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
        if self.dim == "n" {
            // a space read from a file (urdf): its dimension and dependence
            // are the file's
            return "detected for each file (never p1; ldc fairness reports it)".to_string();
        }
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

/// A built-in space other than the cube: its catalogue entry, its
/// construction from the entry's parameters and its specification. Each
/// space implements it in its own file; `catalogue!` (the list below)
/// makes it a [`Space`], an entry of [`CATALOGUE`] and a case of
/// [`Space::visit`].
pub trait BuiltIn: Sized + Into<Space> {
    /// The catalogue entry (what `ldc spaces` prints).
    const INFO: SpaceInfo;

    /// The space from the values of [`SpaceInfo::params`] (in their order,
    /// defaults filled in) and the keys outside them that
    /// [`BuiltIn::extra_key`] accepts (canonical name, value).
    fn from_params(values: &[f64], extra: &[(String, f64)]) -> Result<Self, MetricError>;

    /// The specification that parses back to this space (`Display`).
    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result;

    /// A key outside [`SpaceInfo::params`] that the space accepts (any
    /// case): its canonical name and meaning. Default: none.
    fn extra_key(_key: &str) -> Option<(String, &'static str)> {
        None
    }

    /// The keys [`BuiltIn::extra_key`] accepts, in words (for messages).
    fn extra_keys() -> Option<String> {
        None
    }
}

/// The catalogue: the built-in spaces other than the cube, in the order
/// `ldc spaces` lists them, each with its [`BuiltIn`] type and how
/// [`Space::visit`] types it (`v.metric::<_, D, E>(s)` for a metric on
/// `[0,1]^D` embedded in `R^E`; a space of a run-time dimension writes
/// `with_dim!(s.dim(), D => v.metric::<_, D, E>(s.typed::<D>()))?`, say).
/// Adding a space is its own file (the type, its `Metric`, `Embedding` and
/// `BuiltIn`) and one line here.
macro_rules! catalogue {
    ($($(#[$doc:meta])* $V:ident($T:ty) => |$s:ident, $v:ident| $visit:expr,)*) => {
        /// Every built-in space.
        pub const CATALOGUE: &[SpaceInfo] = &[CUBE, $(<$T as BuiltIn>::INFO),*];

        /// A parsed, validated built-in space.
        #[derive(Debug, Clone, PartialEq)]
        pub enum Space {
            /// `cube:d=D`.
            Cube {
                /// Dimension.
                d: usize,
            },
            $($(#[$doc])* $V($T),)*
        }

        $(impl From<$T> for Space {
            fn from(s: $T) -> Space {
                Space::$V(s)
            }
        })*

        impl Space {
            /// The catalogue entry's name.
            fn name(&self) -> &'static str {
                match self {
                    Space::Cube { .. } => CUBE.name,
                    $(Space::$V(_) => <$T as BuiltIn>::INFO.name,)*
                }
            }

            /// The space as a typed metric: calls [`SpaceVisitor::metric`]
            /// with the space's `Metric<D> + Embedding<D, E>` (for
            /// `cube:d=D`, [`Euclidean<D>`] with the visitor's
            /// [`SpaceVisitor::cube_rules`]), or [`SpaceVisitor::rolled`]
            /// for the cube surface. This is the one place a built-in space
            /// becomes a type; the front-ends implement a visitor. A
            /// dimension the dispatch ([`with_dim!`]) does not cover (only
            /// a `Space::Cube` built by hand: parsing caps it) is a
            /// [`DimError`].
            pub fn visit<V: SpaceVisitor>(&self, visitor: V) -> Result<V::Output, DimError> {
                match self {
                    Space::Cube { d } => {
                        let rules = visitor.cube_rules(*d);
                        let rule = |i: usize| rules.get(i).copied().unwrap_or(Boundary::Wrap);
                        with_dim!(*d, D => {
                            visitor.metric::<_, D, D>(Euclidean::<D>::new(std::array::from_fn(rule)))
                        })
                    }
                    $(Space::$V(s) => {
                        let ($s, $v) = (s.clone(), visitor);
                        Ok($visit)
                    })*
                }
            }
        }

        impl fmt::Display for Space {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                match self {
                    Space::Cube { d } => write!(f, "cube:d={d}"),
                    $(Space::$V(s) => s.write_spec(f),)*
                }
            }
        }

        /// How the entry named `name` is built from its parameters.
        fn kind(name: &str) -> Option<Kind> {
            $(if name == <$T as BuiltIn>::INFO.name {
                return Some(Kind::of::<$T>());
            })*
            None
        }
    };
}

catalogue! {
    /// `annulus:r0=..,r1=..`.
    Annulus(Annulus) => |s, v| v.metric::<_, 2, 2>(s),
    /// `torus:a=..,b=..`.
    Torus(Torus) => |s, v| v.metric::<_, 2, 3>(s),
    /// `sphere-zone:v0=..,v1=..`.
    SphereZone(SphereZone) => |s, v| v.metric::<_, 2, 3>(s),
    /// `cube-surface`.
    CubeSurface(CubeSurface) => |_s, v| v.rolled(),
    /// `so3-zone:b0=..,b1=..`.
    So3Zone(So3Zone) => |s, v| v.metric::<_, 3, 9>(s),
    /// `arm2:l1=..,l2=..,t0=..,t1=..`.
    Arm2(Arm2) => |s, v| v.metric::<_, 2, 2>(s),
    /// `arm3:l1=..,l2=..,l3=..,m1=..,m2=..,m3=..`.
    Arm3(Arm3) => |s, v| v.metric::<_, 3, 2>(s),
    /// `terrain:amp=..`.
    Terrain(Terrain) => |s, v| v.metric::<_, 2, 3>(s),
    /// `cone:r0=..,r1=..,h=..`.
    Cone(Cone) => |s, v| v.metric::<_, 2, 3>(s),
    /// `star-annulus:r1=..,r2=..,r1cK=..,r1sK=..,r2cK=..,r2sK=..`.
    StarAnnulus(StarAnnulus) => |s, v| v.metric::<_, 2, 2>(s),
    /// `urdf:FILE[,base=LINK,tip=LINK,armature=A]`: an arm of 1 to 7
    /// movable joints (its chain checked at parse, so `typed` cannot fail).
    Urdf(UrdfArm) => |s, v| with_dim!(s.dof(), D <= 7 => match s.typed::<D>() {
        Ok(arm) => v.metric::<_, D, 3>(arm),
        Err(_) => return Err(DimError { d: s.dof(), max: crate::dim::MAX_ARM_DIM }),
    })?,
}

/// Keys outside an entry's parameters: (canonical name, value).
type Extra = [(String, f64)];

/// The [`BuiltIn`] functions of one entry, for parsing.
struct Kind {
    build: fn(&[f64], &Extra) -> Result<Space, MetricError>,
    extra_key: fn(&str) -> Option<(String, &'static str)>,
    extra_keys: fn() -> Option<String>,
}

impl Kind {
    fn of<T: BuiltIn>() -> Kind {
        Kind {
            build: |v, x| Ok(T::from_params(v, x)?.into()),
            extra_key: T::extra_key,
            extra_keys: T::extra_keys,
        }
    }
}

impl Space {
    /// The catalogue entry.
    pub fn info(&self) -> &'static SpaceInfo {
        let name = self.name();
        CATALOGUE
            .iter()
            .find(|i| i.name == name)
            .unwrap_or(&CATALOGUE[0])
    }

    /// Dimension of the parameter box.
    pub fn dim(&self) -> usize {
        match self {
            Space::Cube { d } => *d,
            _ => self.visit(Dims).map_or(0, |(d, _)| d),
        }
    }

    /// Dimension of the embedding (without the cube surface's face column).
    pub fn embedding_dim(&self) -> usize {
        match self {
            Space::Cube { d } => *d,
            _ => self.visit(Dims).map_or(0, |(_, e)| e),
        }
    }
}

/// What a front-end does with a built-in space once it is a type: the
/// argument of [`Space::visit`], which calls exactly one method.
pub trait SpaceVisitor {
    /// What the visit gives.
    type Output;

    /// A space with metric `M` on `[0,1]^D` and an embedding into `R^E`
    /// (its default direction is [`Metric::default_direction`]).
    fn metric<M, const D: usize, const E: usize>(self, space: M) -> Self::Output
    where
        M: Metric<D> + Embedding<D, E> + Clone + Send + Sync + 'static;

    /// The cube surface: flat faces, no metric of its own; its curve is
    /// drawn by rolling ([`crate::roll`], paper section 5.1).
    fn rolled(self) -> Self::Output;

    /// The boundary rule of each axis of `cube:d=D` (`d` rules; a missing
    /// one is [`Boundary::Wrap`]). Default: every axis wraps.
    fn cube_rules(&self, d: usize) -> Vec<Boundary> {
        vec![Boundary::Wrap; d]
    }
}

/// The visitor of [`Space::dim`] and [`Space::embedding_dim`]: `(D, E)`.
struct Dims;

impl SpaceVisitor for Dims {
    type Output = (usize, usize);
    fn metric<M, const D: usize, const E: usize>(self, _: M) -> (usize, usize) {
        (D, E)
    }
    fn rolled(self) -> (usize, usize) {
        (2, 3)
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
        let unknown = || MetricError::UnknownSpace {
            name: name.to_string(),
            known: known_names(),
        };
        if name.eq_ignore_ascii_case(UrdfArm::INFO.name) {
            return Ok(Space::Urdf(UrdfArm::parse(rest.unwrap_or(""))?));
        }
        let info = CATALOGUE
            .iter()
            .find(|i| i.name.eq_ignore_ascii_case(name))
            .ok_or_else(unknown)?;
        let kind = kind(info.name);
        let extra_key = |key: &str| kind.as_ref().and_then(|k| (k.extra_key)(key));
        let mut values: Vec<f64> = info.params.iter().map(|p| p.default).collect();
        let mut seen = vec![false; values.len()];
        let mut extra: Vec<(String, f64)> = Vec::new();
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
            let other = extra_key(key);
            let canonical = other.as_ref().map_or(key, |(k, _)| k.as_str());
            let idx = info
                .params
                .iter()
                .position(|p| p.name.eq_ignore_ascii_case(canonical));
            let (name, meaning) = match (idx, &other) {
                (Some(i), _) => (info.params[i].name.to_string(), info.params[i].meaning),
                (None, Some((k, m))) => (k.clone(), *m),
                (None, None) => return Err(unknown_parameter(info, kind.as_ref(), key)),
            };
            let repeated = match idx {
                Some(i) => std::mem::replace(&mut seen[i], true),
                None => extra.iter().any(|(k, _)| *k == name),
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
            match idx {
                Some(i) => values[i] = v,
                None => extra.push((name, v)),
            }
        }
        match kind {
            Some(k) => (k.build)(&values, &extra),
            None if info.name == CUBE.name => cube(values[0]),
            None => Err(unknown()),
        }
    }
}

/// `cube:d=D` with `D` an integer in `1..=MAX_CUBE_DIM`.
fn cube(d: f64) -> Result<Space, MetricError> {
    let ok = d.fract() == 0.0 && (1.0..=MAX_CUBE_DIM as f64).contains(&d);
    if !ok {
        return Err(MetricError::Parameter {
            space: "cube",
            name: "d",
            value: d,
            valid: format!("dimension d must be an integer in 1..={MAX_CUBE_DIM}"),
        });
    }
    Ok(Space::Cube { d: d as usize })
}

fn unknown_parameter(info: &SpaceInfo, kind: Option<&Kind>, key: &str) -> MetricError {
    let mut valid = if info.params.is_empty() {
        "none".to_string()
    } else {
        info.params
            .iter()
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", ")
    };
    if let Some(more) = kind.and_then(|k| (k.extra_keys)()) {
        valid += &format!(", and {more}");
    }
    MetricError::UnknownParameter {
        space: info.name,
        name: key.to_string(),
        valid,
    }
}
