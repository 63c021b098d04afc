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
use serde::{Deserialize, Serialize};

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
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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
