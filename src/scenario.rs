//! The scenario format (JSON, through serde) and its validation.
//!
//! ```json
//! { "version": 1,
//!   "start": [x, y], "goal": [x, y],
//!   "bounds": { "min": [x, y], "max": [x, y] },
//!   "obstacles": [ { "type": "polygon", "points": [[x, y], ...] },
//!                  { "type": "circle", "center": [x, y], "radius": r },
//!                  { "type": "rect", "min": [x, y], "max": [x, y] },
//!                  { "type": "wall", "points": [[x, y], ...], "thickness": w },
//!                  { "type": "grid", "origin": [x, y], "resolution": m,
//!                    "width": w, "height": h, "cells": "base64 bitset" } ],
//!   "robot":  { "radius": r, "speed": v },
//!   "sensor": { "range": m, "bearing_noise": rad, "range_noise": m, "dropout": p },
//!   "dt": s, "seed": n, "max_steps": n }
//! ```
//!
//! Units are metres, seconds and radians, all in the world frame. The
//! `grid` obstacle (an occupancy grid) and its cell encoding are described
//! in [`crate::grid`].

use nalgebra::Point2;
use serde::{Deserialize, Serialize};

use crate::error::ScenarioError;
use crate::geometry;
use crate::grid::{self, Occupancy};
use crate::world::World;

/// The only scenario format version this crate reads and writes.
pub const FORMAT_VERSION: u32 = 1;

/// A point or vector `[x, y]` in the world frame (m), as it appears in JSON.
pub type Xy = [f64; 2];

/// An axis-aligned rectangle, world frame (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: Xy,
    /// Upper-right corner.
    pub max: Xy,
}

/// One obstacle, world frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum Obstacle {
    /// A simple polygon: a closed ring of at least 3 vertices, either
    /// winding, not self-intersecting, non-zero area. The last vertex
    /// connects back to the first (do not repeat it).
    Polygon {
        /// Vertices (m).
        points: Vec<Xy>,
    },
    /// A disc.
    Circle {
        /// Centre (m).
        center: Xy,
        /// Radius (m), > 0.
        radius: f64,
    },
    /// An axis-aligned rectangle.
    Rect {
        /// Lower-left corner (m).
        min: Xy,
        /// Upper-right corner (m).
        max: Xy,
    },
    /// A thick polyline (what a user draws freehand): every point within
    /// `thickness / 2` of the polyline is inside.
    Wall {
        /// Polyline vertices (m), at least 1.
        points: Vec<Xy>,
        /// Full thickness (m), > 0.
        thickness: f64,
    },
    /// An occupancy grid: square cells, each occupied or free (see
    /// [`crate::grid`] for the encoding of `cells` and the row order).
    Grid {
        /// Lower-left corner of cell (0, 0) (m).
        origin: Xy,
        /// Side of a cell (m), > 0.
        resolution: f64,
        /// Number of columns, ≥ 1.
        width: u64,
        /// Number of rows, ≥ 1 (row 0 at the bottom).
        height: u64,
        /// The occupied cells: base64 of a row-major bitset.
        cells: String,
    },
}

impl Obstacle {
    /// A `grid` obstacle holding `occupancy`, cell (0, 0) at `origin` (m),
    /// cells `resolution` (m) wide.
    pub fn grid(origin: Xy, resolution: f64, occupancy: &Occupancy) -> Obstacle {
        Obstacle::Grid {
            origin,
            resolution,
            width: occupancy.width() as u64,
            height: occupancy.height() as u64,
            cells: occupancy.encode(),
        }
    }
}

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

/// The range sensor and the goal-bearing sensor, and their noise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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

