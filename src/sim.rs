//! The fixed-step simulation loop: a disc robot in a [`World`], driven by a
//! [`Controller`], with its [`Outcome`] and a bounded [`Recorder`].
//!
//! # One step
//!
//! 1. The controller is given the percept sensed at the current pose (built
//!    into its [`Observation`] type) and the run's seeded generator, and
//!    answers a [`Decision`].
//! 2. [`Decision::Unreachable`] ends the run with [`Status::Unreachable`].
//! 3. [`Decision::Move`] gives a velocity in F_R (m/s). It is rotated into
//!    the world frame by the heading and clipped to the speed limit
//!    `robot.speed`. Without a turn-rate limit the heading becomes the
//!    direction of that velocity (when its norm exceeds 1e-9 m/s) and the
//!    robot moves by `v·dt`. With `robot.max_turn_rate` (rad/s) the heading
//!    turns towards the commanded direction by at most `max_turn_rate·dt`
//!    and the robot moves along the new heading with the command's forward
//!    component `max(0, v·heading)` (unicycle-like: it turns on the spot to
//!    reverse).
//! 4. The move never enters an obstacle: with `t = World::first_contact`
//!    for a disc of `robot.radius` (not computed, and 1, when the move is
//!    shorter than [`free_move`] of the clearance just sensed), a move with
//!    `t < 1` stops at
//!    `t` less [`CONTACT_MARGIN`] m, and the step counts as one *contact*
//!    (the outcome counts steps that were clipped, not touching time). The
//!    rest of the move then slides along the surface that blocked it (its
//!    component tangent to that surface, swept and clipped the same way),
//!    as a frictionless disc would: a robot pressed into a concave corner
//!    (by a push, or by a command into the wall) is not held there by the
//!    clipping alone.
//! 5. The goal is reached when the centre ends within `goal_tolerance` of
//!    it, or when the straight move passes within `goal_tolerance` of it
//!    (the robot then stops at the segment's point nearest the goal).
//! 6. The new pose is sensed; the run times out when `steps` reaches
//!    `max_steps` without reaching the goal.
//!
//! The robot starts at `scenario.start` facing the goal (the heading, and
//! so F_R, is defined before the first move).
//!
//! All randomness (sensor noise, µNav's K2) comes from one [`ChaCha8Rng`]
//! seeded with `scenario.seed`: the same scenario gives the same run.

use crate::math;
use nalgebra::{Point2, Vector2};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::control::apf::{self, Apf};
use crate::control::bug1::Bug1;
use crate::control::bug2::{self, Bug2, Side};
use crate::control::distbug::DistBug;
use crate::control::munav::MuNav;
use crate::control::tangent_bug::TangentBug;
use crate::control::wall_follower::WallFollower;
use crate::control::{Algorithm, Controller, Decision, Observation, Scanner, Truth};
use crate::error::ScenarioError;
use crate::geometry::{closest_point_on_segment, point};
use crate::scenario::{Action, Obstacle, ObstacleEntry, Scenario, Trigger};
use crate::sensor::{Percept, SensorModel};
use crate::world::motion::{self as moves, Motion, Track};
use crate::world::{ClosestHint, TOUCH_TOLERANCE, World, Xy};

/// Distance (m) kept between the robot's disc and an obstacle when a move
/// is clipped, so that rounding never lets it touch.
pub const CONTACT_MARGIN: f64 = crate::world::CONTACT_MARGIN;

/// Speeds (m/s) at or below this do not change the heading.
const MIN_TURN_SPEED: f64 = 1e-9;

/// How a run stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Not finished.
    Running,
    /// The robot's centre came within `goal_tolerance` of the goal.
    Reached,
    /// The controller concluded the goal cannot be reached.
    Unreachable,
    /// `max_steps` steps ran without reaching the goal.
    Timeout,
}

impl Status {
    /// The lowercase name (`running`, `reached`, `unreachable`, `timeout`).
    pub fn name(self) -> &'static str {
        match self {
            Status::Running => "running",
            Status::Reached => "reached",
            Status::Unreachable => "unreachable",
            Status::Timeout => "timeout",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Summary of a run so far.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Outcome {
    /// How the run stands.
    pub status: Status,
    /// `status == Reached`.
    pub reached: bool,
    /// Steps simulated.
    pub steps: u64,
    /// Distance travelled by the robot's centre (m).
    pub path_length: f64,
    /// Simulated time, `steps · dt` (s).
    pub time: f64,
    /// Robot-caused contacts: steps whose move (the robot driving, with
    /// every obstacle where it was at the start of the step) was clipped at
    /// an obstacle, from a pose clear of every obstacle. A move clipped
    /// while the disc overlaps one (pinned there by a moving obstacle,
    /// which counts each such step in `obstacle_contacts`, or under an
    /// obstacle an edit put on it) is not the robot's doing, and is not
    /// counted.
    pub contacts: u64,
    /// Obstacle-caused contacts: steps at which a moving obstacle reached
    /// the robot's disc and pushed it (or an obstacle an event added
    /// appeared on it). Always 0 in a static world.
    pub obstacle_contacts: u64,
    /// Least distance between the robot's disc and any obstacle over the
    /// run, sampled at every pose (m): centre-to-nearest-obstacle distance
    /// minus the robot's radius. Infinite in an empty world without arena
    /// (JSON `null`, as serde_json writes non-finite numbers).
    pub min_clearance: f64,
}

/// Object-safe view of any [`Controller`], so that a simulation can hold
/// one chosen at run time. Builds the controller's input from the percept
/// and the truth: that is the only place the truth can reach a controller,
/// and only a [`crate::control::Localized`] one receives it.
trait DynController: Send {
    fn step(&mut self, percept: &Percept, truth: &Truth, scanner: Scanner<'_>) -> Decision;
    fn name(&self) -> &'static str;
    fn channels(&self) -> &'static [&'static str];
    fn telemetry(&self, out: &mut [f64]);
    /// Whether the controller's observation holds the [`Truth`].
    fn observes_truth(&self) -> bool;
}

impl<C: Controller + Send> DynController for C {
    fn step(&mut self, percept: &Percept, truth: &Truth, mut scanner: Scanner<'_>) -> Decision {
        let input = C::Input::observe(percept, truth, &mut scanner);
        Controller::step(self, &input, scanner.rng)
    }
    fn name(&self) -> &'static str {
        Controller::name(self)
    }
    fn channels(&self) -> &'static [&'static str] {
        Controller::channels(self)
    }
    fn telemetry(&self, out: &mut [f64]) {
        Controller::telemetry(self, out);
    }
    fn observes_truth(&self) -> bool {
        C::Input::TRUTH
    }
}

type Factory = Box<dyn Fn() -> Box<dyn DynController> + Send>;

/// Where fresh controllers come from on [`Simulation::reset`].
enum Source {
    /// Rebuilt from the (possibly edited) scenario.
    Builtin(Algorithm),
    /// Copies of the controller given to [`Simulation::with_controller`].
    Custom(Factory),
}

impl Source {
    fn build(&self, scenario: &Scenario) -> Result<Box<dyn DynController>, ScenarioError> {
        match self {
            Source::Builtin(algorithm) => build_builtin(*algorithm, scenario),
            Source::Custom(factory) => Ok(factory()),
        }
    }
}

/// The bug family's parameters for the scenario's robot, sensor and time
/// step.
fn bug_params(scenario: &Scenario) -> bug2::Params {
    bug2::Params::for_robot(&scenario.robot, &scenario.sensor, scenario.dt)
}

