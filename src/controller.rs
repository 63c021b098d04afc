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

use crate::sensor::Percept;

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

/// Something a controller can be given at each step. Implemented by
/// [`Percept`] and [`Localized`]; the trait is sealed.
pub trait Observation: sealed::Sealed + Sized {
    /// Builds the observation from the sensed percept and the ground truth.
    #[doc(hidden)]
    fn observe(percept: &Percept, truth: &Truth) -> Self;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for crate::sensor::Percept {}
    impl Sealed for super::Localized {}
}

impl Observation for Percept {
    fn observe(percept: &Percept, _truth: &Truth) -> Self {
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
    fn observe(percept: &Percept, truth: &Truth) -> Self {
        Localized {
            percept: percept.clone(),
            truth: *truth,
        }
    }
}

/// A navigation algorithm driven by the [`Simulation`](crate::sim::Simulation).
pub trait Controller {
    /// What this controller observes each step (see the module docs).
    type Input: Observation;

    /// Short stable name (`munav`, `munav-paper`, `bug2-left`, `bug2-right`,
    /// `apf`).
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
    /// measurement ([`crate::munav::Extensions::default`]).
    #[serde(rename = "munav")]
    MuNav,
    /// µNav exactly as published: every extension off
    /// ([`crate::munav::Extensions::NONE`]).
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
}

impl Algorithm {
    /// Every algorithm, in a fixed order.
    pub const ALL: [Algorithm; 5] = [
        Algorithm::MuNav,
        Algorithm::MuNavPaper,
        Algorithm::Bug2Left,
        Algorithm::Bug2Right,
        Algorithm::Apf,
    ];

    /// The stable name, as used by the CLI, the scenario files and JavaScript.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::MuNav => "munav",
            Algorithm::MuNavPaper => "munav-paper",
            Algorithm::Bug2Left => "bug2-left",
            Algorithm::Bug2Right => "bug2-right",
            Algorithm::Apf => "apf",
        }
    }

    /// Parses a stable name; `None` for an unknown one.
    pub fn from_name(name: &str) -> Option<Algorithm> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }
}