/// A complete navigation problem. See the module docs for the JSON form.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Format version; must be [`FORMAT_VERSION`].
    pub version: u32,
    /// Robot start position (m).
    pub start: Xy,
    /// Goal position (m).
    pub goal: Xy,
    /// Optional arena; its walls are obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<Bounds>,
    /// Obstacles.
    #[serde(default)]
    pub obstacles: Vec<Obstacle>,
    /// Robot body and limits.
    #[serde(default)]
    pub robot: RobotConfig,
    /// Sensors and noise.
    #[serde(default)]
    pub sensor: SensorConfig,
    /// Fixed time step (s), > 0.
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Seed of the run's random generator (noise, µNav's K2).
    #[serde(default)]
    pub seed: u64,
    /// Step budget before the run ends with `timeout`.
    #[serde(default = "default_max_steps")]
    pub max_steps: u64,
    /// The goal counts as reached when the robot's centre is this close (m).
    #[serde(default = "default_goal_tolerance")]
    pub goal_tolerance: f64,
    /// µNav's parameters; `None` uses [`crate::munav::Params::default`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub munav: Option<crate::munav::Params>,
}

fn default_dt() -> f64 {
    0.05
}
fn default_max_steps() -> u64 {
    100_000
}
fn default_goal_tolerance() -> f64 {
    0.1
}

/// Smallest polygon area (relative to the square of its bounding-box
/// extent) that is not considered zero.
const ZERO_AREA_RELATIVE: f64 = 1e-12;

/// Collects the problems of one scenario, in document order.
struct Checker {
    problems: Vec<ScenarioError>,
}

impl Checker {
    fn push(&mut self, e: ScenarioError) {
        self.problems.push(e);
    }

    /// Pushes `NotFinite` if `v` is NaN or infinite; returns whether it is finite.
    fn finite(&mut self, field: &str, v: f64) -> bool {
        let ok = v.is_finite();
        if !ok {
            self.push(ScenarioError::NotFinite {
                field: field.to_owned(),
            });
        }
        ok
    }

    /// One `NotFinite` for the pair if either coordinate is not finite.
    fn finite_xy(&mut self, field: &str, v: Xy) -> bool {
        self.finite(field, if v[0].is_finite() { v[1] } else { v[0] })
    }

    fn finite_points(&mut self, field: &str, points: &[Xy]) -> bool {
        let mut ok = true;
        for (k, &q) in points.iter().enumerate() {
            ok &= self.finite_xy(&format!("{field}[{k}]"), q);
        }
        ok
    }

    fn range(&mut self, field: &str, v: f64, problem: &str, ok: impl Fn(f64) -> bool) -> bool {
        if !self.finite(field, v) {
            return false;
        }
        let good = ok(v);
        if !good {
            self.push(ScenarioError::OutOfRange {
                field: field.to_owned(),
                problem: problem.to_owned(),
                value: v,
            });
        }
        good
    }

    fn positive(&mut self, field: &str, v: f64) -> bool {
        self.range(field, v, "must be > 0", |v| v > 0.0)
    }

    fn non_negative(&mut self, field: &str, v: f64) -> bool {
        self.range(field, v, "must be ≥ 0", |v| v >= 0.0)
    }

    /// Checks a box; returns whether it is usable.
    fn boxed(&mut self, field: &str, min: Xy, max: Xy) -> bool {
        let finite = self.finite_xy(&format!("{field}.min"), min)
            & self.finite_xy(&format!("{field}.max"), max);
        if !finite {
            return false;
        }
        let ok = min[0] < max[0] && min[1] < max[1];
        if !ok {
            self.push(ScenarioError::InvertedBox {
                field: field.to_owned(),
            });
        }
        ok
    }

