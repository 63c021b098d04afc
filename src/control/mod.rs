//! The interface shared by every navigation algorithm.
//!
//! A controller is called once per simulation step with an *observation* and
//! answers with a [`Decision`]. What a controller may observe is fixed by its
//! associated type [`Controller::Input`]:
//!
//! - [`Percept`]: only what the paper's robot senses
//!   (goal bearing and closest-obstacle vector, in F_R). µNav and APF use
//!   this. A `Percept` holds no position, so a controller whose input is a
//!   `Percept` cannot localise itself — this is enforced by the type system,
//!   not by discipline.
//! - [`Localized`]: the percept plus the robot's true pose and the goal's
//!   position in the world frame. Bug2 needs this (information class I4 in
//!   the paper's section II) and asks for it explicitly.
//!
//! The simulation builds the input a controller asks for through the
//! [`Observation`] trait, whose only constructor is crate-private.
//!
//! Controllers also declare named per-step telemetry channels
//! ([`Controller::channels`]) that the simulation records every step.

use nalgebra::{Point2, Vector2};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::sensor::{Percept, Scan, SensorModel};
use crate::world::World;

pub mod apf;
pub mod boundary;
pub mod bug1;
pub mod bug2;
pub mod distbug;
pub mod munav;
pub mod tangent_bug;
pub mod wall_follower;

/// The robot's body and motion limits.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotConfig {
    /// Radius of the disc-shaped body (m), > 0.
    pub radius: f64,
    /// Speed limit (m/s), > 0.
    pub speed: f64,
    /// Optional turn-rate limit (rad/s), > 0; `None` turns instantly.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_turn_rate: Option<f64>,
}

impl Default for RobotConfig {
    fn default() -> Self {
        RobotConfig {
            radius: 0.1,
            speed: 0.5,
            max_turn_rate: None,
        }
    }
}

/// What a controller decides at one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Decision {
    /// Move with this velocity, in the robot frame F_R (m/s). The
    /// simulation clips it to the robot's speed and turn-rate limits and
    /// stops it at obstacles.
    Move(Vector2<f64>),
    /// The algorithm concludes that the goal cannot be reached (e.g. Bug2
    /// returning to its hit point). The run ends with status `unreachable`.
    Unreachable,
}

/// Ground truth the simulation knows and may hand to a controller that
/// asks for it. Constructed only by the simulation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Truth {
    /// Robot centre, world frame (m).
    pub position: Point2<f64>,
    /// Direction of motion, world frame (rad, counter-clockwise from +x).
    pub heading: f64,
    /// Goal position, world frame (m).
    pub goal: Point2<f64>,
}

/// The simulation's means of taking a range scan for a controller that asks
/// for one ([`Ranged`], [`Scanned`]). Constructed only by the simulation.
pub struct Scanner<'a> {
    pub(crate) world: &'a World,
    pub(crate) sensor: &'a SensorModel,
    pub(crate) rng: &'a mut ChaCha8Rng,
}

impl Scanner<'_> {
    /// Scans with `rays` rays plus the goal ray, at the true pose.
    fn scan(&mut self, percept: &Percept, truth: &Truth, rays: usize) -> Scan {
        self.sensor.scan(
            self.world,
            truth.position,
            truth.heading,
            percept.goal_bearing,
            rays,
            self.rng,
        )
    }
}

/// Something a controller can be given at each step. Implemented by
/// [`Percept`], [`Localized`], [`Ranged`] and [`Scanned`]; the trait is
/// sealed.
pub trait Observation: sealed::Sealed + Sized {
    /// Builds the observation from the sensed percept and the ground truth,
    /// scanning when the observation holds a scan.
    #[doc(hidden)]
    fn observe(percept: &Percept, truth: &Truth, scanner: &mut Scanner<'_>) -> Self;
    /// Whether the observation holds the truth. A controller whose
    /// observation does not hold it is given a `Truth` whose heading is
    /// NaN, so the simulation need not compute the heading's angle.
    #[doc(hidden)]
    const TRUTH: bool = true;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for crate::sensor::Percept {}
    impl Sealed for super::Localized {}
    impl Sealed for super::Ranged {}
    impl Sealed for super::Scanned {}
}

impl Observation for Percept {
    const TRUTH: bool = false;
    fn observe(percept: &Percept, _truth: &Truth, _scanner: &mut Scanner<'_>) -> Self {
        percept.clone()
    }
}

/// A percept plus the robot's pose: for baselines that need self-localisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Localized {
    /// What the sensors report, in F_R (possibly noisy).
    pub percept: Percept,
    /// The robot's true position and heading and the goal, world frame.
    pub truth: Truth,
}

