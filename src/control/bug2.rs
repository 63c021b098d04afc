//! Bug2 (V. J. Lumelsky and A. A. Stepanov, "Path-planning strategies for a
//! point mobile automaton moving amidst unknown obstacles of arbitrary
//! shape", Algorithmica 2, 1987), with a range sensor instead of a touch
//! sensor, as the baseline of section VII of Mastrogiovanni, Sgorbissa and
//! Zaccaria 2009.
//!
//! Bug2 is localised (information class I4): it is given the robot's true
//! pose and the goal ([`Localized`]) and uses them for the M-line, the hit
//! point and distances. Obstacles it knows only through the percept's
//! closest-obstacle vector `r` (F_R, possibly noisy); it never reads the
//! map. Along the M-line it steers by its position; off the M-line (after
//! a visibly-free leave, below) it heads along the percept's goal bearing
//! `g`.
//!
//! # Behaviour
//!
//! With `ρ = |r|`, `f = −r/ρ` (away from the obstacle), `D` the distance to
//! the goal and `d_f` the [`Params::follow_distance`]:
//!
//! - **To goal** (mode 0): from the start and after an M-line leave, move
//!   along the M-line (the line from the start, where the first step was
//!   taken, to the goal) towards the goal, steering back onto it within a
//!   step (`speed·dt`) so that hit points lie on it as in the original
//!   algorithm; after a visibly-free leave, move along `g`. Add a push
//!   along `f` when `ρ < d_f` and the obstacle is not ahead. When `ρ ≤ d_f`
//!   and the obstacle lies in the direction of motion (`f·u < 0`), and the
//!   goal is not proven free (below), record the hit point `H` and its
//!   distance to the goal `D_H`, and follow the boundary.
//! - **Boundary following** (mode 1): move along the tangent `t` (Left:
//!   `t = (f_y, −f_x)`, turning left and keeping the obstacle on the right;
//!   Right: `t = (−f_y, f_x)`), corrected by `k·(d_f − ρ)·f` (clipped to
//!   ±0.7) to hold the distance `d_f`. When the reading is missing the last
//!   direction is kept.
//! - **Leave** when the robot is strictly closer to the goal than the hit
//!   point (`D < D_H − leave_margin`), moving towards the goal is free of
//!   the closest obstacle (no reading, or `f·g ≥ 0`), and either
//!   - it is on the M-line: it crossed it during the last step or is
//!     within half a step of it, or
//!   - the goal is *visibly free*, the paper's section VII rule ("whenever
//!     the robot can see a free path to the goal, it directly heads toward
//!     it"), defined with what this sensor gives: the goal is within the
//!     sensing range (`D ≤ ρmax`). The closest-obstacle vector says nothing
//!     about obstacles beyond the closest one, so this is a belief, not a
//!     proof: if the straight path turns out to be blocked the robot hits
//!     again, at a new hit point strictly closer to the goal, so hit
//!     distances still decrease at every leave and Bug2 cannot cycle.
//! - **Unreachable** when, while following, the robot comes back within
//!   [`Params::return_tolerance`] of `H` after having been more than four
//!   times that far from it, without having left.
//!
//! In the to-goal mode the robot never switches to following while the
//! goal lies in the disc the sensor proves free (`D + radius ≤ ρ`, or
//! `D + radius ≤ ρmax` with no reading), so a goal next to a wall is
//! reached.
//!
//! Bug2 assumes a robot that turns quickly: with a turn-rate limit below
//! about `speed / follow_distance` (2.5 rad/s for the default robot) it
//! cannot hold the follow distance round corners and may touch obstacles
//! (the simulation clips such moves and counts contacts).
//!
//! # Odometry (optional)
//!
//! The paper's Bug2 localises by odometry, and "can loop forever" when
//! that is noisy. With a scenario's `bug2.odometry` ([`Odometry`]) this
//! Bug2 does too: it starts at the true start and then knows its position
//! and heading only by dead reckoning of its own steps, each step's length
//! and turn perturbed as [`Odometry`] describes (seeded: the draws come
//! from the run's generator). The M-line, the hit point, every distance to
//! the goal (`D`, `D_H`, the visibly-free rule) and the frame in which it
//! turns the percept into world directions are then the *believed* ones;
//! the goal's position is known in the world frame, and the sensors (goal
//! bearing, closest obstacle) are unaffected; within the sensing range of
//! the believed goal it heads along the goal bearing even on the M-line
//! (the visibly-free rule), so that it does not stop where it only
//! believes the goal to be. Its `unreachable` verdict
//! (a return to the believed hit point) may then be wrong: a run that
//! ends so counts as not reaching, as the paper would count it. Without
//! `bug2.odometry` (the default) nothing is drawn and Bug2 uses the true
//! pose, as before.
//!
//! Telemetry channels: `mode` (0 to goal, 1 boundary following),
//! `goal_distance` (`D`, m) and `hit_distance` (`D_H`, the hit point's
//! distance to the goal, m; NaN when not following); with odometry also
//! `believed_x`, `believed_y` (the position it believes it is at, world
//! frame, m). Hit and leave points are where `mode` changes; the M-line
//! runs from the start to the goal.