fn build_builtin(
    algorithm: Algorithm,
    scenario: &Scenario,
) -> Result<Box<dyn DynController>, ScenarioError> {
    Ok(match algorithm {
        Algorithm::Bug2Left | Algorithm::Bug2Right => {
            let side = if algorithm == Algorithm::Bug2Left {
                Side::Left
            } else {
                Side::Right
            };
            let odometry = scenario.bug2.and_then(|c| c.odometry);
            Box::new(Bug2::new(side, bug_params(scenario))?.with_odometry(odometry))
        }
        Algorithm::Apf => Box::new(
            Apf::new(apf::Params::for_robot(
                &scenario.robot,
                &scenario.sensor,
                &scenario.munav.unwrap_or_default(),
            ))?
            .with_body(scenario.robot.radius, scenario.sensor.range, scenario.dt),
        ),
        Algorithm::MuNav | Algorithm::MuNavPaper => {
            let params = scenario.munav.unwrap_or_default();
            let munav = if algorithm == Algorithm::MuNav {
                MuNav::new(params)?
            } else {
                MuNav::paper(params)?
            };
            Box::new(
                munav
                    .with_time_step(scenario.dt)?
                    .with_body_radius(scenario.robot.radius)
                    .with_sensor_range(scenario.sensor.range)
                    .with_speed_limit(scenario.robot.speed),
            )
        }
        Algorithm::Bug1 => Box::new(Bug1::new(bug_params(scenario))?),
        Algorithm::DistBug => Box::new(DistBug::new(bug_params(scenario))?),
        Algorithm::TangentBug => Box::new(TangentBug::new(bug_params(scenario))?),
        Algorithm::WallLeft | Algorithm::WallRight => {
            let side = if algorithm == Algorithm::WallLeft {
                Side::Left
            } else {
                Side::Right
            };
            Box::new(WallFollower::new(side, bug_params(scenario))?)
        }
    })
}

/// Most samples a [`Recorder`] holds. When full it keeps every other
/// sample and doubles its stride, so memory stays below
/// `RECORDER_CAPACITY · (3 + channels) · 8` bytes however long the run.
pub const RECORDER_CAPACITY: usize = 20_000;

/// The recorded history of a run: the robot's position and every telemetry
/// channel, sampled every [`Recorder::stride`]-th step (sample 0 is the
/// initial state; the final state of a finished run is always recorded).
/// At most [`RECORDER_CAPACITY`] samples are kept: when full, every other
/// sample is dropped and the stride doubles.
#[derive(Clone, Debug)]
pub struct Recorder {
    names: &'static [&'static str],
    stride: u64,
    trajectory: Vec<f64>,
    steps: Vec<f64>,
    channels: Vec<Vec<f64>>,
}

impl Recorder {
    fn new(names: &'static [&'static str]) -> Recorder {
        Recorder {
            names,
            stride: 1,
            trajectory: Vec::new(),
            steps: Vec::new(),
            channels: vec![Vec::new(); names.len()],
        }
    }

    /// Empties the recorder for a run whose controller has channels
    /// `names`, keeping the buffers' memory for the next run (a restarted
    /// run records without allocating again).
    fn clear(&mut self, names: &'static [&'static str]) {
        if names.len() != self.names.len() {
            *self = Recorder::new(names);
            return;
        }
        self.names = names;
        self.stride = 1;
        self.trajectory.clear();
        self.steps.clear();
        for channel in &mut self.channels {
            channel.clear();
        }
    }

    /// Whether [`Recorder::record`] may take a sample of `step` (only then
    /// does the caller need the telemetry): its first two tests.
    fn takes(&self, step: u64, force: bool) -> bool {
        (force || step % self.stride == 0) && self.steps.last().is_none_or(|&s| s != step as f64)
    }

    /// Records a sample if `step` is on the stride, or unconditionally when
    /// `force` (the final state).
    fn record(&mut self, step: u64, position: Point2<f64>, telemetry: &[f64], force: bool) {
        if !self.takes(step, force) {
            return;
        }
        if self.steps.len() >= RECORDER_CAPACITY {
            self.decimate();
            if step % self.stride != 0 && !force {
                return;
            }
        }
        if self.steps.len() == self.steps.capacity() {
            self.grow();
        }
        self.trajectory.push(position.x);
        self.trajectory.push(position.y);
        self.steps.push(step as f64);
        for (channel, value) in self.channels.iter_mut().zip(telemetry) {
            channel.push(*value);
        }
    }

    /// Room for twice as many samples (at least 256), never more than
    /// [`RECORDER_CAPACITY`]: every buffer at once, to exactly that size.
    #[cold]
    fn grow(&mut self) {
        let len = self.steps.len();
        let room = (2 * len).clamp(256, RECORDER_CAPACITY).max(len + 1) - len;
        self.trajectory.reserve_exact(2 * room);
        self.steps.reserve_exact(room);
        for channel in &mut self.channels {
            channel.reserve_exact(room);
        }
    }

    /// Keeps the samples whose step is a multiple of twice the stride.
    fn decimate(&mut self) {
        let stride = self.stride.saturating_mul(2);
        let keep: Vec<bool> = self
            .steps
            .iter()
            .map(|&s| (s as u64) % stride == 0)
            .collect();
        let mut i = 0;
        self.steps.retain(|_| {
            i += 1;
            keep[i - 1]
        });
        let mut i = 0;
        self.trajectory.retain(|_| {
            i += 1;
            keep[(i - 1) / 2]
        });
        for channel in &mut self.channels {
            let mut i = 0;
            channel.retain(|_| {
                i += 1;
                keep[i - 1]
            });
        }
        self.stride = stride;
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether no sample is recorded.
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Current sampling period (steps); a power of two.
    pub fn stride(&self) -> u64 {
        self.stride
    }

    /// Robot centre at each sample, flat `x0, y0, x1, y1, …` (world frame,
    /// m); `2 · len()` values.
    pub fn trajectory(&self) -> &[f64] {
        &self.trajectory
    }

    /// Step index of each sample (as `f64`, for zero-copy views); `len()`
    /// values, increasing.
    pub fn steps(&self) -> &[f64] {
        &self.steps
    }

    /// Names of the channels, in order (the controller's channels).
    pub fn channel_names(&self) -> &'static [&'static str] {
        self.names
    }

    /// Values of channel `i` at each sample (`len()` values); empty for an
    /// index out of range.
    pub fn channel(&self, i: usize) -> &[f64] {
        self.channels.get(i).map_or(&[], Vec::as_slice)
    }

    /// Values of the channel called `name`, if the controller has one.
    pub fn channel_by_name(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| *n == name)?;
        Some(self.channel(i))
    }
}

/// A scenario being run by one controller. See the module docs for what a
/// step does.
pub struct Simulation {
    scenario: Scenario,
    source: Source,
    world: World,
    sensor: SensorModel,
    controller: Box<dyn DynController>,
    rng: ChaCha8Rng,
    position: Point2<f64>,
    /// The heading (rad), unless `heading_of` is set.
    heading: f64,
    /// The world-frame velocity whose direction the heading became at the
    /// latest move, when it did: the heading is then its `atan2`, computed
    /// only when something reads it ([`Simulation::heading`], a controller
    /// that is given the truth, a turn-rate limit).
    heading_of: Option<Vector2<f64>>,
    /// The heading's (sin, cos), always current: the direction of motion
    /// as a unit vector, which the sensing and the motion rotate by.
    turned: (f64, f64),
    /// Whether the controller's observation holds the truth (its heading
    /// is then computed every step).
    truth_heading: bool,
    percept: Percept,
    status: Status,
    steps: u64,
    path_length: f64,
    contacts: u64,
    obstacle_contacts: u64,
    min_clearance: f64,
    /// Whether the robot's disc overlapped an obstacle (by more than
    /// [`crate::world::TOUCH_TOLERANCE`]) when it last sensed: a moving
    /// obstacle pinned it against another (each such step an
    /// obstacle-caused contact), or an edit put an obstacle on it. Its own
    /// moves never end overlapping, so a move clipped from there is not a
    /// robot-caused contact.
    overlapping: bool,
    /// The goal now (events may move it; world frame, m).
    goal: Point2<f64>,
    /// Which events have fired.
    fired: Vec<bool>,
    /// What the run's events changed in its world beyond the obstacles'
    /// motions, in order, for [`Simulation::obstacle_at`] (each event
    /// fires once, so this is at most one entry per event).
    changes: Vec<Change>,
    /// The obstacles edited during the run, each with its edits.
    edited: Vec<History>,
    /// The recorder's copy of the controller's telemetry, filled only when
    /// a step is recorded ([`Simulation::telemetry`] asks the controller).
    telemetry: Vec<f64>,
    /// Whether the controller has decided since the last restart (before
    /// that, its telemetry is NaN).
    decided: bool,
    recorder: Recorder,
    recording: bool,
    /// Moves shorter than this (m) from the current position cannot reach
    /// an obstacle (see [`free_move`]); set by every sensing.
    free_move: f64,
    /// The primitive that answered the last closest-obstacle query, where
    /// the next one starts (answers do not depend on it).
    closest_hint: ClosestHint,
}

