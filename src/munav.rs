//! µNav (Mastrogiovanni, Sgorbissa, Zaccaria 2009), sections III–VI.
//!
//! Work in progress: the parameter struct is the fixed interface; the
//! controller is being written (issue 3).

use serde::{Deserialize, Serialize};

/// µNav's tunable parameters (the paper gives no numbers; see each field).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// ρmax: range beyond which obstacles do not contribute to U (m), > 0.
    pub rho_max: f64,
    /// UL0: initial (minimum) equipotential followed around obstacles.
    pub ul0: f64,
    /// ULmax: maximum equipotential, ≥ UL0.
    pub ul_max: f64,
    /// λ1 of the sigmoid Wf (8).
    pub lambda1: f64,
    /// λ2 of the sigmoid Wf (8).
    pub lambda2: f64,
    /// K1 > 1 of Algorithm 1 line 10.
    pub k1: f64,
    /// Kgain ≪ 1 scaling the random K2 of Algorithm 1 line 16.
    pub k_gain: f64,
    /// ε ≥ 0 of αub (13) (rad/s).
    pub epsilon: f64,
    /// Vref: reference speed of the motion laws (4), (9) (m/s).
    pub v_ref: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            rho_max: 1.0,
            ul0: 1.0,
            ul_max: 16.0,
            lambda1: 1.0,
            lambda2: 1.0,
            k1: 4.0,
            k_gain: 0.01,
            epsilon: 0.01,
            v_ref: 0.5,
        }
    }
}
