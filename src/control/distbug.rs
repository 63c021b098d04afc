//! DistBug (I. Kamon and E. Rivlin, "Sensory-based motion planning with
//! global proofs", IEEE Trans. Robotics and Automation 13(6), 1997): Bug2's
//! boundary following with a leave rule that uses the free range towards
//! the goal, so the robot leaves an obstacle as soon as it can see that it
//! will get closer than it has ever been.
//!
//! Localised like [`bug2`](crate::control::bug2), and given one range reading along
//! the goal bearing ([`Ranged`]): `F`, the free range towards the goal,
//! capped at the sensing range.
//!
//! # Behaviour
//!
//! - **To goal** (mode 0): along the goal bearing, pushed away from an
//!   obstacle closer than the follow distance; a hit ([`boundary::hits`])
//!   starts boundary following at the hit point `H`, turning left (the
//!   obstacle on the right).
//! - **Boundary following** (mode 1): `d_min` is the smallest distance to
//!   the goal over the path since the hit. Leave (back to mode 0) when
//!   moving towards the goal is free of the closest obstacle (`f·g ≥ 0`)
//!   and either the goal is visible (`d ≤ F − radius`) or
//!   `d − F' ≤ d_min − Step` (Kamon and Rivlin's rule: the free range
//!   promises a point closer than any seen by at least `Step`), with
//!   `F' = F − follow_distance` because this robot, a disc, stops at the
//!   follow distance from what the ray met. `Step` is
//!   the robot's safety margin `follow_distance − radius` (0.1 m for the
//!   default robot). Coming back to `H` without leaving: **unreachable**.
//! - **A hit that breaks the leave's promise** resumes the episode left
//!   (same `H`, same `d_min`) instead of starting one: a new hit point
//!   must be closer to the goal than the last `d_min` by `Step`, which is
//!   the progress Kamon and Rivlin's convergence proof counts on. The
//!   promise rests on one range reading along the sensed goal bearing; a
//!   dropped reading (which reads as nothing within range) or a bearing
//!   off by the noise can make it false, and each false leave used to
//!   start a new episode with `d_min` forgotten, so that the robot could
//!   leave and hit for ever at one spot. Noise-free, a leave's promise is
//!   the free range seen, so the resumed case arises only where the disc
//!   meets a corner beside the ray.
//!
//! Telemetry channels: `mode`, `goal_distance` (m), `free_range` (`F`, m),
//! `min_distance` (`d_min`, m, NaN when not following), `hit_x`, `hit_y`
//! (world frame, m, NaN when not following).

use rand_chacha::ChaCha8Rng;

use crate::control::boundary::{self, Circuit, Pilot, Sensed};
use crate::control::bug2::{Params, Side};
use crate::control::{Controller, Decision, Ranged};
use crate::error::ScenarioError;

/// Telemetry channel names of [`DistBug`].
pub const CHANNELS: &[&str] = &[
    "mode",
    "goal_distance",
    "free_range",
    "min_distance",
    "hit_x",
    "hit_y",
];

/// The boundary-following episode in progress.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Follow {
    hit: Circuit,
    min_distance: f64,
}

/// The DistBug controller (name `distbug`).
#[derive(Clone, Debug)]
pub struct DistBug {
    params: Params,
    pilot: Pilot,
    follow: Option<Follow>,
    /// The episode the robot left last, resumed by a hit that does not
    /// keep the leave's promise.
    left: Option<Follow>,
    goal_distance: f64,
    free_range: f64,
}

impl DistBug {
    /// Builds the controller.
    ///
    /// # Errors
    /// As [`Bug2::new`](crate::control::bug2::Bug2::new).
    pub fn new(params: Params) -> Result<DistBug, ScenarioError> {
        crate::control::bug2::Bug2::new(Side::Left, params)?;
        Ok(DistBug {
            params,
            pilot: Pilot::default(),
            follow: None,
            left: None,
            goal_distance: f64::NAN,
            free_range: f64::NAN,
        })
    }

    /// Kamon and Rivlin's `Step` (m): the safety margin of the follow
    /// distance.
    pub fn step_length(&self) -> f64 {
        self.params.follow_distance - self.params.radius
    }
}

impl Controller for DistBug {
    type Input = Ranged;

    fn name(&self) -> &'static str {
        "distbug"
    }

    fn channels(&self) -> &'static [&'static str] {
        CHANNELS
    }

    fn step(&mut self, input: &Ranged, _rng: &mut ChaCha8Rng) -> Decision {
        let p = self.params;
        let pos = input.truth.position;
        let Sensed {
            local, previous, ..
        } = self
            .pilot
            .sense(&input.percept, &input.truth, p.range, p.dt);
        let d = local.goal_distance;
        let free = input.goal_range.min(p.range);
        self.goal_distance = d;
        self.free_range = free;
        let step = self.step_length();

        match self.follow.as_mut() {
            None => {
                if boundary::hits(local.f, local.rho, local.g, d, &p) {
                    // The leave promised a point `Step` closer than
                    // d_min; short of it, d_min stands.
                    let min_distance = match self.left {
                        Some(left) if d > left.min_distance - step => left.min_distance,
                        _ => d,
                    };
                    self.follow = Some(Follow {
                        hit: Circuit::new(pos),
                        min_distance,
                    });
                }
            }
            Some(follow) => {
                follow.min_distance = follow.min_distance.min(d);
                let visible = d <= free - p.radius;
                // The robot stops following-distance short of what the ray met.
                let reach = (free - p.follow_distance).max(0.0);
                let promising = d - reach <= follow.min_distance - step;
                if local.goal_side_free() && (visible || promising) {
                    self.left = Some(*follow);
                    self.follow = None;
                } else if follow
                    .hit
                    .returned(previous, pos, self.pilot.longest_step(), &p)
                {
                    return Decision::Unreachable;
                }
            }
        }

        let following = self.follow.map(|_| Side::Left);
        let direction = self.pilot.bug_direction(following, &local, &p);
        self.pilot.drive(direction, &p)
    }

    fn telemetry(&self, out: &mut [f64]) {
        let nan = f64::NAN;
        let values = match self.follow {
            None => [0.0, self.goal_distance, self.free_range, nan, nan, nan],
            Some(f) => [
                1.0,
                self.goal_distance,
                self.free_range,
                f.min_distance,
                f.hit.point.x,
                f.hit.point.y,
            ],
        };
        for (slot, value) in out.iter_mut().zip(values) {
            *slot = value;
        }
    }
}
