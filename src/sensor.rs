//! What the robot senses, in its own frame, and the sensor noise model.
//!
//! The paper's robot knows two things (section III, Definition 1): the unit
//! vector `g` towards the goal and the vector `r` to the closest obstacle
//! point when it lies within the sensing range ρmax. Both live in the robot
//! frame F_R: origin at the robot's centre, x axis along the current
//! direction of motion, y axis 90° counter-clockwise from it.

use crate::math;
use nalgebra::Vector2;

/// One step's sensor reading. Holds no position, no heading and no map: a
/// controller that sees only a `Percept` cannot localise itself.
#[derive(Clone, Debug, PartialEq)]
pub struct Percept {
    /// Unit vector towards the goal, robot frame F_R (the goal's bearing;
    /// nothing about its distance).
    pub goal_bearing: Vector2<f64>,
    /// Vector from the robot's centre to the closest obstacle point, robot
    /// frame F_R (m), when that point is within the sensing range and the
    /// reading was not dropped; `None` otherwise.
    pub obstacle: Option<Vector2<f64>>,
}

use nalgebra::Point2;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::world::{ClosestHint, World};

/// Smallest obstacle range (m) a noisy reading can report: range noise is
/// clamped here so the reported vector never vanishes or flips.
pub const MIN_NOISY_RANGE: f64 = 1e-6;

/// The noise-free truth behind a [`Percept`], for the simulation's
/// bookkeeping (never given to a controller).
#[derive(Clone, Debug, PartialEq)]
pub struct Reading {
    /// What the controller is given.
    pub percept: Percept,
    /// True distance (m) from the robot's centre to the closest obstacle
    /// point when it is within the sensing range (whether or not the
    /// reading was dropped or perturbed); `None` beyond the range.
    pub true_distance: Option<f64>,
}

/// The range sensor and the goal-bearing sensor, and their noise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorConfig {
    /// Sensing range ρmax of the closest-obstacle sensor (m), measured from
    /// the robot's centre, > 0.
    pub range: f64,
    /// Standard deviation of Gaussian noise on the goal bearing (rad), ≥ 0.
    pub bearing_noise: f64,
    /// Standard deviation of Gaussian noise on the obstacle range (m), ≥ 0.
    pub range_noise: f64,
    /// Probability in [0, 1] that the obstacle reading is lost at a step.
    pub dropout: f64,
}

impl Default for SensorConfig {
    fn default() -> Self {
        SensorConfig {
            range: 1.0,
            bearing_noise: 0.0,
            range_noise: 0.0,
            dropout: 0.0,
        }
    }
}

/// The robot's two sensors and their noise (from [`SensorConfig`]).
///
/// Noise model, applied in this order at every call:
/// 1. goal bearing: the true bearing angle plus a draw from
///    `N(0, bearing_noise²)` (rad);
/// 2. obstacle dropout: if the closest obstacle point is within `range`,
///    the reading is lost with probability `dropout` (one uniform draw);
/// 3. obstacle range: a kept reading's vector is scaled so that its length
///    is the true distance plus a draw from `N(0, range_noise²)` (m),
///    clamped to at least [`MIN_NOISY_RANGE`]; its direction is exact.
///
/// A normal draw is [`crate::math::standard_normal`] (Box–Muller on two
/// uniform draws, the same on every target) times the standard deviation.
/// A draw is made only when its standard deviation or probability is > 0
/// (and, for 2 and 3, only when an obstacle is within range), so a
/// noise-free sensor consumes no random numbers and runs with and without
/// noise share the rest of the generator's stream. Whether an obstacle is
/// within range is decided on the true distance.
#[derive(Clone, Copy, Debug)]
pub struct SensorModel {
    range: f64,
    /// Standard deviation of the bearing noise (rad), when > 0.
    bearing: Option<f64>,
    /// Standard deviation of the range noise (m), when > 0.
    range_noise: Option<f64>,
    dropout: f64,
}

