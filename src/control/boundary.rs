//! Pieces shared by the bug family ([`bug1`](crate::control::bug1),
//! [`bug2`](crate::control::bug2), [`distbug`](crate::control::distbug),
//! [`tangent_bug`](crate::control::tangent_bug), [`wall_follower`](crate::control::wall_follower)):
//! following an obstacle's boundary with the closest-obstacle vector, the
//! motion towards a target with a push away from a close obstacle, the hit
//! test, the detector of a completed circuit round a point, and the
//! [`Pilot`] that senses and drives for them (a dropped reading filled in,
//! a blind move kept within the space the last reading proved free).
//!
//! Every vector here lives in one frame chosen by the caller (the bugs
//! work in the world frame); lengths are in metres.

use crate::control::munav::BLIND_TIME;
use nalgebra::{Point2, Vector2};

use crate::control::Decision;
use crate::control::bug2::{Params, Side};
use crate::geometry::point_segment_distance;

/// Largest distance correction, as a multiple of the unit repulsive vector.
pub const MAX_CORRECTION: f64 = 0.7;

/// Boundary-following direction (unit) from the closest-obstacle vector
/// `r` (nonzero): the tangent on `side` (Left: `(f_y, −f_x)`, the obstacle
/// on the right; Right: `(−f_y, f_x)`), with `f = −r/|r|`, plus
/// `gain·(follow_distance − |r|)` (clipped to ±[`MAX_CORRECTION`]) along
/// `f`, which holds the distance `follow_distance`.
pub fn follow_direction(side: Side, r: Vector2<f64>, params: &Params) -> Vector2<f64> {
    let rho = r.norm();
    let f = -r / rho;
    let t = match side {
        Side::Left => Vector2::new(f.y, -f.x),
        Side::Right => Vector2::new(-f.y, f.x),
    };
    let c = (params.gain * (params.follow_distance - rho)).clamp(-MAX_CORRECTION, MAX_CORRECTION);
    (t + f * c).normalize()
}

/// Direction (unit) towards `target` (a direction, any length) with a push
/// along `f` (unit, away from the closest obstacle at distance `rho`) when
/// the obstacle is closer than the follow distance; `target` itself when
/// the sum vanishes.
pub fn towards(
    target: Vector2<f64>,
    f: Option<Vector2<f64>>,
    rho: f64,
    params: &Params,
) -> Vector2<f64> {
    let push = match f {
        Some(f) if rho < params.follow_distance => {
            f * (params.gain * (params.follow_distance - rho)).min(MAX_CORRECTION)
        }
        _ => Vector2::zeros(),
    };
    let Some(u) = target.try_normalize(0.0) else {
        return target;
    };
    let d = u + push;
    d.try_normalize(0.0).unwrap_or(u)
}

/// The bugs' hit test: the obstacle at distance `rho` (unit repulsive `f`)
/// is within the follow distance and lies across the direction of motion
/// `heading_to` (`f·heading_to < 0`), and the goal, `goal_distance` away,
/// is not inside the disc the sensor proves free (`D + radius ≤ ρ`, or
/// `≤ ρmax` with no reading).
pub fn hits(
    f: Option<Vector2<f64>>,
    rho: f64,
    heading_to: Vector2<f64>,
    goal_distance: f64,
    params: &Params,
) -> bool {
    let proven_free = goal_distance + params.radius <= rho.min(params.range);
    let blocking = f.is_some_and(|f| f.dot(&heading_to) < 0.0);
    rho <= params.follow_distance && blocking && !proven_free
}

/// Detects a return to a point after having left it: `returned` is true
/// once the robot has been more than four tolerances away from `point`
/// and then passes within one tolerance of it. The tolerance is the
/// larger of the parameters' `return_tolerance` and 1.5 times the longest
/// step seen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circuit {
    /// The point, world frame (m).
    pub point: Point2<f64>,
    moved_away: bool,
}

impl Circuit {
    /// Starts watching `point`.
    pub fn new(point: Point2<f64>) -> Circuit {
        Circuit {
            point,
            moved_away: false,
        }
    }

