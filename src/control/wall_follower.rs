//! The wall follower: the classic maze baseline (the left- or right-hand
//! rule, as old as mazes; its completeness in simply connected mazes is the
//! usual textbook argument, e.g. in Lumelsky's *Sensing, Intelligence,
//! Motion*, 2006, ch. 3). Go towards the goal until a wall, then keep one
//! hand on it for ever — no hit point, no memory, no leave rule — except
//! that the goal is taken as soon as it is in sight.
//!
//! It is given a [`Ranged`] observation but uses from it only what a robot
//! with a goal beacon and a range sensor has: the goal's bearing and
//! distance and the free range `F` along the bearing. It never stores a
//! position.
//!
//! # Behaviour
//!
//! - **To goal** (mode 0): along the goal bearing, pushed away from an
//!   obstacle closer than the follow distance; a hit ([`boundary::hits`])
//!   starts following.
//! - **Following** (mode 1): follow the boundary with the obstacle on the
//!   right (`wall-left`, turning left) or on the left (`wall-right`),
//!   until the goal is in sight: `d + radius ≤ F` and moving towards it is
//!   free of the closest obstacle; then mode 0 again.
//! - **Look** (mode 2): the goal may be in sight beyond the sensing range.
//!   At a local minimum of `d` along the followed boundary (`d` was
//!   falling and rises again) where the goal ray meets nothing within the
//!   range and moving towards the goal is free of the closest obstacle,
//!   the robot remembers that point `L` and heads for the goal; if it
//!   hits an obstacle first, it goes **back** (mode 3) straight to `L`
//!   and follows on from there as if it had never left.
//!
//! In a perfect maze (every wall connected to the outer wall) following
//! visits every wall, and every look returns to the followed path, so it
//! passes through every cell; it reaches a goal that comes within the
//! sensing range of the followed path, or one that is in straight view
//! from a local minimum of its distance along the boundary of its cell
//! (in a maze of rectangular cells, the foot of the perpendicular from
//! the goal to a wall of its cell, or the point of a corner post nearest
//! to it). Without the look a goal more than the sensing range from every
//! wall (a corridor wider than twice the range) is never found. With no
//! memory beyond the look's point it never reports `unreachable` and
//! times out on an enclosed goal.
//!
//! Telemetry channels: `mode`, `goal_distance` (m), `free_range` (`F`, m),
//! `leave_x`, `leave_y` (the look's point `L`, world frame, m; NaN when
//! not looking or going back).

use nalgebra::Point2;
use rand_chacha::ChaCha8Rng;

use crate::control::boundary::{self, Pilot};
use crate::control::bug2::{Params, Side};
use crate::control::{Controller, Decision, Ranged};
use crate::error::ScenarioError;

/// Telemetry channel names of [`WallFollower`].
pub const CHANNELS: &[&str] = &["mode", "goal_distance", "free_range", "leave_x", "leave_y"];

/// What the wall follower is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    /// Heading for the goal (mode 0).
    ToGoal,
    /// Following a boundary (mode 1).
    Follow,
    /// Looking: heading for the goal from the point `L` (mode 2).
    Look(Point2<f64>),
    /// Going back to `L` after a look that met an obstacle (mode 3).
    Back(Point2<f64>),
}

/// The wall follower (names `wall-left`, `wall-right`).
#[derive(Clone, Debug)]
pub struct WallFollower {
    side: Side,
    params: Params,
    pilot: Pilot,
    mode: Mode,
    /// The goal distance at the previous following step (m).
    previous_distance: f64,
    /// Whether the goal distance fell at the previous following step.
    falling: bool,
    goal_distance: f64,
    free_range: f64,
}

impl WallFollower {
    /// Builds the controller; `side` is the way it turns at a wall.
    ///
    /// # Errors
    /// As [`Bug2::new`](crate::control::bug2::Bug2::new).
    pub fn new(side: Side, params: Params) -> Result<WallFollower, ScenarioError> {
        crate::control::bug2::Bug2::new(side, params)?;
        Ok(WallFollower {
            side,
            params,
            pilot: Pilot::default(),
            mode: Mode::ToGoal,
            previous_distance: f64::NAN,
            falling: false,
            goal_distance: f64::NAN,
            free_range: f64::NAN,
        })
    }
}

impl Controller for WallFollower {
    type Input = Ranged;

    fn name(&self) -> &'static str {
        match self.side {
            Side::Left => "wall-left",
            Side::Right => "wall-right",
        }
    }

    fn channels(&self) -> &'static [&'static str] {
        CHANNELS
    }

    fn step(&mut self, input: &Ranged, _rng: &mut ChaCha8Rng) -> Decision {
        let p = self.params;
        let local = self
            .pilot
            .sense(&input.percept, &input.truth, p.range, p.dt)
            .local;
        let pos = input.truth.position;
        let d = local.goal_distance;
        let free = input.goal_range.min(p.range);
        self.goal_distance = d;
        self.free_range = free;
        let in_sight = d + p.radius <= free && local.goal_side_free();
        self.mode = match self.mode {
            Mode::ToGoal => {
                if boundary::hits(local.f, local.rho, local.g, d, &p) {
                    self.falling = false;
                    self.previous_distance = d;
                    Mode::Follow
                } else {
                    Mode::ToGoal
                }
            }
            _ if in_sight => Mode::ToGoal,
            Mode::Follow => {
                // A local minimum of d along the boundary, with nothing
                // along the goal ray within the range: look.
                let rising = d > self.previous_distance;
                let minimum = self.falling && rising;
                self.falling = d < self.previous_distance;
                self.previous_distance = d;
                if minimum && input.goal_range.is_infinite() && local.goal_side_free() {
                    Mode::Look(pos)
                } else {
                    Mode::Follow
                }
            }
            Mode::Look(l) => {
                if boundary::hits(local.f, local.rho, local.g, d, &p) {
                    Mode::Back(l)
                } else {
                    Mode::Look(l)
                }
            }
            Mode::Back(l) => {
                let arrived = (l - pos).norm() <= p.return_tolerance.max(p.speed * p.dt);
                let blocked = boundary::hits(local.f, local.rho, l - pos, f64::INFINITY, &p);
                if arrived || blocked {
                    // Follow on from L; the minimum there is behind.
                    self.falling = false;
                    self.previous_distance = d;
                    Mode::Follow
                } else {
                    Mode::Back(l)
                }
            }
        };
        let direction = match self.mode {
            Mode::Follow => self.pilot.follow(self.side, &local, &p),
            Mode::Back(l) => boundary::towards(l - pos, local.f, local.rho, &p),
            Mode::ToGoal | Mode::Look(_) => boundary::towards(local.g, local.f, local.rho, &p),
        };
        self.pilot.drive(direction, &p)
    }

    fn telemetry(&self, out: &mut [f64]) {
        let (mode, leave) = match self.mode {
            Mode::ToGoal => (0.0, None),
            Mode::Follow => (1.0, None),
            Mode::Look(l) => (2.0, Some(l)),
            Mode::Back(l) => (3.0, Some(l)),
        };
        let (lx, ly) = leave.map_or((f64::NAN, f64::NAN), |l| (l.x, l.y));
        for (slot, value) in out
            .iter_mut()
            .zip([mode, self.goal_distance, self.free_range, lx, ly])
        {
            *slot = value;
        }
    }
}