/// A change an event made to the run's world that the obstacles' motions
/// do not give, with the step it belongs to, so that a past step's world
/// can be rebuilt ([`Simulation::obstacle_at`]).
#[derive(Clone, Copy, Debug)]
enum Change {
    /// An event made obstacle `index` present or absent during `step`
    /// (the sample of that step shows it).
    Presence {
        step: u64,
        index: usize,
        present: bool,
    },
    /// An event moved the goal to `to` during `step`.
    Goal { step: u64, to: Xy },
}

/// A live edit of an obstacle, made after the sample of its step.
#[derive(Clone, Debug)]
enum Edit {
    /// The obstacle became the entry (boxed, so that a drag's record is
    /// 32 bytes, not the size of an entry: 120 on a 64-bit target).
    Replace(Box<ObstacleEntry>),
    /// The obstacle was translated by the shift (shape and motion, as
    /// [`Simulation::move_obstacle`] does): a few bytes, however large
    /// the shape.
    Move(Xy),
}

/// Most work (vertices translated, [`replay_cost`]) of the drags
/// [`Simulation::obstacle_at`] replays after the last replacement of an
/// obstacle: a drag that would pass it is logged as the replacement it
/// amounts to (the obstacle as it is now) instead.
const REPLAY_BUDGET: usize = 1 << 17;

/// The live edits of one obstacle during a run, for
/// [`Simulation::obstacle_at`]. No sample falls between two edits made at
/// one step, so a replacement made at a step supersedes the edits made
/// before it at that step (they are logged as one replacement, the
/// obstacle as the last left it; replayed, that is the same value bit for
/// bit). Drags at one step are logged as their shifts while those take
/// less memory than a copy of the obstacle ([`heap_bytes`]: a large grid
/// dragged several times a step, a slowly paced run, is not copied at
/// every step), then as one replacement. Memory is thus bounded by the
/// steps at which edits were made, not by how many there were, and a
/// replay translates at most [`REPLAY_BUDGET`] vertices.
#[derive(Clone, Debug)]
struct History {
    index: usize,
    /// The obstacle as it was at the start of the run.
    start: ObstacleEntry,
    /// The edits by step, increasing.
    edits: Vec<(u64, Edit)>,
    /// [`replay_cost`] of the drags logged since the last replacement.
    pending: usize,
}

impl History {
    /// Logs an edit made at `step` (the drag by `shift`, or a
    /// replacement), after which the obstacle is `now`.
    fn log(&mut self, step: u64, shift: Option<Xy>, now: &ObstacleEntry) {
        // The edits logged at this step already (the last ones).
        let here = self.edits.len() - self.edits.partition_point(|(k, _)| *k < step);
        let cost = replay_cost(now);
        let drag = shift.filter(|_| {
            self.pending + cost <= REPLAY_BUDGET
                && (here == 0 || (here + 1) * size_of::<(u64, Edit)>() <= heap_bytes(now))
        });
        if let Some(shift) = drag {
            self.pending += cost;
            self.edits.push((step, Edit::Move(shift)));
        } else {
            // Supersedes the edits made at this step: the obstacle as it
            // is now.
            self.edits.truncate(self.edits.len() - here);
            self.pending = 0;
            self.edits
                .push((step, Edit::Replace(Box::new(now.clone()))));
        }
    }

    /// The obstacle (shape, motion) in force at recorded step `step`: as at
    /// the start, then every edit made before that step's sample.
    fn at(&self, step: u64) -> ObstacleEntry {
        let done = &self.edits[..self.edits.partition_point(|(k, _)| *k < step)];
        // The last replacement among them, then the drags since.
        let (base, drags) = done
            .iter()
            .enumerate()
            .rev()
            .find_map(|(j, (_, e))| match e {
                Edit::Replace(e) => Some((&**e, &done[j + 1..])),
                Edit::Move(_) => None,
            })
            .unwrap_or((&self.start, done));
        let mut entry = base.clone();
        for (_, e) in drags {
            if let Edit::Move(shift) = e {
                moves::translate(&mut entry.shape, *shift);
                entry.motion = entry.motion.map(|m| m.translated(*shift));
            }
        }
        entry
    }
}

/// The bytes a copy of `entry` holds beyond its own size (vertices,
/// waypoints, a grid's cells).
fn heap_bytes(entry: &ObstacleEntry) -> usize {
    let shape = match &entry.shape {
        Obstacle::Polygon { points } | Obstacle::Wall { points, .. } => {
            points.len() * size_of::<Xy>()
        }
        Obstacle::Grid { cells, .. } => cells.len(),
        _ => 0,
    };
    let motion = match &entry.motion {
        Some(Motion::Waypoints { points, .. }) => points.len() * size_of::<Xy>(),
        _ => 0,
    };
    shape + motion
}

/// The work of replaying one drag of `entry`: its vertices and waypoints
/// (a grid, moved by its origin, counts 1).
fn replay_cost(entry: &ObstacleEntry) -> usize {
    let shape = match &entry.shape {
        Obstacle::Polygon { points } | Obstacle::Wall { points, .. } => points.len(),
        _ => 1,
    };
    let motion = match &entry.motion {
        Some(Motion::Waypoints { points, .. }) => points.len(),
        _ => 0,
    };
    shape + motion
}

/// A command (F_R, m/s) whose world-frame velocity, `command` turned by
/// `turned` (the heading's sine and cosine), has a length that overflows or
/// is NaN: the velocity clipped to `limit` (m/s) like any other, with its
/// length, if both components of `command` are finite (a component past
/// about 1e154 m/s, or near f64::MAX, where the rotation itself gives ∞ or
/// ∞ − ∞ = NaN). The command is scaled by 2⁻⁶⁰⁰ before it is turned
/// (exactly: the same direction, a finite length). `None`, so that the
/// robot does not move, for a non-finite component. Out of line and cold:
/// no step of a sane controller comes here, and the step's own path keeps
/// one comparison.
#[cold]
#[inline(never)]
fn clipped_overflowing(
    turned: (f64, f64),
    command: Vector2<f64>,
    limit: f64,
) -> Option<(Vector2<f64>, f64)> {
    if !(command.x.is_finite() && command.y.is_finite()) {
        return None;
    }
    const TWO_TO_MINUS_600: f64 = f64::from_bits((1023 - 600) << 52);
    let scaled = math::rotate_by(turned, command * TWO_TO_MINUS_600);
    let v = scaled * (limit / scaled.norm());
    let speed = v.norm();
    (speed <= f64::MAX).then_some((v, speed))
}

impl Simulation {
    /// Validates `scenario` and sets up a run of one of the crate's
    /// algorithms, parametrised from the scenario (µNav from
    /// `scenario.munav` or its defaults).
    ///
    /// # Errors
    /// The scenario's validation error, or an invalid controller parameter.
    pub fn new(scenario: &Scenario, algorithm: Algorithm) -> Result<Simulation, ScenarioError> {
        let world = scenario.validated_world()?;
        let controller = build_builtin(algorithm, scenario)?;
        Ok(Simulation::assemble(
            scenario.clone(),
            world,
            Source::Builtin(algorithm),
            controller,
        ))
    }

