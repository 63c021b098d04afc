//! Scenario events: what happens to the robot, the obstacles or the goal
//! during a run, and when (the `events` list of the JSON format; see
//! `docs/FORMAT.md`).
//!
//! An event is a trigger and an action:
//!
//! ```json
//! { "when": { "time": 12.5 }, "do": { "type": "teleport", "to": [3, 4] } }
//! { "when": { "enter": { "min": [8, 0], "max": [10, 2] } },
//!   "do": { "type": "add_obstacle", "obstacle": { "type": "rect", "min": [7, 0], "max": [7.2, 2] } } }
//! ```
//!
//! Each event fires at most once, at the end of a step (after the robot's
//! move and the obstacles' motion, before the robot senses): a `time`
//! trigger at the end of step `max(1, ⌈time / dt⌉)`, an `enter` trigger at
//! the end of the first step whose final robot centre is inside the box
//! (boundary included). Events firing at the same step act in list order.
//! The simulation implements them (`crate::sim`); this module is their
//! format and validation.

use serde::Serialize;

use super::{Bounds, Obstacle, Xy};
use crate::error::ScenarioError;
use crate::world::motion::Motion;

/// One event: when it fires and what it does.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Event {
    /// When it fires.
    pub when: Trigger,
    /// What it does (`do` in JSON).
    #[serde(rename = "do")]
    pub action: Action,
}

/// When an event fires.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Trigger {
    /// At the end of step `max(1, ⌈time / dt⌉)`: the first step that ends
    /// at or after this simulated time (s, ≥ 0).
    Time(f64),
    /// At the end of the first step after which the robot's centre is
    /// inside this box (world frame, m; the boundary counts as inside).
    Enter(Bounds),
}

/// What an event does.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Action {
    /// Puts the robot's centre at `to` (m), heading unchanged, without
    /// sweeping the way there ("kidnapping"). The controller is not told.
    Teleport {
        /// New centre (m).
        to: Xy,
    },
    /// Displaces the robot by `by` (m) as a push would: the disc is swept
    /// along the vector and stops short of the first obstacle on the way.
    /// The controller is not told.
    Push {
        /// Displacement (m).
        by: Xy,
    },
    /// Adds an obstacle (which may carry a `motion`, timed from the start
    /// of the run). It takes the next free index: the scenario's obstacles
    /// come first, then the `add_obstacle` events' obstacles in list order,
    /// so the k-th `add_obstacle` event's obstacle has index
    /// `obstacles.len() + k` whether or not it has fired yet.
    AddObstacle {
        /// The obstacle, with its optional motion.
        obstacle: ObstacleEntry,
    },
    /// Removes obstacle `index` (an index as [`Action::AddObstacle`]
    /// numbers them); other obstacles keep their indices. Removing an
    /// obstacle that is already absent does nothing.
    RemoveObstacle {
        /// Index of the obstacle.
        index: usize,
    },
    /// Moves the goal to `to` (m).
    MoveGoal {
        /// New goal (m).
        to: Xy,
    },
}

/// An obstacle as the JSON format writes it: a shape and its optional
/// `motion` (an entry of the scenario's `obstacles` list, or the obstacle
/// of an [`Action::AddObstacle`] event).
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleEntry {
    /// The shape.
    pub shape: Obstacle,
    /// Its motion, timed from the start of the run.
    pub motion: Option<Motion>,
}

impl Serialize for ObstacleEntry {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        EntryRef {
            shape: &self.shape,
            motion: self.motion.as_ref(),
        }
        .serialize(serializer)
    }
}

/// An obstacle entry by reference, as it serializes: one object, the
/// shape's `type` and fields (as [`Obstacle`]'s own `Serialize` writes
/// them) and then its `motion` unless `None`. What [`ObstacleEntry`] and a
/// scenario's obstacles (shapes and motions kept apart) write, with one
/// copy of the code. Written as a struct with the same field calls as
/// `Obstacle`'s derived code, so the serializer's per-type field code is
/// shared with it (`#[serde(flatten)]` went through a map and serde's
/// `FlatMapSerializer`, another copy per field type); in JSON a struct and
/// a map are the same object.
pub(super) struct EntryRef<'a> {
    pub(super) shape: &'a Obstacle,
    pub(super) motion: Option<&'a Motion>,
}

