//! The scenario format (JSON, through serde) and its validation.
//!
//! ```json
//! { "version": 1,
//!   "start": [x, y], "goal": [x, y],
//!   "bounds": { "min": [x, y], "max": [x, y] },
//!   "obstacles": [ { "type": "polygon", "points": [[x, y], ...] },
//!                  { "type": "circle", "center": [x, y], "radius": r },
//!                  { "type": "rect", "min": [x, y], "max": [x, y] },
//!                  { "type": "wall", "points": [[x, y], ...], "thickness": w } ],
//!   "robot":  { "radius": r, "speed": v },
//!   "sensor": { "range": m, "bearing_noise": rad, "range_noise": m, "dropout": p },
//!   "dt": s, "seed": n, "max_steps": n }
//! ```
//!
//! Units are metres, seconds and radians, all in the world frame.

use serde::{Deserialize, Serialize};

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