    /// Validates `scenario` and sets up a run of any controller. Each
    /// [`Simulation::reset`] starts again from a clone of `controller` as
    /// given here. A [`MuNav`] built by hand should be given the robot's
    /// radius (`with_body_radius(scenario.robot.radius)`), as the built-in
    /// algorithms are; without it `hold_dropouts` treats the body as a
    /// point.
    ///
    /// # Example
    ///
    /// A controller of your own: this one drives along the goal bearing, as
    /// a potential field without obstacles would, and records the bearing's
    /// lateral part. Its input is the [`Percept`]:
    /// it cannot know where it is. The crate re-exports the `nalgebra` and
    /// `rand_chacha` its trait's signature names, at the versions it uses.
    ///
    /// ```
    /// use munav::control::{Controller, Decision};
    /// use munav::rand_chacha::ChaCha8Rng;
    /// use munav::sensor::Percept;
    /// use munav::sim::{Simulation, Status};
    /// use munav::Scenario;
    ///
    /// #[derive(Clone, Default)]
    /// struct Beeline {
    ///     lateral: f64,
    /// }
    ///
    /// impl Controller for Beeline {
    ///     type Input = Percept;
    ///     fn name(&self) -> &'static str {
    ///         "beeline"
    ///     }
    ///     fn channels(&self) -> &'static [&'static str] {
    ///         &["lateral"]
    ///     }
    ///     fn step(&mut self, percept: &Percept, _rng: &mut ChaCha8Rng) -> Decision {
    ///         self.lateral = percept.goal_bearing.y;
    ///         Decision::Move(percept.goal_bearing * 0.5) // m/s, robot frame
    ///     }
    ///     fn telemetry(&self, out: &mut [f64]) {
    ///         out[0] = self.lateral;
    ///     }
    /// }
    ///
    /// let scenario = Scenario::from_json(r#"{ "version": 1, "start": [0, 0], "goal": [5, 2] }"#)?;
    /// let mut sim = Simulation::with_controller(&scenario, Beeline::default())?;
    /// assert_eq!(sim.run(scenario.max_steps).status, Status::Reached);
    /// assert_eq!(sim.algorithm_name(), "beeline");
    /// assert!(sim.recorder().channel_by_name("lateral").is_some());
    /// # Ok::<(), munav::ScenarioError>(())
    /// ```
    ///
    /// # Errors
    /// The scenario's validation error.
    pub fn with_controller<C: Controller + Clone + Send + 'static>(
        scenario: &Scenario,
        controller: C,
    ) -> Result<Simulation, ScenarioError> {
        let world = scenario.validated_world()?;
        let first: Box<dyn DynController> = Box::new(controller.clone());
        let factory: Factory = Box::new(move || Box::new(controller.clone()));
        Ok(Simulation::assemble(
            scenario.clone(),
            world,
            Source::Custom(factory),
            first,
        ))
    }

    fn assemble(
        scenario: Scenario,
        world: World,
        source: Source,
        controller: Box<dyn DynController>,
    ) -> Simulation {
        let sensor = SensorModel::new(&scenario.sensor);
        let mut sim = Simulation {
            recorder: Recorder::new(controller.channels()),
            telemetry: vec![f64::NAN; controller.channels().len()],
            decided: false,
            turned: (0.0, 1.0),
            heading_of: None,
            truth_heading: true,
            rng: ChaCha8Rng::seed_from_u64(scenario.seed),
            position: point(scenario.start),
            heading: 0.0,
            percept: Percept {
                goal_bearing: Vector2::x(),
                obstacle: None,
            },
            status: Status::Running,
            steps: 0,
            path_length: 0.0,
            contacts: 0,
            obstacle_contacts: 0,
            min_clearance: f64::INFINITY,
            overlapping: false,
            goal: point(scenario.goal),
            fired: Vec::new(),
            changes: Vec::new(),
            edited: Vec::new(),
            recording: true,
            free_move: 0.0,
            closest_hint: ClosestHint::default(),
            scenario,
            source,
            world,
            sensor,
            controller,
        };
        sim.restart();
        sim
    }

    /// Puts the robot at the start, facing the goal, and senses.
    fn restart(&mut self) {
        let start = point(self.scenario.start);
        let goal = point(self.scenario.goal);
        let to_goal = goal - start;
        self.rng = ChaCha8Rng::seed_from_u64(self.scenario.seed);
        self.world.restart();
        self.goal = goal;
        self.fired = vec![false; self.scenario.events.len()];
        self.changes.clear();
        self.edited.clear();
        self.position = start;
        self.heading = if to_goal.norm() > 0.0 {
            math::atan2(to_goal.y, to_goal.x)
        } else {
            0.0
        };
        self.heading_of = None;
        self.turned = math::sin_cos(self.heading);
        self.truth_heading = self.controller.observes_truth();
        self.status = Status::Running;
        self.steps = 0;
        self.path_length = 0.0;
        self.contacts = 0;
        self.obstacle_contacts = 0;
        self.min_clearance = f64::INFINITY;
        self.telemetry.clear();
        self.telemetry
            .resize(self.controller.channels().len(), f64::NAN);
        self.decided = false;
        self.recorder.clear(self.controller.channels());
        self.sense();
        if to_goal.norm() <= self.scenario.goal_tolerance {
            self.status = Status::Reached;
        } else if self.scenario.max_steps == 0 {
            self.status = Status::Timeout;
        }
        if self.recording {
            let finished = self.status != Status::Running;
            self.recorder
                .record(0, self.position, &self.telemetry, finished);
        }
    }

    /// Senses at the current pose and updates the minimum clearance.
    fn sense(&mut self) {
        let goal = self.goal;
        let reading = self.sensor.read_turned(
            &self.world,
            self.position,
            self.turned,
            goal,
            &mut self.closest_hint,
            &mut self.rng,
        );
        let radius = self.scenario.robot.radius;
        // Nothing within range means every obstacle is farther than it.
        let clearance = reading.true_distance.unwrap_or(self.sensor.range());
        self.free_move = free_move(clearance, radius, self.position);
        self.overlapping = clearance - radius < -crate::world::TOUCH_TOLERANCE;
        match reading.true_distance {
            // `min_clearance.min(d − radius)` as one comparison: the minimum
            // starts at ∞ and is never NaN, and a NaN clearance leaves it.
            Some(d) if d - radius < self.min_clearance => self.min_clearance = d - radius,
            Some(_) => {}
            // Nothing within range: the clearance is at least range − radius,
            // so the exact query only matters before the first approach,
            // and only when it could lower the minimum: bounded by the
            // minimum so far (plus a margin past the rounding of `+` and
            // `−`, so a clearance beyond the bound cannot round below the
            // minimum), it answers `None` otherwise, without searching the
            // whole world at every step.
            None if self.min_clearance > self.sensor.range() - radius => {
                let slack = 1e-9 * (1.0 + self.min_clearance.abs() + radius.abs());
                let bound = self.min_clearance + radius + slack;
                if let Some(c) =
                    self.world
                        .closest_hinted(self.position, bound, &mut self.closest_hint)
                {
                    self.min_clearance = self.min_clearance.min(c.distance - radius);
                }
            }
            None => {}
        }
        self.percept = reading.percept;
    }

    /// Simulates one step (see the module docs) and returns the status; a
    /// no-op once the run has finished.
    pub fn step(&mut self) -> Status {
        if self.status != Status::Running {
            return self.status;
        }
        let goal = self.goal;
        let truth = Truth {
            position: self.position,
            // A controller that does not observe the truth is not given it.
            heading: if self.truth_heading {
                self.heading()
            } else {
                f64::NAN
            },
            goal,
        };
        let scanner = Scanner {
            world: &self.world,
            sensor: &self.sensor,
            rng: &mut self.rng,
        };
        let decision = self.controller.step(&self.percept, &truth, scanner);
        self.decided = true;
        let command = match decision {
            Decision::Unreachable => {
                self.status = Status::Unreachable;
                self.record(true);
                return self.status;
            }
            Decision::Move(v) => v,
        };
        let displacement = self.motion(command);
        let start = self.position;
        let mut end = start + displacement;
        let radius = self.scenario.robot.radius;
        // The swept-disc test only when the move could reach an obstacle.
        let moved = displacement.norm();
        let t = if moved < self.free_move {
            1.0
        } else {
            self.world.first_contact(start, end, radius)
        };
        // The move's legs: straight, or to the contact and then along the
        // surface (step 4 of the module docs).
        let mut corner = end;
        // Whether the move was clipped and slid: otherwise `corner` is
        // `end`, and the second leg's tests below (`corner != end`) need
        // not compare them (with a NaN in them, those tests would leave
        // `end` and `reached` as they are and give a NaN length too).
        let slid = t < 1.0;
        if slid {
            let t_safe = if moved > 0.0 {
                (t - CONTACT_MARGIN / moved).max(0.0)
            } else {
                0.0
            };
            corner = start + displacement * t_safe;
            end = self.slide(corner, displacement * (1.0 - t_safe), radius);
            if !self.overlapping {
                self.contacts += 1;
            }
        }
        let tolerance = self.scenario.goal_tolerance;
        // The first leg lies within `moved` of `start`: a goal farther from
        // `start` than the tolerance plus that, plus a slack far beyond the
        // rounding of either test (relative to the coordinates' size), is
        // not reached along it, and needs no projection (a NaN is not far).
        let to_goal = goal - start;
        let scale = 1.0 + goal.x.abs() + goal.y.abs() + start.x.abs() + start.y.abs();
        let reach = tolerance + moved + 1e-9 * scale;
        let mut reached = false;
        if to_goal.norm_squared() <= reach * reach || reach.is_nan() {
            let near_first = closest_point_on_segment(goal, start, corner);
            reached = (goal - near_first).norm() <= tolerance;
            if reached {
                corner = near_first;
                end = near_first;
            }
        }
        if !reached && slid && corner != end {
            let near_second = closest_point_on_segment(goal, corner, end);
            reached = (goal - near_second).norm() <= tolerance;
            if reached {
                end = near_second;
            }
        }
        // The second leg's length only when there is one (+0 adds nothing).
        let first_leg = (corner - start).norm();
        self.path_length += if !slid || corner == end {
            first_leg
        } else {
            first_leg + (end - corner).norm()
        };
        self.position = end;
        self.steps += 1;
        if !reached && (self.world.is_dynamic() || !self.fired.is_empty()) {
            reached = self.after_move();
        }
        self.sense();
        if reached {
            self.status = Status::Reached;
        } else if self.steps >= self.scenario.max_steps {
            self.status = Status::Timeout;
        }
        self.record(self.status != Status::Running);
        self.status
    }

    /// Records the step just taken when recording is on (see
    /// [`Recorder::record`]; `force` for a final state). The controller's
    /// telemetry (of its latest decision: nothing after it in a step
    /// changes the controller) is asked for only when the sample is taken.
    fn record(&mut self, force: bool) {
        if self.recording && self.recorder.takes(self.steps, force) {
            self.controller.telemetry(&mut self.telemetry);
            self.recorder
                .record(self.steps, self.position, &self.telemetry, force);
        }
    }

    /// The rest of a clipped move, `rest` (world frame, m), from `at` (the
    /// robot [`CONTACT_MARGIN`] short of the contact): its part along the
    /// surface that blocked it ([`World::along_surface`]), swept and
    /// clipped like a move; `at` when nothing of it is left.
    fn slide(&self, at: Point2<f64>, rest: Vector2<f64>, radius: f64) -> Point2<f64> {
        let Some(along) = self.world.along_surface(at, rest, radius, false) else {
            return at;
        };
        let len = along.norm();
        if len.is_nan() || len <= CONTACT_MARGIN {
            return at;
        }
        let t = self.world.first_contact(at, at + along, radius);
        at + along
            * if t >= 1.0 {
                1.0
            } else {
                (t - CONTACT_MARGIN / len).max(0.0)
            }
    }

    /// The end of a step in a dynamic world: the obstacles move to their
    /// poses at the step's end time, pushing the robot
    /// ([`World::advance`]), then the events due fire, in list order.
    /// Returns whether the robot is now within `goal_tolerance` of the
    /// goal (pushed or teleported there, or the goal moved to it).
    fn after_move(&mut self) -> bool {
        let radius = self.scenario.robot.radius;
        let t = self.steps as f64 * self.scenario.dt;
        let sweep = self.world.advance(t, self.position, radius);
        let mut hit = sweep.hit;
        self.position = sweep.position;
        let mut added = self.scenario.obstacles.len();
        for (i, event) in self.scenario.events.iter().enumerate() {
            let index = added;
            if matches!(event.action, Action::AddObstacle { .. }) {
                added += 1;
            }
            if self.fired.get(i).copied().unwrap_or(true) {
                continue;
            }
            let due = match &event.when {
                Trigger::Time(_) => event
                    .when
                    .step(self.scenario.dt)
                    .is_some_and(|k| self.steps >= k),
                Trigger::Enter(b) => {
                    let p = self.position;
                    p.x >= b.min[0] && p.x <= b.max[0] && p.y >= b.min[1] && p.y <= b.max[1]
                }
            };
            if !due {
                continue;
            }
            if let Some(f) = self.fired.get_mut(i) {
                *f = true;
            }
            match &event.action {
                Action::Teleport { to } => self.position = point(*to),
                Action::Push { by } => {
                    self.position = self.world.push(self.position, point(*by).coords, radius).0;
                }
                Action::AddObstacle { .. } => {
                    if self.world.set_present(index, true) {
                        self.changes.push(Change::Presence {
                            step: self.steps,
                            index,
                            present: true,
                        });
                    }
                    // Appearing on the robot: the obstacle's doing.
                    hit |= self.world.obstacle_near(self.position, radius) == Some(index);
                }
                Action::RemoveObstacle { index } => {
                    if self.world.set_present(*index, false) {
                        self.changes.push(Change::Presence {
                            step: self.steps,
                            index: *index,
                            present: false,
                        });
                    }
                }
                Action::MoveGoal { to } => {
                    self.goal = point(*to);
                    self.changes.push(Change::Goal {
                        step: self.steps,
                        to: *to,
                    });
                }
            }
        }
        if hit {
            self.obstacle_contacts += 1;
        }
        (self.goal - self.position).norm() <= self.scenario.goal_tolerance
    }

    /// Turns a commanded F_R velocity into this step's world-frame
    /// displacement (m), updating the heading.
    fn motion(&mut self, command: Vector2<f64>) -> Vector2<f64> {
        let robot = self.scenario.robot;
        let dt = self.scenario.dt;
        let mut v = math::rotate_by(self.turned, command);
        let mut speed = v.norm();
        // A length that overflows or is NaN: a rare command, handled out of
        // the step's path.
        if speed > f64::MAX || speed.is_nan() {
            match clipped_overflowing(self.turned, command, robot.speed) {
                Some((clipped, length)) => (v, speed) = (clipped, length),
                None => return Vector2::zeros(),
            }
        }
        if speed > robot.speed {
            v *= robot.speed / speed;
            speed = v.norm();
        }
        if speed <= MIN_TURN_SPEED {
            return Vector2::zeros();
        }
        match robot.max_turn_rate {
            None => {
                // The heading becomes the direction of v: its unit vector
                // now, its angle when read.
                self.heading_of = Some(v);
                self.turned = (v.y / speed, v.x / speed);
                v * dt
            }
            Some(rate) => {
                let wanted = math::atan2(v.y, v.x);
                let max_turn = rate * dt;
                let error = wrap_angle(wanted - self.heading());
                // max/min rather than clamp: never panics, even on a bad rate.
                self.heading = wrap_angle(self.heading() + error.max(-max_turn).min(max_turn));
                self.heading_of = None;
                self.turned = math::sin_cos(self.heading);
                let h = Vector2::new(self.turned.1, self.turned.0);
                h * (v.dot(&h).max(0.0) * dt)
            }
        }
    }

    /// Runs up to `max_steps` more steps, stopping early when the run
    /// finishes, and returns the outcome.
    pub fn run(&mut self, max_steps: u64) -> Outcome {
        for _ in 0..max_steps {
            if self.step() != Status::Running {
                break;
            }
        }
        self.outcome()
    }

    /// How the run stands.
    pub fn status(&self) -> Status {
        self.status
    }

    /// Summary of the run so far.
    pub fn outcome(&self) -> Outcome {
        Outcome {
            status: self.status,
            reached: self.status == Status::Reached,
            steps: self.steps,
            path_length: self.path_length,
            time: self.steps as f64 * self.scenario.dt,
            contacts: self.contacts,
            obstacle_contacts: self.obstacle_contacts,
            min_clearance: self.min_clearance,
        }
    }

    /// Robot centre (world frame, m).
    pub fn position(&self) -> Point2<f64> {
        self.position
    }

    /// Direction of motion (world frame, rad, counter-clockwise from +x).
    pub fn heading(&self) -> f64 {
        match self.heading_of {
            Some(v) => math::atan2(v.y, v.x),
            None => self.heading,
        }
    }

    /// The percept sensed at the current pose (F_R): what the controller
    /// sees at the next step.
    pub fn percept(&self) -> &Percept {
        &self.percept
    }

    /// The controller's stable name.
    pub fn algorithm_name(&self) -> &'static str {
        self.controller.name()
    }

    /// The controller's telemetry channel names.
    pub fn channels(&self) -> &'static [&'static str] {
        self.controller.channels()
    }

    /// Current value of each channel (NaN before the first step), asked
    /// of the controller: a step that nothing records does no telemetry
    /// work.
    pub fn telemetry(&self) -> Vec<f64> {
        let mut values = vec![f64::NAN; self.channels().len()];
        if self.decided {
            self.controller.telemetry(&mut values);
        }
        values
    }

    /// The recorded history.
    pub fn recorder(&self) -> &Recorder {
        &self.recorder
    }

    /// Turns recording on or off (on by default). Turning it off keeps what
    /// was recorded; turning it on again records from the next stride step.
    pub fn set_recording(&mut self, on: bool) {
        self.recording = on;
    }

    /// Whether steps are being recorded.
    pub fn recording(&self) -> bool {
        self.recording
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The world built from the scenario.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Starts the run again: the robot at the start, the generator reseeded
    /// with `scenario.seed`, a fresh controller, the recorder cleared.
    pub fn reset(&mut self) {
        // A builtin controller was built from this scenario once already
        // and parameters do not depend on what the setters change, so this
        // cannot fail; keep the old controller's type if it somehow does.
        if let Ok(controller) = self.source.build(&self.scenario) {
            self.controller = controller;
        }
        self.restart();
    }

    /// Replaces the scenario after validating it; on error nothing changes.
    fn replace(&mut self, scenario: Scenario) -> Result<(), ScenarioError> {
        let world = scenario.validated_world()?;
        let controller = self.source.build(&scenario)?;
        self.world = world;
        self.sensor = SensorModel::new(&scenario.sensor);
        self.scenario = scenario;
        self.controller = controller;
        self.restart();
        Ok(())
    }

    /// Moves the start (world frame, m), then resets.
    ///
    /// # Errors
    /// The validation error of the edited scenario; the old state is kept.
    pub fn set_start(&mut self, p: [f64; 2]) -> Result<(), ScenarioError> {
        let mut scenario = self.scenario.clone();
        scenario.start = p;
        self.replace(scenario)
    }

    /// Moves the goal (world frame, m), then resets.
    ///
    /// # Errors
    /// The validation error of the edited scenario; the old state is kept.
    pub fn set_goal(&mut self, p: [f64; 2]) -> Result<(), ScenarioError> {
        let mut scenario = self.scenario.clone();
        scenario.goal = p;
        self.replace(scenario)
    }

    /// Replaces the obstacles, rebuilds the world, then resets.
    ///
    /// # Errors
    /// The validation error of the edited scenario; the old state is kept.
    pub fn set_obstacles(&mut self, obstacles: Vec<Obstacle>) -> Result<(), ScenarioError> {
        let mut scenario = self.scenario.clone();
        scenario.obstacles = obstacles;
        self.replace(scenario)
    }

    /// The goal now (world frame, m): the scenario's, unless an event
    /// moved it.
    pub fn goal(&self) -> Point2<f64> {
        self.goal
    }

    /// Simulated time (s): `steps · dt`.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.scenario.dt
    }

    /// Obstacle `index` as it is now (its motion applied; a rotated
    /// rectangle is a polygon), `None` while it is absent; for every
    /// obstacle of the world: the scenario's, then those its events add.
    pub fn obstacles_now(&self) -> Vec<Option<Obstacle>> {
        (0..self.world.obstacles().len())
            .map(|i| self.world.obstacle_now(i))
            .collect()
    }

    /// Pushes the robot by `by` (world frame, m) during the run, as a
    /// `push` event does: swept, stopping short of the first obstacle on
    /// the way; the controller is not told. The robot then senses again.
    /// Does nothing once the run has finished.
    ///
    /// # Errors
    /// A `by` that is not finite or beyond the format's coordinate limit
    /// (the field is named `by`); nothing changes then.
    pub fn push_robot(&mut self, by: [f64; 2]) -> Result<(), ScenarioError> {
        check_vector("by", by)?;
        if self.status != Status::Running {
            return Ok(());
        }
        let radius = self.scenario.robot.radius;
        self.position = self.world.push(self.position, point(by).coords, radius).0;
        self.sense();
        Ok(())
    }

    /// Replaces obstacle `index` of the scenario (its shape as at `t = 0`
    /// and its motion) *without* resetting the run: from the next step
    /// the robot meets the new obstacle, at the pose its motion gives at
    /// the current time. The scenario keeps the edit ([`Simulation::reset`]
    /// starts from it). Obstacles that events add cannot be edited.
    ///
    /// # Errors
    /// An index that is not one of the scenario's obstacles, or the new
    /// obstacle's validation error (fields named `obstacles[index]…`);
    /// nothing changes then.
    pub fn set_obstacle(
        &mut self,
        index: usize,
        obstacle: ObstacleEntry,
    ) -> Result<(), ScenarioError> {
        self.edit_obstacle(index, obstacle, None)
    }

    /// [`Simulation::set_obstacle`], logging the edit (for
    /// [`Simulation::obstacle_at`]) once it is accepted: as the drag by
    /// `shift` when it is one, else as the replacement.
    fn edit_obstacle(
        &mut self,
        index: usize,
        obstacle: ObstacleEntry,
        shift: Option<Xy>,
    ) -> Result<(), ScenarioError> {
        let edited: Vec<usize> = self.edited.iter().map(|h| h.index).collect();
        if let Some(e) = self
            .scenario
            .obstacle_problems(index, &obstacle, &edited)
            .into_iter()
            .next()
        {
            return Err(e);
        }
        let history = match self.edited.iter().position(|h| h.index == index) {
            Some(k) => &mut self.edited[k],
            None => {
                let Some(shape) = self.scenario.obstacles.get(index) else {
                    return Err(self.scenario.no_obstacle(index));
                };
                let start = ObstacleEntry {
                    shape: shape.clone(),
                    motion: self.scenario.motion(index).cloned(),
                };
                self.edited.push(History {
                    index,
                    start,
                    edits: Vec::new(),
                    pending: 0,
                });
                let last = self.edited.len() - 1;
                &mut self.edited[last]
            }
        };
        history.log(self.steps, shift, &obstacle);
        let ObstacleEntry { shape, motion } = obstacle;
        self.world
            .replace_obstacle(index, &shape, motion.as_ref(), self.time());
        if let Some(slot) = self.scenario.obstacles.get_mut(index) {
            *slot = shape;
        }
        if self.scenario.motions.len() <= index && motion.is_some() {
            self.scenario.motions.resize(index + 1, None);
        }
        if let Some(slot) = self.scenario.motions.get_mut(index) {
            *slot = motion;
        }
        while self.scenario.motions.last().is_some_and(Option::is_none) {
            self.scenario.motions.pop();
        }
        self.sense();
        Ok(())
    }

    /// Moves obstacle `index` by `by` (world frame, m) without resetting
    /// the run, so that where it is *now* moves by `by` (what a drag
    /// does): its shape and its motion's waypoints or centre of rotation
    /// are translated (for a linear bounce, along the leg it is on, and no
    /// farther than its box allows). As [`Simulation::set_obstacle`]
    /// otherwise.
    ///
    /// # Errors
    /// As [`Simulation::set_obstacle`], and a `by` that is not finite
    /// (named `by`).
    pub fn move_obstacle(&mut self, index: usize, by: [f64; 2]) -> Result<(), ScenarioError> {
        check_vector("by", by)?;
        let Some(shape) = self.scenario.obstacles.get(index) else {
            return Err(self.scenario.no_obstacle(index));
        };
        let motion = self.scenario.motion(index).cloned();
        let shift = match &motion {
            Some(m @ Motion::Linear { .. }) => {
                moves::linear_drag(m, shape, self.scenario.bounds.as_ref(), self.time(), by)
            }
            _ => by,
        };
        let entry = ObstacleEntry {
            shape: moves::translated(shape, shift),
            motion: motion.map(|m| m.translated(shift)),
        };
        // A drag is logged as its shift, replayed exactly as done here.
        self.edit_obstacle(index, entry, Some(shift))
    }

    /// Obstacle `index` as it was at recorded step `step` of this run (as
    /// [`Simulation::obstacles_now`] gives it then): its shape and motion
    /// in force at that step (live edits made after the step's sample are
    /// undone), at its motion's pose at `step · dt`, `None` while absent
    /// (an event added it later or removed it before). Motions are
    /// functions of time, so nothing per step is recorded: only the
    /// events that fired and the edits (several at one step as the last
    /// left the obstacle). A `step` past the current one gives the
    /// obstacle now (edits made since the current step's sample too); an
    /// `index` past the end, `None`.
    pub fn obstacle_at(&self, index: usize, step: u64) -> Option<Obstacle> {
        // Edits apply from the sample after theirs; the pose and the events
        // are those of the step, at most the current one.
        let edits_before = step;
        let step = step.min(self.steps);
        let now = self.world.obstacles().get(index)?;
        // Present at the start: the scenario's own obstacles, not those events add.
        let mut present = index < self.scenario.obstacles.len();
        for c in &self.changes {
            if let Change::Presence {
                step: k,
                index: i,
                present: p,
            } = *c
            {
                if i == index && k <= step {
                    present = p;
                }
            }
        }
        if !present {
            return None;
        }
        let (shape, motion) = match self.edited.iter().find(|h| h.index == index) {
            Some(history) => {
                let entry = history.at(edits_before);
                (entry.shape, entry.motion)
            }
            None => (now.clone(), self.world.motion(index).cloned()),
        };
        let Some(motion) = motion else {
            return Some(shape);
        };
        let (lo, hi) = moves::shape_box(&shape);
        let pose = Track::new(&motion, lo, hi, self.scenario.bounds.as_ref())
            .pose(step as f64 * self.scenario.dt);
        Some(if pose.is_identity() {
            shape
        } else {
            moves::posed(&shape, &pose)
        })
    }

    /// Every obstacle as at recorded step `step` ([`Simulation::obstacle_at`]),
    /// one entry per index as in [`Simulation::obstacles_now`].
    pub fn obstacles_at(&self, step: u64) -> Vec<Option<Obstacle>> {
        (0..self.world.obstacles().len())
            .map(|i| self.obstacle_at(i, step))
            .collect()
    }

    /// The goal as it was at recorded step `step` (world frame, m): the
    /// scenario's, or where the last `move_goal` event fired by then put
    /// it. A `step` past the current one gives the goal now.
    pub fn goal_at(&self, step: u64) -> Point2<f64> {
        let mut goal = point(self.scenario.goal);
        for c in &self.changes {
            if let Change::Goal { step: k, to } = *c {
                if k <= step {
                    goal = point(to);
                }
            }
        }
        goal
    }

    /// The path of obstacle `index` over one period of its motion, for
    /// drawing (see [`World::motion_path`]), or `None` for an obstacle that
    /// does not move.
    pub fn motion_path(&self, index: usize) -> Option<Vec<f64>> {
        self.world.motion_path(index, MOTION_PATH_POINTS)
    }

    /// Replaces the whole scenario (same algorithm), then resets.
    ///
    /// # Errors
    /// The validation error of the new scenario; the old state is kept.
    pub fn set_scenario(&mut self, scenario: &Scenario) -> Result<(), ScenarioError> {
        self.replace(scenario.clone())
    }
}