use nalgebra::{Point2, Vector2};
use rand_chacha::ChaCha8Rng;

use crate::control::boundary::{self, Held, Local, MAX_CORRECTION};
use crate::control::{Controller, Decision, Localized, RobotConfig};
use crate::error::ScenarioError;
use crate::geometry::{cross, point_segment_distance};
use crate::math;
use crate::sensor::SensorConfig;

/// Which way Bug2 turns when it meets an obstacle (chosen a priori).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// Turn left: the obstacle stays on the robot's right (`bug2-left`).
    Left,
    /// Turn right: the obstacle stays on the robot's left (`bug2-right`).
    Right,
}

/// Bug2's parameters (lengths in m, world-frame distances).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Params {
    /// Commanded speed (m/s), > 0.
    pub speed: f64,
    /// The robot's radius (m), > 0: for the visibly-free rule.
    pub radius: f64,
    /// Sensing range ρmax (m), > `follow_distance`.
    pub range: f64,
    /// Distance from the robot's centre to the obstacle held while
    /// following the boundary, which is also the hit distance (m); in
    /// (`radius`, `range`).
    pub follow_distance: f64,
    /// Proportional gain k of the distance correction while following, and
    /// of the push away from an obstacle closer than `follow_distance`
    /// while heading to the goal (1/m), > 0.
    pub gain: f64,
    /// The simulation's time step (s), > 0: one step moves `speed·dt`
    /// (used to steer back onto the M-line within a step).
    pub dt: f64,
    /// How close to the hit point counts as having returned to it (m), > 0.
    pub return_tolerance: f64,
    /// How much closer to the goal than the hit point a leave point must be
    /// (m), ≥ 0.
    pub leave_margin: f64,
}

impl Params {
    /// Parameters for a robot, its sensor and the simulation's time step
    /// `dt` (s): the robot's speed and radius, the sensor's range; follow
    /// distance `min(2·radius, (radius + range)/2)`, gain
    /// `1/(follow_distance − radius)`, return tolerance half the safety
    /// margin `follow_distance − radius`, leave margin 1 cm.
    pub fn for_robot(robot: &RobotConfig, sensor: &SensorConfig, dt: f64) -> Params {
        let radius = robot.radius;
        let range = sensor.range;
        let follow_distance = (2.0 * radius).min(0.5 * (radius + range));
        let margin = follow_distance - radius;
        Params {
            speed: robot.speed,
            radius,
            range,
            follow_distance,
            gain: 1.0 / margin,
            dt,
            return_tolerance: 0.5 * margin,
            leave_margin: 0.01,
        }
    }
}

/// Bug2's optional odometry model (scenario field `bug2.odometry`): how
/// the step the robot believes it took differs from the true one. For a
/// true step of length `ℓ` (m), the believed heading error `e` (rad,
/// starting at 0) grows by `heading_drift·ℓ + heading_noise·√ℓ·n₁`, and
/// the believed step is the true one rotated by `e` and scaled to length
/// `max(0, ℓ + distance_noise·√ℓ·n₂)`, with `n₁`, `n₂` standard normal
/// draws ([`math::standard_normal`]) made only when their coefficient is
/// nonzero. Both noises are random walks: the standard deviation of the
/// heading error after `L` m is `heading_noise·√L`.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Odometry {
    /// Systematic heading drift (rad per m travelled, either sign), |·| ≤ 1.
    pub heading_drift: f64,
    /// Heading random walk (rad per √m), in [0, 1].
    pub heading_noise: f64,
    /// Step-length random walk (m per √m), in [0, 1].
    pub distance_noise: f64,
}

