//! Butcher tableaux stored as sparse rows, shared by the adaptive and the
//! fixed-step drivers.

use crate::dop853_coeffs as d8;
use crate::options::MethodDefaults;

/// A method: rows `0..ynew` are stages (row `ynew` gives the new solution,
/// evaluated at `t + h` as the FSAL stage where `fsal_eval`), rows after
/// `ynew + 1` are the extra dense-output stages.
pub(crate) struct Tableau {
    pub c: &'static [f64],
    pub a: &'static [&'static [(usize, f64)]],
    /// Row index of the new solution (= number of stages before it).
    pub ynew: usize,
    /// The error estimate uses the FSAL stage `k[ynew]` (DOPRI5).
    pub err_uses_fsal: bool,
    /// Order used by the initial step selection (Hairer's `iord`).
    pub order: f64,
    /// Exponent of the step controller (1/5 for DOPRI5, 1/8 for DOP853).
    pub expo: f64,
    /// PI coefficient: `expo1 = expo - beta_coef * beta`.
    pub beta_coef: f64,
    pub defaults: MethodDefaults,
}

/// DOPRI5 (Dormand & Prince 1980; Hairer, Norsett, Wanner, Solving ODEs I, table II.5.2).
pub(crate) static DOPRI5: Tableau = Tableau {
    c: &[0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0],
    a: &[
        &[],
        &[(0, 0.2)],
        &[(0, 3.0 / 40.0), (1, 9.0 / 40.0)],
        &[(0, 44.0 / 45.0), (1, -56.0 / 15.0), (2, 32.0 / 9.0)],
        &[
            (0, 19372.0 / 6561.0),
            (1, -25360.0 / 2187.0),
            (2, 64448.0 / 6561.0),
            (3, -212.0 / 729.0),
        ],
        &[
            (0, 9017.0 / 3168.0),
            (1, -355.0 / 33.0),
            (2, 46732.0 / 5247.0),
            (3, 49.0 / 176.0),
            (4, -5103.0 / 18656.0),
        ],
        &[
            (0, 35.0 / 384.0),
            (2, 500.0 / 1113.0),
            (3, 125.0 / 192.0),
            (4, -2187.0 / 6784.0),
            (5, 11.0 / 84.0),
        ],
    ],
    ynew: 6,
    err_uses_fsal: true,
    order: 5.0,
    expo: 0.2,
    beta_coef: 0.75,
    defaults: MethodDefaults {
        beta: 0.04,
        fac_min: 0.2,
        fac_max: 10.0,
    },
};

/// DOPRI5 error weights `b - b_hat` (7 stages, the last is the FSAL stage).
pub(crate) const DOPRI5_E: [(usize, f64); 6] = [
    (0, 71.0 / 57600.0),
    (2, -71.0 / 16695.0),
    (3, 71.0 / 1920.0),
    (4, -17253.0 / 339200.0),
    (5, 22.0 / 525.0),
    (6, -1.0 / 40.0),
];

/// Shampine's 4th-order dense output of DOPRI5 (Hairer's `d1..d7`).
pub(crate) const DOPRI5_D: [(usize, f64); 6] = [
    (0, -12715105075.0 / 11282082432.0),
    (2, 87487479700.0 / 32700410799.0),
    (3, -10690763975.0 / 1880347072.0),
    (4, 701980252875.0 / 199316789632.0),
    (5, -1453857185.0 / 822651844.0),
    (6, 69997945.0 / 29380423.0),
];

/// DOP853 (Hairer, Norsett, Wanner, Solving ODEs I, sec. II.10).
pub(crate) static DOP853: Tableau = Tableau {
    c: &d8::C,
    a: &d8::A,
    ynew: 12,
    err_uses_fsal: false,
    order: 8.0,
    expo: 0.125,
    beta_coef: 0.2,
    defaults: MethodDefaults {
        beta: 0.0,
        fac_min: 0.333,
        fac_max: 6.0,
    },
};

/// Classic fourth-order Runge-Kutta.
#[cfg(feature = "bvp")]
pub(crate) static RK4: Tableau = Tableau {
    c: &[0.0, 0.5, 0.5, 1.0, 1.0],
    a: &[
        &[],
        &[(0, 0.5)],
        &[(1, 0.5)],
        &[(2, 1.0)],
        &[
            (0, 1.0 / 6.0),
            (1, 1.0 / 3.0),
            (2, 1.0 / 3.0),
            (3, 1.0 / 6.0),
        ],
    ],
    ynew: 4,
    err_uses_fsal: false,
    order: 4.0,
    expo: 0.25,
    beta_coef: 0.0,
    defaults: MethodDefaults {
        beta: 0.0,
        fac_min: 0.2,
        fac_max: 10.0,
    },
};
