//! The kernels of the L2 family and their coordinate weights
//! (docs/qmc.md sections 1 and 2).
//!
//! Every kernel is a product over the coordinates of `alpha + beta_k
//! eta(x_k, y_k)`, `eta` a one-dimensional kernel with
//! `p(x) = int eta(x, y) dy` and `c0 = int p`, and
//!
//! ```text
//! D^2 = sum_{u != {}} gamma_u [ c0^|u| - (2/n) sum_i p_u(x_i) + (1/n^2) sum_ij eta_u(x_i, x_j) ]
//! ```
//!
//! (docs/qmc.md eq. (1)), `gamma_u` the weight of the projection onto the
//! coordinates `u`: product weights `gamma_u = prod_{k in u} gamma_k`
//! (then every term factorises with `alpha = 1`, the empty set cancelling),
//! POD weights `gamma_u = Gamma_|u| prod_{k in u} gamma_k`, and the
//! classical definitions: unit product weights, except L2-star and the
//! unanchored L2, which are the `d`-dimensional term alone (`alpha = 0`).

use crate::DiscrepancyError;
use ldc_core::{two_sum, Dd};

/// Which member of the L2 family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum L2Kind {
    /// Warnock's L2-star discrepancy (scipy `"L2-star"`; scipy returns the root).
    L2Star,
    /// Hickernell's centered discrepancy (scipy `"CD"`; scipy returns the square).
    Centered,
    /// Wrap-around discrepancy (scipy `"WD"`; scipy returns the square).
    WrapAround,
    /// Mixture discrepancy (scipy `"MD"`; scipy returns the square).
    Mixture,
    /// Morokoff and Caflisch's unanchored L2 discrepancy (`"L2"`: every box
    /// `[a, b]` of the cube, not only the anchored ones).
    Unanchored,
    /// Hickernell's symmetric L2 discrepancy (`"S2"`).
    Symmetric,
    /// The periodic kernel `P_alpha` of lattice rules (`"periodic"`),
    /// `eta = (-1)^(alpha/2+1) (2 pi)^alpha / alpha! B_alpha({x - y})`,
    /// `alpha` in 2, 4, 6 (the Bernoulli polynomial `B_alpha`).
    Periodic(u8),
}

/// The valid method names, for error messages.
pub const METHOD_NAMES: &str = "one of \"CD\", \"WD\", \"MD\", \"L2-star\", \"L2\" (unanchored), \"S2\" (symmetric), \"periodic\" (alpha = 2, 4 or 6; also \"P2\", \"P4\", \"P6\")";

impl L2Kind {
    /// Whether `scipy.stats.qmc.discrepancy` returns the squared value
    /// (the new kernels follow CD: squared).
    pub fn scipy_squared(self) -> bool {
        !matches!(self, L2Kind::L2Star)
    }