impl Odometry {
    /// Checks every field (errors name `bug2.odometry.<field>`).
    ///
    /// # Errors
    /// [`ScenarioError::InvalidParameter`] for a field that is not finite
    /// or out of its range.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        for (field, value, low) in [
            ("heading_drift", self.heading_drift, -1.0),
            ("heading_noise", self.heading_noise, 0.0),
            ("distance_noise", self.distance_noise, 0.0),
        ] {
            if !(value.is_finite() && (low..=1.0).contains(&value)) {
                return Err(ScenarioError::InvalidParameter {
                    field: format!("bug2.odometry.{field}"),
                    problem: format!(
                        "must be a finite number in [{}, 1] (got {})",
                        crate::error::Number(low),
                        crate::error::Number(value)
                    ),
                });
            }
        }
        Ok(())
    }
}

/// How the experiments scale Bug2's odometry with the sensing noise
/// (`munav experiments`' noise study and the success benchmark's noisy
/// levels), so that Bug2 localises as badly as its sensors sense: heading
/// random walk [`ODOMETRY_HEADING_PER_BEARING`] × the bearing σ (rad per
/// √m), step-length random walk [`ODOMETRY_DISTANCE_PER_RANGE`] × the range
/// σ (m per √m), no systematic drift. `None` when both σ are 0 (the
/// noise-free runs keep the true pose).
pub fn odometry_for_sensing(bearing_noise: f64, range_noise: f64) -> Option<Odometry> {
    (bearing_noise > 0.0 || range_noise > 0.0).then(|| Odometry {
        heading_drift: 0.0,
        heading_noise: (ODOMETRY_HEADING_PER_BEARING * bearing_noise).clamp(0.0, 1.0),
        distance_noise: (ODOMETRY_DISTANCE_PER_RANGE * range_noise).clamp(0.0, 1.0),
    })
}

/// Heading random walk (rad/√m) per radian of bearing σ in
/// [`odometry_for_sensing`]: at 10° of bearing noise, 0.017 rad/√m, a
/// heading error of σ ≈ 10° after 100 m.
pub const ODOMETRY_HEADING_PER_BEARING: f64 = 0.1;

/// Step-length random walk (m/√m) per metre of range σ in
/// [`odometry_for_sensing`]: at 0.03 m of range noise, 0.03 m/√m, a length
/// error of σ ≈ 0.3 m after 100 m.
pub const ODOMETRY_DISTANCE_PER_RANGE: f64 = 1.0;

/// Bug2's scenario options (scenario field `bug2`).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// Dead reckoning instead of the true pose; `None` (the default) uses
    /// the true pose.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub odometry: Option<Odometry>,
}

impl Config {
    /// Checks the options.
    ///
    /// # Errors
    /// As [`Odometry::validate`].
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.odometry.as_ref().map_or(Ok(()), Odometry::validate)
    }
}

/// The dead-reckoning state of a Bug2 with [`Odometry`].
#[derive(Clone, Copy, Debug, PartialEq)]
struct DeadReckoning {
    model: Odometry,
    /// The true position at the previous step (what the wheels moved from).
    last: Option<Point2<f64>>,
    /// Believed position, world frame (m).
    believed: Point2<f64>,
    /// Believed heading minus the true heading (rad).
    error: f64,
}

impl DeadReckoning {
    /// Advances the belief by the true step to `position` and returns the
    /// believed position and heading.
    fn advance(
        &mut self,
        position: Point2<f64>,
        heading: f64,
        rng: &mut ChaCha8Rng,
    ) -> (Point2<f64>, f64) {
        let m = self.model;
        match self.last.replace(position) {
            None => self.believed = position,
            Some(last) => {
                let step = position - last;
                let length = step.norm();
                if length > 0.0 {
                    let root = length.sqrt();
                    self.error += m.heading_drift * length;
                    if m.heading_noise > 0.0 {
                        self.error += m.heading_noise * root * math::standard_normal(rng);
                    }
                    let mut believed_length = length;
                    if m.distance_noise > 0.0 {
                        believed_length = (length
                            + m.distance_noise * root * math::standard_normal(rng))
                        .max(0.0);
                    }
                    self.believed += math::rotate(self.error, step) * (believed_length / length);
                }
            }
        }
        (self.believed, heading + self.error)
    }
}

/// What Bug2 is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    ToGoal,
    Follow,
}

/// The boundary-following episode in progress.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Hit {
    /// Hit point, world frame (m).
    point: Point2<f64>,
    /// Its distance to the goal (m).
    distance: f64,
    /// Whether the robot has been far enough from it to count a return.
    moved_away: bool,
}

