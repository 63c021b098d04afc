//! # munav
//!
//! µNav — *Robust Navigation in an Unknown Environment With Minimal Sensing
//! and Representation* (F. Mastrogiovanni, A. Sgorbissa, R. Zaccaria, IEEE
//! Trans. SMC-B 39(1), 2009) — with the Bug2 and artificial-potential-field
//! baselines it is compared against, a 2-D world to run them in, and the
//! paper's scenario families.
//!
//! The core is plain Rust on [`nalgebra`] types and does not know it may run
//! in a browser; the only module that touches `wasm-bindgen` is `wasm`
//! (compiled for `wasm32` only).
//!
//! Units: metres, seconds, radians; angles are positive counter-clockwise.
//! Two frames appear: the **world frame** (fixed, the scenario's coordinates)
//! and the **robot frame F_R** (origin on the robot, x axis along its current
//! direction of motion). Every vector's doc says which frame it lives in.
//!
//! Module map:
//! - [`math`]: the one implementation of sin, atan2, exp… (libm) on every target.
//! - [`geometry`], [`world`]: obstacles, closest-obstacle and collision queries.
//! - [`scenario`]: the JSON scenario format and its validation.
//! - [`grid`]: the occupancy-grid obstacle (cell encoding, geometry).
//! - [`import`]: MovingAI, ROS map_server and picture importers.
//! - [`sensor`]: the percept (what the robot senses, in F_R) and its noise model.
//! - [`controller`]: the interface every navigation algorithm implements.
//! - [`munav`], [`bug2`], [`apf`], [`bug1`], [`distbug`], [`tangent_bug`],
//!   [`wall_follower`]: the algorithms, one module each ([`boundary`]: the
//!   boundary following the bug family shares).
//! - [`sim`]: the fixed-step simulation loop, outcome and recorder.
//! - [`presets`]: deterministic generators for the paper's scenario families.
//!
//! # Example
//!
//! Run µNav around a box between start and goal (the same snippet is in the
//! README):
//!
//! ```
//! use munav::sim::{Simulation, Status};
//! use munav::{Algorithm, Scenario};
//!
//! let scenario = Scenario::from_json(
//!     r#"{ "version": 1, "start": [0, 0], "goal": [8, 0],
//!          "obstacles": [{ "type": "rect", "min": [3, -1], "max": [5, 1] }] }"#,
//! )?;
//! let mut sim = Simulation::new(&scenario, Algorithm::MuNav)?;
//! let outcome = sim.run(scenario.max_steps);
//! assert_eq!(outcome.status, Status::Reached);
//! assert_eq!(outcome.contacts, 0);
//! // The recorder holds the path (world frame, m) and every detector.
//! let alpha_hat = sim.recorder().channel_by_name("alpha_hat");
//! assert_eq!(alpha_hat.map(<[f64]>::len), Some(sim.recorder().len()));
//! println!("{} steps, {:.2} m", outcome.steps, outcome.path_length);
//! # Ok::<(), munav::ScenarioError>(())
//! ```
//!
//! # Targets
//!
//! The crate has no cargo features; what it compiles depends on the target.
//! Natively it is the library plus `experiments` (the harness behind
//! `munav experiments`) and the `munav` command-line tool (`cargo install
//! munav`; its `rayon` and `clap` dependencies are native-only). On
//! `wasm32-unknown-unknown` it is the library plus the `wasm` module, the
//! JavaScript binding (wasm-bindgen), which the npm package `munav` wraps;
//! the `wasm-bindgen`, `js-sys` and `serde-wasm-bindgen` dependencies exist
//! only there. docs.rs documents both targets. The scenario format's version
//! policy and the crate's semver policy are in `docs/FORMAT.md` and
//! `CHANGELOG.md`.

#![forbid(unsafe_code)]

pub mod apf;
pub mod boundary;
pub mod bug1;
pub mod bug2;
pub mod controller;
pub mod distbug;
pub mod error;
#[cfg(not(target_arch = "wasm32"))]
pub mod experiments;
pub mod geometry;
pub mod grid;
pub mod import;
pub mod math;
pub mod munav;
pub mod presets;
pub mod scenario;
pub mod sensor;
pub mod shortest;
pub mod sim;
pub mod svg;
pub mod tangent_bug;
pub mod wall_follower;
pub mod world;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use controller::{Algorithm, Controller, Decision};
pub use error::ScenarioError;
pub use scenario::Scenario;
pub use sim::{Outcome, Simulation, Status};
