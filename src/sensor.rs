//! What the robot senses, in its own frame, and the sensor noise model.
//!
//! The paper's robot knows two things (section III, Definition 1): the unit
//! vector `g` towards the goal and the vector `r` to the closest obstacle
//! point when it lies within the sensing range ρmax. Both live in the robot
//! frame F_R: origin at the robot's centre, x axis along the current
//! direction of motion, y axis 90° counter-clockwise from it.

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