/// The Bug2 controller (names `bug2-left`, `bug2-right`).
#[derive(Clone, Debug)]
pub struct Bug2 {
    side: Side,
    params: Params,
    start: Option<Point2<f64>>,
    previous: Option<Point2<f64>>,
    longest_step: f64,
    mode: Mode,
    hit: Option<Hit>,
    last_direction: Option<Vector2<f64>>,
    on_line: bool,
    goal_distance: f64,
    odometry: Option<DeadReckoning>,
    believed: Point2<f64>,
    held: Held,
}

/// Telemetry channel names of [`Bug2`].
pub const CHANNELS: &[&str] = &["mode", "goal_distance", "hit_distance"];

/// Telemetry channel names of a [`Bug2`] with odometry: [`CHANNELS`] plus
/// the believed position.
pub const ODOMETRY_CHANNELS: &[&str] = &[
    "mode",
    "goal_distance",
    "hit_distance",
    "believed_x",
    "believed_y",
];

impl Bug2 {
    /// Builds the controller.
    ///
    /// # Errors
    /// [`ScenarioError::InvalidParameter`] for a parameter that is not
    /// finite, not positive, or a follow distance outside (radius, range).
    pub fn new(side: Side, params: Params) -> Result<Bug2, ScenarioError> {
        let bad = |field: &str, problem: &str| {
            Err(ScenarioError::InvalidParameter {
                field: format!("bug2.{field}"),
                problem: problem.into(),
            })
        };
        for (field, value) in [
            ("speed", params.speed),
            ("radius", params.radius),
            ("range", params.range),
            ("follow_distance", params.follow_distance),
            ("gain", params.gain),
            ("dt", params.dt),
            ("return_tolerance", params.return_tolerance),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return bad(field, "must be a finite number > 0");
            }
        }
        if !(params.leave_margin.is_finite() && params.leave_margin >= 0.0) {
            return bad("leave_margin", "must be a finite number >= 0");
        }
        if !(params.follow_distance > params.radius && params.follow_distance < params.range) {
            return bad(
                "follow_distance",
                "must be larger than the robot radius and smaller than the sensing range",
            );
        }
        Ok(Bug2 {
            side,
            params,
            start: None,
            previous: None,
            longest_step: 0.0,
            mode: Mode::ToGoal,
            hit: None,
            last_direction: None,
            on_line: true,
            goal_distance: f64::NAN,
            odometry: None,
            believed: Point2::new(f64::NAN, f64::NAN),
            held: Held::default(),
        })
    }

    /// With an odometry model: Bug2 localises by dead reckoning (see the
    /// module docs); `None` keeps the true pose.
    pub fn with_odometry(mut self, odometry: Option<Odometry>) -> Bug2 {
        self.odometry = odometry.map(|model| DeadReckoning {
            model,
            last: None,
            believed: Point2::origin(),
            error: 0.0,
        });
        self
    }

    /// The side it turns to.
    pub fn side(&self) -> Side {
        self.side
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Boundary-following direction (world frame, unit) from the world-frame
    /// closest-obstacle vector `r` (nonzero): the bug family's
    /// [`boundary::follow_direction`] on the chosen side.
    fn follow_direction(&self, r: Vector2<f64>) -> Vector2<f64> {
        boundary::follow_direction(self.side, r, &self.params)
    }
}

impl Controller for Bug2 {
    type Input = Localized;

