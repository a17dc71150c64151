//! Cross-crate integration tests live in `integration/`; this library holds
//! the helpers they share with `cargo xtask verify` (one implementation for
//! both): seeded random boxes, the measured form of the paper's eq. 15,
//! independent checks of paths on floor plans ([`floor`]), and independent
//! references (exact folds, chord integrals, the paper's examples by
//! quadrature of their closed forms: [`mod@reference`]).

pub mod floor;
pub mod reference;

use ldcurves::fair::measure::Region;
use ldcurves::segment_box_length;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `n` random boxes of `[0,1]^D`, each corner pair drawn uniformly (any
/// box, as in the "extreme" discrepancy), reproducible from `seed`
/// (`ChaCha8Rng`).
pub fn random_boxes<const D: usize>(n: usize, seed: u64) -> Vec<Region<D>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .filter_map(|_| {
            let (mut lo, mut hi) = ([0.0; D], [0.0; D]);
            for i in 0..D {
                let (x, y): (f64, f64) = (rng.r#gen(), rng.r#gen());
                lo[i] = x.min(y);
                hi[i] = x.max(y);
            }
            Region::new(lo, hi).ok()
        })
        .collect()
}

/// Eq. 15 measured: the average length that the lines of slope `tan phi`
/// through the unit square (a uniform family, entering through the bottom
/// edge with weight `sin phi` and the left edge with weight `cos phi`) have
/// in common with `[0,a] x [0,b]`, by the midpoint rule over `n` lines per
/// edge. The paper shows it equals `ab` exactly.
pub fn eq15_average_length(a: f64, b: f64, phi: f64, n: usize) -> f64 {
    let (c, s) = (phi.cos(), phi.sin());
    let lo = [0.0, 0.0];
    let hi = [a, b];
    let chord = |p: [f64; 2]| {
        // From p in direction (c, s) to the exit of the unit square.
        let tx = if c > 0.0 {
            (1.0 - p[0]) / c
        } else {
            f64::INFINITY
        };
        let ty = if s > 0.0 {
            (1.0 - p[1]) / s
        } else {
            f64::INFINITY
        };
        let t = tx.min(ty);
        let q = [p[0] + t * c, p[1] + t * s];
        segment_box_length(&p, &q, &lo, &hi)
    };
    let h = 1.0 / n as f64;
    let mut bottom = 0.0;
    let mut left = 0.0;
    for k in 0..n {
        let x = (k as f64 + 0.5) * h;
        bottom += chord([x, 0.0]);
        left += chord([0.0, x]);
    }
    (bottom * s + left * c) * h
}

/// The torus with its one-coordinate structure hidden (declared to depend
/// on several coordinates), so a fair curve must take the spectral
/// length-fair path of docs/MATH.md section 7.2; its closed-form area
/// shares are the reference (used by the integration test and by verify).
#[derive(Debug, Clone)]
pub struct SeveralTorus(pub ldcurves::metric::Torus);

impl ldcurves::metric::Metric<2> for SeveralTorus {
    fn tensor(&self, u: &nalgebra::SVector<f64, 2>) -> nalgebra::SMatrix<f64, 2, 2> {
        self.0.tensor(u)
    }
    fn boundaries(&self) -> [ldcurves::metric::Boundary; 2] {
        self.0.boundaries()
    }
    fn dependence(&self) -> ldcurves::metric::Dependence {
        ldcurves::metric::Dependence::Several
    }
    fn describe(&self) -> String {
        format!("several({})", self.0.describe())
    }
}