impl Observation for Localized {
    fn observe(percept: &Percept, truth: &Truth, _scanner: &mut Scanner<'_>) -> Self {
        Localized {
            percept: percept.clone(),
            truth: *truth,
        }
    }
}

/// A [`Localized`] observation plus the free range towards the goal: the
/// [`Scan::goal_range`] of one ray along the sensed goal bearing (DistBug,
/// the wall follower).
#[derive(Clone, Debug, PartialEq)]
pub struct Ranged {
    /// What the sensors report, in F_R (possibly noisy).
    pub percept: Percept,
    /// The robot's true position and heading and the goal, world frame.
    pub truth: Truth,
    /// Free range (m) along the sensed goal bearing, `INFINITY` when the
    /// ray meets nothing within the sensing range.
    pub goal_range: f64,
}

impl Observation for Ranged {
    fn observe(percept: &Percept, truth: &Truth, scanner: &mut Scanner<'_>) -> Self {
        Ranged {
            percept: percept.clone(),
            truth: *truth,
            goal_range: scanner.scan(percept, truth, 0).goal_range,
        }
    }
}

/// A [`Localized`] observation plus a full range scan of
/// [`SCAN_RAYS`](crate::sensor::SCAN_RAYS) rays in F_R (TangentBug).
#[derive(Clone, Debug, PartialEq)]
pub struct Scanned {
    /// What the sensors report, in F_R (possibly noisy).
    pub percept: Percept,
    /// The robot's true position and heading and the goal, world frame.
    pub truth: Truth,
    /// The scan, robot frame F_R.
    pub scan: Scan,
}

impl Observation for Scanned {
    fn observe(percept: &Percept, truth: &Truth, scanner: &mut Scanner<'_>) -> Self {
        Scanned {
            percept: percept.clone(),
            truth: *truth,
            scan: scanner.scan(percept, truth, crate::sensor::SCAN_RAYS),
        }
    }
}

/// A navigation algorithm driven by the [`Simulation`](crate::sim::Simulation).
pub trait Controller {
    /// What this controller observes each step (see the module docs).
    type Input: Observation;

    /// Short stable name (`munav`, `munav-paper`, `bug2-left`, `bug2-right`,
    /// `apf`, `bug1`, `distbug`, `tangent-bug`, `wall-left`, `wall-right`).
    fn name(&self) -> &'static str;

    /// Names of the telemetry channels written by [`Controller::telemetry`],
    /// in order. Fixed for the controller's lifetime.
    fn channels(&self) -> &'static [&'static str];

    /// Decides the next motion. `rng` is the simulation's seeded generator
    /// (µNav draws K2 from it); controllers must use no other randomness.
    fn step(&mut self, input: &Self::Input, rng: &mut ChaCha8Rng) -> Decision;

    /// Writes the current value of each channel, after [`Controller::step`];
    /// `out.len() == self.channels().len()`.
    fn telemetry(&self, out: &mut [f64]);
}

/// How far (m) inside the edge of the disc a reading proves free
/// [`within_sensed_disc`] keeps the robot's body.
pub const STEP_CLEARANCE: f64 = 1e-4;