    /// scipy's method name (for the kernels scipy lacks: `"L2"`, `"S2"`,
    /// `"P2"`, `"P4"`, `"P6"`).
    pub fn scipy_name(self) -> &'static str {
        match self {
            L2Kind::L2Star => "L2-star",
            L2Kind::Centered => "CD",
            L2Kind::WrapAround => "WD",
            L2Kind::Mixture => "MD",
            L2Kind::Unanchored => "L2",
            L2Kind::Symmetric => "S2",
            L2Kind::Periodic(4) => "P4",
            L2Kind::Periodic(6) => "P6",
            L2Kind::Periodic(_) => "P2",
        }
    }

    /// The kind named `method` (scipy's names, the command line's names
    /// `l2-star`, `centered`, `wrap-around`, `mixture`, `unanchored`,
    /// `symmetric`, and `periodic` with `alpha`, default 2).
    pub fn from_name(method: &str, alpha: Option<u32>) -> Result<L2Kind, DiscrepancyError> {
        let kind = match method {
            "CD" | "centered" => L2Kind::Centered,
            "WD" | "wrap-around" => L2Kind::WrapAround,
            "MD" | "mixture" => L2Kind::Mixture,
            "L2-star" | "l2-star" => L2Kind::L2Star,
            "L2" | "unanchored" => L2Kind::Unanchored,
            "S2" | "symmetric" => L2Kind::Symmetric,
            "periodic" => return L2Kind::periodic(alpha.unwrap_or(2)),
            "P2" => L2Kind::Periodic(2),
            "P4" => L2Kind::Periodic(4),
            "P6" => L2Kind::Periodic(6),
            m => {
                return Err(DiscrepancyError::InvalidParameter {
                    name: "method",
                    value: format!("{m:?}"),
                    valid: METHOD_NAMES,
                });
            }
        };
        match alpha {
            Some(a) if L2Kind::periodic(a)? != kind => Err(DiscrepancyError::InvalidParameter {
                name: "alpha",
                value: a.to_string(),
                valid:
                    "alpha belongs to method \"periodic\" (and must match \"P2\", \"P4\", \"P6\")",
            }),
            _ => Ok(kind),
        }
    }

    /// The periodic kernel of smoothness `alpha` (2, 4 or 6).
    pub fn periodic(alpha: u32) -> Result<L2Kind, DiscrepancyError> {
        match alpha {
            2 | 4 | 6 => Ok(L2Kind::Periodic(alpha as u8)),
            a => Err(DiscrepancyError::InvalidParameter {
                name: "alpha",
                value: a.to_string(),
                valid: "2, 4 or 6 (the Bernoulli polynomials B_2, B_4, B_6 of the periodic kernel P_alpha)",
            }),
        }
    }

    /// Whether the kernel depends on `x - y mod 1` only (then the
    /// discrepancy of a shifted set is that of the set, and Kronecker and
    /// lattice prefixes take `O(n d)`).
    pub fn shift_invariant(self) -> bool {
        matches!(self, L2Kind::WrapAround | L2Kind::Periodic(_))
    }

    /// Whether the classical definition is the `d`-dimensional term alone.
    fn top_only(self) -> bool {
        matches!(self, L2Kind::L2Star | L2Kind::Unanchored)
    }

    /// `c0 = int int eta` (docs/qmc.md, table 1).
    fn c0(self) -> Dd {
        match self {
            L2Kind::L2Star | L2Kind::WrapAround | L2Kind::Symmetric => ratio(1.0, 3.0),
            L2Kind::Centered | L2Kind::Unanchored => ratio(1.0, 12.0),
            L2Kind::Mixture => ratio(7.0, 12.0),
            L2Kind::Periodic(_) => Dd::ZERO,
        }
    }

    /// `p(x) = int eta(x, y) dy` (docs/qmc.md, table 1), `z = |x - 1/2|`.
    fn p(self, x: f64) -> Dd {
        let xx = Dd::from(x);
        match self {
            L2Kind::L2Star => (Dd::ONE - Dd::mul_f64(x, x)).scale(0.5),
            L2Kind::Centered => {
                let z = dist_half(x);
                (z - z * z).scale(0.5)
            }
            L2Kind::WrapAround => ratio(1.0, 3.0),
            L2Kind::Mixture => {
                let z = dist_half(x);
                ratio(2.0, 3.0) - (z + z * z).scale(0.25)
            }
            L2Kind::Unanchored => (xx * (Dd::ONE - xx)).scale(0.5),
            L2Kind::Symmetric => (xx * (Dd::ONE - xx)).scale(2.0),
            L2Kind::Periodic(_) => Dd::ZERO,
        }
    }

    /// `eta(x, x)` (docs/qmc.md, table 1).
    fn eta_diag(self, x: f64) -> Dd {
        match self {
            L2Kind::L2Star => Dd::ONE - Dd::from(x),
            L2Kind::Centered => dist_half(x),
            L2Kind::WrapAround => Dd::from(0.5),
            L2Kind::Mixture => ratio(7.0, 8.0) - dist_half(x).scale(0.5),
            L2Kind::Unanchored => {
                let xx = Dd::from(x);
                xx * (Dd::ONE - xx)
            }
            L2Kind::Symmetric => Dd::ONE,
            // 2 zeta(alpha)
            L2Kind::Periodic(a) => periodic_scale(a) * bernoulli_at_zero(a),
        }
    }
}