    /// Updates with the step `previous → position` (world frame) and
    /// reports whether it closed the circuit.
    pub fn returned(
        &mut self,
        previous: Point2<f64>,
        position: Point2<f64>,
        longest_step: f64,
        params: &Params,
    ) -> bool {
        let tolerance = params.return_tolerance.max(1.5 * longest_step);
        if self.moved_away && point_segment_distance(self.point, previous, position) <= tolerance {
            return true;
        }
        if (position - self.point).norm() > 4.0 * tolerance {
            self.moved_away = true;
        }
        false
    }
}

/// The robot's last position and longest step so far, which the bugs'
/// return tests need (a step's length bounds how close to a point the
/// discrete path passes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Trail {
    previous: Option<Point2<f64>>,
    longest_step: f64,
}

impl Trail {
    /// Records the robot at `position` (world frame) and returns the
    /// previous position (`position` itself at the first call) and the
    /// length of the step between them (m).
    pub fn advance(&mut self, position: Point2<f64>) -> (Point2<f64>, f64) {
        let previous = self.previous.replace(position).unwrap_or(position);
        let moved = (position - previous).norm();
        self.longest_step = self.longest_step.max(moved);
        (previous, moved)
    }

    /// The longest step so far (m).
    pub fn longest_step(&self) -> f64 {
        self.longest_step
    }
}

/// The last closest-obstacle point seen, world frame, standing in for a
/// dropped reading (sensor dropout): when the percept has no obstacle but
/// that point is still within the sensing range, the reading was dropped
/// (the true closest obstacle is at most that far), and the point's vector
/// is used instead. Without dropout a reading is never missing while the
/// point is in range in a world that stands still, so this changes nothing
/// there. The bugs are localised, so the point stays exact as the robot
/// moves.
///
/// A point is held for at most [`BLIND_TIME`] of consecutive missing
/// readings (as µNav's `hold_dropouts` and APF bound theirs), then
/// forgotten: in a world that changes the missing reading may be true, the
/// obstacle removed (a `remove_obstacle` event, an edit) or moved out of
/// range, and a robot following it waited for a reading for ever (Bug1,
/// Bug2, DistBug and the wall followers stood still until the step budget
/// ran out). Under a dropout probability p a held obstacle goes unseen
/// that long with probability p^(BLIND_TIME / dt): 3·10⁻⁵ at p = 0.9 and
/// dt = 0.05 s (Bug2-left and DistBug on the blocks, rooms and office
/// defaults ran step for step as without the bound), but 0.37 at
/// p = 0.99, where the robot then drives as if nothing were near: on the
/// blocks, rooms and office defaults at p = 0.99, Bug2-left reached 2 of 3
/// (it timed out on all 3, waiting) with 1 075–2 293 robot-caused contacts
/// (250–487 before), DistBug 0 of 3 (1 before) with about 21 000 (108–444).
/// A sensor that blind touches with either rule, as µNav's does.
///
/// A held point is one point of the obstacles, not their closest point
/// now (at a concave corner the wall ahead was never the closest one):
/// what the last real reading proves is the disc round the position it was
/// taken at, of its range, free. [`Held::blind_step`] is how far the robot
/// may move while it drives on a held reading without leaving that disc
/// less its follow distance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Held {
    point: Option<Point2<f64>>,
    /// How long (s) the point has stood in for missing readings.
    held_for: f64,
    /// Where the last real reading was taken, and its range (m).
    seen_from: Option<(Point2<f64>, f64)>,
    /// Whether the last [`Held::fill`] filled a dropped reading in.
    filled: bool,
}

impl Held {
    /// Records `local`'s reading taken at `position`, or fills a dropped
    /// one in from the last point seen (for at most [`BLIND_TIME`] of
    /// steps `dt` s long).
    pub fn fill(&mut self, local: &mut Local, position: Point2<f64>, range: f64, dt: f64) {
        self.filled = false;
        if let Some(r) = local.r {
            self.point = Some(position + r);
            self.seen_from = Some((position, local.rho));
            self.held_for = 0.0;
            return;
        }
        let Some(q) = self.point else { return };
        let r = q - position;
        let rho = r.norm();
        self.held_for += dt;
        if rho > 0.0 && rho <= range && self.held_for <= BLIND_TIME + 1e-9 {
            local.r = Some(r);
            local.rho = rho;
            local.f = Some(-r / rho);
            self.filled = true;
        } else {
            self.point = None;
            self.seen_from = None;
        }
    }

