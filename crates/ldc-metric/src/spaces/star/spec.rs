//! `star-annulus:r1=..,r2=..,r1cK=..,r1sK=..,r2cK=..,r2sK=..`: the
//! catalogue entry of [`StarAnnulus`] and its harmonic keys.

use super::{Fourier, StarAnnulus, MAX_HARMONIC};
use crate::spec::{BuiltIn, ParamInfo, SpaceInfo};
use crate::MetricError;
use std::fmt;

impl BuiltIn for StarAnnulus {
    const INFO: SpaceInfo = SpaceInfo {
        name: "star-annulus",
        dim: "2",
        params: &[
            ParamInfo {
                name: "r1",
                default: 1.0,
                meaning: "mean a0 of the inner radius R1(th) = a0 + sum_k (a_k cos k th + b_k sin k th); its harmonics are r1cK = a_K and r1sK = b_K, K = 1..=16 (default 0 except r1c3)",
            },
            ParamInfo {
                name: "r2",
                default: 2.0,
                meaning: "mean of the outer radius R2(th), harmonics r2cK, r2sK likewise (default 0 except r2s2); 0 < R1(th) < R2(th) at every angle",
            },
            ParamInfo {
                name: "r1c3",
                default: 0.2,
                meaning: "cos 3 th coefficient of R1",
            },
            ParamInfo {
                name: "r2s2",
                default: 0.3,
                meaning: "sin 2 th coefficient of R2",
            },
        ],
        about: "region between two star-convex curves R1(th) < r < R2(th) given by Fourier coefficients (paper section 6); time-fair coverage by its closed-form area-preserving map (docs/MATH.md section 7.1)",
        parametrisation: "p1: radius fraction, r = R1 + p1 (R2 - R1); p2: angle th = 2 pi p2",
        embedding: "(r cos th, r sin th) in R^2",
        boundary: "p1 reflects, p2 wraps; the metric depends on p1 and p2 (unless both radii are constant), so use --fairness time: the p1 axis is not periodic, so no spectral length-fair solve applies",
        depends: &[0, 1],
    };

    fn extra_keys() -> Option<String> {
        Some(format!("r1cK, r1sK, r2cK, r2sK for K = 1..={MAX_HARMONIC}"))
    }

    fn extra_key(key: &str) -> Option<(String, &'static str)> {
        Harmonic::parse(key).map(|h| (h.key(), "a harmonic coefficient of a radius function"))
    }

    fn from_params(values: &[f64], extra: &[(String, f64)]) -> Result<Self, MetricError> {
        // the two harmonics the catalogue lists (values[2], values[3])
        let listed = [(false, true, 3), (true, false, 2)];
        let mut harmonics: Vec<(Harmonic, f64)> = extra
            .iter()
            .filter_map(|(k, v)| Some((Harmonic::parse(k)?, *v)))
            .collect();
        for ((outer, cos, k), v) in listed.into_iter().zip(&values[2..]) {
            harmonics.push((Harmonic { outer, cos, k }, *v));
        }
        let (inner, outer) = Harmonic::radii(values[0], values[1], &harmonics);
        StarAnnulus::new(inner, outer)
    }

    fn write_spec(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.spec())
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
