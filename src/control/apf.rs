//! Artificial potential field (APF) baseline: plain gradient descent on the
//! same obstacle potential as µNav (Khatib-style repulsion, see
//! `ALGORITHM.md` eq. (1)–(2) and section III of Mastrogiovanni, Sgorbissa
//! and Zaccaria 2009) plus a constant-strength attraction along the goal
//! bearing.
//!
//! With `ρ = |r|` the distance to the closest obstacle point and `f = −r/ρ`
//! the unit repulsive direction (robot frame F_R):
//!
//! ```text
//! U(ρ)     = (1/ρ − 1/ρmax)²                 for ρ ≤ ρmax, else 0
//! dU/dρ    = −(2/ρ²)·(1/ρ − 1/ρmax)          for ρ ≤ ρmax, else 0
//! w        = g + k·|dU/dρ|·f
//! v        = Vref · w / max(1, |w|)          (F_R, m/s)
//! ```
//!
//! `k` is set so that head-on the repulsion balances the attraction at the
//! [`Params::standoff`] distance: `k = 1 / |dU/dρ(standoff)|`. The norm of
//! `w` is clipped, not normalised, so the robot slows down and stops where
//! the two forces cancel: at a local minimum of the combined field (a
//! U-shaped trap facing the goal), which is exactly the weakness µNav's
//! boundary following removes. It uses only the [`Percept`].

use nalgebra::Vector2;
use rand_chacha::ChaCha8Rng;

use crate::control::{Controller, Decision, RobotConfig, munav};
use crate::error::ScenarioError;
use crate::sensor::{Percept, SensorConfig};

/// The obstacle potential `U(ρ) = (1/ρ − 1/ρmax)²` for `0 < ρ ≤ ρmax`, 0
/// beyond (dimensionless; `ρ`, `ρmax` in m). Infinite at `ρ ≤ 0`.
pub fn potential(rho: f64, rho_max: f64) -> f64 {
    if rho > rho_max {
        return 0.0;
    }
    if rho <= 0.0 {
        return f64::INFINITY;
    }
    let a = 1.0 / rho - 1.0 / rho_max;
    a * a
}

/// `dU/dρ = −(2/ρ²)(1/ρ − 1/ρmax)` for `0 < ρ ≤ ρmax`, 0 beyond (1/m);
/// ≤ 0. Negative infinity at `ρ ≤ 0`.
pub fn potential_slope(rho: f64, rho_max: f64) -> f64 {
    if rho > rho_max {
        return 0.0;
    }
    if rho <= 0.0 {
        return f64::NEG_INFINITY;
    }
    -(2.0 / (rho * rho)) * (1.0 / rho - 1.0 / rho_max)
}

/// APF parameters.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Params {
    /// ρmax: distance beyond which obstacles do not repel (m), > 0.
    pub rho_max: f64,
    /// Vref: speed far from obstacles (m/s), > 0.
    pub v_ref: f64,
    /// Distance from the robot's centre to an obstacle straight ahead at
    /// which repulsion equals attraction (m), in (0, ρmax).
    pub standoff: f64,
}

impl Params {
    /// Parameters for a robot, its sensor and µNav's parameters `munav`:
    /// ρmax is µNav's `rho_max` capped by the sensing range, Vref is the
    /// robot's speed, and the standoff is twice the robot's radius (capped
    /// at ρmax/2).
    pub fn for_robot(robot: &RobotConfig, sensor: &SensorConfig, munav: &munav::Params) -> Params {
        let rho_max = munav.rho_max.min(sensor.range);
        Params {
            rho_max,
            v_ref: robot.speed,
            standoff: (2.0 * robot.radius).min(0.5 * rho_max),
        }
    }
}

/// The APF controller (name `apf`). Channels: `u` (the potential U at the
/// current percept, dimensionless) and `grad_u` (`|dU/dρ|`, 1/m).
#[derive(Clone, Debug)]
pub struct Apf {
    params: Params,
    gain: f64,
    u: f64,
    grad: f64,
    /// The body's radius (m), the sensor's range (m) and the time step
    /// (s) of [`Apf::with_body`], for [`crate::control::within_sensed_disc`].
    body: (f64, f64, f64),
    /// After a reading closer than [`DROPOUT_RANGE_FRACTION`] of the
    /// range: how far (m) the body may still move and stay in the disc it
    /// proved free, and the time (s) since it without a reading.
    blind: Option<(f64, f64)>,
}

/// A reading closer than this fraction of the sensing range cannot vanish
/// in one step by motion: its vanishing is a dropped reading.
const DROPOUT_RANGE_FRACTION: f64 = 0.9;

/// Telemetry channel names of [`Apf`].
pub const CHANNELS: &[&str] = &["u", "grad_u"];