/// `a / b` in double-double.
pub(super) fn ratio(a: f64, b: f64) -> Dd {
    Dd::from(a) / Dd::from(b)
}

/// `|x - 1/2|` exactly, as a double-double.
pub(super) fn dist_half(x: f64) -> Dd {
    let (s, e) = two_sum(x, -0.5);
    Dd::new(s, e).abs()
}

/// pi in double-double.
const PI: Dd = Dd {
    hi: std::f64::consts::PI,
    lo: 1.2246467991473532e-16,
};

/// `(-1)^(alpha/2+1) (2 pi)^alpha / alpha!`: `eta = scale B_alpha`, whose
/// Fourier coefficients are `|h|^-alpha` (docs/qmc.md section 1).
pub(super) fn periodic_scale(alpha: u8) -> Dd {
    let two_pi = PI.scale(2.0);
    let mut v = Dd::ONE;
    for k in 1..=alpha {
        v = v * two_pi / Dd::from(f64::from(k));
    }
    if (alpha / 2).is_multiple_of(2) {
        -v
    } else {
        v
    }
}

/// `B_alpha(0)`: 1/6, -1/30, 1/42.
fn bernoulli_at_zero(alpha: u8) -> Dd {
    match alpha {
        4 => -ratio(1.0, 30.0),
        6 => ratio(1.0, 42.0),
        _ => ratio(1.0, 6.0),
    }
}

/// Coordinate weights of an L2 kernel.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Weights {
    /// The classical definition (scipy's for CD, WD, MD, L2-star): unit
    /// product weights, except L2-star and the unanchored L2, whose
    /// classical values are the `d`-dimensional projection alone.
    #[default]
    Classical,
    /// Product weights `gamma_u = prod_{k in u} gamma_k`, one `gamma_k >= 0`
    /// per coordinate (all 1: the classical CD, WD, MD, S2, periodic).
    Product(Vec<f64>),
    /// POD weights `gamma_u = Gamma_|u| prod_{k in u} gamma_k`:
    /// `product[k] = gamma_k`, `order[l - 1] = Gamma_l` (`l = 1..d`), all `>= 0`.
    Pod {
        /// `gamma_k`, one per coordinate.
        product: Vec<f64>,
        /// `Gamma_l` for `l = 1..d`.
        order: Vec<f64>,
    },
}

/// A kernel with its weights resolved for a dimension.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Spec {
    pub(crate) kind: L2Kind,
    pub(crate) d: usize,
    /// `alpha` of the factors `alpha + beta_k eta` (product forms).
    pub(crate) one: f64,
    /// `beta_k`.
    pub(crate) beta: Vec<f64>,
    /// POD order weights `Gamma_1..Gamma_d` (then `one` is 0 and the
    /// factors are `beta_k eta`).
    pub(crate) order: Option<Vec<f64>>,
}

fn check_weights(name: &'static str, w: &[f64], d: usize) -> Result<(), DiscrepancyError> {
    if w.len() != d {
        return Err(DiscrepancyError::InvalidWeights {
            name,
            detail: format!(
                "{} values given, the points have d = {d} coordinates (one weight per coordinate)",
                w.len()
            ),
        });
    }
    if let Some((k, v)) = w
        .iter()
        .enumerate()
        .find(|(_, v)| !(v.is_finite() && **v >= 0.0))
    {
        return Err(DiscrepancyError::InvalidWeights {
            name,
            detail: format!("entry {k} is {v}; weights must be finite numbers >= 0"),
        });
    }
    Ok(())
}