/// The longest move (m) that provably leaves [`World::first_contact`] at
/// 1 for a disc of `radius` (m) at `position` whose centre is `clearance`
/// (m) from the nearest obstacle: every point of a shorter move is farther
/// than `radius` plus twice [`TOUCH_TOLERANCE`] from every obstacle, so no
/// capsule is touched or entered along it (the margin also covers the
/// rounding of the test, relative to the coordinates' size). Negative when
/// the disc is already that close, and NaN-safe (a NaN gives a NaN, which
/// no move length is below).
pub fn free_move(clearance: f64, radius: f64, position: Point2<f64>) -> f64 {
    let scale = position.x.abs() + position.y.abs() + 1.0;
    clearance - radius - 2.0 * TOUCH_TOLERANCE - 1e-12 * scale
}

/// Most points of a [`Simulation::motion_path`] drawing.
pub const MOTION_PATH_POINTS: usize = 256;

/// A finite vector within the format's coordinate limit, or an error
/// naming `field`.
fn check_vector(field: &str, v: [f64; 2]) -> Result<(), ScenarioError> {
    for x in v {
        check_coordinate(field, x)?;
    }
    Ok(())
}

/// A coordinate or shift `x` (m) given as `field`: finite and within the
/// format's coordinate limit.
pub(crate) fn check_coordinate(field: &str, x: f64) -> Result<(), ScenarioError> {
    if !x.is_finite() {
        return Err(ScenarioError::NotFinite {
            field: field.to_owned(),
        });
    }
    if x.abs() > crate::scenario::limits::MAX_COORDINATE {
        return Err(ScenarioError::OutOfRange {
            field: field.to_owned(),
            problem: "coordinates must be within ±1e6 m".to_owned(),
            value: x,
        });
    }
    Ok(())
}