    /// Longest move (m) from `position` this step: unlimited on a real
    /// reading; on a filled-in one, what keeps the robot's centre within
    /// `ρ − follow_distance` of where the last real reading (range ρ) was
    /// taken (0 when it is already farther: the robot waits for a reading).
    /// The margin `follow_distance − radius` is the one the bugs keep from
    /// obstacles anyway, against range noise.
    pub fn blind_step(&self, position: Point2<f64>, params: &Params) -> f64 {
        match (self.filled, self.seen_from) {
            (true, Some((at, rho))) => {
                (rho - params.follow_distance - (position - at).norm()).max(0.0)
            }
            _ => f64::INFINITY,
        }
    }
}

/// One step's sensing, as [`Pilot::sense`] returns it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensed {
    /// The step's geometry, a dropped reading filled in ([`Held`]).
    pub local: Local,
    /// The robot's previous position (world frame, m; its position at the
    /// first step).
    pub previous: Point2<f64>,
    /// Length of the step from `previous` (m).
    pub moved: f64,
}

/// What every localised bug does at the start and at the end of a step:
/// sense (the step's [`Local`] geometry, a dropped reading filled in by
/// [`Held`], the [`Trail`] advanced) and drive (a unit direction turned
/// into a move at the robot's speed, no farther than
/// [`Held::blind_step`], remembered as the direction to keep when there is
/// no reading at all).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pilot {
    held: Held,
    trail: Trail,
    last_direction: Option<Vector2<f64>>,
    /// The robot's pose at the last [`Pilot::sense`].
    position: Point2<f64>,
    heading: f64,
    /// The closest-obstacle vector (F_R) sensed at the last
    /// [`Pilot::sense`], as the sensor gave it (a dropped reading is
    /// `None`), and the sensor's range (m), for
    /// [`crate::control::within_sensed_disc`].
    sensed: (Option<Vector2<f64>>, f64),
}

impl Pilot {
    /// Senses one step: `percept` (F_R) at the true pose `truth`.
    pub fn sense(
        &mut self,
        percept: &crate::sensor::Percept,
        truth: &crate::control::Truth,
        range: f64,
        dt: f64,
    ) -> Sensed {
        let (previous, moved) = self.trail.advance(truth.position);
        let mut local = Local::new(percept, truth);
        self.held.fill(&mut local, truth.position, range, dt);
        self.position = truth.position;
        self.heading = truth.heading;
        self.sensed = (percept.obstacle, range);
        Sensed {
            local,
            previous,
            moved,
        }
    }

    /// The longest step so far (m), for [`Circuit::returned`].
    pub fn longest_step(&self) -> f64 {
        self.trail.longest_step()
    }

    /// Boundary-following direction on `side` ([`follow_direction`]), or
    /// the last direction driven (else the goal direction) when there is no
    /// obstacle reading at all.
    pub fn follow(&self, side: Side, local: &Local, params: &Params) -> Vector2<f64> {
        match local.r {
            Some(r) => follow_direction(side, r, params),
            None => self.last_direction.unwrap_or(local.g),
        }
    }

    /// The bugs' two motions: following on `side` ([`Pilot::follow`]), or
    /// towards the goal pushed off a close obstacle ([`towards`]).
    pub fn bug_direction(
        &self,
        following: Option<Side>,
        local: &Local,
        params: &Params,
    ) -> Vector2<f64> {
        match following {
            Some(side) => self.follow(side, local, params),
            None => towards(local.g, local.f, local.rho, params),
        }
    }

    /// Moves along `direction` (unit, world frame) at the robot's speed,
    /// or slower on a filled-in reading ([`Held::blind_step`]); the move is
    /// in F_R of the pose last sensed.
    pub fn drive(&mut self, direction: Vector2<f64>, params: &Params) -> Decision {
        self.last_direction = Some(direction);
        let blind = self.held.blind_step(self.position, params);
        let speed = params.speed.min(blind / params.dt);
        let (obstacle, range) = self.sensed;
        Decision::Move(crate::control::within_sensed_disc(
            crate::math::unrotate(self.heading, direction * speed),
            obstacle,
            range,
            params.radius,
            params.speed,
            params.dt,
        ))
    }
}