impl Serialize for EntryRef<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let fields = match self.shape {
            Obstacle::Polygon { .. } => 1,
            Obstacle::Circle { .. } | Obstacle::Rect { .. } | Obstacle::Wall { .. } => 2,
            Obstacle::Grid { .. } => 5,
        };
        let len = 1 + fields + usize::from(self.motion.is_some());
        let mut s = serializer.serialize_struct("Obstacle", len)?;
        match self.shape {
            Obstacle::Polygon { points } => {
                s.serialize_field("type", "polygon")?;
                s.serialize_field("points", points)?;
            }
            Obstacle::Circle { center, radius } => {
                s.serialize_field("type", "circle")?;
                s.serialize_field("center", center)?;
                s.serialize_field("radius", radius)?;
            }
            Obstacle::Rect { min, max } => {
                s.serialize_field("type", "rect")?;
                s.serialize_field("min", min)?;
                s.serialize_field("max", max)?;
            }
            Obstacle::Wall { points, thickness } => {
                s.serialize_field("type", "wall")?;
                s.serialize_field("points", points)?;
                s.serialize_field("thickness", thickness)?;
            }
            Obstacle::Grid {
                origin,
                resolution,
                width,
                height,
                cells,
            } => {
                s.serialize_field("type", "grid")?;
                s.serialize_field("origin", origin)?;
                s.serialize_field("resolution", resolution)?;
                s.serialize_field("width", width)?;
                s.serialize_field("height", height)?;
                s.serialize_field("cells", cells)?;
            }
        }
        if let Some(motion) = self.motion {
            s.serialize_field("motion", motion)?;
        }
        s.end()
    }
}

impl ObstacleEntry {
    /// Reads an obstacle object of the format (a shape with its optional
    /// `motion`) from JSON, not validated; `field` is its JSON path in
    /// messages (`obstacles[3]`, or empty).
    ///
    /// # Errors
    /// [`ScenarioError::Malformed`] naming the field at fault.
    pub fn from_value(
        value: &serde_json::Value,
        field: &str,
    ) -> Result<ObstacleEntry, ScenarioError> {
        super::read::obstacle_entry(value, field)
    }
}

impl Trigger {
    /// The step at whose end a `time` trigger fires for a time step `dt`
    /// (s): `max(1, ⌈time / dt⌉)`, with a relative slack of 1e-9 so that a
    /// time that is a multiple of `dt` in decimal fires at that step despite
    /// rounding; saturating for huge times. `None` for an `enter` trigger.
    pub fn step(&self, dt: f64) -> Option<u64> {
        match self {
            Trigger::Time(time) => {
                let k = (time / dt * (1.0 - 1e-9)).ceil();
                // The cast saturates (NaN gives 0), then max(1).
                Some((k as u64).max(1))
            }
            Trigger::Enter(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `EntryRef` writes a shape's fields by hand, beside `Obstacle`'s
    /// derived `Serialize`: without a motion it must write what that
    /// derive writes, for every kind of shape, and with one the same object
    /// plus `motion`.
    #[test]
    fn an_entry_writes_its_shape_as_the_obstacle_itself_does() -> Result<(), serde_json::Error> {
        let shapes = [
            Obstacle::Polygon {
                points: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
            },
            Obstacle::Circle {
                center: [1.0, 2.0],
                radius: 0.5,
            },
            Obstacle::Rect {
                min: [0.0, 0.0],
                max: [2.0, 1.0],
            },
            Obstacle::Wall {
                points: vec![[0.0, 0.0], [1.5, -2.0]],
                thickness: 0.2,
            },
            Obstacle::Grid {
                origin: [0.0, 0.0],
                resolution: 0.5,
                width: 3,
                height: 2,
                cells: "Pw==".into(),
            },
        ];
        let motion = Motion::Linear {
            velocity: [0.1, 0.2],
            within: None,
        };
        for shape in &shapes {
            let own = serde_json::to_value(shape)?;
            let bare = EntryRef {
                shape,
                motion: None,
            };
            assert_eq!(serde_json::to_value(&bare)?, own);
            let moving = EntryRef {
                shape,
                motion: Some(&motion),
            };
            let mut want = own.clone();
            if let serde_json::Value::Object(fields) = &mut want {
                fields.insert("motion".into(), serde_json::to_value(&motion)?);
            }
            assert_eq!(serde_json::to_value(&moving)?, want);
            // The text too: the same keys in the same order, `motion` last.
            let text = serde_json::to_string(shape)?;
            assert_eq!(serde_json::to_string(&bare)?, text);
            let fields = text.strip_suffix('}').unwrap_or(&text);
            assert!(serde_json::to_string(&moving)?.starts_with(fields));
        }
        Ok(())
    }
}