    fn name(&self) -> &'static str {
        match self.side {
            Side::Left => "bug2-left",
            Side::Right => "bug2-right",
        }
    }

    fn channels(&self) -> &'static [&'static str] {
        if self.odometry.is_some() {
            ODOMETRY_CHANNELS
        } else {
            CHANNELS
        }
    }

    fn step(&mut self, input: &Localized, rng: &mut ChaCha8Rng) -> Decision {
        let p = self.params;
        let (pos, heading) = match self.odometry.as_mut() {
            None => (input.truth.position, input.truth.heading),
            Some(o) => o.advance(input.truth.position, input.truth.heading, rng),
        };
        self.believed = pos;
        let goal = input.truth.goal;
        let start = *self.start.get_or_insert(pos);
        let previous = self.previous.replace(pos).unwrap_or(pos);
        self.longest_step = self.longest_step.max((pos - previous).norm());

        let to_world = |v: Vector2<f64>| math::rotate(heading, v);
        let g = to_world(input.percept.goal_bearing);
        let r = input
            .percept
            .obstacle
            .map(to_world)
            .filter(|r| r.norm() > 0.0);
        let distance = (goal - pos).norm();
        // A dropped reading filled in from the last obstacle point seen
        // (as the other bugs do, `boundary::Held`), in the frame of the
        // position Bug2 believes it is at.
        let mut local = Local {
            g,
            r,
            rho: r.map_or(f64::INFINITY, |r| r.norm()),
            f: r.map(|r| -r / r.norm()),
            goal_distance: distance,
        };
        self.held.fill(&mut local, pos, p.range, p.dt);
        let (r, rho, f) = (local.r, local.rho, local.f);
        self.goal_distance = distance;
        let goal_side_free = f.is_none_or(|f| f.dot(&g) >= 0.0);
        let proven_free = distance + p.radius <= rho.min(p.range);
        let step = p.speed * p.dt;
        let line = goal - start;
        let line_length = line.norm();
        // Signed distance from the M-line (m, positive on its left).
        let offset = |q: Point2<f64>| {
            if line_length > 0.0 {
                cross(line, q - start) / line_length
            } else {
                0.0
            }
        };
        // With odometry the believed M-line ends where the robot believes
        // the goal is; within the sensing range of it the goal bearing
        // (unaffected) leads to the real goal: the visibly-free rule.
        let by_bearing = self.odometry.is_some() && distance <= p.range;
        let to_goal = |on_line: bool| {
            if on_line && line_length > 0.0 && !by_bearing {
                // Along the M-line, steering back onto it within a step.
                // Towards the goal along the line (the robot may be beyond it).
                let u = line / line_length * line.dot(&(goal - pos)).signum();
                // `f64::clamp` without its `min <= max` assertion (step >
                // 0), whose message would link core's float printing into
                // the wasm module: the same comparisons, the same bits.
                let e = -offset(pos);
                let e = if e < -step {
                    -step
                } else if e > step {
                    step
                } else {
                    e
                };
                u * (step * step - e * e).sqrt() + Vector2::new(-line.y, line.x) * (e / line_length)
            } else {
                g
            }
        };

        if self.mode == Mode::ToGoal {
            let blocking = f.is_some_and(|f| f.dot(&to_goal(self.on_line)) < 0.0);
            if rho <= p.follow_distance && blocking && !proven_free {
                self.mode = Mode::Follow;
                self.hit = Some(Hit {
                    point: pos,
                    distance,
                    moved_away: false,
                });
            }
        } else if let Some(hit) = self.hit.as_mut() {
            let closer = distance < hit.distance - p.leave_margin;
            let crossed = offset(previous) * offset(pos) <= 0.0 || offset(pos).abs() <= 0.5 * step;
            let visible = distance <= p.range;
            if closer && goal_side_free && (crossed || visible) {
                self.mode = Mode::ToGoal;
                self.on_line = crossed && !visible;
                self.hit = None;
            } else {
                let tolerance = p.return_tolerance.max(1.5 * self.longest_step);
                if hit.moved_away && point_segment_distance(hit.point, previous, pos) <= tolerance {
                    return Decision::Unreachable;
                }
                if (pos - hit.point).norm() > 4.0 * tolerance {
                    hit.moved_away = true;
                }
            }
        }

        let direction = match (self.mode, r) {
            (Mode::Follow, Some(r)) => self.follow_direction(r),
            (Mode::Follow, None) => self.last_direction.unwrap_or(g),
            (Mode::ToGoal, _) => {
                let push = match f {
                    Some(f) if rho < p.follow_distance => {
                        f * (p.gain * (p.follow_distance - rho)).min(MAX_CORRECTION)
                    }
                    _ => Vector2::zeros(),
                };
                let d = to_goal(self.on_line).normalize() + push;
                let n = d.norm();
                if n > 0.0 { d / n } else { g }
            }
        };
        self.last_direction = Some(direction);
        // On a filled-in reading no farther than the disc the last real
        // one proved free.
        let speed = p.speed.min(self.held.blind_step(pos, &p) / p.dt);
        Decision::Move(crate::control::within_sensed_disc(
            math::unrotate(heading, direction) * speed,
            input.percept.obstacle,
            p.range,
            p.radius,
            p.speed,
            p.dt,
        ))
    }

    fn telemetry(&self, out: &mut [f64]) {
        let mode = match self.mode {
            Mode::ToGoal => 0.0,
            Mode::Follow => 1.0,
        };
        let hit = self.hit.map_or(f64::NAN, |h| h.distance);
        let values = [
            mode,
            self.goal_distance,
            hit,
            self.believed.x,
            self.believed.y,
        ];
        for (slot, value) in out.iter_mut().zip(values) {
            *slot = value;
        }
    }
}