impl SensorModel {
    /// Builds the model. Standard deviations that are not finite and > 0
    /// (e.g. a zero, which is the default) disable that noise; `dropout` is
    /// clamped to [0, 1] (NaN counts as 0). The configuration is validated
    /// with the scenario, so these fallbacks only keep this from panicking.
    pub fn new(config: &SensorConfig) -> SensorModel {
        let normal = |std: f64| (std.is_finite() && std > 0.0).then_some(std);
        SensorModel {
            range: config.range,
            bearing: normal(config.bearing_noise),
            range_noise: normal(config.range_noise),
            dropout: if config.dropout.is_nan() {
                0.0
            } else {
                config.dropout.clamp(0.0, 1.0)
            },
        }
    }

    /// Sensing range ρmax of the closest-obstacle sensor (m).
    pub fn range(&self) -> f64 {
        self.range
    }

    /// Senses from a robot at `position` (world frame, m) moving along
    /// `heading` (world frame, rad) towards `goal` (world frame, m). The
    /// percept is in F_R. At the goal itself the bearing is F_R's x axis.
    pub fn sense(
        &self,
        world: &World,
        position: Point2<f64>,
        heading: f64,
        goal: Point2<f64>,
        rng: &mut ChaCha8Rng,
    ) -> Percept {
        self.read(world, position, heading, goal, rng).percept
    }

    /// [`SensorModel::sense`] plus the noise-free obstacle distance.
    pub fn read(
        &self,
        world: &World,
        position: Point2<f64>,
        heading: f64,
        goal: Point2<f64>,
        rng: &mut ChaCha8Rng,
    ) -> Reading {
        let mut hint = ClosestHint::default();
        self.read_turned(
            world,
            position,
            math::sin_cos(heading),
            goal,
            &mut hint,
            rng,
        )
    }

    /// [`SensorModel::read`] for the heading given as its `(sin, cos)`
    /// (the simulation carries the direction of motion as a unit vector,
    /// not as an angle), and with the closest-obstacle query started from
    /// `hint` ([`World::closest_hinted`], whose answers do not depend on
    /// it).
    pub(crate) fn read_turned(
        &self,
        world: &World,
        position: Point2<f64>,
        heading: (f64, f64),
        goal: Point2<f64>,
        hint: &mut ClosestHint,
        rng: &mut ChaCha8Rng,
    ) -> Reading {
        let to_robot = |v: Vector2<f64>| math::unrotate_by(heading, v);
        // The unit vector to the goal in F_R (the bearing 0 at the goal),
        // turned by the bearing noise's angle.
        let g = to_robot(goal - position);
        let n = g.norm();
        let exact = if n > 0.0 { g / n } else { Vector2::x() };
        let goal_bearing = match &self.bearing {
            Some(sd) => math::rotate_by(math::sin_cos(sd * math::standard_normal(rng)), exact),
            None => exact,
        };

        let closest = world.closest_hinted(position, self.range, hint);
        let true_distance = closest.map(|c| c.distance);
        let obstacle = closest.and_then(|c| {
            if self.dropout > 0.0 && rng.random::<f64>() < self.dropout {
                return None;
            }
            let r = to_robot(c.point - position);
            let Some(n) = &self.range_noise else {
                return Some(r);
            };
            let noisy = (c.distance + n * math::standard_normal(rng)).max(MIN_NOISY_RANGE);
            let len = r.norm();
            Some(if len > 0.0 {
                r * (noisy / len)
            } else {
                // Touching (distance 0): the direction is unknown; report
                // straight ahead, the only direction the robot could have hit.
                Vector2::new(noisy, 0.0)
            })
        });
        Reading {
            percept: Percept {
                goal_bearing,
                obstacle,
            },
            true_distance,
        }
    }
}

/// Rays of a [`Scan`]: one every 10°.
pub const SCAN_RAYS: usize = 36;

/// Direction (F_R, unit) of ray `i` of `rays`: at angle `2π·i/rays`.
fn ray_direction(i: usize, rays: usize) -> Vector2<f64> {
    math::unit(std::f64::consts::TAU * i as f64 / rays as f64)
}

