//! The wasm build computes the same runs as the native build: this file
//! fixes a small Bug2 run's step count and final position natively, and
//! `tests/wasm_api.rs` (which includes this file as a module) checks the
//! same numbers through the JavaScript API under Node.

/// A 12 m × 8 m arena with a rectangle and a disc between start and goal
/// (scenario format, world frame, m).
pub const SCENARIO: &str = r#"{
  "version": 1,
  "start": [1.0, 4.0],
  "goal": [11.0, 4.2],
  "bounds": { "min": [0.0, 0.0], "max": [12.0, 8.0] },
  "obstacles": [
    { "type": "rect", "min": [4.0, 2.5], "max": [6.0, 5.5] },
    { "type": "circle", "center": [8.5, 4.5], "radius": 0.7 }
  ],
  "seed": 7,
  "max_steps": 5000
}"#;

/// The algorithm of the parity run.
pub const ALGORITHM: &str = "bug2-left";

/// Steps the run takes to reach the goal.
pub const STEPS: u64 = 597;

/// Final robot centre (world frame, m).
pub const END: [f64; 2] = [10.914192435299539, 4.198283848705991];

/// Path length of the run (m).
pub const PATH_LENGTH: f64 = 14.925000000000086;

/// Tolerance of the comparisons (m).
pub const TOLERANCE: f64 = 1e-9;

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn native_run_matches_the_recorded_numbers() -> Result<(), Box<dyn std::error::Error>> {
    use munav::sim::{Simulation, Status};
    use munav::{Algorithm, Scenario};

    let scenario = Scenario::from_json(SCENARIO)?;
    let algorithm = Algorithm::from_name(ALGORITHM).ok_or("unknown algorithm")?;
    let mut sim = Simulation::new(&scenario, algorithm)?;
    let outcome = sim.run(scenario.max_steps);
    let end = sim.position();
    println!(
        "steps {} end [{:?}, {:?}] path_length {:?}",
        outcome.steps, end.x, end.y, outcome.path_length
    );
    assert_eq!(outcome.status, Status::Reached);
    assert_eq!(outcome.steps, STEPS);
    assert_eq!(outcome.contacts, 0);
    assert!((end.x - END[0]).abs() < TOLERANCE, "x = {:?}", end.x);
    assert!((end.y - END[1]).abs() < TOLERANCE, "y = {:?}", end.y);
    assert!(
        (outcome.path_length - PATH_LENGTH).abs() < TOLERANCE,
        "path_length = {:?}",
        outcome.path_length
    );
    Ok(())
}