/// The world-frame geometry of one step that every bug computes first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Local {
    /// Unit vector towards the goal, world frame (as sensed).
    pub g: Vector2<f64>,
    /// Vector to the closest obstacle point, world frame (m), if sensed.
    pub r: Option<Vector2<f64>>,
    /// Its length (m), `INFINITY` when nothing is sensed.
    pub rho: f64,
    /// Unit repulsive direction `−r/|r|`, world frame.
    pub f: Option<Vector2<f64>>,
    /// Distance from the robot to the goal (m).
    pub goal_distance: f64,
}

impl Local {
    /// From a percept in F_R and the true pose.
    pub fn new(percept: &crate::sensor::Percept, truth: &crate::control::Truth) -> Local {
        let turn = crate::math::sin_cos(truth.heading);
        let g = crate::math::rotate_by(turn, percept.goal_bearing);
        let r = percept
            .obstacle
            .map(|r| crate::math::rotate_by(turn, r))
            .filter(|r| r.norm() > 0.0);
        let rho = r.map_or(f64::INFINITY, |r| r.norm());
        Local {
            g,
            r,
            rho,
            f: r.map(|r| -r / r.norm()),
            goal_distance: (truth.goal - truth.position).norm(),
        }
    }

    /// Whether moving towards the goal is free of the closest obstacle (no
    /// reading, or `f·g ≥ 0`).
    pub fn goal_side_free(&self) -> bool {
        self.f.is_none_or(|f| f.dot(&self.g) >= 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> Params {
        Params {
            speed: 0.5,
            radius: 0.1,
            range: 1.0,
            follow_distance: 0.2,
            gain: 10.0,
            dt: 0.05,
            return_tolerance: 0.05,
            leave_margin: 0.01,
        }
    }

    #[test]
    fn following_keeps_the_obstacle_on_the_chosen_side() {
        // Obstacle straight below at the follow distance: left tangent is +x.
        let r = Vector2::new(0.0, -0.2);
        let left = follow_direction(Side::Left, r, &params());
        let right = follow_direction(Side::Right, r, &params());
        assert!((left - Vector2::x()).norm() < 1e-12, "{left}");
        assert!((right + Vector2::x()).norm() < 1e-12, "{right}");
        // Too close: the correction pulls away (+y).
        assert!(follow_direction(Side::Left, Vector2::new(0.0, -0.15), &params()).y > 0.0);
    }

    #[test]
    fn circuit_needs_to_leave_before_returning() {
        let p = params();
        let mut c = Circuit::new(Point2::origin());
        assert!(!c.returned(Point2::origin(), Point2::new(0.01, 0.0), 0.025, &p));
        assert!(!c.returned(Point2::new(0.01, 0.0), Point2::new(1.0, 0.0), 0.025, &p));
        assert!(c.returned(Point2::new(0.02, 0.1), Point2::new(0.02, -0.1), 0.025, &p));
    }

    #[test]
    fn a_dropped_reading_is_filled_in_only_while_the_last_point_is_in_range() {
        let seen = Vector2::new(0.0, -0.3);
        let mut local = Local {
            g: Vector2::x(),
            r: Some(seen),
            rho: 0.3,
            f: Some(Vector2::y()),
            goal_distance: 5.0,
        };
        let mut held = Held::default();
        held.fill(&mut local, Point2::origin(), 1.0, 0.05);
        // Dropped one step later, 0.1 m on: the same world point, 0.1 m back.
        let mut dropped = Local {
            r: None,
            rho: f64::INFINITY,
            f: None,
            ..local
        };
        held.fill(&mut dropped, Point2::new(0.1, 0.0), 1.0, 0.05);
        let r = dropped.r.unwrap_or_default();
        assert!((r - Vector2::new(-0.1, -0.3)).norm() < 1e-12, "{r}");
        assert!((dropped.rho - r.norm()).abs() < 1e-12);
        // Out of range: nothing is made up, and the point is forgotten.
        let mut far = Local {
            r: None,
            rho: f64::INFINITY,
            f: None,
            ..local
        };
        held.fill(&mut far, Point2::new(3.0, 0.0), 1.0, 0.05);
        assert_eq!(far.r, None);
        let mut back = far;
        held.fill(&mut back, Point2::origin(), 1.0, 0.05);
        assert_eq!(back.r, None);
    }

    #[test]
    fn a_held_point_is_forgotten_after_the_blind_time() {
        let seen = Local {
            g: Vector2::x(),
            r: Some(Vector2::new(0.0, -0.2)),
            rho: 0.2,
            f: Some(Vector2::y()),
            goal_distance: 5.0,
        };
        let none = Local {
            r: None,
            rho: f64::INFINITY,
            f: None,
            ..seen
        };
        let dt = 0.05;
        let steps = (BLIND_TIME / dt).round() as usize;
        let mut held = Held::default();
        for round in 0..2 {
            // A real reading restarts the count.
            let mut real = seen;
            held.fill(&mut real, Point2::origin(), 1.0, dt);
            for step in 0..steps {
                let mut dropped = none;
                held.fill(&mut dropped, Point2::origin(), 1.0, dt);
                assert!(dropped.r.is_some(), "round {round}, step {step}: held");
            }
            // One more: the obstacle may be gone (removed, moved away).
            let mut dropped = none;
            held.fill(&mut dropped, Point2::origin(), 1.0, dt);
            assert_eq!(dropped.r, None, "round {round}");
            assert_eq!(held.blind_step(Point2::origin(), &params()), f64::INFINITY);
        }
    }

    #[test]
    fn a_blind_step_stays_in_the_disc_the_last_reading_proved_free() {
        let p = params();
        let mut held = Held::default();
        let mut seen = Local {
            g: Vector2::x(),
            r: Some(Vector2::new(0.0, -0.5)),
            rho: 0.5,
            f: Some(Vector2::y()),
            goal_distance: 5.0,
        };
        held.fill(&mut seen, Point2::origin(), 1.0, 0.05);
        // A real reading: no limit.
        assert_eq!(held.blind_step(Point2::origin(), &p), f64::INFINITY);
        // Dropped 0.1 m on: 0.5 − 0.2 (follow distance) − 0.1 moved.
        let none = Local {
            r: None,
            rho: f64::INFINITY,
            f: None,
            ..seen
        };
        let mut dropped = none;
        let at = Point2::new(0.1, 0.0);
        held.fill(&mut dropped, at, 1.0, 0.05);
        assert!((held.blind_step(at, &p) - 0.2).abs() < 1e-12);
        // Farther than that from where it was seen: wait for a reading.
        let far = Point2::new(0.35, 0.0);
        let mut dropped = none;
        held.fill(&mut dropped, far, 1.0, 0.05);
        assert_eq!(held.blind_step(far, &p), 0.0);
        // And a pilot driving on it does not move.
        let mut pilot = Pilot::default();
        let truth = crate::control::Truth {
            position: Point2::origin(),
            heading: 0.0,
            goal: Point2::new(5.0, 0.0),
        };
        let near = crate::sensor::Percept {
            goal_bearing: Vector2::x(),
            obstacle: Some(Vector2::new(0.0, -0.19)),
        };
        pilot.sense(&near, &truth, 1.0, 0.05);
        let lost = crate::sensor::Percept {
            obstacle: None,
            ..near
        };
        let moved = crate::control::Truth {
            position: Point2::new(0.025, 0.0),
            ..truth
        };
        let sensed = pilot.sense(&lost, &moved, 1.0, 0.05);
        assert!(sensed.local.r.is_some(), "filled in");
        assert_eq!(
            pilot.drive(Vector2::x(), &p),
            Decision::Move(Vector2::zeros())
        );
    }

    #[test]
    fn hit_only_when_blocking_and_goal_not_proven_free() {
        let p = params();
        let f = Some(Vector2::new(-1.0, 0.0));
        assert!(hits(f, 0.2, Vector2::x(), 5.0, &p));
        assert!(!hits(f, 0.2, -Vector2::x(), 5.0, &p));
        assert!(!hits(f, 0.3, Vector2::x(), 5.0, &p));
        assert!(!hits(f, 0.2, Vector2::x(), 0.05, &p));
    }
}