impl Spec {
    /// Validate `kind` and `weights` for dimension `d`.
    pub(crate) fn new(kind: L2Kind, weights: &Weights, d: usize) -> Result<Self, DiscrepancyError> {
        if let L2Kind::Periodic(a) = kind {
            L2Kind::periodic(u32::from(a))?;
        }
        let (one, beta, order) = match weights {
            Weights::Classical => (if kind.top_only() { 0.0 } else { 1.0 }, vec![1.0; d], None),
            Weights::Product(g) => {
                check_weights("weights", g, d)?;
                (1.0, g.clone(), None)
            }
            Weights::Pod { product, order } => {
                check_weights("weights", product, d)?;
                check_weights("order weights", order, d)?;
                (0.0, product.clone(), Some(order.clone()))
            }
        };
        Ok(Spec {
            kind,
            d,
            one,
            beta,
            order,
        })
    }

    /// The classical kernel of `kind` in dimension `d`.
    pub(crate) fn classical(kind: L2Kind, d: usize) -> Self {
        let one = if kind.top_only() { 0.0 } else { 1.0 };
        Spec {
            kind,
            d,
            one,
            beta: vec![1.0; d],
            order: None,
        }
    }

    /// Whether the fast sweeps (written for the classical kernels) apply.
    pub(crate) fn is_classical(&self) -> bool {
        *self == Spec::classical(self.kind, self.d)
    }

    /// `prod_k (alpha + beta_k g_k)`, or with POD weights
    /// `sum_l Gamma_l e_l(beta_1 g_1, ..., beta_d g_d)` (`e_l` the
    /// elementary symmetric polynomials), in double-double.
    fn combine_dd(&self, g: impl Fn(usize) -> Dd) -> Dd {
        match &self.order {
            None => (0..self.d).fold(Dd::ONE, |p, k| {
                p * (Dd::from(self.one) + Dd::from(self.beta[k]) * g(k))
            }),
            Some(order) => {
                let mut e = vec![Dd::ZERO; self.d + 1];
                e[0] = Dd::ONE;
                for k in 0..self.d {
                    let v = Dd::from(self.beta[k]) * g(k);
                    for l in (1..=k + 1).rev() {
                        e[l] = e[l] + e[l - 1] * v;
                    }
                }
                (1..=self.d).fold(Dd::ZERO, |s, l| s + Dd::from(order[l - 1]) * e[l])
            }
        }
    }

    /// The constant `C` of `D^2 = C - (2/n) S1 + S2 / n^2`.
    pub(crate) fn constant(&self) -> Dd {
        let c0 = self.kind.c0();
        self.combine_dd(|_| c0)
    }

    /// The single-sum term `P(x)` of one point.
    pub(crate) fn single(&self, x: &[f64]) -> Dd {
        self.combine_dd(|k| self.kind.p(x[k]))
    }

    /// The diagonal term `Q(x, x)` of one point.
    pub(crate) fn diag(&self, x: &[f64]) -> Dd {
        self.combine_dd(|k| self.kind.eta_diag(x[k]))
    }

    /// `D^2` from the single sum `S1` and the full double sum `S2` of `n` points.
    pub(crate) fn finish(&self, n: usize, single: Dd, pairs: Dd) -> Dd {
        let n = Dd::from(n as f64);
        self.constant() - single.scale(2.0) / n + pairs / (n * n)
    }
}

/// POD weights of a pair from its per-coordinate factors `beta_k eta_k`:
/// `sum_l Gamma_l e_l` (the elementary symmetric polynomials by the usual
/// recurrence, `O(d^2)`, in a fixed order).
pub(crate) fn pod_pair(order: &[f64], a: &[f64], e: &mut [f64]) -> f64 {
    e.fill(0.0);
    e[0] = 1.0;
    for (k, &v) in a.iter().enumerate() {
        for l in (1..=k + 1).rev() {
            e[l] += e[l - 1] * v;
        }
    }
    order.iter().zip(&e[1..]).map(|(g, e)| g * e).sum()
}