impl Apf {
    /// Builds the controller.
    ///
    /// # Errors
    /// [`ScenarioError::InvalidParameter`] when a parameter is not finite,
    /// not positive, or the standoff is not below ρmax.
    pub fn new(params: Params) -> Result<Apf, ScenarioError> {
        let bad = |field: &str, problem: &str| {
            Err(ScenarioError::InvalidParameter {
                field: format!("apf.{field}"),
                problem: problem.into(),
            })
        };
        for (field, value) in [
            ("rho_max", params.rho_max),
            ("v_ref", params.v_ref),
            ("standoff", params.standoff),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return bad(field, "must be a finite number > 0");
            }
        }
        if params.standoff >= params.rho_max {
            return bad("standoff", "must be smaller than rho_max");
        }
        let gain = 1.0 / potential_slope(params.standoff, params.rho_max).abs();
        Ok(Apf {
            params,
            gain,
            u: 0.0,
            grad: 0.0,
            body: (0.0, f64::INFINITY, 0.0),
            blind: None,
        })
    }

    /// Sets the robot's body radius (m), the sensor's range (m) and the
    /// time step (s), so that no step leaves the disc the reading proves
    /// free ([`crate::control::within_sensed_disc`]); the simulation passes
    /// the scenario's. Without it (radius 0, range ∞, dt 0) the command is
    /// never shortened. A reading that vanishes although it was closer
    /// than 0.9 of the range (a dropout: it cannot have left the range in
    /// one step) keeps the body, for up to [`munav::BLIND_TIME`], in the
    /// disc the last real reading proved free: the steps taken since are
    /// summed, so no frame is needed. Values that are not finite and ≥ 0 (the range: > 0)
    /// are taken as those.
    pub fn with_body(mut self, radius: f64, range: f64, dt: f64) -> Apf {
        let ok = |x: f64| x.is_finite() && x >= 0.0;
        self.body = (
            if ok(radius) { radius } else { 0.0 },
            if ok(range) && range > 0.0 {
                range
            } else {
                f64::INFINITY
            },
            if ok(dt) { dt } else { 0.0 },
        );
        self
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }
}

impl Controller for Apf {
    type Input = Percept;

    fn name(&self) -> &'static str {
        "apf"
    }

    fn channels(&self) -> &'static [&'static str] {
        CHANNELS
    }

    fn step(&mut self, percept: &Percept, _rng: &mut ChaCha8Rng) -> Decision {
        let mut w = percept.goal_bearing;
        self.u = 0.0;
        self.grad = 0.0;
        if let Some(r) = percept.obstacle {
            let rho = r.norm();
            if rho > 0.0 && rho <= self.params.rho_max {
                self.u = potential(rho, self.params.rho_max);
                self.grad = potential_slope(rho, self.params.rho_max).abs();
                let f: Vector2<f64> = -r / rho;
                w += f * (self.gain * self.grad);
            }
        }
        let norm = w.norm();
        if !norm.is_finite() {
            return Decision::Move(Vector2::zeros());
        }
        let (radius, range, dt) = self.body;
        let mut v = w * (self.params.v_ref / norm.max(1.0));
        // A dropped reading: no farther than the disc the last real one
        // proved free, for at most `munav::BLIND_TIME` (the distance moved
        // since is at most the sum of the steps, whatever the frame did).
        match (percept.obstacle, self.blind) {
            (Some(r), _) => {
                let rho = r.norm();
                self.blind = (rho < DROPOUT_RANGE_FRACTION * range.min(self.params.rho_max))
                    .then_some((rho - radius - crate::control::STEP_CLEARANCE, 0.0));
            }
            (None, Some((left, time))) if time + dt <= munav::BLIND_TIME + 1e-9 => {
                let step = v.norm() * dt;
                let allowed = left.max(0.0);
                if step > allowed {
                    v *= allowed / step;
                }
                self.blind = Some((left - v.norm() * dt, time + dt));
            }
            (None, _) => self.blind = None,
        }
        Decision::Move(crate::control::within_sensed_disc(
            v,
            percept.obstacle,
            range,
            radius,
            self.params.v_ref,
            dt,
        ))
    }

    fn telemetry(&self, out: &mut [f64]) {
        for (slot, value) in out.iter_mut().zip([self.u, self.grad]) {
            *slot = value;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn apf() -> Result<Apf, ScenarioError> {
        Apf::new(Params {
            rho_max: 1.0,
            v_ref: 0.5,
            standoff: 0.2,
        })
    }

    #[test]
    fn potential_known_values() {
        assert_eq!(potential(0.5, 1.0), 1.0);
        assert_eq!(potential(1.5, 1.0), 0.0);
        assert_eq!(potential_slope(0.5, 1.0), -8.0);
        assert_eq!(potential_slope(2.0, 1.0), 0.0);
    }

    #[test]
    fn free_space_goes_to_goal_at_vref() -> Result<(), ScenarioError> {
        let mut c = apf()?;
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let p = Percept {
            goal_bearing: Vector2::new(0.0, 1.0),
            obstacle: None,
        };
        assert_eq!(c.step(&p, &mut rng), Decision::Move(Vector2::new(0.0, 0.5)));
        Ok(())
    }

    #[test]
    fn balances_at_standoff_head_on() -> Result<(), ScenarioError> {
        let mut c = apf()?;
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let p = Percept {
            goal_bearing: Vector2::x(),
            obstacle: Some(Vector2::new(0.2, 0.0)),
        };
        let Decision::Move(v) = c.step(&p, &mut rng) else {
            return Err(ScenarioError::Malformed("unexpected decision".into()));
        };
        assert!(v.norm() < 1e-12, "{v}");
        Ok(())
    }

    #[test]
    fn rejects_standoff_beyond_range() {
        assert!(
            Apf::new(Params {
                rho_max: 1.0,
                v_ref: 0.5,
                standoff: 1.0
            })
            .is_err()
        );
    }
}