    fn polygon(&mut self, field: &str, points: &[Xy]) -> bool {
        if !self.finite_points(field, points) {
            return false;
        }
        if points.len() < 3 {
            self.push(ScenarioError::TooFewPoints {
                field: field.to_owned(),
                min: 3,
                got: points.len(),
            });
            return false;
        }
        let n = points.len();
        for k in 0..n {
            if points[k] == points[(k + 1) % n] {
                self.push(ScenarioError::RepeatedPoint {
                    field: field.to_owned(),
                    index: (k + 1) % n,
                });
                return false;
            }
        }
        let ring: Vec<Point2<f64>> = points.iter().map(|&q| geometry::point(q)).collect();
        // All vertices on one line: no area at all (checked before
        // self-intersection, which a collinear ring also is).
        let Some(&first) = ring.first() else {
            return false;
        };
        let far = ring
            .iter()
            .copied()
            .max_by(|a, b| {
                (a - first)
                    .norm_squared()
                    .total_cmp(&(b - first).norm_squared())
            })
            .unwrap_or(first);
        let scale2 = (far - first).norm_squared();
        let spread = ring
            .iter()
            .map(|&q| geometry::orient(first, far, q).abs())
            .fold(0.0, f64::max);
        if spread <= ZERO_AREA_RELATIVE * scale2 {
            self.push(ScenarioError::ZeroArea {
                field: field.to_owned(),
            });
            return false;
        }
        if let Some((first, second)) = geometry::polygon_self_intersection(&ring) {
            self.push(ScenarioError::SelfIntersecting {
                field: field.to_owned(),
                first,
                second,
            });
            return false;
        }
        if geometry::polygon_signed_area(&ring).abs() <= ZERO_AREA_RELATIVE * scale2 {
            self.push(ScenarioError::ZeroArea {
                field: field.to_owned(),
            });
            return false;
        }
        true
    }

    fn obstacle(&mut self, i: usize, obstacle: &Obstacle) -> bool {
        let field = format!("obstacles[{i}]");
        match obstacle {
            Obstacle::Polygon { points } => self.polygon(&format!("{field}.points"), points),
            Obstacle::Circle { center, radius } => {
                self.finite_xy(&format!("{field}.center"), *center)
                    & self.positive(&format!("{field}.radius"), *radius)
            }
            Obstacle::Rect { min, max } => self.boxed(&field, *min, *max),
            Obstacle::Wall { points, thickness } => {
                let pf = format!("{field}.points");
                let mut ok = self.finite_points(&pf, points);
                if points.is_empty() {
                    self.push(ScenarioError::TooFewPoints {
                        field: pf,
                        min: 1,
                        got: 0,
                    });
                    ok = false;
                }
                ok & self.positive(&format!("{field}.thickness"), *thickness)
            }
            Obstacle::Grid {
                origin,
                resolution,
                width,
                height,
                cells,
            } => {
                let mut ok = self.finite_xy(&format!("{field}.origin"), *origin)
                    & self.positive(&format!("{field}.resolution"), *resolution);
                if let Err(e) = Occupancy::decode(*width, *height, cells) {
                    self.push(ScenarioError::InvalidGrid {
                        field: format!("{field}.{}", e.field),
                        problem: e.problem,
                    });
                    ok = false;
                }
                if ok {
                    // The far corner must be a finite number too.
                    let far = [
                        origin[0] + *width as f64 * resolution,
                        origin[1] + *height as f64 * resolution,
                    ];
                    ok &= self.finite_xy(&format!("{field}.resolution"), far);
                }
                ok
            }
        }
    }

    /// Start or goal in an occupied cell of a grid obstacle (a clearer
    /// message than the generic one); returns whether one was found.
    fn occupied_cell(&mut self, field: &str, which: &str, p: Xy, obstacles: &[Obstacle]) -> bool {
        for (i, o) in obstacles.iter().enumerate() {
            let Obstacle::Grid {
                origin,
                resolution,
                width,
                height,
                cells,
            } = o
            else {
                continue;
            };
            let Ok(g) = Occupancy::decode(*width, *height, cells) else {
                continue;
            };
            if let Some((col, row)) = grid::cell_of(p, *origin, *resolution, g.width(), g.height())
            {
                if g.get(col, row) {
                    self.push(ScenarioError::InOccupiedCell {
                        field: field.to_owned(),
                        which: which.to_owned(),
                        obstacle: i,
                        col,
                        row,
                    });
                    return true;
                }
            }
        }
        false
    }