/// The [`SCAN_RAYS`] directions of [`ray_direction`], computed once: a
/// scan of TangentBug or DistBug took a sine and cosine per ray.
fn scan_directions() -> &'static [Vector2<f64>; SCAN_RAYS] {
    static DIRECTIONS: std::sync::OnceLock<[Vector2<f64>; SCAN_RAYS]> = std::sync::OnceLock::new();
    DIRECTIONS.get_or_init(|| std::array::from_fn(|i| ray_direction(i, SCAN_RAYS)))
}

/// A range scan in F_R, for the bug family's TangentBug, DistBug and the
/// wall follower (never given to µNav, whose input is a [`Percept`]).
///
/// Ray `i` points at angle `2π·i/N` from F_R's x axis (the direction of
/// motion), N = `ranges.len()`. Each entry is the distance (m) from the
/// robot's centre to the first obstacle point along the ray, or
/// `f64::INFINITY` when the ray meets nothing within the sensing range
/// (or its return was dropped). Noise as for the closest-obstacle reading:
/// each return is lost with probability `dropout` and a kept one is
/// perturbed by `N(0, range_noise²)`, clamped to at least
/// [`MIN_NOISY_RANGE`].
#[derive(Clone, Debug, PartialEq)]
pub struct Scan {
    /// Range of each ray (m), `INFINITY` for no return; empty when only
    /// [`Scan::goal_range`] was measured.
    pub ranges: Vec<f64>,
    /// Range (m) of one more ray along the sensed goal bearing
    /// (`INFINITY` for no return): the free range `F` towards the goal.
    pub goal_range: f64,
}

impl Scan {
    /// Direction of ray `i` in F_R (unit).
    pub fn direction(&self, i: usize) -> Vector2<f64> {
        let n = self.ranges.len().max(1);
        match scan_directions().get(i) {
            Some(&u) if n == SCAN_RAYS => u,
            _ => ray_direction(i, n),
        }
    }
}