/// The command `v` (F_R, m/s) shortened, when needed, so that the step it
/// makes in `dt` s (at most `speed`·dt long: the simulation caps the speed
/// at the robot's limit `speed`, m/s) keeps a body of `radius` m inside the
/// disc the reading `obstacle` (the percept's closest-obstacle vector r,
/// F_R) proves free of obstacles, less [`STEP_CLEARANCE`]: every obstacle
/// point is at least the sensed range |r| from the robot's centre, or at
/// least `range` (the sensor's range, m) when nothing is sensed. A step of
/// at most `|r| − radius − STEP_CLEARANCE` therefore cannot reach an
/// obstacle, whatever its direction and whatever lies beyond the disc (a
/// wall end ahead, a thin wall, a corner): what a discrete time step needs
/// and continuous time gives for free. A step that fits is returned
/// unchanged, so a controller whose steps are short against its clearance
/// (every default, noise-free) runs exactly as without it.
///
/// A step that does not fit is shortened to fit, which can bring the body
/// to [`STEP_CLEARANCE`] of the disc's edge (pressed against a wall; a
/// start touching one). From there the shortened step would not move it,
/// so where it is longer the part of `v` leading away from the closest
/// point is the move, its step at most the disc's edge less
/// [`crate::world::CONTACT_MARGIN`]
/// (inside the disc: still proven free, in any direction the simulation
/// turns it, e.g. under a turn-rate limit), and at least [`STEP_CLEARANCE`]
/// (a body within that of the margin: pushed against a wall, whose push
/// stops it the margin short, or started touching one). The clearance then
/// grows by a factor at each step that leads away.
///
/// The disc is as exact as the reading: range noise makes it uncertain by
/// as much, and a dropped reading (nothing sensed) cannot be told from open
/// space here. Every controller of the crate ends its step with it (in
/// wasm as a call, not a copy in each controller, for the module's size).
#[cfg_attr(target_arch = "wasm32", inline(never))]
pub fn within_sensed_disc(
    v: Vector2<f64>,
    obstacle: Option<Vector2<f64>>,
    range: f64,
    radius: f64,
    speed: f64,
    dt: f64,
) -> Vector2<f64> {
    let sensed = obstacle.map(|r| (r, r.norm()));
    within_sensed_disc_measured(v, v.norm(), sensed, range, radius, speed, dt)
}

/// [`within_sensed_disc`] given the lengths it needs: `norm` = |v| and the
/// reading with its range |r|, for a controller that has computed them
/// already (the same bits as computing them here). Not inlined into the
/// controllers in wasm, where each copy would cost the module's size.
#[cfg_attr(target_arch = "wasm32", inline(never))]
pub(crate) fn within_sensed_disc_measured(
    v: Vector2<f64>,
    norm: f64,
    obstacle: Option<(Vector2<f64>, f64)>,
    range: f64,
    radius: f64,
    speed: f64,
    dt: f64,
) -> Vector2<f64> {
    let rho = obstacle.map_or(range, |(_, rho)| rho.min(range));
    let allowed = rho - radius - STEP_CLEARANCE;
    let step = norm.min(speed) * dt;
    // A step that fits (or a NaN, left to the simulation's checks).
    if step <= allowed || step.is_nan() {
        return v;
    }
    // Shortened to fit: the speed becomes allowed / dt, below the limit
    // (allowed < step).
    let fitted = if allowed > 0.0 {
        v * (allowed / (norm * dt))
    } else {
        Vector2::zeros()
    };
    // Within STEP_CLEARANCE of the contact margin (a start that touches,
    // which validation allows; a push, which stops the body the margin
    // short of the wall), the disc's edge would stop the way out below the
    // coordinates' rounding too: a step of STEP_CLEARANCE straight away
    // from the closest point, the only one known, is taken then.
    let edge = (rho - radius - crate::world::CONTACT_MARGIN).max(STEP_CLEARANCE);
    let away = match obstacle {
        Some((r, rho)) if rho > 0.0 && dt > 0.0 => {
            let away = -r / rho;
            away * v.dot(&away).max(0.0).min(speed).min(edge / dt)
        }
        _ => Vector2::zeros(),
    };
    if away.norm() > fitted.norm() {
        away
    } else {
        fitted
    }
}

/// The algorithms this crate provides, by their stable names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Algorithm {
    /// µNav, section III–VI of the paper, with the extensions chosen by
    /// measurement ([`crate::control::munav::Extensions::default`]).
    #[serde(rename = "munav")]
    MuNav,
    /// µNav exactly as published: every extension off
    /// ([`crate::control::munav::Extensions::NONE`]).
    #[serde(rename = "munav-paper")]
    MuNavPaper,
    /// Bug2 keeping the obstacle on its right (turns left on contact).
    #[serde(rename = "bug2-left")]
    Bug2Left,
    /// Bug2 keeping the obstacle on its left (turns right on contact).
    #[serde(rename = "bug2-right")]
    Bug2Right,
    /// Plain gradient descent on µNav's potential.
    #[serde(rename = "apf")]
    Apf,
    /// Bug1: circumnavigate, leave at the closest point ([`crate::control::bug1`]).
    #[serde(rename = "bug1")]
    Bug1,
    /// DistBug: Bug2's following with a free-range leave rule
    /// ([`crate::control::distbug`]).
    #[serde(rename = "distbug")]
    DistBug,
    /// TangentBug: motion to goal through the scan's discontinuities
    /// ([`crate::control::tangent_bug`]).
    #[serde(rename = "tangent-bug")]
    TangentBug,
    /// Wall follower keeping the wall on its right (turns left)
    /// ([`crate::control::wall_follower`]).
    #[serde(rename = "wall-left")]
    WallLeft,
    /// Wall follower keeping the wall on its left (turns right).
    #[serde(rename = "wall-right")]
    WallRight,
}