    /// Start or goal against the world: inside the arena, clear of every
    /// obstacle by more than the robot radius.
    fn placement(&mut self, field: &str, which: &str, p: Xy, world: &World, radius: f64) {
        let q = geometry::point(p);
        if let Some(b) = world.bounds() {
            let inside = q.x > b.min[0] && q.x < b.max[0] && q.y > b.min[1] && q.y < b.max[1];
            if !inside {
                self.push(ScenarioError::OutsideBounds {
                    field: field.to_owned(),
                });
                return;
            }
            let wall = (q.x - b.min[0])
                .min(b.max[0] - q.x)
                .min(q.y - b.min[1])
                .min(b.max[1] - q.y);
            if wall <= radius {
                self.push(ScenarioError::TooCloseToBounds {
                    field: field.to_owned(),
                    which: which.to_owned(),
                });
            }
        }
        if let Some(obstacle) = world.obstacle_near(q, radius) {
            self.push(ScenarioError::InsideObstacle {
                field: field.to_owned(),
                which: which.to_owned(),
                obstacle,
            });
        }
    }
}

/// `Malformed`, prefixed with the JSON path where deserialization failed.
fn malformed(path: &serde_path_to_error::Path, inner: &serde_json::Error) -> ScenarioError {
    let path = path.to_string();
    if path == "." {
        ScenarioError::Malformed(inner.to_string())
    } else {
        ScenarioError::Malformed(format!("{path}: {inner}"))
    }
}

/// `UnsupportedVersion` if `value` is an object whose `version` is a
/// non-negative integer other than [`FORMAT_VERSION`].
fn check_version(value: &serde_json::Value) -> Result<(), ScenarioError> {
    match value.get("version").and_then(serde_json::Value::as_u64) {
        Some(v) if v != u64::from(FORMAT_VERSION) => Err(ScenarioError::UnsupportedVersion(
            u32::try_from(v).unwrap_or(u32::MAX),
        )),
        _ => Ok(()),
    }
}

impl Scenario {
    /// A scenario from `start` to `goal` (world frame, m) with everything
    /// else at the format's defaults: no arena, no obstacles, default robot
    /// and sensor, `dt`, `seed`, `max_steps` and `goal_tolerance` as a JSON
    /// file that omits them. Not validated; change fields with struct
    /// update syntax (`Scenario { obstacles, ..Scenario::new(s, g) }`).
    pub fn new(start: Xy, goal: Xy) -> Scenario {
        Scenario {
            version: FORMAT_VERSION,
            start,
            goal,
            bounds: None,
            obstacles: Vec::new(),
            robot: RobotConfig::default(),
            sensor: SensorConfig::default(),
            dt: default_dt(),
            seed: 0,
            max_steps: default_max_steps(),
            goal_tolerance: default_goal_tolerance(),
            munav: None,
        }
    }

    /// Parses a scenario from JSON text and validates it
    /// ([`Scenario::validate`]).
    ///
    /// # Errors
    /// [`ScenarioError::Malformed`] for text that is not JSON or does not
    /// have the format's shape (the message starts with the JSON path where
    /// it went wrong), [`ScenarioError::UnsupportedVersion`] for a version
    /// other than [`FORMAT_VERSION`], and the first problem
    /// [`Scenario::problems`] finds otherwise.
    ///
    /// # Example
    ///
    /// ```
    /// use munav::{Scenario, ScenarioError};
    /// let s = Scenario::from_json(r#"{"version": 1, "start": [0, 0], "goal": [4, 0],
    ///     "obstacles": [{"type": "circle", "center": [2, 0], "radius": 0.5}]}"#)?;
    /// assert_eq!(s.obstacles.len(), 1);
    ///
    /// let bad = Scenario::from_json(r#"{"version": 1, "start": [0, 0], "goal": [4, 0],
    ///     "obstacles": [{"type": "circle", "center": [2, 0], "radius": -1}]}"#);
    /// let message = bad.unwrap_err().to_string();
    /// assert!(message.starts_with("obstacles[0].radius: must be > 0"));
    /// # Ok::<(), ScenarioError>(())
    /// ```
    pub fn from_json(text: &str) -> Result<Scenario, ScenarioError> {
        let mut de = serde_json::Deserializer::from_str(text);
        let parsed = serde_path_to_error::deserialize(&mut de)
            .map_err(|e| malformed(e.path(), e.inner()))
            .and_then(|s: Scenario| {
                de.end()
                    .map_err(|e| ScenarioError::Malformed(e.to_string()))?;
                Ok(s)
            });
        match parsed {
            Ok(scenario) => {
                scenario.validate()?;
                Ok(scenario)
            }
            Err(e) => {
                // A future format version is reported as such rather than as
                // a shape mismatch.
                if let Ok(value) = serde_json::from_str::<serde_json::Value>(text) {
                    check_version(&value)?;
                }
                Err(e)
            }
        }
    }

