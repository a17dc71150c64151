//! Exact Riemannian arc length of a folded straight line whose speed
//! depends on one folded coordinate only.
//!
//! A unit-cube curve moves with unit Euclidean speed; on a space whose
//! (pulled-back) metric depends on `y_k` only its Riemannian speed is
//! `rho(y_k)`, and `y_k = fold(x0 + s a_k)` (wrap or reflect). With
//! `P(w) = int_0^w rho` tabulated once, the length up to cube arc length
//! `s` is `|Phi(x0 + s a_k) - Phi(x0)| / |a_k|`, `Phi` the unfolded
//! antiderivative (one period adds `P(1)`, or `2 P(1)` for a reflecting
//! axis). No step-by-step accumulation, so the error does not grow with
//! the length beyond that of `x0 + s a_k` itself.

use crate::cheb::ChebTable;
use crate::solve::{cumulative_table_pub, invert_pub};
use crate::FairError;
use ldc_metric::Boundary;

/// Arc length along a folded line (see the module docs).
#[derive(Debug, Clone)]
pub struct FoldedArc {
    tab: ChebTable,
    total: f64,
    rule: Boundary,
    x0: f64,
    ak: f64,
}

impl FoldedArc {
    /// `rho(w)`: Riemannian speed per unit cube arc length at `y_k = w`;
    /// `x0` the start coordinate on that axis, `ak` the unit direction's
    /// component on it (non-zero).
    pub fn new<F: Fn(f64) -> f64>(
        rho: F,
        rule: Boundary,
        x0: f64,
        ak: f64,
    ) -> Result<Self, FairError> {
        if !(ak.is_finite() && ak != 0.0) {
            return Err(FairError::Argument {
                what: "direction component",
                value: ak,
                valid: "must be finite and non-zero",
            });
        }
        if !(0.0..=1.0).contains(&x0) {
            return Err(FairError::Argument {
                what: "start coordinate",
                value: x0,
                valid: "must lie in [0, 1]",
            });
        }
        let tab = cumulative_table_pub(rho, 1e-14)?;
        let total = tab.eval(1.0);
        Ok(FoldedArc {
            tab,
            total,
            rule,
            x0,
            ak,
        })
    }

    /// `P(1)`: Riemannian length per unit of the unfolded coordinate.
    pub fn per_unit(&self) -> f64 {
        self.total
    }

    fn phi(&self, t: f64) -> f64 {
        let tt = self.total;
        match self.rule {
            Boundary::Wrap => {
                let n = t.floor();
                n * tt + self.tab.eval(t - n)
            }
            Boundary::Reflect => {
                let n = (t / 2.0).floor();
                let tau = t - 2.0 * n;
                let part = if tau <= 1.0 {
                    self.tab.eval(tau)
                } else {
                    2.0 * tt - self.tab.eval(2.0 - tau)
                };
                2.0 * n * tt + part
            }
        }
    }

    fn phi_inv(&self, v: f64) -> Result<f64, FairError> {
        let tt = self.total;
        Ok(match self.rule {
            Boundary::Wrap => {
                let n = (v / tt).floor();
                n + invert_pub(&self.tab, v - n * tt)?
            }
            Boundary::Reflect => {
                let n = (v / (2.0 * tt)).floor();
                let rem = v - 2.0 * n * tt;
                let tau = if rem <= tt {
                    invert_pub(&self.tab, rem)?
                } else {
                    2.0 - invert_pub(&self.tab, 2.0 * tt - rem)?
                };
                2.0 * n + tau
            }
        })
    }

    /// Riemannian length of the curve from cube arc length 0 to `s`.
    pub fn length(&self, s: f64) -> f64 {
        (self.phi(self.x0 + s * self.ak) - self.phi(self.x0)).abs() / self.ak.abs()
    }

    /// The cube arc length `s >= 0` at which the Riemannian length is `r`.
    pub fn cube_arc(&self, r: f64) -> Result<f64, FairError> {
        if !(r >= 0.0 && r.is_finite()) {
            return Err(FairError::Argument {
                what: "arc length",
                value: r,
                valid: "must be finite and >= 0",
            });
        }
        let p0 = self.phi(self.x0);
        // Phi is increasing in t; moving with a_k < 0 decreases t.
        let target = p0 + r * self.ak;
        let t = self.phi_inv(target)?;
        // `phi_inv(phi(x0))` rounds to within a few ulps of `x0`, so near
        // `r = 0` the quotient can come out a few ulps below 0; the arc
        // length it approximates is not negative
        Ok(((t - self.x0) / self.ak).max(0.0))
    }
}