impl Algorithm {
    /// Every algorithm, in a fixed order.
    pub const ALL: [Algorithm; 10] = [
        Algorithm::MuNav,
        Algorithm::MuNavPaper,
        Algorithm::Bug2Left,
        Algorithm::Bug2Right,
        Algorithm::Apf,
        Algorithm::Bug1,
        Algorithm::DistBug,
        Algorithm::TangentBug,
        Algorithm::WallLeft,
        Algorithm::WallRight,
    ];

    /// The stable name, as used by the CLI, the scenario files and JavaScript.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::MuNav => "munav",
            Algorithm::MuNavPaper => "munav-paper",
            Algorithm::Bug2Left => "bug2-left",
            Algorithm::Bug2Right => "bug2-right",
            Algorithm::Apf => "apf",
            Algorithm::Bug1 => "bug1",
            Algorithm::DistBug => "distbug",
            Algorithm::TangentBug => "tangent-bug",
            Algorithm::WallLeft => "wall-left",
            Algorithm::WallRight => "wall-right",
        }
    }

    /// Parses a stable name; `None` for an unknown one.
    pub fn from_name(name: &str) -> Option<Algorithm> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_that_fits_is_unchanged_and_a_longer_one_shortened() {
        let v = Vector2::new(0.5, 0.0);
        // Obstacle 0.3 m ahead, radius 0.1 m: 0.025 m fits, 0.5 m does not.
        let wall = Some(Vector2::new(0.3, 0.0));
        assert_eq!(within_sensed_disc(v, wall, 1.0, 0.1, 0.5, 0.05), v);
        let short = within_sensed_disc(v, wall, 1.0, 0.1, 0.5, 1.0);
        assert!(
            (short.norm() - (0.2 - STEP_CLEARANCE)).abs() < 1e-12,
            "{short}"
        );
        assert!(short.y == 0.0 && short.x > 0.0);
        // A command above the speed limit is measured at the limit.
        let fast = Vector2::new(5.0, 0.0);
        assert_eq!(within_sensed_disc(fast, wall, 1.0, 0.1, 0.5, 0.05), fast);
        let clipped = within_sensed_disc(fast, wall, 1.0, 0.1, 0.5, 1.0);
        assert!(clipped.norm() * 1.0 <= 0.2 - STEP_CLEARANCE + 1e-12);
        // Nothing sensed: the sensor's range bounds the step.
        let blind = within_sensed_disc(v, None, 0.3, 0.1, 0.5, 1.0);
        assert!((blind.norm() - (0.2 - STEP_CLEARANCE)).abs() < 1e-12);
    }

    #[test]
    fn at_the_edge_only_the_way_out_moves() {
        // Body touching the point 0.1 m ahead (radius 0.1 m).
        let wall = Some(Vector2::new(0.100_000_001, 0.0));
        let into = Vector2::new(0.5, 0.0);
        assert_eq!(
            within_sensed_disc(into, wall, 1.0, 0.1, 0.5, 0.05),
            Vector2::zeros()
        );
        let along_and_out = Vector2::new(-0.3, 0.4);
        let out = within_sensed_disc(along_and_out, wall, 1.0, 0.1, 0.5, 0.05);
        assert!(out.x < 0.0 && out.y == 0.0, "{out}");
        assert!(out.norm() * 0.05 <= STEP_CLEARANCE + 1e-15);
        // Just outside the margin: the way out, STEP_CLEARANCE long.
        let near = Some(Vector2::new(0.1 + 0.5 * STEP_CLEARANCE, 0.0));
        let out = within_sensed_disc(along_and_out, near, 1.0, 0.1, 0.5, 0.05);
        assert!(out.x < 0.0 && out.y == 0.0, "{out}");
        assert!(out.norm() * 0.05 <= STEP_CLEARANCE + 1e-15);
    }
}
