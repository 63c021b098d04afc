//! Bug1 (V. J. Lumelsky and A. A. Stepanov, "Path-planning strategies for a
//! point mobile automaton moving amidst unknown obstacles of arbitrary
//! shape", Algorithmica 2, 1987): go round the whole obstacle, then leave
//! it at the point of its boundary closest to the goal.
//!
//! Like [`bug2`](crate::control::bug2) it is localised ([`Localized`]: the true pose
//! and the goal, world frame) and senses obstacles only through the
//! percept's closest-obstacle vector, with a range sensor instead of the
//! original touch sensor; the boundary is followed at
//! [`Params::follow_distance`](crate::control::bug2::Params::follow_distance).
//!
//! # Behaviour
//!
//! - **To goal** (mode 0): along the goal bearing, pushed away from an
//!   obstacle closer than the follow distance. A hit ([`boundary::hits`])
//!   starts a circumnavigation at the hit point `H`.
//! - **Circumnavigate** (mode 1): follow the boundary turning left (the
//!   obstacle on the right), recording the closest point `Q` to the goal
//!   seen so far, its distance `d_Q` and the path length from `H` to it.
//!   Back at `H` (a [`Circuit`]), with `L` the length of the circuit: if
//!   `Q` is not closer to the goal than `H` by the leave margin, the goal is
//!   **unreachable**; otherwise
//! - **Return to Q** (mode 2) by the shorter way round: onwards if the
//!   path length to `Q` is at most `L/2`, else following the other way.
//!   At `Q`, if the obstacle lies towards the goal (`f·g < 0` within the
//!   follow distance) the goal is **unreachable** (Lumelsky–Stepanov's
//!   test); otherwise the robot leaves towards the goal (mode 0).
//!
//! The path is bounded by `D + 1.5·Σ pᵢ` (D the start–goal distance, pᵢ the
//! perimeters of the obstacles met — here the perimeters of the curves
//! followed, at the follow distance from the obstacles).
//!
//! Telemetry channels: `mode` (0, 1, 2 as above), `goal_distance` (m),
//! `hit_distance` (`H`'s distance to the goal, m, NaN outside an
//! obstacle), `best_distance` (`d_Q`, m, NaN outside), and the points `H`
//! and `Q` in the world frame (`hit_x`, `hit_y`, `best_x`, `best_y`, m,
//! NaN outside).

use nalgebra::Point2;
use rand_chacha::ChaCha8Rng;

use crate::control::boundary::{self, Circuit, Pilot, Sensed};
use crate::control::bug2::{Params, Side};
use crate::control::{Controller, Decision, Localized};
use crate::error::ScenarioError;
use crate::geometry::point_segment_distance;

/// Telemetry channel names of [`Bug1`].
pub const CHANNELS: &[&str] = &[
    "mode",
    "goal_distance",
    "hit_distance",
    "best_distance",
    "hit_x",
    "hit_y",
    "best_x",
    "best_y",
];

/// One obstacle's circumnavigation.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Tour {
    hit: Circuit,
    hit_distance: f64,
    best: Point2<f64>,
    best_distance: f64,
    /// Path length from the hit point to `best` (m).
    best_at: f64,
    /// Path length since the hit point (m).
    travelled: f64,
    /// `Some(side)` once the circuit is closed: returning to `best`.
    returning: Option<Side>,
}

/// The Bug1 controller (name `bug1`).
#[derive(Clone, Debug)]
pub struct Bug1 {
    params: Params,
    pilot: Pilot,
    tour: Option<Tour>,
    goal_distance: f64,
}

impl Bug1 {
    /// Builds the controller.
    ///
    /// # Errors
    /// As [`Bug2::new`](crate::control::bug2::Bug2::new).
    pub fn new(params: Params) -> Result<Bug1, ScenarioError> {
        crate::control::bug2::Bug2::new(Side::Left, params)?;
        Ok(Bug1 {
            params,
            pilot: Pilot::default(),
            tour: None,
            goal_distance: f64::NAN,
        })
    }
}

impl Controller for Bug1 {
    type Input = Localized;

    fn name(&self) -> &'static str {
        "bug1"
    }

    fn channels(&self) -> &'static [&'static str] {
        CHANNELS
    }

    fn step(&mut self, input: &Localized, _rng: &mut ChaCha8Rng) -> Decision {
        let p = self.params;
        let pos = input.truth.position;
        let Sensed {
            local,
            previous,
            moved,
        } = self
            .pilot
            .sense(&input.percept, &input.truth, p.range, p.dt);
        let d = local.goal_distance;
        self.goal_distance = d;

        match self.tour.as_mut() {
            None => {
                if boundary::hits(local.f, local.rho, local.g, d, &p) {
                    self.tour = Some(Tour {
                        hit: Circuit::new(pos),
                        hit_distance: d,
                        best: pos,
                        best_distance: d,
                        best_at: 0.0,
                        travelled: 0.0,
                        returning: None,
                    });
                }
            }
            Some(tour) => match tour.returning {
                None => {
                    tour.travelled += moved;
                    if d < tour.best_distance {
                        tour.best = pos;
                        tour.best_distance = d;
                        tour.best_at = tour.travelled;
                    }
                    if tour
                        .hit
                        .returned(previous, pos, self.pilot.longest_step(), &p)
                    {
                        if tour.best_distance >= tour.hit_distance - p.leave_margin {
                            return Decision::Unreachable;
                        }
                        let onwards = tour.best_at <= 0.5 * tour.travelled;
                        tour.returning = Some(if onwards { Side::Left } else { Side::Right });
                    }
                }
                Some(_) => {
                    let tolerance = p.return_tolerance.max(1.5 * self.pilot.longest_step());
                    if point_segment_distance(tour.best, previous, pos) <= tolerance {
                        let blocked = local.rho <= p.follow_distance && !local.goal_side_free();
                        if blocked {
                            return Decision::Unreachable;
                        }
                        self.tour = None;
                    }
                }
            },
        }

        let following = self.tour.map(|t| t.returning.unwrap_or(Side::Left));
        let direction = self.pilot.bug_direction(following, &local, &p);
        self.pilot.drive(direction, &p)
    }

    fn telemetry(&self, out: &mut [f64]) {
        let nan = f64::NAN;
        let values = match self.tour {
            None => [0.0, self.goal_distance, nan, nan, nan, nan, nan, nan],
            Some(t) => [
                if t.returning.is_some() { 2.0 } else { 1.0 },
                self.goal_distance,
                t.hit_distance,
                t.best_distance,
                t.hit.point.x,
                t.hit.point.y,
                t.best.x,
                t.best.y,
            ],
        };
        for (slot, value) in out.iter_mut().zip(values) {
            *slot = value;
        }
    }
}