/// Wraps an angle into (−π, π] (rad).
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut w = a % two_pi;
    if w <= -std::f64::consts::PI {
        w += two_pi;
    } else if w > std::f64::consts::PI {
        w -= two_pi;
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simulations_can_move_between_threads() {
        fn assert_send<T: Send>() {}
        assert_send::<Simulation>();
        assert_send::<Outcome>();
    }

    #[test]
    #[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
    fn telemetry_without_the_recorder_is_the_recorded_telemetry() {
        let scenario = crate::scenario::presets::default_scenario("office").unwrap();
        for algorithm in Algorithm::ALL {
            let mut on = Simulation::new(&scenario, algorithm).unwrap();
            let mut off = Simulation::new(&scenario, algorithm).unwrap();
            off.set_recording(false);
            assert!(off.telemetry().iter().all(|v| v.is_nan()), "{algorithm:?}");
            for _ in 0..300 {
                on.step();
                off.step();
                let bits = |v: Vec<f64>| v.into_iter().map(f64::to_bits).collect::<Vec<_>>();
                let last = on.recorder().len() - 1;
                let recorded: Vec<f64> = (0..on.channels().len())
                    .map(|i| on.recorder().channel(i)[last])
                    .collect();
                assert_eq!(bits(off.telemetry()), bits(recorded), "{algorithm:?}");
                assert_eq!(off.position(), on.position());
            }
            off.reset();
            assert!(off.telemetry().iter().all(|v| v.is_nan()), "{algorithm:?}");
        }
    }

    /// Repeated live edits keep one logged replacement per step (and the
    /// drags after it), however many there were (10,000 at one step of a
    /// 1,990-vertex polygon were 10,000 copies of it, 316 MB), and a long
    /// drag of a large shape is logged as a replacement often enough that a
    /// replay translates at most [`REPLAY_BUDGET`] vertices.
    #[test]
    #[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
    fn repeated_edits_are_logged_once_per_step() {
        let ring = |dx: f64| Obstacle::Polygon {
            points: (0..1990)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / 1990.0;
                    [5.0 + dx + math::cos(a), 5.0 + math::sin(a)]
                })
                .collect(),
        };
        let mut scenario = Scenario::new([0.0, 0.0], [-9.0, 9.0]);
        scenario.obstacles = vec![
            ring(0.0),
            Obstacle::Circle {
                center: [-5.0, 0.0],
                radius: 0.5,
            },
        ];
        let mut sim = Simulation::new(&scenario, Algorithm::MuNav).unwrap();
        let edits = |sim: &Simulation, i: usize| {
            sim.edited
                .iter()
                .find(|h| h.index == i)
                .map_or(0, |h| h.edits.len())
        };
        for k in 0..100 {
            let entry = ObstacleEntry {
                shape: ring(0.001 * f64::from(k % 7)),
                motion: None,
            };
            sim.set_obstacle(0, entry).unwrap();
            sim.move_obstacle(0, [0.001, 0.0]).unwrap();
            sim.move_obstacle(1, [0.0, 0.001]).unwrap();
        }
        // The polygon: the last replacement and the drag after it (a shift,
        // not a copy); the disc: one replacement.
        assert_eq!((edits(&sim, 0), edits(&sim, 1)), (2, 1));
        let mut replacements = 0;
        for _ in 0..140 {
            sim.step();
            sim.move_obstacle(0, [0.001, 0.0]).unwrap();
            sim.move_obstacle(1, [0.0, 0.001]).unwrap();
            let history = &sim.edited[0];
            if matches!(history.edits.last(), Some((_, Edit::Replace(_)))) {
                replacements += 1;
            }
            let since = history.edits.iter().rev();
            let drags = since
                .take_while(|(_, e)| matches!(e, Edit::Move(_)))
                .count();
            assert!(drags * 1990 <= REPLAY_BUDGET, "{drags} drags to replay");
        }
        assert_eq!(sim.status(), Status::Running);
        assert_eq!((edits(&sim, 0), edits(&sim, 1)), (142, 141));
        // The first after 64 drags (one was logged at step 0), then every 66th.
        assert_eq!(replacements, 2);
        assert!(matches!(
            sim.edited[1].edits.last(),
            Some((_, Edit::Move(_)))
        ));
        // A drag's record is small, however large an entry is.
        assert!(std::mem::size_of::<(u64, Edit)>() <= 32);
    }

    /// A large grid dragged several times a step (a run paced slowly, a
    /// worker taking queued drags between slices) is logged as its shifts,
    /// not copied (its cells) at every step edited twice; a disc dragged
    /// as often keeps one replacement a step (a copy of it is smaller
    /// than its shifts). Replay gives every step's world.
    #[test]
    #[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
    fn drags_at_one_step_are_logged_as_shifts_while_smaller_than_a_copy() {
        let mut occupancy = crate::world::occupancy::Occupancy::new(256, 256).unwrap();
        for k in 0..256 {
            occupancy.set(k, (k * 7) % 256, true);
        }
        let mut scenario = Scenario::new([0.0, 0.0], [-9.0, 9.0]);
        scenario.obstacles = vec![
            Obstacle::grid([2.0, 2.0], 0.01, &occupancy),
            Obstacle::Circle {
                center: [-5.0, 0.0],
                radius: 0.5,
            },
        ];
        let mut sim = Simulation::new(&scenario, Algorithm::MuNav).unwrap();
        let mut seen = vec![sim.obstacles_now()];
        for _ in 0..20 {
            for _ in 0..5 {
                sim.move_obstacle(0, [0.001, 0.0003]).unwrap();
                sim.move_obstacle(1, [0.0, 0.001]).unwrap();
            }
            sim.step();
            seen.push(sim.obstacles_now());
        }
        assert_eq!(sim.status(), Status::Running);
        let grid = &sim.edited[0].edits;
        assert_eq!(grid.len(), 100);
        assert!(grid.iter().all(|(_, e)| matches!(e, Edit::Move(_))));
        assert_eq!(sim.edited[1].edits.len(), 20);
        for (k, obstacles) in seen.iter().enumerate() {
            assert_eq!(&sim.obstacles_at(k as u64), obstacles, "step {k}");
        }
    }

    #[test]
    fn wrap_angle_stays_in_half_open_interval() {
        use std::f64::consts::PI;
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-7.0 * PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert_eq!(wrap_angle(0.25), 0.25);
    }

    #[test]
    fn recorder_decimates_to_a_power_of_two_stride() {
        let mut r = Recorder::new(&["a"]);
        let total = 3 * RECORDER_CAPACITY as u64;
        for step in 0..=total {
            r.record(step, Point2::new(step as f64, 0.0), &[step as f64], false);
        }
        assert!(r.len() <= RECORDER_CAPACITY);
        assert_eq!(r.stride(), 4);
        assert_eq!(r.len(), (total / 4 + 1) as usize);
        for (i, &s) in r.steps().iter().enumerate() {
            assert_eq!(s, (4 * i) as f64);
            assert_eq!(r.channel(0)[i], s);
            assert_eq!(r.trajectory()[2 * i], s);
        }
        // A final state off the stride is still recorded, once.
        r.record(total + 1, Point2::new(0.0, 0.0), &[0.0], true);
        r.record(total + 1, Point2::new(0.0, 0.0), &[0.0], true);
        assert_eq!(r.steps().last(), Some(&((total + 1) as f64)));
        assert_eq!(r.steps().len(), (total / 4 + 2) as usize);
        assert!(r.channel(5).is_empty());
        assert_eq!(r.channel_by_name("b"), None);
    }

    #[test]
    fn recorder_buffers_stay_within_capacity_and_are_reused() {
        let fill = |r: &mut Recorder, total: u64| {
            for step in 0..=total {
                let v = step as f64;
                r.record(step, Point2::new(v, -v), &[v, 2.0 * v], step == total);
            }
        };
        let total = 2 * RECORDER_CAPACITY as u64 + 77;
        let mut fresh = Recorder::new(&["a", "b"]);
        fill(&mut fresh, total);
        let mut reused = Recorder::new(&["a", "b"]);
        fill(&mut reused, 5_000);
        reused.clear(&["a", "b"]);
        assert!(reused.is_empty() && reused.stride() == 1);
        assert!(
            reused.steps.capacity() >= 5_000,
            "memory kept for the next run"
        );
        fill(&mut reused, total);
        for r in [&fresh, &reused] {
            assert!(r.steps.capacity() <= RECORDER_CAPACITY);
            assert!(r.trajectory.capacity() <= 2 * RECORDER_CAPACITY);
            assert!(r.channels.iter().all(|c| c.capacity() <= RECORDER_CAPACITY));
        }
        assert_eq!(reused.stride(), fresh.stride());
        assert_eq!(reused.steps(), fresh.steps());
        assert_eq!(reused.trajectory(), fresh.trajectory());
        assert_eq!(reused.channel(1), fresh.channel(1));
        // Other channel names: the recorder is rebuilt for them.
        reused.clear(&["c"]);
        assert_eq!(reused.channel_names(), &["c"]);
        assert!(reused.channel(1).is_empty());
    }
}
