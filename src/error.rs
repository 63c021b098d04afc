//! Typed errors for everything a user can supply: scenarios, parameters,
//! algorithm names. Each message names the offending field (a JSON path such
//! as `obstacles[2].points`) and the problem.

use thiserror::Error;

/// Why a scenario, a parameter set or a request was refused.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ScenarioError {
    /// The text is not valid JSON or does not match the format's shape
    /// (missing field, wrong type, unknown field or obstacle type).
    #[error("malformed scenario: {0}")]
    Malformed(String),
    /// `version` is not one this crate reads.
    #[error("version: unsupported scenario version {0} (expected 1)")]
    UnsupportedVersion(u32),
    /// A number is NaN or infinite.
    #[error("{field}: must be a finite number")]
    NotFinite {
        /// JSON path of the field.
        field: String,
    },
    /// A length, radius, thickness, speed or time step that must be > 0 (or ≥ 0) is not.
    #[error("{field}: {problem} (got {value})")]
    OutOfRange {
        /// JSON path of the field.
        field: String,
        /// What was expected, e.g. "must be > 0".
        problem: String,
        /// The value supplied.
        value: f64,
    },
    /// A polygon or wall has too few points.
    #[error("{field}: needs at least {min} points, got {got}")]
    TooFewPoints {
        /// JSON path of the points field.
        field: String,
        /// Least number accepted.
        min: usize,
        /// Number supplied.
        got: usize,
    },
    /// A polygon encloses no area (collinear or repeated vertices).
    #[error("{field}: polygon has zero area")]
    ZeroArea {
        /// JSON path of the points field.
        field: String,
    },
    /// Two non-adjacent edges of a polygon cross or touch.
    #[error("{field}: polygon intersects itself (edges {first} and {second} cross)")]
    SelfIntersecting {
        /// JSON path of the points field.
        field: String,
        /// Index of the first crossing edge (edge i joins vertex i to i+1).
        first: usize,
        /// Index of the second crossing edge.
        second: usize,
    },
    /// A rectangle or bounds whose `min` is not below `max` on both axes.
    #[error("{field}: min must be smaller than max on both axes")]
    InvertedBox {
        /// JSON path of the box.
        field: String,
    },
    /// The start or goal is inside an obstacle (or closer to one than the robot's radius).
    #[error(
        "{field}: {which} is inside obstacle {obstacle} (or closer to it than the robot radius)"
    )]
    InsideObstacle {
        /// `start` or `goal`.
        field: String,
        /// Human-readable name of the point ("start position", "goal").
        which: String,
        /// Index into `obstacles`.
        obstacle: usize,
    },
    /// The start or goal is inside the arena but closer to its walls than
    /// the robot's radius.
    #[error("{field}: {which} is closer to the arena walls than the robot radius")]
    TooCloseToBounds {
        /// `start` or `goal`.
        field: String,
        /// Human-readable name of the point ("start position", "goal").
        which: String,
    },
    /// A polygon vertex equals the one before it (the ring has a zero-length edge).
    #[error("{field}: vertex {index} repeats the previous vertex")]
    RepeatedPoint {
        /// JSON path of the points field.
        field: String,
        /// Index of the repeated vertex.
        index: usize,
    },
    /// The start or goal lies outside the arena.
    #[error("{field}: outside the bounds")]
    OutsideBounds {
        /// `start` or `goal`.
        field: String,
    },
    /// A controller parameter is invalid (e.g. µNav's UL0 > ULmax).
    #[error("{field}: {problem}")]
    InvalidParameter {
        /// Parameter name, e.g. `munav.ul0`.
        field: String,
        /// What is wrong.
        problem: String,
    },
    /// An algorithm name that is not `munav`, `munav-paper`, `bug2-left`,
    /// `bug2-right` or `apf`.
    #[error(
        "algorithm: unknown algorithm {0:?} (expected munav, munav-paper, bug2-left, bug2-right or apf)"
    )]
    UnknownAlgorithm(String),
    /// A preset name or preset parameter that does not exist or is out of range.
    #[error("preset: {0}")]
    Preset(String),
}