    /// Like [`Scenario::from_json`], from an already parsed JSON value (for
    /// example one that came from JavaScript).
    ///
    /// # Errors
    /// As [`Scenario::from_json`].
    pub fn from_value(value: serde_json::Value) -> Result<Scenario, ScenarioError> {
        check_version(&value)?;
        let scenario: Scenario =
            serde_path_to_error::deserialize(value).map_err(|e| malformed(e.path(), e.inner()))?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// The scenario as pretty-printed JSON. Non-finite numbers (which
    /// [`Scenario::validate`] rejects) are written as `null`.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// Checks every field; `Ok` when [`Scenario::problems`] is empty.
    ///
    /// # Errors
    /// The first problem found, in document order.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        match self.problems().into_iter().next() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Every problem of the scenario, in document order (empty when it is
    /// valid). Each error names the JSON path of the field at fault. The
    /// start and goal are checked against the obstacles only when all the
    /// obstacles and the bounds are themselves valid.
    pub fn problems(&self) -> Vec<ScenarioError> {
        let mut c = Checker {
            problems: Vec::new(),
        };
        if self.version != FORMAT_VERSION {
            c.push(ScenarioError::UnsupportedVersion(self.version));
        }
        let start_ok = c.finite_xy("start", self.start);
        let goal_ok = c.finite_xy("goal", self.goal);
        let mut world_ok = match &self.bounds {
            Some(b) => c.boxed("bounds", b.min, b.max),
            None => true,
        };
        for (i, obstacle) in self.obstacles.iter().enumerate() {
            world_ok &= c.obstacle(i, obstacle);
        }
        let radius_ok = c.positive("robot.radius", self.robot.radius);
        c.positive("robot.speed", self.robot.speed);
        if let Some(rate) = self.robot.max_turn_rate {
            c.positive("robot.max_turn_rate", rate);
        }
        c.positive("sensor.range", self.sensor.range);
        c.non_negative("sensor.bearing_noise", self.sensor.bearing_noise);
        c.non_negative("sensor.range_noise", self.sensor.range_noise);
        c.range(
            "sensor.dropout",
            self.sensor.dropout,
            "must be in [0, 1]",
            |v| (0.0..=1.0).contains(&v),
        );
        c.positive("dt", self.dt);
        if self.max_steps == 0 {
            c.push(ScenarioError::OutOfRange {
                field: "max_steps".to_owned(),
                problem: "must be ≥ 1".to_owned(),
                value: 0.0,
            });
        }
        c.positive("goal_tolerance", self.goal_tolerance);
        if let Some(Err(e)) = self.munav.as_ref().map(crate::munav::Params::validate) {
            c.push(e);
        }
        if world_ok {
            let world = World::from_scenario(self);
            let radius = if radius_ok { self.robot.radius } else { 0.0 };
            if start_ok && !c.occupied_cell("start", "start position", self.start, &self.obstacles)
            {
                c.placement("start", "start position", self.start, &world, radius);
            }
            if goal_ok && !c.occupied_cell("goal", "goal", self.goal, &self.obstacles) {
                c.placement("goal", "goal", self.goal, &world, radius);
            }
        }
        c.problems
    }

    /// The start position as a point (m, world frame).
    pub fn start_point(&self) -> Point2<f64> {
        geometry::point(self.start)
    }

    /// The goal position as a point (m, world frame).
    pub fn goal_point(&self) -> Point2<f64> {
        geometry::point(self.goal)
    }
}