impl SensorModel {
    /// Scans from a robot at `position` moving along `heading` (world
    /// frame): `rays` rays (0 for only the goal ray) plus the ray along
    /// `goal_bearing` (F_R, unit, as sensed). See [`Scan`] for the noise.
    pub fn scan(
        &self,
        world: &World,
        position: Point2<f64>,
        heading: f64,
        goal_bearing: Vector2<f64>,
        rays: usize,
        rng: &mut ChaCha8Rng,
    ) -> Scan {
        // One sine and cosine of the heading for every ray (`rotate` by the
        // angle, to the last bit).
        let turn = math::sin_cos(heading);
        let end = |u: Vector2<f64>| position + math::rotate_by(turn, u * self.range);
        let goal_end = end(goal_bearing.try_normalize(0.0).unwrap_or_else(Vector2::x));
        // A return from the move's fraction `t` to the first contact, with
        // the noise's draws (rays in order, the goal ray last).
        let mut range = |t: f64| {
            if t >= 1.0 {
                return f64::INFINITY;
            }
            if self.dropout > 0.0 && rng.random::<f64>() < self.dropout {
                return f64::INFINITY;
            }
            let d = t * self.range;
            match &self.range_noise {
                Some(n) => (d + n * math::standard_normal(rng)).max(MIN_NOISY_RANGE),
                None => d,
            }
        };
        if rays == 0 {
            let goal_range = range(world.first_contact(position, goal_end, 0.0));
            return Scan {
                ranges: Vec::new(),
                goal_range,
            };
        }
        let mut ends = Vec::with_capacity(rays + 1);
        if rays == SCAN_RAYS {
            ends.extend(scan_directions().iter().map(|&u| end(u)));
        } else {
            ends.extend((0..rays).map(|i| end(ray_direction(i, rays))));
        }
        ends.push(goal_end);
        let mut ranges = Vec::with_capacity(ends.len());
        world.first_contacts(position, &ends, 0.0, &mut ranges);
        for r in &mut ranges {
            *r = range(*r);
        }
        let goal_range = ranges.pop().unwrap_or(f64::INFINITY);
        Scan { ranges, goal_range }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::Obstacle;
    use rand::SeedableRng;

    fn wall_world() -> World {
        // The face x = 0.5 is the closest obstacle to the origin.
        World::new(
            &[Obstacle::Rect {
                min: [0.5, -2.0],
                max: [1.0, 2.0],
            }],
            None,
        )
    }

    fn config(bearing: f64, range: f64, dropout: f64) -> SensorConfig {
        SensorConfig {
            range: 1.0,
            bearing_noise: bearing,
            range_noise: range,
            dropout,
        }
    }

    #[test]
    fn readings_are_in_the_robot_frame() {
        let model = SensorModel::new(&config(0.0, 0.0, 0.0));
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        // Heading +y: the world's +x is F_R's −y.
        let p = model.sense(
            &wall_world(),
            Point2::origin(),
            std::f64::consts::FRAC_PI_2,
            Point2::new(3.0, 0.0),
            &mut rng,
        );
        assert!((p.goal_bearing - Vector2::new(0.0, -1.0)).norm() < 1e-12);
        let r = p.obstacle.unwrap_or_default();
        assert!((r - Vector2::new(0.0, -0.5)).norm() < 1e-12, "{r}");
    }

    #[test]
    fn nothing_beyond_range() {
        let model = SensorModel::new(&config(0.0, 0.0, 0.0));
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let r = model.read(
            &wall_world(),
            Point2::new(-0.6, 0.0),
            0.0,
            Point2::new(-3.0, 0.0),
            &mut rng,
        );
        assert_eq!(r.percept.obstacle, None);
        assert_eq!(r.true_distance, None);
        assert!((r.percept.goal_bearing - Vector2::new(-1.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn noise_free_sensing_draws_no_random_numbers() {
        let model = SensorModel::new(&config(0.0, 0.0, 0.0));
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let fresh = rng.clone();
        model.sense(
            &wall_world(),
            Point2::origin(),
            0.0,
            Point2::new(0.0, 3.0),
            &mut rng,
        );
        assert_eq!(rng, fresh);
    }

    #[test]
    fn full_dropout_loses_the_obstacle_but_keeps_the_truth() {
        let model = SensorModel::new(&config(0.0, 0.0, 1.0));
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let r = model.read(
            &wall_world(),
            Point2::origin(),
            0.0,
            Point2::new(0.0, 3.0),
            &mut rng,
        );
        assert_eq!(r.percept.obstacle, None);
        assert_eq!(r.true_distance, Some(0.5));
    }

    #[test]
    fn noise_has_the_configured_spread_and_keeps_directions() {
        let model = SensorModel::new(&config(0.1, 0.05, 0.2));
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let n = 4_000;
        let (mut kept, mut sum, mut sum2, mut bearing2) = (0, 0.0, 0.0, 0.0);
        for _ in 0..n {
            let p = model.sense(
                &wall_world(),
                Point2::origin(),
                0.0,
                Point2::new(3.0, 0.0),
                &mut rng,
            );
            let b = math::atan2(p.goal_bearing.y, p.goal_bearing.x);
            bearing2 += b * b;
            assert!((p.goal_bearing.norm() - 1.0).abs() < 1e-12);
            if let Some(r) = p.obstacle {
                kept += 1;
                assert!(r.y.abs() < 1e-12 && r.x > 0.0);
                sum += r.x - 0.5;
                sum2 += (r.x - 0.5) * (r.x - 0.5);
            }
        }
        let kept_f = f64::from(kept);
        let dropped = 1.0 - kept_f / f64::from(n);
        assert!((dropped - 0.2).abs() < 0.03, "dropout {dropped}");
        assert!((sum / kept_f).abs() < 0.005, "range bias");
        assert!(((sum2 / kept_f).sqrt() - 0.05).abs() < 0.005, "range std");
        let bearing_std = (bearing2 / f64::from(n)).sqrt();
        assert!(
            (bearing_std - 0.1).abs() < 0.01,
            "bearing std {bearing_std}"
        );
    }
}
